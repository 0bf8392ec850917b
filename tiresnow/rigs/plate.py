"""The plate-sinkage rig: a rigid disk pressed into a snow bed by a ramped dead load.

Set-up (paper §2.3.1, docs/paper.md §1): a solid steel disk of radius a and thickness t is placed
just above the highest grain under its face (its first contact, the sinkage zero) and loaded by a dead
load ramped linearly from 0 to F over ``load_ramp_s``; its vertical DOF is free, all others are
held, and a load-frame damper ``damping_N_s_m`` (force -c v) keeps the light disk from rattling
on the grains (it vanishes at rest, so the equilibrium is unchanged). The simulated bed is the paper's footprint with the disk at its centre; with
``plate_test.symmetry: quarter`` it is one quarter of it, the disk's axis on the line where two
mirror planes meet (x = 0, y = 0), so the quarter disk carries F/4 and every force is reported for
the whole disk (x4). The two planes are mirror planes done with images (:mod:`tiresnow.dem.mirror`:
contacts and bonds across them, the double image near the axis); whether the quarter matches the
whole bed is measured (docs/domain.md).

Measured every output interval: depth z of the disk's face below its first contact with the bed
(:func:`~tiresnow.rigs.measure.plate_first_contact`: the highest grain top under the face; the
summary's ``surface_mean_m`` is the mean of the bed's column maxima, ``zero_offset_m`` the
difference), the
contact force (whole disk), the disk's velocity. Equilibrium: after the ramp, over the last
``equilibrium_hold_s`` the disk's net sinking rate (depth change / hold time) stays below
``equilibrium_speed_m_s`` and the mean contact force is within ``equilibrium_force_tolerance``
of the load (means, because the disk rattles on individual grains); the sinkage is then the mean
depth over that hold. A run
that reaches ``max_time_s`` first reports ``equilibrium: false`` (and its last depth), never a
result passed off as equilibrium.
Then, if ``plate_test.unload.enabled``, the unload step of :mod:`~tiresnow.rigs.unload`
(load lowered, rest state again, Wong's unloading modulus ``unloading_modulus_Pa_m``).
The summary's ``overlap_ratio_p90`` / ``overlap_ratio_max`` are delta/R* of the grain contacts
below the disk (within its radius) at the end (:func:`~tiresnow.rigs.measure.overlap_ratios`).
Densification (:func:`~tiresnow.rigs.measure.plate_density`): ``density_before_kg_m3`` is the bulk
density of the column under the disk's face, floor to first contact, on the bed as packed;
``density_under_plate_kg_m3`` the same footprint at rest under the load, floor to the face;
``column_mass_retained`` the ratio of the two columns' masses (1: the snow under the plate was
compacted in place; below 1: some was pushed out sideways).
"""

from __future__ import annotations

import math
import time

import numpy as np

import tiresnow.dem as dem

from . import runlock
from .base import Base, add_bed
from .measure import overlap_summary, plate_density, plate_first_contact
from .probe import attach_probe, finish_run, run_counters
from .unload import applied_load, unload_plate
from .snow import PLATE_DIAMETERS, attach_sintering, plate_symmetric, simulation_options
from .snowspec import SNOW, STEEL, snow_spec

QUARTER = 4.0  # the simulated quarter disk carries 1/4 of the load


def check_plate_args(cfg, radius_m, load_N):
    """Refuse a plate radius or load out of range (before any bed is packed)."""
    d = 2.0 * cfg["snow"]["particle_radius_m"]
    if not (radius_m > 0 and math.isfinite(radius_m)):
        raise ValueError(f"radius_m must be > 0, got {radius_m!r}")
    if 2 * radius_m / d < PLATE_DIAMETERS:
        raise ValueError(f"radius_m={radius_m:g} m: the plate spans {2 * radius_m / d:.1f} grain diameters, "
                         f"the fidelity floor is {PLATE_DIAMETERS:g} (radius_m >= {PLATE_DIAMETERS * d / 2:g} m)")
    if not (load_N > 0 and math.isfinite(load_N)):
        raise ValueError(f"load_N must be > 0, got {load_N!r}")


def _validate(cfg, bed, radius_m, load_N, symmetric=True):
    check_plate_args(cfg, radius_m, load_N)
    fit = (0.9 if symmetric else 0.45) * min(bed.size)  # quarter bed: plate axis in its corner
    if radius_m > fit:
        raise ValueError(f"radius_m={radius_m:g} m does not fit the bed {bed.size} m "
                         f"(radius_m <= {fit:.3g} m)")


