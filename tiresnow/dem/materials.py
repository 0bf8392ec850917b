"""Materials and their pairwise-mixed contact properties.

A :class:`Material` holds the properties of one substance (snow grains, tire rubber, steel).
:func:`contact_table` mixes every pair once, at set-up, into flat arrays indexed
``[material_i, material_j]`` that the kernels read; nothing is mixed in the hot loop.

Mixing rules (Hertz–Mindlin as in EDEM and LIGGGHTS ``model hertz``/``tangential history``):

    1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j                              [Pa]
    1/G* = 2 (2 - nu_i)(1 + nu_i)/E_i + 2 (2 - nu_j)(1 + nu_j)/E_j          [Pa]

Restitution, sliding and rolling friction and cohesion energy density are pair properties in
EDEM/LIGGGHTS; where no pair value is given (``overrides``) the geometric mean of the two
materials' values is used. So is the sintered-neck strength (a pair with a non-sintering material,
strength 0, never sinters). The yield pressure of a pair is that of the softer material: the
smaller of the two non-zero values (0, elastic, when neither yields).

The damping ratio used by the normal and tangential dashpots follows from the restitution
coefficient e (Tsuji et al. 1992; EDEM and LIGGGHTS ``hertz``):

    beta = ln(e) / sqrt(ln(e)^2 + pi^2)     (beta <= 0)

For the Hertz spring with the dashpot 2 sqrt(5/6) beta sqrt(S_n m*) this reproduces e exactly
(the normal force is not clipped at zero, as in LIGGGHTS without ``limitForce``); see
``tests/dem/test_contact_normal.py``.

Validity of the SJKR cohesion (a measured limit): cohesion alone pulls a contact to the
overlap where the Hertz force balances k A, A ~ 2 pi R* delta (spheres and planes alike):

    delta_c / R* = (3 pi k / (2 E*))^2

Hertz holds for small overlaps; :func:`contact_table` refuses pairs with delta_c / R* above
``MAX_COHESIVE_OVERLAP`` = 0.05. Measured (E = 10 MPa grains, E* = 5.5 MPa): k = 2e5 J/m^3
(delta_c/R* = 0.03) settles a bed; k = 1e6 J/m^3 (0.74) squashes grains into each other and into
the walls, and beds never came to rest (rms grain speeds 0.06-2.5 m/s; settled: < 0.002 m/s).

On a yielding pair the envelope pi p_y R* delta is linear in delta, like the attraction
(2 k + sigma_s) pi R* delta of the cohesion and the neck, so a contact is pulled in without bound
unless 2 k + sigma_s < p_y (refused otherwise; measured: a bed packed at k = 2.5e6 J/m^3,
sigma_s = 4 MPa, p_y = 5 MPa blew up at the floor).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

__all__ = ["Material", "ContactTable", "contact_table", "rayleigh_timestep", "cohesive_overlap",
           "MAX_COHESIVE_OVERLAP"]

MAX_COHESIVE_OVERLAP = 0.05  # delta_c / R* allowed for the SJKR cohesion (module docstring)


def cohesive_overlap(k, e_eff):
    """Overlap ratio delta_c / R* = (3 pi k / (2 E*))^2 [-] at which the SJKR attraction k A
    (A = 2 pi R* delta) balances the Hertz force 4/3 E* sqrt(R*) delta^1.5, for k [J/m^3] and
    E* [Pa]."""
    return (3.0 * math.pi * k / (2.0 * e_eff)) ** 2


@dataclass(frozen=True)
class Material:
    """Properties of one particle or wall material (SI).

    Attributes:
        young_modulus: E [Pa], > 0.
        poisson_ratio: nu [-], in (-1, 0.5).
        density: rho [kg/m^3], > 0 (walls and rigid bodies ignore it).
        restitution: coefficient of normal restitution e [-], in (0, 1].
        friction: Coulomb sliding friction coefficient mu [-], >= 0.
        rolling_friction: rolling friction coefficient mu_r [-], >= 0 (dimensionless, the lever
            arm is mu_r R*).
        cohesion_energy_density: SJKR cohesion k [J/m^3 = N/m^2], >= 0; the attraction is k times
            the contact area.
        yield_pressure: mean contact pressure p_y at which a contact yields plastically [Pa],
            >= 0 (0: elastic; :mod:`tiresnow.dem.contact`).
        sinter_strength: strength sigma_s of the neck a yielded contact sinters into [Pa],
            >= 0 and < yield_pressure (0: no neck).
    """

    young_modulus: float = 1e8
    poisson_ratio: float = 0.3
    density: float = 600.0
    restitution: float = 0.3
    friction: float = 0.5
    rolling_friction: float = 0.1
    cohesion_energy_density: float = 0.0
    yield_pressure: float = 0.0
    sinter_strength: float = 0.0

    def __post_init__(self):
        checks = {
            "young_modulus": (self.young_modulus > 0, "> 0"),
            "poisson_ratio": (-1.0 < self.poisson_ratio < 0.5, "in (-1, 0.5)"),
            "density": (self.density > 0, "> 0"),
            "restitution": (0.0 < self.restitution <= 1.0, "in (0, 1]"),
            "friction": (self.friction >= 0, ">= 0"),
            "rolling_friction": (self.rolling_friction >= 0, ">= 0"),
            "cohesion_energy_density": (self.cohesion_energy_density >= 0, ">= 0"),
            "yield_pressure": (self.yield_pressure >= 0, ">= 0"),
            "sinter_strength": (self.sinter_strength == 0 or 0 < self.sinter_strength < self.yield_pressure,
                                f"0, or in (0, yield_pressure={self.yield_pressure:g}) Pa"),
        }
        for f in fields(self):
            value = getattr(self, f.name)
            if not math.isfinite(value):
                raise ValueError(f"Material.{f.name} must be finite, got {value!r}")
            ok, allowed = checks[f.name]
            if not ok:
                raise ValueError(f"Material.{f.name} must be {allowed}, got {value!r}")

    @property
    def shear_modulus(self) -> float:
        """G = E / (2 (1 + nu)) [Pa]."""
        return self.young_modulus / (2.0 * (1.0 + self.poisson_ratio))


@dataclass(frozen=True)
class ContactTable:
    """Pair properties, each an ``(M, M)`` float64 array indexed by the two material ids.

    Attributes:
        e_eff: effective Young's modulus E* [Pa].
        g_eff: effective shear modulus G* [Pa].
        beta: damping ratio from restitution, ln e / sqrt(ln^2 e + pi^2) [-] (<= 0).
        friction: sliding friction mu [-].
        rolling_friction: rolling friction mu_r [-].
        cohesion: SJKR cohesion energy density k [J/m^3].
        yield_pressure: plastic yield pressure p_y [Pa] (0: elastic).
        sinter_strength: sintered-neck strength sigma_s [Pa].
    """

    e_eff: np.ndarray
    g_eff: np.ndarray
    beta: np.ndarray
    friction: np.ndarray
    rolling_friction: np.ndarray
    cohesion: np.ndarray
    yield_pressure: np.ndarray
    sinter_strength: np.ndarray


_PAIR_KEYS = ("restitution", "friction", "rolling_friction", "cohesion_energy_density", "sinter_strength")
_OVERRIDE_KEYS = _PAIR_KEYS + ("yield_pressure",)


def damping_ratio(restitution: float) -> float:
    """beta(e) = ln e / sqrt(ln^2 e + pi^2) [-]; 0 for a perfectly elastic contact (e = 1)."""
    if restitution >= 1.0:
        return 0.0
    le = math.log(restitution)
    return le / math.sqrt(le * le + math.pi * math.pi)


def contact_table(materials, overrides=None) -> ContactTable:
    """Mix every pair of ``materials`` into a :class:`ContactTable`.

    Args:
        materials: sequence of :class:`Material`.
        overrides: optional ``{(i, j): {"friction": ..., "restitution": ..., ...}}`` giving pair
            values (symmetric) for any of ``restitution``, ``friction``, ``rolling_friction``,
            ``cohesion_energy_density``, ``yield_pressure``, ``sinter_strength``.
    """
    m = len(materials)
    if m == 0:
        raise ValueError("materials: need at least one Material")
    shape = (m, m)
    e_eff, g_eff, beta, mu, mur, coh, yld, sint = (np.zeros(shape) for _ in range(8))
    overrides = overrides or {}
    for (a, b), vals in overrides.items():
        for key in vals:
            if key not in _OVERRIDE_KEYS:
                raise ValueError(f"overrides[{a},{b}]: unknown key {key!r}; allowed {_OVERRIDE_KEYS}")
    for i, mi in enumerate(materials):
        for j, mj in enumerate(materials):
            e_eff[i, j] = 1.0 / ((1 - mi.poisson_ratio**2) / mi.young_modulus
                                 + (1 - mj.poisson_ratio**2) / mj.young_modulus)
            g_eff[i, j] = 1.0 / (2 * (2 - mi.poisson_ratio) * (1 + mi.poisson_ratio) / mi.young_modulus
                                 + 2 * (2 - mj.poisson_ratio) * (1 + mj.poisson_ratio) / mj.young_modulus)
            pair = {k: math.sqrt(getattr(mi, k) * getattr(mj, k)) for k in _PAIR_KEYS}
            yielding = [p for p in (mi.yield_pressure, mj.yield_pressure) if p > 0]
            pair["yield_pressure"] = min(yielding) if yielding else 0.0
            pair.update(overrides.get((i, j), overrides.get((j, i), {})))
            Material(**pair)  # validates
            beta[i, j] = damping_ratio(pair["restitution"])
            mu[i, j] = pair["friction"]
            mur[i, j] = pair["rolling_friction"]
            coh[i, j] = pair["cohesion_energy_density"]
            yld[i, j] = pair["yield_pressure"]
            sint[i, j] = pair["sinter_strength"]
            if yld[i, j] > 0 and 2.0 * coh[i, j] + sint[i, j] >= yld[i, j]:
                raise ValueError(
                    f"cohesion_energy_density={coh[i, j]:g} J/m^3 and sinter_strength={sint[i, j]:g} Pa of the "
                    f"material pair ({i}, {j}) pull a yielding contact in without bound (their attraction "
                    f"(2 k + sigma_s) pi R* delta reaches the yield envelope pi p_y R* delta): keep "
                    f"2 k + sigma_s < yield_pressure = {yld[i, j]:g} Pa")
            ratio = cohesive_overlap(coh[i, j], e_eff[i, j])
            if ratio > MAX_COHESIVE_OVERLAP:
                k_max = 2.0 * e_eff[i, j] * math.sqrt(MAX_COHESIVE_OVERLAP) / (3.0 * math.pi)
                raise ValueError(
                    f"cohesion_energy_density={coh[i, j]:g} J/m^3 of the material pair ({i}, {j}) pulls a contact "
                    f"to an overlap of {ratio:.2g} R* on its own, beyond the SJKR/Hertz validity of "
                    f"{MAX_COHESIVE_OVERLAP:g} R*: keep it <= {k_max:.3g} J/m^3 (E* = {e_eff[i, j]:.3g} Pa)")
    return ContactTable(e_eff, g_eff, beta, mu, mur, coh, yld, sint)


def rayleigh_timestep(radius: float, material: Material) -> float:
    """Rayleigh time step of a sphere [s] (Li et al. 2005; EDEM's reference step):

        T_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766)
    """
    g = material.shear_modulus
    return math.pi * radius * math.sqrt(material.density / g) / (0.1631 * material.poisson_ratio + 0.8766)
