# The study on the calibrated Wong snow, a reduced design, given after the preset:
#   snakemake --cores 2 --configfile config/snow/calibrated_wong_us_snow.yaml config/test/wong_reduced.yaml
# Plates: 2 radii x 2 loads on one 0.6 m protocol bed and on the tire-depth bed (+ the deep control);
# tire: 2 loads x 2 slips x 1 repeat (+ its deep control). Measured in docs/notes/calibration.md section 8
# ("The study on the calibrated preset"). Keys not set here come from config/config.yaml.
run: wong_reduced

plate_test:
  radii_m: [0.10, 0.20]
  loads_N: [1000, 3000]
  bed_length_m: 0.6
  bed_width_m: 0.6
  bed_repeats: 1

tire_test:
  loads_N: [3000, 5000]
  slips: [0.05, 0.15]
  repeats: 1
  bed_length_m: 2.0               # the paper's bed: on this snow the tire settles only after ~0.5 m of travel
  travel_m: 1.4                   # (measured: 0.43 m on the 1.0 m bed leaves every run drifting 3.3-5.1 mm)
