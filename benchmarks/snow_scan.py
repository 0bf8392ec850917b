"""One candidate snow, measured: tire and plate cells on freshly packed beds, one line per run.

The calibration tool behind docs/notes/calibration.md. Config keys are set on the command line, the
beds are packed with them (bonds are glued at packing), and each run prints what the
calibration targets ask for (sinkage, mu_eq, lambda, steady / at rest, bonds broken) and how far
the loaded contacts are from Hertz (delta/R*, p90 and max under the load).

    python benchmarks/snow_scan.py --set snow.yield_pressure_Pa=2e5 \\
        --set snow.bonds.compressive_strength_Pa=3e5 --tire 3000:0.05 --tire 5000:0.15 \\
        --plate 0.1:5000 [--plate-bed 0.6]

``--plate-bed L`` packs an L x L plate bed (default: the configured 1.0 x 1.0 m) to scan faster;
say so when quoting its numbers. Values are parsed as YAML (``true``, ``[1, 2]``) or numbers (``1e5``).
``--out FILE`` appends one JSON line per run: the rig's whole summary plus ``cell``, ``label``,
``overrides`` (the ``--set`` keys), ``bed_grains``, ``bed_bonds`` and ``bed_pack_wall_s`` (the model
for docs/data/compacting_scan.jsonl); ``--table FILE`` prints such a file as the markdown scan
table of docs/notes/calibration.md section 9 (one row per run) and exits. ``--bed-dir DIR`` keeps each packed
bed in DIR under the hash of the config without ``snow.base`` and ``snow.pressure_sintering`` (the base
is added and sintering enabled when a run is built, not while packing, so probes that differ only in
those share one bed) and reuses it. ``--runs-dir DIR`` keeps each run's outputs (time series, summary,
recording) in ``DIR/<label>_<cell>`` instead of a temporary directory.
"""

from __future__ import annotations

import argparse
import contextlib
import copy
import json
import sys
import tempfile
import time
from pathlib import Path

import numba
import yaml

from tiresnow.config import ConfigError, config_hash, merge
from tiresnow.checks import check_fidelity, load_config
from tiresnow.dem.packing import load_bed
from tiresnow.rigs import make_plate_bed, make_tire_bed, run_plate_test, run_tire_test
from tiresnow.rigs.base import with_base


def parse_set(text):
    """``a.b.c=value`` -> nested dict ``{"a": {"b": {"c": value}}}`` (value parsed as YAML)."""
    key, sep, value = text.partition("=")
    if not sep or not key:
        raise argparse.ArgumentTypeError(f"--set {text!r}: expected KEY.PATH=VALUE")
    out = node = {}
    parts = key.split(".")
    for p in parts[:-1]:
        node = node.setdefault(p, {})
    parsed = yaml.safe_load(value)
    if isinstance(parsed, str):  # YAML 1.1 reads 1e5 (no dot) as text
        try:
            parsed = float(parsed)
        except ValueError:
            pass
    node[parts[-1]] = parsed
    return out


def parse_pair(text):
    a, sep, b = text.partition(":")
    try:
        return float(a), float(b)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: expected two numbers A:B") from None


PAPER_SINKAGE_M = {3000: 0.0234, 5000: 0.0318}  # the paper's median steady sinkage at 5 % slip
SCAN_KEYS = (("E [MPa]", "snow.young_modulus_Pa", 1e-6, "{:g}"), ("f", "snow.removed_fraction", 1.0, "{:g}"), ("E_b [MPa]", "snow.bonds.young_modulus_Pa", 1e-6, "{:g}"),
             ("σ_b [MPa]", "snow.bonds.tensile_strength_Pa", 1e-6, "{:g}"),
             ("p_s [MPa]", "snow.pressure_sintering.pressure_Pa", 1e-6, "{:g}"),
             ("neck E [MPa]", "snow.pressure_sintering.young_modulus_Pa", 1e-6, "{:g}"),
             ("neck r/r", "snow.pressure_sintering.radius_ratio", 1.0, "{:g}"),
             ("base [MPa]", "snow.base.strength_Pa", 1e-6, "{:g}"))


def _get(tree, dotted):
    for part in dotted.split("."):
        if not isinstance(tree, dict) or part not in tree:
            return None
        tree = tree[part]
    return tree


