"""Atomic run outputs: a file appears under its final name only once completely written."""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import pandas as pd


def _tmp(path: Path) -> Path:
    return path.with_name(f".{path.name}.tmp-{os.getpid()}")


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
    """Strict JSON: NaN/inf floats become null."""
    return {k: (None if isinstance(v, float) and not math.isfinite(v) else v) for k, v in data.items()}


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
