"""tools/compare_studies.py, which the SLURM and recovery checks (.ci/slurm, .ci/recovery) use to
call two studies equal: it must see a one-ulp difference and ignore only the wall time."""

from __future__ import annotations

import importlib.util
import json
import math
import shutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location("compare_studies", ROOT / "tools" / "compare_studies.py")
compare_studies = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(compare_studies)


def _study(root: Path):
    for run, s in (("plate/standard/radius0.1m_load1000N", {"sinkage_m": 0.0123, "wall_time_s": 10.0}),
                   ("tire/load3000N_slip0.05_rep0", {"sinkage_m": 0.0193, "mu_eq": 0.209, "wall_time_s": 40.0})):
        d = root / run
        d.mkdir(parents=True)
        (d / "summary.json").write_text(json.dumps(s))
        (d / "timeseries.csv").write_text("time_s,sinkage_m\n0.0,0.0\n0.1,0.0193\n")
    (root / "beds").mkdir()
    (root / "beds" / "tire_rep0.json").write_text(json.dumps({"seed": 100, "n_particles": 10, "wall_time_s": 3.0}))
    return root


@pytest.fixture
def pair(tmp_path):
    a = _study(tmp_path / "a")
    b = tmp_path / "b"
    shutil.copytree(a, b)
    return a, b


def test_equal_studies_are_equal_whatever_their_wall_times(pair, capsys):
    a, b = pair
    s = json.loads((b / "tire/load3000N_slip0.05_rep0/summary.json").read_text())
    s["wall_time_s"] = 99.0
    (b / "tire/load3000N_slip0.05_rep0/summary.json").write_text(json.dumps(s))
    assert compare_studies.main([str(a), str(b)]) == 0
    assert "2 DEM runs" in capsys.readouterr().out


def test_one_ulp_in_a_summary_is_a_difference(pair, capsys):
    a, b = pair
    f = b / "tire/load3000N_slip0.05_rep0/summary.json"
    s = json.loads(f.read_text())
    s["mu_eq"] = math.nextafter(s["mu_eq"], 1.0)
    f.write_text(json.dumps(s))
    assert compare_studies.main([str(a), str(b)]) == 1
    assert "mu_eq" in capsys.readouterr().err


@pytest.mark.parametrize("change", ["timeseries", "missing_run", "bed"])
def test_a_changed_series_a_missing_run_or_a_changed_bed_is_a_difference(pair, change, capsys):
    a, b = pair
    if change == "timeseries":
        (b / "tire/load3000N_slip0.05_rep0/timeseries.csv").write_text("time_s,sinkage_m\n0.0,0.0\n0.1,0.0194\n")
    elif change == "missing_run":
        shutil.rmtree(b / "plate")
    else:
        (b / "beds" / "tire_rep0.json").write_text(json.dumps({"seed": 101, "n_particles": 10, "wall_time_s": 3.0}))
    assert compare_studies.main([str(a), str(b)]) == 1
    assert capsys.readouterr().err.startswith("FAIL")


def test_subset_compares_only_the_runs_the_second_study_made(pair, capsys):
    a, b = pair
    shutil.rmtree(b / "plate")
    assert compare_studies.main(["--subset", str(a), str(b)]) == 0
    assert "1 DEM runs" in capsys.readouterr().out
    f = b / "tire/load3000N_slip0.05_rep0/summary.json"
    s = json.loads(f.read_text())
    s["sinkage_m"] = math.nextafter(s["sinkage_m"], 1.0)
    f.write_text(json.dumps(s))
    assert compare_studies.main(["--subset", str(a), str(b)]) == 1
    assert "sinkage_m" in capsys.readouterr().err


@pytest.mark.parametrize("change", ["empty", "extra_run"])
def test_subset_refuses_an_empty_study_or_a_run_the_first_one_lacks(pair, change, capsys):
    a, b = pair
    if change == "empty":
        shutil.rmtree(b / "plate")
        shutil.rmtree(b / "tire")
    else:
        shutil.copytree(b / "tire/load3000N_slip0.05_rep0", b / "tire/load5000N_slip0.05_rep0")
    assert compare_studies.main(["--subset", str(a), str(b)]) == 1
    assert capsys.readouterr().err.startswith("FAIL")
