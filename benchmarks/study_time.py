"""Wall time of a study from Snakemake's benchmark files (``results/{run}/benchmarks/``).

Per rule: jobs finished (of those the config asks for), mean and max seconds per job, job-seconds
in all. Then the wall-clock span of the finished jobs (first start = file mtime - job seconds,
last end = latest mtime) and, while jobs are missing, a projection of the rest at the measured
mean per job spread over ``--cores``.

    python benchmarks/study_time.py [--run default] [--configfile config/config.yaml ...] [--cores 2]
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import pandas as pd

from tiresnow.config import DEFAULT_CONFIG_PATH, load_config

ROOT = Path(__file__).resolve().parent.parent


def expected_jobs(cfg):
    """DEM job counts the config asks for, by rule name."""
    p, t = cfg["plate_test"], cfg["tire_test"]
    deep = 1 if p["control_deep_bed"] else 0
    return {"pack_plate_bed": 1 + deep, "pack_tire_bed": t["repeats"],
            "plate_run": len(p["radii_m"]) * len(p["loads_N"]) + deep,
            "tire_drop": len(t["loads_N"]) * t["repeats"],
            "tire_run": len(t["loads_N"]) * len(t["slips"]) * t["repeats"]}


def read_benchmarks(bench_dir: Path) -> pd.DataFrame:
    rows = []
    for f in sorted(bench_dir.rglob("*.tsv")):
        rel = f.relative_to(bench_dir)
        rule = rel.parts[0] if len(rel.parts) > 1 else rel.stem
        s = float(pd.read_csv(f, sep="\t")["s"].iloc[0])
        end = f.stat().st_mtime
        rows.append({"rule": rule, "job": str(rel), "s": s, "start": end - s, "end": end})
    return pd.DataFrame(rows, columns=["rule", "job", "s", "start", "end"])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--run", default=None, help="results/{run} (default: the config's run)")
    ap.add_argument("--configfile", nargs="*", default=[], help="extra config files, as given to snakemake")
    ap.add_argument("--cores", type=int, default=2)
    args = ap.parse_args(argv)
    if args.cores < 1:
        ap.error("--cores must be >= 1")
    cfg = load_config(DEFAULT_CONFIG_PATH, *args.configfile)
    run = args.run or cfg["run"]
    bench = ROOT / "results" / run / "benchmarks"
    if not bench.is_dir():
        ap.error(f"no benchmark files: {bench} does not exist (run the study first)")
    df = read_benchmarks(bench)
    want = expected_jobs(cfg)
    print(f"study {run!r}: {len(df)} benchmarked jobs in {bench}")
    print(f"{'rule':22s} {'done':>9s} {'mean s':>8s} {'max s':>8s} {'sum s':>9s}")
    missing_s = 0.0
    for rule, g in sorted(df.groupby("rule"), key=lambda kv: -kv[1]["s"].sum()):
        n_want = want.get(rule, len(g))
        print(f"{rule:22s} {len(g):4d}/{n_want:<4d} {g.s.mean():8.1f} {g.s.max():8.1f} {g.s.sum():9.0f}")
        missing_s += max(n_want - len(g), 0) * g.s.mean()
    unmeasured = sorted(set(want) - set(df.rule))
    for rule in unmeasured:
        print(f"{rule:22s} {0:4d}/{want[rule]:<4d} {'-':>8s} {'-':>8s} {'-':>9s}  (none finished yet)")
    if len(df):
        span = df.end.max() - df.start.min()
        print(f"finished jobs: {df.s.sum():.0f} job-s, wall span {span:.0f} s = {span / 60:.1f} min "
              f"(first start to last end)")
    done = all(len(df[df.rule == r]) >= n for r, n in want.items())
    if done:
        print("all DEM jobs finished: the span above is the measured study time")
    else:
        rest = missing_s / args.cores
        left_out = f"; not counted: {', '.join(unmeasured)} (no job finished)" if unmeasured else ""
        print(f"missing DEM jobs at the measured means: {missing_s:.0f} job-s, ~{rest / 60:.0f} min more "
              f"on {args.cores} cores (projection: {math.ceil((span + rest) / 60) if len(df) else '?'} min in all"
              f"{left_out})")


if __name__ == "__main__":
    main()
