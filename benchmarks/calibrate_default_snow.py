"""How the default snow was reached: the calibration runs, rerun and printed.

Targets (issue #4): every plate test at rest with sinkage below half the bed depth, monotonic in
load and plate size; tire steady sinkage near the paper's medians (23.4 mm at 3 kN, 31.8 mm at
5 kN, 5 % slip; +-25 %); equivalent friction coefficient in 0.2-0.3. Runs (each at the default
resolution, one thread):

1. plate r = 0.1 m, 1 kN, cohesion only (no bonds)   -> why bonds are needed
2. plate r = 0.1 m, 1 kN and 5 kN, default snow       -> bearing capacity, at rest
3. tire 3 kN and 5 kN at s = 5 %, 3 kN at s = 15 %    -> sinkage and mu_eq against the paper

    python benchmarks/calibrate_default_snow.py [--quick]   (--quick: only 2 and the 3 kN tire)
"""

from __future__ import annotations

import argparse
import tempfile
import time

import numba

from tiresnow.checks import load_config
from tiresnow.rigs import make_plate_bed, make_tire_bed, run_plate_test, run_tire_test

PAPER_MEDIAN_MM = {3000.0: 23.4, 5000.0: 31.8}


def plate_runs(cfg, label, loads):
    bed = make_plate_bed(cfg)
    for load in loads:
        with tempfile.TemporaryDirectory() as d:
            s = run_plate_test(cfg, bed, 0.1, load, d, progress=False)
        print(f"plate  {label:22s} r=0.10 m F={load:5.0f} N: sinkage {s['sinkage_m'] * 1e3:6.1f} mm "
              f"(bed {s['bed_depth_m'] * 1e3:.0f} mm)  at rest: {s['equilibrium']}  bonds broken "
              f"{s['bonds_broken']}/{s['bonds_total']}  [{s['n_particles']} grains, {s['wall_time_s']:.0f} s]",
              flush=True)


def tire_runs(cfg, cells):
    bed = make_tire_bed(cfg, 0)
    for load, slip in cells:
        with tempfile.TemporaryDirectory() as d:
            s = run_tire_test(cfg, bed, load, slip, 0, d, progress=False)
        paper = PAPER_MEDIAN_MM.get(load)
        ref = f" (paper median {paper} mm at 5 %)" if paper and slip == 0.05 else ""
        print(f"tire   Fz={load:5.0f} N s={slip:.2f}: sinkage {s['sinkage_m'] * 1e3:5.1f} mm{ref}  "
              f"mu_eq {s['mu_eq']:.3f}  Fz_DEM {s['vertical_force_N']:.0f} N  Rx {s['motion_resistance_N']:.0f} N  "
              f"lambda {s['rebound_ratio']:.2f}  steady: {s['steady']}  [{s['n_particles']} grains, "
              f"{s['wall_time_s']:.0f} s]", flush=True)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args(argv)
    numba.set_num_threads(1)
    t = time.perf_counter()
    cfg = load_config()
    if not args.quick:
        no_bonds = {"snow": {"bonds": {"enabled": False}, "pressure_sintering": {"pressure_Pa": 0.0}}}
        plate_runs(load_config(overrides=no_bonds), "cohesion only", [1000.0])
    plate_runs(cfg, "default snow", [1000.0] if args.quick else [1000.0, 5000.0])
    cells = [(3000.0, 0.05)] if args.quick else [(3000.0, 0.05), (5000.0, 0.05), (3000.0, 0.15)]
    tire_runs(cfg, cells)
    print(f"wall time {time.perf_counter() - t:.0f} s")


if __name__ == "__main__":
    main()
