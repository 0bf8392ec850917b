"""Atomic run outputs: a file appears under its final name only once completely written.

A temporary is ``.<name>.tmp-<pid>`` beside its file, ``<pid>`` its writer's process id, so a run
removes only its own temporaries and those of dead processes (:func:`remove_stale_temporaries`);
the run directory's lock (:mod:`tiresnow.rigs.runlock`) keeps any other writer out meanwhile."""

from __future__ import annotations

import json
import math
import os
import re
from pathlib import Path

import pandas as pd

from tiresnow.pids import removable


def _tmp(path: Path) -> Path:
    """This process's temporary for ``path``: ``.<name>.tmp-<pid>`` beside it."""
    path = Path(path)
    return path.with_name(f".{path.name}.tmp-{os.getpid()}")


_TMP_PID = re.compile(r"\.tmp-(\d+)$")


def remove_stale_temporaries(out_dir) -> list[Path]:
    """Remove the temporaries (``.*.tmp-<pid>``) in ``out_dir`` that are this process's or a dead
    process's (a killed earlier attempt's); a live process's are left alone, and so is any name
    without a pid. Returns the paths removed."""
    removed = []
    for stale in Path(out_dir).glob(".*.tmp-*"):
        m = _TMP_PID.search(stale.name)
        if m is None:
            continue
        if removable(int(m.group(1))):
            stale.unlink(missing_ok=True)
            removed.append(stale)
    return removed


def write_csv(path, columns: dict):
    """Write ``{name: array}`` as CSV atomically (temp file + rename)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = _tmp(path)
    pd.DataFrame(columns).to_csv(tmp, index=False)
    os.replace(tmp, path)


def write_json(path, data: dict):
    """Write ``data`` as indented JSON atomically."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = _tmp(path)
    tmp.write_text(json.dumps(_nan_to_none(data), indent=2, sort_keys=True, default=_plain, allow_nan=False) + "\n")
    os.replace(tmp, path)


def _nan_to_none(data):
    """Strict JSON: NaN/inf floats become null (in lists of numbers too)."""
    def plain(v):
        return None if isinstance(v, float) and not math.isfinite(v) else v

    return {k: [plain(x) for x in v] if isinstance(v, list) else plain(v) for k, v in data.items()}


def _plain(x):
    if hasattr(x, "item"):
        return x.item()
    if hasattr(x, "tolist"):
        return x.tolist()
    raise TypeError(f"not JSON serialisable: {type(x)}")


def recording_paths(out_dir):
    """(temporary, final) paths of a run's rerun recording; rename with :func:`finish_recording`."""
    final = Path(out_dir) / "recording.rrd"
    return _tmp(final), final


def finish_recording(tmp, final):
    os.replace(tmp, final)
