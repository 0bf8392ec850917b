"""Theoretical sinkage with the mean-pressure correction epsilon (paper §2.2.3; docs/paper.md §4b).

The contact is approximated as a rectangle of area S = R B theta_f, theta_f = arccos(1 - z0/R), the
mean pressure is p_mean = Fz / S and epsilon = sigma_0 / p_mean relates it to the peak Bekker pressure
sigma_0 = (k_c/B + k_phi) z0^n. Eliminating p_mean:

    R B arccos(1 - z0/R) (k_c/B + k_phi) z0^n = epsilon Fz        (solved for z0 by brentq)

The left side grows monotonically from 0 (z0 = 0) to R B (pi/2) k R^n (z0 = R). epsilon >= 1 for any
pressure profile peaking at the lowest point; the value that makes this model agree with the
classical integral is :func:`consistent_epsilon` (-> 2/Beta(n+1, 1/2) as z0 -> 0, 1.5 for n = 1).
The paper does not give its epsilon; pass it explicitly. R radius [m], B width [m], Fz load [N].
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

from scipy.optimize import brentq

from . import _validate as v
from .bekker import BekkerParams
from .rigid_wheel import bekker_compaction_resistance, classical_forces


def _lhs(z0: float, r: float, b: float, soil: BekkerParams) -> float:
    return r * b * math.acos(1.0 - z0 / r) * soil.modulus(b) * z0**soil.n


def theoretical_load(sinkage, radius, width, soil: BekkerParams, epsilon) -> float:
    """Fz = R B arccos(1 - z0/R) (k_c/B + k_phi) z0^n / epsilon [N] at sinkage 0 < z0 < R [m]."""
    r = v.positive("radius", radius)
    b = v.positive("width", width)
    z0 = v.sinkage("sinkage", sinkage, r)
    eps = v.positive("epsilon", epsilon)
    return _lhs(z0, r, b, soil) / eps


def theoretical_sinkage(load, radius, width, soil: BekkerParams, epsilon) -> float:
    """z0 [m] solving R B arccos(1 - z0/R) (k_c/B + k_phi) z0^n = epsilon Fz for load Fz > 0 [N]."""
    f = v.positive("load", load)
    r = v.positive("radius", radius)
    b = v.positive("width", width)
    eps = v.positive("epsilon", epsilon)
    target = eps * f
    top = r * b * 0.5 * math.pi * soil.modulus(b) * r**soil.n
    if target >= top:
        raise ValueError(
            f"load must be < {top / eps:.6g} N (epsilon * load must stay below R B (pi/2) k R^n); got {f!r} N"
        )
    return brentq(lambda z: _lhs(z, r, b, soil) - target, 0.0, r, xtol=1e-15, rtol=1e-13, maxiter=200)


def consistent_epsilon(sinkage, radius, width, soil: BekkerParams) -> float:
    """epsilon = sigma_0 S / Fz_classical(z0) [-]: the correction that makes the theoretical model carry
    the same load as the classical rigid-wheel integral at sinkage z0 [m]."""
    r = v.positive("radius", radius)
    b = v.positive("width", width)
    z0 = v.sinkage("sinkage", sinkage, r)
    return _lhs(z0, r, b, soil) / classical_forces(z0, r, b, soil).vertical_force


@dataclass(frozen=True)
class TheoreticalResult:
    """The theoretical model at one load (SI).

    sinkage z0 [m]; contact_area S = R B theta_f [m^2]; mean_pressure Fz/S [Pa];
    peak_pressure sigma_0 = k z0^n = epsilon p_mean [Pa]; vertical_force: the classical integral Fz at
    z0 [N] (equals the load only when epsilon = consistent_epsilon); motion_resistance
    Rc = B k z0^(n+1)/(n+1) [N] (the classical integral Rx at z0, exactly).
    """

    load: float
    epsilon: float
    sinkage: float
    contact_area: float
    mean_pressure: float
    peak_pressure: float
    vertical_force: float
    motion_resistance: float

    def to_dict(self) -> dict:
        return asdict(self)


def theoretical_model(load, radius, width, soil: BekkerParams, epsilon) -> TheoreticalResult:
    """Sinkage, contact pressures and forces of the theoretical model under load Fz [N]."""
    z0 = theoretical_sinkage(load, radius, width, soil, epsilon)
    r, b, f = float(radius), float(width), float(load)
    area = r * b * math.acos(1.0 - z0 / r)
    return TheoreticalResult(
        load=f,
        epsilon=float(epsilon),
        sinkage=z0,
        contact_area=area,
        mean_pressure=f / area,
        peak_pressure=soil.modulus(b) * z0**soil.n,
        vertical_force=classical_forces(z0, r, b, soil).vertical_force,
        motion_resistance=bekker_compaction_resistance(z0, b, soil),
    )
