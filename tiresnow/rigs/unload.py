"""The plate rig's unload step: Wong's unloading modulus k_u measured at the end of a plate run.

Once the plate is at rest under its load F (sinkage z_u, contact pressure p_u), the dead load is
ramped down to ``plate_test.unload.to_load_fraction`` x F over ``ramp_s`` and held until the
plate is at rest again (the plate rig's own criteria: sinking rate below
``plate_test.equilibrium_speed_m_s`` and mean contact force within
``equilibrium_force_tolerance`` of the reduced load, over ``equilibrium_hold_s``), or until
``max_time_s`` after the ramp began. The snow springs back to z_a < z_u; the secant

    k_u = (p_u - p_a) / (z_u - z_a)        [Pa/m],  p = contact force / (pi r^2)

is the slope of Wong's unloading line p = p_u - k_u (z_u - z) between the two rest states (both
static, so the load frame's damper plays no part). The summary gains ``unload_*`` keys and
``unloading_modulus_Pa_m``; the time series runs on through the unload step (its ``load_N``
column follows the applied load, :func:`applied_load`).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np


def applied_load(sim, body, share=1.0) -> float:
    """The dead load [N] (positive downwards, whole plate) that body ``body``'s load table applies now."""
    times, values = sim.bodies[body]._tables["load"]
    return -share * float(np.interp(sim.time, times, values[:, 2]))


def set_vertical_load_ramp(sim, body, start_s, ramp_s, from_N, to_N):
    """Replace body ``body``'s load table with a vertical ramp from ``from_N`` to ``to_N`` (downwards
    positive, as applied to the simulated body) over [start_s, start_s + ramp_s]; its state is kept."""
    table = ([start_s, start_s + ramp_s], [[0, 0, -from_N, 0, 0, 0], [0, 0, -to_N, 0, 0, 0]])
    sim.bodies[body] = replace(sim.bodies[body], load=table)
    sim._pack_bodies()
    sim._invalidate()


def unload_plate(sim, cfg, plate, share, load_N, radius_m, probe, every, hold, sinkage_m, contact_force_N,
                 equilibrium):
    """Run the unload step on a plate at rest (see module docstring); returns the summary keys.

    ``probe`` is the run's probe (columns ``depth_m``, ``contact_force_N``), ``every`` its step
    interval, ``hold`` the rest window in samples; ``sinkage_m`` and ``contact_force_N`` the loaded
    rest state. A plate not at rest is not unloaded (``unload_equilibrium: false``, NaN modulus)."""
    u = cfg["plate_test"]["unload"]
    p = cfg["plate_test"]
    nan = float("nan")
    out = {"unload_load_N": nan, "unload_sinkage_m": nan, "unload_contact_force_N": nan,
           "unload_equilibrium": False, "unloading_modulus_Pa_m": nan, "unload_rebound_m": nan}
    if not u["enabled"] or not equilibrium:
        return out
    target = u["to_load_fraction"] * load_N
    t0 = sim.time
    set_vertical_load_ramp(sim, plate, t0, u["ramp_s"], load_N / share, target / share)
    sim.run(u["ramp_s"])
    rest = False
    while sim.time < t0 + u["max_time_s"] - 1e-12:
        sim.run_steps(every * hold)
        cols = probe.columns()
        z = cols["depth_m"][-hold:]
        f = cols["contact_force_N"][-hold:]
        rate = abs(z[-1] - z[0]) / (cols["time_s"][-1] - cols["time_s"][-hold])
        if rate < p["equilibrium_speed_m_s"] and abs(f.mean() - target) / target < p["equilibrium_force_tolerance"]:
            rest = True
            break
    cols = probe.columns()
    z_a = float(np.mean(cols["depth_m"][-hold:]))
    f_a = float(np.mean(cols["contact_force_N"][-hold:]))
    area = math.pi * radius_m**2
    dz = sinkage_m - z_a
    out.update({"unload_load_N": float(target), "unload_sinkage_m": z_a, "unload_contact_force_N": f_a,
                "unload_equilibrium": bool(rest), "unload_rebound_m": float(dz),
                "unloading_modulus_Pa_m": float((contact_force_N - f_a) / area / dz) if dz > 0 else nan})
    return out
