"""Numba fast path of the improved model, for traction-control loops (see :mod:`.improved`).

Forward: (h0, λ, k_c, k_phi, n, R, B) -> (Fz, Rx). Inverse: (Fz, λ, ...) -> h0.

    Fz = R B k R^n ∫_{-theta_r}^{theta_f} (cos θ - cos theta_f)^n cos θ dθ,   k = k_c/B + k_phi
    Rx = B k ((1 - λ) h0)^(n+1) / (n+1)                                        (exact closed form)

Fz uses fixed-order Gauss–Legendre quadrature after the smoothstep substitution
θ = -theta_r + (theta_f + theta_r) g(t), g(t) = 3t^2 - 2t^3, which turns the (theta_f - θ)^n endpoint
behaviour into t^(2n+1) and so keeps the rule accurate for small n; cos θ - cos theta_f is evaluated
as 2 sin((theta_f+θ)/2) sin((theta_f-θ)/2) to avoid cancellation. With QUADRATURE_ORDER = 32 the
relative error against the scipy reference (:func:`tiresnow.terramechanics.improved_forces`) is below
1e-9 for n >= 0.5 and below 1e-6 for n >= 0.1 (tested). The inverse is a Newton iteration on ln h0
(analytic dFz/dh0) safeguarded by bisection on a maintained bracket, converged to |Fz - target| <=
1e-12 Fz. Invalid input raises ValueError naming the argument (messages cannot show values in numba).
SI units: h0, R, B [m]; Fz, Rx [N]; k_c [N/m^(n+1)], k_phi [N/m^(n+2)].
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from tiresnow import _kernel_cache  # noqa: F401  (the kernels' cache, before any is decorated)

QUADRATURE_ORDER = 32

_x, _w = np.polynomial.legendre.leggauss(QUADRATURE_ORDER)
_t = 0.5 * (_x + 1.0)
_G = 3.0 * _t**2 - 2.0 * _t**3  # g(t)
_ONE_MINUS_G = 1.0 - 3.0 * _t**2 + 2.0 * _t**3  # 1 - g(t), kept separately for accuracy near theta_f
_WG = 0.5 * _w * 6.0 * _t * (1.0 - _t)  # Gauss weight on [0, 1] times g'(t)
_RTOL = 1e-12


@njit(cache=True)
def _check_soil(k_c, k_phi, n, radius, width):
    if not n > 0.0:
        raise ValueError("n must be > 0")
    if not radius > 0.0:
        raise ValueError("radius must be > 0 m")
    if not width > 0.0:
        raise ValueError("width must be > 0 m")
    k = k_c / width + k_phi
    if not k > 0.0:
        raise ValueError("k_c/width + k_phi must be > 0")
    return k


@njit(cache=True)
def _check_lambda(rebound_ratio):
    if not (rebound_ratio >= 0.0 and rebound_ratio <= 1.0):
        raise ValueError("rebound_ratio must lie in [0, 1]")


@njit(cache=True)
def _fz_and_slope(h0, lam, k, n, radius, width):
    """Fz [N] and dFz/dh0 [N/m] at h0 (validated by the caller)."""
    cf = 1.0 - h0 / radius
    tf = math.acos(cf)
    h1 = lam * h0
    tr = math.acos(1.0 - h1 / radius)
    span = tf + tr
    s_f = 0.0
    s_d = 0.0
    for q in range(QUADRATURE_ORDER):
        th = -tr + span * _G[q]
        half_gap = 0.5 * span * _ONE_MINUS_G[q]  # (theta_f - θ)/2
        u = 2.0 * math.sin(tf - half_gap) * math.sin(half_gap)  # cos θ - cos theta_f
        if u > 0.0:
            pc = _WG[q] * u**n * math.cos(th)
            s_f += pc
            s_d += pc / u
    rn = radius**n
    scale = radius * width * k * rn * span
    fz = scale * s_f
    # d/dh0: z = R u, dz/dh0 = 1 -> n ∫ z^(n-1) cos θ, plus the moving exit limit
    slope = scale * n * s_d / radius
    if lam > 0.0 and lam < 1.0:
        slope += radius * width * k * ((h0 - h1) ** n) * (1.0 - h1 / radius) * lam / (radius * math.sin(tr))
    return fz, slope


@njit(cache=True)
def improved_forces_fast(h0, rebound_ratio, k_c, k_phi, n, radius, width):
    """(Fz, Rx) [N] of the improved model at sinkage h0 (0 < h0 < radius) [m] and λ in [0, 1]."""
    k = _check_soil(k_c, k_phi, n, radius, width)
    _check_lambda(rebound_ratio)
    if not (h0 > 0.0 and h0 < radius):
        raise ValueError("h0 must satisfy 0 < h0 < radius")
    fz, _ = _fz_and_slope(h0, rebound_ratio, k, n, radius, width)
    rx = width * k * ((1.0 - rebound_ratio) * h0) ** (n + 1.0) / (n + 1.0)
    return fz, rx


@njit(cache=True)
def improved_sinkage_fast(load, rebound_ratio, k_c, k_phi, n, radius, width):
    """h0 [m] at which the improved model carries ``load`` Fz > 0 [N] for λ in [0, 1]."""
    k = _check_soil(k_c, k_phi, n, radius, width)
    _check_lambda(rebound_ratio)
    if not load > 0.0:
        raise ValueError("load must be > 0 N")
    hi = radius * (1.0 - 1e-9)
    f_hi, _ = _fz_and_slope(hi, rebound_ratio, k, n, radius, width)
    if not load < f_hi:
        raise ValueError("load must be below the most the wheel carries before h0 reaches radius")
    lo = 0.0
    # start from the small-sinkage asymptote of the classical wheel, Fz ~ B k sqrt(2R) h0^(n+1/2) Beta(n+1,1/2)/2
    beta_half = math.exp(math.lgamma(n + 1.0) + math.lgamma(0.5) - math.lgamma(n + 1.5))
    h = (load / (width * k * math.sqrt(2.0 * radius) * 0.5 * beta_half)) ** (1.0 / (n + 0.5))
    if not (h > lo and h < hi):
        h = 0.5 * hi
    for _ in range(100):
        f, d = _fz_and_slope(h, rebound_ratio, k, n, radius, width)
        err = f - load
        if abs(err) <= _RTOL * load:
            return h
        if err > 0.0:
            hi = h
        else:
            lo = h
        h_new = h * math.exp(-math.log(f / load) * f / (h * d)) if d > 0.0 and f > 0.0 else -1.0
        if not (h_new > lo and h_new < hi):
            h_new = 0.5 * (lo + hi)
        if hi - lo <= 4e-16 * hi:
            return h_new
        h = h_new
    return h


@njit(cache=True)
def improved_forces_batch(h0, rebound_ratio, k_c, k_phi, n, radius, width):
    """Vectorised :func:`improved_forces_fast` over 1-D arrays h0 and rebound_ratio (same length)."""
    if h0.shape[0] != rebound_ratio.shape[0]:
        raise ValueError("h0 and rebound_ratio must have the same length")
    fz = np.empty(h0.shape[0])
    rx = np.empty(h0.shape[0])
    for j in range(h0.shape[0]):
        fz[j], rx[j] = improved_forces_fast(h0[j], rebound_ratio[j], k_c, k_phi, n, radius, width)
    return fz, rx


@njit(cache=True)
def improved_sinkage_batch(load, rebound_ratio, k_c, k_phi, n, radius, width):
    """Vectorised :func:`improved_sinkage_fast` over 1-D arrays load and rebound_ratio (same length)."""
    if load.shape[0] != rebound_ratio.shape[0]:
        raise ValueError("load and rebound_ratio must have the same length")
    h = np.empty(load.shape[0])
    for j in range(load.shape[0]):
        h[j] = improved_sinkage_fast(load[j], rebound_ratio[j], k_c, k_phi, n, radius, width)
    return h
