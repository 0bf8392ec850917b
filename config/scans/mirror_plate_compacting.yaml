description: "Plate quarter with two mirror planes done with images (plate_test.symmetry: quarter) against the whole bed, compacting_stiff, 0.6 m bed, one staircase per radius: issue #31's statistical check (means over beds, not paired)"
configfiles: [../snow/compacting_stiff.yaml]
set: {plate_test: {bed_length_m: 0.6, bed_width_m: 0.6, unload: {enabled: false}}}
variants:
  full: {}
  quarter: {plate_test: {symmetry: quarter}}
beds: 3
plate: [[0.1, 1000], [0.1, 3000], [0.1, 5000], [0.2, 1000], [0.2, 3000], [0.2, 5000]]
keys: [sinkage_m, contact_force_N, equilibrium, n_particles, staircase_wall_time_s]
out: docs/data/mirror_plate_compacting.jsonl
