"""Draw docs/img/models_comparison.png, the comparison figure of docs/models.md.

    python docs/make_model_figures.py

Illustrative SI snow (not fitted): n = 1.2 (the load scaling of the paper's medians, docs/paper.md §7),
k_c = 1.0e6 N/m^2.2, k_phi = 1.56e7 N/m^3.2, giving ~25 mm sinkage at 4 kN on a 205/55R16;
Janosi–Hanamoto c = 1 kPa, phi = 20°, K = 20 mm. The workflow redraws it with fitted values later.
"""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import tiresnow.terramechanics as tm  # noqa: E402

OUT = Path(__file__).resolve().parent / "img" / "models_comparison.png"
SOIL = tm.BekkerParams(k_c=1.0e6, k_phi=1.56e7, n=1.2)
SHEAR = tm.ShearParams(cohesion=1.0e3, friction_angle=math.radians(20.0), shear_modulus=0.02)
TIRE = tm.parse_tire_size("205/55R16")
R, B = TIRE.unloaded_radius, TIRE.width


def main():
    loads = np.linspace(1000.0, 6000.0, 21)
    eps = tm.consistent_epsilon(tm.classical_sinkage(4000.0, R, B, SOIL), R, B, SOIL)
    fig, ax = plt.subplots(2, 2, figsize=(10, 7.5), constrained_layout=True)

    a = ax[0, 0]
    curves = {
        "empirical (Bekker closed form)": [tm.bekker_closed_form_sinkage(f, R, B, SOIL) for f in loads],
        "classical rigid wheel (= improved, λ=0)": [tm.classical_sinkage(f, R, B, SOIL) for f in loads],
        f"theoretical, ε = {eps:.3f}": [tm.theoretical_sinkage(f, R, B, SOIL, eps) for f in loads],
        "improved, λ = 0.3": [tm.improved_sinkage(f, 0.3, R, B, SOIL) for f in loads],
        "improved, λ = 1": [tm.improved_sinkage(f, 1.0, R, B, SOIL) for f in loads],
        "Wong–Reece, s = 0.10": [tm.wong_reece_sinkage(f, 0.10, R, B, SOIL, SHEAR) for f in loads],
    }
    for (label, z), ls in zip(curves.items(), ["-", "-", "--", "-", "-", ":"]):
        a.plot(loads / 1e3, np.asarray(z) * 1e3, ls, label=label)
    a.set(xlabel="vertical load Fz [kN]", ylabel="sinkage h0 [mm]", title="Sinkage under load")
    a.legend(fontsize=7)

    a = ax[0, 1]
    h0 = 0.025
    th = np.linspace(-0.45, 0.45, 900)
    for lam, lw in ((1.0, 3.5), (0.5, 2.0)):
        a.plot(np.degrees(th), tm.improved_normal_stress(th, h0, lam, R, B, SOIL) / 1e3, lw=lw, label=f"improved, λ = {lam}")
    a.plot(np.degrees(th), tm.classical_normal_stress(th, h0, R, B, SOIL) / 1e3, "k--", lw=1.2, label="classical (= improved, λ = 0)")
    a.plot(np.degrees(th), tm.wong_reece_normal_stress(th, h0, 0.10, R, B, SOIL) / 1e3, ":", lw=2, label="Wong–Reece, s = 0.10")
    a.set(xlabel="θ [deg] (+ forward)", ylabel="normal stress σ [kPa]", title=f"Stress along the contact, h0 = {h0 * 1e3:.0f} mm")
    a.legend(fontsize=7)

    a = ax[1, 0]
    for lam in (0.0, 0.3, 0.6):
        rx = [tm.improved_forces(tm.improved_sinkage(f, lam, R, B, SOIL), lam, R, B, SOIL).motion_resistance for f in loads]
        a.plot(loads / 1e3, rx, label=f"improved at its sinkage, λ = {lam}")
    rc = [tm.bekker_compaction_resistance(tm.bekker_closed_form_sinkage(f, R, B, SOIL), B, SOIL) for f in loads]
    a.plot(loads / 1e3, rc, "--", label="empirical Rc at closed-form z0")
    rw = [tm.wong_reece_forces(tm.wong_reece_sinkage(f, 0.1, R, B, SOIL, SHEAR), 0.1, R, B, SOIL, SHEAR).motion_resistance
          for f in loads]
    a.plot(loads / 1e3, rw, ":", label="Wong–Reece, s = 0.10")
    a.set(xlabel="vertical load Fz [kN]", ylabel="motion resistance Rx [N]", title="Compaction resistance")
    a.legend(fontsize=7)

    a = ax[1, 1]
    slips = np.linspace(0.0, 0.3, 301)
    mu = tm.FrictionTable(slip=(0.05, 0.10, 0.15), mu=(0.21, 0.23, 0.24))
    half = 0.07  # rigid-road half contact length [m]
    cp = 1.2e7  # bristle stiffness [N/m^2]
    a.plot(slips, [tm.brush_longitudinal_force(s, 4000.0, half, cp, 0.6) for s in slips], label="rigid road, μ = 0.6, 2a = 140 mm")
    a.plot(slips, [tm.brush_longitudinal_force(s, 4000.0, half, cp, mu) for s in slips], label="rigid road, μ(s) table")
    h = tm.improved_sinkage(4000.0, 0.3, R, B, SOIL)
    l = 2 * tm.snow_contact_half_length(h, 0.3, R)
    a.plot(slips, [tm.snow_brush_force(s, 4000.0, h, 0.3, R, cp, mu) for s in slips], label=f"snow, l_f + l_r = {l * 1e3:.0f} mm, μ(s)")
    a.set(xlabel="slip s = (ωR − v)/v", ylabel="longitudinal force Fx [N]", title="Brush model, Fz = 4 kN")
    a.legend(fontsize=7)

    fig.suptitle("tiresnow terramechanics models, 205/55R16, illustrative snow (n = 1.2)", fontsize=11)
    OUT.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(OUT, dpi=110)
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
