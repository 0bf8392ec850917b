"""Aggregation, fits, export and summary on synthetic rig summaries with known laws."""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd
import pytest

from tiresnow.analysis import study
from tiresnow.config import config_hash, load_config

from conftest import POWER, SOIL, TIRE, plate_summaries, tire_summaries

CFG = load_config()


@pytest.fixture
def runs():
    return study.tire_table(tire_summaries(unsteady={(3000.0, 0.05, 0)}))


@pytest.fixture
def cells(runs):
    return study.steady_cells(runs)


@pytest.fixture
def calibration():
    return study.calibrate_bekker(study.plate_table(plate_summaries(noise=0.005)))


def test_plate_table_columns_and_beds():
    t = study.plate_table(plate_summaries())
    assert len(t) == 16 and (t["bed"] == "deep").sum() == 1
    assert {"plate_radius_m", "load_N", "sinkage_m", "relative_sinkage", "equilibrium"} <= set(t.columns)
    assert np.allclose(t["relative_sinkage"], t["sinkage_m"] / t["bed_depth_m"])


def test_bekker_calibration_recovers_the_snow(calibration):
    f = calibration["fit"]
    for k, rel in (("k_c", 0.15), ("k_phi", 0.05), ("n", 0.02)):
        lo, hi = f["ci"][k]
        assert lo <= f[k] <= hi
        assert f[k] == pytest.approx(getattr(SOIL, k), rel=rel), (k, f[k], f["ci"][k])
    assert calibration["n_used"] == 15 and calibration["n_runs"] == 15
    assert calibration["checks"]["rises_with_load"]["ok"] and calibration["checks"]["falls_with_radius"]["ok"]
    (c,) = calibration["deep_control"]
    assert c["relative_change"] == pytest.approx(-0.03, abs=0.02)
    json.dumps(calibration)


def test_runs_without_equilibrium_are_left_out_of_the_fit():
    s = plate_summaries()
    s[0]["equilibrium"] = False
    s[0]["sinkage_m"] = 1.0  # nonsense that would wreck the fit
    cal = study.calibrate_bekker(study.plate_table(s))
    assert cal["n_used"] == 14 and len(cal["excluded_no_equilibrium"]) == 1
    assert cal["fit"]["n"] == pytest.approx(SOIL.n, rel=0.05)


def test_floor_check_flags_deep_sinkage():
    s = plate_summaries(depth=0.05)  # bed so shallow that sinkage exceeds half of it
    cal = study.calibrate_bekker(study.plate_table(s))
    assert not cal["checks"]["below_half_depth"]


def test_steady_cells_exclude_unsteady_runs(runs, cells):
    assert len(runs) == 45 and runs["steady"].sum() == 44
    assert len(cells) == 15
    c = cells[(cells["load_N"] == 3000) & (cells["slip"] == 0.05)].iloc[0]
    assert c["n_runs"] == 2 and c["n_runs_total"] == 3
    assert (cells["sinkage_m_ci_lower"] <= cells["sinkage_m"]).all()
    assert (cells["sinkage_m"] <= cells["sinkage_m_ci_upper"]).all()
    used = runs[runs["steady"] & (runs["load_N"] == 3000) & (runs["slip"] == 0.05)]
    assert c["sinkage_m"] == pytest.approx(used["sinkage_m"].mean())
    assert c["sinkage_m_median"] == pytest.approx(used["sinkage_m"].median())


def test_compare_models(cells, calibration):
    soil = study.bekker_params(calibration)
    m = study.compare_models(cells, soil, radius=TIRE.unloaded_radius, width=TIRE.width)
    assert set(m["predictions"]["model"]) == set(study.COMPARED_MODELS)
    assert len(m["predictions"]) == 4 * len(cells)
    assert m["epsilon"] > 1.0 and "consistent" in m["epsilon_source"]
    # consistent epsilon: the theoretical model carries the classical load at the median sinkage
    assert set(m["summary_vs_theoretical"]["model"]) == {"empirical", "classical", "improved"}
    assert np.isfinite(m["errors_vs_dem"]["rel_error_vertical_force"]).all()
    fixed = study.compare_models(cells, soil, radius=TIRE.unloaded_radius, width=TIRE.width, epsilon=1.5,
                                 rebound_ratio=0.0)
    p = fixed["predictions"].set_index(["model", "load_N", "slip"])
    # lambda = 0: the improved model is the classical rigid wheel
    assert np.allclose(p.loc["improved"]["vertical_force_N"], p.loc["classical"]["vertical_force_N"], rtol=1e-6)
    assert fixed["epsilon"] == 1.5


