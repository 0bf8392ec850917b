"""The study's aggregation layer: DEM run summaries -> tables -> fits -> model card and summary.

Pure functions on plain data (the rigs' summary dicts, pandas tables with unit-suffixed columns);
the workflow scripts only read files, call these and write the results. Statistics come from
:mod:`tiresnow.analysis` (scipy/statsmodels): Bekker regression, power-law and quadratic response
surfaces, model errors; cell-mean intervals from statsmodels' ``DescrStatsW``; the λ(Fz, s) and
μ_eq(s) trends from statsmodels OLS. SI units everywhere (the summary prints sinkage in mm only to
sit beside the paper's numbers).

Runs that did not settle are kept in the tables with their flag (``equilibrium`` for plates,
``steady`` for the tire) and left out of every fit and statistic; the summary counts them.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Iterable, Mapping

import numpy as np
import pandas as pd
import statsmodels.formula.api as smf
from statsmodels.stats.weightstats import DescrStatsW

from tiresnow import terramechanics as tm

from .bekker_fit import fit_bekker_table
from .model_errors import KEYS, cell_means, error_summary, predict_models, relative_errors
from .response_surface import PAPER_POWER_LAW, fit_power_law, fit_quadratic_surface

__all__ = [
    "PAPER", "TIRE_QUANTITIES", "COMPARED_MODELS",
    "plate_table", "calibrate_bekker", "bekker_params",
    "tire_table", "steady_runs", "steady_cells", "compare_models",
    "fit_surfaces", "ols_trend", "lookup_table", "model_card", "paper_comparison", "summary_markdown",
    "json_safe",
]

TIRE_QUANTITIES = (
    "sinkage_m", "vertical_force_N", "motion_resistance_N", "traction_N", "longitudinal_force_N",
    "torque_Nm", "mu_eq", "h1_m", "rebound_ratio",
)
"""Per-run steady-state quantities averaged per (load, slip) cell."""

COMPARED_MODELS = ("empirical", "classical", "theoretical", "improved")
"""The model families of REFERENCE.md §4 (Wong-Reece needs shear parameters the study does not fit)."""

PAPER = {
    "bekker": {"k_c": 21000.0, "k_phi": 644.0, "n": 2.8},
    "median_sinkage_mm": {(3000.0, 0.05): 23.4, (3000.0, 0.15): 21.1, (5000.0, 0.05): 31.8, (5000.0, 0.15): 29.9},
    "theory_gap_mm": {3000.0: 2.9, 5000.0: 1.3},
    "median_load_exponent": 0.60,
    "mu_eq_range": (0.21, 0.24),
    "mu_eq_literature": (0.18, 0.28),
    "vertical_error_vs_theory": {"empirical": 0.05, "improved": 0.008},
    "motion_resistance_error_vs_theory": {"empirical": 0.06, "improved": 0.02},
    "power_law": dict(PAPER_POWER_LAW),
    "power_law_r_squared": 0.97,
}
"""The paper's reported numbers (REFERENCE.md §5), for side-by-side comparison, not as targets."""


# ----------------------------------------------------------------------------------------- plates

def plate_table(summaries: Iterable[Mapping]) -> pd.DataFrame:
    """One row per plate run from the rig summaries; ``radius_m`` is renamed ``plate_radius_m``
    (what :func:`fit_bekker_table` reads), ``bed`` is 'standard' or 'deep' and
    ``relative_sinkage`` = sinkage / bed depth [-]. Sorted by bed, radius, load."""
    rows = [dict(s) for s in summaries]
    if not rows:
        raise ValueError("summaries: no plate runs")
    df = pd.DataFrame(rows).rename(columns={"radius_m": "plate_radius_m"})
    for col in ("plate_radius_m", "load_N", "sinkage_m", "equilibrium", "deep_bed", "bed_depth_m"):
        if col not in df:
            raise ValueError(f"plate summaries lack {col!r}; have {sorted(df.columns)}")
    df["equilibrium"] = df["equilibrium"].astype(bool)
    df["deep_bed"] = df["deep_bed"].astype(bool)
    df.insert(0, "bed", np.where(df["deep_bed"], "deep", "standard"))
    df["relative_sinkage"] = df["sinkage_m"] / df["bed_depth_m"]
    return df.sort_values(["bed", "plate_radius_m", "load_N"], ascending=[False, True, True]).reset_index(drop=True)


