"""What a calibration hands on: the preset overlay, the fit (JSON and a readable report), a figure.

The preset (``results/<run>/snow_calibration/<name>/calibrated_<name>.yaml``) is an overlay for the
study: ``snakemake --cores 2 --configfile <that file>``. It holds the keys of the ``snow`` section the
calibration ran with that differ from the defaults beneath it (the moving parameters at the best
evaluation, and whatever the calibration's config set), and its ``run`` sends the study's outputs to
``results/calibrated_<name>/``. Copied into ``config/snow/`` it is a preset like the others.
"""

from __future__ import annotations

import copy

import numpy as np
import yaml

from tiresnow.config import read_config, validate_schema

from .interval import local_fit
from .parameters import expand, with_values
from .search import best

__all__ = ["fit_summary", "preset_text", "report_text", "plot_fit"]


def fit_summary(state, target, confidence=0.95) -> dict:
    """The calibration's result: best evaluation, its response against the target, the local fit
    (sensitivities, intervals; None with too few evaluations to fit a plane)."""
    b = best(state)
    try:
        fit = local_fit(state, confidence)
    except ValueError as err:
        fit = {"error": str(err)}
    z = np.asarray(b["sinkage_m"])
    return {
        "best": b, "evaluations_used": len(state["evaluations"]), "evaluations_planned": state["evaluations_planned"],
        "evaluations_failed": sum(1 for e in state["evaluations"] if e.get("failed")),
        "misfit": b["misfit"], "max_rel_error": float(np.max(np.abs(z / target.sinkage_m - 1))),
        "all_at_rest": bool(all(b["equilibrium"])) if "equilibrium" in b else None,
        "target": target.to_dict(), "local_fit": fit, "parameters": state["parameters"],
        "history": [{"k": e["k"], "values": e["values"], "misfit": e["misfit"],
                     **({"failure": e["failure"]} if e.get("failed") else {})} for e in state["evaluations"]],
    }


def _differences(snow, beneath) -> dict:
    out = {}
    for key, value in snow.items():
        if isinstance(value, dict) and isinstance(beneath.get(key), dict):
            sub = _differences(value, beneath[key])
            if sub:
                out[key] = sub
        elif beneath.get(key) != value:
            out[key] = value
    return out


def preset_text(rig_cfg, summary, name, calibration, report_path=None, beneath=None) -> str:
    """The preset's YAML: a header with the fit, ``run``, and the calibrated ``snow`` keys that differ
    from ``beneath`` (the snow section without the preset; default: the study's defaults)."""
    values = expand(summary["parameters"], summary["best"]["values"])
    snow = with_values({"snow": copy.deepcopy(rig_cfg["snow"])}, values)["snow"]
    beneath = validate_schema(read_config())["snow"] if beneath is None else beneath
    t = summary["target"]
    report = report_path or f"results/<run>/snow_calibration/{calibration['name']}/fit_report.md"
    lines = [
        f"# Calibrated snow {name!r}: written by `snakemake --cores 2 calibrate_snow` (calibration.name:",
        f"# {calibration['name']}); fit report: {report}.",
        f"#   snakemake --cores 2 --configfile <this file>   # the study on this snow -> results/{name}/",
        f"# Target: {t['source']} ({len(t['sinkage_m'])} plate points, radii {sorted(set(t['radius_m']))} m, "
        f"{t['depth_m']:g} m deep, bulk density {t['bulk_density_kg_m3']:g} kg/m^3).",
        f"# Best of {summary['evaluations_used']} evaluations: misfit {summary['misfit']:.4f} (rms log error), "
        f"largest sinkage error {100 * summary['max_rel_error']:.1f} %.",
    ]
    fit = summary["local_fit"]
    for p in summary["parameters"]:
        v = summary["best"]["values"][p["key"]]
        iv = fit.get("parameters", {}).get(p["key"], {}).get("interval") if "parameters" in fit else None
        ci = f", {100 * fit['confidence']:.0f} % interval {iv[0]:.4g}-{iv[1]:.4g}" if iv else ""
        tied = f"; {', '.join(p['tied'])} tied to it" if p.get("tied") else ""
        lines.append(f"#   {p['key']} = {v:.4g} (searched {p['low']:g}-{p['high']:g}{ci}{tied})")
    lines.append(f"# The snow keys that differ from the defaults; the rest is the defaults' (grains of "
                 f"{snow['particle_radius_m']:g} m: a fit holds at its resolution).")
    body = yaml.safe_dump({"run": name, "snow": _differences(snow, beneath)}, sort_keys=False, default_flow_style=False)
    return "\n".join(lines) + "\n" + body


