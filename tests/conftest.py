"""Test markers by directory, so a fast subset can be run (``pytest -m unit``); the README's plain
``python -m pytest`` still runs everything.

- ``unit``: pure functions on synthetic data with known answers (analysis, rig measurements)
- ``validation``: physics against theory (DEM contact laws, conservation, the rigs, the models)
- ``workflow``: the config, the Snakemake workflow, the CLI
"""

import os
from pathlib import Path

import pytest

if os.environ.get("PYTEST_XDIST_WORKER"):
    # One numba thread per core among the workers (pytest-xdist: one process per core), set before
    # any test imports numba. With numba's default, a thread per core in every worker, two workers
    # on two cores ran four OpenMP threads whose barriers wait on each other's descheduled threads:
    # the shear box's packings took 683 s instead of ~35 s.
    workers = int(os.environ.get("PYTEST_XDIST_WORKER_COUNT", "1"))
    os.environ["NUMBA_NUM_THREADS"] = str(max(1, (os.cpu_count() or 1) // workers))

HERE = Path(__file__).resolve().parent
BY_DIRECTORY = {"analysis": "unit", "dem": "validation", "terramechanics": "validation", "rigs": "validation",
                "workflow": "workflow"}
BY_FILE = {"rigs/test_measure.py": "unit", "test_cli.py": "workflow", "calibration/test_calibration_config.py": "workflow"}


def marker_for(path: Path) -> str:
    """The marker of a test file under tests/ (by file, else by its top directory)."""
    rel = path.resolve().relative_to(HERE)
    key = rel.as_posix()
    if key in BY_FILE:
        return BY_FILE[key]
    return BY_DIRECTORY.get(rel.parts[0], "unit")


def pytest_collection_modifyitems(config, items):
    for item in items:
        item.add_marker(getattr(pytest.mark, marker_for(Path(str(item.fspath)))))
