"""The study's materials, snow beds and fidelity floors, built from the validated config.

Material indices used by every rig simulation:

    SNOW = 0 (the grains), RUBBER = 1 (tire), STEEL = 2 (plate, box walls),
    SYMMETRY = 3 (frictionless mirror walls for half/quarter domains)

Fidelity floors (coarse-graining may not go below them; :func:`check_fidelity`):

* ``PLATE_DIAMETERS``   >= 10 grain diameters across the smallest plate (its diameter);
* ``DEPTH_DIAMETERS``   >= 6 grain diameters over each bed's depth;
* ``CONTACT_DIAMETERS`` >= 8 grain diameters along the tire's contact length, taken at the
  paper's smallest median sinkage ``NOMINAL_SINKAGE_M`` = 21.1 mm: l = sqrt(2 R h - h^2).
"""

from __future__ import annotations

import math
from dataclasses import replace

from tiresnow.dem import BondModel, Material
from tiresnow.dem.packing import Bed, pack_bed
from tiresnow.terramechanics import parse_tire_size

from .base import with_base

SNOW, RUBBER, STEEL, SYMMETRY = 0, 1, 2, 3

PLATE_DIAMETERS = 10.0
DEPTH_DIAMETERS = 6.0
CONTACT_DIAMETERS = 8.0
NOMINAL_SINKAGE_M = 0.0211


def snow_material(cfg) -> Material:
    s = cfg["snow"]
    return Material(young_modulus=s["young_modulus_Pa"], poisson_ratio=s["poisson_ratio"],
                    density=s["density_kg_m3"], restitution=s["restitution"], friction=s["friction"],
                    rolling_friction=s["rolling_friction"],
                    cohesion_energy_density=s["cohesion_energy_density_J_m3"],
                    yield_pressure=s["yield_pressure_Pa"], sinter_strength=s["sinter_strength_Pa"])


def _bed_bond(cfg) -> BondModel:
    """The bond of ``snow.bonds`` (whether or not the bed glues it)."""
    b = cfg["snow"]["bonds"]
    return BondModel(young_modulus=b["young_modulus_Pa"], stiffness_ratio=b["stiffness_ratio"],
                     radius_ratio=b["radius_ratio"], tensile_strength=b["tensile_strength_Pa"],
                     shear_strength=b["shear_strength_Pa"],
                     compressive_strength=b["compressive_strength_Pa"], damping=b["damping"],
                     gap_tolerance=b["gap_tolerance"])


def bond_model(cfg) -> BondModel | None:
    """The bond glued when the bed is made (None when ``snow.bonds.enabled`` is false)."""
    return _bed_bond(cfg) if cfg["snow"]["bonds"]["enabled"] else None


def sintering_model(cfg) -> BondModel | None:
    """The bond that pressed grains sinter into during a run (``snow.pressure_sintering``; None
    when its ``pressure_Pa`` is 0): its own modulus and radius ratio, the rest as ``snow.bonds``."""
    ps = cfg["snow"]["pressure_sintering"]
    if ps["pressure_Pa"] == 0:
        return None
    return replace(_bed_bond(cfg), young_modulus=ps["young_modulus_Pa"], radius_ratio=ps["radius_ratio"])


def attach_sintering(sim, cfg):
    """Enable pressure sintering on a rig's simulation when the config asks for it; a neck too
    stiff for the time step is refused naming the key."""
    model = sintering_model(cfg)
    if model is None:
        return
    ps = cfg["snow"]["pressure_sintering"]
    try:
        sim.enable_pressure_sintering(model, ps["pressure_Pa"], ps["interval_s"])
    except ValueError as err:
        raise ValueError(f"snow.pressure_sintering.young_modulus_Pa = {ps['young_modulus_Pa']:g} (with radius_ratio "
                         f"{ps['radius_ratio']:g}) is too stiff for the time step: {err}") from None


