"""The direct-shear (shear box) rig: the study's snow sheared along a horizontal plane under a
dead normal load, to measure its Janosi–Hanamoto parameters c, φ, K.

Set-up (a DEM direct-shear box after ASTM D3080, built from the engine's two shapes):

* a bed of the configured snow (same grains, bonds and pressure sintering as the plate and tire
  runs) is packed in a box ``box_length_m`` (x, the shear direction) x ``box_width_m`` x
  ``box_height_m`` on a floor (plane z = 0);
* the box's side walls parallel to the shear (y = 0, y = W) are frictionless planes; the walls
  across it are split at the shear plane z_s = H/2: a **lower** pair (fixed) and an **upper** pair
  (driven along +x). Each is a thick, frictionless disk with its axis along x and a radius
  ``WALL_RADIUS_FACTOR`` times the box size, so its face is a flat wall over the whole width
  whose rim lies within W²/(8ρ) (≤ 0.2 mm here) of a straight edge; the lower pair's rims reach
  up to z_s, the upper pair's down to z_s + ``shear_gap_m`` (the gap centred on half the bed's
  height). Wall thickness ``2 h`` exceeds the
  travel, so the overhanging upper sample rests on the lower wall's top (as in a real box);
* a rigid lid (a disk wider than the box) starts just above the highest grain and comes to rest
  on the sample; its vertical DOF is free under a dead load ramped to σ_n · L · W over
  ``load_ramp_s`` (a damper ``damping_N_s_m`` stops it rattling), and it moves along x with the
  upper walls.

After ``load_ramp_s + settle_s`` the upper walls and the lid are driven at ``shear_speed_m_s``
(ramped on over 10 ms) until they have moved ``shear_displacement_m``.

Measured every output interval (forces on the whole box):

* shear displacement u = x travel of the upper box [m];
* shear force T = −(x contact force on the upper walls and the lid) [N] (what the drive supplies;
  also each part: the upper back wall, front wall and lid),
  and the reaction on the lower box (lower walls + floor), which equals T when the shear is
  quasi-static (a momentum check, ``tests/rigs/test_shear.py``);
* normal force N = lid contact force + the weight of the grains above the shear plane [N] (the
  lid's contact force is the dead load plus its damper's resistance c v_z, so N is measured, not
  assumed: a dilating sample at 0.0077 m/s gets 23 N more than the dead load, 2 % at 25 kPa);
* shear-plane area A(u) = W (L − u) (the corrected area), τ = T / A, σ = N / A [Pa];
* dilation: lid rise since the shear began [m].

Fidelity floors (:func:`check_shear_fidelity`, ASTM D3080's limits): the box at least
``BOX_DIAMETERS`` = 10 grain diameters long and wide, and at least ``HEIGHT_DIAMETERS`` = 6
high; the travel at most ``MAX_TRAVEL_FRACTION`` = 0.25 of the length; the gap at most
``GAP_RADII`` = 1.5 grain radii (below the smallest grain's diameter, 1.8 r, so no grain leaks
between the halves). The default gap is one grain radius: then no grain of the lower half
(centre below the lower walls' top) reaches up to the upper walls, which would otherwise sweep
the lower sample's top as they travel (measured: with a 2 mm gap the shear stress kept rising
with the swept length).
"""

from __future__ import annotations

import math
import time

import numpy as np

import tiresnow.dem as dem

from . import runlock
from .probe import attach_probe, finish_run, run_counters
from .snow import _pack, attach_sintering, check_contacts, simulation_options
from .snowspec import SNOW, STEEL, SYMMETRY, snow_spec

BOX_DIAMETERS = 10.0
HEIGHT_DIAMETERS = 6.0
MAX_TRAVEL_FRACTION = 0.25
GAP_RADII = 1.5
WALL_RADIUS_FACTOR = 25.0
LID_CLEARANCE_RADII = 0.05
RAMP_S = 0.01
G = 9.81