def build_plate_simulation(cfg, bed, radius_m, load_N, symmetric=None):
    """The plate-test :class:`~tiresnow.dem.Simulation` and the plate's body index.

    ``symmetric``: the bed is a quarter with mirror planes (default: ``plate_test.symmetry``); False: a full bed with the
    plate at its centre (used to check the symmetry, ``config/scans/mirror_plate.yaml``)."""
    p = cfg["plate_test"]
    symmetric = plate_symmetric(cfg, symmetric)
    snow = snow_spec(cfg)
    lx, ly = bed.size
    top = bed.height * 3 + 0.2
    sim = dem.Simulation(domain=((-0.05, -0.05, -0.05), (lx + 0.05, ly + 0.05, top)), **simulation_options(cfg, snow))
    if symmetric != (bed.mirror == ("x", "y")):
        raise ValueError(f"plate_test.symmetry = {'quarter' if symmetric else 'none'} but the bed was packed "
                         f"{'with' if bed.mirror else 'without'} mirror planes at x = 0 and y = 0: pack it again "
                         f"for this symmetry")
    add_bed(sim, snow, bed, SNOW)  # with the bed's mirror planes (images) through the plate's axis
    share = QUARTER if symmetric else 1.0
    sim.add_plane((0, 0, 0), (0, 0, 1), STEEL)
    if not symmetric:
        sim.add_plane((0, 0, 0), (1, 0, 0), STEEL)
        sim.add_plane((0, 0, 0), (0, 1, 0), STEEL)
    sim.add_plane((lx, 0, 0), (-1, 0, 0), STEEL)
    sim.add_plane((0, ly, 0), (0, -1, 0), STEEL)
    thick = p["plate_thickness_m"]
    gap = 0.25 * snow.particle_radius_m
    ramp = ([0.0, p["load_ramp_s"]], [[0, 0, 0, 0, 0, 0], [0, 0, -load_N / share, 0, 0, 0]])
    centre = (0.0, 0.0) if symmetric else (0.5 * lx, 0.5 * ly)
    z0 = plate_zero(bed, centre, radius_m) + 0.5 * thick + gap
    plate = sim.add_body(dem.disk(radius_m, thick, position=(*centre, z0), material=STEEL,
                                  mass=p["plate_mass_kg"] / share,
                                  inertia=(1.0, 1.0, 1.0), free=(False, False, True, False, False, False),
                                  load=ramp, damping=p["damping_N_s_m"] / share))
    attach_sintering(sim, snow)
    return sim, plate, share


def plate_zero(bed, centre_xy, radius_m):
    """The plate's sinkage zero [m]: where its face first touches the bed (the highest grain top
    under it), or the bed's mean surface if no grain lies under it."""
    z = plate_first_contact(bed.positions, bed.radii, centre_xy, radius_m)
    return z if math.isfinite(z) else bed.surface_height


def rest(sim, probe, p, every, hold, load_N, not_before_s, until_s) -> bool:
    """Run the plate until it is at rest under ``load_N`` (the criteria of the module doc, checked
    every ``hold`` samples from ``not_before_s`` on), or until ``until_s``; whether it came to rest."""
    while sim.time < until_s - 1e-12:
        sim.run_steps(every * hold)
        cols = probe.columns()
        if sim.time < not_before_s or len(cols["time_s"]) < hold:
            continue
        z = cols["depth_m"][-hold:]
        f = cols["contact_force_N"][-hold:]
        rate = abs(z[-1] - z[0]) / (cols["time_s"][-1] - cols["time_s"][-hold])
        if rate < p["equilibrium_speed_m_s"] and abs(f.mean() - load_N) / load_N < p["equilibrium_force_tolerance"]:
            return True
    return False


def end_state(sim, cfg, plate, centre, radius_m, half_t, footprint, rho_before, mass_before) -> dict:
    """The summary's keys of the plate's loaded state: the overlaps of the contacts under it, the
    column's densification and the base's state."""
    c = sim.body(plate).position
    n = sim.n_real  # the grains, not the mirror images
    x = sim.positions[:n]
    under = np.hypot(x[:, 0] - c[0], x[:, 1] - c[1]) < radius_m
    out = dict(overlap_summary(x, sim.radii[:n], under))
    rho = plate_density(x, sim.masses[:n], centre, radius_m, c[2] - half_t, area=footprint)
    out.update({"density_before_kg_m3": rho_before, "density_under_plate_kg_m3": rho,
                "column_mass_retained": float(rho * footprint * (c[2] - half_t) / mass_before)})
    base = Base.of(sim, snow_spec(cfg))
    out.update({"base": base.kind, "base_fixed_spheres": int(len(base.fixed)), "base_bonds": int(len(base.bonds)),
                "base_bonds_broken": base.broken(sim)})
    return out


