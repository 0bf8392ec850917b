"""One writer per run directory: a job holds an exclusive lock on what it writes for its whole life.

A second job for the same run directory (a second Snakemake started after ``snakemake --unlock``
while the first study still runs, or a DEM job left running by a Snakemake the OOM killer took)
would otherwise run beside the first, and each one's clean-up of a killed attempt's temporaries
(:func:`tiresnow.rigs.io.remove_stale_temporaries`) could delete the other's. With the lock it
refuses at once, before any DEM work, on one line naming the running process::

    results/x/tire/load3000N_slip0.05_rep0: another run (pid 1234 on node7) is writing here; wait for it or stop it

The lock is ``fcntl.flock`` (exclusive, non-blocking) on a lock file: ``.lock`` in a run directory
(:func:`hold_dir`), ``.<name>.lock`` beside a single output file such as a drop checkpoint or a bed
(:func:`hold_file`). The file holds the holder's pid and host, for that message only: its presence
means nothing, the kernel's lock is the state. The kernel drops the lock when its holder dies in any
way (SIGKILL included), so a crashed run never leaves a lock behind that blocks the resume; the file
is left in place (removing a lock file races with the next holder).

Within one process the lock is re-entrant for the thread that holds it (a caller may hold a run
directory across its own steps and the rig function's lock nests inside); another thread of the
same process is refused like another process. A process forked while holding a lock does not
inherit it. On a file system without ``flock`` (some cluster file systems mounted without it) the
run goes on unlocked, with a warning.
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import os
import socket
import threading
import time
import warnings
from pathlib import Path

__all__ = ["RunLockedError", "hold_dir", "hold_file", "lock_path", "LOCK_NAME"]

LOCK_NAME = ".lock"
_UNSUPPORTED = {errno.ENOLCK, errno.EOPNOTSUPP, errno.ENOSYS, errno.EINVAL}


class RunLockedError(ValueError):
    """Another live process (or thread) is writing ``path``: one line naming it."""

    def __init__(self, path, pid=None, host=None):
        self.path, self.pid, self.host = str(path), pid, host
        who = "pid unknown" if pid is None else f"pid {pid}" + (f" on {host}" if host else "")
        super().__init__(f"{self.path}: another run ({who}) is writing here; wait for it or stop it")


_held: dict[str, list] = {}  # lock file (absolute) -> [fd, depth, thread id]
_guard = threading.Lock()


def _forget_in_child():
    """A forked child must not hold its parent's locks (the lock is shared by the open file)."""
    for fd, *_ in _held.values():
        with contextlib.suppress(OSError):
            os.close(fd)
    _held.clear()


os.register_at_fork(after_in_child=_forget_in_child)


def lock_path(target, *, file=False) -> Path:
    """The lock file of run directory ``target`` (``target/.lock``), or with ``file`` of the
    single output file ``target`` (``.<name>.lock`` beside it)."""
    target = Path(target)
    return target.with_name(f".{target.name}.lock") if file else target / LOCK_NAME


def _holder(fd):
    """(pid, host) written in the lock file by its holder, or (None, None). The holder writes it
    just after taking the lock, so an empty file is read again for a moment."""
    for _ in range(20):
        text = os.pread(fd, 256, 0).decode("utf-8", "replace").split()
        if text:
            try:
                return int(text[0]), (text[1] if len(text) > 1 else None)
            except ValueError:
                return None, None
        time.sleep(0.01)
    return None, None


@contextlib.contextmanager
def _hold(lock: Path, name):
    key = os.path.abspath(lock)
    me = threading.get_ident()
    with _guard:
        entry = _held.get(key)
        if entry is not None:
            if entry[2] != me:
                raise RunLockedError(name, os.getpid(), socket.gethostname())
            entry[1] += 1
    if entry is not None:  # nested in this thread's own hold
        try:
            yield
        finally:
            with _guard:
                entry[1] -= 1
        return

    fd = os.open(lock, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o666)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        pid, host = _holder(fd)
        os.close(fd)
        raise RunLockedError(name, pid, host) from None
    except OSError as err:
        os.close(fd)
        if err.errno not in _UNSUPPORTED:
            raise
        warnings.warn(f"{name}: this file system has no flock ({err.strerror}); running without the "
                      f"one-writer lock", RuntimeWarning, stacklevel=3)
        yield
        return
    try:
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()} {socket.gethostname()}\n".encode(), 0)
        with _guard:
            _held[key] = [fd, 1, me]
        yield
    finally:
        with _guard:
            _held.pop(key, None)
        with contextlib.suppress(OSError):
            os.ftruncate(fd, 0)  # no stale pid for a person reading it; the lock is what counts
        os.close(fd)  # releases the flock


@contextlib.contextmanager
def hold_dir(out_dir):
    """Hold run directory ``out_dir`` (created if missing) for the ``with`` block, or raise
    :class:`RunLockedError` at once if another live process holds it."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    with _hold(lock_path(out_dir), out_dir):
        yield out_dir


@contextlib.contextmanager
def hold_file(path):
    """Hold the single output file ``path`` (its directory created if missing; its lock file
    ``.<name>.lock`` beside it) for the ``with`` block, or raise :class:`RunLockedError`."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with _hold(lock_path(path, file=True), path):
        yield path
