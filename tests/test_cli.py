"""Command line: bad arguments give one line on stderr and exit code 2, before any DEM work."""

import io
import os
import re
from pathlib import Path

import pytest

from tiresnow import rigs
from tiresnow.cli import main


@pytest.mark.parametrize("argv, message", [
    (["tire", "--load", "-3", "--slip", "0.1", "--out", "x"], "--load must be > 0"),
    (["tire", "--load", "3000", "--slip", "2", "--out", "x"], "--slip must be in (-1, 1]"),
    (["tire", "--load", "3000", "--slip", "0.1", "--seed", "99", "--out", "x"], "--seed must be in [0, 14]"),
    (["plate", "--radius", "0.01", "--load", "3000", "--out", "x"], "the fidelity floor is 10"),
    (["plate", "--radius", "abc", "--load", "3000", "--out", "x"], "--radius must be a number"),
    (["plate", "--radius", "0.1", "--load", "1000", "2000", "1000", "--out", "x"],
     "--load 1000 2000 1000: the loads of a staircase must be distinct"),
    (["plate", "--radius", "0.1", "--load", "1000", "-2", "--out", "x"], "--load must be > 0"),
    (["tire", "--load", "3000", "--slip", "0.1", "--out", "x", "--config", "missing.yaml"], "missing.yaml"),
    (["oedometer", "--repeat", "-1", "--out", "x"], "--repeat must be"),
    (["oedometer", "--out", "x", "--config", "narrow.yaml"], "oedometer_test.box_width_m = 0.1 m spans 7.1 grain diameters"),
])
def test_bad_arguments_exit_2_with_one_line(argv, message, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "narrow.yaml").write_text("oedometer_test: {box_width_m: 0.1}\n")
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
    assert f"--bed {bed}: a tire bed, this needs a plate bed; a bed is a .npz the workflow's pack rules write " \
           "(results/<run>/beds/plate_*.npz): make one with `snakemake --cores 2 results/<run>/beds/plate_standard.npz`" in err
    truncate(bed)
    err = _one_line_exit_2(["tire", "--load", "3000", "--slip", "0.1", "--out", "x", "--bed", str(bed)], capsys)
    assert err.startswith(f"tiresnow: error: --bed {bed}: not a complete bed file (truncated zip); a bed is a .npz")
    assert err.endswith("or leave out --bed to pack one") and "delete" not in err  # the user's file, not the workflow's
    write_bed(bed, OTHER)
    err = _one_line_exit_2(["tire", "--load", "3000", "--slip", "0.1", "--out", "x", "--bed", str(bed)], capsys)
    assert "made with snow config" in err and "delete" not in err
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


# ------------------------------------------------------------------ the refusal corpus (issue #35)

T = ["tire", "--load", "3000", "--slip", "0.1"]
P = ["plate", "--radius", "0.1", "--load", "3000"]
A_BED = "a bed is a .npz the workflow's pack rules write (results/<run>/beds/"
ROOT = os.geteuid() == 0  # root writes and reads past any mode bits: those cases need another user