def table(path):
    """Markdown, one row per run of a ``--out`` file: the probe's keys (``–``: not set, the config's
    default), then every criterion."""
    rows = [json.loads(line) for line in open(path)]
    head = [c for c, *_ in SCAN_KEYS] + ["bed", "cell", "h0 [mm] (vs paper)", "steady (drift [mm])", "λ",
                                         "δ/R* p90 / max", "net", "μ_eq", "Rx [N]", "Fz [N]", "Fz balance [N]", "bonds broken / sintered",
                                         "base bonds broken", "ρ before → after [kg/m³] (mass)", "wall [s]"]
    print("| probe | " + " | ".join(head) + " |")
    print("|---|" + "---|" * len(head))
    for r in rows:
        keys = []
        for _, key, scale, fmt in SCAN_KEYS:
            v = _get(r["overrides"], key)
            keys.append("–" if v is None else fmt.format(float(v) * scale))
        cell = r["cell"]
        if cell.startswith("tire"):
            ref = PAPER_SINKAGE_M.get(int(round(r["load_N"]))) if abs(r["slip"] - 0.05) < 1e-9 else None
            vs = f" ({100 * (r['sinkage_m'] / ref - 1):+.0f} %)" if ref else ""
            vals = [f"{r['sinkage_m'] * 1e3:.1f}{vs}", f"{r['steady']} ({r['sinkage_drift_m'] * 1e3:.1f})",
                    f"{r['rebound_ratio']:.2f}", f"{r['overlap_ratio_p90']:.3f} / {r['overlap_ratio_max']:.2f}",
                    f"{r['net_traction_coefficient']:.3f}", f"{r['mu_eq']:.3f}", f"{r['motion_resistance_N']:.0f}",
                    f"{r['vertical_force_N']:.0f}",
                    f"{r['vertical_force_balance_N']:.0f}" if "vertical_force_balance_N" in r else "–",
                    f"{r['bonds_broken']} / {r['bonds_sintered']}",
                    f"{r['base_bonds_broken']} / {r['base_bonds']}",
                    f"{r['track_density_before_kg_m3']:.0f} → {r['track_density_after_kg_m3']:.0f} "
                    f"({r['track_column_mass_retained']:.2f})"]
        else:
            vals = [f"{r['sinkage_m'] * 1e3:.1f}", f"at rest {r['equilibrium']}", "–",
                    f"{r['overlap_ratio_p90']:.3f} / {r['overlap_ratio_max']:.2f}", "–", "–", "–",
                    f"{r['contact_force_N']:.0f}", "–", f"{r['bonds_broken']} / {r['bonds_sintered']}",
                    f"{r['base_bonds_broken']} / {r['base_bonds']}",
                    f"{r['density_before_kg_m3']:.0f} → {r['density_under_plate_kg_m3']:.0f} "
                    f"({r['column_mass_retained']:.2f})"]
        length, travel = _get(r["overrides"], "tire_test.bed_length_m"), _get(r["overrides"], "tire_test.travel_m")
        bed = f"{r.get('repeat', 0)}" + (f" ({length:g} m bed, {travel:g} m drive)" if cell.startswith("tire") and
                                         (length or travel) else "")
        print(f"| {r['label']} | " + " | ".join(keys) + f" | {bed} | {cell} | " + " | ".join(vals)
              + f" | {r['wall_time_s']:.0f} |")


