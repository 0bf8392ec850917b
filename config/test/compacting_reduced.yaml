# The study on the compacting candidate (config/snow/compacting_stiff.yaml), a reduced design, given
# after the preset:
#   snakemake --cores 2 --configfile config/snow/compacting_stiff.yaml config/test/compacting_reduced.yaml
# Plates: 3 radii x 3 loads on one protocol bed and on the tire-depth bed (0.075 m added to the paper's
# 0.10 and 0.20 m: 57-283 kPa, past this snow's crushing pressure of 95-159 kPa); tire: 3 loads x 3 slips x
# 1 repeat; no deep controls; no shear stage (the design was measured without it; the candidate's shear box,
# run apart, is in docs/notes/calibration.md section 9, and its traction predictions have not been run end to end).
# Measured in docs/notes/calibration.md section 9 ("The study on the candidate").
# Keys not set here come from config/config.yaml and the preset.
run: compacting_reduced

plate_test:
  radii_m: [0.075, 0.10, 0.20]
  loads_N: [1000, 3000, 5000]
  bed_repeats: 1
  control_deep_bed: false

tire_test:
  slips: [0.05, 0.10, 0.15]
  repeats: 1
  control_deep_bed: false

shear_test:
  enabled: false
