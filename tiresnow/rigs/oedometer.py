"""The confined-compression (oedometer) rig: the study's snow in a rigid square box, pressed by a
piston at a constant speed to a set pressure and unloaded at the same speed.

Set-up: a bed of the configured snow (its grains, bonds, base and pressure sintering, as the plate's)
is packed in a ``box_width_m`` square box ``bed_depth_m`` deep on a steel floor; the four side walls
are frictionless planes (no wall friction takes part of the load, so the piston's pressure is the
column's). The piston is a steel disk wider than the box's diagonal, its face starting
``CLEARANCE_RADII`` mean grain radii above the highest grain; it moves down at ``piston_speed_m_s``
until its mean pressure reaches ``max_pressure_Pa``, then up at the same speed until its pressure
falls to ``LIFT_OFF_FRACTION`` of that, or until ``max_time_s``.

Measured every output interval: the face's height h above the floor, the axial strain
ε = (h0 − h) / h0 with h0 the bed's surface height (:attr:`~tiresnow.dem.packing.Bed.surface_height`,
the level a flat face resting on it meets), the piston's pressure p = F_z / W² and the bulk
density ρ = M / (W² h) (M: the bed's grains' mass, a frozen base's anchors left out; the summary's
``mass_below_piston_fraction`` checks that every grain stayed below the face).

Summary: the pressure and the density reached; the **loading and unloading moduli**, the secants
Δp/Δε of the loading branch from half the maximum pressure to the maximum and of the unloading branch
from the maximum back to half of it (equal on an elastic packing; a snow that compacts loads on a
fraction of the modulus it unloads on); the strain left once the piston lifted off.
The curve itself is in ``timeseries.csv``.
"""

from __future__ import annotations

import math
import time
from dataclasses import replace

import numpy as np

import tiresnow.dem as dem

from . import runlock
from .base import add_bed
from .probe import attach_probe, finish_run, run_counters
from .snow import DEPTH_DIAMETERS, _pack, attach_sintering, check_contacts, simulation_options
from .snowspec import SNOW, STEEL, SYMMETRY, snow_spec

BOX_DIAMETERS = 10.0        # fidelity floor: the box at least this many grain diameters wide
CLEARANCE_RADII = 0.5       # the piston's face starts this many mean radii above the highest grain
LIFT_OFF_FRACTION = 0.01    # unloading ends when the pressure falls to this fraction of the maximum
PISTON_THICKNESS_M = 0.02

__all__ = ["make_oedometer_bed", "run_oedometer_test", "oedometer_curve_summary", "check_oedometer_fidelity"]


def check_oedometer_fidelity(cfg):
    """Refuse a box narrower than ``BOX_DIAMETERS`` or a bed shallower than ``DEPTH_DIAMETERS``
    grain diameters (one line naming the key and the floor)."""
    o = cfg["oedometer_test"]
    d = 2.0 * cfg["snow"]["particle_radius_m"]
    for key, length, floor in (("oedometer_test.box_width_m", o["box_width_m"], BOX_DIAMETERS),
                               ("oedometer_test.bed_depth_m", o["bed_depth_m"], DEPTH_DIAMETERS)):
        if length / d < floor - 1e-9:
            raise ValueError(f"{key} = {length:g} m spans {length / d:.1f} grain diameters of snow.particle_radius_m = "
                             f"{d / 2:g} m; the fidelity floor is {floor:g} ({key} >= {floor * d:.4g} m)")


def make_oedometer_bed(cfg, repeat=0, progress=None):
    """The oedometer's bed ``repeat`` (seed ``oedometer_test.seed + repeat``)."""
    check_oedometer_fidelity(cfg)
    check_contacts(cfg)
    o = cfg["oedometer_test"]
    w = o["box_width_m"]
    return _pack(cfg, (w, w), o["bed_depth_m"], o["seed"] + int(repeat), progress)


def build_oedometer_simulation(cfg, bed):
    """The oedometer's :class:`~tiresnow.dem.Simulation`, its piston's body index and the bed's
    grains' indices (a frozen base's anchors are not the snow's)."""
    o = cfg["oedometer_test"]
    snow = snow_spec(cfg)
    w = bed.size[0]
    top = float((bed.positions[:, 2] + bed.radii).max())
    sim = dem.Simulation(domain=((-0.05, -0.05, -0.05), (w + 0.05, w + 0.05, 3 * top + 0.2)),
                         **dict(simulation_options(cfg, snow), sleep=None))  # every grain is pressed
    grains, _ = add_bed(sim, snow, bed, SNOW)
    sim.add_plane((0, 0, 0), (0, 0, 1), STEEL)
    for point, normal in (((0, 0, 0), (1, 0, 0)), ((w, 0, 0), (-1, 0, 0)), ((0, 0, 0), (0, 1, 0)), ((0, w, 0), (0, -1, 0))):
        sim.add_plane(point, normal, SYMMETRY)
    face0 = top + CLEARANCE_RADII * float(np.mean(bed.radii))
    piston = sim.add_body(dem.disk(w, PISTON_THICKNESS_M, position=(0.5 * w, 0.5 * w, face0 + 0.5 * PISTON_THICKNESS_M),
                                   material=STEEL, mass=1.0, velocity=(0, 0, -o["piston_speed_m_s"], 0, 0, 0)))
    attach_sintering(sim, snow)
    return sim, piston, grains


