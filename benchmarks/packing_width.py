"""A settled bed's packing fraction against its box width, per insertion (``snow.insertion``).

Packs beds of the config's snow, ``--depth`` deep and ``--length`` long, at each ``--widths`` (walls on
both sides), and with ``--half`` also a box of half the first width with a mirror plane at y = 0 (the
half domain of ``tire_test.symmetry: half``), for each seed; prints one JSON line per bed
(packing fraction, grains, bonds, settling time, wall time). A bed's density should not depend on
the box it was packed in beyond the walls' own loosening: this is how docs/domain.md measured that
the lattice's does.

    python benchmarks/packing_width.py --insertion lattice random --widths 0.4 0.3 0.2 --half --seeds 100 101
"""

from __future__ import annotations

import argparse
import json
import sys
import time

from tiresnow.checks import load_config
from tiresnow.config import ConfigError
from tiresnow.dem.packing import pack_bed
from tiresnow.rigs.snow import snow_spec


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--configfile", nargs="*", default=[], help="config files over config/config.yaml")
    ap.add_argument("--insertion", nargs="+", default=["lattice", "random"], choices=["lattice", "random"])
    ap.add_argument("--widths", nargs="+", type=float, default=[0.4, 0.3, 0.2], help="box widths (y) [m]")
    ap.add_argument("--length", type=float, default=1.0, help="box length (x) [m]")
    ap.add_argument("--depth", type=float, default=0.12, help="bed depth [m]")
    ap.add_argument("--half", action="store_true", help="also half the first width with a mirror plane at y = 0")
    ap.add_argument("--seeds", nargs="+", type=int, default=[100, 101])
    a = ap.parse_args(argv)
    try:
        cfg = load_config("config/config.yaml", *a.configfile)
    except ConfigError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    snow = snow_spec(cfg)
    boxes = [(w, ()) for w in a.widths] + ([(a.widths[0] / 2, ("y",))] if a.half else [])
    for insertion in a.insertion:
        for width, mirror in boxes:
            for seed in a.seeds:
                t = time.perf_counter()
                bed = pack_bed((a.length, width), a.depth, snow.particle_radius_m, snow.grain,
                               radius_spread=snow.radius_spread, seed=seed, bond_model=snow.bed_bond,
                               rolling_model=snow.rolling_model, removed_fraction=snow.removed_fraction,
                               n_chunks=cfg["dem"]["threads"], mirror=mirror, insertion=insertion)
                print(json.dumps({"insertion": insertion, "length_m": a.length, "width_m": width,
                                  "mirror": list(mirror), "seed": seed, "packing_fraction": round(bed.packing_fraction(), 5),
                                  "grains": bed.n_particles, "bonds": len(bed.bond_pairs),
                                  "settle_time_s": round(bed.settle_time, 3),
                                  "wall_time_s": round(time.perf_counter() - t, 1)}), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
