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
