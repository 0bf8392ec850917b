# Snow D, pressure sintering: the default snow of config/config.yaml since 2026-12-13 (a copy, so a study
# can name it whatever the defaults become): bonds glued when the bed is made (1.2 MPa), and pressed
# grains sinter into necks during a run (at a Hertz mean contact pressure of 0.75 MPa; 4 MPa necks).
#   snakemake --cores 2 --configfile config/snow/pressure_sintered.yaml   # -> results/pressure_sintered/
# Measured on the frictional floor (docs/calibration.md section 6): plates on the paper's protocol
# k_c 4.3e5 N/m^(n+1), k_phi 6.2e6 N/m^(n+2), n 1.18; tire 3 / 5 kN at 5 % slip 19.3 / 25.2 mm,
# mu_eq 0.209 / 0.202, lambda 0.89 / 0.78. On the frozen base it carries now (the default's, section 7;
# repeat-0 bed): sinkage 17.4 / 22.7 mm, net traction coefficient 0.199 / 0.165.
run: pressure_sintered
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
  removed_fraction: 0.0
  sinter_strength_Pa: 0.0
  bonds:
    enabled: true
    young_modulus_Pa: 1200000.0
    stiffness_ratio: 2.5
    radius_ratio: 0.5
    tensile_strength_Pa: 500000.0
    shear_strength_Pa: 500000.0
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
contact:
  snow_rubber:
    friction: 0.45
