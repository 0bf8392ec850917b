"""Traction against slip: the shear-box calibration, Wong–Reece and brush predictions against the
DEM tire runs, controller curves with intervals and saturation slips, and the rear-arc comparison
(paper's improved model, Wong's unloading line, classical wheel) of the motion resistance.

All tables are pandas DataFrames with unit-suffixed columns (``load_N``, ``slip``, ``traction_N``,
...). Quantities compared with the DEM cell means (``tire/steady_cells.csv``):

* ``traction_N``: DEM x-part of the tangential contact forces ↔ Wong–Reece thrust H = R B ∫ τ cos θ
  ↔ brush force Fx;
* ``motion_resistance_N``: DEM −(x-part of the normal forces) ↔ Wong–Reece R B ∫ σ sin θ;
* ``longitudinal_force_N`` (net, traction − resistance) ↔ Wong–Reece drawbar pull;
* ``torque_Nm`` ↔ Wong–Reece R² B ∫ τ dθ ↔ brush Fx R.

Both models are evaluated on the DEM's own contact geometry (its mean sinkage h0 and rebound
ratio λ per cell, as the paper's brush adaptation does), so the comparison tests the shear law,
not a sinkage prediction. The shear limit is the weaker of the snow's own (the box's c, φ) and
the tire–snow interface's (``contact.snow_rubber.friction``, no adhesion) at the mean contact
pressure (:func:`effective_shear`): when the snow is stronger than the rubber's grip, the
interface slides first. ``wong_reece_snow`` is Wong–Reece with the box's parameters alone.
The brush model's parameters come from the shear box (our choice; the
paper gives none): the friction limit μ = (c + σ̄ tan φ)/σ̄ at the mean contact pressure
σ̄ = Fz / (B (l_f + l_r)), and the bristle stiffness per unit length c_p = B (c + σ̄ tan φ)/K
(the initial slope of Janosi–Hanamoto), so that θ = a/(3K) and full sliding starts at
σ_x = 3K/a, a = (l_f + l_r)/2.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd

from tiresnow import terramechanics as tm
from tiresnow.terramechanics.unloading import rebound_height, unloading_forces

from .shear_fit import ShearFit, fit_janosi_hanamoto, mohr_coulomb_line
from .unloading_fit import unloading_modulus_at

KEYS = ("load_N", "slip")
TRACTION_QUANTITIES = ("traction_N", "motion_resistance_N", "longitudinal_force_N", "torque_Nm")
SLIP_GRID = np.round(np.linspace(0.0, 1.0, 51), 10)
SATURATION_FRACTION = 0.95


# ------------------------------------------------------------------------------ shear box

def shear_curves(frames: Sequence[pd.DataFrame], summaries: Sequence[Mapping]):
    """(j, σ, τ) of each shear run's shear phase (time >= its ``shear_start_s``, j > 0)."""
    out = []
    for ts, s in zip(frames, summaries):
        sh = (ts["time_s"] >= s["shear_start_s"]) & (ts["shear_displacement_m"] > 0)
        d = ts[sh]
        out.append((d["shear_displacement_m"].to_numpy(), d["normal_stress_Pa"].to_numpy(),
                    d["shear_stress_Pa"].to_numpy()))
    return out


def calibrate_shear(frames, summaries, *, confidence=0.95) -> dict:
    """Janosi–Hanamoto fit over every curve, and the Mohr–Coulomb lines of the peaks and residuals."""
    table = pd.DataFrame([dict(s) for s in summaries]).sort_values("normal_stress_nominal_Pa").reset_index(drop=True)
    fit = fit_janosi_hanamoto(shear_curves(frames, summaries), confidence)
    return {"janosi_hanamoto": fit.to_dict(),
            "peak": mohr_coulomb_line(table["peak_normal_stress_Pa"], table["peak_shear_stress_Pa"], confidence),
            "residual": mohr_coulomb_line(table["residual_normal_stress_Pa"], table["residual_shear_stress_Pa"],
                                          confidence),
            "runs": table.to_dict(orient="records"),
            "travel_m": float(max(c[0].max() for c in shear_curves(frames, summaries))),
            "peak_at_end_of_travel": bool((table["peak_displacement_m"] >= 0.95 * table["peak_displacement_m"].max()).all()),
            "bonds_broken_fraction": float((table["bonds_broken"] / table["bonds_total"]).max())}