def check_shear_fidelity(cfg):
    """Raise ``ValueError`` naming the key when the shear box is below its fidelity floors or the
    travel / gap are out of range (one line, before any bed is packed)."""
    s = cfg["shear_test"]
    r = cfg["snow"]["particle_radius_m"]
    d = 2.0 * r
    for key, floor in (("box_length_m", BOX_DIAMETERS), ("box_width_m", BOX_DIAMETERS),
                       ("box_height_m", HEIGHT_DIAMETERS)):
        if s[key] / d < floor - 1e-9:
            raise ValueError(f"shear_test.{key} = {s[key]:g} m spans {s[key] / d:.1f} grain diameters, "
                             f"the fidelity floor is {floor:g} (shear_test.{key} >= {floor * d:.4g} m "
                             f"for snow.particle_radius_m = {r:g} m)")
    top = MAX_TRAVEL_FRACTION * s["box_length_m"]
    if s["shear_displacement_m"] > top + 1e-12:
        raise ValueError(f"shear_test.shear_displacement_m = {s['shear_displacement_m']:g} m exceeds "
                         f"{MAX_TRAVEL_FRACTION:g} of shear_test.box_length_m (<= {top:.4g} m)")
    if s["shear_gap_m"] > GAP_RADII * r + 1e-12:
        raise ValueError(f"shear_test.shear_gap_m = {s['shear_gap_m']:g} m lets grains leak between the halves "
                         f"(shear_test.shear_gap_m <= {GAP_RADII * r:.4g} m, 1.5 grain radii)")


def check_shear_args(cfg, normal_stress_Pa):
    if not (normal_stress_Pa > 0 and math.isfinite(normal_stress_Pa)):
        raise ValueError(f"normal_stress_Pa must be > 0, got {normal_stress_Pa!r}")
    check_shear_fidelity(cfg)


def make_shear_bed(cfg, progress=None):
    """The shear-box bed: the configured snow in a ``box_length_m`` x ``box_width_m`` box,
    ``box_height_m`` deep (seed ``shear_test.seed``)."""
    check_shear_fidelity(cfg)
    check_contacts(cfg)
    s = cfg["shear_test"]
    return _pack(cfg, (s["box_length_m"], s["box_width_m"]), s["box_height_m"], s["seed"], progress)


def shear_plane_height(bed, gap_m):
    """z_s [m]: the lower walls' top, so that the gap (``gap_m`` high) is centred on half the bed's
    surface height."""
    return 0.5 * bed.surface_height - 0.5 * gap_m


def lid_start_height(bed):
    """The lid's underside at the start [m]: ``LID_CLEARANCE_RADII`` mean grain radii above the
    highest grain top, so that no grain starts inside the lid (on a porous bed the highest grain
    stands up to 0.7 radii above the mean surface, and a stiff grain started inside the lid is
    kicked out at tens of m/s)."""
    return float((bed.positions[:, 2] + bed.radii).max()) + LID_CLEARANCE_RADII * float(np.mean(bed.radii))


