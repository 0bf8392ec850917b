description: "Tire half width behind a frictionless mirror wall (tire_test.symmetry: half) against the default full width, paired by bed"
variants:
  full: {}
  half: {tire_test: {symmetry: half}}
beds: 3
tire: [[3000, 0.05], [5000, 0.15]]
keys: [sinkage_m, motion_resistance_N, traction_N, vertical_force_N, mu_eq, rebound_ratio, n_particles, wall_time_s]
out: docs/data/domain_tire.jsonl