def shear_fit_from_dict(d: Mapping) -> ShearFit:
    keep = {k: v for k, v in d.items() if k != "friction_angle_deg"}
    keep["ci"] = {k: v for k, v in keep["ci"].items() if k != "friction_angle_deg"}
    keep["at_bound"] = tuple(keep.get("at_bound", ()))
    return ShearFit(**keep)


# ------------------------------------------------------------------------------ the models

def brush_parameters(load, h0, rebound_ratio, radius, width, shear: tm.ShearParams):
    """(a [m], μ [-], c_p [N/m²]) of the snow brush model from the shear-box parameters (module doc)."""
    a = tm.snow_contact_half_length(h0, rebound_ratio, radius)
    sigma = load / (width * 2.0 * a)
    tau_max = shear.cohesion + sigma * math.tan(shear.friction_angle)
    return a, tau_max / sigma, width * tau_max / shear.shear_modulus


def _wr(h0, slip, lam, radius, width, soil, shear):
    return tm.wong_reece_forces(h0, slip, radius, width, soil, shear, rebound_ratio=lam)


def effective_shear(shear: tm.ShearParams, load, h0, rebound_ratio, radius, width, interface_friction):
    """The weaker of the snow's own shear strength (the box's c, φ) and the tire–snow interface's
    (friction μ_i, no adhesion) at the mean contact pressure σ̄: the surface that shears first sets
    the limit (Wong's interface shear parameters). The interface keeps the snow's initial shear
    stiffness τ_max/K at σ̄ (the bristles are the snow): K_i = K μ_i σ̄ / (c + σ̄ tan φ). Returns
    (params, 'snow' | 'interface')."""
    if interface_friction is None:
        return shear, "snow"
    a = tm.snow_contact_half_length(h0, rebound_ratio, radius)
    sigma = load / (width * 2.0 * a)
    snow_limit = shear.cohesion + sigma * math.tan(shear.friction_angle)
    if interface_friction * sigma < snow_limit:
        k_i = shear.shear_modulus * interface_friction * sigma / snow_limit
        return tm.ShearParams(0.0, math.atan(interface_friction), k_i), "interface"
    return shear, "snow"


MODELS = ("wong_reece", "brush", "wong_reece_snow")
"""wong_reece and brush: shear limit the weaker of snow and tire–snow interface; wong_reece_snow:
the snow's own (box) parameters alone."""


def model_row(model, load, slip, h0, lam, radius, width, soil, shear: tm.ShearParams,
              interface_friction=None) -> dict:
    """One model's traction quantities at one load, slip and DEM contact geometry."""
    if model == "wong_reece_snow":
        model, interface_friction = "wong_reece", None
    shear, limit = effective_shear(shear, load, h0, lam, radius, width, interface_friction)
    out = _model_row(model, load, slip, h0, lam, radius, width, soil, shear)
    out["shear_limit"] = limit
    return out


def _model_row(model, load, slip, h0, lam, radius, width, soil, shear):
    if model == "wong_reece":
        f = _wr(h0, slip, lam, radius, width, soil, shear)
        return {"traction_N": f.thrust, "motion_resistance_N": f.motion_resistance,
                "longitudinal_force_N": f.drawbar_pull, "torque_Nm": f.torque, "vertical_force_N": f.vertical_force}
    if model == "brush":
        a, mu, cp = brush_parameters(load, h0, lam, radius, width, shear)
        fx = tm.brush_longitudinal_force(slip, load, a, cp, mu)
        return {"traction_N": fx, "motion_resistance_N": float("nan"), "longitudinal_force_N": float("nan"),
                "torque_Nm": fx * radius, "vertical_force_N": float("nan"), "brush_friction": mu,
                "brush_half_length_m": a}
    raise ValueError(f"model must be 'wong_reece' or 'brush'; got {model!r}")