CORPUS = [
    # --out
    (T + ["--out", "afile"], "--out afile: an existing file, not a directory"),
    (P + ["--out", "afile"], "--out afile: an existing file, not a directory"),
    (T + ["--out", "run_summary"], "--out run_summary: already holds a run (summary.json); give a new or empty "
                                   "directory, or add --force"),
    (T + ["--out", "run_series"], "already holds a run (timeseries.csv)"),
    (P + ["--out", "run_rrd"], "already holds a run (recording.rrd)"),
    (T + ["--out", "afile/run"], "--out afile/run: cannot be created, "),
    (T + ["--out", "afile/deeper/run"], "afile is a file, not a directory"),
    pytest.param(T + ["--out", "readonly/run"], "--out readonly/run: cannot be created, ",
                 marks=pytest.mark.skipif(ROOT, reason="root writes into a mode-0555 directory")),
    # --config
    (T + ["--out", "x", "--config", "cfgdir"], "--config cfgdir: a directory, not a YAML config file"),
    (T + ["--out", "x", "--config", "empty.yaml"], "--config empty.yaml: an empty file; a config holds YAML keys"),
    (T + ["--out", "x", "--config", "comments.yaml"], "--config comments.yaml: no keys (only comments"),
    (T + ["--out", "x", "--config", "binary.yaml"], "--config binary.yaml: not a text file"),
    (T + ["--out", "x", "--config", "missing.yaml"], "--config missing.yaml: no such file"),
    pytest.param(T + ["--out", "x", "--config", "/proc/self/mem"], "--config /proc/self/mem: cannot read it (",
                 marks=pytest.mark.skipif(not Path("/proc/self/mem").is_file(), reason="Linux /proc"),
                 id="unreadable-config-even-for-root"),  # a regular file whose read fails (EIO) for anyone
    pytest.param(T + ["--out", "x", "--config", "noread.yaml"], "--config noread.yaml: cannot read it (Permission denied)",
                 marks=pytest.mark.skipif(ROOT, reason="root reads a mode-000 file")),
    # --bed: says what a bed is and how to make one, never to delete the user's file
    (P + ["--out", "x", "--bed", "afile"], f"--bed afile: an empty file (0 bytes), not a bed file; {A_BED}plate_*.npz)"),
    (T + ["--out", "x", "--bed", "notes.npz"], f"--bed notes.npz: not a bed file (it holds text, not a .npz archive); {A_BED}tire_rep*.npz)"),
    (T + ["--out", "x", "--bed", "cfgdir"], f"--bed cfgdir: a directory, not a bed file; {A_BED}tire_rep*.npz)"),
    (T + ["--out", "x", "--bed", "nobed.npz"], "--bed nobed.npz: no such file; a bed is a .npz"),
    (T + ["--out", "x", "--bed", "notes.npz"], "`snakemake --cores 2 results/<run>/beds/tire_rep0.npz` under the same config, "
                                               "or leave out --bed to pack one"),
    # numbers: non-finite named as such
    (["tire", "--load", "inf", "--slip", "0.1", "--out", "x"], "--load must be a finite number, got 'inf'"),
    (["tire", "--load", "nan", "--slip", "0.1", "--out", "x"], "--load must be a finite number, got 'nan'"),
    (["plate", "--radius", "inf", "--load", "3000", "--out", "x"], "--radius must be a finite number, got 'inf'"),
    (["plate", "--radius", "0.1", "--load=-inf", "--out", "x"], "--load must be a finite number, got '-inf'"),
    (["tire", "--load", "3000", "--slip", "nan", "--out", "x"], "--slip must be a finite number, got 'nan'"),
    (["tire", "--load", "3000", "--slip", "inf", "--out", "x"], "--slip must be a finite number, got 'inf'"),
    (["tire", "--load", "0", "--slip", "0.1", "--out", "x"], "--load must be > 0, got '0'"),
    # view (unchanged)
    (["view", "nothere"], "nothere is neither an .rrd file nor a run directory"),
]


