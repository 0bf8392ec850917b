"""Sleeping grains, measured: each tire and plate cell with every grain awake and with ``dem.sleep``.

Prints, per cell, every numeric summary quantity of the all-awake run, its relative change with
sleeping grains on, the mean fraction of grain-steps asleep and of pair evaluations skipped (what
the engine saves), and the wall and CPU times of both runs (one thread each, awake and asleep
alternating in the same process: on a shared machine only their ratio means anything, and the
process's CPU time less disturbed by other work than the wall clock). The bed is packed once per cell kind and shared by both runs.

    python benchmarks/sleep_check.py tire 3000:0.05 5000:0.15     # load [N] : slip
    python benchmarks/sleep_check.py plate 0.1:5000 0.2:5000      # radius [m] : load [N]
    python benchmarks/sleep_check.py tire 3000:0.05 --config config/test/smoke.yaml
    python benchmarks/sleep_check.py plate 0.1:5000 --bed results/repeat0/beds/plate_standard.npz

Sleep criterion: the config's ``dem.sleep`` keys (``enabled`` forced on for the second run).
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time

import numba

from tiresnow.config import DEFAULT_CONFIG_PATH
from tiresnow.checks import load_config
from tiresnow.dem.packing import load_bed
from tiresnow.rigs import make_plate_bed, make_tire_bed, run_plate_test, run_tire_test
from tiresnow.rigs.base import with_base

SKIP = ("wall_time_s", "seed", "n_particles", "dt_s", "sim_time_s", "bed_depth_m", "load_N", "slip",
        "radius_m", "asleep_fraction", "asleep_pair_fraction", "cpu_s")


def _compare(label, awake, dozing):
    print(f"== {label}: asleep {dozing['asleep_fraction'] * 100:.1f} % of grain-steps, "
          f"{dozing.get('asleep_pair_fraction', float('nan')) * 100:.1f} % of pair-steps skipped; wall "
          f"{awake['wall_time_s']:.0f} s awake, {dozing['wall_time_s']:.0f} s with sleep "
          f"(ratio {dozing['wall_time_s'] / awake['wall_time_s']:.2f}); CPU {awake['cpu_s']:.0f} s / "
          f"{dozing['cpu_s']:.0f} s (ratio {dozing['cpu_s'] / awake['cpu_s']:.2f})", flush=True)
    worst = 0.0
    for k, v in awake.items():
        if k in SKIP or isinstance(v, bool) or not isinstance(v, (int, float)) or k not in dozing:
            continue
        w = dozing[k]
        rel = (w - v) / abs(v) * 100 if v else float("nan")
        if v and not k.endswith("_std") and "_std_" not in k:
            worst = max(worst, abs(rel))
        print(f"   {k:40s} {v:14.6g} -> {w:14.6g}  ({rel:+.2f} %)")
    print(f"   largest |change| of a non-SD quantity: {worst:.2f} %", flush=True)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("rig", choices=["tire", "plate"])
    ap.add_argument("cells", nargs="+", help="tire: LOAD:SLIP; plate: RADIUS:LOAD")
    ap.add_argument("--config", action="append", default=[], help="YAML merged over config/config.yaml")
    ap.add_argument("--json", help="write both summaries of every cell here")
    ap.add_argument("--bed", help="a bed saved by the study (results/{run}/beds/*.npz) instead of packing one")
    args = ap.parse_args(argv)
    numba.set_num_threads(1)
    paths = [DEFAULT_CONFIG_PATH] + args.config
    awake_cfg = load_config(*paths, overrides={"dem": {"sleep": {"enabled": False}}, "recording": {"enabled": False}})
    sleep_cfg = load_config(*paths, overrides={"dem": {"sleep": {"enabled": True}}, "recording": {"enabled": False}})
    print("sleep criterion:", json.dumps(sleep_cfg["dem"]["sleep"]), flush=True)
    if args.bed:  # the same grains as the study's; the base is applied when the rig builds its run
        bed = with_base(load_bed(args.bed), awake_cfg)
    else:
        bed = make_tire_bed(awake_cfg, 0) if args.rig == "tire" else make_plate_bed(awake_cfg)
    print(f"bed: {bed.n_particles} grains, base {bed.base}", flush=True)
    out = {}
    for cell in args.cells:
        a, b = (float(x) for x in cell.split(":"))
        res = []
        for cfg in (awake_cfg, sleep_cfg):
            with tempfile.TemporaryDirectory() as d:
                cpu0 = time.process_time()
                if args.rig == "tire":
                    res.append(run_tire_test(cfg, bed, a, b, 0, d, progress=False))
                else:
                    res.append(run_plate_test(cfg, bed, a, b, d, progress=False))
                res[-1]["cpu_s"] = time.process_time() - cpu0
        label = f"tire {a:.0f} N, s = {b:g}" if args.rig == "tire" else f"plate r = {a:g} m, {b:.0f} N"
        _compare(label, *res)
        out[cell] = res
        if args.json:
            with open(args.json, "w") as fh:
                json.dump(out, fh, indent=1)


if __name__ == "__main__":
    main()
