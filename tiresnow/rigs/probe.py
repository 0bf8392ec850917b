"""The rigs' observer: samples named quantities, feeds the rerun recorder, prints progress."""

from __future__ import annotations

import numpy as np

from .meshes import rounded_cylinder_mesh
from .recording import RunRecorder


class RigProbe:
    """Observer ``f(sim)`` sampling ``quantities`` ({column: f(sim) -> float}) every call.

    With a :class:`RunRecorder`, every sample is also logged as plots and, on the recorder's
    frame schedule, the particles and the body pose are logged too.
    """

    def __init__(self, quantities, recorder: RunRecorder | None = None, body=None, body_name="body"):
        self.quantities = quantities
        self.recorder = recorder
        self.body = body
        self.body_name = body_name
        self.rows = []

    def attach_body_mesh(self, sim, color):
        if self.recorder is None or self.body is None:
            return
        b = sim.bodies[self.body]
        verts, tris = rounded_cylinder_mesh(b.radius, b.half_width, b.edge_radius, axis="z")
        self.recorder.log_static_body(self.body_name, verts, tris, color=color)

    def __call__(self, sim):
        values = {k: float(f(sim)) for k, f in self.quantities.items()}
        self.rows.append([sim.time] + list(values.values()))
        rec = self.recorder
        if rec is None:
            return
        rec.log_scalars(sim.time, values)
        if rec.should_log_frame(sim.time):
            rec.log_particles(sim.time, sim.positions, sim.radii, sim.velocities)
            if self.body is not None:
                view = sim.body(self.body)
                rec.log_body_pose(self.body_name, sim.time, view.position, view.rotation)

    def columns(self):
        data = np.asarray(self.rows, dtype=float).reshape(-1, 1 + len(self.quantities))
        return {"time_s": data[:, 0], **{k: data[:, i + 1] for i, k in enumerate(self.quantities)}}


def make_recorder(cfg, path, duration_s):
    """A :class:`RunRecorder` from the ``recording`` config, or None when disabled.

    The frame interval is at least ``duration / 100`` so a run stays within ~5 MB.
    """
    r = cfg["recording"]
    if not r["enabled"]:
        return None
    interval = max(r["frame_interval_s"], duration_s / 100.0)
    return RunRecorder(path, max_particles=r["max_particles"], frame_interval_s=interval, color_by=r["color_by"])