@pytest.fixture
def workdir(tmp_path, monkeypatch):
    """A directory of bad inputs, and the DEM's entry points replaced by a tripwire."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "afile").write_bytes(b"")
    for name, output in (("run_summary", "summary.json"), ("run_series", "timeseries.csv"), ("run_rrd", "recording.rrd")):
        (tmp_path / name).mkdir()
        (tmp_path / name / output).write_text("x")
    (tmp_path / "cfgdir").mkdir()
    (tmp_path / "empty.yaml").write_bytes(b"")
    (tmp_path / "comments.yaml").write_text("# snow:\n#   particle_radius_m: 0.006\n\n")
    (tmp_path / "binary.yaml").write_bytes(b"\xff\xfe\x00snow")
    (tmp_path / "noread.yaml").write_text("run: x\n")
    (tmp_path / "noread.yaml").chmod(0)
    (tmp_path / "readonly").mkdir(mode=0o555)
    (tmp_path / "notes.npz").write_text("my notes, not a bed\n")

    def tripwire(*args, **kwargs):
        raise AssertionError("DEM work started before the arguments were checked")

    for name in ("make_tire_bed", "make_plate_bed", "run_plate_test", "run_tire_test"):
        monkeypatch.setattr(rigs, name, tripwire)
    yield tmp_path
    (tmp_path / "readonly").chmod(0o755)


@pytest.mark.parametrize("argv, fragment", CORPUS)
def test_refused_in_one_line_exit_2_before_any_work(argv, fragment, workdir, capsys):
    with pytest.raises(SystemExit) as exc:
        raise SystemExit(main(argv))
    assert exc.value.code == 2
    err = capsys.readouterr().err
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1 and err.count("\n") == 1, err
    assert lines[0].startswith("tiresnow: error: ") and fragment in lines[0], lines[0]
    assert "Traceback" not in err and "delete" not in err
    assert not (workdir / "x").exists() and not (workdir / "afile").stat().st_size


def test_an_unwritable_out_is_refused_as_root_sees_it(workdir, monkeypatch, capsys):
    """Root passes the mode bits (the corpus' mode-0555 case runs only as another user); what
    refuses root is a read-only file system, where ``os.access`` says no: emulated here."""
    monkeypatch.setattr("tiresnow.cli.os.access", lambda path, mode: False)
    err = _one_line_exit_2(T + ["--out", "readonly/run"], capsys)
    assert err.endswith("--out readonly/run: cannot be created, " + str(workdir / "readonly") + " is not writable")
    err = _one_line_exit_2(T + ["--out", "cfgdir"], capsys)
    assert err == "tiresnow: error: --out cfgdir: not writable"


def test_force_runs_into_an_existing_run_directory(workdir, monkeypatch, capsys):
    calls = []
    monkeypatch.setattr(rigs, "make_tire_bed", lambda cfg, seed, progress=None: "bed")
    monkeypatch.setattr(rigs, "run_tire_test", lambda cfg, bed, load, slip, seed, out, progress: calls.append(out) or {"x": 1})
    assert main(T + ["--out", "run_summary", "--force", "--quiet"]) == 0
    assert calls == [Path("run_summary")]
    assert main(T + ["--out", "newdir", "--quiet"]) == 0 and calls[-1] == Path("newdir")  # a new directory: no --force
    (workdir / "emptydir").mkdir()
    assert main(T + ["--out", "emptydir", "--quiet"]) == 0  # an existing one without run outputs: no --force


@pytest.mark.parametrize("where", ["bed", "run"])
def test_an_oserror_of_the_run_is_one_line_naming_its_path(where, workdir, monkeypatch, capsys):
    def cannot_write(*args, **kwargs):
        raise PermissionError(13, "Permission denied", "x/.recording.rrd.tmp-1")

    monkeypatch.setattr(rigs, "make_tire_bed", cannot_write if where == "bed" else (lambda *a, **k: "bed"))
    monkeypatch.setattr(rigs, "run_tire_test", cannot_write)
    err = _one_line_exit_2(T + ["--out", "x", "--quiet"], capsys)
    assert err == "tiresnow: error: x/.recording.rrd.tmp-1: Permission denied"


# ------------------------------------------------------------------------------------ progress


class _Sim:
    dt = 1e-5
    n_particles = 1000

    def __init__(self):
        self.step_count = 0

    @property
    def time(self):
        return self.step_count * self.dt

    def progress(self):
        return self.step_count, 10_000, 1.0


def test_progress_is_the_plain_line_off_a_terminal_and_a_bar_on_one(workdir, monkeypatch, capsys):
    from tiresnow.dem.observers import ProgressBar, ProgressLine, progress_observer

    seen = []

    def run(cfg, bed, load, slip, seed, out, progress):
        seen.append(progress_observer("tire", 0.1))
        return {"x": 1}

    monkeypatch.setattr(rigs, "make_tire_bed", lambda *a, **k: "bed")
    monkeypatch.setattr(rigs, "run_tire_test", run)
    assert main(T + ["--out", "a"]) == 0  # capsys: stderr is no terminal (as in a Snakemake log)
    assert type(seen[-1]) is ProgressLine

    class Terminal(io.StringIO):
        def isatty(self):
            return True

    monkeypatch.setattr("sys.stderr", Terminal())
    assert main(T + ["--out", "b"]) == 0
    assert type(seen[-1]) is ProgressBar
    assert type(progress_observer("tire", 0.1)) is ProgressLine  # only inside the CLI's run


def test_progress_line_format_is_kept_and_the_bar_counts_steps():
    """The plain line is what the workflow's logs hold (and ``tiresnow status`` reads): kept as is."""
    from tiresnow.dem.observers import ProgressBar, ProgressLine, progress_bars

    sim, out = _Sim(), io.StringIO()
    sim.step_count = 2500
    ProgressLine("tire F=3000 N", stream=out)(sim)
    assert re.fullmatch(r"tire F=3000 N  t=0\.0250 s sim  wall=1\.0 s  ETA 3\.0 s  \(2\.5e\+06 particle-steps/s\)\n",
                        out.getvalue()), out.getvalue()
    # with the run's planned end: wall and ETA over the whole run, across its run calls
    sim = _Sim()
    line, out = ProgressLine("plate", stream=io.StringIO(), duration_s=0.1), None
    sim.step_count, sim.progress = 2000, lambda: (2000, 3000, 4.0)  # 0.02 s simulated in 4 s
    line(sim)
    sim.step_count, sim.progress = 6000, lambda: (1000, 8000, 2.0)  # a second call, 1 000 steps in
    line(sim)
    last = line.stream.getvalue().splitlines()[-1]
    m = re.search(r"wall=([0-9.]+) s  ETA ([0-9.]+) s", last)
    wall, eta = float(m.group(1)), float(m.group(2))
    assert wall >= 4.0  # not the second call's 2 s
    assert eta == pytest.approx(wall * (0.1 - 0.06) / 0.06, rel=0.05)  # 0.04 s left at 0.06 s per wall
    out = io.StringIO()
    with progress_bars():
        bar = ProgressBar("tire", 0.1, stream=out)
        for n in (1000, 5000, 12000):  # past the planned end (a plate's unload step): the total grows
            sim.step_count = n
            bar(sim)
        assert (bar.bar.n, bar.bar.total) == (12000, 12000)
        sim.step_count = 12345  # the run's last steps, after the last call
    assert bar.bar is None  # closed on leaving progress_bars, showing the steps done
    text = out.getvalue()
    assert "tire" in text and "12345/12345" in text and "t=0.1235 s sim" in text


def test_a_reader_that_goes_away_gives_no_error_line(tmp_path, monkeypatch, capsys):
    """`tiresnow status | head -1`: the pipe closes under the report; no 'error: Broken pipe' line."""
    import tiresnow.status

    sink = open(tmp_path / "stdout", "w")

    class Closed(io.StringIO):
        def write(self, text):
            raise BrokenPipeError(32, "Broken pipe")

        def fileno(self):
            return sink.fileno()

    monkeypatch.setattr(tiresnow.status, "status", lambda *a, **k: ("report", None))
    monkeypatch.setattr("sys.stdout", Closed())
    assert main(["status"]) == 1
    assert capsys.readouterr().err == ""
    sink.close()


@pytest.mark.parametrize("argv", [T, P])
def test_a_run_directory_another_writer_holds_is_refused_before_the_packing(argv, workdir, capsys):
    """`tiresnow tire/plate --out DIR` while another writer holds DIR: one line naming it, exit 2,
    and no bed packed (the lock is taken before the packing, not only by the rig after it)."""
    import threading

    from tiresnow.rigs import runlock

    held, done = threading.Event(), threading.Event()

    def writer():
        with runlock.hold_dir(workdir / "busy"):
            held.set()
            done.wait(30)

    t = threading.Thread(target=writer)
    t.start()
    try:
        held.wait(10)
        assert main(argv + ["--out", "busy"]) == 2
    finally:
        done.set()
        t.join()
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "is writing here" in err[0], err