def materials(cfg):
    """``(materials, interactions)`` for :class:`tiresnow.dem.Simulation` (indices as above)."""
    snow = snow_material(cfg)
    rubber = Material(young_modulus=cfg["rubber"]["young_modulus_Pa"], poisson_ratio=cfg["rubber"]["poisson_ratio"],
                      density=1000.0, restitution=0.5, friction=0.5, rolling_friction=0.0)
    steel = Material(young_modulus=cfg["steel"]["young_modulus_Pa"], poisson_ratio=cfg["steel"]["poisson_ratio"],
                     density=7800.0, restitution=0.5, friction=0.3, rolling_friction=0.0)
    mirror = Material(young_modulus=cfg["steel"]["young_modulus_Pa"], poisson_ratio=cfg["steel"]["poisson_ratio"],
                      density=7800.0, restitution=snow.restitution, friction=0.0, rolling_friction=0.0)

    def pair(p):
        return {"restitution": p["restitution"], "friction": p["friction"],
                "rolling_friction": p["rolling_friction"],
                "cohesion_energy_density": p["cohesion_energy_density_J_m3"]}

    interactions = {(SNOW, RUBBER): pair(cfg["contact"]["snow_rubber"]),
                    (SNOW, STEEL): pair(cfg["contact"]["snow_steel"]),
                    (SNOW, SYMMETRY): {"friction": 0.0, "rolling_friction": 0.0,
                                       "cohesion_energy_density": 0.0}}
    return [snow, rubber, steel, mirror], interactions


_PAIR_KEYS = {(SNOW, SNOW): "snow.cohesion_energy_density_J_m3",
              (SNOW, RUBBER): "contact.snow_rubber.cohesion_energy_density_J_m3",
              (SNOW, STEEL): "contact.snow_steel.cohesion_energy_density_J_m3"}


def check_contacts(cfg):
    """Raise ``ValueError`` naming the config key when a contact pair is outside the contact
    model's validity (:func:`tiresnow.dem.materials.contact_table`: SJKR cohesion so strong that
    it alone squashes a contact)."""
    from tiresnow.dem.materials import contact_table

    mats, inter = materials(cfg)
    for pair, key in _PAIR_KEYS.items():
        try:
            contact_table([mats[pair[0]], mats[pair[1]]] if pair[0] != pair[1] else [mats[pair[0]]],
                          {(0, 1): inter[pair]} if pair in inter else None)
        except ValueError as err:
            raise ValueError(f"{key}: {err}") from None


def simulation_options(cfg):
    """Keyword arguments shared by every rig's :class:`~tiresnow.dem.Simulation`."""
    from tiresnow.dem.sleep import SleepCriterion

    d = cfg["dem"]
    z = d["sleep"]
    sleep = (SleepCriterion(z["speed_m_s"], z["rest_time_s"], z["body_distance_m"]) if z["enabled"] else None)
    return {"dt_fraction": d["dt_fraction"], "rolling_model": cfg["snow"]["rolling_model"],
            "rolling_damping": cfg["snow"]["rolling_damping"],
            "skin": d["skin_fraction"] * cfg["snow"]["particle_radius_m"],
            "n_chunks": d["threads"], "sleep": sleep}


def tire_geometry(cfg):
    """(unloaded radius R [m], width B [m]) of the tire from its ISO size code."""
    size = parse_tire_size(cfg["tire_test"]["size_code"])
    return size.unloaded_radius, size.width


def check_fidelity(cfg, which=("plate", "tire")):
    """Raise ``ValueError`` naming the floor when the grains are too coarse for the rigs (and
    naming the key when a contact pair is invalid, :func:`check_contacts`)."""
    check_contacts(cfg)
    d = 2.0 * cfg["snow"]["particle_radius_m"]
    checks = []
    if "plate" in which:
        p = cfg["plate_test"]
        checks += [("plate_test.radii_m (smallest plate diameter)", 2 * min(p["radii_m"]), PLATE_DIAMETERS),
                   ("plate_test.bed_depth_m", p["bed_depth_m"], DEPTH_DIAMETERS)]
    if "tire" in which:
        t = cfg["tire_test"]
        r, _ = tire_geometry(cfg)
        h = NOMINAL_SINKAGE_M
        checks += [("tire_test.bed_depth_m", t["bed_depth_m"], DEPTH_DIAMETERS),
                   ("tire contact length at 21.1 mm sinkage", math.sqrt(2 * r * h - h * h), CONTACT_DIAMETERS)]
    for name, length, floor in checks:
        if length / d < floor - 1e-9:
            raise ValueError(
                f"snow.particle_radius_m={d / 2:g} m is too coarse: {name} = {length:g} m spans "
                f"{length / d:.1f} grain diameters, the fidelity floor is {floor:g} "
                f"(particle_radius_m <= {length / (2 * floor):.4g} m)")


