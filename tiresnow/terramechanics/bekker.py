"""Bekker pressure–sinkage law for snow and the plate-sinkage test.

    p(z) = (k_c / b + k_phi) * z**n                                   (docs/paper.md §1)

p pressure [Pa], z sinkage [m], b the smaller dimension of the loaded area [m] (a circular plate's
radius, a rectangular plate's shorter side, a tire's width), k_c cohesive modulus [N/m^(n+1)],
k_phi frictional modulus [N/m^(n+2)], n sinkage exponent [-]. The paper writes the same law with
inconsistent letters and mm-based units; everything here is SI.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from . import _validate as v


@dataclass(frozen=True)
class BekkerParams:
    """Bekker snow parameters (SI).

    Attributes
    ----------
    k_c : cohesive modulus [N/m^(n+1)]; may be negative for some fits, as long as the modulus
        ``k_c/b + k_phi`` stays positive for the loaded widths used.
    k_phi : frictional modulus [N/m^(n+2)].
    n : sinkage exponent [-], > 0.
    """

    k_c: float
    k_phi: float
    n: float

    def __post_init__(self):
        object.__setattr__(self, "k_c", v._finite("k_c", self.k_c))
        object.__setattr__(self, "k_phi", v._finite("k_phi", self.k_phi))
        object.__setattr__(self, "n", v.exponent("n", self.n))

    def modulus(self, b) -> float:
        """k = k_c/b + k_phi [N/m^(n+2)] for a loaded area of smaller dimension ``b`` [m]; must be > 0."""
        b = v.positive_array("b", b)
        k = self.k_c / b + self.k_phi
        if np.any(k <= 0.0):
            raise ValueError(
                f"k_c/b + k_phi must be > 0 (got {k!r} for b = {b!r} m); check k_c, k_phi and b"
            )
        return float(k) if np.ndim(k) == 0 else k

    def to_dict(self) -> dict:
        """Plain dict, SI units, for JSON."""
        return asdict(self)


def pressure(sinkage, b, soil: BekkerParams):
    """Bekker pressure p = (k_c/b + k_phi) z^n [Pa] at sinkage ``sinkage`` z >= 0 [m] under a loaded
    area of smaller dimension ``b`` [m]. Arrays broadcast."""
    z = v.non_negative_array("sinkage", sinkage)
    return soil.modulus(b) * z**soil.n


def circular_plate_load(sinkage, radius, soil: BekkerParams):
    """Load [N] on a rigid circular plate of radius ``radius`` r [m] at sinkage z [m]:

        F = pi r^2 (k_c/r + k_phi) z^n
    """
    z = v.non_negative_array("sinkage", sinkage)
    r = v.positive_array("radius", radius)
    return math.pi * r**2 * soil.modulus(r) * z**soil.n


def circular_plate_sinkage(load, radius, soil: BekkerParams):
    """Equilibrium sinkage [m] of a circular plate of radius r [m] under load F >= 0 [N]
    (inverse of :func:`circular_plate_load`): z = (F / (pi r^2 (k_c/r + k_phi)))^(1/n)."""
    f = v.non_negative_array("load", load)
    r = v.positive_array("radius", radius)
    return (f / (math.pi * r**2 * soil.modulus(r))) ** (1.0 / soil.n)


def rectangular_plate_load(sinkage, width, length, soil: BekkerParams):
    """Load [N] on a rigid rectangular plate ``width`` x ``length`` [m] at sinkage z [m]:

        F = w l (k_c/b + k_phi) z^n,   b = min(w, l)
    """
    z = v.non_negative_array("sinkage", sinkage)
    w = v.positive_array("width", width)
    l = v.positive_array("length", length)
    return w * l * soil.modulus(np.minimum(w, l)) * z**soil.n


def rectangular_plate_sinkage(load, width, length, soil: BekkerParams):
    """Sinkage [m] of a rectangular plate under load F >= 0 [N]; inverse of
    :func:`rectangular_plate_load`."""
    f = v.non_negative_array("load", load)
    w = v.positive_array("width", width)
    l = v.positive_array("length", length)
    return (f / (w * l * soil.modulus(np.minimum(w, l)))) ** (1.0 / soil.n)
