"""Rigid wheel with Wong's unloading–reloading line on the rear (rebound) arc.

The snow under the wheel is loaded along Bekker's curve up to the lowest point (θ = 0, z = h0,
p_u = k h0^n) and unloads behind it along Wong's unloading line (Wong, Theory of Ground Vehicles,
§2.3; Wong 1989 for snow):

    p = p_u - k_u (z_u - z)          z_u = h0, p_u = k h0^n, k_u [Pa/m] the unloading modulus

    front  0 <= θ <= theta_f:   sigma = k R^n (cos θ - cos theta_f)^n          (loading, Bekker)
    rear  -theta_r <= θ < 0:    sigma = p_u - k_u (h0 - z(θ)),  z(θ) = R (cos θ - cos theta_f)

The rear contact ends where the line reaches zero: the elastic rebound h1 = min(p_u / k_u, h0),
theta_r = arccos(1 - h1/R), so this model *predicts* λ = h1/h0 = k h0^(n-1)/k_u, and the stress
is continuous and zero at both ends. Its motion resistance has a closed form (substitute
dz = -R sin θ dθ on each arc):

    Rx = B [ k h0^(n+1)/(n+1) - (p_u h1 - k_u h1^2 / 2) ]

Bekker's compaction resistance less the work the rebounding snow gives back (the area under the
unloading line, per unit width): the hysteresis loop of one load cycle. As k_u → ∞ (no rebound)
it is the classical wheel; it never reaches zero, unlike the paper's improved model whose rear arc
follows the *loading* curve (Rx = B k (h0 - h1)^(n+1)/(n+1) → 0 as λ → 1). k_u may depend on the
unloading depth (Wong: k_u = k_0 + A_u z_u): pass ``unloading_modulus`` as a number or a callable
of h0.
"""

from __future__ import annotations

import math
from collections.abc import Callable

from scipy.integrate import quad

from . import _validate as v
from ._integrate import normal_stress_integral
from .bekker import BekkerParams
from .forces import WheelForces
from .rigid_wheel import _solve_sinkage

Modulus = float | Callable[[float], float]


def _ku(unloading_modulus: Modulus, h0: float) -> float:
    ku = unloading_modulus(h0) if callable(unloading_modulus) else unloading_modulus
    return v.positive("unloading_modulus", ku)


def unloading_pressure(z, z_u, p_u, unloading_modulus) -> float:
    """Wong's unloading line p = max(p_u - k_u (z_u - z), 0) [Pa] at depth z <= z_u [m]."""
    ku = v.positive("unloading_modulus", unloading_modulus)
    return max(float(p_u) - ku * (float(z_u) - float(z)), 0.0)


def rebound_height(h0, width, soil: BekkerParams, unloading_modulus: Modulus) -> float:
    """h1 = min(k h0^n / k_u, h0) [m]: where the unloading line from (h0, k h0^n) reaches p = 0."""
    h0 = v.positive("h0", h0)
    b = v.positive("width", width)
    return min(soil.modulus(b) * h0**soil.n / _ku(unloading_modulus, h0), h0)


def unloading_motion_resistance(h0, width, soil: BekkerParams, unloading_modulus: Modulus) -> float:
    """Closed form Rx = B [k h0^(n+1)/(n+1) - (p_u h1 - k_u h1^2/2)] [N]."""
    h0 = v.positive("h0", h0)
    b = v.positive("width", width)
    ku = _ku(unloading_modulus, h0)
    k = soil.modulus(b)
    pu = k * h0**soil.n
    h1 = min(pu / ku, h0)
    return b * (k * h0 ** (soil.n + 1.0) / (soil.n + 1.0) - (pu * h1 - 0.5 * ku * h1 * h1))


def unloading_forces(h0, radius, width, soil: BekkerParams, unloading_modulus: Modulus) -> WheelForces:
    """Fz (quadrature) and Rx (closed form) [N] of the wheel with the unloading line on its rear
    arc, at sinkage 0 < h0 < R [m]."""
    r = v.positive("radius", radius)
    b = v.positive("width", width)
    h0 = v.sinkage("h0", h0, r)
    ku = _ku(unloading_modulus, h0)
    k = soil.modulus(b)
    tf = math.acos(1.0 - h0 / r)
    pu = k * h0**soil.n
    h1 = min(pu / ku, h0)
    tr = math.acos(1.0 - h1 / r)
    front = r * b * k * r**soil.n * normal_stress_integral(0.0, tf, soil.n, "cos")
    # rear arc, θ = -theta_r t: h0 - z(θ) = R (1 - cos θ) = 2 R sin^2(θ/2), no cancellation
    rear = r * b * tr * quad(lambda t: max(pu - 2.0 * ku * r * math.sin(0.5 * tr * t) ** 2, 0.0) * math.cos(tr * t),
                             0.0, 1.0, epsabs=0.0, epsrel=1e-11, limit=200)[0]
    return WheelForces(front + rear, unloading_motion_resistance(h0, b, soil, ku))


def unloading_sinkage(load, radius, width, soil: BekkerParams, unloading_modulus: Modulus) -> float:
    """The h0 [m] at which the wheel with the unloading rear arc carries ``load`` Fz > 0 [N]."""
    f = v.positive("load", load)
    r = v.positive("radius", radius)
    b = v.positive("width", width)
    return _solve_sinkage(lambda h: unloading_forces(h, r, b, soil, unloading_modulus).vertical_force, f, r,
                          "unloading-line wheel")
