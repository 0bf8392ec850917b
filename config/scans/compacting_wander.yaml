description: "The compacting snow's sinkage along a 2.0 m bed: its wander, and how often a 0.3 m window passes the drift test"
variants:
  compacting_stiff: {extends: ../snow/compacting_stiff.yaml, tire_test: {bed_length_m: 2.0, travel_m: 1.2}}
beds: 1
tire: [[3000, 0.05], [5000, 0.05]]
keys: [sinkage_m, steady, wander_mean_m, wander_sd_m, wander_residual_sd_m, wander_trend_m, wander_pass_fraction,
       wall_time_s]
wander: {from_m: 0.16, window_m: 0.3, step_m: 0.015}
out: docs/data/compacting_wander.jsonl
