"""Accurate reference integrals of the Bekker normal stress over a contact arc (scipy.integrate.quad).

    I_w(theta_a, theta_f, n) = ∫_{theta_a}^{theta_f} (cos θ - cos theta_f)^n w(θ) dθ,   w = cos or sin

(cos θ - cos theta_f) = 2 sin((theta_f+θ)/2) sin((theta_f-θ)/2) vanishes like (theta_f-θ) at the entry
(and like (θ+theta_f) at the exit when theta_a = -theta_f), so the algebraic endpoint factors are handed
to QUADPACK's QAWS weight ``(θ-a)^alpha (b-θ)^beta`` and the rest is smooth: ~1e-12 relative accuracy
for any n > 0.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import quad

_WEIGHTS = {"cos": np.cos, "sin": np.sin}


def _sinc(x):
    """sin(x)/x, 1 at x = 0."""
    return np.sinc(np.asarray(x) / math.pi)


def normal_stress_integral(theta_a: float, theta_f: float, n: float, weight: str) -> float:
    """I_w over [theta_a, theta_f] with theta_a in [-theta_f, theta_f]; dimensionless."""
    w = _WEIGHTS[weight]
    if theta_f <= 0.0 or theta_a >= theta_f:
        return 0.0
    kw = dict(weight="alg", epsabs=1e-15, epsrel=1e-12, limit=200)
    if abs(theta_a + theta_f) <= 1e-14 * theta_f:  # symmetric contact: zero at both ends

        def f(th):
            return (0.5 * _sinc(0.5 * (theta_f + th)) * _sinc(0.5 * (theta_f - th))) ** n * w(th)

        val, _ = quad(f, -theta_f, theta_f, wvar=(n, n), **kw)
    else:

        def f(th):
            return (np.sin(0.5 * (theta_f + th)) * _sinc(0.5 * (theta_f - th))) ** n * w(th)

        val, _ = quad(f, theta_a, theta_f, wvar=(0.0, n), **kw)
    return float(val)
