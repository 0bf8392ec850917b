# Snakemake's workflow profile for this repository: read by every `snakemake` call run here
# (combined with --profile, e.g. profiles/slurm, which it overrides).
rerun-incomplete: true      # a job killed mid-run (kill -9, power cut) is redone from scratch; its
                            # outputs are never taken as complete (the scripts also write atomically)
show-failed-logs: true      # print a failed job's log, so the error is on screen, not only in results/
