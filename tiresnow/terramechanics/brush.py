"""Brush tire model, longitudinal slip only, and the paper's snow adaptation.

Rigid road (Pacejka, Tire and Vehicle Dynamics, §3.2, parabolic pressure over a contact 2a):

    sigma_x = s / (1 + s)                            theoretical slip from the practical slip s
    theta   = 2 c_p a^2 / (3 mu Fz)
    Fx = 3 mu Fz theta sigma_x (1 - |theta sigma_x| + (theta sigma_x)^2 / 3)   |sigma_x| < 1/theta
    Fx = mu Fz sign(sigma_x)                                                    otherwise (full sliding)

c_p tread (bristle) stiffness per unit contact length [N/m^2], a contact half-length [m], Fz load
[N], mu friction coefficient [-]; slip stiffness dFx/ds at s = 0 is C = 2 c_p a^2 [N]. The study's
slip s = (omega R - v)/v is Pacejka's kappa.

Snow (paper §2.2.3): the contact length 2a becomes l_f + l_r from the sinkage geometry
(l_f = R sin theta_f, l_r = R sin theta_r, see :mod:`.geometry`), and mu depends on slip, given as a
function or a table (e.g. the DEM's equivalent friction coefficient per slip). The parabolic pressure
shape is kept.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from . import _validate as v
from .geometry import contact_geometry


@dataclass(frozen=True)
class FrictionTable:
    """mu(s) by linear interpolation in a table of slips (strictly increasing) and friction
    coefficients (>= 0); held constant beyond the ends."""

    slip: tuple
    mu: tuple

    def __post_init__(self):
        s = np.asarray(self.slip, dtype=float)
        m = np.asarray(self.mu, dtype=float)
        if s.ndim != 1 or s.size < 1 or s.shape != m.shape:
            raise ValueError(f"slip and mu must be 1-D of equal length >= 1; got {s.shape} and {m.shape}")
        if np.any(np.diff(s) <= 0) or not np.all(np.isfinite(s)):
            raise ValueError(f"slip must be finite and strictly increasing; got {self.slip!r}")
        if np.any(m < 0) or not np.all(np.isfinite(m)):
            raise ValueError(f"mu must be finite and >= 0; got {self.mu!r}")
        object.__setattr__(self, "slip", tuple(s.tolist()))
        object.__setattr__(self, "mu", tuple(m.tolist()))

    def __call__(self, slip_ratio) -> float:
        return float(np.interp(slip_ratio, self.slip, self.mu))


Friction = float | Callable[[float], float] | FrictionTable


def _mu(friction: Friction, slip_ratio: float) -> float:
    mu = friction(slip_ratio) if callable(friction) else friction
    return v.non_negative("friction", mu)


def brush_longitudinal_force(slip_ratio, load, contact_half_length, bristle_stiffness, friction: Friction) -> float:
    """Longitudinal force Fx [N] of the brush model on a rigid road (see module docstring).

    slip_ratio s > -1 [-]; load Fz >= 0 [N]; contact_half_length a > 0 [m]; bristle_stiffness
    c_p > 0 [N/m^2]; friction mu >= 0 [-] or a callable/table mu(s).
    """
    s = v._finite("slip_ratio", slip_ratio)
    if s <= -1.0:
        raise ValueError(f"slip_ratio must be > -1; got {s!r}")
    fz = v.non_negative("load", load)
    a = v.positive("contact_half_length", contact_half_length)
    cp = v.positive("bristle_stiffness", bristle_stiffness)
    mu = _mu(friction, s)
    sx = s / (1.0 + s)
    limit = mu * fz
    if limit == 0.0:
        return 0.0
    ts = 2.0 * cp * a * a / (3.0 * limit) * abs(sx)
    if ts >= 1.0:
        return math.copysign(limit, sx)
    return math.copysign(3.0 * limit * ts * (1.0 - ts + ts * ts / 3.0), sx)


def brush_slip_stiffness(contact_half_length, bristle_stiffness) -> float:
    """C = dFx/ds at s = 0: 2 c_p a^2 [N]."""
    a = v.positive("contact_half_length", contact_half_length)
    return 2.0 * v.positive("bristle_stiffness", bristle_stiffness) * a * a


def snow_contact_half_length(h0, rebound_ratio, radius) -> float:
    """Effective half-length (l_f + l_r)/2 [m] of the snow contact for sinkage h0 [m] and λ."""
    return 0.5 * contact_geometry(h0, rebound_ratio, radius).contact_length


def snow_brush_force(
    slip_ratio, load, h0, rebound_ratio, radius, bristle_stiffness, friction: Friction
) -> float:
    """Brush-model Fx [N] on snow: contact length l_f + l_r from (h0 [m], λ, R [m]) and mu(s)."""
    a = snow_contact_half_length(h0, rebound_ratio, radius)
    return brush_longitudinal_force(slip_ratio, load, a, bristle_stiffness, friction)