def _monotone(table: pd.DataFrame, by: str, along: str, increasing: bool) -> dict:
    """Is sinkage strictly monotone in ``along`` within each ``by`` group? Lists the violations."""
    bad = []
    for key, g in table.groupby(by, sort=True):
        z = g.sort_values(along)["sinkage_m"].to_numpy()
        d = np.diff(z)
        if not (np.all(d > 0) if increasing else np.all(d < 0)):
            bad.append(float(key))
    return {"ok": not bad, "violations": bad}


def calibrate_bekker(plates: pd.DataFrame, *, confidence: float = 0.95) -> dict:
    """Bekker k_c, k_phi, n from the standard-bed plate runs at equilibrium, with the checks that
    the fit is about the snow and not the floor (issue 4): sinkage < half the bed depth, rising with
    load, falling with plate size; and the deep-bed control against its standard-bed twin."""
    std = plates[plates["bed"] == "standard"]
    used = std[std["equilibrium"]]
    excluded = std[~std["equilibrium"]][["plate_radius_m", "load_N", "sinkage_m"]].to_dict("records")
    if used["plate_radius_m"].nunique() < 2 or len(used) < 4:
        raise ValueError(
            f"only {len(used)} of {len(std)} standard-bed plate runs reached equilibrium "
            f"(radii {sorted(used['plate_radius_m'].unique())}); the Bekker fit needs >= 4 runs on >= 2 plate sizes: "
            f"raise plate_test.max_time_s or relax the equilibrium tolerances")
    fit = fit_bekker_table(used, confidence=confidence)
    checks = {
        "max_relative_sinkage": float(used["relative_sinkage"].max()),
        "below_half_depth": bool((used["relative_sinkage"] < 0.5).all()),
        "rises_with_load": _monotone(used, "plate_radius_m", "load_N", True),
        "falls_with_radius": _monotone(used, "load_N", "plate_radius_m", False),
    }
    controls = []
    for row in plates[plates["bed"] == "deep"].itertuples(index=False):
        twin = std[np.isclose(std["plate_radius_m"], row.plate_radius_m) & np.isclose(std["load_N"], row.load_N)]
        z_std = float(twin["sinkage_m"].iloc[0]) if len(twin) else float("nan")
        controls.append({
            "plate_radius_m": float(row.plate_radius_m), "load_N": float(row.load_N),
            "sinkage_deep_m": float(row.sinkage_m), "sinkage_standard_m": z_std,
            "bed_depth_deep_m": float(row.bed_depth_m), "equilibrium": bool(row.equilibrium),
            "relative_change": (float(row.sinkage_m) - z_std) / z_std if z_std > 0 else float("nan"),
        })
    return {
        "fit": fit.to_dict(),
        "n_runs": int(len(std)), "n_used": int(len(used)), "excluded_no_equilibrium": excluded,
        "checks": checks, "deep_control": controls,
    }


def bekker_params(calibration: Mapping) -> tm.BekkerParams:
    """The fitted :class:`~tiresnow.terramechanics.BekkerParams` from :func:`calibrate_bekker`'s dict."""
    f = calibration["fit"]
    return tm.BekkerParams(f["k_c"], f["k_phi"], f["n"])


# ------------------------------------------------------------------------------------------- tire

def tire_table(summaries: Iterable[Mapping]) -> pd.DataFrame:
    """One row per tire run from the rig summaries, sorted by load, slip, repeat."""
    rows = [dict(s) for s in summaries]
    if not rows:
        raise ValueError("summaries: no tire runs")
    df = pd.DataFrame(rows)
    need = ("load_N", "slip", "repeat", "steady", *TIRE_QUANTITIES)
    missing = [c for c in need if c not in df]
    if missing:
        raise ValueError(f"tire summaries lack {missing}; have {sorted(df.columns)}")
    df["steady"] = df["steady"].astype(bool)
    df["repeat"] = df["repeat"].astype(int)
    return df.sort_values(["load_N", "slip", "repeat"]).reset_index(drop=True)


def steady_runs(runs: pd.DataFrame) -> pd.DataFrame:
    """The runs that reached steady state (the only ones any statistic uses)."""
    return runs[runs["steady"]].reset_index(drop=True)


