# Calibrated snow 'calibrated_wong_us_snow': written by `snakemake --cores 2 calibrate_snow` (calibration.name:
# wong_us_snow); fit report: results/wong_us_snow/snow_calibration/wong_us_snow/fit_report.md.
#   snakemake --cores 2 --configfile config/snow/calibrated_wong_us_snow.yaml   # the study on this snow -> results/calibrated_wong_us_snow/
# Target: bekker (4 plate points, radii [0.07, 0.1] m, 0.3 m deep, bulk density 250 kg/m^3).
# Best of 12 evaluations: misfit 0.1317 (rms log error), largest sinkage error 17.6 %.
#   snow.bonds.tensile_strength_Pa = 1.612e+05 (searched 30000-300000, 95 % interval 325.2-3.335e+07; snow.bonds.shear_strength_Pa tied to it)
#   snow.removed_fraction = 0.3528 (searched 0.35-0.5, 95 % interval -0.7097-1.381)
#   snow.bonds.young_modulus_Pa = 5.022e+04 (searched 50000-500000, 95 % interval 1.62e-06-1.229e+15)
# The whole snow section as calibrated (grain size included: the fit holds at this resolution).
run: calibrated_wong_us_snow
snow:
  particle_radius_m: 0.007
  radius_spread: 0.1
  density_kg_m3: 600.0
  young_modulus_Pa: 10000000.0
  poisson_ratio: 0.3
  restitution: 0.3
  friction: 0.5
  rolling_friction: 0.1
  rolling_model: epsd
  rolling_damping: 0.3
  cohesion_energy_density_J_m3: 20000.0
  yield_pressure_Pa: 0.0
  removed_fraction: 0.3528423760580727
  sinter_strength_Pa: 0.0
  bonds:
    enabled: true
    young_modulus_Pa: 50215.190736935816
    stiffness_ratio: 2.5
    radius_ratio: 0.5
    tensile_strength_Pa: 161214.6415615403
    shear_strength_Pa: 161214.6415615403
    compressive_strength_Pa: 0.0
    damping: 0.2
    gap_tolerance: 0.05
  pressure_sintering:
    pressure_Pa: 750000.0
    young_modulus_Pa: 4000000.0
    radius_ratio: 0.8
    interval_s: 0.002
  base:
    kind: frozen
    strength_Pa: 500000.0
