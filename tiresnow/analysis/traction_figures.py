"""Figures of the shear box, traction against slip, the tire's kinematics and the rear arc (the
paper's figures 13–14 kinds and the traction curves a controller uses). Like
:mod:`.figures`: tables in, :class:`matplotlib.figure.Figure` out (no pyplot).

- :func:`shear_curves`         τ against shear displacement per normal stress, with the fit; τ at the end of travel against σ
- :func:`traction_vs_slip`     traction and net traction coefficient against slip per load: DEM (CI), models (band)
- :func:`tire_forces_vs_slip`  traction, torque, drawbar pull, motion resistance against slip per load
- :func:`kinematics`           ω(t) and v(t) per cell
- :func:`rear_arc`             motion resistance: DEM against classical, improved and unloading-line models
- :func:`unloading_modulus`    plate unloading modulus k_u against the unloading depth, with the fit
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from .figures import _colors, _figure
from .shear_fit import janosi_hanamoto_stress

SOURCE_STYLE = {
    "wong_reece": {"ls": "-", "label": "Wong–Reece (weaker of snow / interface)"},
    "wong_reece_snow": {"ls": "--", "label": "Wong–Reece (snow's box parameters)"},
    "brush": {"ls": ":", "label": "brush (snow adaptation)"},
}
KPA, MM = 1e-3, 1e3


def shear_curves(frames: Sequence[pd.DataFrame], summaries: Sequence[Mapping], fit: Mapping) -> Figure:
    """Left: shear stress [kPa] against shear displacement [mm], one colour per normal stress
    (solid: DEM; dashed: the Janosi–Hanamoto fit at the run's σ). Right: τ at the end of the travel
    against σ, with the fitted limit c + σ tan φ."""
    fig, ax = _figure(1, 2, width=10.0, height=4.0)
    cols = _colors(len(frames))
    order = np.argsort([s["normal_stress_nominal_Pa"] for s in summaries])
    for c, k in zip(cols, order):
        ts, s = frames[k], summaries[k]
        d = ts[(ts["time_s"] >= s["shear_start_s"]) & (ts["shear_displacement_m"] > 0)]
        j = d["shear_displacement_m"].to_numpy()
        ax[0, 0].plot(j * MM, d["shear_stress_Pa"] * KPA, color=c, lw=1.2,
                      label=f"σ ≈ {s['normal_stress_Pa'] * KPA:.0f} kPa")
        ax[0, 0].plot(j * MM, janosi_hanamoto_stress(j, d["normal_stress_Pa"].to_numpy(), fit["cohesion_Pa"],
                                                     fit["friction_angle_rad"], fit["shear_modulus_m"]) * KPA,
                      color=c, ls="--", lw=1.0)
        ax[0, 1].plot(s["peak_normal_stress_Pa"] * KPA, s["peak_shear_stress_Pa"] * KPA, "o", color=c)
    sig = np.linspace(0, max(s["peak_normal_stress_Pa"] for s in summaries) * 1.1, 50)
    ax[0, 1].plot(sig * KPA, (fit["cohesion_Pa"] + sig * math.tan(fit["friction_angle_rad"])) * KPA, "k--",
                  label=f"JH limit c + σ tan φ (c = {fit['cohesion_Pa'] * KPA:.0f} kPa, φ = {fit['friction_angle_deg']:.0f}°)")
    ax[0, 0].set(xlabel="shear displacement j [mm]", ylabel="shear stress τ [kPa]",
                 title="shear box (solid: DEM; dashed: Janosi–Hanamoto fit)")
    ax[0, 0].legend(fontsize=8)
    ax[0, 1].set(xlabel="normal stress σ [kPa]", ylabel="largest τ over the travel [kPa]", xlim=(0, None), ylim=(0, None))
    ax[0, 1].legend(fontsize=8)
    return fig


def traction_vs_slip(curves: pd.DataFrame, saturation: pd.DataFrame | None = None) -> Figure:
    """Top row: traction coefficient (traction / Fz) against slip, one panel per load: DEM means with
    confidence intervals (markers), each model with its band from the shear fit's uncertainty;
    grey: the DEM's studied slips; ticks: each model's saturation slip. Bottom row: net traction
    coefficient (longitudinal force / Fz), DEM and Wong–Reece."""
    loads = sorted(curves["load_N"].unique())
    fig, ax = _figure(2, len(loads), width=4.0 * len(loads), height=6.4, sharey="row")
    dem = curves[curves["source"] == "dem"]
    lo_s, hi_s = dem["slip"].min(), dem["slip"].max()
    for k, load in enumerate(loads):
        for row, (col, lo, hi, ylabel) in enumerate(
                (("traction_coefficient", "traction_ci_lower_N", "traction_ci_upper_N", "traction / Fz"),
                 ("net_traction_coefficient", "net_traction_coefficient_ci_lower", "net_traction_coefficient_ci_upper",
                  "net traction coefficient (Fx / Fz)"))):
            a = ax[row, k]
            a.axvspan(lo_s, hi_s, color="0.9", zorder=0)
            d = dem[dem["load_N"] == load]
            scale = load if row == 0 else 1.0
            err = np.vstack([d[col] - d[lo] / scale, d[hi] / scale - d[col]])
            a.errorbar(d["slip"], d[col], yerr=np.abs(err), fmt="ko", ms=4, capsize=3, label="DEM (mean, CI)", zorder=3)
            for src, st in SOURCE_STYLE.items():
                m = curves[(curves["source"] == src) & (curves["load_N"] == load)].sort_values("slip")
                if m.empty or not np.isfinite(m[col]).any():
                    continue
                line, = a.plot(m["slip"], m[col], ls=st["ls"], label=st["label"])
                if np.isfinite(m[lo]).all():
                    a.fill_between(m["slip"], m[lo] / scale, m[hi] / scale, color=line.get_color(), alpha=0.15)
                if saturation is not None and row == 0:
                    sat = saturation[(saturation["source"] == src) & (saturation["load_N"] == load)]
                    if len(sat) and np.isfinite(sat["saturation_slip"].iloc[0]):
                        a.axvline(sat["saturation_slip"].iloc[0], color=line.get_color(), ls=st["ls"], lw=0.8)
            a.set(xlabel="slip s", ylabel=ylabel if k == 0 else None, xlim=(0, 1))
            if row == 0:
                a.set_title(f"Fz = {load / 1e3:g} kN")
    ax[0, 0].legend(fontsize=7)
    return fig


def tire_forces_vs_slip(cells: pd.DataFrame, pred: pd.DataFrame) -> Figure:
    """Traction, driving torque, drawbar pull (net longitudinal force) and motion resistance against
    slip, one colour per load: DEM cell means with confidence intervals (markers), Wong–Reece
    (solid) and brush (dotted, traction and torque) at the DEM contact geometry."""
    fig, ax = _figure(2, 2, width=9.0, height=6.6)
    panels = (("traction_N", "traction [N]"), ("torque_Nm", "driving torque [N m]"),
              ("longitudinal_force_N", "drawbar pull Fx [N]"), ("motion_resistance_N", "motion resistance [N]"))
    loads = sorted(cells["load_N"].unique())
    for (q, label), a in zip(panels, ax.flat):
        for c, load in zip(_colors(len(loads)), loads):
            d = cells[cells["load_N"] == load].sort_values("slip")
            lo, hi = f"{q}_ci_lower", f"{q}_ci_upper"
            yerr = np.abs(np.vstack([d[q] - d[lo], d[hi] - d[q]])) if lo in d else None
            a.errorbar(d["slip"], d[q], yerr=yerr, fmt="o", color=c, ms=4, capsize=3, label=f"DEM {load / 1e3:g} kN")
            for src, ls in (("wong_reece", "-"), ("brush", ":")):
                m = pred[(pred["model"] == src) & (pred["load_N"] == load)].sort_values("slip")
                if len(m) and np.isfinite(m[q]).any():
                    a.plot(m["slip"], m[q], ls=ls, color=c)
        a.set(xlabel="slip s", ylabel=label)
    ax[0, 0].legend(fontsize=7, title="lines: Wong–Reece (solid), brush (dotted)", title_fontsize=7)
    return fig


def kinematics(series: Mapping, radius: float) -> Figure:
    """ω(t) [rad/s] (top) and v(t) [m/s] (bottom) of the tire, one line per (load, slip) cell
    (its first repeat): v from the tire's measured x position, ω as prescribed by the rig."""
    fig, ax = _figure(2, 1, width=7.0, height=5.6, sharex=True)
    keys = sorted(series)
    for c, key in zip(_colors(len(keys)), keys):
        d = series[key]
        ax[0, 0].plot(d["time_s"], d["omega_rad_s"], color=c, lw=1.0, label=f"{key[0] / 1e3:g} kN, s = {key[1]:g}")
        ax[1, 0].plot(d["time_s"], d["speed_m_s"], color=c, lw=1.0)
    ax[0, 0].set(ylabel="angular speed ω [rad/s]", title=f"tire kinematics (R = {radius:.4f} m)")
    ax[1, 0].set(xlabel="time [s]", ylabel="ground speed v [m/s]")
    ax[0, 0].legend(fontsize=7, ncol=2)
    return fig


def rear_arc(comp: pd.DataFrame) -> Figure:
    """Left: motion resistance [N] per cell (load, slip): DEM (black) and the classical wheel, the
    paper's improved model (loading curve on the rear arc, DEM λ) and the wheel with Wong's
    unloading line on the rear arc, all at the DEM sinkage. Right: λ = h1/h0, DEM against the
    unloading-line model's own prediction."""
    fig, ax = _figure(1, 2, width=10.0, height=4.0)
    cells = comp[comp["model"] == "classical"].reset_index(drop=True)
    x = np.arange(len(cells))
    labels = [f"{r.load_N / 1e3:g}/{r.slip:g}" for r in cells.itertuples()]
    ax[0, 0].plot(x, cells["dem_motion_resistance_N"], "ko", label="DEM")
    for m, mk in (("classical", "v"), ("improved", "D"), ("unloading", "s")):
        d = comp[comp["model"] == m].reset_index(drop=True)
        ax[0, 0].plot(x, d["motion_resistance_N"], mk, ls="-", lw=0.8, label=m)
    ax[0, 0].set(ylabel="motion resistance [N]", xlabel="cell (kN / slip)")
    ax[0, 0].set_xticks(x, labels, rotation=60, fontsize=7)
    ax[0, 0].legend(fontsize=8)
    u = comp[comp["model"] == "unloading"].reset_index(drop=True)
    ax[0, 1].plot(x, u["dem_rebound_ratio"], "ko", label="DEM λ")
    ax[0, 1].plot(x, u["rebound_ratio"], "s-", lw=0.8, label="unloading line: k h0^(n−1)/k_u")
    ax[0, 1].set(ylabel="λ = h1 / h0", xlabel="cell (kN / slip)", ylim=(0, 1.05))
    ax[0, 1].set_xticks(x, labels, rotation=60, fontsize=7)
    ax[0, 1].legend(fontsize=8)
    return fig


def unloading_modulus(plates: pd.DataFrame, fit: Mapping) -> Figure:
    """Unloading modulus k_u [MPa/m] of each plate run at rest against its unloading depth z_u [mm],
    one colour per plate radius; line: the fitted k_u = k_0 + A_u z_u (or the mean, dashed, when
    the slope's interval contains 0)."""
    fig, ax = _figure()
    a = ax[0, 0]
    d = plates[np.isfinite(plates["unloading_modulus_Pa_m"])]
    radii = sorted(d["plate_radius_m"].unique())
    for c, r in zip(_colors(len(radii)), radii):
        g = d[d["plate_radius_m"] == r]
        a.plot(g["sinkage_m"] * MM, g["unloading_modulus_Pa_m"] * 1e-6, "o", color=c, label=f"r = {r:g} m")
    z = np.linspace(0, d["sinkage_m"].max() * 1.05, 20)
    a.plot(z * MM, (fit["k0_Pa_m"] + fit["A_u_Pa_m2"] * z) * 1e-6, "k-", lw=1,
           label=f"k_0 + A_u z_u{' (used)' if fit['model'] == 'linear' else ''}")
    a.axhline(fit["mean_Pa_m"] * 1e-6, color="k", ls="--", lw=1, label=f"mean{' (used)' if fit['model'] == 'constant' else ''}")
    a.set(xlabel="unloading depth z_u [mm]", ylabel="unloading modulus k_u [MPa/m]", ylim=(0, None))
    a.legend(fontsize=8)
    return fig