def predict_traction(cells: pd.DataFrame, soil, shear: tm.ShearParams, *, radius, width,
                     interface_friction=None, models=MODELS) -> pd.DataFrame:
    """Long table: each model per DEM cell, at the cell's mean sinkage and λ."""
    rows = []
    for c in cells.itertuples():
        lam = float(np.clip(c.rebound_ratio, 0.0, 1.0))
        for m in models:
            r = model_row(m, c.load_N, c.slip, c.sinkage_m, lam, radius, width, soil, shear, interface_friction)
            rows.append({"model": m, "load_N": c.load_N, "slip": c.slip, **r,
                         "mu_eq": r["traction_N"] / c.load_N,
                         "net_traction_coefficient": r["longitudinal_force_N"] / c.load_N})
    return pd.DataFrame(rows)


def traction_errors(pred: pd.DataFrame, cells: pd.DataFrame) -> pd.DataFrame:
    """Signed relative errors (model − DEM)/DEM per model, cell and quantity (NaN where a model
    does not predict the quantity)."""
    ref = cells[[*KEYS, *TRACTION_QUANTITIES]]
    m = pred.merge(ref, on=list(KEYS), suffixes=("", "_dem"))
    out = m[["model", *KEYS]].copy()
    for q in TRACTION_QUANTITIES:
        out[f"rel_error_{q}"] = (m[q] - m[f"{q}_dem"]) / m[f"{q}_dem"].abs()
    return out


def traction_error_summary(err: pd.DataFrame) -> pd.DataFrame:
    """Mean |error| and max |error| per model and quantity."""
    rows = []
    for model, g in err.groupby("model", sort=False):
        row = {"model": model, "n_cells": len(g)}
        for q in TRACTION_QUANTITIES:
            e = g[f"rel_error_{q}"].abs()
            row[f"mean_abs_rel_error_{q}"] = float(e.mean()) if e.notna().any() else float("nan")
            row[f"max_abs_rel_error_{q}"] = float(e.max()) if e.notna().any() else float("nan")
        rows.append(row)
    return pd.DataFrame(rows)


# ------------------------------------------------------------------------------ controller curves

def _geometry(cells: pd.DataFrame, load: float, slip: float):
    """DEM mean sinkage and λ of ``load`` at ``slip`` (linear in the studied slips, held beyond)."""
    g = cells[cells["load_N"] == load].sort_values("slip")
    h0 = float(np.interp(slip, g["slip"], g["sinkage_m"]))
    lam = float(np.clip(np.interp(slip, g["slip"], g["rebound_ratio"]), 0.0, 1.0))
    return h0, lam


def _draws(fit: ShearFit, n, seed=0):
    """Parameter draws from the fit's (AR(1)-scaled) normal approximation, kept inside the
    parameters' domains."""
    rng = np.random.default_rng(seed)
    p = np.array([fit.cohesion_Pa, fit.friction_angle_rad, fit.shear_modulus_m])
    x = rng.multivariate_normal(p, np.asarray(fit.covariance), size=4 * n)
    ok = (x[:, 1] > 0) & (x[:, 1] < 0.5 * math.pi) & (x[:, 2] > 0)
    return [tm.ShearParams(max(a, 0.0), b, c) for a, b, c in x[ok][:n]]


