"""One writer per run directory (tiresnow/rigs/runlock.py) and a run's clean-up of temporaries
(tiresnow/rigs/io.py): a second writer is refused on one line naming the live one, a SIGKILLed
holder leaves no lock behind, and a run removes only its own or dead processes' temporaries.
No DEM work: the other writer is a real process that only holds the lock."""

import os
import signal
import socket
import subprocess
import sys
import threading
from pathlib import Path
from types import SimpleNamespace

import pytest

from tiresnow import pids
from tiresnow.rigs import io, runlock
from tiresnow.rigs.probe import finish_run
from tiresnow.rigs.runlock import RunLockedError

ROOT = Path(__file__).resolve().parents[2]
HOST = socket.gethostname()

# the other writer: takes the lock, says so, sleeps (runlock.py alone, not the rigs' numba imports)
HOLDER = f"""
import importlib.util, sys, time
spec = importlib.util.spec_from_file_location("runlock", {str(ROOT / "tiresnow" / "rigs" / "runlock.py")!r})
runlock = importlib.util.module_from_spec(spec)
spec.loader.exec_module(runlock)
hold = runlock.hold_dir if sys.argv[1] == "dir" else runlock.hold_file
with hold(sys.argv[2]):
    print("held", flush=True)
    time.sleep(300)
"""


@pytest.fixture
def holder():
    """Start a process holding ``(kind, target)``'s lock; yields the start function; kills them all."""
    procs = []

    def start(target, kind="dir"):
        proc = subprocess.Popen([sys.executable, "-c", HOLDER, kind, str(target)], stdout=subprocess.PIPE, text=True)
        procs.append(proc)
        assert proc.stdout.readline().strip() == "held"
        return proc

    yield start
    for proc in procs:
        if proc.poll() is None:
            proc.kill()
        proc.wait()


def refusal(target, pid):
    return f"{target}: another run (pid {pid} on {HOST}) is writing here; wait for it or stop it"


def dead_pid():
    """The pid of a process started and reaped here (so no process has it, unless reused since)."""
    proc = subprocess.Popen([sys.executable, "-c", "pass"])
    proc.wait()
    if pids.alive(proc.pid):  # pragma: no cover - the pid was reused at once
        pytest.skip("the reaped pid was reused")
    return proc.pid


def test_a_second_writer_is_refused_on_one_line_naming_the_live_one(tmp_path, holder):
    d = tmp_path / "tire" / "load3000N_slip0.05_rep0"
    other = holder(d)
    with pytest.raises(RunLockedError) as info:
        with runlock.hold_dir(d):
            pytest.fail("got the lock another live process holds")
    assert str(info.value) == refusal(d, other.pid)
    assert isinstance(info.value, ValueError) and "\n" not in str(info.value)
    assert (info.value.pid, info.value.host) == (other.pid, HOST)
    assert other.poll() is None  # the refusal did nothing to the other writer
    assert (d / ".lock").read_text() == f"{other.pid} {HOST}\n"


def test_a_sigkilled_holder_leaves_the_lock_free(tmp_path, holder):
    d = tmp_path / "run"
    other = holder(d)
    os.kill(other.pid, signal.SIGKILL)
    other.wait()
    with runlock.hold_dir(d):  # the resume after a crash is not blocked
        assert (d / ".lock").read_text() == f"{os.getpid()} {HOST}\n"
    assert (d / ".lock").read_text() == ""  # released: no stale pid to mislead a person
    other = holder(d)  # and released for the next writer too
    with pytest.raises(RunLockedError, match=f"pid {other.pid} "):
        with runlock.hold_dir(d):
            pass


def test_a_single_output_file_has_its_own_lock_beside_it(tmp_path, holder):
    drop = tmp_path / "tire_drops" / "load3000N_rep0.npz"
    other = holder(drop, "file")
    assert (drop.parent / ".load3000N_rep0.npz.lock").is_file() and not drop.exists()
    with pytest.raises(RunLockedError) as info:
        with runlock.hold_file(drop):
            pass
    assert str(info.value) == refusal(drop, other.pid)
    with runlock.hold_file(drop.with_name("load3000N_rep1.npz")):  # another drop of the directory: free
        pass


def test_the_lock_nests_in_its_thread_and_refuses_another_thread(tmp_path):
    d = tmp_path / "run"
    seen = []

    def other_thread():
        try:
            with runlock.hold_dir(d):
                seen.append("got it")
        except RunLockedError as err:
            seen.append(str(err))

    with runlock.hold_dir(d):
        with runlock.hold_dir(d):  # a caller holding its run directory around the rig function
            pass
        t = threading.Thread(target=other_thread)
        t.start()
        t.join()
        assert seen == [refusal(d, os.getpid())]
    with runlock.hold_dir(d):  # released once the outer hold ends
        pass


