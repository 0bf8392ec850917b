"""Whose a temporary file is: its writer's process id in its name, and whether that writer lives.

A run's temporaries carry their writer's pid (``.<name>.tmp-<pid>`` beside a run's files,
:mod:`tiresnow.rigs.io`; ``.<stem>.<pid>-<random>.part<suffix>`` beside a workflow output,
``workflow/scripts/_helpers.py``), so a clean-up removes only its own and those of dead processes,
never a live writer's. A leaf: imports nothing of tiresnow."""

from __future__ import annotations

import os


def alive(pid: int) -> bool:
    """Whether process ``pid`` exists on this host (a process of another user counts)."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def removable(pid: int) -> bool:
    """Whether a temporary written by ``pid`` may be removed: it is this process's, or its writer
    is dead."""
    return pid == os.getpid() or (pid > 0 and not alive(pid))