def report_text(summary) -> str:
    t, b, fit = summary["target"], summary["best"], summary["local_fit"]
    out = [
        "# Snow calibration: fit report", "",
        f"Target ({t['source']}): {len(t['sinkage_m'])} plate points, bed {t['depth_m']:g} m deep, bulk density "
        f"{t['bulk_density_kg_m3']:g} kg/m^3" + (f"; Bekker k_c = {t['bekker']['k_c']:.4g} N/m^(n+1), k_phi = "
                                                  f"{t['bekker']['k_phi']:.4g} N/m^(n+2), n = {t['bekker']['n']:.3g}"
                                                  if t.get("bekker") else ""),
        f"Evaluations used: {summary['evaluations_used']} of {summary['evaluations_planned']}"
        + (f" ({summary['evaluations_failed']} failed: their snow could not be tested, see the history)"
           if summary.get("evaluations_failed") else "") + "; best: evaluation "
        f"{b['k']}, misfit {summary['misfit']:.4f} (rms of ln(z_DEM / z_measured)"
        + (", density term included" if len(b["residuals"]) > len(t["sinkage_m"]) else "") + "), largest sinkage "
        f"error {100 * summary['max_rel_error']:.1f} %, every plate at rest: {summary['all_at_rest']}",
        f"DEM bed bulk density {b['bulk_density_kg_m3']:.1f} kg/m^3 against {t['bulk_density_kg_m3']:g} measured", "",
        "## Measured against DEM", "",
        "| plate radius [m] | load [N] | pressure [kPa] | measured sinkage [mm] | DEM sinkage [mm] | error | at rest |",
        "|---|---|---|---|---|---|---|",
    ]
    for i, (r, f, p, z) in enumerate(zip(t["radius_m"], t["load_N"], t["pressure_Pa"], t["sinkage_m"])):
        zd = b["sinkage_m"][i]
        rest = b["equilibrium"][i] if "equilibrium" in b else "-"
        out.append(f"| {r:g} | {f:g} | {p / 1e3:.1f} | {1e3 * z:.2f} | {1e3 * zd:.2f} | {100 * (zd / z - 1):+.1f} % | {rest} |")
    out += ["", "## Parameters", ""]
    if "parameters" in fit:
        out += [f"Local plane through the {fit['neighbours']} evaluations nearest the best; "
                f"{100 * fit['confidence']:.0f} % intervals (linearised least squares, residual std "
                f"{fit['residual_std']:.4f} in ln z); sensitivity = d ln z / d ln(parameter) (log scale) "
                f"or d ln z / d parameter (linear), rms over the points.", "",
                "| key | searched | best (preset) | linearised optimum | interval | sensitivity |", "|---|---|---|---|---|---|"]
        for p in summary["parameters"]:
            q = fit["parameters"][p["key"]]
            lo, hi = q["interval"]
            iv = (f"{lo:.4g}-{hi:.4g}" if not (lo < p["low"] and hi > p["high"])
                  else f"not identified: {lo:.3g}-{hi:.3g} spans the bounds")
            out.append(f"| {p['key']} | {p['low']:.4g}-{p['high']:.4g} ({p['scale']}) | {q['best']:.4g} | "
                       f"{q['linearised_optimum']:.4g} | {iv} | {q['sensitivity_rms']:.3g} |")
    else:
        out.append(f"No intervals: {fit['error']}")
        out += [f"- {k} = {v:.4g}" for k, v in b["values"].items()]
    out += ["", "## Search history", "", "| k | misfit | best so far | " + " | ".join(p["key"] for p in summary["parameters"]) + " |",
            "|---" * (3 + len(summary["parameters"])) + "|"]
    run_best = np.inf
    for h in summary["history"]:
        if h.get("failure"):
            out.append(f"| {h['k']} | failed: {h['failure']} | {run_best:.4f} | "
                       + " | ".join(f"{h['values'][p['key']]:.4g}" for p in summary["parameters"]) + " |")
            continue
        run_best = min(run_best, h["misfit"])
        out.append(f"| {h['k']} | {h['misfit']:.4f} | {run_best:.4f} | "
                   + " | ".join(f"{h['values'][p['key']]:.4g}" for p in summary["parameters"]) + " |")
    return "\n".join(out) + "\n"


def plot_fit(summary, path=None, dpi=150):
    """Left: pressure against sinkage, measured (filled) and the best DEM snow (open), per plate
    radius; right: misfit of each evaluation and the best so far. Returns the figure."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t, b = summary["target"], summary["best"]
    r = np.asarray(t["radius_m"])
    p = np.asarray(t["pressure_Pa"]) / 1e3
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 4))
    for i, rad in enumerate(sorted(set(r))):
        m = r == rad
        o = np.argsort(p[m])
        c = f"C{i}"
        ax.plot(1e3 * np.asarray(t["sinkage_m"])[m][o], p[m][o], "o-", color=c, label=f"measured, r = {rad:g} m")
        ax.plot(1e3 * np.asarray(b["sinkage_m"])[m][o], p[m][o], "s--", mfc="none", color=c, label=f"DEM, r = {rad:g} m")
    ax.set_xlabel("sinkage z [mm]")
    ax.set_ylabel("plate pressure [kPa]")
    ax.set_title(f"best evaluation {b['k']}: misfit {summary['misfit']:.3f}")
    ax.legend(fontsize=7)
    ok = [h for h in summary["history"] if not h.get("failure")]
    k = [h["k"] for h in ok]
    f = [h["misfit"] for h in ok]
    bx.plot(k, f, "o", color="0.5", label="evaluation")
    bx.plot(k, np.minimum.accumulate(f), "-", color="C3", label="best so far")
    failed = [h["k"] for h in summary["history"] if h.get("failure")]
    if failed:
        bx.plot(failed, [max(f)] * len(failed), "x", color="C1", label="failed (not tested)")
    bx.set_yscale("log")
    bx.set_xlabel("evaluation k")
    bx.set_ylabel("misfit (rms log error)")
    bx.legend(fontsize=7)
    fig.tight_layout()
    if path is not None:
        fig.savefig(path, dpi=dpi)
    return fig