def build_shear_simulation(cfg, bed, normal_stress_Pa):
    """The shear-box :class:`~tiresnow.dem.Simulation` and its body indices
    ``{"lower": (back, front), "upper": (back, front), "lid": k}`` and the floor plane index."""
    s = cfg["shear_test"]
    snow = snow_spec(cfg)
    lx, ly = bed.size
    size = max(lx, ly)
    zs = shear_plane_height(bed, s["shear_gap_m"])
    sim = dem.Simulation(domain=((-0.5 * size, -0.05, -0.05), (lx + 0.5 * size, ly + 0.05, 3 * bed.height + 0.2)),
                         **dict(simulation_options(cfg, snow), sleep=None))  # dem.sleep: tire and plate rigs only
    bed.add_to(sim, material=SNOW, walls=False)
    floor = sim.add_plane((0, 0, 0), (0, 0, 1), STEEL)
    sim.add_plane((0, 0, 0), (0, 1, 0), SYMMETRY)
    sim.add_plane((0, ly, 0), (0, -1, 0), SYMMETRY)

    rho = WALL_RADIUS_FACTOR * size
    h = 0.5 * size  # wall half-thickness: 2h = L > the travel (<= L/4)
    edge = 0.1 * snow.particle_radius_m
    t_shear = s["load_ramp_s"] + s["settle_s"]
    v = s["shear_speed_m_s"]
    drive = ([0.0, t_shear, t_shear + RAMP_S], [[0] * 6, [0] * 6, [v, 0, 0, 0, 0, 0]])

    def wall(x_face, side, upper):
        # side = +1: face towards +x (the back wall, body at x < x_face); -1: the front wall
        xc = x_face - side * h
        zc = zs + s["shear_gap_m"] + rho if upper else zs - rho
        return sim.add_body(dem.RigidBody(radius=rho, half_width=h, edge_radius=edge, position=(xc, 0.5 * ly, zc),
                                          axis=(1.0, 0.0, 0.0), material=SYMMETRY, mass=1.0,
                                          velocity=drive if upper else (0.0,) * 6))

    lower = (wall(0.0, +1, False), wall(lx, -1, False))
    upper = (wall(0.0, +1, True), wall(lx, -1, True))
    thick = s["lid_thickness_m"]
    load = normal_stress_Pa * lx * ly
    ramp = ([0.0, s["load_ramp_s"]], [[0] * 6, [0, 0, -load, 0, 0, 0]])
    lid = sim.add_body(dem.disk(size, thick, position=(0.5 * lx, 0.5 * ly, lid_start_height(bed) + 0.5 * thick),
                                material=STEEL, mass=s["lid_mass_kg"], free=(False, False, True, False, False, False),
                                velocity=drive, load=ramp, damping=s["damping_N_s_m"]))
    attach_sintering(sim, snow)
    return sim, {"lower": lower, "upper": upper, "lid": lid, "floor": floor, "shear_start_s": t_shear,
                 "shear_plane_m": zs, "load_N": load}


def run_shear_test(cfg, bed, normal_stress_Pa, out_dir, progress=True):
    """Run one shear-box test at nominal normal stress ``normal_stress_Pa`` [Pa]; write
    ``timeseries.csv``, ``summary.json``, ``recording.rrd`` into ``out_dir`` (atomically) and
    return the summary (SI)."""
    check_shear_args(cfg, normal_stress_Pa)
    s = cfg["shear_test"]
    lx, ly = bed.size
    if abs(lx - s["box_length_m"]) > 1e-9 or abs(ly - s["box_width_m"]) > 1e-9:
        raise ValueError(f"the bed {bed.size} m is not the configured shear box "
                         f"({s['box_length_m']:g} x {s['box_width_m']:g} m)")
    with runlock.hold_dir(out_dir) as out_dir:  # one writer per run directory, before any DEM work
        return _shear_run(cfg, bed, normal_stress_Pa, out_dir, progress)


