"""The rigs' observer: samples named quantities, feeds the rerun recorder, prints progress, and
keeps what the run's last-frame picture needs (``snapshot.png``, :mod:`tiresnow.rigs.snapshot`)."""

from __future__ import annotations

import time

import numpy as np

from tiresnow.dem.observers import TimeSeriesProbe, progress_observer
from tiresnow.summaries import record

from . import io
from .meshes import rounded_cylinder_mesh
from .recording import RunRecorder


class RigProbe(TimeSeriesProbe):
    """A :class:`~tiresnow.dem.observers.TimeSeriesProbe` that also feeds a rerun recorder.

    Every sample of ``quantities`` ({column: f(sim) -> float}) is logged as plots and, on the
    recorder's frame schedule, the particles and the body pose are logged too.
    """

    def __init__(self, quantities, recorder: RunRecorder | None = None, body=None, body_name="body"):
        super().__init__(**quantities)
        self.recorder = recorder
        self.body = body
        self.body_name = body_name
        self.color_by = recorder.color_by if recorder is not None else "displacement_z"
        self.label = ""  # the run's name, for the picture's title
        self.sim = None  # the simulation observed, and its grains at the first sample (the reference)
        self.reference_positions = None

    def attach_body_mesh(self, sim, color):
        if self.recorder is None or self.body is None:
            return
        b = sim.bodies[self.body]
        verts, tris = rounded_cylinder_mesh(b.radius, b.half_width, b.edge_radius, axis="z")
        self.recorder.log_static_body(self.body_name, verts, tris, color=color)

    def __call__(self, sim):
        super().__call__(sim)
        n = sim.n_real  # the grains; mirror images (tiresnow.dem.mirror) are neither recorded nor drawn
        if self.reference_positions is None:
            self.sim = sim
            self.reference_positions = sim.positions[:n].copy()
        rec = self.recorder
        if rec is None:
            return
        rec.log_scalars(sim.time, dict(zip(self.quantities, self.rows[-1][1:])))
        if rec.should_log_frame(sim.time):
            rec.log_particles(sim.time, sim.positions[:n], sim.radii[:n], sim.velocities[:n])
            if self.body is not None:
                view = sim.body(self.body)
                rec.log_body_pose(self.body_name, sim.time, view.position, view.rotation)


def make_recorder(cfg, path, duration_s):
    """A :class:`RunRecorder` from the ``recording`` config, or None when disabled.

    The frame interval is at least ``duration / 100`` so a run stays within ~5 MB.
    """
    r = cfg["recording"]
    if not r["enabled"]:
        return None
    interval = max(r["frame_interval_s"], duration_s / 100.0)
    return RunRecorder(path, max_particles=r["max_particles"], frame_interval_s=interval, color_by=r["color_by"])


def probe_interval_steps(cfg, dt):
    """Steps between two probe samples: ``dem.output_interval_s`` in whole steps of ``dt`` (at least 1)."""
    return max(1, int(round(cfg["dem"]["output_interval_s"] / dt)))


def attach_probe(sim, cfg, out_dir, quantities, *, duration_s, body, body_name, color, label=None):
    """Register a :class:`RigProbe` on ``sim`` every ``dem.output_interval_s`` (recording into a
    temporary ``recording.rrd`` of ``out_dir``) and, with a ``label``, a progress line every
    0.05 s of simulated time (a bar inside :func:`tiresnow.dem.observers.progress_bars`).
    Returns ``(probe, every)``, ``every`` the probe's step interval."""
    tmp, final = io.recording_paths(out_dir)
    probe = RigProbe(quantities, make_recorder(cfg, tmp, duration_s), body=body, body_name=body_name)
    probe.color_by = cfg["recording"]["color_by"]
    probe.label = label or ""  # None when the run prints no progress
    probe.recording_paths = (tmp, final)
    probe.attach_body_mesh(sim, color=color)
    every = probe_interval_steps(cfg, sim.dt)
    sim.add_observer(probe, every=every)
    if label:
        sim.add_observer(progress_observer(label, duration_s), every=max(every, int(0.05 / sim.dt)))
    return probe, every


def write_run_snapshot(path, probe, title=""):
    """``snapshot.png``: the last frame (side section, top view) coloured like the recording."""
    from .snapshot import write_snapshot

    sim = probe.sim
    body = None
    if probe.body is not None:
        b, view = sim.bodies[probe.body], sim.body(probe.body)
        body = {"radius": b.radius, "half_width": b.half_width, "edge_radius": b.edge_radius,
                "position": np.array(view.position), "rotation": np.array(view.rotation)}
    n = sim.n_real
    write_snapshot(path, sim.positions[:n], sim.radii[:n], probe.reference_positions, velocities=sim.velocities[:n],
                   body=body, color_by=probe.color_by,
                   title=title or ", ".join(filter(None, (probe.label, f"t = {sim.time:.3f} s"))))


def run_counters(sim, wall0, seed) -> dict:
    """The summary keys every run record shares (``tiresnow.summaries._RUN``): the grains (not a
    half or quarter domain's mirror images), the step, the simulated and wall time since
    ``wall0`` (a :func:`time.perf_counter` reading), the bonds, the bed's ``seed``."""
    return {"n_particles": int(sim.n_real), "dt_s": float(sim.dt), "sim_time_s": float(sim.time),
            "wall_time_s": float(time.perf_counter() - wall0), "bonds_broken": int(sim.bonds_broken_total),
            "bonds_total": int(len(sim.bonds_broken)), "bonds_sintered": int(sim.bonds_sintered_total),
            "seed": int(seed)}


def finish_run(out_dir, probe, columns, summary, title="", *, cfg=None, kind=None):
    """Write a run's outputs atomically: time series, then the recording under its final name,
    the last-frame picture, then ``summary.json`` last (its presence marks a complete run).
    With ``cfg`` and ``kind`` ('tire_run', ...) the summary gains its ``provenance`` record
    (:func:`tiresnow.artifacts.provenance`, with the time series' SHA-256), also in ``summary``,
    and is written as that kind's record (:func:`tiresnow.summaries.record`: every key listed and
    typed there, in its order), checked before any file is written."""
    if kind is not None:  # a summary that is not its record is the rig's bug: refuse it before writing
        record(kind, {**summary, "provenance": {}})
    io.write_csv(out_dir / "timeseries.csv", columns)
    if probe.recorder is not None:
        probe.recorder.close()
        io.finish_recording(*probe.recording_paths)
    if probe.sim is not None:
        write_run_snapshot(out_dir / "snapshot.png", probe, title)
    if cfg is not None:
        from tiresnow import artifacts

        rrd = out_dir / "recording.rrd"
        sizes = {"recording_bytes": rrd.stat().st_size} if probe.recorder is not None and rrd.is_file() else {}
        summary["provenance"] = artifacts.provenance(
            kind, cfg, timeseries_sha256=artifacts.file_sha256(out_dir / "timeseries.csv"), **sizes)
    io.remove_stale_temporaries(out_dir)  # a killed earlier attempt's (ours are renamed); never a live writer's
    io.write_json(out_dir / "summary.json", record(kind, summary) if kind is not None else summary)
