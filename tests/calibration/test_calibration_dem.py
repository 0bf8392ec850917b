"""The calibration recovers a known DEM snow: the real plate rig on a tiny bed, one moving parameter.

The target is the DEM's own plate response at a known bond modulus, run on the calibration bed
itself (one bed, no bed-to-bed scatter: the DEM is deterministic there, so the search can meet
the target exactly); the search starts from a Latin hypercube over the bounds, the same driver,
evaluation and interval code as `snakemake calibrate_snow`. The small domain of
`benchmarks/calibration_recovery.py --domain small` and of `.ci/calibrate`
(`config/test/calibrate.yaml`: the rig tests' quarter bed, 933 grains) with four plates instead of six: about 20 s of CPU per evaluation."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("bayes_opt")

from tiresnow.calibration import local_fit, new_state, parameters_from_config, run_search, target_from_config  # noqa: E402
from tiresnow.calibration.evaluate import calibration_rig_config, run_evaluation  # noqa: E402
from tiresnow.calibration.search import best  # noqa: E402
from tiresnow.calibration.targets import PlateTarget  # noqa: E402
from tiresnow.config import DEFAULT_CONFIG_PATH
from tiresnow.checks import load_config  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]

KEY = "snow.bonds.young_modulus_Pa"
TRUE = 1.5e6
TINY = ROOT / "config" / "test" / "calibrate.yaml"   # the CI stage's quarter bed, its plates and plate settings
OVER = {"calibration": {
    "target": {"bekker": {"loads_N": [500, 1500]}},
    "parameters": [{"key": KEY, "low": 3.0e5, "high": 5.0e6, "scale": "log"}],
    "density_weight": 0.0,
    "search": {"evaluations": 6, "initial": 3, "batch": 1, "seed": 0, "polish": True},
}}


@pytest.fixture(scope="module")
def recovered(tmp_path_factory):
    from tiresnow.rigs import make_plate_bed

    tmp = tmp_path_factory.mktemp("calibration_dem")
    cfg = load_config(DEFAULT_CONFIG_PATH, TINY, overrides=OVER)
    cal = cfg["calibration"]
    rig = calibration_rig_config(cfg)
    params = parameters_from_config(cal)
    design = target_from_config(cal)   # its plates and loads; the sinkage comes from the DEM at TRUE
    bed = make_plate_bed(rig)
    truth = run_evaluation(rig, design, {KEY: TRUE}, tmp / "truth", 0.0, shared_bed=bed, log=lambda s: None)
    target = PlateTarget(design.radius_m, design.load_N, np.asarray(truth["sinkage_m"]),
                         truth["bulk_density_kg_m3"], design.depth_m, "dem")
    k = [0]

    def evaluate(values):
        k[0] += 1
        return run_evaluation(rig, target, values, tmp / f"eval{k[0]}", 0.0, shared_bed=bed, log=lambda s: None)

    s = cal["search"]
    state = new_state(params, evaluations=s["evaluations"], batch=s["batch"], initial=s["initial"], seed=s["seed"],
                      polish=s["polish"])
    return truth, target, run_search(state, evaluate, log=lambda line: None)


def test_the_target_is_a_real_plate_response(recovered):
    truth, target, _ = recovered
    assert all(truth["equilibrium"])
    # the DEM's sinkage rises with load and falls with plate size (plates 0.07 / 0.07 / 0.10 / 0.10 m)
    z = target.sinkage_m
    assert z[1] > z[0] and z[3] > z[2] and z[0] > z[2] and z[1] > z[3]


def test_a_dem_snow_is_recovered_on_a_tiny_bed(recovered):
    truth, target, state = recovered
    assert len(state["evaluations"]) == 6
    b = best(state)
    # the LHS start is not already the answer
    assert b["misfit"] < min(e["misfit"] for e in state["evaluations"][:3])
    # the plate response within 5 % at every point
    assert np.max(np.abs(np.asarray(b["sinkage_m"]) / target.sinkage_m - 1)) < 0.05
    # the bond modulus inside its stated interval, and the interval a real statement (under half
    # the searched log range)
    q = local_fit(state)["parameters"][KEY]
    lo, hi = q["interval"]
    assert lo < TRUE < hi, q
    assert math.log(hi / lo) < 0.5 * math.log(5.0e6 / 3.0e5), q
    # a stiffer bond network sinks less
    assert all(s < 0 for s in q["sensitivity"]), q
