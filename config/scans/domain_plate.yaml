description: "Plate quarter bed behind two frictionless mirror walls (plate_test.symmetry: quarter) against the full bed, on a 0.6 m bed"
set: {plate_test: {bed_length_m: 0.6, bed_width_m: 0.6, protocol: deadload}}
variants:
  full: {}
  quarter: {plate_test: {symmetry: quarter}}
beds: 3
plate: [[0.1, 3000]]
keys: [sinkage_m, contact_force_N, n_particles, wall_time_s]
out: docs/data/domain_plate.jsonl