def traction_curves(cells: pd.DataFrame, soil, fit: ShearFit, *, radius, width, confidence=0.95,
                    interface_friction=None, slips=SLIP_GRID, n_draws=30, models=MODELS) -> pd.DataFrame:
    """What a traction controller can use, per load: the DEM's traction and net traction
    coefficient at the studied slips with their confidence intervals, and each model's traction on
    a slip grid with an interval from the shear fit's parameter uncertainty (``n_draws`` draws,
    percentile band). ``extrapolated`` marks grid slips outside the DEM's studied range (the DEM
    geometry is then held at its nearest studied slip)."""
    lo_s, hi_s = float(cells["slip"].min()), float(cells["slip"].max())
    q = (0.5 - 0.5 * confidence, 0.5 + 0.5 * confidence)
    rows = []
    for c in cells.itertuples():
        d = c._asdict()
        rows.append({"source": "dem", "load_N": c.load_N, "slip": c.slip, "traction_N": c.traction_N,
                     "traction_ci_lower_N": d.get("traction_N_ci_lower", np.nan),
                     "traction_ci_upper_N": d.get("traction_N_ci_upper", np.nan),
                     "traction_coefficient": c.traction_N / c.load_N,
                     "net_traction_coefficient": c.longitudinal_force_N / c.load_N,
                     "net_traction_coefficient_ci_lower": d.get("longitudinal_force_N_ci_lower", np.nan) / c.load_N,
                     "net_traction_coefficient_ci_upper": d.get("longitudinal_force_N_ci_upper", np.nan) / c.load_N,
                     "extrapolated": False})
    central = fit.params()
    draws = _draws(fit, n_draws)
    for load in sorted(cells["load_N"].unique()):
        for s in slips:
            h0, lam = _geometry(cells, load, s)
            for m in models:
                r = model_row(m, load, s, h0, lam, radius, width, soil, central, interface_friction)
                band = [model_row(m, load, s, h0, lam, radius, width, soil, p, interface_friction) for p in draws]
                tr = np.array([b["traction_N"] for b in band])
                net = np.array([b["longitudinal_force_N"] for b in band]) / load
                rows.append({"source": m, "load_N": load, "slip": float(s), "traction_N": r["traction_N"],
                             "traction_ci_lower_N": float(np.quantile(tr, q[0])),
                             "traction_ci_upper_N": float(np.quantile(tr, q[1])),
                             "traction_coefficient": r["traction_N"] / load,
                             "net_traction_coefficient": r["longitudinal_force_N"] / load,
                             "net_traction_coefficient_ci_lower": float(np.quantile(net, q[0])) if np.isfinite(net).all() else np.nan,
                             "net_traction_coefficient_ci_upper": float(np.quantile(net, q[1])) if np.isfinite(net).all() else np.nan,
                             "shear_limit": r["shear_limit"],
                             "extrapolated": bool(s < lo_s - 1e-12 or s > hi_s + 1e-12)})
    return pd.DataFrame(rows)


def saturation_slips(curves: pd.DataFrame, cells: pd.DataFrame, fit: ShearFit, *, radius, width,
                     interface_friction=None) -> pd.DataFrame:
    """Per load and source, the slip at which traction saturates: the smallest slip reaching
    ``SATURATION_FRACTION`` of its largest value over the range searched, the range, and whether
    that range is the DEM's studied one. For the brush model also the exact start of full sliding
    (σ_x = 3K/a). The DEM's saturation is reported only inside its studied slips: where traction
    still rises at the largest studied slip, it is 'not reached' there."""
    lo_s, hi_s = float(cells["slip"].min()), float(cells["slip"].max())
    rows = []
    for (load, src), g in curves.groupby(["load_N", "source"], sort=True):
        g = g.sort_values("slip")
        s, t = g["slip"].to_numpy(), g["traction_N"].to_numpy()
        k = int(np.argmax(t >= SATURATION_FRACTION * t.max()))
        row = {"load_N": load, "source": src, "range_lower": float(s.min()), "range_upper": float(s.max()),
               "saturation_slip": float(s[k]), "saturation_traction_N": float(t.max()), "note": ""}
        if src == "dem":
            still = len(t) >= 2 and t[-1] > t[-2] * 1.01
            if still:
                row.update(saturation_slip=float("nan"),
                           note=f"not reached: traction still rises at s = {hi_s:g} (studied {lo_s:g}-{hi_s:g})")
            else:
                row["note"] = f"within the studied slips {lo_s:g}-{hi_s:g}"
        else:
            inside = lo_s - 1e-12 <= row["saturation_slip"] <= hi_s + 1e-12
            row["note"] = ("inside the DEM's studied slips" if inside else
                           f"outside the DEM's studied slips {lo_s:g}-{hi_s:g}: a model statement the DEM did not test")
            if src == "brush":
                h0, lam = _geometry(cells, load, hi_s)
                eff, _ = effective_shear(fit.params(), load, h0, lam, radius, width, interface_friction)
                a, _, _ = brush_parameters(load, h0, lam, radius, width, eff)
                sx = 3.0 * eff.shear_modulus / a  # theta = a/(3K)
                row["full_sliding_slip"] = sx / (1.0 - sx) if sx < 1.0 else float("inf")
                if not lo_s - 1e-12 <= row["full_sliding_slip"] <= hi_s + 1e-12:
                    row["note"] += "; full sliding outside the studied slips"
        rows.append(row)
    return pd.DataFrame(rows)


# ------------------------------------------------------------------------------ the rear arc

REAR_MODELS = ("classical", "improved", "unloading")


