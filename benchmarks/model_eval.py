"""Evaluations per second of the improved model's numba fast path (forward and inverse).

    python benchmarks/model_eval.py [--n 200000] [--repeat 5]

Targets (issue 3): >= 1e5 forward and >= 2e4 inverse evaluations per second per core, i.e. a 1 kHz
traction controller with 100x headroom. Prints the best of ``--repeat`` timings for the batched
kernels (the loop runs inside numba, one core) and for scalar calls from Python (dispatch included),
plus the scipy reference for scale. Inputs span the study: Fz 3-5 kN, λ in [0, 1], 205/55R16.
"""

from __future__ import annotations

import argparse
import os
import platform
import time

import numpy as np

from tiresnow.terramechanics import (
    BekkerParams,
    improved_forces,
    improved_forces_batch,
    improved_forces_fast,
    improved_sinkage_batch,
    improved_sinkage_fast,
    parse_tire_size,
)
from tiresnow.terramechanics.fast import QUADRATURE_ORDER


def _cpu_name() -> str:
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def _best(fn, repeat):
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=200_000, help="evaluations per timing")
    ap.add_argument("--repeat", type=int, default=5, help="timings; the best is reported")
    args = ap.parse_args(argv)

    tire = parse_tire_size("205/55R16")
    r, b = tire.unloaded_radius, tire.width
    soil = BekkerParams(k_c=1.0e6, k_phi=1.56e7, n=1.2)  # illustrative, ~25 mm at 4 kN
    p = (soil.k_c, soil.k_phi, soil.n, r, b)
    rng = np.random.default_rng(0)
    lam = rng.uniform(0.0, 1.0, args.n)
    load = rng.uniform(3000.0, 5000.0, args.n)
    h0 = improved_sinkage_batch(load, lam, *p)  # also compiles
    improved_forces_batch(h0[:10], lam[:10], *p)
    improved_forces_fast(0.02, 0.5, *p)
    improved_sinkage_fast(4000.0, 0.5, *p)

    rows = []
    t = _best(lambda: improved_forces_batch(h0, lam, *p), args.repeat)
    rows.append(("forward, batched (numba loop)", args.n / t, 1e5))
    t = _best(lambda: improved_sinkage_batch(load, lam, *p), args.repeat)
    rows.append(("inverse, batched (numba loop)", args.n / t, 2e4))
    m = min(args.n, 50_000)
    hl, ll, fl = h0[:m].tolist(), lam[:m].tolist(), load[:m].tolist()

    def scalar_forward():
        for x, y in zip(hl, ll):
            improved_forces_fast(x, y, *p)

    def scalar_inverse():
        for x, y in zip(fl, ll):
            improved_sinkage_fast(x, y, *p)

    rows.append(("forward, scalar call from Python", m / _best(scalar_forward, args.repeat), 1e5))
    rows.append(("inverse, scalar call from Python", m / _best(scalar_inverse, args.repeat), 2e4))
    k = 200
    t = _best(lambda: [improved_forces(x, y, r, b, soil) for x, y in zip(hl[:k], ll[:k])], 2)
    rows.append(("forward, scipy reference (quad)", k / t, None))

    print(f"tiresnow improved-model evaluation rate ({QUADRATURE_ORDER}-point Gauss-Legendre, one core)")
    print(f"machine: {_cpu_name()}, {os.cpu_count()} logical CPUs, "
          f"Python {platform.python_version()}")
    print(f"{'case':36s} {'evals/s':>12s}  target")
    for name, rate, target in rows:
        mark = "" if target is None else (f">= {target:.0e} " + ("ok" if rate >= target else "MISSED"))
        print(f"{name:36s} {rate:12.3e}  {mark}")
    print(f"inverse checks: max |h0 - h0(Fz(h0))|/h0 = "
          f"{np.max(np.abs(improved_sinkage_batch(improved_forces_batch(h0, lam, *p)[0], lam, *p) / h0 - 1)):.1e}")


if __name__ == "__main__":
    main()