def _t_interval(x: np.ndarray, confidence: float) -> tuple[float, float]:
    x = x[np.isfinite(x)]
    if x.size < 2:
        return float("nan"), float("nan")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        lo, hi = DescrStatsW(x).tconfint_mean(alpha=1.0 - confidence)
    return float(lo), float(hi)


def steady_cells(runs: pd.DataFrame, *, confidence: float = 0.95) -> pd.DataFrame:
    """Per (load, slip) cell of steady runs: mean ``<q>``, ``<q>_std``, ``<q>_median``,
    ``<q>_ci_lower``/``<q>_ci_upper`` (Student-t interval of the mean), ``n_runs`` (steady) and
    ``n_runs_total`` (all runs of the cell)."""
    used = steady_runs(runs)
    if used.empty:
        raise ValueError("no tire run reached steady state; nothing to average")
    q = list(TIRE_QUANTITIES)
    cells = cell_means(used, quantities=q)
    g = used.groupby(list(KEYS), sort=True)
    med = g[q].median().add_suffix("_median").reset_index()
    cells = cells.merge(med, on=list(KEYS))
    ci = []
    for key, grp in g:
        row = dict(zip(KEYS, key))
        for c in q:
            row[f"{c}_ci_lower"], row[f"{c}_ci_upper"] = _t_interval(grp[c].to_numpy(float), confidence)
        ci.append(row)
    cells = cells.merge(pd.DataFrame(ci), on=list(KEYS))
    total = runs.groupby(list(KEYS), sort=True).size().rename("n_runs_total").reset_index()
    return cells.merge(total, on=list(KEYS), how="left")


def compare_models(
    cells: pd.DataFrame, soil: tm.BekkerParams, *, radius: float, width: float,
    epsilon="consistent", rebound_ratio="dem",
) -> dict:
    """Each model of :data:`COMPARED_MODELS` per cell, and its signed relative errors against the
    DEM cell means and (the paper's comparison) against the theoretical model.

    ``epsilon``: a number, or 'consistent' (the classical-consistent value at the median DEM
    sinkage of the cells). ``rebound_ratio``: 'dem' (each cell's measured mean λ, clipped to
    [0, 1]) or a number. A model that cannot be evaluated (e.g. Bekker's closed form needs n < 3)
    is skipped with its reason in ``skipped``; warnings (e.g. small-sinkage) land in ``warnings``.
    Returns predictions, errors_vs_dem, errors_vs_theoretical (tables), their summaries, and the
    epsilon / λ used.
    """
    r, b = float(radius), float(width)
    ref = cells[[*KEYS, "sinkage_m", "vertical_force_N", "motion_resistance_N", "rebound_ratio"]].copy()
    notes = []
    if epsilon == "consistent":
        z_med = float(np.median(ref["sinkage_m"]))
        eps = tm.consistent_epsilon(z_med, r, b, soil)
        eps_note = f"consistent with the classical integral at the median DEM sinkage {z_med * 1e3:.2f} mm"
    else:
        eps, eps_note = float(epsilon), "from config"
    if rebound_ratio == "dem":
        raw = ref["rebound_ratio"].to_numpy(float)
        clipped = np.clip(raw, 0.0, 1.0)
        if np.any(clipped != raw):
            notes.append(f"{int(np.sum(clipped != raw))} cell mean(s) of λ outside [0, 1] clipped")
        ref["rebound_ratio"] = clipped
        lam_arg, lam_note = None, "each cell's DEM-measured mean"
    else:
        lam_arg, lam_note = float(rebound_ratio), "from config (every cell)"
    parts, skipped = [], {}
    for m in COMPARED_MODELS:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            try:
                parts.append(predict_models(ref, radius=r, width=b, soil=soil, epsilon=eps,
                                            rebound_ratio=lam_arg, models=[m]))
            except ValueError as err:
                skipped[m] = str(err)
        by_kind: dict = {}
        for w in caught:
            by_kind.setdefault(w.category.__name__, []).append(str(w.message))
        notes += [f"{m}: {kind} in {len(msgs)} cell(s), e.g. {msgs[0]}" for kind, msgs in by_kind.items()]
    if not parts:
        raise ValueError(f"no model could be evaluated: {skipped}")
    pred = pd.concat(parts, ignore_index=True)
    quantities = ["sinkage_m", "vertical_force_N", "motion_resistance_N"]
    err_dem = relative_errors(pred, ref[[*KEYS, *quantities]])
    out = {
        "predictions": pred, "errors_vs_dem": err_dem, "summary_vs_dem": error_summary(err_dem),
        "errors_vs_theoretical": None, "summary_vs_theoretical": None,
        "epsilon": float(eps), "epsilon_source": eps_note, "rebound_ratio_source": lam_note,
        "radius_m": r, "width_m": b, "skipped": skipped, "warnings": notes,
    }
    if "theoretical" not in skipped:
        theo = pred[pred["model"] == "theoretical"]
        others = pred[pred["model"] != "theoretical"]
        if not others.empty:
            err_th = relative_errors(others, theo)
            out["errors_vs_theoretical"] = err_th
            out["summary_vs_theoretical"] = error_summary(err_th)
    return out


