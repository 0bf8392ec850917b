"""Ending a tire run once its steady window is complete, measured on finished runs' time series.

For each tire run under ``RESULTS/tire/*/`` (its ``timeseries.csv`` and ``summary.json``) this
replays the run's own steady detection (:func:`tiresnow.rigs.measure.detect_steady`, the run's
tolerance and window) on the series cut at each probe sample T in turn, as a run that checks after
every sample would, and stops at the first T where a steady window is found. It prints the drive
steps that such an early end would skip, and each window quantity's mean over the early window
[t_s(T), T] against the full run's [t_s, t_end] (relative change, and in units of the within-window
SD / sqrt(samples)). It also prints the λ / densification station span (x_hi - x_lo,
:func:`~tiresnow.rigs.measure.station_window`) both ways; the rut itself needs the bed at T,
which a time series does not hold, so λ and the track densities are not recomputed here.

    python benchmarks/early_end_check.py results/repeat0 [--config config/config.yaml]
"""

from __future__ import annotations

import argparse
import glob
import json
import math
from pathlib import Path

import numpy as np

from tiresnow.config import DEFAULT_CONFIG_PATH
from tiresnow.checks import load_config
from tiresnow.rigs.measure import detect_steady, steady_drift_tolerance
from tiresnow.rigs.tire import RAMP_S

QUANTITIES = ("sinkage_m", "vertical_force_N", "motion_resistance_N", "traction_N", "longitudinal_force_N",
              "torque_Nm", "mu_eq", "net_traction_coefficient", "support_force_N")


def _steady(cols, t, load_N, grain, upto):
    """The run's steady start on the series cut after sample ``upto`` (None: not steady there)."""
    time = cols["time_s"][: upto + 1]
    z = cols["sinkage_m"][: upto + 1]
    drive_start = t["drop_time_s"] + RAMP_S
    sel = time >= drive_start
    mean_z = float(np.nanmean(z[sel])) if sel.any() else 0.0
    tol = steady_drift_tolerance(mean_z, grain, fraction=t["steady_drift_fraction"],
                                 grain_fraction=t["steady_drift_grain_fraction"])
    return detect_steady(time, z, load_N, start=drive_start + 0.02, min_window=t["steady_window_s"],
                         drift_tolerance=tol, mean_signal=cols["vertical_force_N"][: upto + 1])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", help="a study's results/{run} folder")
    ap.add_argument("--config", default=str(DEFAULT_CONFIG_PATH))
    args = ap.parse_args(argv)
    cfg = load_config(args.config)
    t, grain = cfg["tire_test"], cfg["snow"]["particle_radius_m"]
    worst = {q: 0.0 for q in QUANTITIES}
    saved = []
    for d in sorted(glob.glob(str(Path(args.results) / "tire" / "*" / "summary.json"))):
        s = json.load(open(d))
        data = np.genfromtxt(Path(d).with_name("timeseries.csv"), delimiter=",", names=True)
        cols = {k: np.asarray(data[k], float) for k in data.dtype.names}
        time = cols["time_s"]
        n = len(time)
        ts_full = _steady(cols, t, s["load_N"], grain, n - 1)
        early = next(((k, ts) for k in range(n) if (ts := _steady(cols, t, s["load_N"], grain, k)) is not None), None)
        name = Path(d).parent.name
        if ts_full is None or early is None:
            print(f"{name}: not steady (full {ts_full}, early {early})")
            continue
        k, ts = early
        drive0 = t["drop_time_s"]
        skip = (time[-1] - time[k]) / (time[-1] - drive0)
        saved.append(skip)
        r = s["radius_m"]
        span = []
        for a, b in ((ts_full, n - 1), (ts, k)):
            h0 = float(np.mean(cols["sinkage_m"][(time >= a) & (np.arange(n) <= b)]))
            front = math.sqrt(max(2 * r * h0 - h0 * h0, 0.0))
            span.append(float(np.interp(time[b], time, cols["x_m"]) - np.interp(a, time, cols["x_m"]) - 2 * front))
        print(f"{name}: steady from {ts_full:.4f} s (full, end {time[-1]:.4f} s) / {ts:.4f} s (early end at "
              f"{time[k]:.4f} s): {skip * 100:.1f} % of the drive's steps skipped; station span "
              f"{span[0] * 1000:.0f} -> {span[1] * 1000:.0f} mm")
        full_w = time >= ts_full
        early_w = (time >= ts) & (np.arange(n) <= k)
        for q in QUANTITIES:
            a, b = cols[q][full_w], cols[q][early_w]
            ma, mb = float(np.nanmean(a)), float(np.nanmean(b))
            rel = (mb - ma) / abs(ma) * 100
            sem = float(np.nanstd(a, ddof=1)) / math.sqrt(full_w.sum())
            worst[q] = max(worst[q], abs(rel))
            print(f"   {q:28s} {ma:12.6g} -> {mb:12.6g} ({rel:+.2f} %, {(mb - ma) / sem:+.1f} SEM)")
    if saved:
        print(f"drive steps skipped: {min(saved) * 100:.1f}-{max(saved) * 100:.1f} % (mean {np.mean(saved) * 100:.1f} %)")
        print("largest |change| per quantity: " + ", ".join(f"{q} {v:.2f} %" for q, v in worst.items()))


if __name__ == "__main__":
    main()
