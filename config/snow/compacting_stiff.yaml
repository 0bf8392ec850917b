# A compacting snow on the frozen base with grains stiff enough for Hertz under the tread
# (docs/calibration.md section 9, probe J4; a candidate, NOT the default): compacting.yaml's porous
# skeleton (f = 0.25, bulk ~250 kg/m3) with 150 MPa grains and weaker bonds (0.35 MPa, base 1.05 MPa).
#   snakemake --cores 2 --configfile config/snow/compacting_stiff.yaml   # -> results/compacting_stiff/
# Measured (section 9; one run per cell, tire beds 0-2, 5 % slip): sinkage 20.4 / 17.0 / 19.9 mm at
# 3 kN (paper 23.4; mean -18 %) and 31.1 / 28.0 / 29.9 mm at 5 kN (paper 31.8; mean -7 %), delta/R* p90
# 0.075-0.090 and max <= 0.30 in every cell, lambda 0.14-0.32, net traction coefficient 0.065-0.107,
# track 247-268 -> 277-304 kg/m3; steady in 4 of 6 cells; at 5 kN 23-29 % of the base bonds break.
# At 15 % slip on bed 0: 22.1 / 31.3 mm, net 0.148 / 0.108 (rising with slip), 3 kN not steady.
# Plates on a 0.12 m bed (r 0.1 / 0.2 m, 1-5 kN): at rest, but the skeleton crushes between 95 and 159 kPa
# (r 0.1 m: 5.4 / 9.9 / 28.0 mm at 1 / 3 / 5 kN), so Bekker fits them with R^2 0.94 (n 0.67) and the
# classical wheel over-predicts the tire by +111 %. Missed: bed 1 at 3 kN (-27 %); the study not run.
# Cost: 1.22x compacting.yaml's steps (dt ~ E^-1/2).
run: compacting_stiff
snow:
  particle_radius_m: 0.007
  radius_spread: 0.1
  density_kg_m3: 600.0
  young_modulus_Pa: 1.5e+8        # 1.5x the paper's: delta/R* p90 <= 0.1 at 5 kN needs >= 128 MPa at this sinkage
  poisson_ratio: 0.3
  restitution: 0.3
  friction: 0.5
  rolling_friction: 0.1
  rolling_model: epsd
  rolling_damping: 0.3
  cohesion_energy_density_J_m3: 20000.0
  yield_pressure_Pa: 0.0
  removed_fraction: 0.25          # a porous skeleton: packing ~0.42
  sinter_strength_Pa: 0.0
  bonds:
    enabled: true
    young_modulus_Pa: 9.0e+6
    stiffness_ratio: 2.5
    radius_ratio: 0.5
    tensile_strength_Pa: 3.5e+5
    shear_strength_Pa: 3.5e+5
    compressive_strength_Pa: 0.0
    damping: 0.2
    gap_tolerance: 0.05
  pressure_sintering:
    pressure_Pa: 1.5e+6           # Hertz mean pressure; these grains reach it at delta/R* = 0.002
    young_modulus_Pa: 4.0e+7
    radius_ratio: 0.8
    interval_s: 0.002
  base:
    kind: frozen
    strength_Pa: 1.05e+6          # 3x the bed bonds: at 1x, 57-83 % of the base bonds broke under one pass (H1's snow)
contact:
  snow_rubber:
    friction: 0.45
dem:
  sleep:
    enabled: false                # measured awake; on J4's 5 kN cell sleep moved the means 1-6 % (docs/calibration.md section 9)