def run_oedometer_test(cfg, bed, out_dir, progress=True):
    """Run one confined compression of ``bed``; write ``timeseries.csv``, ``summary.json``,
    ``recording.rrd`` into ``out_dir`` (atomically) and return the summary (SI)."""
    o = cfg["oedometer_test"]
    check_oedometer_fidelity(cfg)
    lx, ly = bed.size
    if abs(lx - ly) > 1e-12 or abs(lx - o["box_width_m"]) > 1e-9 or bed.mirror:
        raise ValueError(f"the bed {bed.size} m is not the configured oedometer box "
                         f"({o['box_width_m']:g} x {o['box_width_m']:g} m, no mirror planes)")
    with runlock.hold_dir(out_dir) as out_dir:  # one writer per run directory, before any DEM work
        return _oedometer_run(cfg, bed, out_dir, progress)


def _oedometer_run(cfg, bed, out_dir, progress):
    o = cfg["oedometer_test"]
    wall0 = time.perf_counter()
    sim, piston, grains = build_oedometer_simulation(cfg, bed)
    w = bed.size[0]
    area = w * w
    h0 = float(bed.surface_height)
    mass = float(sim.masses[grains].sum())
    half_t = 0.5 * PISTON_THICKNESS_M

    def face(s):
        return s.body(piston).position[2] - half_t

    def pressure(s):
        return s.body(piston).contact_force[2] / area

    quantities = {"face_height_m": face, "strain": lambda s: (h0 - face(s)) / h0, "pressure_Pa": pressure,
                  "density_kg_m3": lambda s: mass / (area * face(s)),
                  "piston_velocity_m_s": lambda s: s.body(piston).velocity[2]}
    probe, every = attach_probe(sim, cfg, out_dir, quantities, duration_s=o["max_time_s"], body=piston,
                                body_name="piston", color=(160, 160, 170),
                                label=f"oedometer to {o['max_pressure_Pa']:g} Pa" if progress else None)
    p_max, v = o["max_pressure_Pa"], o["piston_speed_m_s"]
    unload_start, reached, lifted = math.nan, False, False
    while sim.time < o["max_time_s"] - 1e-12:
        sim.run_steps(every)
        p = pressure(sim)  # the state the probe has just sampled
        if not reached and p >= p_max:
            reached, unload_start = True, float(sim.time)
            sim.bodies[piston] = replace(sim.bodies[piston], velocity=(0, 0, v, 0, 0, 0))
            sim._pack_bodies()  # the piston's prescribed velocity, from now on
        elif reached and p <= LIFT_OFF_FRACTION * p_max:
            lifted = True
            break
    cols = probe.columns()
    x = sim.positions[grains, 2]
    summary = {**oedometer_curve_summary(cols, unload_start),
               "max_pressure_reached": bool(reached), "lifted_off": bool(lifted),
               "box_width_m": float(w), "bed_depth_m": float(bed.height), "surface_m": h0,
               "density_initial_kg_m3": float(mass / (area * h0)),
               "mass_below_piston_fraction": float(sim.masses[grains][x < face(sim)].sum() / mass),
               **run_counters(sim, wall0, bed.seed)}
    finish_run(out_dir, probe, cols, summary, cfg=cfg, kind="oedometer_run")
    return summary


def oedometer_curve_summary(cols, unload_start_s) -> dict:
    """The maximum state, the loading and unloading moduli and the strain left, from the columns of
    one compression (module docstring); ``unload_start_s`` NaN: it never reached its pressure (the
    unloading keys are then NaN)."""
    t = np.asarray(cols["time_s"])
    eps = np.asarray(cols["strain"])
    p = np.asarray(cols["pressure_Pa"])
    rho = np.asarray(cols["density_kg_m3"])
    loading = t <= unload_start_s if math.isfinite(unload_start_s) else np.ones(len(t), bool)
    k = int(np.argmax(np.where(loading, p, -np.inf)))

    def secant(j):
        return float((p[k] - p[j]) / (eps[k] - eps[j])) if eps[k] != eps[j] else math.nan

    below = np.flatnonzero(loading[:k] & (p[:k] <= 0.5 * p[k]))  # the last loading sample at half the maximum
    out = {"pressure_max_Pa": float(p[k]), "strain_at_max": float(eps[k]), "density_at_max_kg_m3": float(rho[k]),
           "loading_modulus_Pa": secant(int(below[-1])) if len(below) else math.nan,
           "unloading_modulus_Pa": math.nan, "strain_left": math.nan}
    if math.isfinite(unload_start_s):
        un = ~loading
        half = np.flatnonzero(un & (p <= 0.5 * p[k]))
        if len(half):
            out["unloading_modulus_Pa"] = secant(int(half[0]))
        if un.any():
            out["strain_left"] = float(eps[un][-1])
    return out
