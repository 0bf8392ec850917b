"""Janosi–Hanamoto shear stress of snow, and the shear displacement of a rigid wheel.

    tau = (c + sigma tan phi) (1 - exp(-|j| / K)) sign(j)       (Janosi & Hanamoto 1961)
    j(θ) = R [ (theta_f - θ) - (1 - i)(sin theta_f - sin θ) ]    (Wong & Reece 1967)

c cohesion [Pa], phi internal friction angle [rad], K shear deformation modulus [m], sigma normal
stress [Pa], j shear displacement [m], i Wong's slip (omega R - v)/(omega R) = s/(1+s).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from . import _validate as v


@dataclass(frozen=True)
class ShearParams:
    """Janosi–Hanamoto parameters: cohesion c [Pa] >= 0, friction_angle phi [rad] in [0, pi/2),
    shear_modulus K [m] > 0."""

    cohesion: float
    friction_angle: float
    shear_modulus: float

    def __post_init__(self):
        v.non_negative("cohesion", self.cohesion)
        phi = v._finite("friction_angle", self.friction_angle)
        if not 0.0 <= phi < 0.5 * math.pi:
            raise ValueError(f"friction_angle must lie in [0, pi/2) rad; got {phi!r}")
        v.positive("shear_modulus", self.shear_modulus)

    def to_dict(self) -> dict:
        return asdict(self)


def janosi_hanamoto(normal_stress, shear_displacement, shear: ShearParams):
    """Shear stress tau [Pa] at normal stress sigma [Pa] and shear displacement j [m]."""
    sigma = np.asarray(normal_stress, dtype=float)
    j = np.asarray(shear_displacement, dtype=float)
    limit = shear.cohesion + sigma * math.tan(shear.friction_angle)
    return limit * (1.0 - np.exp(-np.abs(j) / shear.shear_modulus)) * np.sign(j)


def shear_displacement(theta, theta_f, radius, wong_slip):
    """j(θ) = R[(theta_f - θ) - (1 - i)(sin theta_f - sin θ)] [m] for θ [rad], entry angle
    theta_f [rad], radius R [m] and Wong's slip i [-]."""
    th = np.asarray(theta, dtype=float)
    return radius * ((theta_f - th) - (1.0 - wong_slip) * (math.sin(theta_f) - np.sin(th)))