def fit_surfaces(runs: pd.DataFrame, *, confidence: float = 0.95) -> dict:
    """Response surfaces of steady sinkage on (Fz, s) over the steady runs: the paper's power law
    h = a Fz^b (1 - c s) and the full quadratic (statsmodels OLS). The quadratic needs three levels
    of each factor to be identified; with fewer it is skipped and the reason given."""
    used = steady_runs(runs)
    if used["load_N"].nunique() < 2 or used["slip"].nunique() < 2 or len(used) < 4:
        raise ValueError(
            f"only {len(used)} of {len(runs)} tire runs reached steady state, at loads "
            f"{sorted(used['load_N'].unique())} and slips {sorted(used['slip'].unique())}; the response surface "
            f"needs >= 4 steady runs over >= 2 loads and >= 2 slips: lengthen tire_test.travel_m or shorten "
            f"tire_test.steady_window_s")
    power = fit_power_law(used["load_N"], used["slip"], used["sinkage_m"], confidence=confidence)
    n_loads, n_slips = used["load_N"].nunique(), used["slip"].nunique()
    quad, reason = None, None
    if n_loads < 3 or n_slips < 3:
        reason = (f"a second-order surface needs >= 3 levels of each factor; the study has "
                  f"{n_loads} load(s) and {n_slips} slip(s)")
    else:
        try:
            quad = fit_quadratic_surface(used)
        except ValueError as err:
            reason = str(err)
    return {"power_law": power, "quadratic": quad, "quadratic_skipped": reason, "n_obs": int(len(used))}


def ols_trend(table: pd.DataFrame, formula: str, *, confidence: float = 0.95):
    """statsmodels OLS of ``formula`` on ``table``; returns (JSON-ready dict, results object)."""
    res = smf.ols(formula, data=table).fit()
    ci = res.conf_int(alpha=1.0 - confidence)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        r2 = float(res.rsquared)
    return {
        "formula": formula, "params": res.params.to_dict(), "stderr": res.bse.to_dict(),
        "ci_lower": ci[0].to_dict(), "ci_upper": ci[1].to_dict(), "p_values": res.pvalues.to_dict(),
        "r_squared": r2, "n_obs": int(res.nobs), "confidence": confidence,
    }, res


LAMBDA_FORMULA = "rebound_ratio ~ load_N + slip"
MU_FORMULA = "mu_eq ~ slip"
FORCE_FORMULAS = {
    "vertical_force_N": "vertical_force_N ~ load_N * slip",
    "motion_resistance_N": "motion_resistance_N ~ load_N * slip",
}


def _predict_ols(res, grid: pd.DataFrame, confidence: float, name: str) -> pd.DataFrame:
    frame = res.get_prediction(grid).summary_frame(alpha=1.0 - confidence).reset_index(drop=True)
    return pd.DataFrame({name: frame["mean"], f"{name}_ci_lower": frame["mean_ci_lower"],
                         f"{name}_ci_upper": frame["mean_ci_upper"]})


