# The paper's full resolution (Gu et al. 2025, WEVJ 16(8) 466): 2 mm grains with E = 1e8 Pa,
# 3 radii x 5 loads plate tests, 3 loads x 5 slips x 15 repeats tire runs. Millions of grains per
# run: meant for a cluster, e.g.
#   snakemake --profile profiles/slurm --configfile config/paper.yaml
# Only the keys that differ from config/config.yaml are set here (the rest are merged in).
# The bond and cohesion parameters were calibrated at the default resolution; recheck the
# calibration targets (docs/results.md) before trusting a paper-resolution study.
run: paper

snow:
  particle_radius_m: 0.002        # the paper's grain radius
  young_modulus_Pa: 1.0e+8        # the paper's grain modulus (dt shrinks with sqrt(1/E))

dem:
  threads: 8                      # one cluster task per DEM run, 8 cores each

recording:
  max_particles: 20000            # a subset of the ~10^6 grains; keeps a .rrd near 5-10 MB
  frame_interval_s: 0.02

resources:
  dem_mem_mb: 16000
  bed_runtime_min: 720
  plate_runtime_min: 1440
  tire_runtime_min: 2880
  analysis_mem_mb: 4000
