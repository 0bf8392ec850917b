"""A study's cost from a sample of its jobs: run a few jobs of every DEM rule, then project the
whole DAG at each rule's measured mean (``benchmarks/study_time.py``).

For each DEM rule of the config's workflow (from a forced dry run) it picks ``--per-rule`` jobs
of the rule at random (``--seed``; the dry run lists a rule's jobs grouped by plate size or load,
and picks spread evenly over that list once fell on one plate size only), and runs them with
Snakemake (the jobs they need come along and are measured too). Then it prints ``study_time.py``'s table: per rule the jobs measured, their mean, and the
missing jobs at that mean. The projection is an estimate, stated as one: a rule whose jobs differ
in size (the deep plate bed is twice the others) is projected at its sample's mean.

    python benchmarks/study_sample.py --configfile config/test/cost_compacting.yaml [--per-rule 3] [--seed 0]

Give the sample a run name of its own (``run:`` in a config file) so it does not mix with a study.
"""

from __future__ import annotations

import argparse
import random
import subprocess
import sys
from pathlib import Path

from tiresnow.status import StatusError, dry_run_jobs

ROOT = Path(__file__).resolve().parent.parent
DEM_RULES = ("pack_plate_bed", "plate_staircase", "plate_run", "pack_tire_bed", "tire_drop", "tire_run",
             "pack_tire_control_bed", "tire_control_run", "pack_shear_bed", "shear_run")


def sample(jobs, per_rule, seed=0):
    """Up to ``per_rule`` jobs of each DEM rule, drawn at random (seeded) from the rule's jobs."""
    rng = random.Random(seed)
    picked = []
    for rule in DEM_RULES:
        mine = sorted((j for j in jobs if j.rule == rule), key=lambda j: j.benchmark)
        picked += [mine[i] for i in sorted(rng.sample(range(len(mine)), min(per_rule, len(mine))))]
    return picked


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--configfile", nargs="+", required=True, help="config files, as given to snakemake")
    ap.add_argument("--per-rule", type=int, default=3, help="jobs run per DEM rule (default 3)")
    ap.add_argument("--cores", type=int, default=2)
    ap.add_argument("--seed", type=int, default=0, help="seed of the jobs drawn (default 0)")
    args = ap.parse_args(argv)
    if args.per_rule < 1:
        ap.error("--per-rule must be >= 1")
    try:
        jobs = dry_run_jobs(ROOT, args.configfile)
    except StatusError as err:
        sys.exit(f"study_sample.py: {err}")
    picked = sample(jobs, args.per_rule, args.seed)
    targets = [j.outputs[0] for j in picked if j.outputs]
    print(f"sample: {len(targets)} jobs ({', '.join(sorted({j.rule for j in picked}))})", flush=True)
    run = subprocess.run([sys.executable, "-m", "snakemake", "--cores", str(args.cores), "--configfile",
                          *args.configfile, "--", *targets], cwd=ROOT)
    if run.returncode != 0:
        sys.exit(f"study_sample.py: snakemake exited {run.returncode}")
    from study_time import main as study_time

    study_time(["--configfile", *args.configfile, "--cores", str(args.cores)])


if __name__ == "__main__":
    main()