def lookup_table(runs: pd.DataFrame, surfaces: Mapping, soil: tm.BekkerParams, *, radius: float, width: float,
                 n_loads: int = 11, n_slips: int = 11, confidence: float = 0.95) -> tuple[pd.DataFrame, dict]:
    """The traction-control lookup over a (Fz, s) grid spanning the studied ranges (no
    extrapolation): sinkage from the power-law surface, vertical force and motion resistance from
    OLS surfaces of the DEM runs, λ(Fz, s) and μ_eq(s) from OLS trends, each with its confidence
    interval of the mean; and the improved model's motion resistance at that sinkage and λ.
    Returns (table, trend fits as JSON-ready dicts)."""
    used = steady_runs(runs)
    loads = np.linspace(used["load_N"].min(), used["load_N"].max(), n_loads)
    slips = np.linspace(used["slip"].min(), used["slip"].max(), n_slips)
    f, s = (a.ravel() for a in np.meshgrid(loads, slips, indexing="ij"))
    grid = pd.DataFrame({"load_N": f, "slip": s})
    power = surfaces["power_law"]
    sink = power.predict(f, s, alpha=1.0 - confidence)
    table = grid.assign(sinkage_m=sink["mean"].to_numpy(), sinkage_m_ci_lower=sink["mean_ci_lower"].to_numpy(),
                        sinkage_m_ci_upper=sink["mean_ci_upper"].to_numpy())
    fits = {}
    for col, formula in FORCE_FORMULAS.items():
        fits[col], res = ols_trend(used, formula, confidence=confidence)
        table = pd.concat([table, _predict_ols(res, grid, confidence, col)], axis=1)
    fits["mu_eq"], res = ols_trend(used, MU_FORMULA, confidence=confidence)
    table = pd.concat([table, _predict_ols(res, grid, confidence, "mu_eq")], axis=1)
    fits["rebound_ratio"], res = ols_trend(used, LAMBDA_FORMULA, confidence=confidence)
    lam = _predict_ols(res, grid, confidence, "rebound_ratio").clip(0.0, 1.0)
    table = pd.concat([table, lam], axis=1)
    rx = []
    for h, l in zip(table["sinkage_m"], table["rebound_ratio"]):
        try:
            rx.append(tm.improved_motion_resistance(h, l, width, soil))
        except ValueError:
            rx.append(float("nan"))
    table["motion_resistance_improved_N"] = rx
    return table, fits


LOOKUP_COLUMNS = {
    "load_N": "vertical load Fz [N] (grid)",
    "slip": "longitudinal slip s = (omega R - v)/v [-] (grid)",
    "sinkage_m": "steady sinkage h0 [m], power-law surface h = a Fz^b (1 - c s) fitted to the DEM runs",
    "vertical_force_N": "steady vertical contact force [N], OLS surface of the DEM runs",
    "motion_resistance_N": "steady motion resistance Rx [N], OLS surface of the DEM runs",
    "mu_eq": "equivalent friction coefficient [-], OLS trend mu_eq ~ s of the DEM runs",
    "rebound_ratio": "lambda = h1/h0 [-], OLS trend of the DEM runs, clipped to [0, 1]",
    "motion_resistance_improved_N": "improved-model Rx [N] at the tabulated sinkage and lambda (fitted Bekker snow)",
    "*_ci_lower / *_ci_upper": "confidence interval of the mean at the config's analysis.confidence",
}


def json_safe(obj):
    """A copy of ``obj`` (dicts, lists, numbers) for strict JSON: numpy scalars to Python numbers,
    NaN and infinities to None (null), tuple keys to strings."""
    if isinstance(obj, Mapping):
        return {(k if isinstance(k, str) else str(k)): json_safe(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple, np.ndarray)):
        return [json_safe(v) for v in obj]
    if isinstance(obj, np.generic):
        obj = obj.item()
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


def _strip(d: Mapping, drop=("residuals_m", "covariance")) -> dict:
    return {k: v for k, v in d.items() if k not in drop}


