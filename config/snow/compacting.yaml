# A compacting snow on the frozen base (probe H1; a candidate, not the default): the paper's 100 MPa
# grains, a porous bonded skeleton (a quarter of the settled grains removed before bonding, bulk
# ~250 kg/m3) whose bonds break under the tire while pressed grains sinter into stiff necks, so the
# sinkage is compaction (the track densifies) and the rut stays. What it measured: config/snow/README.md.
#   snakemake --cores 2 --configfile config/snow/compacting.yaml   # -> results/compacting/
run: compacting
snow:
  young_modulus_Pa: 1.0e+8        # the paper's grain modulus
  removed_fraction: 0.25          # a porous skeleton: packing ~0.42
  bonds:
    young_modulus_Pa: 9.0e+6
    tensile_strength_Pa: 4.0e+5
    shear_strength_Pa: 4.0e+5
  pressure_sintering:
    pressure_Pa: 1.5e+6           # Hertz mean pressure; these grains reach it at delta/R* = 0.004
    young_modulus_Pa: 4.0e+7
  base:
    strength_Pa: 1.2e+6           # 3x the bed bonds: at 1x, 57-83 % of the base bonds broke under one pass
dem:
  sleep:
    enabled: false                # measured awake; on J4's 5 kN cell sleep moved the means 1-6 % (docs/notes/calibration.md section 9)
