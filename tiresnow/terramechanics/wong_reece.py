"""Wong–Reece driven rigid wheel (Wong & Reece 1967; Wong, Theory of Ground Vehicles, ch. 2).

The physically complete reference that the paper's improved model simplifies: the normal stress
peaks at a slip-dependent angle theta_m, the rear region is mapped onto the front profile, and shear
follows Janosi–Hanamoto from the slip-dependent shear displacement.

    theta_m = (c1 + c2 i) theta_f,   i = s/(1+s) (Wong's slip from the study's s = (omega R - v)/v)
    sigma(θ) = k R^n (cos θ - cos theta_f)^n                                  theta_m <= θ <= theta_f
    sigma(θ) = k R^n (cos(theta_f - (θ + theta_r)/(theta_m + theta_r) (theta_f - theta_m)) - cos theta_f)^n
                                                                              -theta_r <= θ < theta_m
    tau(θ)  = (c + sigma tan phi)(1 - exp(-j/K)),  j = R[(theta_f - θ) - (1 - i)(sin theta_f - sin θ)]
    Fz = R B ∫ (sigma cos θ + tau sin θ) dθ,   DP = R B ∫ (tau cos θ - sigma sin θ) dθ,   T = R^2 B ∫ tau dθ

k = k_c/B + k_phi; theta_f = arccos(1 - h0/R); theta_r = arccos(1 - λ h0/R) from a rear rebound
ratio λ (0 by default: exit at the bottom dead centre). c1 = 0.4, c2 = 0.15 are the values commonly
used for driven wheels (Ishigami et al. 2007); Wong & Reece report c1 ~ 0.43, c2 ~ 0.32 for sand.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import quad

from . import _validate as v
from .bekker import BekkerParams
from .forces import WheelForces
from .geometry import contact_geometry, wong_slip
from .rigid_wheel import _solve_sinkage
from .shear import ShearParams


def max_stress_angle(theta_f, slip_ratio, c1=0.4, c2=0.15) -> float:
    """theta_m = (c1 + c2 i) theta_f [rad]; requires 0 <= c1 + c2 i < 1."""
    i = wong_slip(slip_ratio)
    ratio = c1 + c2 * i
    if not 0.0 <= ratio < 1.0:
        raise ValueError(f"c1 + c2*i must lie in [0, 1) so that 0 <= theta_m < theta_f; got {ratio!r}")
    return ratio * float(theta_f)


def _rear_map(th, tf, tr, tm):
    """Equivalent front angle for the rear region -theta_r <= θ < theta_m (θ itself in front)."""
    span = tm + tr
    return np.where(th < tm, tf - (th + tr) / (span if span > 0.0 else 1.0) * (tf - tm), th)


def wong_reece_normal_stress(
    theta, h0, slip_ratio, radius, width, soil: BekkerParams, *, c1=0.4, c2=0.15, rebound_ratio=0.0
):
    """Normal stress sigma(θ) [Pa] of the Wong–Reece wheel (0 outside -theta_r <= θ <= theta_f)."""
    g = contact_geometry(h0, rebound_ratio, radius)
    b = v.positive("width", width)
    tf, tr, r = g.theta_f, g.theta_r, g.radius
    tm = max_stress_angle(tf, slip_ratio, c1, c2)
    th = np.asarray(theta, dtype=float)
    inside = (th >= -tr) & (th <= tf)
    u = np.where(inside, np.cos(_rear_map(th, tf, tr, tm)) - math.cos(tf), 0.0)
    return soil.modulus(b) * r**soil.n * np.maximum(u, 0.0) ** soil.n


def wong_reece_forces(
    h0,
    slip_ratio,
    radius,
    width,
    soil: BekkerParams,
    shear: ShearParams,
    *,
    c1=0.4,
    c2=0.15,
    rebound_ratio=0.0,
) -> WheelForces:
    """Vertical force, compaction resistance, thrust, drawbar pull and torque of a driven rigid wheel
    at sinkage h0 (0 < h0 < R) [m] and the study's slip s [-] (see module docstring)."""
    g = contact_geometry(h0, rebound_ratio, radius)
    b = v.positive("width", width)
    r, tf, tr = g.radius, g.theta_f, g.theta_r
    i = wong_slip(slip_ratio)
    tm = max_stress_angle(tf, slip_ratio, c1, c2)

    k_rn = soil.modulus(b) * r**soil.n
    cf, sf, span = math.cos(tf), math.sin(tf), tm + tr
    c, tan_phi, kk = shear.cohesion, math.tan(shear.friction_angle), shear.shear_modulus

    def sigma(th):  # scalar version of wong_reece_normal_stress, inside the contact
        te = tf - (th + tr) / span * (tf - tm) if th < tm else th
        return k_rn * max(math.cos(te) - cf, 0.0) ** soil.n

    def tau(th):  # scalar Janosi-Hanamoto with j(θ)
        j = r * ((tf - th) - (1.0 - i) * (sf - math.sin(th)))
        return math.copysign((c + sigma(th) * tan_phi) * (1.0 - math.exp(-abs(j) / kk)), j)

    def integral(f):
        opts = dict(epsabs=1e-9, epsrel=1e-9, limit=200)  # integrands in Pa: 1e-9 Pa rad is negligible
        total = quad(f, tm, tf, **opts)[0]
        if tm > -tr:
            total += quad(f, -tr, tm, **opts)[0]
        return total

    fz_n = r * b * integral(lambda th: sigma(th) * math.cos(th))
    fz_t = r * b * integral(lambda th: tau(th) * math.sin(th))
    rx = r * b * integral(lambda th: sigma(th) * math.sin(th))
    thrust = r * b * integral(lambda th: tau(th) * math.cos(th))
    torque = r * r * b * integral(tau)
    return WheelForces(fz_n + fz_t, rx, thrust, torque, fz_t)


def wong_reece_sinkage(
    load,
    slip_ratio,
    radius,
    width,
    soil: BekkerParams,
    shear: ShearParams,
    *,
    c1=0.4,
    c2=0.15,
    rebound_ratio=0.0,
) -> float:
    """Sinkage h0 [m] at which the Wong–Reece wheel carries ``load`` Fz > 0 [N] at slip s."""
    f = v.positive("load", load)
    r = v.positive("radius", radius)
    return _solve_sinkage(
        lambda h: wong_reece_forces(
            h, slip_ratio, r, width, soil, shear, c1=c1, c2=c2, rebound_ratio=rebound_ratio
        ).vertical_force,
        f,
        r,
        "Wong-Reece wheel",
    )
