"""Memory per particle of a default tire run (``Simulation.memory_bytes``), with its largest parts.

Builds the tire run of one cell on a bed (a saved study bed, or repeat 0 packed here), runs it for
``--steps`` steps (the lists, histories and buffers then exist) and prints the bytes per particle
(every sphere: grains and a frozen base's anchors) and the arrays that hold them.

    python benchmarks/tire_memory.py --bed results/repeat0/beds/tire_rep0.npz
    python benchmarks/tire_memory.py --bed results/repeat0/beds/tire_rep0.npz --steps 8000  # loaded, driven
"""

from __future__ import annotations

import argparse

import numba

from tiresnow.config import DEFAULT_CONFIG_PATH
from tiresnow.checks import load_config
from tiresnow.dem.packing import load_bed
from tiresnow.rigs import make_tire_bed
from tiresnow.rigs.base import with_base
from tiresnow.rigs.tire import build_tire_simulation


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bed", help="a saved tire bed (results/{run}/beds/tire_rep0.npz); default: pack repeat 0")
    ap.add_argument("--config", action="append", default=[], help="YAML merged over config/config.yaml")
    ap.add_argument("--load", type=float, default=3000.0, help="[N]")
    ap.add_argument("--slip", type=float, default=0.05)
    ap.add_argument("--steps", type=int, default=10)
    args = ap.parse_args(argv)
    if args.steps < 1:
        ap.error("--steps must be >= 1")
    numba.set_num_threads(1)
    cfg = load_config(DEFAULT_CONFIG_PATH, *args.config, overrides={"recording": {"enabled": False}})
    bed = with_base(load_bed(args.bed), cfg) if args.bed else make_tire_bed(cfg, 0)
    sim, _, _ = build_tire_simulation(cfg, bed, args.load, args.slip)
    sim.run_steps(args.steps)
    n = sim.n_particles
    parts = {k: getattr(sim, k).nbytes for k in ("positions", "velocities", "angular_velocities", "forces",
                                                  "torques", "radii", "masses", "materials_index", "fixed",
                                                  "asleep", "quiet", "bonds_ij", "bonds_par", "bonds_state",
                                                  "bonds_broken")}
    total = sim.memory_bytes()
    print(f"{n} spheres ({int(sim.fixed.sum())} fixed), {len(sim.bonds_broken)} bonds, "
          f"{sim.neighbor_count()} pair-list entries after {sim.step_count} steps")
    print(f"memory: {total / n:.1f} B/particle ({total / 2**20:.1f} MiB)")
    for k, v in sorted(parts.items(), key=lambda kv: -kv[1])[:8]:
        print(f"   {k:20s} {v / n:7.1f} B/particle")
    print(f"   {'lists, buffers, rest':20s} {(total - sum(parts.values())) / n:7.1f} B/particle")


if __name__ == "__main__":
    main()