def rear_arc_comparison(cells: pd.DataFrame, soil, ku_fit: Mapping, *, radius, width) -> pd.DataFrame:
    """Motion resistance at each DEM cell's mean sinkage by the classical wheel (no rear contact),
    the paper's improved model (loading curve on the rear arc, DEM λ) and the wheel with Wong's
    unloading line on its rear arc (k_u from the plates at z_u = h0), with signed relative errors
    against the DEM; the unloading model's own λ = h1/h0 beside the DEM's."""
    rows = []
    for c in cells.itertuples():
        h0 = float(c.sinkage_m)
        lam = float(np.clip(c.rebound_ratio, 0.0, 1.0))
        ku = float(unloading_modulus_at(ku_fit, h0))
        vals = {"classical": tm.classical_forces(h0, radius, width, soil),
                "improved": tm.improved_forces(h0, lam, radius, width, soil)}
        if ku > 0:
            vals["unloading"] = unloading_forces(h0, radius, width, soil, ku)
            lam_u = rebound_height(h0, width, soil, ku) / h0
        else:  # a linear k_u(z_u) fitted elsewhere may reach <= 0 outside its runs' depths: no prediction
            vals["unloading"] = tm.WheelForces(float("nan"), float("nan"))
            lam_u = float("nan")
        for m, f in vals.items():
            rows.append({"model": m, "load_N": c.load_N, "slip": c.slip, "sinkage_m": h0,
                         "motion_resistance_N": f.motion_resistance, "vertical_force_N": f.vertical_force,
                         "dem_motion_resistance_N": c.motion_resistance_N,
                         "rel_error_motion_resistance": (f.motion_resistance - c.motion_resistance_N) /
                         abs(c.motion_resistance_N),
                         "rel_error_vertical_force": (f.vertical_force - c.load_N) / c.load_N,
                         "rebound_ratio": lam if m == "improved" else (lam_u if m == "unloading" else 0.0),
                         "dem_rebound_ratio": lam, "unloading_modulus_Pa_m": ku if m == "unloading" else np.nan})
    return pd.DataFrame(rows)


def rear_arc_choice(comp: pd.DataFrame) -> dict:
    """The rear-arc model the comparison supports: the smallest mean |error| of the motion
    resistance against the DEM, with every model's figure."""
    g = comp.groupby("model")["rel_error_motion_resistance"].apply(lambda e: float(e.abs().mean()))
    gv = comp.groupby("model")["rel_error_vertical_force"].apply(lambda e: float(e.abs().mean()))
    best = str(g.idxmin())
    return {"supported_model": best, "criterion": "smallest mean |relative error| of the motion resistance "
            "against the DEM cell means, at the DEM sinkage",
            "mean_abs_rel_error_motion_resistance": g.to_dict(),
            "mean_abs_rel_error_vertical_force": gv.to_dict()}


# ------------------------------------------------------------------------------ summary text

def _f(x, fmt=".3g"):
    return "–" if x is None or (isinstance(x, float) and not math.isfinite(x)) else format(x, fmt)


