"""The plate rig's one-run protocol: a load staircase, the whole pressure-sinkage curve of one bed
and radius in one penetration (as a bevameter records it), instead of one fresh bed per load.

The disk is set up as for a dead-load run (:mod:`~tiresnow.rigs.plate`) and loaded through the loads
in rising order: the first ramped on from 0 over ``plate_test.load_ramp_s``, each next one from the
previous over the same ramp, each held until the plate is at rest under it (the dead-load run's
criteria: :func:`~tiresnow.rigs.plate.rest`) or until ``plate_test.max_time_s`` after its ramp
began. A step's sinkage is the mean depth over its rest window, from the same zero (the disk's first
contact with the bed as packed). A step that does not come to rest ends the staircase: its sinkage
is its last window's, reported with ``equilibrium`` false, and the steps above it are not run (NaN),
never a result passed off as rest.

With ``plate_test.unload.enabled``, every step at rest is followed by an unload-reload cycle, as in
a bevameter's repetitive loading (Wong, *Terramechanics and Off-Road Vehicle Engineering*, ch. 4):
the unload step of :mod:`~tiresnow.rigs.unload` (Wong's unloading modulus k_u from that step's
load), then the step's load ramped back on over ``load_ramp_s`` and held to rest (its
``reload_sinkage_m``; less the step's ``sinkage_m`` it is the set the cycle left), then the next
step. So one staircase gives one k_u per load, as the dead-load runs do. The top step is unloaded
once its end state is measured, and not reloaded. An unload or reload that does not come to rest
ends the staircase as a step would (``equilibrium`` false, the steps above not run; the end state is
then the one the cycle stopped in).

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
from .probe import attach_probe, finish_run, run_counters
from .snow import plate_symmetric
from .unload import applied_load, set_vertical_load_ramp, unload_plate

__all__ = ["run_plate_staircase", "staircase_rows"]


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
    rho_before = plate_density(sim.positions[: sim.n_real], sim.masses[: sim.n_real], centre, radius_m, surface,
                               area=footprint)
    mass_before = rho_before * footprint * surface
    quantities = {"depth_m": lambda s: surface - (s.body(plate).position[2] - half_t),
                  "contact_force_N": lambda s: share * s.body(plate).contact_force[2],
                  "velocity_m_s": lambda s: s.body(plate).velocity[2],
                  "load_N": lambda s: applied_load(s, plate, share)}
    cycles = bool(p["unload"]["enabled"])
    u_max = p["unload"]["max_time_s"] if cycles else 0.0
    duration = len(loads) * (2 * p["max_time_s"] + u_max)
    probe, every = attach_probe(sim, cfg, out_dir, quantities, duration_s=duration, body=plate, body_name="plate",
                                color=(160, 160, 170),
                                label=f"plate r={radius_m:g} m staircase {loads[0]:g}-{loads[-1]:g} N" if progress else None)
    hold = max(1, int(round(p["equilibrium_hold_s"] / (every * sim.dt))))
    nan = float("nan")
    steps = {k: [nan] * len(loads) for k in STEP_KEYS + UNLOAD_KEYS}
    at_rest = 0
    whole = True  # no unload or reload failed to come to rest
    start, previous = 0.0, 0.0
    for k, load in enumerate(loads):
        if k > 0:
            start = sim.time
            set_vertical_load_ramp(sim, plate, start, p["load_ramp_s"], previous / share, load / share)
        ok = rest(sim, probe, p, every, hold, load, start + p["load_ramp_s"], start + p["max_time_s"])
        steps["step_start_s"][k] = float(start)
        _window(steps, k, probe, hold, "sinkage_m", "contact_force_N", "sinking_rate_m_s")
        if not ok:
            break
        steps["rest_time_s"][k] = float(sim.time - start)
        at_rest += 1
        previous = load
        if cycles and k < len(loads) - 1:  # the unload-reload cycle; the top step's unload follows the end state
            if not (_unload(sim, cfg, plate, share, load, radius_m, probe, every, hold, steps, k)
                    and _reload(sim, p, plate, share, load, probe, every, hold, steps, k)):
                whole = False
                break
    equilibrium = at_rest == len(loads) and whole
    summary = {"radius_m": radius_m, "loads_N": list(loads), "pressure_Pa": [f / (math.pi * radius_m**2) for f in loads],
               **{key: steps[key] for key in STEP_KEYS}, "steps_at_rest": int(at_rest), "equilibrium": bool(equilibrium),
               "bed_depth_m": float(bed.height), "deep_bed": bool(bed.height > 1.5 * p["bed_depth_m"]),
               **run_counters(sim, wall0, bed.seed), "surface_m": float(surface), "surface_mean_m": float(bed.surface_height),
               "zero_offset_m": float(surface - bed.surface_height)}
    summary.update(end_state(sim, cfg, plate, centre, radius_m, half_t, footprint, rho_before, mass_before))
    if cycles and equilibrium:  # the top step's unload, from the loaded end state
        _unload(sim, cfg, plate, share, loads[-1], radius_m, probe, every, hold, steps, len(loads) - 1)
    summary.update({key: steps[key] for key in UNLOAD_KEYS})
    summary.update({"sim_time_s": float(sim.time), "wall_time_s": float(time.perf_counter() - wall0),
                    "asleep_fraction": float(sim.asleep_fraction()),
                    "asleep_pair_fraction": float(sim.asleep_pair_fraction())})
    finish_run(out_dir, probe, probe.columns(), summary, cfg=cfg, kind="plate_staircase")
    return summary


STEP_KEYS = ("sinkage_m", "contact_force_N", "sinking_rate_m_s", "rest_time_s", "step_start_s")
UNLOAD_KEYS = ("unload_load_N", "unload_sinkage_m", "unload_contact_force_N", "unload_rest_time_s",
               "unloading_modulus_Pa_m", "unload_rebound_m", "reload_sinkage_m")


def _window(steps, k, probe, hold, depth_key, force_key, rate_key=None):
    """Step ``k``'s rest-window means (depth, contact force and, with ``rate_key``, sinking rate) into ``steps``."""
    cols = probe.columns()
    steps[depth_key][k] = float(np.mean(cols["depth_m"][-hold:]))
    if force_key:
        steps[force_key][k] = float(np.mean(cols["contact_force_N"][-hold:]))
    if rate_key:
        steps[rate_key][k] = float((cols["depth_m"][-1] - cols["depth_m"][-hold]) /
                                   max(cols["time_s"][-1] - cols["time_s"][-hold], 1e-12))