def run_plate_test(cfg, bed, radius_m, load_N, out_dir, progress=True, symmetric=None):
    """Run one plate test; write ``timeseries.csv``, ``summary.json``, ``recording.rrd`` into
    ``out_dir`` (atomically) and return the summary dict (SI; keys listed in the module docs)."""
    symmetric = plate_symmetric(cfg, symmetric)
    _validate(cfg, bed, radius_m, load_N, symmetric)
    with runlock.hold_dir(out_dir) as out_dir:  # one writer per run directory, before any DEM work
        return _plate_run(cfg, bed, radius_m, load_N, out_dir, progress, symmetric)


def _plate_run(cfg, bed, radius_m, load_N, out_dir, progress, symmetric):
    """:func:`run_plate_test`'s run, in its locked run directory."""
    p = cfg["plate_test"]
    wall0 = time.perf_counter()
    sim, plate, share = build_plate_simulation(cfg, bed, radius_m, load_N, symmetric)
    lx, ly = bed.size
    centre = (0.0, 0.0) if symmetric else (0.5 * lx, 0.5 * ly)
    surface = plate_zero(bed, centre, radius_m)
    half_t = 0.5 * p["plate_thickness_m"]
    footprint = math.pi * radius_m**2 / share  # the part of the disk inside the simulated bed
    rho_before = plate_density(sim.positions[: sim.n_real], sim.masses[: sim.n_real], centre, radius_m, surface,
                               area=footprint)
    mass_before = rho_before * footprint * surface

    def depth(s):
        return surface - (s.body(plate).position[2] - half_t)

    def force(s):
        return share * s.body(plate).contact_force[2]

    quantities = {"depth_m": depth, "contact_force_N": force,
                  "velocity_m_s": lambda s: s.body(plate).velocity[2],
                  "load_N": lambda s: applied_load(s, plate, share)}
    probe, every = attach_probe(sim, cfg, out_dir, quantities, duration_s=p["max_time_s"], body=plate,
                                body_name="plate", color=(160, 160, 170),
                                label=f"plate r={radius_m:g} m F={load_N:g} N" if progress else None)

    hold = max(1, int(round(p["equilibrium_hold_s"] / (every * sim.dt))))
    equilibrium = rest(sim, probe, p, every, hold, load_N, p["load_ramp_s"], p["max_time_s"])
    cols = probe.columns()
    window = slice(-hold, None)
    sinkage = float(np.mean(cols["depth_m"][window]))
    summary = {
        "radius_m": float(radius_m), "load_N": float(load_N), "sinkage_m": sinkage,
        "pressure_Pa": float(load_N / (math.pi * radius_m**2)), "equilibrium": bool(equilibrium),
        "contact_force_N": float(np.mean(cols["contact_force_N"][window])),
        "bed_depth_m": float(bed.height), "deep_bed": bool(bed.height > 1.5 * p["bed_depth_m"]),
        **run_counters(sim, wall0, bed.seed), "surface_m": float(surface), "surface_mean_m": float(bed.surface_height),
        "zero_offset_m": float(surface - bed.surface_height),
        "sinking_rate_m_s": float((cols["depth_m"][-1] - cols["depth_m"][-hold]) /
                                  max(cols["time_s"][-1] - cols["time_s"][-hold], 1e-12)),
    }
    summary.update(end_state(sim, cfg, plate, centre, radius_m, half_t, footprint, rho_before, mass_before))
    # the unload step (Wong's unloading modulus, tiresnow/rigs/unload.py), after the loaded state is measured
    summary.update(unload_plate(sim, cfg, plate, share, load_N, radius_m, probe, every, hold, sinkage,
                                summary["contact_force_N"], equilibrium))
    summary.update({"sim_time_s": float(sim.time), "wall_time_s": float(time.perf_counter() - wall0),
                    "asleep_fraction": float(sim.asleep_fraction()),
                    "asleep_pair_fraction": float(sim.asleep_pair_fraction())})
    finish_run(out_dir, probe, probe.columns(), summary, cfg=cfg, kind="plate_run")  # the time series runs on through the unload step
    return summary
