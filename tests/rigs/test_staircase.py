"""The plate's load staircase (tiresnow.rigs.staircase): a one-step staircase is the dead-load run to
the bit (the same ramp, rest criterion and unload step); the steps' sinkage rises with the load; each
step below the top has its unload-reload cycle, at the configured loads, before the next step; a
step that cannot come to rest ends the staircase, reported as not at rest, the steps above it not run;
its rows have the dead-load runs' shape."""

import math
from pathlib import Path

import pandas as pd
import pytest

from tiresnow.analysis.tables import plate_table
from tiresnow.artifacts import read_summary

from tiresnow.checks import load_config
from tiresnow.rigs import make_plate_bed, run_plate_test
from tiresnow.rigs.staircase import run_plate_staircase, staircase_rows

SMOKE = Path(__file__).resolve().parents[2] / "config" / "test" / "smoke.yaml"


@pytest.fixture(scope="module")
def setup():
    cfg = load_config(SMOKE, overrides={"recording": {"enabled": False}})
    return cfg, make_plate_bed(cfg)


def test_a_one_step_staircase_is_the_dead_load_run(setup, tmp_path):
    cfg, bed = setup
    dead = run_plate_test(cfg, bed, 0.1, 2000.0, tmp_path / "dead", progress=False)
    stair = run_plate_staircase(cfg, bed, 0.1, [2000.0], tmp_path / "stair", progress=False)
    assert stair["loads_N"] == [2000.0] and stair["steps_at_rest"] == 1 and stair["equilibrium"] is dead["equilibrium"]
    assert stair["sinkage_m"] == [dead["sinkage_m"]] and stair["contact_force_N"] == [dead["contact_force_N"]]
    assert stair["unloading_modulus_Pa_m"] == [dead["unloading_modulus_Pa_m"]]
    assert stair["unload_sinkage_m"] == [dead["unload_sinkage_m"]] and math.isnan(stair["reload_sinkage_m"][0])
    assert (tmp_path / "stair" / "timeseries.csv").read_bytes() == (tmp_path / "dead" / "timeseries.csv").read_bytes()


def test_the_steps_rise_with_the_load_and_follow_each_other(setup, tmp_path):
    cfg, bed = setup
    s = run_plate_staircase(cfg, bed, 0.1, [2000.0, 1000.0], tmp_path, progress=False)  # sorted: 1 then 2 kN
    assert s["loads_N"] == [1000.0, 2000.0] and s["steps_at_rest"] == 2 and s["equilibrium"]
    assert 0 < s["sinkage_m"][0] < s["sinkage_m"][1]
    for k, load in enumerate(s["loads_N"]):  # each step at rest under its own load, by the rig's criteria
        assert abs(s["contact_force_N"][k] - load) / load < cfg["plate_test"]["equilibrium_force_tolerance"]
        assert abs(s["sinking_rate_m_s"][k]) < cfg["plate_test"]["equilibrium_speed_m_s"]
    u = cfg["plate_test"]["unload"]
    assert s["step_start_s"][0] == 0.0  # the cycle lies between the steps
    assert s["step_start_s"][1] >= s["rest_time_s"][0] + s["unload_rest_time_s"][0] + cfg["plate_test"]["load_ramp_s"]
    assert s["sim_time_s"] > s["step_start_s"][1] + s["rest_time_s"][1]  # then the top step's unload
    assert s["unload_load_N"] == [u["to_load_fraction"] * f for f in s["loads_N"]]
    for k in (0, 1):  # each unload springs back, and each k_u is its own secant
        assert 0 < s["unload_sinkage_m"][k] < s["sinkage_m"][k] and s["unload_rebound_m"][k] > 0
        dp = (s["contact_force_N"][k] - s["unload_contact_force_N"][k]) / (math.pi * 0.1**2)
        assert s["unloading_modulus_Pa_m"][k] == pytest.approx(dp / s["unload_rebound_m"][k], rel=1e-12)
    assert s["unload_sinkage_m"][0] < s["reload_sinkage_m"][0] < s["sinkage_m"][1]  # back down, then deeper
    assert math.isnan(s["reload_sinkage_m"][1])
    ts = pd.read_csv(tmp_path / "timeseries.csv")  # the applied load went down to the unload load and back up
    between = ts[(ts["time_s"] > s["rest_time_s"][0]) & (ts["time_s"] < s["step_start_s"][1])]["load_N"]
    assert between.min() == pytest.approx(s["unload_load_N"][0]) and between.iloc[-1] == pytest.approx(1000.0)
    rows = staircase_rows(s)  # the dead-load runs' shape, one row per load
    table = plate_table(rows)
    assert list(table["load_N"]) == [1000.0, 2000.0] and table["equilibrium"].all() and table["unload_equilibrium"].all()
    assert list(table["unloading_modulus_Pa_m"]) == s["unloading_modulus_Pa_m"]
    assert math.isnan(rows[0]["wall_time_s"]) and rows[1]["wall_time_s"] == s["wall_time_s"]  # run-level: once
    assert rows[0]["seed"] == rows[1]["seed"] == s["seed"]


def test_a_step_that_cannot_rest_ends_the_staircase(setup, tmp_path):
    cfg, bed = setup
    short = {**cfg, "plate_test": {**cfg["plate_test"], "max_time_s": cfg["plate_test"]["load_ramp_s"] + 0.01}}
    s = run_plate_staircase(short, bed, 0.1, [1000.0, 2000.0], tmp_path, progress=False)
    assert s["steps_at_rest"] == 0 and s["equilibrium"] is False
    assert math.isfinite(s["sinkage_m"][0]) and math.isnan(s["rest_time_s"][0])  # its last window, not at rest
    assert math.isnan(s["sinkage_m"][1]) and all(math.isnan(x) for x in s["unloading_modulus_Pa_m"])
    rows = staircase_rows(s)
    assert [r["equilibrium"] for r in rows] == [False, False] and math.isnan(rows[1]["sinkage_m"])
    back = staircase_rows(read_summary(tmp_path / "summary.json", "plate_staircase"))  # its NaN stored as null
    pd.testing.assert_frame_equal(pd.DataFrame(back).sort_index(axis=1), pd.DataFrame(rows).sort_index(axis=1))
    assert rows[0]["wall_time_s"] == s["wall_time_s"]  # the last step run carries the run's end state


def test_loads_must_be_distinct(setup, tmp_path):
    cfg, bed = setup
    with pytest.raises(ValueError, match="distinct"):
        run_plate_staircase(cfg, bed, 0.1, [1000.0, 1000.0], tmp_path)
