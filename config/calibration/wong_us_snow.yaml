# A real case for `snakemake --cores 2 calibrate_snow`: Wong's natural snow "Snow (U.S.)" (Theory of
# Ground Vehicles, Table 2.3: n = 1.6, k_c = 4.37 kN/m^(n+1), k_phi = 196.72 kN/m^(n+2)), at plate
# sizes the 7 mm grains allow (>= 10 grain diameters) and loads that keep its sinkage inside a
# 0.3 m snow pack (43-154 mm). A short search (3 evaluations, 4 plates each): each plate run on these
# soft porous beds takes 1-2 min on the 2-core VM.
#   snakemake --cores 2 calibrate_snow --configfile config/calibration/wong_us_snow.yaml
# The table gives no density: it is reported, not fitted (density_weight 0). The default snow is a
# dense bonded packing (packing 0.55) that sinks ~10x less at these pressures, so the moving
# parameters are the porosity of the sintered skeleton (snow.removed_fraction, each evaluation
# packs its own bed) and the bond modulus. What came out: docs/calibration.md, "Calibrating from
# plate data". Keys not set here come from config/config.yaml.
run: wong_us_snow
plate_test: {max_time_s: 0.6}
calibration:
  name: wong_us_snow
  target:
    bulk_density_kg_m3: 250.0
    depth_m: 0.3
    source: bekker
    bekker: {k_c_N_m_n1: 4.37e+3, k_phi_N_m_n2: 1.9672e+5, n: 1.6, radii_m: [0.07, 0.10], loads_N: [50, 200]}
  parameters:
    - {key: snow.removed_fraction, low: 0.0, high: 0.4, scale: linear}
    - {key: snow.bonds.young_modulus_Pa, low: 1.0e+5, high: 3.0e+6, scale: log}
  density_weight: 0.0
  bed_length_m: 0.36
  bed_width_m: 0.36
  plate_symmetry: quarter
  search: {evaluations: 3, batch: 2, initial: 2}
