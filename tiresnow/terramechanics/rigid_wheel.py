"""Classical rigid wheel on snow (Bekker/Wong): front contact only, 0 <= θ <= theta_f (docs/paper.md §4a).

    sigma(θ) = (k_c/B + k_phi) R^n (cos θ - cos theta_f)^n,     theta_f = arccos(1 - z0/R)
    Fz = R B ∫_0^theta_f [sigma cos θ + tau sin θ] dθ,   Rx = R B ∫_0^theta_f sigma sin θ dθ
    H  = R B ∫ tau cos θ dθ,   T = R^2 B ∫ tau dθ,   tau from Janosi–Hanamoto (optional)

and Bekker's closed-form approximation (the paper's "empirical model"), D = 2R:

    z0 = [3 Fz / ((3 - n)(k_c + B k_phi) sqrt(D))]^(2/(2n+1)),   Rc = B (k_c/B + k_phi) z0^(n+1)/(n+1)

Rc equals the integral Rx exactly (substitute u = cos θ - cos theta_f); the z0 formula assumes a
shallow, parabolic contact (z0 << D) and a truncated series in z/z0, so it is exact only for n = 0
and n = 1 as z0/D -> 0; for other n it is biased even at small sinkage (by a factor on Fz of
(3-n)/3 / (Beta(n+1, 1/2)/2), e.g. 0.63 at n = 2). R wheel radius [m], B width [m], z0 sinkage [m].
"""

from __future__ import annotations

import math
import warnings

import numpy as np
from scipy.integrate import quad
from scipy.optimize import brentq

from . import _validate as v
from ._integrate import normal_stress_integral
from .bekker import BekkerParams
from .forces import WheelForces
from .geometry import wong_slip
from .shear import ShearParams, janosi_hanamoto, shear_displacement

SMALL_SINKAGE_LIMIT = 1.0 / 6.0
"""Bekker's closed form is trusted for z0/D <= 1/6 (Wong, Theory of Ground Vehicles)."""


class SmallSinkageWarning(UserWarning):
    """Bekker's closed form used outside its small-sinkage validity (z0/D > 1/6)."""


def _wheel(radius, width, sinkage=None):
    r = v.positive("radius", radius)
    b = v.positive("width", width)
    if sinkage is None:
        return r, b
    return r, b, v.sinkage("sinkage", sinkage, r)


def classical_normal_stress(theta, sinkage, radius, width, soil: BekkerParams):
    """sigma(θ) = (k_c/B + k_phi) R^n (cos θ - cos theta_f)^n [Pa] for 0 <= θ <= theta_f, 0 elsewhere."""
    r, b, z0 = _wheel(radius, width, sinkage)
    th = np.asarray(theta, dtype=float)
    ct = 1.0 - z0 / r
    tf = math.acos(ct)
    inside = (th >= 0.0) & (th <= tf)
    u = np.where(inside, np.cos(th) - ct, 0.0)
    return soil.modulus(b) * r**soil.n * np.maximum(u, 0.0) ** soil.n


def classical_forces(
    sinkage, radius, width, soil: BekkerParams, *, shear: ShearParams | None = None, slip_ratio=0.0
) -> WheelForces:
    """Forces on the classical rigid wheel at sinkage z0 (0 < z0 < R) [m].

    Without ``shear`` only the normal stress acts (thrust = torque = 0). With ``shear``, tau(θ) is
    Janosi–Hanamoto with j(θ) from the study's slip ``slip_ratio`` s = (omega R - v)/v (converted to
    Wong's i = s/(1+s)); tau's vertical component adds to Fz.
    """
    r, b, z0 = _wheel(radius, width, sinkage)
    k = soil.modulus(b)
    tf = math.acos(1.0 - z0 / r)
    scale = r * b * k * r**soil.n
    fz_n = scale * normal_stress_integral(0.0, tf, soil.n, "cos")
    rx = scale * normal_stress_integral(0.0, tf, soil.n, "sin")
    if shear is None:
        return WheelForces(fz_n, rx)
    i = wong_slip(slip_ratio)

    def tau(th):
        sig = k * r**soil.n * max(math.cos(th) - math.cos(tf), 0.0) ** soil.n
        return float(janosi_hanamoto(sig, shear_displacement(th, tf, r, i), shear))

    opts = dict(epsabs=1e-9, epsrel=1e-9, limit=200)  # integrands in Pa: 1e-9 Pa rad is negligible
    fz_t = r * b * quad(lambda th: tau(th) * math.sin(th), 0.0, tf, **opts)[0]
    thrust = r * b * quad(lambda th: tau(th) * math.cos(th), 0.0, tf, **opts)[0]
    torque = r * r * b * quad(tau, 0.0, tf, **opts)[0]
    return WheelForces(fz_n + fz_t, rx, thrust, torque, fz_t)