def _pack(cfg, size, depth, seed, progress=None) -> Bed:
    """A bed packed on the frictional floor, recorded for the base of ``snow.base`` (which the rigs
    apply when they build their simulation, :mod:`~tiresnow.rigs.base`)."""
    s = cfg["snow"]
    return with_base(_pack_grains(cfg, size, depth, seed, progress), cfg)


def _pack_grains(cfg, size, depth, seed, progress=None) -> Bed:
    s = cfg["snow"]
    return pack_bed(size, depth, s["particle_radius_m"], snow_material(cfg), radius_spread=s["radius_spread"],
                    seed=seed, bond_model=bond_model(cfg), rolling_model=s["rolling_model"],
                    removed_fraction=s["removed_fraction"],
                    n_chunks=cfg["dem"]["threads"], progress=progress)


def plate_symmetric(cfg, symmetric=None):
    """Whether the plate rig simulates a quarter bed (``plate_test.symmetry``, or the override)."""
    return cfg["plate_test"]["symmetry"] == "quarter" if symmetric is None else bool(symmetric)


def tire_symmetric(cfg, symmetric=None):
    """Whether the tire rig simulates half the width (``tire_test.symmetry``, or the override)."""
    return cfg["tire_test"]["symmetry"] == "half" if symmetric is None else bool(symmetric)


def plate_bed_size(cfg, symmetric=None):
    """Footprint of the simulated plate bed: the paper's, or one quarter of it with two mirror
    walls through the plate's axis (``plate_test.symmetry: quarter``; docs/domain.md)."""
    symmetric = plate_symmetric(cfg, symmetric)
    p = cfg["plate_test"]
    f = 0.5 if symmetric else 1.0
    return f * p["bed_length_m"], f * p["bed_width_m"]


def tire_bed_size(cfg, symmetric=None):
    """Footprint of the simulated tire bed: the configured one, or half its width with a mirror
    wall in the tire's mid-plane (``tire_test.symmetry: half``; docs/domain.md)."""
    symmetric = tire_symmetric(cfg, symmetric)
    t = cfg["tire_test"]
    return t["bed_length_m"], (0.5 if symmetric else 1.0) * t["bed_width_m"]


def make_plate_bed(cfg, deep=False, progress=None, symmetric=None, depth_m=None, repeat=0) -> Bed:
    """The plate-test bed (the paper's footprint, or a quarter), ``deep``: twice the configured depth
    (control); ``depth_m``: another depth (e.g. the tire bed's, for a like-for-like Bekker law);
    ``repeat``: bed k of the plate series (seed plate_test.seed + k)."""
    check_fidelity(cfg, ("plate",))
    p = cfg["plate_test"]
    depth = p["bed_depth_m"] * (2 if deep else 1) if depth_m is None else float(depth_m)
    return _pack(cfg, plate_bed_size(cfg, symmetric), depth, p["seed"] + int(repeat), progress)


def make_tire_bed(cfg, repeat, progress=None, symmetric=None, depth_m=None) -> Bed:
    """The tire-test bed of replicate ``repeat`` (seed = tire_test.seed + repeat); ``depth_m``:
    another depth (the deep-bed control, twice the configured one)."""
    check_fidelity(cfg, ("tire",))
    t = cfg["tire_test"]
    if not 0 <= repeat < t["repeats"]:
        raise ValueError(f"repeat must be in [0, {t['repeats'] - 1}], got {repeat}")
    depth = t["bed_depth_m"] if depth_m is None else float(depth_m)
    return _pack(cfg, tire_bed_size(cfg, symmetric), depth, t["seed"] + repeat, progress)
