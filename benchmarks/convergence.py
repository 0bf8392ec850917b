"""Resolution check: one plate and one tire cell at the default grain radius and a finer one.

Coarse-graining (7 mm grains for the paper's 2 mm) is the study's largest approximation. This
runs the plate test (r = 0.1 m, 3 kN, on a 0.6 m full bed of the default depth) and the tire
cell (3 kN, s = 5 %, default domain) at ``snow.particle_radius_m`` = 7 mm (default) and at a
finer radius (default 6 mm: 1.6x the grains), and prints each result and the relative change.

Every snow parameter is intensive (bond, base and sintering strengths and moduli in Pa, bond and
neck radii and gaps as fractions of the grain radius, cohesion as an energy density), so a bond's
force scales with d^2 and its stiffness with d: the coarse-graining laws hold by construction and
only the grain radius is changed. ``--configfile`` runs a preset (e.g. a compacting snow);
``--beds K`` repeats each resolution on K beds (seeds seed + k) and prints the means, their SDs and
the change of the means with its standard error, for a snow whose bed-to-bed spread is not small
against the change being measured. ``--jobs J`` runs the (resolution, bed) runs in J worker
processes (spawned, one numba thread each: the same runs, sharing J cores).

    python benchmarks/convergence.py [--fine 0.006] [--only plate|tire] [--configfile F ...]
        [--beds K] [--plate-load N] [--tire-load N] [--jobs J]
"""

from __future__ import annotations

import argparse
import concurrent.futures
import math
import multiprocessing
import tempfile
import time

import numba
import numpy as np

from tiresnow.config import DEFAULT_CONFIG_PATH
from tiresnow.checks import load_config
from tiresnow.rigs import make_plate_bed, make_tire_bed, run_plate_test, run_tire_test

KEYS = {"plate": ("sinkage_m", "contact_force_N"),
        "tire": ("sinkage_m", "vertical_force_N", "motion_resistance_N", "traction_N", "mu_eq")}


def _report(kind, radius, s, keys, ref):
    cells = []
    for k in keys:
        rel = "" if ref is None else f" ({(s[k] - ref[k]) / abs(ref[k]) * 100:+.1f} %)"
        cells.append(f"{k}={s[k]:.4g}{rel}")
    print(f"{kind} grain r={radius * 1e3:.1f} mm bed {s['seed']}: " + "  ".join(cells)
          + f"  [{s['n_particles']} grains, dt {s['dt_s']:.2e} s, {s['wall_time_s']:.0f} s]", flush=True)


def _change(kind, coarse, fine, keys):
    """Means over beds at each resolution and the change of the means with its standard error."""
    for k in keys:
        a = np.array([s[k] for s in coarse], float)
        b = np.array([s[k] for s in fine], float)
        sd = [float(np.std(x, ddof=1)) if len(x) > 1 else math.nan for x in (a, b)]
        rel = (b.mean() - a.mean()) / abs(a.mean())
        se = math.sqrt(sd[0] ** 2 / len(a) + sd[1] ** 2 / len(b)) / abs(a.mean())
        print(f"{kind} {k}: coarse {a.mean():.4g} (SD {sd[0]:.2g}, {len(a)} beds)  fine {b.mean():.4g} "
              f"(SD {sd[1]:.2g})  change {rel * 100:+.1f} % (SE {se * 100:.1f} %)", flush=True)


def run_one(kind, cfg, k, load_N):
    """One run of ``kind`` on bed ``k`` (a fresh packing, seed + k) at ``load_N``; its summary."""
    with tempfile.TemporaryDirectory() as d:
        if kind == "plate":
            return run_plate_test(cfg, make_plate_bed(cfg, repeat=k), 0.1, load_N, d, progress=False)
        return run_tire_test(cfg, make_tire_bed(cfg, k), load_N, 0.05, k, d, progress=False)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fine", type=float, default=0.006, help="finer grain radius [m] (default 0.006)")
    ap.add_argument("--only", choices=["plate", "tire"])
    ap.add_argument("--configfile", action="append", default=[], help="YAML merged over config/config.yaml")
    ap.add_argument("--beds", type=int, default=1, help="beds per resolution (default 1)")
    ap.add_argument("--plate-load", type=float, default=3000.0, help="plate load [N] (default 3000)")
    ap.add_argument("--tire-load", type=float, default=3000.0, help="tire load [N] (default 3000)")
    ap.add_argument("--jobs", type=int, default=1, help="worker processes (default 1: in this process)")
    args = ap.parse_args(argv)
    coarse = load_config(DEFAULT_CONFIG_PATH, *args.configfile)["snow"]["particle_radius_m"]
    if not 0 < args.fine < coarse:
        ap.error(f"--fine must be in (0, {coarse}) m, below the configured grain radius")
    if not 1 <= args.beds <= 15:
        ap.error("--beds must be in [1, 15]")
    if not 1 <= args.jobs <= 16:
        ap.error("--jobs must be in [1, 16]")
    for name in ("plate_load", "tire_load"):
        if not 0 < getattr(args, name) <= 2e4:
            ap.error(f"--{name.replace('_', '-')} must be in (0, 20000] N")
    numba.set_num_threads(1)
    t0 = time.perf_counter()
    pool = (concurrent.futures.ProcessPoolExecutor(args.jobs, mp_context=multiprocessing.get_context("spawn"),
                                                   initializer=numba.set_num_threads, initargs=(1,))
            if args.jobs > 1 else None)
    for kind in ("plate", "tire"):
        if args.only and kind != args.only:
            continue
        load = args.plate_load if kind == "plate" else args.tire_load
        grid = [(radius, k) for radius in (coarse, args.fine) for k in range(args.beds)]
        cfgs = {}
        for radius in (coarse, args.fine):
            over = {"snow": {"particle_radius_m": radius}}
            if kind == "plate":
                over["plate_test"] = {"bed_length_m": 0.6, "bed_width_m": 0.6}
            cfgs[radius] = load_config(DEFAULT_CONFIG_PATH, *args.configfile, overrides=over)
        jobs = [(kind, cfgs[radius], k, load) for radius, k in grid]
        results = pool.map(run_one, *zip(*jobs)) if pool else (run_one(*j) for j in jobs)
        ref, runs = None, {}
        for (radius, _), s in zip(grid, results):  # in grid order, each printed as it completes
            _report(kind, radius, s, KEYS[kind], ref if args.beds == 1 else None)
            runs.setdefault(radius, []).append(s)
            ref = ref or s
        if args.beds > 1:
            _change(kind, runs[coarse], runs[args.fine], KEYS[kind])
    if pool:
        pool.shutdown()
    print(f"wall time {time.perf_counter() - t0:.0f} s")


if __name__ == "__main__":
    main()
