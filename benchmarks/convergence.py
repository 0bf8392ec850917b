"""Resolution check: one plate and one tire cell at the default grain radius and a finer one.

Coarse-graining (7 mm grains for the paper's 2 mm) is the study's largest approximation. This
runs the plate test (r = 0.1 m, 3 kN, on a 0.6 m full bed of the default depth) and the tire
cell (3 kN, s = 5 %, default domain) at ``snow.particle_radius_m`` = 7 mm (default) and at a
finer radius (default 6 mm: 1.6x the grains), and prints each result and the relative change.

    python benchmarks/convergence.py [--fine 0.006] [--only plate|tire]
"""

from __future__ import annotations

import argparse
import tempfile
import time

import numba

from tiresnow.config import load_config
from tiresnow.rigs import make_plate_bed, make_tire_bed, run_plate_test, run_tire_test


def _report(kind, radius, s, keys, ref):
    cells = []
    for k in keys:
        rel = "" if ref is None else f" ({(s[k] - ref[k]) / abs(ref[k]) * 100:+.1f} %)"
        cells.append(f"{k}={s[k]:.4g}{rel}")
    print(f"{kind} grain r={radius * 1e3:.1f} mm: " + "  ".join(cells)
          + f"  [{s['n_particles']} grains, dt {s['dt_s']:.2e} s, {s['wall_time_s']:.0f} s]", flush=True)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fine", type=float, default=0.006, help="finer grain radius [m] (default 0.006)")
    ap.add_argument("--only", choices=["plate", "tire"])
    args = ap.parse_args(argv)
    if not 0 < args.fine < 0.007:
        ap.error("--fine must be in (0, 0.007) m")
    numba.set_num_threads(1)
    t0 = time.perf_counter()
    for kind in ("plate", "tire"):
        if args.only and kind != args.only:
            continue
        ref = None
        for radius in (0.007, args.fine):
            over = {"snow": {"particle_radius_m": radius}}
            if kind == "plate":
                over["plate_test"] = {"bed_length_m": 0.6, "bed_width_m": 0.6}
            cfg = load_config(overrides=over)
            with tempfile.TemporaryDirectory() as d:
                if kind == "plate":
                    s = run_plate_test(cfg, make_plate_bed(cfg), 0.1, 3000.0, d, progress=False)
                    keys = ("sinkage_m", "contact_force_N")
                else:
                    s = run_tire_test(cfg, make_tire_bed(cfg, 0), 3000.0, 0.05, 0, d, progress=False)
                    keys = ("sinkage_m", "vertical_force_N", "motion_resistance_N", "traction_N", "mu_eq")
            _report(kind, radius, s, keys, ref)
            ref = ref or s
    print(f"wall time {time.perf_counter() - t0:.0f} s")


if __name__ == "__main__":
    main()