def _unload(sim, cfg, plate, share, load, radius_m, probe, every, hold, steps, k) -> bool:
    """Step ``k``'s unload (:func:`~tiresnow.rigs.unload.unload_plate` from its rest state); whether it came to rest."""
    t0 = sim.time
    u = unload_plate(sim, cfg, plate, share, load, radius_m, probe, every, hold, steps["sinkage_m"][k],
                     steps["contact_force_N"][k], True)
    for key in ("unload_load_N", "unload_sinkage_m", "unload_contact_force_N", "unloading_modulus_Pa_m",
                "unload_rebound_m"):
        steps[key][k] = float(u[key])
    if u["unload_equilibrium"]:
        steps["unload_rest_time_s"][k] = float(sim.time - t0)
    return bool(u["unload_equilibrium"])


def _reload(sim, p, plate, share, load, probe, every, hold, steps, k) -> bool:
    """Step ``k``'s load back on over ``load_ramp_s`` and held to rest; whether it came to rest."""
    start = sim.time
    set_vertical_load_ramp(sim, plate, start, p["load_ramp_s"], steps["unload_load_N"][k] / share, load / share)
    ok = rest(sim, probe, p, every, hold, load, start + p["load_ramp_s"], start + p["max_time_s"])
    if ok:
        _window(steps, k, probe, hold, "reload_sinkage_m", None)
    return ok


def staircase_rows(summary) -> list[dict]:
    """A ``plate_staircase`` summary as one row per load in the shape of a ``plate_run`` record (what
    the plate table, the Bekker and k_u fits read): the step's own lists (``equilibrium``: the step
    came to rest; ``unload_equilibrium``: its unload did), the bed's and run's scalars on every row,
    and the end state (overlaps, densification, sleep) and the run's times on the row of the last
    step run, NaN on the others; ``staircase_step`` and ``staircase_steps`` say where a row stands.
    A summary read back from its file (NaN stored as null) gives the same rows."""
    nan = float("nan")
    s = {k: ([nan if x is None else x for x in v] if isinstance(v, list) else (nan if v is None else v))
         for k, v in summary.items()}  # read back from JSON, NaN is null
    loads = s["loads_N"]
    last = max(k for k in range(len(loads)) if math.isfinite(s["sinkage_m"][k]))
    lists = {k for k, v in s.items() if isinstance(v, list)}
    end_keys = ("overlap_ratio_p90", "overlap_ratio_max", "density_under_plate_kg_m3", "column_mass_retained",
                "asleep_fraction", "asleep_pair_fraction", "sim_time_s", "wall_time_s")
    common = {k: v for k, v in s.items() if k not in lists and k not in end_keys
              and k not in ("loads_N", "equilibrium", "steps_at_rest", "provenance")}
    rows = []
    for k, load in enumerate(loads):
        row = dict(common, load_N=float(load), **{key: s[key][k] for key in lists if key != "loads_N"})
        row.update(equilibrium=math.isfinite(s["rest_time_s"][k]),
                   unload_equilibrium=math.isfinite(s["unload_rest_time_s"][k]),
                   staircase_step=k, staircase_steps=len(loads), staircase_equilibrium=bool(s["equilibrium"]))
        row.update({key: (s.get(key, float("nan")) if k == last else float("nan")) for key in end_keys})
        rows.append(row)
    return rows
