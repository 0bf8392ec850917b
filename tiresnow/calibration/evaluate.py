"""One evaluation of a candidate snow: its plate bed, the plate rig at every target plate size and
load, the response and its misfit.

The rig is the study's own (``plate_test.protocol``: a load staircase per plate size,
:func:`tiresnow.rigs.run_plate_staircase`, or a dead-load run per point, :func:`tiresnow.rigs.run_plate_test`;
every ``plate_test`` setting: damping, ramp, rest criteria) on a bed of the calibration's footprint
(``calibration.bed_length_m`` x ``bed_width_m``, ``calibration.plate_symmetry``) and the measured
snow's depth (``calibration.target.depth_m``); no unload step, no recording.

The bed: the bonds are glued onto a settled bed (tiresnow/dem/packing.py), so when every moving
parameter only changes the bonds or the sintered necks (``REBOND_KEYS``, with
``snow.removed_fraction`` = 0) one bed packed with the base snow is re-bonded for each candidate
(:func:`rebond`): the grains are where a fresh packing with the candidate would put them, the
bond pairs are the same, only the bond model differs. Otherwise each evaluation packs its own bed.

A candidate whose skeleton collapses under its own weight while it is packed — its bed stands more
than ``calibration.max_settlement_fraction`` of the target depth below it (mean surface,
:attr:`~tiresnow.dem.packing.Bed.surface_height`) — is not the measured snow of that depth: its
plates would sink towards a floor that is nearer than the measured one. It fails like a bed that does
not pack (:func:`check_settlement`).

A candidate whose snow cannot be tested (its bed does not pack: :class:`~tiresnow.dem.packing.PackingError`;
a run turns unphysical: :class:`~tiresnow.dem.HealthError`) is a failed evaluation, not a failed
calibration: its record carries ``failed`` and the reason, and the search counts it as a bad point
(:mod:`~tiresnow.calibration.search`). Any other error still stops the job.
"""

from __future__ import annotations

import copy
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from ..dem import HealthError
from ..dem.packing import PackingError
from .parameters import expand, parameters_from_config, rebond_only, with_values
from .search import misfit, residuals
from .targets import PlateTarget, target_from_config

__all__ = ["calibration_rig_config", "shares_bed", "rebond", "evaluate_plates", "candidate_plates", "evaluation",
           "failed_evaluation", "check_settlement", "CANDIDATE_FAILURES"]


def calibration_rig_config(cfg) -> dict:
    """The plate rig's config for the calibration runs, from a validated study config."""
    cal = cfg["calibration"]
    target = target_from_config(cal)
    out = {k: copy.deepcopy(cfg[k]) for k in ("snow", "steel", "rubber", "contact", "plate_test", "dem", "recording")}
    out["plate_test"].update(radii_m=target.radii, loads_N=target.loads, bed_length_m=cal["bed_length_m"],
                             bed_width_m=cal["bed_width_m"], bed_depth_m=target.depth_m,
                             symmetry=cal["plate_symmetry"], bed_repeats=1, tire_depth_series=False,
                             control_deep_bed=False, seed=cal["bed_seed"])
    out["plate_test"]["unload"] = dict(out["plate_test"]["unload"], enabled=False)
    out["recording"] = dict(out["recording"], enabled=False)
    return out


def shares_bed(cfg) -> bool:
    """Whether the evaluations re-bond one shared bed (see the module docs)."""
    return rebond_only(parameters_from_config(cfg["calibration"])) and cfg["snow"]["removed_fraction"] == 0


def rebond(bed, cfg):
    """``bed`` with the bond model of ``cfg``'s snow (same grains, same bond pairs)."""
    from tiresnow.rigs.snowspec import snow_spec

    model = snow_spec(cfg).bed_bond
    if (model is None) != (bed.bond_model is None) or (model is not None and model.gap_tolerance != bed.bond_model.gap_tolerance):
        raise ValueError("rebond: the candidate's bonds would glue other pairs (bonds switched on/off or "
                         "gap_tolerance changed); pack its own bed")
    return replace(bed, bond_model=model)


