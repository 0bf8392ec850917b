"""Domain reductions, measured: mirror walls and a shorter tire bed against the full domain.

The rigs can simulate a quarter of the plate bed (two frictionless mirror walls through the
plate's axis) and half of the tire bed's width (a mirror wall in the tire's mid-plane), and the
default tire bed is 1.0 m long instead of the paper's 2.0 m. This script runs the same test with
and without each reduction and prints the relative change of sinkage and forces, the evidence
docs/domain.md quotes (the mirrors were measured too large a bias and are off by default).

    python benchmarks/domain_check.py tire     # half vs full width; 1.0 m vs 2.0 m bed
    python benchmarks/domain_check.py plate    # quarter vs full plate bed (0.6 m footprint)
"""

from __future__ import annotations

import argparse
import tempfile
import time

import numba

from tiresnow.checks import load_config
from tiresnow.rigs import make_plate_bed, make_tire_bed, run_plate_test, run_tire_test

TIRE_KEYS = ("sinkage_m", "vertical_force_N", "motion_resistance_N", "traction_N", "mu_eq", "net_traction_coefficient",
             "rebound_ratio")  # λ at the fixed bed stations (tiresnow.rigs.measure.station_window)


def _row(label, s, keys, ref=None):
    cells = []
    for k in keys:
        v = s[k]
        rel = "" if ref is None else f" ({(v - ref[k]) / abs(ref[k]) * 100:+.1f} %)"
        cells.append(f"{k}={v:.4g}{rel}")
    print(f"{label:34s} " + "  ".join(cells) + f"  [{s['n_particles']} grains, {s['wall_time_s']:.0f} s]", flush=True)


def tire(load, slip):
    runs = {}
    for label, over, symmetric in (("half width, 1.0 m bed", {"bed_length_m": 1.0, "travel_m": 0.45}, True),
                                   ("full width, 1.0 m bed (default)", {"bed_length_m": 1.0, "travel_m": 0.45}, False),
                                   ("half width, 2.0 m bed (paper)", {"bed_length_m": 2.0, "travel_m": 1.2}, True)):
        cfg = load_config(overrides={"tire_test": over})
        bed = make_tire_bed(cfg, 0, symmetric=symmetric)
        with tempfile.TemporaryDirectory() as d:
            runs[label] = run_tire_test(cfg, bed, load, slip, 0, d, progress=False, symmetric=symmetric)
        _row(label, runs[label], TIRE_KEYS, None if len(runs) == 1 else next(iter(runs.values())))


def plate(radius, load):
    cfg = load_config(overrides={"plate_test": {"bed_length_m": 0.6, "bed_width_m": 0.6}})
    ref = None
    for label, symmetric in (("quarter bed", True), ("full bed (default)", False)):
        bed = make_plate_bed(cfg, symmetric=symmetric)
        with tempfile.TemporaryDirectory() as d:
            s = run_plate_test(cfg, bed, radius, load, d, progress=False, symmetric=symmetric)
        _row(label, s, ("sinkage_m", "contact_force_N"), ref)
        ref = ref or s


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case", choices=["tire", "plate"])
    ap.add_argument("--threads", type=int, default=1)
    args = ap.parse_args(argv)
    numba.set_num_threads(args.threads)
    t = time.perf_counter()
    if args.case == "tire":
        tire(3000.0, 0.05)
    else:
        plate(0.1, 3000.0)
    print(f"wall time {time.perf_counter() - t:.0f} s")


if __name__ == "__main__":
    main()
