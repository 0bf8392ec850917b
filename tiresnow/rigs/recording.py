"""The writer of a DEM rig run's rerun recording: particles, bodies, time series, layout.

Reading a recording back is :mod:`tiresnow.rigs.rrd`'s; opening it in a viewer
:mod:`tiresnow.rigs.viewer`'s; the colours :mod:`tiresnow.rigs.colors`'.

Each run of a virtual test rig (plate sinkage, tire) writes one ``.rrd`` file
with rerun-sdk 0.41, for offline inspection in the rerun viewer.  The rig calls
a :class:`RunRecorder` as an observer; this module knows nothing about the DEM
engine and takes plain numpy arrays.

What a recording holds (entity paths as rerun spells them)
----------------------------------------------------------
``/``
    Static view coordinates: right-handed, z up (the vertical of the rigs).
``/particles``
    ``Points3D`` per frame: positions (m), radii (m, logged again only when
    they change), colours from a fixed colour map (see *Colours*).  Only a
    fixed, seeded random subset of at most ``max_particles`` particles.
``/bodies/<name>``
    Static ``Mesh3D`` in the body frame (m) plus a ``Transform3D`` per logged
    pose: ``x_world = rotation_matrix @ x_body + translation``.
``/plots/<key>``
    ``Scalars`` per call of :meth:`RunRecorder.log_scalars` and a static
    ``SeriesLines`` naming the series.  Keys may contain ``/``: all series that
    share the first component (``force/x``, ``force/z``) share one plot.
``/legend``
    Static markdown text: colour map, quantity, range and units.

All temporal data is on one timeline, ``sim_time``, of type duration, carrying
the simulated time in seconds.  ``close()`` sends a blueprint: the 3-D view on
the left, a column of time-series views (one per plot group) and the legend
on the right.

Size
----
A particle frame costs about 16 bytes per recorded particle (12 for float32
positions, 4 for RGBA colours; float positions hardly compress), so the
defaults (3000 particles) give ~48 kB per frame: 100 frames plus 3 series of
2000 samples measured 4.7 MB in the worst case (random positions, colours
spread over the whole map).  Radii cost 4 bytes per particle only in frames
where they changed.  Choose ``frame_interval_s`` so the run has
about 100 frames (run duration / 100), or lower ``max_particles``.

Colours
-------
From a fixed colour map over a fixed range per ``color_by`` (:mod:`tiresnow.rigs.colors`;
``color_range`` overrides the range), so a colour means the same value in every frame.

Memory
------
The stream is attached to its file (``RecordingStream.save``) before anything
is logged, so data goes to disk as the run proceeds rather than accumulating
in memory.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import rerun as rr
import rerun.blueprint as rrb

from tiresnow.rigs.colors import COLORMAPS, DEFAULT_COLOR_RANGES, DESCRIPTIONS, UNITS, ColorBy, colormap_lut
from tiresnow.rigs.meshes import vertex_normals

__all__ = ["RunRecorder", "TIMELINE"]

TIMELINE = "sim_time"
"""Name of the (duration) timeline carrying simulated time, s."""

PARTICLES_ENTITY = "particles"
BODIES_ENTITY = "bodies"
PLOTS_ENTITY = "plots"
LEGEND_ENTITY = "legend"

# Entity-path components rerun accepts without escaping; anything else would be
# silently rewritten, so keys are checked instead.
_NAME_RE = re.compile(r"^[A-Za-z0-9_.\-]+(/[A-Za-z0-9_.\-]+)*$")


def _check_name(name: str, what: str) -> str:
    if not isinstance(name, str) or not _NAME_RE.match(name):
        raise ValueError(
            f"{what} {name!r} must be non-empty and use only letters, digits, '_', '.', '-' "
            "(and '/' between components)"
        )
    return name


class RunRecorder:
    """Write one rig run to a rerun ``.rrd`` file.

    Parameters
    ----------
    path : str or Path
        Output ``.rrd`` file; parent directories are created.  An existing file
        is overwritten.
    application_id : str
        Rerun application id (the viewer keys blueprints on it).
    max_particles : int
        Upper bound on the number of particles recorded per frame (>= 1).  The
        subset is drawn once, on the first :meth:`log_particles` call, and kept
        for the whole run.
    frame_interval_s : float
        Simulated time between particle frames, s (> 0); see
        :meth:`should_log_frame`.  Default 0.01 s (100 frames per simulated
        second).
    color_by : {"displacement_z", "speed"}
        Quantity mapped to particle colour (see the module docstring).
    color_range : (float, float) or None
        ``(low, high)`` of the colour map in the unit of ``color_by`` (m or
        m/s); ``None`` uses :data:`DEFAULT_COLOR_RANGES`.
    seed : int
        Seed of the particle-subset draw (``numpy.random.default_rng``).
    reference_positions : ndarray (N, 3) or None
        Reference positions of *all* N particles, m, for
        ``color_by="displacement_z"``; ``None`` uses the positions of the first
        :meth:`log_particles` call.

    Notes
    -----
    Typical observer use in a rig::

        rec = RunRecorder(run_dir / "run.rrd", frame_interval_s=duration / 100)
        rec.log_static_body("tire", *rounded_cylinder_mesh(0.3, 0.1, 0.05), color=(40, 40, 40))
        ...                                   # every observer tick:
        rec.log_scalars(t, {"sinkage_m": z, "force/z_N": fz})
        if rec.should_log_frame(t):
            rec.log_particles(t, pos, rad, vel)
            rec.log_body_pose("tire", t, x, R)
        ...
        rec.close()

    The recorder is also a context manager (``close()`` on exit).
    """

    def __init__(
        self,
        path: str | Path,
        *,
        application_id: str = "tiresnow",
        max_particles: int = 3000,
        frame_interval_s: float = 0.01,
        color_by: ColorBy = "displacement_z",
        color_range: tuple[float, float] | None = None,
        seed: int = 0,
        reference_positions: np.ndarray | None = None,
    ) -> None:
        if color_by not in COLORMAPS:
            raise ValueError(f"color_by must be one of {sorted(COLORMAPS)}, got {color_by!r}")
        if int(max_particles) < 1:
            raise ValueError(f"max_particles must be >= 1, got {max_particles}")
        if not (float(frame_interval_s) > 0.0 and math.isfinite(frame_interval_s)):
            raise ValueError(f"frame_interval_s must be finite and > 0, got {frame_interval_s}")
        lo, hi = DEFAULT_COLOR_RANGES[color_by] if color_range is None else map(float, color_range)
        if not hi > lo:
            raise ValueError(f"color_range must have high > low, got {(lo, hi)}")

        self.path = Path(path)
        self.max_particles = int(max_particles)
        self.frame_interval_s = float(frame_interval_s)
        self.color_by: ColorBy = color_by
        self.color_range = (float(lo), float(hi))
        self.seed = int(seed)
        self._reference = None if reference_positions is None else self._as_positions(reference_positions)

        self._lut = colormap_lut(COLORMAPS[color_by])
        self._indices: np.ndarray | None = None  # sorted subset indices into the full particle arrays
        self._n_particles: int | None = None
        self._ref_subset: np.ndarray | None = None
        self._last_radii: np.ndarray | None = None
        self._next_frame_t = -math.inf
        self._n_frames = 0
        self._bodies: set[str] = set()
        self._series: set[str] = set()
        self._closed = False

        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._rec = rr.RecordingStream(application_id)
        # Attach the file sink before logging anything, so data streams to disk.
        self._rec.save(self.path)
        # Wall-clock log_time is noise for a reproducible run: keep only sim_time.
        self._rec.set_log_time_enabled(False)
        self._rec.log("/", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True, strict=True)
        legend = rr.TextDocument(self._legend(), media_type="text/markdown")
        self._rec.log(LEGEND_ENTITY, legend, static=True, strict=True)

    # ------------------------------------------------------------------ helpers

    @staticmethod
    def _as_positions(a: np.ndarray) -> np.ndarray:
        arr = np.asarray(a, dtype=np.float64)
        if arr.ndim != 2 or arr.shape[1] != 3:
            raise ValueError(f"expected positions of shape (N, 3), got {arr.shape}")
        return arr

    def _legend(self) -> str:
        lo, hi = self.color_range
        unit = UNITS[self.color_by]
        return (
            "# Particle colours\n\n"
            f"- quantity: {DESCRIPTIONS[self.color_by]} ({unit})\n"
            f"- colour map: `{COLORMAPS[self.color_by]}`, low → high\n"
            f"- range: [{lo:g}, {hi:g}] {unit}; values outside are clipped\n"
            f"- particles shown: at most {self.max_particles} (fixed random subset, seed {self.seed})\n"
            f"- frame interval: {self.frame_interval_s:g} s of simulated time\n"
            "- world frame: right-handed, z up, metres\n"
        )

    def _set_time(self, t: float) -> None:
        t = float(t)
        if not math.isfinite(t):
            raise ValueError(f"simulated time must be finite, got {t}")
        self._rec.set_time(TIMELINE, duration=t)

    def _check_open(self) -> None:
        if self._closed:
            raise RuntimeError(f"recorder for {self.path} is closed")

    def _colors(self, values: np.ndarray) -> np.ndarray:
        lo, hi = self.color_range
        x = np.clip((values - lo) / (hi - lo), 0.0, 1.0)
        x = np.nan_to_num(x, nan=0.0)
        return self._lut[np.rint(x * (len(self._lut) - 1)).astype(np.intp)]

    # ------------------------------------------------------------------ public

    @property
    def particle_indices(self) -> np.ndarray | None:
        """Sorted indices into the full particle arrays of the recorded subset (``None`` before the first frame)."""
        return None if self._indices is None else self._indices.copy()

    @property
    def n_frames(self) -> int:
        """Number of particle frames logged so far."""
        return self._n_frames

    def should_log_frame(self, t: float) -> bool:
        """Whether a particle frame is due at simulated time ``t`` (s).

        Frames are due on the grid ``k * frame_interval_s``: true for the first
        call, then once ``t`` reaches the next grid point after the last
        :meth:`log_particles` time (so irregular observer ticks do not drift).
        Pure query: it changes nothing, only :meth:`log_particles` advances the
        schedule, so it may be asked several times per tick.
        """
        return float(t) >= self._next_frame_t

    def log_static_body(
        self,
        name: str,
        vertices: np.ndarray,
        triangles: np.ndarray,
        color: tuple[float, ...] | tuple[int, ...],
    ) -> None:
        """Log the mesh of a rigid body once, in its body frame.

        Parameters
        ----------
        name : str
            Body name; entity ``bodies/<name>``.
        vertices : ndarray (V, 3)
            Vertex positions in the body frame, m.
        triangles : ndarray (T, 3)
            Vertex indices per triangle, outward winding.
        color : tuple
            RGB or RGBA, either ints 0-255 or floats 0-1.
        """
        self._check_open()
        _check_name(name, "body name")
        v = np.asarray(vertices, dtype=np.float32)
        f = np.asarray(triangles)
        if v.ndim != 2 or v.shape[1] != 3 or f.ndim != 2 or f.shape[1] != 3:
            raise ValueError(f"expected vertices (V, 3) and triangles (T, 3), got {v.shape}, {f.shape}")
        if f.size and (f.min() < 0 or f.max() >= len(v)):
            raise ValueError("triangle indices out of range")
        f = f.astype(np.uint32)
        self._rec.log(
            f"{BODIES_ENTITY}/{name}",
            rr.Mesh3D(
                vertex_positions=v,
                triangle_indices=f,
                vertex_normals=vertex_normals(v, f),
                albedo_factor=color,
            ),
            static=True,
            strict=True,
        )
        self._bodies.add(name)

    def log_body_pose(self, name: str, t: float, translation: np.ndarray, rotation_matrix: np.ndarray) -> None:
        """Log the pose of a body at simulated time ``t`` (s).

        ``x_world = rotation_matrix @ x_body + translation``, with
        ``translation`` (3,) in m and ``rotation_matrix`` (3, 3) orthonormal,
        acting on column vectors.
        """
        self._check_open()
        _check_name(name, "body name")
        tr = np.asarray(translation, dtype=np.float64).reshape(3)
        rot = np.asarray(rotation_matrix, dtype=np.float64)
        if rot.shape != (3, 3):
            raise ValueError(f"rotation_matrix must be (3, 3), got {rot.shape}")
        self._set_time(t)
        # rerun's Mat3x3 takes rows for a plain array; it applies mat3x3 then translation.
        self._rec.log(
            f"{BODIES_ENTITY}/{name}",
            rr.Transform3D(translation=tr, mat3x3=rot),
            strict=True,
        )

    def log_particles(
        self,
        t: float,
        positions: np.ndarray,
        radii: np.ndarray | float,
        velocities: np.ndarray | None = None,
    ) -> None:
        """Log one particle frame at simulated time ``t`` (s).

        Logs unconditionally (ask :meth:`should_log_frame` first) and advances
        the frame schedule.

        Parameters
        ----------
        t : float
            Simulated time, s.
        positions : ndarray (N, 3)
            Positions of all N particles, m.  N must not change during a run.
        radii : ndarray (N,) or float
            Particle radii, m.
        velocities : ndarray (N, 3) or None
            Velocities, m/s; required when ``color_by="speed"``.
        """
        self._check_open()
        pos = self._as_positions(positions)
        n = len(pos)
        if self._indices is None:
            if n == 0:
                raise ValueError("cannot record a frame with no particles")
            rng = np.random.default_rng(self.seed)
            k = min(self.max_particles, n)
            self._indices = np.sort(rng.choice(n, size=k, replace=False)) if k < n else np.arange(n)
            self._n_particles = n
            if self.color_by == "displacement_z":
                ref = pos if self._reference is None else self._reference
                if len(ref) != n:
                    raise ValueError(f"reference_positions has {len(ref)} particles, positions {n}")
                self._ref_subset = ref[self._indices].copy()
        elif n != self._n_particles:
            raise ValueError(
                f"particle count changed from {self._n_particles} to {n}; the recorded subset "
                "assumes a fixed particle set"
            )
        idx = self._indices
        sub = pos[idx]

        rad = np.asarray(radii, dtype=np.float32)
        rad = np.full(n, rad, dtype=np.float32) if rad.ndim == 0 else rad
        if rad.shape != (n,):
            raise ValueError(f"radii must be a scalar or shape ({n},), got {rad.shape}")
        rad_sub = rad[idx]

        if self.color_by == "speed":
            if velocities is None:
                raise ValueError("color_by='speed' needs velocities")
            vel = np.asarray(velocities, dtype=np.float64)
            if vel.shape != (n, 3):
                raise ValueError(f"velocities must be ({n}, 3), got {vel.shape}")
            values = np.linalg.norm(vel[idx], axis=1)
        else:
            values = sub[:, 2] - self._ref_subset[:, 2]

        # Radii are constant in most runs: log them only when they change
        # (latest-at semantics keep the last value), to keep the file small.
        radii_arg = None
        if self._last_radii is None or not np.array_equal(rad_sub, self._last_radii):
            radii_arg = rad_sub
            self._last_radii = rad_sub.copy()

        self._set_time(t)
        self._rec.log(
            PARTICLES_ENTITY,
            rr.Points3D(sub.astype(np.float32), radii=radii_arg, colors=self._colors(values)),
            strict=True,
        )
        self._n_frames += 1
        dt = self.frame_interval_s
        # Next grid point strictly after t (tolerance for round-off in t).
        self._next_frame_t = (math.floor(float(t) / dt + 1e-6) + 1) * dt - 1e-9 * dt

    def log_scalars(self, t: float, values: Mapping[str, float]) -> None:
        """Log scalar time-series samples at simulated time ``t`` (s).

        Each key becomes entity ``plots/<key>``; give units in the key
        (``"sinkage_m"``, ``"force/z_N"``).  Keys sharing a first path
        component are drawn in one plot.  Not gated by the frame interval.
        """
        self._check_open()
        self._set_time(t)
        for key, value in values.items():
            _check_name(key, "series key")
            entity = f"{PLOTS_ENTITY}/{key}"
            if key not in self._series:
                self._rec.log(entity, rr.SeriesLines(names=key), static=True, strict=True)
                self._series.add(key)
            self._rec.log(entity, rr.Scalars(float(value)), strict=True)

    def blueprint(self):
        """The layout sent on :meth:`close`: 3-D view beside a column of plots.

        One ``TimeSeriesView`` per first component of the series keys, then the
        colour legend, in a column to the right of the ``Spatial3DView`` of
        particles and bodies.
        """
        groups = sorted({key.split("/", 1)[0] for key in self._series})
        plots = [rrb.TimeSeriesView(name=g, origin=f"/{PLOTS_ENTITY}/{g}") for g in groups]
        right = rrb.Vertical(
            *plots,
            rrb.TextDocumentView(name="legend", origin=f"/{LEGEND_ENTITY}"),
            row_shares=[3.0] * len(plots) + [1.0],
        )
        spatial = rrb.Spatial3DView(
            name="3-D",
            origin="/",
            contents=[f"+ /{PARTICLES_ENTITY}/**", f"+ /{BODIES_ENTITY}/**"],
        )
        return rrb.Blueprint(
            rrb.Horizontal(spatial, right, column_shares=[3.0, 2.0]),
            rrb.BlueprintPanel(expanded=False),
            rrb.SelectionPanel(expanded=False),
            rrb.TimePanel(timeline=TIMELINE, expanded=True),
        )

    def close(self) -> None:
        """Send the blueprint, flush everything to the file and detach it.

        Idempotent.
        """
        if self._closed:
            return
        self._closed = True
        self._rec.send_blueprint(self.blueprint(), make_active=True, make_default=True)
        self._rec.flush()
        self._rec.disconnect()

    def __enter__(self) -> RunRecorder:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
