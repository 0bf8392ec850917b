"""Observers: callables ``f(sim)`` the run loop calls every N steps (see ``Simulation.add_observer``)."""

from __future__ import annotations

import contextlib
import sys
import time

import numpy as np

__all__ = ["TimeSeriesProbe", "ProgressLine", "ProgressBar", "progress_observer", "progress_bars"]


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
    """Prints ``label  t=... s sim  wall=... s  ETA ... s  (particle-steps/s)``.

    With ``duration_s``, the run's planned end in simulated time, wall and ETA are the whole run's:
    wall since the run's first step (the start of the ``run`` call of the first line), ETA the
    simulated time left at the pace so far; a rig advances in several ``run`` calls (the drop, the
    drive; a plate's load steps), so per call they would restart. Without it, those of the current
    ``run`` call. The particle-steps rate is the current call's."""

    def __init__(self, label="dem", stream=None, duration_s=None):
        self.label = label
        self.stream = stream or sys.stderr
        self.duration_s = duration_s
        self._start = None  # (wall clock, simulated time) at the first step of the first line's call

    def __call__(self, sim):
        done, total, wall = sim.progress()
        rate = done / wall if wall > 0 else 0.0
        eta = (total - done) / rate if rate > 0 else float("nan")
        if self.duration_s is not None:
            now = time.perf_counter()
            if self._start is None:
                self._start = (now - wall, sim.time - done * sim.dt)
            wall = now - self._start[0]
            ran = sim.time - self._start[1]
            eta = wall * max(self.duration_s - sim.time, 0.0) / ran if ran > 0 else float("nan")
        print(f"{self.label}  t={sim.time:.4f} s sim  wall={wall:.1f} s  ETA {eta:.1f} s  "
              f"({rate * sim.n_particles:.3g} particle-steps/s)", file=self.stream, flush=True)


class ProgressBar:
    """A tqdm bar (a terminal's progress): steps done against ``duration_s`` of simulated time,
    with tqdm's rate and ETA and the simulated time. ``duration_s`` is the run's planned length
    (a plate run may stop earlier, at equilibrium; its unload step runs on past it: the bar's
    total then grows). tqdm is imported on the first call only."""

    def __init__(self, label="dem", duration_s=None, stream=None):
        self.label, self.duration_s = label, duration_s
        self.stream = stream or sys.stderr
        self.bar = None

    def __call__(self, sim):
        n, self.sim = sim.step_count, sim
        if self.bar is None:
            from tqdm import tqdm

            total = max(n, round(self.duration_s / sim.dt)) if self.duration_s else None
            self.bar = tqdm(total=total, initial=n, desc=self.label, unit="step", file=self.stream,
                            dynamic_ncols=True, mininterval=0.5)
            _OPEN_BARS.append(self)
        if self.bar.total is not None and n > self.bar.total:
            self.bar.total = n
        self.bar.set_postfix_str(f"t={sim.time:.4f} s sim", refresh=False)
        self.bar.update(n - self.bar.n)

    def close(self):
        """Show the steps done at the end (past the last call) and leave the bar on the screen."""
        if self.bar is not None:
            n = self.sim.step_count
            self.bar.total = max(self.bar.total or 0, n) or None
            self.bar.set_postfix_str(f"t={self.sim.time:.4f} s sim", refresh=False)
            self.bar.update(n - self.bar.n)
            self.bar.close()
            self.bar = None


_BARS = [False]  # set by progress_bars()
_OPEN_BARS: list = []


def progress_observer(label, duration_s=None, stream=None):
    """The rigs' progress observer: a :class:`ProgressBar` inside :func:`progress_bars`, else
    (the workflow's logs, pipes) a :class:`ProgressLine`, whose line format log readers parse."""
    return ProgressBar(label, duration_s, stream) if _BARS[0] else ProgressLine(label, stream, duration_s)


@contextlib.contextmanager
def progress_bars(enabled=True):
    """Within, :func:`progress_observer` gives progress bars (``tiresnow plate/tire`` on a
    terminal); on leaving, the bars opened are closed."""
    before, _BARS[0] = _BARS[0], bool(enabled)
    try:
        yield
    finally:
        _BARS[0] = before
        while _OPEN_BARS:
            _OPEN_BARS.pop().close()