def model_card(*, cfg: Mapping, config_hash: str, calibration: Mapping, surfaces: Mapping, trends: Mapping,
               cells: pd.DataFrame, tire: Mapping, version: str, lookup_file: str = "lookup_table.csv") -> dict:
    """What an EV traction controller loads: the fitted snow, the sinkage surface, λ(Fz, s), μ_eq(s)
    with their intervals, the validity range and provenance (config hash, package version)."""
    conf = cfg["analysis"]["confidence"]
    mu_cells = []
    for s, g in cells.groupby("slip", sort=True):
        mu_cells.append({"slip": float(s), "mu_eq": float(g["mu_eq"].mean()),
                         "mu_eq_cell_min": float(g["mu_eq"].min()), "mu_eq_cell_max": float(g["mu_eq"].max())})
    lam_cells = cells[[*KEYS, "rebound_ratio", "rebound_ratio_ci_lower", "rebound_ratio_ci_upper", "n_runs"]]
    quad = surfaces.get("quadratic")
    return json_safe({
        "card": "tiresnow tire-snow model card",
        "card_version": 1,
        "run": cfg["run"],
        "config_hash": config_hash,
        "tiresnow_version": version,
        "confidence": conf,
        "tire": dict(tire),
        "snow": {"density_kg_m3": cfg["snow"]["density_kg_m3"], "particle_radius_m": cfg["snow"]["particle_radius_m"],
                 "young_modulus_Pa": cfg["snow"]["young_modulus_Pa"]},
        "validity": {"load_N": [float(cells["load_N"].min()), float(cells["load_N"].max())],
                     "slip": [float(cells["slip"].min()), float(cells["slip"].max())],
                     "speed_m_s": cfg["tire_test"]["speed_m_s"],
                     "note": "fitted inside these ranges only; the lookup table does not extrapolate"},
        "bekker": _strip(calibration["fit"]),
        "sinkage_power_law": _strip(surfaces["power_law"].to_dict()),
        "sinkage_quadratic": None if quad is None else quad.to_dict(),
        "sinkage_quadratic_skipped": surfaces.get("quadratic_skipped"),
        "rebound_ratio": {"trend": trends["rebound_ratio"], "cells": lam_cells.to_dict("records")},
        "mu_eq": {"trend": trends["mu_eq"], "per_slip": mu_cells},
        "forces": {k: trends[k] for k in FORCE_FORMULAS},
        "lookup_table": {"file": lookup_file, "columns": LOOKUP_COLUMNS},
    })


# ---------------------------------------------------------------------------------------- summary

def _cell(cells: pd.DataFrame, load: float, slip: float):
    hit = cells[np.isclose(cells["load_N"], load) & np.isclose(cells["slip"], slip)]
    return None if hit.empty else hit.iloc[0]


def _mean_abs(errors: pd.DataFrame | None, model: str, col: str, slip: float | None = None) -> float:
    if errors is None:
        return float("nan")
    e = errors[errors["model"] == model]
    if slip is not None:
        e = e[np.isclose(e["slip"], slip)]
    return float(e[col].abs().mean()) if len(e) else float("nan")


def paper_comparison(cells: pd.DataFrame, runs: pd.DataFrame, models: Mapping, surfaces: Mapping,
                     calibration: Mapping) -> list[dict]:
    """Rows (quantity, paper, ours, note) for the paper's reported numbers (REFERENCE.md §5)."""
    rows = []

    def add(what, paper, ours, note=""):
        rows.append({"quantity": what, "paper": paper, "ours": ours, "note": note})

    fit = calibration["fit"]
    add("Bekker k_c, k_phi, n", "21000, 644, 2.8 (units not stated)",
        f"{fit['k_c']:.4g} N/m^(n+1), {fit['k_phi']:.4g} N/m^(n+2), {fit['n']:.3g}",
        "paper's units unknown: not transferable")
    for (load, slip), mm in PAPER["median_sinkage_mm"].items():
        c = _cell(cells, load, slip)
        ours = "cell not in this study" if c is None else f"{c['sinkage_m_median'] * 1e3:.1f} mm (n = {int(c['n_runs'])})"
        add(f"median steady sinkage, {load / 1e3:g} kN, s = {slip:.0%}", f"{mm} mm", ours)
    loads = sorted(cells["load_N"].unique())
    s0 = float(cells["slip"].min())
    lo, hi = _cell(cells, loads[0], s0), _cell(cells, loads[-1], s0)
    if lo is not None and hi is not None and loads[-1] > loads[0]:
        expo = math.log(hi["sinkage_m_median"] / lo["sinkage_m_median"]) / math.log(loads[-1] / loads[0])
        add(f"load exponent of the medians ({loads[0] / 1e3:g}->{loads[-1] / 1e3:g} kN, s = {s0:.0%})",
            "0.60 (3->5 kN)", f"{expo:.2f}")
    pred = models["predictions"]
    theo = pred[pred["model"] == "theoretical"]
    if not theo.empty:
        used = steady_runs(runs)
        for load in loads:
            t = float(theo[np.isclose(theo["load_N"], load)]["sinkage_m"].iloc[0])
            sel = cells[np.isclose(cells["load_N"], load)]
            gap = float((t - sel["sinkage_m_median"]).max())
            below = bool((used[np.isclose(used["load_N"], load)]["sinkage_m"] < t).all())
            paper = PAPER["theory_gap_mm"].get(float(load))
            add(f"largest gap theory - median, {load / 1e3:g} kN", "—" if paper is None else f"{paper} mm, all below",
                f"{gap * 1e3:.1f} mm, {'all' if below else 'not all'} runs below", f"theory {t * 1e3:.1f} mm")
    mu = cells["mu_eq"]
    add("equivalent friction coefficient", "0.21–0.24 (literature 0.18 ice – 0.28 snow)",
        f"{mu.min():.3f}–{mu.max():.3f} (cell means)")
    err = models.get("errors_vs_theoretical")
    s_hi = float(cells["slip"].max())
    for model, paper in (("empirical", "≈ 5 %"), ("improved", "< 1 % (0.8 % at s = 15 %)")):
        v = _mean_abs(err, model, "rel_error_vertical_force")
        vh = _mean_abs(err, model, "rel_error_vertical_force", s_hi)
        add(f"vertical-force error vs theory, {model}", paper, f"{v:.1%} mean abs. error ({vh:.1%} at s = {s_hi:.0%})",
            "at the DEM sinkage; paper: vertical stress")
    for model, paper in (("empirical", "≈ 6 %"), ("improved", "≈ 2 %")):
        v = _mean_abs(err, model, "rel_error_motion_resistance")
        add(f"motion-resistance error vs theory, {model}", paper, f"{v:.1%} mean abs. error")
    p = surfaces["power_law"]
    add("response surface h = a Fz^b (1 - c s)", "a = 0.021, b = 0.55, c = 0.12, R² = 0.97 (units of h unstated)",
        f"a = {p.a * 1e3:.3g} mm/N^b, b = {p.b:.3f}, c = {p.c:.3f}, R² = {p.r_squared:.3f}",
        f"p(b) = {p.p_values['b']:.2g}, p(c) = {p.p_values['c']:.2g}")
    return rows


