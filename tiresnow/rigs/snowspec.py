"""The configured snow resolved once: every engine object a rig builds from the ``snow``, ``rubber``,
``steel`` and ``contact`` sections, named.

A validated config (:func:`tiresnow.checks.load_config`; ``config/schema.yaml`` holds each key's
default, range and doc) goes through :func:`snow_spec` once per bed or run; the rigs, the packing
and the base read the :class:`SnowSpec`'s fields, never the config's snow keys. A bond's tensile
strength, say, travels ``snow.bonds.tensile_strength_Pa`` -> ``SnowSpec.bed_bond.tensile_strength``
-> the engine's bond table (``tiresnow.dem.bonds.PAR_TENSILE``).

Material indices used by every rig simulation: ``SNOW = 0`` (the grains), ``RUBBER = 1`` (tire),
``STEEL = 2`` (plate, box walls), ``SYMMETRY = 3`` (frictionless mirror walls of half and quarter
domains).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from types import MappingProxyType
from typing import Mapping

from tiresnow.dem import BondModel, Material

SNOW, RUBBER, STEEL, SYMMETRY = 0, 1, 2, 3

__all__ = ["SnowSpec", "snow_spec", "SNOW", "RUBBER", "STEEL", "SYMMETRY"]


@dataclass(frozen=True)
class SnowSpec:
    """The snow of one config, resolved (SI)."""

    particle_radius_m: float        # mean grain radius
    radius_spread: float            # radii uniform in r (1 +- spread)
    removed_fraction: float         # grains removed before bonding (a porous skeleton)
    insertion: str                  # how the grains enter the box: lattice | random (pack_bed)
    rolling_model: str              # cdt | epsd | none
    rolling_damping: float          # EPSD rolling dashpot ratio
    grain: Material                 # the grains' material (index SNOW)
    bed_bond: BondModel | None      # glued between touching grains when the bed is made; None: not glued
    bond_law: BondModel             # snow.bonds' law, glued or not (the frozen base's and the necks' start from it)
    base: Mapping                   # what identifies the base: {"kind": ...} (+ "strength_Pa" when frozen)
    base_bond: BondModel | None     # a frozen base's grain-to-anchor bond; None for another base
    gap_tolerance: float            # grains closer than this fraction of their radius touch (bonding, the floor)
    sinter_bond: BondModel | None   # the bond pressed grains sinter into during a run; None: no sintering
    sinter_pressure_Pa: float       # the Hertz mean contact pressure at which a pair sinters (0: off)
    sinter_interval_s: float        # how often pressed contacts are searched
    materials: tuple                # (snow, rubber, steel, mirror) by the indices above
    interactions: Mapping           # (i, j) -> pair properties overriding the geometric-mean mixing


def _pair(p):
    return MappingProxyType({"restitution": p["restitution"], "friction": p["friction"],
                             "rolling_friction": p["rolling_friction"],
                             "cohesion_energy_density": p["cohesion_energy_density_J_m3"]})


def snow_spec(cfg) -> SnowSpec:
    """Resolve the snow of a validated config (every key of ``snow`` is read here, and only here)."""
    s = cfg["snow"]
    grain = Material(young_modulus=s["young_modulus_Pa"], poisson_ratio=s["poisson_ratio"],
                     density=s["density_kg_m3"], restitution=s["restitution"], friction=s["friction"],
                     rolling_friction=s["rolling_friction"],
                     cohesion_energy_density=s["cohesion_energy_density_J_m3"],
                     yield_pressure=s["yield_pressure_Pa"], sinter_strength=s["sinter_strength_Pa"])
    b = s["bonds"]
    law = BondModel(young_modulus=b["young_modulus_Pa"], stiffness_ratio=b["stiffness_ratio"],
                    radius_ratio=b["radius_ratio"], tensile_strength=b["tensile_strength_Pa"],
                    shear_strength=b["shear_strength_Pa"], compressive_strength=b["compressive_strength_Pa"],
                    damping=b["damping"], gap_tolerance=b["gap_tolerance"])
    kind = str(s["base"]["kind"])
    base = {"kind": kind}
    base_bond = None
    if kind == "frozen":
        base["strength_Pa"] = float(s["base"]["strength_Pa"])
        base_bond = replace(law, tensile_strength=base["strength_Pa"], shear_strength=base["strength_Pa"])
    ps = s["pressure_sintering"]
    sinter = (None if ps["pressure_Pa"] == 0 else
              replace(law, young_modulus=ps["young_modulus_Pa"], radius_ratio=ps["radius_ratio"]))
    rubber = Material(young_modulus=cfg["rubber"]["young_modulus_Pa"], poisson_ratio=cfg["rubber"]["poisson_ratio"],
                      density=1000.0, restitution=0.5, friction=0.5, rolling_friction=0.0)
    steel = Material(young_modulus=cfg["steel"]["young_modulus_Pa"], poisson_ratio=cfg["steel"]["poisson_ratio"],
                     density=7800.0, restitution=0.5, friction=0.3, rolling_friction=0.0)
    mirror = replace(steel, restitution=grain.restitution, friction=0.0)
    interactions = {(SNOW, RUBBER): _pair(cfg["contact"]["snow_rubber"]),
                    (SNOW, STEEL): _pair(cfg["contact"]["snow_steel"]),
                    (SNOW, SYMMETRY): MappingProxyType({"friction": 0.0, "rolling_friction": 0.0,
                                                       "cohesion_energy_density": 0.0})}
    return SnowSpec(particle_radius_m=s["particle_radius_m"], radius_spread=s["radius_spread"],
                    removed_fraction=s["removed_fraction"], insertion=s["insertion"], rolling_model=s["rolling_model"],
                    rolling_damping=s["rolling_damping"], grain=grain,
                    bed_bond=law if b["enabled"] else None, bond_law=law, base=MappingProxyType(base),
                    base_bond=base_bond, gap_tolerance=b["gap_tolerance"], sinter_bond=sinter,
                    sinter_pressure_Pa=ps["pressure_Pa"], sinter_interval_s=ps["interval_s"],
                    materials=(grain, rubber, steel, mirror), interactions=MappingProxyType(interactions))
