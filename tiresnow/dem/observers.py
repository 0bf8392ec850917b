"""Observers: callables ``f(sim)`` the run loop calls every N steps (see ``Simulation.add_observer``)."""

from __future__ import annotations

import sys

import numpy as np

__all__ = ["TimeSeriesProbe", "ProgressLine"]


class TimeSeriesProbe:
    """Samples named quantities into columns: ``probe = TimeSeriesProbe(depth=lambda s: ...)``.

    After the run, ``probe.columns()`` gives ``{"time_s": array, name: array, ...}``.
    """

    def __init__(self, **quantities):
        self.quantities = quantities
        self.rows = []

    def __call__(self, sim):
        self.rows.append([sim.time] + [float(f(sim)) for f in self.quantities.values()])

    def columns(self):
        data = np.asarray(self.rows, dtype=float).reshape(-1, 1 + len(self.quantities))
        return {"time_s": data[:, 0], **{k: data[:, i + 1] for i, k in enumerate(self.quantities)}}


class ProgressLine:
    """Prints ``label  t=... s sim  wall=... s  ETA ... s  (steps/s)`` for the current run."""

    def __init__(self, label="dem", stream=None):
        self.label = label
        self.stream = stream or sys.stderr

    def __call__(self, sim):
        done, total, wall = sim.progress()
        rate = done / wall if wall > 0 else 0.0
        eta = (total - done) / rate if rate > 0 else float("nan")
        print(f"{self.label}  t={sim.time:.4f} s sim  wall={wall:.1f} s  ETA {eta:.1f} s  "
              f"({rate * sim.n_particles:.3g} particle-steps/s)", file=self.stream, flush=True)
