"""The bed's base, measured: the same beds on several bases (``snow.base.kind``), tire and plate cells.

Each bed is packed once (on the frictional floor, as every bed is) and run on each base in turn
(:func:`tiresnow.rigs.base.with_base`), so the bases are compared on the same grains. One JSON line
per run (the rig's whole summary plus ``cell``, ``base_kind``, ``bed``) is appended to ``--out``;
``--table`` prints the side-by-side table of docs/notes/calibration.md section 7 from such a file,
``--beds`` the same over several beds: per cell and base the mean and range over the beds, and the
paired change of each base against the frictional floor (bed by bed, the same grains).

    python benchmarks/base_compare.py --bases frictional frozen --repeat 0 \\
        --tire 3000:0.05 --tire 5000:0.05 --plate 0.1:5000 --out base_compare.jsonl
    python benchmarks/base_compare.py --table base_compare.jsonl

One thread per run (``numba.set_num_threads(1)``), one run at a time.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import tempfile
import time
from collections import defaultdict

import numba

from tiresnow.config import ConfigError, merge
from tiresnow.checks import check_fidelity, load_config
from tiresnow.rigs import make_plate_bed, make_tire_bed, run_plate_test, run_tire_test
from tiresnow.rigs.base import KINDS, with_base

from snow_scan import parse_pair  # (benchmarks/: the script's own folder is on sys.path)

TIRE_KEYS = ("sinkage_m", "mu_eq", "net_traction_coefficient", "motion_resistance_N", "traction_N",
             "longitudinal_force_N", "torque_Nm", "vertical_force_N", "support_force_N", "rebound_ratio",
             "h1_m", "sinkage_drift_m", "steady", "bottom_slip_behind_m", "bottom_slip_ahead_m",
             "far_speed_ahead_m_s", "far_speed_behind_m_s", "overlap_ratio_p90", "bonds_broken", "bonds_sintered",
             "base_bonds_broken", "wall_time_s")
PLATE_KEYS = ("sinkage_m", "equilibrium", "contact_force_N", "unloading_modulus_Pa_m", "sinking_rate_m_s", "overlap_ratio_p90",
              "bonds_broken", "bonds_sintered", "base_bonds_broken", "wall_time_s")


def _config(kind, overrides):
    return load_config(overrides=merge(overrides, {"snow": {"base": {"kind": kind}}}))


def _write(out, row):
    with open(out, "a") as fh:
        fh.write(json.dumps(row, default=float) + "\n")


def _bed(args, name, make):
    """The bed ``name`` packed by ``make()``, kept in ``--bed-dir`` (reused when its record matches)."""
    from pathlib import Path

    from tiresnow.dem.packing import load_bed

    if args.bed_dir:
        path = Path(args.bed_dir) / f"{name}.npz"
        if path.exists():
            return load_bed(path)
    t0 = time.perf_counter()
    bed = make()
    print(f"{name}: {bed.n_particles} grains packed [{time.perf_counter() - t0:.0f} s]", flush=True)
    if args.bed_dir:
        Path(args.bed_dir).mkdir(parents=True, exist_ok=True)
        bed.save(path)
    return bed


def measure(args, overrides):
    cfgs = {k: _config(k, overrides) for k in args.bases}
    first = cfgs[args.bases[0]]
    check_fidelity(first)
    numba.set_num_threads(1)
    if args.tire:
        bed = _bed(args, f"tire{args.repeat}", lambda: make_tire_bed(first, args.repeat))
        for load, slip in args.tire:
            for kind, cfg in cfgs.items():
                with tempfile.TemporaryDirectory() as d:
                    s = run_tire_test(cfg, with_base(bed, cfg), load, slip, args.repeat, d, progress=False)
                _write(args.out, dict(s, cell=f"tire {load:.0f} N s={slip:g}", base_kind=kind, bed=f"tire{args.repeat}"))
                print(f"tire {load:.0f} N s={slip:g} rep {args.repeat} {kind}: h0 {s['sinkage_m'] * 1e3:.1f} mm "
                      f"mu_eq {s['mu_eq']:.3f} net {s['net_traction_coefficient']:.3f} Rx {s['motion_resistance_N']:.0f} N "
                      f"slip behind/ahead {s['bottom_slip_behind_m'] * 1e3:+.1f}/{s['bottom_slip_ahead_m'] * 1e3:+.1f} mm "
                      f"far v {s['far_speed_ahead_m_s'] * 1e3:.1f}/{s['far_speed_behind_m_s'] * 1e3:.1f} mm/s "
                      f"steady {s['steady']} [{s['wall_time_s']:.0f} s]", flush=True)
    if args.plate:
        bed = _bed(args, "plate0", lambda: make_plate_bed(first))
        for radius, load in args.plate:
            for kind, cfg in cfgs.items():
                with tempfile.TemporaryDirectory() as d:
                    s = run_plate_test(cfg, with_base(bed, cfg), radius, load, d, progress=False)
                _write(args.out, dict(s, cell=f"plate r={radius:g} m {load:.0f} N", base_kind=kind, bed="plate0"))
                print(f"plate r={radius:g} m {load:.0f} N {kind}: z {s['sinkage_m'] * 1e3:.1f} mm at rest "
                      f"{s['equilibrium']} [{s['wall_time_s']:.0f} s]", flush=True)


def _fmt(key, v):
    if isinstance(v, bool) or v is None:
        return str(v)
    if isinstance(v, str):
        return v
    if not math.isfinite(v):
        return "nan"
    if key.endswith("_Pa_m"):
        return f"{v / 1e6:.2f}"  # MPa/m
    if key.endswith("_m") or key.endswith("_m_s"):
        return f"{v * 1e3:.1f}"  # mm, mm/s
    if key.endswith("_N") or key.endswith("_Nm") or key.endswith("_s") or key.startswith("bonds") or key.startswith("base_b"):
        return f"{v:.0f}"
    return f"{v:.3f}"


def table(path):
    """Markdown: one row per (cell, bed, quantity), one column per base (lengths in mm, speeds in mm/s)."""
    runs = defaultdict(dict)
    for line in open(path):
        r = json.loads(line)
        runs[(r["cell"], r["bed"])][r["base_kind"]] = r
    kinds = [k for k in KINDS if any(k in v for v in runs.values())]
    print("| cell | bed | quantity | " + " | ".join(kinds) + " |")
    print("|---|---|---|" + "---|" * len(kinds))
    for (cell, bed), by in runs.items():
        keys = PLATE_KEYS if cell.startswith("plate") else TIRE_KEYS
        for key in keys:
            vals = [_fmt(key, by[k].get(key, float("nan"))) if k in by else "–" for k in kinds]
            unit = " [mm]" if key.endswith("_m") else " [mm/s]" if key.endswith("_m_s") else ""
            print(f"| {cell} | {bed} | {key}{unit} | " + " | ".join(vals) + " |")


WIDE_TIRE = (("h0 [mm]", "sinkage_m"), ("μ_eq", "mu_eq"), ("net", "net_traction_coefficient"),
             ("Rx [N]", "motion_resistance_N"), ("T [N m]", "torque_Nm"), ("Fz [N]", "vertical_force_N"),
             ("support [N]", "support_force_N"), ("λ", "rebound_ratio"), ("steady", "steady"),
             ("slip behind / ahead [mm]", ("bottom_slip_behind_m", "bottom_slip_ahead_m")),
             ("far speed ahead / behind [mm/s]", ("far_speed_ahead_m_s", "far_speed_behind_m_s")),
             ("δ/R* p90", "overlap_ratio_p90"), ("bonds broken / sintered", ("bonds_broken", "bonds_sintered")),
             ("base bonds broken", "base_bonds_broken"), ("wall [s]", "wall_time_s"))
WIDE_PLATE = (("z [mm]", "sinkage_m"), ("at rest", "equilibrium"), ("F [N]", "contact_force_N"),
              ("k_u [MPa/m]", "unloading_modulus_Pa_m"),
              ("δ/R* p90", "overlap_ratio_p90"), ("bonds broken / sintered", ("bonds_broken", "bonds_sintered")),
              ("base bonds broken", "base_bonds_broken"), ("wall [s]", "wall_time_s"))


BEDS_TIRE = ("sinkage_m", "mu_eq", "net_traction_coefficient", "motion_resistance_N", "rebound_ratio",
             "sinkage_drift_m", "bottom_slip_behind_m", "bottom_slip_ahead_m", "far_speed_ahead_m_s",
             "far_speed_behind_m_s")


def beds(path, bases=KINDS, reference="frictional"):
    """Markdown, tire cells over several beds: per (cell, quantity) each base's mean over the beds
    with its range, then each other base's change against ``reference`` taken bed by bed (mean and
    range of the paired differences; relative for forces and lengths); the number of steady runs."""
    import numpy as np

    runs = defaultdict(dict)
    for line in open(path):
        r = json.loads(line)
        if r["cell"].startswith("tire"):
            runs[r["cell"]].setdefault(r["base_kind"], {})[r["bed"]] = r
    kinds = [k for k in ORDER if k in bases and any(k in v for v in runs.values())]
    others = [k for k in kinds if k != reference]
    print("| cell | quantity | " + " | ".join(f"{k}: mean (range)" for k in kinds)
          + " | " + " | ".join(f"{k} − {reference}, paired: mean (range)" for k in others) + " |")
    print("|---|---|" + "---|" * (len(kinds) + len(others)))
    for cell in sorted(runs):
        by = runs[cell]
        print(f"| {cell} | steady runs / beds | "
              + " | ".join(f"{sum(bool(r.get('steady')) for r in by[k].values())} / {len(by[k])}" if k in by else "–"
                           for k in kinds) + " |" + " |" * len(others))
        for key in BEDS_TIRE:
            cols = []
            for k in kinds:
                v = np.array([float(r[key]) for r in by[k].values()]) if k in by else None
                cols.append("–" if v is None else f"{_fmt(key, v.mean())} ({_fmt(key, v.min())}–{_fmt(key, v.max())})")
            relative = key.endswith(("_N", "_Nm")) or key == "sinkage_m"
            for k in others:
                pair = sorted(set(by.get(k, {})) & set(by.get(reference, {})))
                if not pair:
                    cols.append("–")
                    continue
                x = np.array([float(by[k][b][key]) for b in pair])
                x0 = np.array([float(by[reference][b][key]) for b in pair])
                d = x / x0 - 1 if relative else x - x0
                rng = (f"{100 * d.mean():+.1f} % ({100 * d.min():+.1f} … {100 * d.max():+.1f} %)" if relative else
                       f"{_fmt(key, d.mean())} ({_fmt(key, d.min())} … {_fmt(key, d.max())})")
                cols.append(rng + f", {len(pair)} bed{'s' if len(pair) > 1 else ''}")
            unit = " [mm]" if key.endswith("_m") else " [mm/s]" if key.endswith("_m_s") else ""
            print(f"| {cell} | {key}{unit} | " + " | ".join(cols) + " |")


def cost(bed_path, overlay, bases, steps=1000, reps=3):
    """Seconds per ``steps`` tire steps (3 kN, 5 %) on the bed file ``bed_path`` for each base,
    interleaved in one process (the fair comparison on a shared machine); medians printed."""
    import numpy as np

    from tiresnow.dem.packing import load_bed
    from tiresnow.rigs.tire import build_tire_simulation

    numba.set_num_threads(1)
    paths = ["config/config.yaml", overlay] if overlay else []
    bed = load_bed(bed_path)
    sims, times = {}, {k: [] for k in bases}
    for k in bases:
        cfg = load_config(*paths, overrides={"dem": {"threads": 1}, "snow": {"base": {"kind": k}}})
        sims[k], _, _ = build_tire_simulation(cfg, with_base(bed, cfg), 3000.0, 0.05)
        sims[k].run_steps(200)  # compiled, lists built
    for _ in range(reps):
        for k, sim in sims.items():
            t0 = time.perf_counter()
            sim.run_steps(steps)
            times[k].append(time.perf_counter() - t0)
    for k, sim in sims.items():
        print(f"{k}: {sim.n_particles} spheres, dt {sim.dt:.3e} s, {float(np.median(times[k])):.2f} s per {steps} steps "
              f"(median of {[round(x, 2) for x in times[k]]})")


ORDER = ("frictional", "frozen", "rough")


def wide(path):
    """Markdown: one row per run (cell, bed, base), the summary quantities as columns."""
    rows = [json.loads(line) for line in open(path)]
    for kind, cols in (("tire", WIDE_TIRE), ("plate", WIDE_PLATE)):
        sel = sorted((r for r in rows if r["cell"].startswith(kind)),
                     key=lambda r: (r["cell"], r["bed"], ORDER.index(r["base_kind"])))
        if not sel:
            continue
        print("| cell | bed | base | " + " | ".join(c for c, _ in cols) + " |")
        print("|---|---|---|" + "---|" * len(cols))
        for r in sel:
            vals = [" / ".join(_fmt(k, r.get(k, float("nan"))) for k in (key if isinstance(key, tuple) else (key,)))
                    for _, key in cols]
            print(f"| {r['cell']} | {r['bed']} | {r['base_kind']} | " + " | ".join(vals) + " |")
        print()


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bases", nargs="+", choices=KINDS, default=["frictional", "frozen"])
    ap.add_argument("--tire", type=parse_pair, action="append", default=[], metavar="LOAD_N:SLIP")
    ap.add_argument("--plate", type=parse_pair, action="append", default=[], metavar="RADIUS_M:LOAD_N")
    ap.add_argument("--repeat", type=int, default=0, help="tire bed of this repeat (seed tire_test.seed + repeat)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="as benchmarks/snow_scan.py")
    ap.add_argument("--out", default="base_compare.jsonl")
    ap.add_argument("--bed-dir", help="keep the packed beds here and reuse them (packed with the same config)")
    ap.add_argument("--table", metavar="JSONL", help="print the side-by-side table of this file and exit")
    ap.add_argument("--wide", metavar="JSONL", help="print one row per run of this file and exit")
    ap.add_argument("--beds", metavar="JSONL", help="print the tire cells' means and ranges over the beds of this "
                    "file (those of --bases), and each base's paired change against the frictional floor, and exit")
    ap.add_argument("--cost", metavar="BED_NPZ", help="time the tire rig's steps on this bed for each of --bases")
    ap.add_argument("--configfile", help="--cost: a config overlay the bed was packed with (e.g. config/test/smoke.yaml)")
    args = ap.parse_args(argv)
    if args.table or args.wide or args.beds:
        table(args.table) if args.table else wide(args.wide) if args.wide else beds(args.beds, args.bases)
        return
    if args.cost:
        cost(args.cost, args.configfile, args.bases)
        return
    sys.path.insert(0, str(__import__("pathlib").Path(__file__).parent))
    from snow_scan import parse_set

    overrides = {}
    for s in args.set:
        overrides = merge(overrides, parse_set(s))
    try:
        measure(args, overrides)
    except (ConfigError, ValueError) as err:
        sys.exit(f"base_compare: {err}")


if __name__ == "__main__":
    main()
