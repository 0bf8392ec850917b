"""Command line: bad arguments give one line on stderr and exit code 2, before any DEM work."""

import pytest

from tiresnow.cli import main


@pytest.mark.parametrize("argv, message", [
    (["tire", "--load", "-3", "--slip", "0.1", "--out", "x"], "--load must be > 0"),
    (["tire", "--load", "3000", "--slip", "2", "--out", "x"], "--slip must be in (-1, 1]"),
    (["tire", "--load", "3000", "--slip", "0.1", "--seed", "99", "--out", "x"], "--seed must be in [0, 14]"),
    (["plate", "--radius", "0.01", "--load", "3000", "--out", "x"], "the fidelity floor is 10"),
    (["plate", "--radius", "abc", "--load", "3000", "--out", "x"], "--radius must be a number"),
    (["tire", "--load", "3000", "--slip", "0.1", "--out", "x", "--config", "missing.yaml"], "missing.yaml"),
])
def test_bad_arguments_exit_2_with_one_line(argv, message, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(SystemExit) as exc:
        raise SystemExit(main(argv))
    assert exc.value.code == 2
    err = capsys.readouterr().err.strip()
    assert message in err and "\n" not in err and "Traceback" not in err
    assert not (tmp_path / "x").exists()


def _one_line_exit_2(argv, capsys):
    with pytest.raises(SystemExit) as exc:
        raise SystemExit(main(argv))
    assert exc.value.code == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "Traceback" not in err
    return err


def test_a_damaged_or_foreign_bed_exits_2_with_one_line(capsys, tmp_path, monkeypatch):
    """`tiresnow plate/tire --bed` refuses a bed cut short, of another rig or of another snow
    before any DEM work (tests/test_artifacts.py holds the whole fault corpus)."""
    from test_artifacts import OTHER, truncate, write_bed

    monkeypatch.chdir(tmp_path)
    bed = write_bed(tmp_path / "tire_rep0.npz")
    err = _one_line_exit_2(["plate", "--radius", "0.1", "--load", "1000", "--out", "x", "--bed", str(bed)], capsys)
    assert err.endswith("tire_rep0.npz: a tire bed, this needs a plate bed; give a plate bed (results/<run>/beds/plate_*.npz)")
    truncate(bed)
    err = _one_line_exit_2(["tire", "--load", "3000", "--slip", "0.1", "--out", "x", "--bed", str(bed)], capsys)
    assert err == f"tiresnow: error: {bed}: not a complete bed file (truncated zip); delete it and rerun to repack it"
    write_bed(bed, OTHER)
    err = _one_line_exit_2(["tire", "--load", "3000", "--slip", "0.1", "--out", "x", "--bed", str(bed)], capsys)
    assert "made with snow config" in err
    assert not (tmp_path / "x").exists()


def test_view_refuses_a_damaged_run_with_one_line(capsys, tmp_path):
    from test_artifacts import write_run

    run = write_run(tmp_path / "run")
    (run / "recording.rrd").write_bytes(b"")
    err = _one_line_exit_2(["view", str(run)], capsys)
    assert err.endswith("recording.rrd: an empty file (0 bytes), not a rerun recording; delete it and rerun to redo that run")
    (run / "summary.json").write_text('{"load_N": 3000.0,\n "slip"')
    err = _one_line_exit_2(["view", str(run)], capsys)
    assert "summary.json: not a complete run summary (JSON cut short" in err
