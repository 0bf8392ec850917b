"""Does the calibration recover a known snow? Targets from the DEM at known parameters, the search
started from a Latin hypercube over the bounds, the same driver as `snakemake calibrate_snow`.

The "measured" snow is the DEM snow at TRUE parameters, its plates run on a bed of another seed
than the calibration bed (so the target carries the bed-to-bed scatter a real measurement would);
the search then runs on the calibration bed (tiresnow.calibration.run_search with
tiresnow.calibration.evaluate.run_evaluation: ask a batch, evaluate, tell, the polish step). It
prints one line per evaluation, then: the best evaluation's response against the target and
against the truth's response on the calibration bed (one more evaluation, the reference), each
parameter's best value, interval and whether it holds the truth, and the wall time.

    python benchmarks/calibration_recovery.py                 # the default calibration domains
    python benchmarks/calibration_recovery.py --domain small  # the rig tests' quarter bed (0.36 m, 4-6 plates of
                                                              # r 0.07 / 0.1 m): minutes instead of hours
    [--evaluations N] [--batch Q] [--jobs J] [--true KEY=VALUE ...] [--target-seed S] [--configfile F]
    python benchmarks/calibration_recovery.py --floor          # no search: the truth on the target bed
                                                              # and on the calibration bed, point by point

``--floor`` measures what bounds any calibration on the chosen domain before the search is paid
for: the truth's own misfit to the target when it runs on the calibration bed (bed-to-bed
scatter). A search cannot recover the target better than this floor, except by fitting the
calibration bed's own scatter with wrong parameters.

One numba thread per process (NUMBA_NUM_THREADS=1 recommended); ``--jobs 2`` runs each round's
evaluations in two processes, as ``snakemake --cores 2 calibrate_snow`` does (the records, and so
the search, are the same as one after another: each evaluation is deterministic).
"""

from __future__ import annotations

import argparse
import concurrent.futures
import contextlib
import functools
import math
import multiprocessing
import sys
import tempfile
import time
from pathlib import Path

import numba
import numpy as np
import yaml

from tiresnow.calibration import new_state, parameters_from_config, run_search, target_from_config
from tiresnow.calibration.evaluate import (calibration_rig_config, candidate_plates, evaluation, run_evaluation,
                                          shares_bed)
from tiresnow.calibration.interval import local_fit
from tiresnow.calibration.search import best
from tiresnow.calibration.targets import PlateTarget
from tiresnow.config import ConfigError, DEFAULT_CONFIG_PATH, merge
from tiresnow.checks import check_fidelity, load_config

SMALL = Path(__file__).resolve().parents[1] / "config" / "test" / "calibrate.yaml"
"""The small domain is the CI stage's: its quarter bed, plates and plate settings (not its search)."""
TRUE = {"snow.bonds.young_modulus_Pa": 2.0e6, "snow.pressure_sintering.pressure_Pa": 1.0e6}


def small_domain() -> dict:
    """config/test/calibrate.yaml less its run name, preset name and search."""
    over = yaml.safe_load(SMALL.read_text())
    over.pop("run", None)
    for key in ("name", "search"):
        over["calibration"].pop(key, None)
    return over


