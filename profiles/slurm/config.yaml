# Snakemake 9 profile for a SLURM cluster (needs: pip install snakemake-executor-plugin-slurm).
#   snakemake --profile profiles/slurm --configfile config/paper.yaml
# Per-job mem_mb / runtime come from the config's `resources` section (config/paper.yaml sets the
# paper-resolution requests); threads from dem.threads become --cpus-per-task.
executor: slurm
jobs: 200                     # jobs queued at once
latency-wait: 60              # shared file systems are slow to show a finished job's files
retries: 1                    # one retry for node failures; a failed DEM run is not retried twice
rerun-incomplete: true        # a killed job's outputs are redone, never taken as complete
keep-going: true              # finish every independent run before stopping on a failure
printshellcmds: true
software-deployment-method: conda
default-resources:
  slurm_partition: ""         # set your partition, e.g. "compute"
  slurm_account: ""           # set your account, if your site requires one
  mem_mb: 2000
  runtime: 60                 # minutes
set-threads:
  warmup: 1