def _md_table(df: pd.DataFrame, floatfmt: str = ".4g") -> str:
    cols = list(df.columns)
    out = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for row in df.itertuples(index=False):
        cells = [format(v, floatfmt) if isinstance(v, (float, np.floating)) else str(v) for v in row]
        cells = [c.replace("|", "\\|") for c in cells]
        out.append("| " + " | ".join(cells) + " |")
    return "\n".join(out)


def summary_markdown(*, cfg: Mapping, config_hash: str, plates: pd.DataFrame, calibration: Mapping,
                     runs: pd.DataFrame, cells: pd.DataFrame, models: Mapping, surfaces: Mapping,
                     wall_time_s: float | None = None) -> str:
    """The study's results summary (``results/{run}/summary.md``): what ran, what was left out and
    why, the fits, and the paper's reported numbers beside ours."""
    fit, chk = calibration["fit"], calibration["checks"]
    used = steady_runs(runs)
    lines = [
        f"# tiresnow study `{cfg['run']}`", "",
        f"Config hash `{config_hash[:16]}`; tire {cfg['tire_test']['size_code']} (R = {models['radius_m']:.4f} m, "
        f"B = {models['width_m']:.3f} m); grain radius {cfg['snow']['particle_radius_m'] * 1e3:g} mm "
        f"(paper: 2 mm). Paper: Gu et al. 2025, WEVJ 16(8) 466.", "",
        "## Runs", "",
        f"- plate runs: {calibration['n_used']} of {calibration['n_runs']} reached equilibrium and enter the Bekker fit"
        + (f"; left out: {calibration['excluded_no_equilibrium']}" if calibration["excluded_no_equilibrium"] else ""),
        f"- tire runs: {len(used)} of {len(runs)} reached steady state; cells {len(cells)}"
        f" ({runs['load_N'].nunique()} loads × {runs['slip'].nunique()} slips × up to {runs['repeat'].nunique()} repeats)",
    ]
    unsteady = runs[~runs["steady"]]
    if len(unsteady):
        lines.append("- not steady (excluded): " + ", ".join(
            f"{r.load_N:g} N / s = {r.slip:g} / repeat {r.repeat}" for r in unsteady.itertuples()))
    dem_wall = float(plates["wall_time_s"].sum() + runs["wall_time_s"].sum()) if "wall_time_s" in runs else float("nan")
    lines.append(f"- DEM wall time, sum over runs: {dem_wall / 60:.1f} min"
                 + (f"; workflow benchmarks total {wall_time_s / 60:.1f} min" if wall_time_s else ""))
    lines += ["", "## Bekker calibration (plates)", "",
              f"k_c = {fit['k_c']:.4g} N/m^(n+1) [{fit['ci']['k_c'][0]:.4g}, {fit['ci']['k_c'][1]:.4g}], "
              f"k_phi = {fit['k_phi']:.4g} N/m^(n+2) [{fit['ci']['k_phi'][0]:.4g}, {fit['ci']['k_phi'][1]:.4g}], "
              f"n = {fit['n']:.3f} [{fit['ci']['n'][0]:.3f}, {fit['ci']['n'][1]:.3f}] "
              f"({fit['confidence']:.0%} intervals), R² = {fit['r_squared']:.3f}, {fit['n_obs']} runs.", "",
              f"- largest sinkage / bed depth: {chk['max_relative_sinkage']:.2f} "
              f"({'below' if chk['below_half_depth'] else 'NOT below'} one half: "
              f"{'the fit is about the snow' if chk['below_half_depth'] else 'the floor shapes the fit'})",
              f"- sinkage rises with load at every radius: {'yes' if chk['rises_with_load']['ok'] else 'no, radii ' + str(chk['rises_with_load']['violations'])}",
              f"- sinkage falls with plate size at every load: {'yes' if chk['falls_with_radius']['ok'] else 'no, loads ' + str(chk['falls_with_radius']['violations'])}"]
    for c in calibration["deep_control"]:
        lines.append(f"- deep-bed control (r = {c['plate_radius_m']:g} m, {c['load_N']:g} N, bed {c['bed_depth_deep_m']:g} m): "
                     f"sinkage {c['sinkage_deep_m'] * 1e3:.1f} mm vs {c['sinkage_standard_m'] * 1e3:.1f} mm on the standard bed "
                     f"({c['relative_change']:+.0%}, the floor's share)")
    lines += ["", "## The paper's numbers beside ours", "",
              _md_table(pd.DataFrame(paper_comparison(cells, runs, models, surfaces, calibration))), "",
              "The paper's regression does not reproduce its own medians in any unit, and its slip term is "
              "weaker than its medians' trend (REFERENCE.md §5); the comparison is side by side, not a target.", "",
              "## Model errors against the DEM cell means", "",
              f"epsilon = {models['epsilon']:.4f} ({models['epsilon_source']}); λ: {models['rebound_ratio_source']}.", ""]
    summ = models["summary_vs_dem"]
    cols = ["model"] + [c for c in summ.columns if c.startswith("mean_abs")] + ["n_cells"]
    lines.append(_md_table(summ[cols], ".3g"))
    if models["skipped"]:
        lines += ["", "Skipped models: " + "; ".join(f"{k}: {v}" for k, v in models["skipped"].items())]
    if models["warnings"]:
        lines += ["", "Warnings: " + "; ".join(models["warnings"])]
    p = surfaces["power_law"]
    lines += ["", "## Response surface", "",
              f"h = a Fz^b (1 - c s): a = {p.a:.4g} m/N^b [{p.ci['a'][0]:.3g}, {p.ci['a'][1]:.3g}], "
              f"b = {p.b:.4f} [{p.ci['b'][0]:.4f}, {p.ci['b'][1]:.4f}], c = {p.c:.4f} [{p.ci['c'][0]:.4f}, {p.ci['c'][1]:.4f}]; "
              f"R² = {p.r_squared:.3f}, {p.n_obs} runs."]
    quad = surfaces.get("quadratic")
    if quad is not None:
        lines.append(f"Quadratic surface: R² = {quad.r_squared:.3f}, adjusted {quad.adj_r_squared:.3f}, "
                     f"F-test p = {quad.f_pvalue:.2g}.")
    else:
        lines.append(f"Quadratic surface skipped: {surfaces.get('quadratic_skipped')}.")
    lines += ["", "## Files", "",
              "`calibration/` plate table, Bekker fit; `tire/steady_state.*` every tire run; `analysis/` model "
              "predictions and errors, response surfaces; `figures/`; `export/model_card.json` + "
              "`export/lookup_table.csv`; each DEM run's directory holds `timeseries.csv`, `summary.json`, "
              "`recording.rrd` (open with `rerun <file>`).", ""]
    return "\n".join(lines)