def parse_true(text):
    key, _, value = text.partition("=")
    return key, float(value)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--domain", choices=["default", "small"], default="default")
    ap.add_argument("--configfile", action="append", default=[])
    ap.add_argument("--evaluations", type=int)
    ap.add_argument("--batch", type=int)
    ap.add_argument("--true", type=parse_true, action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--target-seed", type=int, default=1, help="seed of the bed the target plates run on")
    ap.add_argument("--jobs", type=int, default=1,
                    help="worker processes: a round's evaluations (and the target beside the reference) in parallel")
    ap.add_argument("--floor", action="store_true",
                    help="no search: the truth on the target bed and on the calibration bed, point by point")
    args = ap.parse_args(argv)
    if args.jobs < 1:
        ap.error(f"--jobs must be at least 1, got {args.jobs}")
    over = small_domain() if args.domain == "small" else {}
    search = {k: v for k, v in (("evaluations", args.evaluations), ("batch", args.batch)) if v is not None}
    if search:
        over = merge(over, {"calibration": {"search": search}})
    try:
        cfg = load_config(DEFAULT_CONFIG_PATH, *args.configfile, overrides=over)
        check_fidelity(cfg)
    except ConfigError as err:
        sys.exit(f"calibration_recovery: {err}")
    true = dict(TRUE, **dict(args.true))
    cal = cfg["calibration"]
    params = parameters_from_config(cal)
    if set(true) != {p.key for p in params}:
        sys.exit(f"calibration_recovery: --true must set exactly the moving parameters {[p.key for p in params]}")
    for p in params:
        if not p.low <= true[p.key] <= p.high:
            sys.exit(f"calibration_recovery: the true {p.key} = {true[p.key]:g} is outside [{p.low:g}, {p.high:g}]")
    numba.set_num_threads(1)
    from tiresnow.rigs import make_plate_bed

    t0 = time.perf_counter()
    rig = calibration_rig_config(cfg)
    design = target_from_config(cal)  # only its plates and loads: the sinkage comes from the DEM at TRUE
    dw = cal["density_weight"]
    checks = {"params": cal["parameters"], "max_settlement_fraction": cal["max_settlement_fraction"]}  # as the workflow
    shared = shares_bed(cfg)
    trig = merge(rig, {"plate_test": {"seed": rig["plate_test"]["seed"] + args.target_seed}})
    with tempfile.TemporaryDirectory() as tmp, pool_map(args.jobs) as (submit, mapper):
        # the target (the truth on its own bed) and the truth on the calibration bed run side by side
        target_job = submit(truth_response, trig, true, params, design, shared, tmp)
        bed = make_plate_bed(rig) if shared else None
        ref_job = submit(truth_response, rig, true, params, design, shared, tmp, bed)
        tresp, tdensity, tgrains = target_job.result()
        target = PlateTarget(design.radius_m, design.load_N, np.asarray(tresp["sinkage_m"]), tdensity,
                             design.depth_m, "dem")
        print(f"target: DEM at {true} on the bed of seed {trig['plate_test']['seed']} ({tgrains} grains): "
              + ", ".join(f"r {r:g} F {f:g}: {1e3 * z:.2f} mm" for r, f, z in zip(target.radius_m, target.load_N, target.sinkage_m))
              + f"; all at rest {all(tresp['equilibrium'])}", flush=True)
        rresp, rdensity, rgrains = ref_job.result()
        ref = dict(evaluation(true, rresp, target, rdensity, dw), n_particles=rgrains)
        if args.floor:
            print_floor(target, ref, rig["plate_test"]["seed"], time.perf_counter() - t0)
            return
        evaluate = functools.partial(evaluate_candidate, rig, target, tmp, dw, bed, checks)
        s = cal["search"]
        state = new_state(params, evaluations=s["evaluations"], batch=s["batch"], initial=s["initial"], seed=s["seed"],
                          polish=s["polish"])
        state = run_search(state, evaluate, log=lambda line: print(line, flush=True), mapper=mapper)
    b = best(state)
    zb, zt, zr = np.asarray(b["sinkage_m"]), target.sinkage_m, np.asarray(ref["sinkage_m"])
    print(f"best: evaluation {b['k']} of {len(state['evaluations'])}, misfit {b['misfit']:.4f}")
    print(f"response, best against the target (bed seed {trig['plate_test']['seed']}): largest error {100 * np.max(np.abs(zb / zt - 1)):.1f} %, "
          f"rms {100 * math.sqrt(np.mean((zb / zt - 1) ** 2)):.1f} %")
    print(f"response, best against the truth on the calibration bed: largest error "
          f"{100 * np.max(np.abs(zb / zr - 1)):.1f} %, rms {100 * math.sqrt(np.mean((zb / zr - 1) ** 2)):.1f} % "
          f"(the truth's own misfit to the target {ref['misfit']:.4f}: the bed-to-bed floor)")
    try:
        fit = local_fit(state, cfg["analysis"]["confidence"])
        for p in params:
            q = fit["parameters"][p.key]
            lo, hi = q["interval"]
            print(f"{p.key}: true {true[p.key]:.4g}, best {q['best']:.4g}, {100 * fit['confidence']:.0f} % interval "
                  f"{lo:.4g}-{hi:.4g} (holds the truth: {lo <= true[p.key] <= hi}), sensitivity {q['sensitivity_rms']:.3f}")
    except ValueError as err:
        print(f"no interval: {err}")
    print(f"evaluations {len(state['evaluations'])} + the reference, {state['evaluations'][0].get('n_particles')} grains; "
          f"wall time {time.perf_counter() - t0:.0f} s")
    print(yaml.safe_dump({"history": [{"k": e["k"], "misfit": round(e["misfit"], 4),
                                       **{kk.rsplit('.', 1)[-1]: float(f"{v:.4g}") for kk, v in e["values"].items()}}
                                      for e in state["evaluations"]]}, sort_keys=False, width=200))


def truth_response(rig, true, params, design, shared, tmp, bed=None):
    """The plate response at the true parameters on ``rig``'s bed (``bed``, or the one it packs;
    re-bonded when the parameters only touch bonds): (response, bulk density, grains)."""
    from tiresnow.rigs import make_plate_bed

    if shared and bed is None:
        bed = make_plate_bed(rig)
    response, bed = candidate_plates(rig, design, true, tempfile.mkdtemp(dir=tmp), bed if shared else None,
                                     log=lambda s: None, params=params)
    return response, float(bed.bulk_density()), int(bed.n_particles)


def evaluate_candidate(rig, target, tmp, density_weight, bed, checks, values):
    """One search evaluation, as the workflow's job runs it."""
    return run_evaluation(rig, target, values, tempfile.mkdtemp(dir=tmp), density_weight, shared_bed=bed,
                          log=lambda s: None, **checks)


@contextlib.contextmanager
def pool_map(jobs):
    """(submit, map) over ``jobs`` worker processes (spawned: each loads the compiled kernels from
    numba's cache), or in this process when ``jobs`` is 1."""
    if jobs == 1:
        def submit(fn, *a):
            done = concurrent.futures.Future()
            done.set_result(fn(*a))
            return done

        yield submit, map
        return
    with concurrent.futures.ProcessPoolExecutor(jobs, mp_context=multiprocessing.get_context("spawn"),
                                                initializer=numba.set_num_threads, initargs=(1,)) as pool:
        yield pool.submit, pool.map


def print_floor(target, ref, seed, wall_s):
    """The truth on the calibration bed against the target (the truth on another bed)."""
    zr = np.asarray(ref["sinkage_m"])
    for r, f, zt, z in zip(target.radius_m, target.load_N, target.sinkage_m, zr):
        print(f"r {r:g} m, F {f:g} N: target {1e3 * zt:.2f} mm, truth on the calibration bed (seed {seed}) "
              f"{1e3 * z:.2f} mm, {100 * (z / zt - 1):+.1f} %")
    print(f"bed-to-bed floor: largest {100 * np.max(np.abs(zr / target.sinkage_m - 1)):.1f} %, "
          f"rms {100 * math.sqrt(np.mean((zr / target.sinkage_m - 1) ** 2)):.1f} %, the truth's misfit "
          f"{ref['misfit']:.4f}; at rest {all(ref['equilibrium'])}; {ref.get('n_particles')} grains; wall {wall_s:.0f} s")


if __name__ == "__main__":
    main()