def test_a_run_removes_only_its_own_and_dead_processes_temporaries(tmp_path, holder):
    """finish_run's clean-up: a live writer's temporary survives (the bug: it was deleted, and that
    writer then died renaming it), a killed attempt's and this run's own go, a name without a pid stays."""
    live = holder(tmp_path / "elsewhere")  # any live process other than this one
    dead = dead_pid()
    names = {"live": f".recording.rrd.tmp-{live.pid}", "dead": f".timeseries.csv.tmp-{dead}",
             "own": f".snapshot.png.tmp-{os.getpid()}", "odd": ".notes.tmp-x"}
    for name in names.values():
        (tmp_path / name).write_text("partial")
    probe = SimpleNamespace(recorder=None, sim=None)
    finish_run(tmp_path, probe, {"time_s": [0.0]}, {"done": True})
    left = {p.name for p in tmp_path.glob(".*.tmp-*")}
    assert left == {names["live"], names["odd"]}
    assert (tmp_path / "summary.json").is_file() and (tmp_path / "timeseries.csv").is_file()
    assert {p.name for p in io.remove_stale_temporaries(tmp_path)} == set()  # nothing more to remove


# ------------------------------------------------------------------ the rigs refuse before any work

@pytest.fixture
def no_dem(monkeypatch):
    """Every rig's simulation builder raises: a rig that got past its lock would say so."""
    from tiresnow.rigs import plate, shear, tire

    class Built(Exception):
        pass

    def build(*a, **k):
        raise Built("DEM work started")

    for mod, name in ((plate, "build_plate_simulation"), (tire, "build_tire_simulation"),
                      (shear, "build_shear_simulation")):
        monkeypatch.setattr(mod, name, build)
    return Built


def rig_calls(cfg, d):
    """Each rig run function on run directory / output ``d``, with a stand-in bed (no packing)."""
    from tiresnow.rigs import drop_tire, run_plate_test, run_tire_test
    from tiresnow.rigs.shear import run_shear_test

    t, s = cfg["tire_test"], cfg["shear_test"]
    plate_bed = SimpleNamespace(size=(cfg["plate_test"]["bed_length_m"], cfg["plate_test"]["bed_width_m"]))
    tire_bed = SimpleNamespace(size=(t["bed_length_m"], t["bed_width_m"]))
    shear_bed = SimpleNamespace(size=(s["box_length_m"], s["box_width_m"]))
    return {
        "plate": (d, lambda: run_plate_test(cfg, plate_bed, 0.1, 1000.0, d, progress=False)),
        "tire": (d, lambda: run_tire_test(cfg, tire_bed, 3000.0, 0.05, 0, d, progress=False)),
        "shear": (d, lambda: run_shear_test(cfg, shear_bed, 5000.0, d, progress=False)),
        "drop": (d / "load3000N_rep0.npz", lambda: drop_tire(cfg, tire_bed, 3000.0, 0, d / "load3000N_rep0.npz",
                                                             progress=False)),
    }


@pytest.mark.parametrize("rig", ["plate", "tire", "shear", "drop"])
def test_a_rig_refuses_a_locked_run_directory_before_any_work(cfg, rig, tmp_path, holder, no_dem):
    target, call = rig_calls(cfg, tmp_path / rig)[rig]
    other = holder(target, "file" if rig == "drop" else "dir")
    with pytest.raises(RunLockedError) as info:
        call()
    assert str(info.value) == refusal(target, other.pid)
    os.kill(other.pid, signal.SIGKILL)
    other.wait()
    with pytest.raises(no_dem, match="DEM work started"):  # free: the rig goes on to build its run
        call()
    with runlock.hold_file(target) if rig == "drop" else runlock.hold_dir(target):  # and let go of it
        pass


def test_a_locked_run_directory_ends_a_workflow_job_on_one_line(tmp_path, monkeypatch, capfd):
    """workflow/scripts/_helpers.logged: exit status 1, one line in the rule's log and on stderr, no
    traceback, and the outputs left alone (they are the live writer's, not this job's)."""
    sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
    import _helpers

    out = tmp_path / "run" / "summary.json"
    out.parent.mkdir()
    out.write_text("{}")
    job = SimpleNamespace(log=[str(tmp_path / "job.log")], input=[], output=[str(out)], rule="tire_run")
    monkeypatch.setattr(_helpers, "DEBUG", False)
    with pytest.raises(SystemExit) as info:
        with _helpers.logged(job):
            raise RunLockedError(out.parent, 1234, "node7")
    line = f"{out.parent}: another run (pid 1234 on node7) is writing here; wait for it or stop it"
    assert info.value.code == 1 and out.exists()
    assert capfd.readouterr().err.strip() == f"tiresnow: error: {line}"
    log = (tmp_path / "job.log").read_text()
    assert log.count("\n") == 1 and "Traceback" not in log and line in log
