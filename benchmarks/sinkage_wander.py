"""A tire run's sinkage along the track: its wander, and how often the rig's drift test passes
depending on where its window falls (``tiresnow.rigs.measure.along_track_wander``).

Reads each run directory's ``timeseries.csv`` and ``summary.json`` (a ``tire_run`` of the
workflow, or ``benchmarks/snow_scan.py --runs-dir``), takes the stretch from ``--from`` metres of
drive on (metres from where the tire was dropped: it does not move along the bed before the
drive), and prints per run: the stretch, the mean sinkage, its SD about the mean and about the
stretch's least-squares line, that line's change, 0.1 m bin means, and for each ``--window`` the
number of window positions (every ``--step`` metres), the share that pass the drift test at the
run's own tolerance (``sinkage_drift_tolerance_m``), and the median and largest drift.

    python benchmarks/sinkage_wander.py RUN_DIR [RUN_DIR ...] [--from 0.1] [--window 0.3 ...]
        [--step 0.01]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from tiresnow.rigs.measure import along_track_wander


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", type=Path, help="run directories (timeseries.csv, summary.json)")
    ap.add_argument("--from", dest="x_from", type=float, default=0.1, help="metres of drive before the stretch")
    ap.add_argument("--window", type=float, action="append", help="window length [m] (default 0.3; repeatable)")
    ap.add_argument("--step", type=float, default=0.01, help="window positions every STEP metres (default 0.01)")
    args = ap.parse_args(argv)
    windows = args.window or [0.3]
    if args.x_from < 0 or args.step <= 0 or any(w <= 0 for w in windows):
        ap.error("--from must be >= 0 m, --step and --window > 0 m")
    for run in args.runs:
        ts_path, sm_path = run / "timeseries.csv", run / "summary.json"
        if not ts_path.is_file() or not sm_path.is_file():
            sys.exit(f"{run}: not a run directory (needs timeseries.csv and summary.json)")
        ts = pd.read_csv(ts_path)
        summary = json.loads(sm_path.read_text())
        if "sinkage_m" not in ts or "x_m" not in ts or "sinkage_drift_tolerance_m" not in summary:
            sys.exit(f"{run}: not a tire run (needs x_m, sinkage_m and sinkage_drift_tolerance_m)")
        x = ts["x_m"].to_numpy()
        d = x - x[0]  # metres of drive
        z = ts["sinkage_m"].to_numpy()
        tol = summary["sinkage_drift_tolerance_m"]
        sel = d >= args.x_from
        span = d[sel]
        if len(span) == 0:
            sys.exit(f"{run}: no samples past --from {args.x_from:g} m of drive")
        in_bin = [(span >= b) & (span < b + 0.1) for b in np.arange(args.x_from, span.max() + 1e-9, 0.1)]
        means = [np.nanmean(z[sel][b]) for b in in_bin if b.any()]
        print(f"{run}: load {summary.get('load_N', float('nan')):g} N, slip {summary.get('slip', float('nan')):g}, "
              f"drive {args.x_from:.2f}-{span.max():.2f} m ({len(span)} samples), drift tolerance {tol * 1e3:.2f} mm; "
              f"the rig: steady {summary.get('steady')}, h0 {summary.get('sinkage_m', float('nan')) * 1e3:.1f} mm")
        print("  0.1 m bins [mm]: " + " ".join(f"{m * 1e3:.1f}" for m in means))
        for w in windows:
            try:
                r = along_track_wander(d[sel], z[sel], x_from=args.x_from, window=w, drift_tolerance=tol,
                                       step=args.step)
            except ValueError as err:
                print(f"  window {w:g} m: {err}")
                continue
            print(f"  window {w:.2f} m: mean {r['mean'] * 1e3:.2f} mm, SD {r['sd'] * 1e3:.2f} mm (about the line "
                  f"{r['residual_sd'] * 1e3:.2f} mm), "
                  f"trend {r['trend'] * 1e3:+.2f} mm; {r['windows']} windows, drift test passes on "
                  f"{r['pass_fraction'] * 100:.0f} %, median drift {r['median_drift'] * 1e3:.2f} mm, "
                  f"largest {r['max_drift'] * 1e3:.2f} mm", flush=True)


if __name__ == "__main__":
    main()
