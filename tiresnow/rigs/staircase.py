"""The plate rig's one-run protocol: a load staircase, the whole pressure-sinkage curve of one bed
and radius in one penetration (as a bevameter records it), instead of one fresh bed per load.

The disk is set up as for a dead-load run (:mod:`~tiresnow.rigs.plate`) and loaded through the loads
in rising order: the first ramped on from 0 over ``plate_test.load_ramp_s``, each next one from the
previous over the same ramp, each held until the plate is at rest under it (the dead-load run's
criteria: :func:`~tiresnow.rigs.plate.rest`) or until ``plate_test.max_time_s`` after its ramp
began. A step's sinkage is the mean depth over its rest window, from the same zero (the disk's first
contact with the bed as packed). A step that does not come to rest ends the staircase: its sinkage
is its last window's, reported with ``equilibrium`` false, and the steps above it are not run (NaN),
never a result passed off as rest. Then, if ``plate_test.unload.enabled`` and every step came to
rest, the unload step (:mod:`~tiresnow.rigs.unload`) from the top load.

Whether a snow's staircase gives its fresh-bed dead-load sinkage at each load is a measurement (a
crushing snow need not be path-independent): ``config/scans/staircase_*.yaml``, docs/domain.md.
"""

from __future__ import annotations

import math
import time

import numpy as np

from . import runlock
from .measure import plate_density
from .plate import _validate, build_plate_simulation, end_state, plate_zero, rest
from .probe import attach_probe, finish_run
from .snow import plate_symmetric
from .unload import applied_load, set_vertical_load_ramp, unload_plate

__all__ = ["run_plate_staircase"]


def run_plate_staircase(cfg, bed, radius_m, loads_N, out_dir, progress=True, symmetric=None):
    """Run one load staircase (module doc) through ``loads_N`` (sorted, distinct); write
    ``timeseries.csv``, ``summary.json`` (a ``plate_staircase`` record: per-step lists in load order)
    and ``recording.rrd`` into ``out_dir`` atomically and return the summary."""
    loads = sorted(float(f) for f in loads_N)
    if not loads or len(set(loads)) != len(loads):
        raise ValueError(f"loads_N must be distinct loads, at least one; got {list(loads_N)!r}")
    symmetric = plate_symmetric(cfg, symmetric)
    for f in loads:
        _validate(cfg, bed, radius_m, f, symmetric)
    with runlock.hold_dir(out_dir) as out_dir:
        return _staircase(cfg, bed, float(radius_m), loads, out_dir, progress, symmetric)


def _staircase(cfg, bed, radius_m, loads, out_dir, progress, symmetric):
    p = cfg["plate_test"]
    wall0 = time.perf_counter()
    sim, plate, share = build_plate_simulation(cfg, bed, radius_m, loads[0], symmetric)
    lx, ly = bed.size
    centre = (0.0, 0.0) if symmetric else (0.5 * lx, 0.5 * ly)
    surface = plate_zero(bed, centre, radius_m)
    half_t = 0.5 * p["plate_thickness_m"]
    footprint = math.pi * radius_m**2 / share
    rho_before = plate_density(sim.positions, sim.masses, centre, radius_m, surface, area=footprint)
    mass_before = rho_before * footprint * surface
    quantities = {"depth_m": lambda s: surface - (s.body(plate).position[2] - half_t),
                  "contact_force_N": lambda s: share * s.body(plate).contact_force[2],
                  "velocity_m_s": lambda s: s.body(plate).velocity[2],
                  "load_N": lambda s: applied_load(s, plate, share)}
    duration = len(loads) * p["max_time_s"] + (p["unload"]["max_time_s"] if p["unload"]["enabled"] else 0.0)
    probe, every = attach_probe(sim, cfg, out_dir, quantities, duration_s=duration, body=plate, body_name="plate",
                                color=(160, 160, 170),
                                label=f"plate r={radius_m:g} m staircase {loads[0]:g}-{loads[-1]:g} N" if progress else None)
    hold = max(1, int(round(p["equilibrium_hold_s"] / (every * sim.dt))))
    nan = float("nan")
    steps = {k: [nan] * len(loads) for k in ("sinkage_m", "contact_force_N", "sinking_rate_m_s", "rest_time_s",
                                             "step_start_s")}
    at_rest = 0
    start, previous = 0.0, 0.0
    for k, load in enumerate(loads):
        if k > 0:
            start = sim.time
            set_vertical_load_ramp(sim, plate, start, p["load_ramp_s"], previous / share, load / share)
        ok = rest(sim, probe, p, every, hold, load, start + p["load_ramp_s"], start + p["max_time_s"])
        cols = probe.columns()
        w = slice(-hold, None)
        steps["sinkage_m"][k] = float(np.mean(cols["depth_m"][w]))
        steps["contact_force_N"][k] = float(np.mean(cols["contact_force_N"][w]))
        steps["sinking_rate_m_s"][k] = float((cols["depth_m"][-1] - cols["depth_m"][-hold]) /
                                             max(cols["time_s"][-1] - cols["time_s"][-hold], 1e-12))
        steps["step_start_s"][k] = float(start)
        if not ok:
            break
        steps["rest_time_s"][k] = float(sim.time - start)
        at_rest += 1
        previous = load
    equilibrium = at_rest == len(loads)
    summary = {"radius_m": radius_m, "loads_N": list(loads), "pressure_Pa": [f / (math.pi * radius_m**2) for f in loads],
               **steps, "steps_at_rest": int(at_rest), "equilibrium": bool(equilibrium),
               "bed_depth_m": float(bed.height), "deep_bed": bool(bed.height > 1.5 * p["bed_depth_m"]),
               "n_particles": int(sim.n_particles), "dt_s": float(sim.dt), "sim_time_s": float(sim.time),
               "wall_time_s": float(time.perf_counter() - wall0), "bonds_broken": int(sim.bonds_broken_total),
               "bonds_total": int(len(sim.bonds_broken)), "bonds_sintered": int(sim.bonds_sintered_total),
               "seed": int(bed.seed), "surface_m": float(surface), "surface_mean_m": float(bed.surface_height),
               "zero_offset_m": float(surface - bed.surface_height)}
    summary.update(end_state(sim, cfg, plate, centre, radius_m, half_t, footprint, rho_before, mass_before))
    summary.update(unload_plate(sim, cfg, plate, share, loads[-1], radius_m, probe, every, hold,  # NaN unless all at rest
                                steps["sinkage_m"][-1], steps["contact_force_N"][-1], equilibrium))
    summary.update({"sim_time_s": float(sim.time), "wall_time_s": float(time.perf_counter() - wall0),
                    "asleep_fraction": float(sim.asleep_fraction()),
                    "asleep_pair_fraction": float(sim.asleep_pair_fraction())})
    finish_run(out_dir, probe, probe.columns(), summary, cfg=cfg, kind="plate_staircase")
    return summary
