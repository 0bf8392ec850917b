# compacting.yaml's skeleton with grains stiff enough for Hertz under the tread and weaker bonds
# (probe J4; a candidate, not the default). What it measured: config/snow/README.md.
#   snakemake --cores 2 --configfile config/snow/compacting_stiff.yaml   # -> results/compacting_stiff/
extends: compacting.yaml
run: compacting_stiff
snow:
  young_modulus_Pa: 1.5e+8        # 1.5x the paper's: delta/R* p90 <= 0.1 at 5 kN needs >= 128 MPa at this sinkage
  bonds:
    tensile_strength_Pa: 3.5e+5
    shear_strength_Pa: 3.5e+5
  base:
    strength_Pa: 1.05e+6          # 3x the bed bonds