def traction_markdown(*, shear: Mapping, errors: pd.DataFrame, saturation: pd.DataFrame,
                      rear: Mapping | None, ku_fit: Mapping | None) -> str:
    """The summary.md section on the shear box, traction against slip and the rear arc."""
    jh = shear["janosi_hanamoto"]
    pk, rs = shear["peak"], shear["residual"]
    conf = jh["confidence"]
    lines = ["## Shear box and traction against slip", "",
             f"Janosi–Hanamoto over {jh['n_curves']} shear curves ({jh['n_points']} samples, lag-1 autocorrelation "
             f"{jh['rho']:.2f}, {jh['n_eff']:.0f} effective): c = {_f(jh['cohesion_Pa'] / 1e3)} kPa "
             f"[{_f(jh['ci']['cohesion_Pa'][0] / 1e3)}, {_f(jh['ci']['cohesion_Pa'][1] / 1e3)}], "
             f"φ = {jh['friction_angle_deg']:.1f}° [{jh['ci']['friction_angle_deg'][0]:.1f}, "
             f"{jh['ci']['friction_angle_deg'][1]:.1f}], K = {jh['shear_modulus_m'] * 1e3:.1f} mm "
             f"[{jh['ci']['shear_modulus_m'][0] * 1e3:.1f}, {jh['ci']['shear_modulus_m'][1] * 1e3:.1f}] "
             f"({conf:.0%} intervals), R² = {jh['r2']:.3f}."
             + (f" On its bound: {', '.join(jh['at_bound'])} (no saturation within the travel)." if jh["at_bound"] else ""),
             "",
             f"- peak line: c = {_f(pk['cohesion_Pa'] / 1e3)} kPa, φ = {pk['friction_angle_deg']:.1f}°; residual line "
             f"(last 20 % of the travel): c = {_f(rs['cohesion_Pa'] / 1e3)} kPa, φ = {rs['friction_angle_deg']:.1f}°",
             f"- travel {shear['travel_m'] * 1e3:.0f} mm; peak at the end of the travel in every run: "
             f"{'yes (the snow had not failed)' if shear['peak_at_end_of_travel'] else 'no'}; "
             f"bonds broken at most {shear['bonds_broken_fraction']:.1%} of the bed's", ""]
    summ = traction_error_summary(errors)
    cols = ["model"] + [c for c in summ.columns if c.startswith("mean_abs")] + ["n_cells"]
    lines += ["Traction predictions at the DEM contact geometry, mean |relative error| against the DEM cell means "
              "(`analysis/traction_errors.csv`):", "", _md(summ[cols]), "",
              "Saturation slip (traction at 95 % of its largest value over the range; `analysis/traction_saturation.csv`):", "",
              _md(saturation[[c for c in ("load_N", "source", "saturation_slip", "range_lower", "range_upper",
                                          "full_sliding_slip", "note") if c in saturation]]), ""]
    if rear is not None and ku_fit is not None:
        lines += ["## Rear arc: unloading line", "",
                  f"Unloading modulus from {ku_fit['n']} plate unload steps: mean k_u = {ku_fit['mean_Pa_m']:.3g} Pa/m "
                  f"[{ku_fit['mean_ci'][0]:.3g}, {ku_fit['mean_ci'][1]:.3g}]; k_u = k_0 + A_u z_u: k_0 = "
                  f"{ku_fit['k0_Pa_m']:.3g} Pa/m [{ku_fit['ci']['k0_Pa_m'][0]:.3g}, {ku_fit['ci']['k0_Pa_m'][1]:.3g}], "
                  f"A_u = {ku_fit['A_u_Pa_m2']:.3g} Pa/m² [{ku_fit['ci']['A_u_Pa_m2'][0]:.3g}, "
                  f"{ku_fit['ci']['A_u_Pa_m2'][1]:.3g}]; used: {ku_fit['model']}.", "",
                  "Motion resistance at the DEM sinkage, mean |relative error| against the DEM: "
                  + ", ".join(f"{m} {v:.1%}" for m, v in rear["mean_abs_rel_error_motion_resistance"].items())
                  + f"; supported: **{rear['supported_model']}** (`analysis/rear_arc.csv`, `analysis/rear_arc.json`).", ""]
    return "\n".join(lines)


def _md(df: pd.DataFrame) -> str:
    cols = list(df.columns)
    out = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for r in df.itertuples(index=False):
        out.append("| " + " | ".join(_f(v, ".4g") if isinstance(v, float) else str(v) for v in r) + " |")
    return "\n".join(out)


# ------------------------------------------------------------------------------ kinematics

def tire_kinematics(ts: pd.DataFrame, slip: float, tire_test: Mapping, radius: float, ramp_s: float = 0.02) -> pd.DataFrame:
    """ω(t) and v(t) of one tire run: v = d x / dt of the tire's measured position (central
    differences), ω as the rig prescribes it (0 through the drop, ramped over ``ramp_s`` to
    (1 + s) v / R); the slip (ω R − v)/v where v > 0."""
    t = ts["time_s"].to_numpy(float)
    v = np.gradient(ts["x_m"].to_numpy(float), t)
    drop, speed = tire_test["drop_time_s"], tire_test["speed_m_s"]
    omega = np.interp(t, [0.0, drop, drop + ramp_s], [0.0, 0.0, (1.0 + slip) * speed / radius])
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.where(v > 0.05 * speed, (omega * radius - v) / v, np.nan)
    return pd.DataFrame({"time_s": t, "omega_rad_s": omega, "speed_m_s": v, "slip": s})
