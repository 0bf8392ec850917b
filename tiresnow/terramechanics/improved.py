"""The paper's improved model: Bekker stress over the whole contact -theta_r <= θ <= theta_f
(paper §2.2.3 "Adaptation of the Brush Model"; docs/paper.md §3, §4c).

    theta_f = arccos((R - h0)/R),  theta_r = arccos((R - h1)/R),  h1 = λ h0,  λ in [0, 1]
    z(θ) = R (cos θ - cos theta_f)
    Fz = R B ∫_{-theta_r}^{theta_f} (k_c/B + k_phi) z(θ)^n cos θ dθ
    Rx = R B ∫_{-theta_r}^{theta_f} (k_c/B + k_phi) z(θ)^n sin θ dθ
       = B (k_c/B + k_phi) (h0 - h1)^(n+1) / (n+1)                (exact; u = cos θ - cos theta_f)

so the motion resistance is Bekker's compaction resistance of the net compaction h0 - h1. Regimes:
λ = 0 no rear contact (identical to the classical rigid wheel), 0 < λ < 1 partial rebound (the
stress at the exit, k (h0 - h1)^n, is not zero: the model's stress jumps there), λ = 1 symmetric
contact (Rx = 0). The paper names the angles θ2 (entry) and θ1 (exit) and writes a bare factor 1000
for its mm units; here everything is SI: h0, R, B [m], forces [N].
"""

from __future__ import annotations

import math

import numpy as np

from . import _validate as v
from ._integrate import normal_stress_integral
from .bekker import BekkerParams
from .forces import WheelForces
from .geometry import contact_geometry
from .rigid_wheel import _solve_sinkage


def improved_normal_stress(theta, h0, rebound_ratio, radius, width, soil: BekkerParams):
    """sigma(θ) = (k_c/B + k_phi) R^n (cos θ - cos theta_f)^n [Pa] on -theta_r <= θ <= theta_f, else 0."""
    g = contact_geometry(h0, rebound_ratio, radius)
    b = v.positive("width", width)
    th = np.asarray(theta, dtype=float)
    ct = math.cos(g.theta_f)
    inside = (th >= -g.theta_r) & (th <= g.theta_f)
    u = np.where(inside, np.cos(th) - ct, 0.0)
    return soil.modulus(b) * g.radius**soil.n * np.maximum(u, 0.0) ** soil.n


def improved_forces(h0, rebound_ratio, radius, width, soil: BekkerParams) -> WheelForces:
    """Fz and Rx [N] of the improved model (the reference for the fast path).

    Fz by accurate quadrature (QUADPACK QAWS, ~1e-12 relative); Rx by its exact closed form
    (:func:`improved_motion_resistance`), which avoids the cancellation between the front and rear
    integrals as λ -> 1. h0: sinkage 0 < h0 < R [m]; rebound_ratio: λ = h1/h0 in [0, 1]; radius R [m];
    width B [m].
    """
    g = contact_geometry(h0, rebound_ratio, radius)
    b = v.positive("width", width)
    lower = -g.theta_f if g.rebound_ratio == 1.0 else -g.theta_r
    scale = g.radius * b * soil.modulus(b) * g.radius**soil.n
    fz = scale * normal_stress_integral(lower, g.theta_f, soil.n, "cos")
    return WheelForces(fz, improved_motion_resistance(g.h0, g.rebound_ratio, b, soil))


def improved_motion_resistance(h0, rebound_ratio, width, soil: BekkerParams) -> float:
    """Closed form Rx = B (k_c/B + k_phi) ((1 - λ) h0)^(n+1) / (n+1) [N]; h0 >= 0 [m], λ in [0, 1]."""
    h0 = v.non_negative("h0", h0)
    lam = v.rebound_ratio("rebound_ratio", rebound_ratio)
    b = v.positive("width", width)
    return b * soil.modulus(b) * ((1.0 - lam) * h0) ** (soil.n + 1.0) / (soil.n + 1.0)


def improved_sinkage(load, rebound_ratio, radius, width, soil: BekkerParams) -> float:
    """Inverse: the h0 [m] at which the improved model carries ``load`` Fz > 0 [N] for a given λ.

    Fz grows monotonically with h0 (z(θ) and the contact arc both grow), so the root is unique.
    """
    f = v.positive("load", load)
    lam = v.rebound_ratio("rebound_ratio", rebound_ratio)
    r = v.positive("radius", radius)
    b = v.positive("width", width)
    return _solve_sinkage(
        lambda h: improved_forces(h, lam, r, b, soil).vertical_force, f, r, "improved-model wheel"
    )
