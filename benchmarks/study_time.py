"""Wall time of a study from Snakemake's benchmark files (``results/{run}/benchmarks/``).

The jobs a full study has are the workflow's own: a forced dry run (``snakemake -n --forceall``
with the same config files) lists every job and its benchmark file. Per rule: jobs finished (of
those), mean and max seconds per job, job-seconds in all. Then the wall-clock span of the
finished jobs (first start = file mtime - job seconds, last end = latest mtime) and, while jobs
are missing, a projection of the rest at the rule's measured mean per job spread over ``--cores``.
While a study runs, ``tiresnow status`` says the same with the running jobs' own progress.

    python benchmarks/study_time.py [--configfile config/test/repeat0.yaml ...] [--cores 2]
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import pandas as pd

from tiresnow.config import DEFAULT_CONFIG_PATH
from tiresnow.checks import load_config
from tiresnow.status import StatusError, dry_run_jobs

ROOT = Path(__file__).resolve().parent.parent


def expected_benchmarks(configfiles) -> dict[str, str]:
    """Benchmark file -> rule for every job of the full study, from a forced dry run of the workflow."""
    try:
        return {j.benchmark: j.rule for j in dry_run_jobs(ROOT, configfiles)}
    except StatusError as err:
        sys.exit(f"study_time.py: {err}")


def read_benchmarks(files: dict[str, str]) -> pd.DataFrame:
    """One row per benchmark file that exists: rule, seconds, start and end (from its mtime)."""
    rows = []
    for rel, rule in sorted(files.items()):
        f = ROOT / rel
        if not f.is_file():
            continue
        s = float(pd.read_csv(f, sep="\t")["s"].iloc[0])
        end = f.stat().st_mtime
        rows.append({"rule": rule, "job": rel, "s": s, "start": end - s, "end": end})
    return pd.DataFrame(rows, columns=["rule", "job", "s", "start", "end"])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--run", default=None, help="read results/{run} (default: the config's run)")
    ap.add_argument("--configfile", nargs="*", default=[], help="extra config files, as given to snakemake")
    ap.add_argument("--cores", type=int, default=2)
    args = ap.parse_args(argv)
    if args.cores < 1:
        ap.error("--cores must be >= 1")
    cfg_run = load_config(DEFAULT_CONFIG_PATH, *args.configfile)["run"]
    run = args.run or cfg_run
    bench = ROOT / "results" / run / "benchmarks"
    if not bench.is_dir():
        ap.error(f"no benchmark files: {bench} does not exist (run the study first)")
    prefix, to = f"results/{cfg_run}/", f"results/{run}/"
    files = {to + k[len(prefix):] if k.startswith(prefix) else k: r
             for k, r in expected_benchmarks(args.configfile).items()}
    want = pd.Series(list(files.values())).value_counts()
    df = read_benchmarks(files)
    print(f"study {run!r}: {len(df)} of the workflow's {len(files)} benchmarked jobs finished ({bench})")
    print(f"{'rule':22s} {'done':>9s} {'mean s':>8s} {'max s':>8s} {'sum s':>9s}")
    per_rule = df.groupby("rule").s.agg(["size", "mean", "max", "sum"]).reindex(want.index)
    missing_s, unmeasured = 0.0, []
    for rule, g in per_rule.sort_values("sum", ascending=False, na_position="last").iterrows():
        n_want = int(want[rule])
        if pd.isna(g["sum"]):
            unmeasured.append(rule)
            print(f"{rule:22s} {0:4d}/{n_want:<4d} {'-':>8s} {'-':>8s} {'-':>9s}  (none finished yet)")
            continue
        print(f"{rule:22s} {int(g['size']):4d}/{n_want:<4d} {g['mean']:8.1f} {g['max']:8.1f} {g['sum']:9.0f}")
        missing_s += (n_want - g["size"]) * g["mean"]
    if len(df):
        span = df.end.max() - df.start.min()
        print(f"finished jobs: {df.s.sum():.0f} job-s, wall span {span:.0f} s = {span / 60:.1f} min "
              f"(first start to last end)")
    if len(df) == len(files):
        print("every benchmarked job finished: the span above is the measured study time")
    else:
        rest = missing_s / args.cores
        left_out = f"; not counted: {', '.join(unmeasured)} (no job finished)" if unmeasured else ""
        print(f"missing jobs at the measured means: {missing_s:.0f} job-s, ~{rest / 60:.0f} min more "
              f"on {args.cores} cores (projection: {math.ceil((span + rest) / 60) if len(df) else '?'} min in all"
              f"{left_out})")


if __name__ == "__main__":
    main()
