# A compacting snow on the frozen base (docs/calibration.md section 9; a candidate, NOT the default):
# the paper's 100 MPa grains, a porous bonded skeleton (a quarter of the settled grains removed
# before bonding, bulk ~250 kg/m3) whose bonds break under the tire while pressed grains sinter into
# stiff necks, so the sinkage is compaction (the track densifies) and the rut stays.
#   snakemake --cores 2 --configfile config/snow/compacting.yaml   # -> results/compacting/
# Measured (section 9, probe H1; one run per cell): repeat-0 tire bed, 5 % slip: sinkage 18.4 / 27.8 mm
# at 3 / 5 kN (paper 23.4 / 31.8), both steady, lambda 0.31 / 0.23, delta/R* p90 0.094 / 0.117 (max
# 0.23 / 0.30), net traction coefficient 0.095 / 0.099, track 252 -> 277 / 254 -> 294 kg/m3. Missed:
# delta/R* p90 <= 0.1 at 5 kN; on bed 1 16.2 / 26.2 mm, neither steady (bed 2, 3 kN: 18.6 mm, steady;
# the three beds' mean at 3 kN, 17.7 mm, is at the band's lower edge); at 15 % slip 19.9 / 30.1 mm
# (net 0.152 / 0.123), neither steady. Plate r = 0.1 m, 5 kN on a 0.6 m scan bed: 29.0 mm, at
# rest, delta/R* p90 0.106; on the paper's 1.0 m plate bed 31.9 mm (the Bekker series not measured). Cost: a tire
# run 2.0x the default's CPU time (benchmarks/snow_cost.py; 3.2x the steps on 26 % fewer spheres). delta/R* p90 under the tread follows (12 kappa p / E*)^(2/3), p the tread's
# mean pressure, kappa = 0.99 +- 0.05 over the scan: the necks move it only through the sinkage (J1, J2), and
# <= 0.1 at 5 kN needs grains >= 128 MPa at this sinkage (J3, 150 MPa: p90 0.078-0.094 on beds 0-2, steady
# in 3 of 6 cells, but 1-7 % less sinkage, out of the band at 3 kN on beds 1-2; not adopted). Forces in the figures above were read at the probe's instants,
# which fell on the low phase of the sintering cycle (Fz -3.3 %, traction -6.8 %, Rx -5.2 % at 5 kN; the rig
# now averages them).
run: compacting
snow:
  particle_radius_m: 0.007
  radius_spread: 0.1
  density_kg_m3: 600.0
  young_modulus_Pa: 1.0e+8        # the paper's grain modulus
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
    tensile_strength_Pa: 4.0e+5
    shear_strength_Pa: 4.0e+5
    compressive_strength_Pa: 0.0
    damping: 0.2
    gap_tolerance: 0.05
  pressure_sintering:
    pressure_Pa: 1.5e+6           # Hertz mean pressure; these grains reach it at delta/R* = 0.004
    young_modulus_Pa: 4.0e+7
    radius_ratio: 0.8
    interval_s: 0.002
  base:
    kind: frozen
    strength_Pa: 1.2e+6           # 3x the bed bonds: at 1x, 57-83 % of the base bonds broke under one pass
contact:
  snow_rubber:
    friction: 0.45
dem:
  sleep:
    enabled: false                # measured awake; on J4's 5 kN cell sleep moved the means 1-6 % (docs/calibration.md section 9)