def test_model_that_cannot_be_evaluated_is_skipped(cells):
    soil = type(SOIL)(SOIL.k_c, 5e9, 3.2)  # a stiff snow with n > 3: Bekker's closed form needs n < 3
    m = study.compare_models(cells, soil, radius=TIRE.unloaded_radius, width=TIRE.width)
    assert "empirical" in m["skipped"] and "n must be < 3" in m["skipped"]["empirical"]
    assert "empirical" not in set(m["predictions"]["model"])


def test_response_surfaces_recover_the_power_law(runs):
    s = study.fit_surfaces(runs)
    p = s["power_law"]
    for k in ("a", "b", "c"):
        lo, hi = p.ci[k]
        assert lo <= POWER[k] <= hi, (k, getattr(p, k), p.ci[k])
    assert s["quadratic"] is not None and s["quadratic_skipped"] is None
    assert s["n_obs"] == 44


def test_quadratic_skipped_with_two_levels():
    runs = study.tire_table(tire_summaries(loads=(3000, 5000), slips=(0.05, 0.15), repeats=2))
    s = study.fit_surfaces(runs)
    assert s["quadratic"] is None and "3 levels" in s["quadratic_skipped"]
    assert math.isfinite(s["power_law"].a)


def test_lookup_table_and_model_card(runs, cells, calibration):
    soil = study.bekker_params(calibration)
    surf = study.fit_surfaces(runs)
    table, trends = study.lookup_table(runs, surf, soil, radius=TIRE.unloaded_radius, width=TIRE.width,
                                       n_loads=5, n_slips=4)
    assert len(table) == 20
    assert table["load_N"].min() == 3000 and table["load_N"].max() == 5000
    assert table["slip"].min() == pytest.approx(0.05) and table["slip"].max() == pytest.approx(0.15)
    for q in ("sinkage_m", "vertical_force_N", "motion_resistance_N", "mu_eq", "rebound_ratio"):
        assert np.isfinite(table[q]).all()
        assert (table[f"{q}_ci_lower"] <= table[q] + 1e-12).all() and (table[q] <= table[f"{q}_ci_upper"] + 1e-12).all()
    assert trends["mu_eq"]["params"]["slip"] == pytest.approx(0.3, abs=0.1)  # synthetic mu = 0.2 + 0.3 s
    card = study.model_card(cfg=CFG, config_hash=config_hash(CFG), calibration=calibration, surfaces=surf,
                            trends=trends, cells=cells, tire={"size_code": TIRE.code}, version="test")
    text = json.dumps(card, allow_nan=False)
    back = json.loads(text)
    assert back["config_hash"] == config_hash(CFG)
    assert back["validity"]["load_N"] == [3000.0, 5000.0]
    assert {"k_c", "k_phi", "n", "ci"} <= set(back["bekker"])
    assert {"a", "b", "c", "ci"} <= set(back["sinkage_power_law"])
    assert len(back["mu_eq"]["per_slip"]) == 5 and len(back["rebound_ratio"]["cells"]) == 15


def test_summary_puts_the_paper_beside_ours(runs, cells, calibration):
    soil = study.bekker_params(calibration)
    m = study.compare_models(cells, soil, radius=TIRE.unloaded_radius, width=TIRE.width)
    text = study.summary_markdown(cfg=CFG, config_hash=config_hash(CFG), plates=study.plate_table(plate_summaries()),
                                  calibration=calibration, runs=runs, cells=cells, models=m,
                                  surfaces=study.fit_surfaces(runs))
    for paper in ("23.4 mm", "31.8 mm", "0.21–0.24", "a = 0.021, b = 0.55"):
        assert paper in text
    med = cells[(cells["load_N"] == 5000) & (cells["slip"] == 0.05)]["sinkage_m_median"].iloc[0]
    assert f"{med * 1e3:.1f} mm" in text
    assert "not steady (excluded): 3000 N / s = 0.05 / repeat 0" in text
    # every table row has the same number of cells (no stray '|')
    rows = [ln for ln in text.splitlines() if ln.startswith("| ") and "quantity" not in ln]
    assert rows and all(ln.replace("\\|", "").count("|") == 5 for ln in rows[:15])
