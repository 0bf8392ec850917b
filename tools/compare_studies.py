"""Check that two runs of the same study design produced the same DEM results.

    python tools/compare_studies.py results/smoke results/smoke_slurm
    python tools/compare_studies.py --subset results/smoke results/smoke_kill

Compares, run directory by run directory (plate/*/*, tire/*), every ``summary.json`` value except
the wall time, and every ``timeseries.csv`` byte for byte; then the bed files (``beds/*.json``
without their wall time), the plate and tire tables (without their ``run_dir`` column) and the
Bekker fit. Same seeds and the same thread count give bit-identical runs, so "equal" means equal:
a difference is printed with its size and the script exits 1. Exit 0 prints what it compared.
With ``--subset`` the second study may have run only some of the first one's targets: its runs must
be a non-empty subset of the first one's, and only what it has (runs, beds, tables) is compared.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pandas as pd

TIMING_KEYS = {"wall_time_s"}  # how long a run took is not a result


def _runs(root: Path) -> list[Path]:
    return sorted(p.parent.relative_to(root) for p in [*root.glob("plate/*/*/summary.json"),
                                                       *root.glob("tire/*/summary.json")])


def _json(path: Path) -> dict:
    d = {k: v for k, v in json.loads(path.read_text()).items() if k not in TIMING_KEYS}
    if isinstance(d.get("provenance"), dict):  # a recording's size varies by a few bytes between equal runs
        d["provenance"] = {k: v for k, v in d["provenance"].items() if k != "recording_bytes"}
    return d


def _diff_dicts(a: dict, b: dict) -> list[str]:
    out = []
    for k in sorted(set(a) | set(b)):
        if a.get(k) != b.get(k):
            out.append(f"{k}: {a.get(k)!r} != {b.get(k)!r}")
    return out


def compare(a: Path, b: Path, *, timeseries=True, subset=False) -> list[str]:
    problems = []
    runs_a, runs_b = _runs(a), _runs(b)
    if subset:
        if not runs_b:
            problems.append(f"no DEM runs under {b}")
        if not set(runs_b) <= set(runs_a):
            problems.append(f"runs only in {b}: {sorted(set(runs_b) - set(runs_a))}")
        runs_a = [r for r in runs_a if r in set(runs_b)]
    if runs_a != runs_b:
        problems.append(f"run directories differ: only in {a}: {sorted(set(runs_a) - set(runs_b))}, "
                        f"only in {b}: {sorted(set(runs_b) - set(runs_a))}")
    if not runs_a:
        problems.append(f"no DEM runs under {a}")
    for run in sorted(set(runs_a) & set(runs_b)):
        for d in _diff_dicts(_json(a / run / "summary.json"), _json(b / run / "summary.json")):
            problems.append(f"{run}/summary.json {d}")
        if timeseries and (a / run / "timeseries.csv").read_bytes() != (b / run / "timeseries.csv").read_bytes():
            problems.append(f"{run}/timeseries.csv differs")
    for bed in sorted(p.name for p in (b if subset else a).glob("beds/*.json")):
        if not (b / "beds" / bed).is_file():
            problems.append(f"beds/{bed} missing in {b}")
            continue
        for d in _diff_dicts(_json(a / "beds" / bed), _json(b / "beds" / bed)):
            problems.append(f"beds/{bed} {d}")
    for table in ("calibration/plate_runs.csv", "tire/steady_state.csv", "tire/steady_cells.csv"):
        if not (b / table).is_file() and (subset or not (a / table).is_file()):
            continue
        try:
            ta, tb = (pd.read_csv(r / table).drop(columns=["run_dir", *TIMING_KEYS], errors="ignore")
                      for r in (a, b))
            pd.testing.assert_frame_equal(ta, tb, check_exact=True)
        except (FileNotFoundError, AssertionError) as exc:
            problems.append(f"{table}: {str(exc).splitlines()[0] if str(exc) else type(exc).__name__}")
    fa, fb = a / "calibration" / "bekker.json", b / "calibration" / "bekker.json"
    if fb.is_file() or (fa.is_file() and not subset):
        if not (fa.is_file() and fb.is_file()):
            problems.append("calibration/bekker.json missing on one side")
        else:
            for d in _diff_dicts(json.loads(fa.read_text())["fit"], json.loads(fb.read_text())["fit"]):
                problems.append(f"calibration/bekker.json fit {d}")
    return problems


def main(argv=None) -> int:
    args = list(sys.argv[1:] if argv is None else argv)
    timeseries = "--summaries-only" not in args
    subset = "--subset" in args
    args = [x for x in args if x not in ("--summaries-only", "--subset")]
    if len(args) != 2 or not all(Path(x).is_dir() for x in args):
        print("usage: compare_studies.py [--summaries-only] [--subset] RESULTS_A RESULTS_B (two study directories)",
              file=sys.stderr)
        return 2
    a, b = map(Path, args)
    problems = compare(a, b, timeseries=timeseries, subset=subset)
    if problems:
        print(f"FAIL: {a} and {b} differ:\n  " + "\n  ".join(problems[:40]), file=sys.stderr)
        return 1
    n = len(_runs(b))
    what = "summaries and time series" if timeseries else "summaries"
    rest = "its beds (and its tables and Bekker fit where it has them)" if subset else "beds, tables and the Bekker fit"
    print(f"{a} == {b}: {n} DEM runs ({what}), {rest} identical")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