def cached_bed(bed_dir, cfg, name, make):
    """``make()``, or the bed it made before for this config (``snow.base``, ``snow.pressure_sintering``
    aside: neither enters the packing) from ``bed_dir``."""
    if not bed_dir:
        return make()
    key = copy.deepcopy(dict(cfg))
    key["snow"] = {k: v for k, v in key["snow"].items() if k not in ("base", "pressure_sintering")}
    path = Path(bed_dir) / f"{name}_{config_hash(key)[:16]}.npz"
    if path.exists():
        return with_base(load_bed(path), cfg)  # the same grains, recorded for this run's base
    bed = make()
    path.parent.mkdir(parents=True, exist_ok=True)
    bed.save(path)
    return bed


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--set", type=parse_set, action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--tire", type=parse_pair, action="append", default=[], metavar="LOAD_N:SLIP")
    ap.add_argument("--plate", type=parse_pair, action="append", default=[], metavar="RADIUS_M:LOAD_N")
    ap.add_argument("--plate-bed", type=float, metavar="L_M", help="square plate bed side [m] (scan only)")
    ap.add_argument("--repeat", type=int, default=0, help="tire bed of this repeat (seed tire_test.seed + repeat)")
    ap.add_argument("--label", default="", help="printed at the start of every line")
    ap.add_argument("--out", metavar="FILE", help="append one JSON line per run (whole summary) to FILE")
    ap.add_argument("--bed-dir", metavar="DIR", help="keep and reuse packed beds here (keyed by the config less snow.base, snow.pressure_sintering)")
    ap.add_argument("--table", metavar="FILE", help="print the scan table of an --out FILE and exit")
    ap.add_argument("--runs-dir", metavar="DIR", help="keep each run's outputs (timeseries.csv, summary.json, ...) "
                    "in DIR/<label>_<cell> instead of discarding them")
    args = ap.parse_args(argv)
    if args.table:
        return table(args.table)
    overrides = {}
    for s in args.set:
        overrides = merge(overrides, s)
    if args.plate_bed:
        overrides = merge(overrides, {"plate_test": {"bed_length_m": args.plate_bed, "bed_width_m": args.plate_bed}})
    try:
        cfg = load_config(overrides=overrides)
        check_fidelity(cfg)
    except ConfigError as err:
        sys.exit(f"snow_scan: {err}")
    if not 0 <= args.repeat < cfg["tire_test"]["repeats"]:
        sys.exit(f"snow_scan: --repeat must be in [0, {cfg['tire_test']['repeats'] - 1}], got {args.repeat}")
    numba.set_num_threads(1)
    tag = f"{args.label} " if args.label else ""

    def run_dir(name):
        if not args.runs_dir:
            return tempfile.TemporaryDirectory()
        path = Path(args.runs_dir) / f"{args.label or 'run'}_{name}"
        path.mkdir(parents=True, exist_ok=True)
        return contextlib.nullcontext(str(path))

    def record(summary, cell, bed, pack_s):
        if args.out:
            row = dict(summary, cell=cell, label=args.label, overrides=overrides, bed_grains=int(len(bed.radii)),
                       bed_bonds=int(len(bed.bond_pairs)), bed_pack_wall_s=pack_s)
            with open(args.out, "a") as fh:
                fh.write(json.dumps(row, default=float) + "\n")
    if args.tire:
        t0 = time.perf_counter()
        bed = cached_bed(args.bed_dir, cfg, f"tire{args.repeat}", lambda: make_tire_bed(cfg, args.repeat))
        pack_s = time.perf_counter() - t0
        print(f"{tag}tire bed: {len(bed.radii)} grains, {len(bed.bond_pairs)} bonds [{pack_s:.0f} s]", flush=True)
        for load, slip in args.tire:
            with run_dir(f"tire{args.repeat}_{load:.0f}N_s{slip:g}") as d:
                s = run_tire_test(cfg, bed, load, slip, args.repeat, d, progress=False)
            record(s, f"tire {load:.0f} N s={slip:g}", bed, pack_s)
            print(f"{tag}tire Fz={load:.0f} N s={slip:.2f}: h0 {s['sinkage_m'] * 1e3:5.1f} mm  mu_eq {s['mu_eq']:.3f}  "
                  f"lambda {s['rebound_ratio']:.2f}  Rx {s['motion_resistance_N']:.0f} N  Fz_DEM "
                  f"{s['vertical_force_N']:.0f} N (balance {s['vertical_force_balance_N']:.0f} N)  net {s['net_traction_coefficient']:.3f}  steady {s['steady']} "
                  f"(drift {s['sinkage_drift_m'] * 1e3:+.1f} mm)  density {s['track_density_before_kg_m3']:.0f} -> "
                  f"{s['track_density_after_kg_m3']:.0f} kg/m3 (mass {s['track_column_mass_retained']:.2f})  "
                  f"base bonds broken {s['base_bonds_broken']}  bonds broken {s['bonds_broken']}/"
                  f"{s['bonds_total']} (sintered {s['bonds_sintered']})  delta/R* p90 {s['overlap_ratio_p90']:.3f} "
                  f"max {s['overlap_ratio_max']:.3f}  "
                  f"[{s['wall_time_s']:.0f} s]", flush=True)
    if args.plate:
        t0 = time.perf_counter()
        bed = cached_bed(args.bed_dir, cfg, "plate0", lambda: make_plate_bed(cfg))
        pack_s = time.perf_counter() - t0
        print(f"{tag}plate bed {bed.size[0]:g} x {bed.size[1]:g} x {bed.height:.3f} m: {len(bed.radii)} grains "
              f"[{pack_s:.0f} s]", flush=True)
        for radius, load in args.plate:
            with run_dir(f"plate_r{radius:g}_{load:.0f}N") as d:
                s = run_plate_test(cfg, bed, radius, load, d, progress=False)
            record(s, f"plate r={radius:g} m {load:.0f} N", bed, pack_s)
            print(f"{tag}plate r={radius:.2f} m F={load:.0f} N: z {s['sinkage_m'] * 1e3:5.1f} mm  at rest "
                  f"{s['equilibrium']}  rate {s['sinking_rate_m_s'] * 1e3:.1f} mm/s  density {s['density_before_kg_m3']:.0f} -> "
                  f"{s['density_under_plate_kg_m3']:.0f} kg/m3 (mass {s['column_mass_retained']:.2f})  "
                  f"base bonds broken {s['base_bonds_broken']}  bonds broken {s['bonds_broken']}/"
                  f"{s['bonds_total']} (sintered {s['bonds_sintered']})  delta/R* p90 {s['overlap_ratio_p90']:.3f} "
                  f"max {s['overlap_ratio_max']:.3f}  "
                  f"[{s['wall_time_s']:.0f} s]", flush=True)


if __name__ == "__main__":
    main()