def _shear_run(cfg, bed, normal_stress_Pa, out_dir, progress):
    """:func:`run_shear_test`'s run, in its locked run directory."""
    s = cfg["shear_test"]
    lx, ly = bed.size
    wall0 = time.perf_counter()
    sim, ids = build_shear_simulation(cfg, bed, normal_stress_Pa)
    zs, t0, lid = ids["shear_plane_m"], ids["shear_start_s"], ids["lid"]
    x0 = sim.body(ids["upper"][0]).position[0]
    state = {"z_lid0": sim.body(lid).position[2], "w_above": None}

    def travel(sm):
        return sm.body(ids["upper"][0]).position[0] - x0

    def shear_force(sm):
        return -sum(sm.body(k).contact_force[0] for k in (*ids["upper"], lid))

    def reaction(sm):
        return sum(sm.body(k).contact_force[0] for k in ids["lower"]) + sm.plane_load(ids["floor"])[0]

    def weight_above(sm):  # the grains above the shear plane, counted once when the shear starts
        if state["w_above"] is None or sm.time < t0:
            state["w_above"] = float(G * sm.masses[sm.positions[:, 2] > zs].sum())
            state["z_lid0"] = sm.body(lid).position[2]
        return state["w_above"]

    def normal_force(sm):
        return sm.body(lid).contact_force[2] + weight_above(sm)

    def area(sm):
        return ly * (lx - max(travel(sm), 0.0))

    quantities = {
        "shear_displacement_m": travel,
        "shear_force_N": shear_force,
        "shear_force_back_wall_N": lambda sm: -sm.body(ids["upper"][0]).contact_force[0],
        "shear_force_front_wall_N": lambda sm: -sm.body(ids["upper"][1]).contact_force[0],
        "shear_force_lid_N": lambda sm: -sm.body(lid).contact_force[0],
        "reaction_force_N": reaction,
        "normal_force_N": normal_force,
        "area_m2": area,
        "shear_stress_Pa": lambda sm: shear_force(sm) / area(sm),
        "normal_stress_Pa": lambda sm: normal_force(sm) / area(sm),
        "dilation_m": lambda sm: sm.body(lid).position[2] - state["z_lid0"],
    }
    duration = t0 + 0.5 * RAMP_S + s["shear_displacement_m"] / s["shear_speed_m_s"]  # travel exactly this
    probe, _ = attach_probe(sim, cfg, out_dir, quantities, duration_s=duration, body=lid, body_name="lid",
                            color=(160, 160, 170),
                            label=f"shear box sigma={normal_stress_Pa:g} Pa" if progress else None)
    sim.run(duration)
    cols = probe.columns()
    summary = {"normal_stress_nominal_Pa": float(normal_stress_Pa),
               **shear_curve_summary(cols, t0, s["shear_displacement_m"]),
               "box_length_m": float(lx), "box_width_m": float(ly), "box_height_m": float(s["box_height_m"]),
               "shear_plane_m": float(zs), "surface_m": float(bed.surface_height),
               "packing_fraction": float(bed.packing_fraction()), "bulk_density_kg_m3": float(bed.bulk_density()),
               **run_counters(sim, wall0, bed.seed)}
    finish_run(out_dir, probe, cols, summary, cfg=cfg, kind="shear_run")
    return summary


def shear_curve_summary(cols, shear_start_s, displacement_m):
    """Peak and residual of one shear curve (columns as written by :func:`run_shear_test`).

    peak: the largest τ over the shear phase, with σ and u there; residual: means of τ and σ over
    the last 20 % of the travel; ``force_balance``: mean |T − reaction| over the shear phase
    relative to the mean T (quasi-static shear: small)."""
    t = np.asarray(cols["time_s"])
    u = np.asarray(cols["shear_displacement_m"])
    tau = np.asarray(cols["shear_stress_Pa"])
    sig = np.asarray(cols["normal_stress_Pa"])
    sh = (t >= shear_start_s) & (u > 0)
    if sh.sum() < 5:
        raise RuntimeError("the shear phase has fewer than 5 samples: raise shear_test.shear_displacement_m "
                           "or lower dem.output_interval_s")
    k = int(np.argmax(np.where(sh, tau, -np.inf)))
    res = sh & (u >= 0.8 * displacement_m)
    force = np.asarray(cols["shear_force_N"])[sh]
    react = np.asarray(cols["reaction_force_N"])[sh]
    return {"peak_shear_stress_Pa": float(tau[k]), "peak_normal_stress_Pa": float(sig[k]),
            "peak_displacement_m": float(u[k]),
            "residual_shear_stress_Pa": float(tau[res].mean()), "residual_normal_stress_Pa": float(sig[res].mean()),
            "normal_stress_Pa": float(sig[sh].mean()),
            "peak_ratio": float(tau[k] / sig[k]), "residual_ratio": float(tau[res].mean() / sig[res].mean()),
            "force_balance": float(np.mean(np.abs(force - react)) / max(abs(force.mean()), 1e-12)),
            "dilation_m": float(np.asarray(cols["dilation_m"])[sh][-1]),
            "shear_start_s": float(shear_start_s)}