def evaluate_plates(rig_cfg, target: PlateTarget, bed, out_dir, log=print) -> dict:
    """Run the plate rig at every target point on ``bed`` by ``plate_test.protocol``: one load
    staircase per target radius through its loads (files in ``out_dir/radius<r>m_staircase/``), or
    one dead-load run per point (``out_dir/radius<r>m_load<F>N/``). Returns the response (lists in
    target order; a staircase's end state, its overlaps, on its top load's point, NaN on the others)."""
    from tiresnow.rigs import run_plate_staircase, run_plate_test
    from tiresnow.rigs.staircase import staircase_rows

    out_dir = Path(out_dir)
    points = list(zip((float(r) for r in target.radius_m), (float(f) for f in target.load_N)))
    runs, wall = {}, 0.0
    if rig_cfg["plate_test"]["protocol"] == "staircase":
        for r in dict.fromkeys(r for r, _ in points):
            loads = sorted({f for q, f in points if q == r})  # a point measured twice is one step
            s = run_plate_staircase(rig_cfg, bed, r, loads, out_dir / f"radius{r:g}m_staircase", progress=False)
            wall += s["wall_time_s"]
            for row in staircase_rows(s):
                runs[(r, row["load_N"])] = row
            log(f"  plate r = {r:g} m, staircase {'/'.join(f'{f:g}' for f in s['loads_N'])} N: sinkage "
                f"{'/'.join(f'{1e3 * z:.2f}' for z in s['sinkage_m'])} mm, {s['steps_at_rest']} of "
                f"{len(s['loads_N'])} steps at rest, {s['wall_time_s']:.0f} s")
    else:
        for r, f in points:
            s = run_plate_test(rig_cfg, bed, r, f, out_dir / f"radius{r:g}m_load{f:g}N", progress=False)
            runs[(r, f)], wall = s, wall + s["wall_time_s"]
            log(f"  plate r = {r:g} m, F = {f:g} N: sinkage {1e3 * s['sinkage_m']:.2f} mm, at rest {s['equilibrium']}, "
                f"{s['wall_time_s']:.0f} s")
    order = [runs[p] for p in points]
    p90 = [s.get("overlap_ratio_p90") for s in order]
    return {"sinkage_m": [s["sinkage_m"] for s in order], "equilibrium": [bool(s["equilibrium"]) for s in order],
            "bonds_broken": [s["bonds_broken"] for s in order], "bonds_sintered": [s["bonds_sintered"] for s in order],
            "overlap_ratio_p90": p90,
            "wall_time_s": float(wall)}


def evaluation(values, response, target, bulk_density_kg_m3, density_weight) -> dict:
    """The record the search stores for one evaluation."""
    res = residuals(response["sinkage_m"], target, bulk_density_kg_m3, density_weight)
    return {"values": dict(values), "misfit": misfit(response["sinkage_m"], target, bulk_density_kg_m3, density_weight),
            "residuals": res.tolist(), "bulk_density_kg_m3": bulk_density_kg_m3,
            "max_rel_error": float(np.max(np.abs(np.asarray(response["sinkage_m"]) / target.sinkage_m - 1.0))),
            **response}


def failed_evaluation(values, err) -> dict:
    """The record of a candidate that could not be tested: no response, no misfit, the reason (its
    first line)."""
    reason = str(err).strip().splitlines()[0] if str(err).strip() else type(err).__name__
    return {"values": dict(values), "failed": True, "failure": f"{type(err).__name__}: {reason}",
            "misfit": None, "residuals": None}


CANDIDATE_FAILURES = (HealthError, PackingError)


def candidate_config(rig_cfg, values, params=()) -> dict:
    """``rig_cfg`` with the candidate's ``values`` set, and each parameter's tied keys with them."""
    return with_values(rig_cfg, expand(params, values))


def check_settlement(bed, depth_m, max_fraction) -> None:
    """Raise :class:`PackingError` when ``bed`` stands more than ``max_fraction`` x ``depth_m`` below
    ``depth_m`` (its skeleton collapsed under its own weight while it was packed)."""
    h = float(bed.surface_height)
    if h < (1.0 - max_fraction) * depth_m:
        raise PackingError(f"the packed skeleton stands {h:.3f} m high, {100 * (1 - h / depth_m):.0f} % below the "
                           f"target depth {depth_m:g} m (calibration.max_settlement_fraction = {max_fraction:g}): "
                           f"it collapsed under its own weight")


def candidate_plates(rig_cfg, design, values, out_dir, shared_bed=None, log=print, params=(),
                     max_settlement_fraction=None):
    """The candidate's bed (re-bonded ``shared_bed``, or packed) and its plate runs at ``design``'s
    plates and loads: ``(response, bed)``. ``params`` (``calibration.parameters``) ties keys;
    ``max_settlement_fraction`` (None: no check) refuses a bed that settled below ``design.depth_m``
    (:func:`check_settlement`). A snow that cannot be tested raises one of ``CANDIDATE_FAILURES``."""
    from tiresnow import rigs

    cfg = candidate_config(rig_cfg, values, params)
    bed = rebond(shared_bed, cfg) if shared_bed is not None else rigs.make_plate_bed(cfg)
    if max_settlement_fraction is not None:
        check_settlement(bed, design.depth_m, max_settlement_fraction)
    return evaluate_plates(cfg, design, bed, out_dir, log=log), bed


def run_evaluation(rig_cfg, target, values, out_dir, density_weight, shared_bed=None, log=print, params=(),
                   max_settlement_fraction=None) -> dict:
    """One evaluation end to end: :func:`candidate_plates` against ``target``, its record
    (:func:`evaluation`, or :func:`failed_evaluation` for a snow that cannot be tested)."""
    t0 = time.perf_counter()
    try:
        response, bed = candidate_plates(rig_cfg, target, values, out_dir, shared_bed, log, params,
                                         max_settlement_fraction)
    except CANDIDATE_FAILURES as err:
        rec = failed_evaluation(values, err)
        log(f"  candidate failed: {rec['failure']}")
    else:
        rec = evaluation(values, response, target, float(bed.bulk_density()), density_weight)
        rec["n_particles"] = int(bed.n_particles)
    rec["wall_time_s"] = float(time.perf_counter() - t0)
    return rec
