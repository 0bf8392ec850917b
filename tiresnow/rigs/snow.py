"""The study's snow beds and fidelity floors, and what every rig's simulation shares, built from
the validated config; the snow's engine objects (materials, bonds, base, sintering) are resolved
once by :func:`~tiresnow.rigs.snowspec.snow_spec`, with the material indices SNOW, RUBBER, STEEL,
SYMMETRY.

Fidelity floors (coarse-graining may not go below them; :func:`check_fidelity`):

* ``PLATE_DIAMETERS``   >= 10 grain diameters across the smallest plate (its diameter);
* ``DEPTH_DIAMETERS``   >= 6 grain diameters over each bed's depth;
* ``CONTACT_DIAMETERS`` >= 8 grain diameters along the tire's contact length, taken at the
  paper's smallest median sinkage ``NOMINAL_SINKAGE_M`` = 21.1 mm: l = sqrt(2 R h - h^2).
"""

from __future__ import annotations

import math

from tiresnow.dem.packing import Bed, pack_bed
from tiresnow.terramechanics import parse_tire_size

from .base import with_base
from .snowspec import RUBBER, SNOW, STEEL, SnowSpec, snow_spec

PLATE_DIAMETERS = 10.0
DEPTH_DIAMETERS = 6.0
CONTACT_DIAMETERS = 8.0
NOMINAL_SINKAGE_M = 0.0211


def attach_sintering(sim, snow: SnowSpec):
    """Enable pressure sintering on a rig's simulation when the snow has it; a neck too stiff for
    the time step is refused naming the key."""
    if snow.sinter_bond is None:
        return
    try:
        sim.enable_pressure_sintering(snow.sinter_bond, snow.sinter_pressure_Pa, snow.sinter_interval_s)
    except ValueError as err:
        raise ValueError(f"snow.pressure_sintering.young_modulus_Pa = {snow.sinter_bond.young_modulus:g} (with "
                         f"radius_ratio {snow.sinter_bond.radius_ratio:g}) is too stiff for the time step: {err}") from None


_PAIR_KEYS = {(SNOW, SNOW): "snow.cohesion_energy_density_J_m3",
              (SNOW, RUBBER): "contact.snow_rubber.cohesion_energy_density_J_m3",
              (SNOW, STEEL): "contact.snow_steel.cohesion_energy_density_J_m3"}


def check_contacts(cfg):
    """Raise ``ValueError`` naming the config key when a contact pair is outside the contact
    model's validity (:func:`tiresnow.dem.materials.contact_table`: SJKR cohesion so strong that
    it alone squashes a contact)."""
    from tiresnow.dem.materials import contact_table

    snow = snow_spec(cfg)
    mats, inter = snow.materials, snow.interactions
    for pair, key in _PAIR_KEYS.items():
        try:
            contact_table([mats[pair[0]], mats[pair[1]]] if pair[0] != pair[1] else [mats[pair[0]]],
                          {(0, 1): inter[pair]} if pair in inter else None)
        except ValueError as err:
            raise ValueError(f"{key}: {err}") from None


def simulation_options(cfg, snow: SnowSpec):
    """Keyword arguments shared by every rig's :class:`~tiresnow.dem.Simulation` (with the snow's
    materials and pair overrides)."""
    from tiresnow.dem.sleep import SleepCriterion

    d = cfg["dem"]
    z = d["sleep"]
    sleep = (SleepCriterion(z["speed_m_s"], z["rest_time_s"], z["body_distance_m"]) if z["enabled"] else None)
    return {"materials": list(snow.materials), "interactions": snow.interactions,
            "dt_fraction": d["dt_fraction"], "rolling_model": snow.rolling_model,
            "rolling_damping": snow.rolling_damping, "skin": d["skin_fraction"] * snow.particle_radius_m,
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


def _pack(cfg, size, depth, seed, progress=None, mirror=()) -> Bed:
    """A bed packed on the frictional floor, recorded for the base of ``snow.base`` (which the rigs
    apply when they build their simulation, :mod:`~tiresnow.rigs.base`); ``mirror``: the sides at
    x = 0 / y = 0 that are mirror planes (:func:`~tiresnow.dem.packing.pack_bed`)."""
    return with_base(_pack_grains(cfg, size, depth, seed, progress, mirror), cfg)


def _pack_grains(cfg, size, depth, seed, progress=None, mirror=()) -> Bed:
    snow = snow_spec(cfg)
    return pack_bed(size, depth, snow.particle_radius_m, snow.grain, radius_spread=snow.radius_spread,
                    seed=seed, bond_model=snow.bed_bond, rolling_model=snow.rolling_model,
                    removed_fraction=snow.removed_fraction, n_chunks=cfg["dem"]["threads"], progress=progress,
                    mirror=mirror, insertion=snow.insertion)


def plate_symmetric(cfg, symmetric=None):
    """Whether the plate rig simulates a quarter bed (``plate_test.symmetry``, or the override)."""
    return cfg["plate_test"]["symmetry"] == "quarter" if symmetric is None else bool(symmetric)


def tire_symmetric(cfg, symmetric=None):
    """Whether the tire rig simulates half the width (``tire_test.symmetry``, or the override)."""
    return cfg["tire_test"]["symmetry"] == "half" if symmetric is None else bool(symmetric)


def plate_bed_size(cfg, symmetric=None):
    """Footprint of the simulated plate bed: the paper's, or one quarter of it with two mirror
    planes through the plate's axis (``plate_test.symmetry: quarter``; docs/domain.md)."""
    symmetric = plate_symmetric(cfg, symmetric)
    p = cfg["plate_test"]
    f = 0.5 if symmetric else 1.0
    return f * p["bed_length_m"], f * p["bed_width_m"]


def tire_bed_size(cfg, symmetric=None):
    """Footprint of the simulated tire bed: the configured one, or half its width with a mirror
    plane in the tire's mid-plane (``tire_test.symmetry: half``; docs/domain.md)."""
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
    mirror = ("x", "y") if plate_symmetric(cfg, symmetric) else ()
    return _pack(cfg, plate_bed_size(cfg, symmetric), depth, p["seed"] + int(repeat), progress, mirror)


def make_tire_bed(cfg, repeat, progress=None, symmetric=None, depth_m=None) -> Bed:
    """The tire-test bed of replicate ``repeat`` (seed = tire_test.seed + repeat); ``depth_m``:
    another depth (the deep-bed control, twice the configured one)."""
    check_fidelity(cfg, ("tire",))
    t = cfg["tire_test"]
    if not 0 <= repeat < t["repeats"]:
        raise ValueError(f"repeat must be in [0, {t['repeats'] - 1}], got {repeat}")
    depth = t["bed_depth_m"] if depth_m is None else float(depth_m)
    mirror = ("y",) if tire_symmetric(cfg, symmetric) else ()
    return _pack(cfg, tire_bed_size(cfg, symmetric), depth, t["seed"] + repeat, progress, mirror)