def _solve_sinkage(vertical_force_of, load, radius, what: str) -> float:
    """Root of vertical_force_of(z) = load on (0, R) by brentq; clear error when out of reach."""
    z_hi = radius * (1.0 - 1e-9)
    f_max = vertical_force_of(z_hi)
    if load >= f_max:
        raise ValueError(
            f"load must be < {f_max:.6g} N, the most the {what} carries before sinking to its radius; "
            f"got {load!r} N"
        )
    z_lo = radius * 1e-12
    return brentq(lambda z: vertical_force_of(z) - load, z_lo, z_hi, xtol=1e-15, rtol=1e-13, maxiter=200)


def classical_sinkage(
    load, radius, width, soil: BekkerParams, *, shear: ShearParams | None = None, slip_ratio=0.0
) -> float:
    """Sinkage z0 [m] at which :func:`classical_forces` carries vertical load ``load`` > 0 [N]."""
    f = v.positive("load", load)
    r, b = _wheel(radius, width)
    return _solve_sinkage(
        lambda z: classical_forces(z, r, b, soil, shear=shear, slip_ratio=slip_ratio).vertical_force,
        f,
        r,
        "classical rigid wheel",
    )


def _closed_form_n(soil: BekkerParams) -> float:
    if not soil.n < 3.0:
        raise ValueError(f"n must be < 3 for Bekker's closed form (it has a factor 3 - n); got {soil.n!r}")
    return soil.n


def _check_small(z0: float, r: float, warn: bool) -> None:
    if warn and z0 / (2.0 * r) > SMALL_SINKAGE_LIMIT:
        warnings.warn(
            f"Bekker's closed form assumes small sinkage: z0/D = {z0 / (2 * r):.3f} > 1/6",
            SmallSinkageWarning,
            stacklevel=3,
        )


def bekker_closed_form_sinkage(load, radius, width, soil: BekkerParams, *, warn: bool = True) -> float:
    """Bekker's closed-form sinkage z0 [m] under load Fz > 0 [N] (requires n < 3):

        z0 = [3 Fz / ((3 - n)(k_c + B k_phi) sqrt(2R))]^(2/(2n+1))

    Warns with :class:`SmallSinkageWarning` when z0/D > 1/6.
    """
    f = v.positive("load", load)
    r, b = _wheel(radius, width)
    n = _closed_form_n(soil)
    kb = b * soil.modulus(b)  # k_c + B k_phi
    z0 = (3.0 * f / ((3.0 - n) * kb * math.sqrt(2.0 * r))) ** (2.0 / (2.0 * n + 1.0))
    _check_small(z0, r, warn)
    return z0


def bekker_closed_form_load(sinkage, radius, width, soil: BekkerParams, *, warn: bool = True) -> float:
    """Inverse of :func:`bekker_closed_form_sinkage`: Fz = (3 - n)(k_c + B k_phi) sqrt(2R) z0^((2n+1)/2) / 3 [N]."""
    r, b, z0 = _wheel(radius, width, sinkage)
    n = _closed_form_n(soil)
    _check_small(z0, r, warn)
    return (3.0 - n) * b * soil.modulus(b) * math.sqrt(2.0 * r) * z0 ** (n + 0.5) / 3.0


def bekker_compaction_resistance(sinkage, width, soil: BekkerParams) -> float:
    """Bekker's compaction resistance Rc = B (k_c/B + k_phi) z0^(n+1)/(n+1) [N] at sinkage z0 >= 0 [m]."""
    z0 = v.non_negative("sinkage", sinkage)
    b = v.positive("width", width)
    return b * soil.modulus(b) * z0 ** (soil.n + 1.0) / (soil.n + 1.0)
