# Snakemake 9 profile for a SLURM cluster (needs: pip install -e ".[slurm]", i.e.
# snakemake-executor-plugin-slurm 2.x):
#   snakemake --profile profiles/slurm --configfile config/paper.yaml
# Each job runs `python -m snakemake` in the Python environment snakemake was started from (a
# venv, a module, a conda env), which the compute nodes must see. To have Snakemake build
# workflow/envs/tiresnow.yaml with conda for each job instead, add `--sdm conda`.
#
# What a site edits (here, or on the command line, which replaces this whole default-resources
# block: --default-resources slurm_partition=compute slurm_account=myproj runtime=60):
#   slurm_partition, slurm_account below.
# Per-job mem_mb / runtime come from the config's `resources` section (config/paper.yaml sets the
# paper-resolution requests); threads from dem.threads become --cpus-per-task. Tested against a
# single-node SLURM 22.05 by .ci/slurm (tools/local_slurm.sh starts it).
# The DEM kernels' numba cache: export NUMBA_CACHE_DIR to a node-local directory before submitting,
#   export NUMBA_CACHE_DIR=/tmp/$USER-tiresnow-numba   (a /tmp that each node has to itself)
# so each node compiles once, in its first DEM job (~2-4 min), and loads its own cache afterwards;
# sbatch passes the variable to the jobs. Without it every job reads and writes
# ~/.cache/tiresnow-numba, which on a shared home nodes with another CPU recompile and race to write.
# A cluster without the accounting daemon (sacct fails): add
#   --slurm-status-command squeue --slurm-no-account  (squeue needs MinJobAge >= 120 s).
executor: slurm
jobs: 200                     # jobs queued at once
latency-wait: 60              # shared file systems are slow to show a finished job's files
retries: 1                    # one retry for node failures; a failed DEM run is not retried twice
rerun-incomplete: true        # a killed job's outputs are redone, never taken as complete
keep-going: true              # finish every independent run before stopping on a failure
printshellcmds: true
default-resources:
  slurm_partition: ""         # set your partition, e.g. "compute" ("": the cluster's default)
  slurm_account: ""           # set your account, if your site requires one ("": guessed by sacct, or none)
  runtime: 60                 # minutes, for the rules the config's `resources` section does not time
set-threads:
  warmup: 1
