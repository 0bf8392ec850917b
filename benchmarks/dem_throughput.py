"""DEM throughput: particle-steps per second on a settled ~9 300-sphere bed, 1 and 2 threads.

Case (issue #2): r = 4.5-5.5 mm, E = 100 MPa, nu = 0.3, rho = 600 kg/m^3, e = 0.3, mu = 0.5,
rolling friction 0.1 (CDT), SJKR cohesion on, in a 0.3 x 0.3 m box ~0.1 m deep, dt = 1e-5 s,
skin 1 mm. Case "rest": the bed at rest; case "plate": a 0.1 m disk pushed into it at 0.2 m/s
(lists are rebuilt as it moves). Also prints the JIT compile time (fresh cache) and the cached
start-up time (second process), and the memory per particle.

Run: python benchmarks/dem_throughput.py [--steps 2000] [--quick]
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

OUT = Path(__file__).resolve().parent / "out"
COHESION = 2.0e4  # J/m^3


def material():
    import tiresnow.dem as dem

    return dem.Material(young_modulus=1e8, poisson_ratio=0.3, density=600.0, restitution=0.3,
                        friction=0.5, rolling_friction=0.1, cohesion_energy_density=COHESION)


def bed(quick=False):
    from tiresnow.dem.packing import load_bed, pack_bed

    size, depth = ((0.15, 0.15), 0.05) if quick else ((0.3, 0.3), 0.1)
    path = OUT / f"bench_bed_{size[0]:.2f}_{depth:.2f}.npz"
    if path.exists():
        return load_bed(path)
    OUT.mkdir(exist_ok=True)
    t = time.perf_counter()
    b = pack_bed(size, depth, 0.005, material(), radius_spread=0.1, seed=1)
    print(f"packed {b.n_particles} spheres in {time.perf_counter() - t:.1f} s wall "
          f"(packing fraction {b.packing_fraction():.3f})", flush=True)
    b.save(path)
    return b


def make_sim(b, threads, plate=False):
    import numba

    import tiresnow.dem as dem

    numba.set_num_threads(threads)
    sim = dem.Simulation([material()], dt=1e-5, skin=1e-3, rolling_model="cdt", n_chunks=threads,
                         domain=((-0.1, -0.1, -0.1), (b.size[0] + 0.1, b.size[1] + 0.1, 0.4)))
    b.add_to(sim)
    if plate:
        sim.add_body(dem.disk(0.05, 0.02, position=(b.size[0] / 2, b.size[1] / 2, b.surface_height + 0.0101),
                              velocity=(0, 0, -0.2, 0, 0, 0)))
    return sim


def throughput(b, threads, steps, plate=False):
    sim = make_sim(b, threads, plate)
    sim.run_steps(50)  # compile (or load) and fill the lists
    r0 = sim.n_rebuilds
    t = time.perf_counter()
    sim.run_steps(steps)
    wall = time.perf_counter() - t
    return sim.n_particles * steps / wall, sim.n_rebuilds - r0, sim


def startup(cache_dir, quick):
    """Seconds from a fresh interpreter to the first completed step (compiles when the cache is empty)."""
    code = ("import time; t=time.perf_counter(); import sys; sys.path.insert(0, %r); "
            "import dem_throughput as d; b=d.bed(%r); s=d.make_sim(b, 1); s.run_steps(1); "
            "print(time.perf_counter()-t)") % (str(Path(__file__).parent), quick)
    env = dict(os.environ, NUMBA_CACHE_DIR=cache_dir)
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    return float(out.stdout.strip().splitlines()[-1])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=2000, help="timed steps per case (default 2000)")
    ap.add_argument("--quick", action="store_true", help="a 4x smaller bed (smoke run)")
    ap.add_argument("--no-startup", action="store_true", help="skip the compile/start-up timing")
    args = ap.parse_args(argv)
    if args.steps < 1:
        ap.error("--steps must be >= 1")
    b = bed(args.quick)
    print(f"bed: {b.n_particles} spheres, {b.size[0]} x {b.size[1]} m, surface {b.surface_height * 1e3:.1f} mm, "
          f"packing fraction {b.packing_fraction():.3f}")
    if not args.no_startup:
        with tempfile.TemporaryDirectory() as cache:
            print(f"JIT compile + first step (empty cache): {startup(cache, args.quick):.1f} s")
            print(f"cached start-up + first step:          {startup(cache, args.quick):.1f} s")
    for case in ("rest", "plate"):
        for threads in (1, 2):
            rate, rebuilds, sim = throughput(b, threads, args.steps, plate=case == "plate")
            print(f"{case:5s} threads={threads}: {rate:.3g} particle-steps/s  "
                  f"({rebuilds} list rebuilds in {args.steps} steps)", flush=True)
    print(f"memory: {sim.memory_bytes() / sim.n_particles:.0f} B/particle "
          f"({sim.neighbor_count() / sim.n_particles:.2f} pair-list entries per particle)")


if __name__ == "__main__":
    main()
