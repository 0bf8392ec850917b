"""The calibration driver on a cheap analytic snow standing in for the plate rig: the same
targets, misfit, optimiser, ask/tell rounds and interval code as the workflow, in seconds.

The stand-in maps the two default moving parameters onto a Bekker law (a stiffer bond: larger
k_c, k_phi; a higher sintering threshold: larger n), with 2 % multiplicative noise per point like a
DEM plate's grain-scale scatter. Targets come from it at known parameters; the search starts from
a Latin hypercube over the bounds and must bring the response within 5 % and the parameters
inside their stated intervals."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import yaml

pytest.importorskip("bayes_opt")

from tiresnow.calibration import (  # noqa: E402
    Parameter, ask, bekker_sinkage, best, local_fit, misfit, new_state, progress_line, round_sizes, run_search, tell,
)
from tiresnow.calibration.evaluate import evaluation  # noqa: E402
from tiresnow.calibration.targets import PlateTarget  # noqa: E402


TRUE = {"snow.bonds.young_modulus_Pa": 1.2e6, "snow.pressure_sintering.pressure_Pa": 7.5e5}
PARAMS = [Parameter("snow.bonds.young_modulus_Pa", 3e5, 5e6), Parameter("snow.pressure_sintering.pressure_Pa", 2.5e5, 3e6)]
RADII = np.repeat([0.10, 0.15], 3)
LOADS = np.tile([1000.0, 3000.0, 5000.0], 2)


def analytic_snow(values, rng=None, noise=0.02):
    e = values["snow.bonds.young_modulus_Pa"] / 1.2e6
    ps = values["snow.pressure_sintering.pressure_Pa"] / 7.5e5
    z = bekker_sinkage(4.3e5 * e**0.3, 6.2e6 * e**0.7, 1.18 + 0.25 * math.log(ps), RADII, LOADS)
    if rng is not None:
        z = z * np.exp(noise * rng.standard_normal(z.shape))
    return z


def target(noise_seed=None):
    rng = None if noise_seed is None else np.random.default_rng(noise_seed)
    return PlateTarget(RADII, LOADS, analytic_snow(TRUE, rng), 330.0, 0.2, "points")


def evaluator(tgt, seed=1):
    rng = np.random.default_rng(seed)

    def evaluate(values):
        z = analytic_snow(values, rng)
        return evaluation(values, {"sinkage_m": z.tolist(), "equilibrium": [True] * len(z)}, tgt, 330.0, 0.0)

    return evaluate


def test_misfit_is_the_rms_log_error():
    tgt = target()
    z = tgt.sinkage_m * np.array([1.05, 1, 1, 1, 1, 0.95])
    assert misfit(z, tgt) == pytest.approx(math.sqrt((math.log(1.05) ** 2 + math.log(0.95) ** 2) / 6))
    assert misfit(tgt.sinkage_m, tgt) == 0.0
    # the density term counts as one more point when weighted, not at all when not
    assert misfit(tgt.sinkage_m, tgt, 363.0, 1.0) == pytest.approx(math.log(1.1) / math.sqrt(7))
    assert misfit(tgt.sinkage_m, tgt, 363.0, 0.0) == 0.0


@pytest.fixture(scope="module")
def recovered():
    tgt = target(noise_seed=7)
    state = new_state(PARAMS, evaluations=15, batch=2, initial=6, seed=3)
    lines, rounds = [], []
    ev = evaluator(tgt)

    def evaluate(values):
        rounds.append(len(lines))  # evaluations logged before this one: its round's start
        return ev(values)

    state = run_search(state, evaluate, log=lines.append)
    return tgt, state, lines, rounds


def test_synthetic_snow_is_recovered(recovered):
    tgt, state, lines, rounds = recovered
    assert len(state["evaluations"]) == 15 and len(lines) == 15
    # the rounds the workflow's jobs are laid out in: 7 batches of 2, then the polish step
    assert round_sizes(15, 2, True) == [2] * 7 + [1]
    assert [rounds.count(k) for k in sorted(set(rounds))] == round_sizes(15, 2, True)
    assert lines[-1].startswith("evaluation 15 of 15: misfit") and "best so far" in lines[-1]
    b = best(state)
    # the LHS start is not already the answer: the GP rounds improved on it
    assert b["k"] > 6 and b["misfit"] < min(e["misfit"] for e in state["evaluations"][:6])
    # the snow's plate response recovered within 5 % at every point (noise-free, best against true)
    z = analytic_snow(b["values"])
    assert np.max(np.abs(z / analytic_snow(TRUE) - 1)) < 0.05
    fit = local_fit(state)
    for p in PARAMS:
        q = fit["parameters"][p.key]
        lo, hi = q["interval"]
        assert lo < TRUE[p.key] < hi, (p.key, q)
        # a stated uncertainty that means something: under half the searched log range
        assert math.log(hi / lo) < 0.5 * math.log(p.high / p.low), (p.key, q)
    # the elasticities have the stand-in's signs: a stiffer bond sinks less at every point
    assert all(s < 0 for s in fit["parameters"]["snow.bonds.young_modulus_Pa"]["sensitivity"])


def test_a_search_resumes_from_its_saved_state():
    tgt = target(noise_seed=7)
    ev = evaluator(tgt)
    state = new_state(PARAMS, evaluations=10, batch=3, initial=5, seed=5)
    for _ in range(3):
        state = tell(state, [ev(v) for v in ask(state)])
    saved = json.loads(json.dumps(state))  # the state file's round trip
    assert ask(saved) == ask(state)        # the next round is what an uninterrupted search asks
    assert len(ask(saved, 5)) == 1  # never past the budget
    e = saved["evaluations"][-1]
    assert progress_line(saved, e).startswith("evaluation 9 of 10: misfit")


def test_too_few_evaluations_for_an_interval_is_refused():
    tgt = target()
    state = new_state(PARAMS, evaluations=3, batch=3, initial=3, seed=0)
    state = tell(state, [evaluator(tgt)(v) for v in ask(state)])
    with pytest.raises(ValueError, match="at least 4 evaluations"):
        local_fit(state)


def test_the_preset_is_a_valid_overlay_with_the_best_snow(recovered, tmp_path):
    from tiresnow.calibration.report import fit_summary, preset_text, report_text
    from tiresnow.config import DEFAULT_CONFIG_PATH
    from tiresnow.checks import load_config

    tgt, state, _, _ = recovered
    base = load_config()
    summary = fit_summary(state, tgt)
    preset = tmp_path / "calibrated_x.yaml"
    preset.write_text(preset_text(base, summary, "calibrated_x", base["calibration"]))
    cfg = load_config(DEFAULT_CONFIG_PATH, preset)
    assert cfg["run"] == "calibrated_x"
    written = yaml.safe_load(preset.read_text())["snow"]
    assert set(written) == {"bonds", "pressure_sintering"}  # the two moving keys; nothing that equals a default
    assert {k for k, v in cfg["snow"].items() if v != base["snow"][k]} <= set(written)
    for key, value in best(state)["values"].items():
        section, *rest = key.split(".")
        node = cfg[section]
        for part in rest[:-1]:
            node = node[part]
        assert node[rest[-1]] == pytest.approx(value)
    text = report_text(summary)
    assert f"Evaluations used: 15 of 15; best: evaluation {best(state)['k']}" in text
    assert text.count("\n| 0.1 |") == 3 and text.count("\n| 0.15 |") == 3  # a row per target point


# ---------------------------------------------------------------- candidates that cannot be tested

SOFT_FAILS = 5e5  # the stand-in snow "does not pack" below this bond modulus (the truth is at 1.2e6)


def failing_evaluator(tgt, seed=1):
    from tiresnow.calibration.evaluate import failed_evaluation
    from tiresnow.dem.packing import PackingError

    ev = evaluator(tgt, seed)

    def evaluate(values):
        if values["snow.bonds.young_modulus_Pa"] < SOFT_FAILS:
            return failed_evaluation(values, PackingError("pack_bed: the bed did not come to rest\n(detail)"))
        return ev(values)

    return evaluate


def test_a_failed_candidate_is_told_as_the_worst_point_and_never_the_best():
    from tiresnow.calibration.search import FAILED_MISFIT, told_misfits

    tgt = target(noise_seed=7)
    state = new_state(PARAMS, evaluations=15, batch=2, initial=6, seed=3)
    lines = []
    state = run_search(state, failing_evaluator(tgt), log=lines.append)
    ev = state["evaluations"]
    failed = [e for e in ev if e.get("failed")]
    assert failed, "the Latin hypercube over [3e5, 5e6] must reach the failing region below 5e5"
    assert all(e["failure"] == "PackingError: pack_bed: the bed did not come to rest" for e in failed)
    ok = [e["misfit"] for e in ev if not e.get("failed")]
    told = told_misfits(ev)
    assert [t for t, e in zip(told, ev) if e.get("failed")] == [max(FAILED_MISFIT, max(ok))] * len(failed)
    assert [t for t, e in zip(told, ev) if not e.get("failed")] == ok
    b = best(state)
    assert not b.get("failed") and b["misfit"] == min(ok)
    # the failures cost evaluations, not the answer: the response still within 5 % of the truth's
    assert np.max(np.abs(analytic_snow(b["values"]) / analytic_snow(TRUE) - 1)) < 0.05
    k = failed[0]["k"]
    assert lines[k - 1].startswith(f"evaluation {k} of 15: failed, PackingError: pack_bed: the bed did not come")
    # the interval uses only the tested snows (a failed one has no residuals to fit)
    fit = local_fit(state)
    assert fit["best_k"] == b["k"]
    assert fit == local_fit(dict(state, evaluations=[e for e in ev if not e.get("failed")]))


def test_failed_records_are_checked_and_all_failed_is_one_line():
    tgt = target()
    state = new_state(PARAMS, evaluations=4, batch=2, initial=2, seed=0)
    v = {p.key: p.low for p in PARAMS}
    with pytest.raises(ValueError, match="gives no reason"):
        tell(state, [{"values": v, "failed": True, "misfit": None}])
    with pytest.raises(ValueError, match="non-finite misfit None"):
        tell(state, [{"values": v, "misfit": None}])
    state = tell(state, [failing_evaluator(tgt)(v)])
    assert progress_line(state, state["evaluations"][0]).endswith("no evaluation has succeeded yet")
    with pytest.raises(ValueError, match=r"^all 1 evaluations failed \(the first: PackingError: .*\); narrow"):
        best(state)
    with pytest.raises(ValueError, match=r"at least 4 evaluations, got 0 \(1 more failed\)"):
        local_fit(state)


def test_a_bed_that_does_not_pack_is_a_failed_evaluation_not_a_failed_job(monkeypatch, tmp_path):
    """The real packing failure (a bed stopped before it came to rest) through run_evaluation."""
    import tiresnow.rigs
    from tiresnow.calibration.evaluate import calibration_rig_config, run_evaluation
    from tiresnow.checks import load_config
    from tiresnow.dem import Material
    from tiresnow.dem.packing import pack_bed

    snow = Material(young_modulus=1e7, restitution=0.3, friction=0.5, rolling_friction=0.1)

    def unpackable(cfg):
        return pack_bed((0.08, 0.08), 0.04, 0.004, snow, seed=7, n_chunks=2, max_settle_time=0.02)

    monkeypatch.setattr(tiresnow.rigs, "make_plate_bed", unpackable)
    v = {p.key: p.low for p in PARAMS}
    rec = run_evaluation(calibration_rig_config(load_config()), target(), v, tmp_path, 0.0, log=lambda *_: None)
    assert rec["failed"] and rec["misfit"] is None and rec["values"] == v
    assert rec["failure"].startswith("PackingError: pack_bed: the bed did not come to rest within max_settle_time=0.02 s")
    assert rec["wall_time_s"] > 0


def test_a_skeleton_that_collapsed_while_packed_is_a_failed_evaluation(monkeypatch, tmp_path):
    """A bed standing lower than (1 - max_settlement_fraction) x the target depth is refused before
    any plate runs; one at the depth goes on to the plates."""
    from types import SimpleNamespace

    import tiresnow.calibration.evaluate as evaluate
    import tiresnow.rigs
    from tiresnow.checks import load_config

    tgt = target()
    plates = []
    monkeypatch.setattr(evaluate, "evaluate_plates", lambda cfg, t, bed, out, log: plates.append(bed) or {
        "sinkage_m": list(t.sinkage_m), "equilibrium": [True] * len(t), "bonds_broken": [0] * len(t),
        "bonds_sintered": [0] * len(t), "overlap_ratio_p90": [0.0] * len(t), "wall_time_s": 0.0})
    rig = evaluate.calibration_rig_config(load_config())
    v = {p.key: p.low for p in PARAMS}
    for height, fails in ((0.79 * tgt.depth_m, True), (0.91 * tgt.depth_m, False)):
        bed = SimpleNamespace(surface_height=height, bulk_density=lambda: 250.0, n_particles=100)
        monkeypatch.setattr(tiresnow.rigs, "make_plate_bed", lambda cfg: bed)
        rec = evaluate.run_evaluation(rig, tgt, v, tmp_path, 0.0, log=lambda *_: None, max_settlement_fraction=0.1)
        assert bool(rec.get("failed")) is fails
        if fails:
            assert rec["failure"].startswith(f"PackingError: the packed skeleton stands {height:.3f} m high, 21 % below")
            assert not plates  # refused before any plate ran
        else:
            assert rec["misfit"] == pytest.approx(0.0) and plates == [bed]
    # without the check (None) the collapsed bed would have gone to the plates
    bed = SimpleNamespace(surface_height=0.5 * tgt.depth_m, bulk_density=lambda: 250.0, n_particles=100)
    monkeypatch.setattr(tiresnow.rigs, "make_plate_bed", lambda cfg: bed)
    assert not evaluate.run_evaluation(rig, tgt, v, tmp_path, 0.0, log=lambda *_: None).get("failed")
