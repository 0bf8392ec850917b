import numpy as np
import pytest

import tiresnow.dem as dem


class Recorder:
    """Observer collecting f(sim) every call (used to sample time series in tests)."""

    def __init__(self, fn):
        self.fn = fn
        self.t = []
        self.v = []

    def __call__(self, sim):
        self.t.append(sim.time)
        self.v.append(self.fn(sim))

    @property
    def values(self):
        return np.asarray(self.v)


@pytest.fixture
def recorder():
    return Recorder


def lattice_column(nx, ny, nz, radius, spacing, z0=0.0, seed=0, jitter=0.0):
    """Sphere centres on a simple cubic lattice starting at (0, 0, z0 + radius)."""
    rng = np.random.default_rng(seed)
    g = np.stack(np.meshgrid(np.arange(nx), np.arange(ny), np.arange(nz), indexing="ij"), -1).reshape(-1, 3)
    pos = (g + 0.5) * spacing
    pos[:, 2] += z0 - 0.5 * spacing + radius
    pos[:, :2] += jitter * spacing * (rng.random((len(pos), 2)) - 0.5)
    return pos


@pytest.fixture
def column():
    return lattice_column
