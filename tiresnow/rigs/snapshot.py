"""A picture of a run without a viewer: the last frame as a small PNG.

Two panels, coloured like the run's recording (:mod:`tiresnow.rigs.colors`: the same colour
map and fixed range, by default the vertical displacement ``z - z_ref`` from the bed at the
start of the run, ``coolwarm``, ±0.05 m, clipped):

- **side section**: the grains whose centres lie within ``slab_m`` of the body's mid-plane
  (``|y - y_body| < slab_m / 2``), drawn at their true radii in the x–z plane, with the body's
  silhouette;
- **top view**: the grain seen from above in each column of the bed (the highest one in every
  x–y cell of one grain radius), drawn at its true radius, with the body's outline.

The body is drawn from its rounded-cylinder mesh (:mod:`tiresnow.rigs.meshes`) moved to its
pose, projected onto each view and outlined by the projection's convex hull, so a plate (axis z)
and a tire (axis y) need no special case. Drawn with matplotlib's object API on an Agg canvas
(no pyplot state, no display needed).
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from .io import _tmp
from .colors import COLORMAPS, DEFAULT_COLOR_RANGES, DESCRIPTIONS, UNITS

__all__ = ["body_outline", "section_mask", "snapshot_figure", "top_layer", "write_snapshot"]


def section_mask(positions, y_mid, slab_m):
    """Grains whose centres lie in the slab ``|y - y_mid| < slab_m / 2``."""
    return np.abs(np.asarray(positions)[:, 1] - y_mid) < 0.5 * slab_m


def top_layer(positions, radii, cell_m):
    """Indices of the highest grain (largest z + r) in each ``cell_m`` × ``cell_m`` x–y cell,
    ordered by that height (lowest first, so drawing them in order puts the top ones last)."""
    p = np.asarray(positions)
    top = p[:, 2] + np.asarray(radii)
    ij = np.floor(p[:, :2] / cell_m).astype(np.int64)
    ij -= ij.min(axis=0)
    cell = ij[:, 0] * (ij[:, 1].max() + 1) + ij[:, 1]
    order = np.lexsort((-top, cell))  # by cell, highest first within a cell
    first = np.ones(len(order), bool)
    first[1:] = cell[order][1:] != cell[order][:-1]
    picked = order[first]
    return picked[np.argsort(top[picked], kind="stable")]


def body_outline(radius, half_width, edge_radius, position, rotation, plane):
    """Closed outline (K, 2) of a rounded cylinder at pose ``(position, rotation)`` projected
    onto ``plane`` ("xz" or "xy"): the convex hull of its projected mesh vertices."""
    from scipy.spatial import ConvexHull

    from .meshes import rounded_cylinder_mesh

    v, _ = rounded_cylinder_mesh(radius, half_width, edge_radius, axis="z")
    w = np.asarray(v) @ np.asarray(rotation).T + np.asarray(position)
    cols = {"xz": (0, 2), "xy": (0, 1)}[plane]
    pts = w[:, cols]
    hull = ConvexHull(pts)
    ring = pts[hull.vertices]
    return np.vstack([ring, ring[:1]])


def _values(color_by, positions, reference_positions, velocities):
    if color_by == "displacement_z":
        return np.asarray(positions)[:, 2] - np.asarray(reference_positions)[:, 2]
    if color_by == "speed":
        if velocities is None:
            raise ValueError("color_by='speed' needs velocities")
        return np.linalg.norm(velocities, axis=1)
    raise ValueError(f"color_by must be one of {sorted(COLORMAPS)}, got {color_by!r}")


def snapshot_figure(
    positions,
    radii,
    reference_positions,
    *,
    velocities=None,
    body=None,
    color_by="displacement_z",
    color_range=None,
    slab_m=None,
    title="",
):
    """The two-panel figure (a matplotlib ``Figure`` on an Agg canvas).

    Parameters
    ----------
    positions, reference_positions : ndarray (N, 3)
        Grain centres now and at the start of the run, m.
    radii : ndarray (N,)
        Grain radii, m.
    velocities : ndarray (N, 3) or None
        Needed for ``color_by="speed"``.
    body : dict or None
        ``radius``, ``half_width``, ``edge_radius`` (m), ``position`` (3,), ``rotation`` (3, 3):
        the rig's body, drawn as an outline; its y is the section's mid-plane.
    color_by, color_range :
        As :class:`~tiresnow.rigs.recording.RunRecorder` (default range
        :data:`~tiresnow.rigs.colors.DEFAULT_COLOR_RANGES`).
    slab_m : float or None
        Thickness of the side section, m; default four mean grain radii.
    """
    from matplotlib import colormaps
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.collections import EllipseCollection
    from matplotlib.colors import Normalize
    from matplotlib.figure import Figure

    pos = np.asarray(positions, dtype=float)
    rad = np.broadcast_to(np.asarray(radii, dtype=float), (len(pos),))
    values = _values(color_by, pos, reference_positions, velocities)
    lo, hi = DEFAULT_COLOR_RANGES[color_by] if color_range is None else color_range
    norm = Normalize(lo, hi, clip=True)
    cmap = colormaps[COLORMAPS[color_by]]
    r_mean = float(rad.mean())
    slab = 4.0 * r_mean if slab_m is None else float(slab_m)
    y_mid = float(body["position"][1]) if body is not None else float(np.median(pos[:, 1]))

    extent = np.ptp(pos[:, :2], axis=0)
    if extent[1] > 0.6 * extent[0]:  # a square-ish bed (plate): the two views side by side
        fig = Figure(figsize=(9.0, 4.0), layout="constrained")
        side, top = fig.subplots(1, 2, width_ratios=[1.0, 1.0])
    else:  # a long bed (tire): one above the other
        fig = Figure(figsize=(8.0, 5.0), layout="constrained")
        side, top = fig.subplots(2, 1, height_ratios=[1.0, 1.6])
    FigureCanvasAgg(fig)

    def grains(ax, idx, cols):
        xy = pos[idx][:, cols]
        d = 2.0 * rad[idx]
        coll = EllipseCollection(d, d, np.zeros(len(idx)), units="xy", offsets=xy,
                                 offset_transform=ax.transData, cmap=cmap, norm=norm,
                                 edgecolors="none")
        coll.set_array(values[idx])
        ax.add_collection(coll)
        return coll

    sec = np.flatnonzero(section_mask(pos, y_mid, slab))
    coll = grains(side, sec, [0, 2]) if len(sec) else None
    seen = top_layer(pos, rad, r_mean)
    coll = grains(top, seen, [0, 1])
    for ax, plane in ((side, "xz"), (top, "xy")):
        if body is not None:
            ring = body_outline(body["radius"], body["half_width"], body["edge_radius"],
                                body["position"], body["rotation"], plane)
            # filled in the section, outline only from above (the snow under it stays visible)
            ax.fill(ring[:, 0], ring[:, 1], facecolor=(0.2, 0.2, 0.2, 0.25 if plane == "xz" else 0.0),
                    edgecolor="black", lw=1.0)
        ax.set_aspect("equal")
        ax.autoscale_view()
    x0, x1 = pos[:, 0].min() - r_mean, pos[:, 0].max() + r_mean
    zs = pos[sec, 2] if len(sec) else pos[:, 2]
    z_hi = max(zs.max(), body["position"][2] if body is not None else zs.max())
    side.set_xlim(x0, x1)
    side.set_ylim(pos[:, 2].min() - r_mean, min(z_hi, zs.max() + 0.2 * (x1 - x0)) + 2 * r_mean)
    top.set_xlim(x0, x1)
    top.set_ylim(pos[:, 1].min() - r_mean, pos[:, 1].max() + r_mean)
    side.set_title(f"side section |y - {y_mid:.3f} m| < {slab / 2 * 1e3:.0f} mm", fontsize=9)
    side.set_xlabel("x [m]")
    side.set_ylabel("z [m]")
    top.set_title("top view (the highest grain in each column)", fontsize=9)
    top.set_xlabel("x [m]")
    top.set_ylabel("y [m]")
    cb = fig.colorbar(coll, ax=[side, top], shrink=0.8, extend="both")
    cb.set_label(f"{DESCRIPTIONS[color_by]} [{UNITS[color_by]}]")
    if title:
        fig.suptitle(title, fontsize=10)
    return fig


def write_snapshot(path, positions, radii, reference_positions, *, dpi=80, **kwargs):
    """Draw :func:`snapshot_figure` and write it as a PNG atomically (temp file + rename)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig = snapshot_figure(positions, radii, reference_positions, **kwargs)
    tmp = _tmp(path)  # .<name>.tmp-<pid>, the rigs' one naming (tiresnow.rigs.io)
    fig.savefig(tmp, dpi=dpi, format="png")
    os.replace(tmp, path)
    return path


# ------------------------------------------------------------------ a run's course, from its recording


def read_frames(rrd_path, body="tire"):
    """The particle frames of a recording with the body's pose at each, oldest first.

    Returns ``(frames, mesh)``: ``frames`` a list of dicts ``time_s``, ``positions`` (K, 3) m,
    ``radii`` (K,) m, ``colors`` (K, 4) uint8 (the recorded colours), ``position`` (3,) and
    ``rotation`` (3, 3) of ``bodies/<body>`` at that time (None without one); ``mesh`` the body's
    vertices in its own frame (V, 3) or None.
    """
    from rerun.chunk import RrdReader

    reader = RrdReader(Path(rrd_path))
    store = reader.recordings()[0]
    points, poses, mesh = {}, {}, None
    for chunk in reader.stream(store=store):
        batch = chunk.to_record_batch()
        if chunk.entity_path == "/particles" and not chunk.is_static:
            names = batch.schema.names
            for i, t in enumerate(batch.column("sim_time").cast("int64").to_pylist()):
                pos = np.asarray(batch.column("Points3D:positions")[i].values.flatten().to_numpy()).reshape(-1, 3)
                rgba = np.asarray(batch.column("Points3D:colors")[i].values.to_numpy(), dtype=">u4")
                rad = None
                if "Points3D:radii" in names and batch.column("Points3D:radii")[i].is_valid:
                    rad = np.asarray(batch.column("Points3D:radii")[i].values.to_numpy())
                points[t] = (pos, rgba.view(np.uint8).reshape(-1, 4), rad)
        elif chunk.entity_path == f"/bodies/{body}":
            if chunk.is_static:
                mesh = np.asarray(batch.column("Mesh3D:vertex_positions")[0].values.flatten().to_numpy()).reshape(-1, 3)
                continue
            for i, t in enumerate(batch.column("sim_time").cast("int64").to_pylist()):
                tr = np.asarray(batch.column("Transform3D:translation")[i].values.flatten().to_numpy(), float)
                m = np.asarray(batch.column("Transform3D:mat3x3")[i].values.flatten().to_numpy(), float)
                poses[t] = (tr, m.reshape(3, 3).T)  # rerun stores the matrix column by column
    frames, radii = [], None
    for t in sorted(points):
        pos, rgba, rad = points[t]
        radii = rad if rad is not None else radii
        pose = poses.get(t)
        frames.append({"time_s": t * 1e-9, "positions": pos, "radii": radii, "colors": rgba,
                       "position": None if pose is None else pose[0],
                       "rotation": None if pose is None else pose[1]})
    return frames, mesh


def sequence_figure(frames, mesh, *, n=3, title=""):
    """Side views of a run at ``n`` evenly spaced recorded frames (the first, ..., the last),
    the paper's "movement process" kind: the recorded grains under the body's track (within the
    body's half-width of its mid-plane), in their recorded colours, and the body's silhouette."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.collections import EllipseCollection
    from matplotlib.figure import Figure
    from scipy.spatial import ConvexHull

    if not frames:
        raise ValueError("the recording holds no particle frames")
    picks = sorted({round(k * (len(frames) - 1) / max(n - 1, 1)) for k in range(n)})
    fig = Figure(figsize=(8.0, 1.9 * len(picks) + 0.4), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(len(picks), 1, sharex=True, squeeze=False)[:, 0]
    all_pos = np.concatenate([f["positions"] for f in frames])
    x0, x1 = all_pos[:, 0].min(), all_pos[:, 0].max()
    z0, z1 = all_pos[:, 2].min(), all_pos[:, 2].max()
    half = 0.5 * np.ptp(mesh[:, 2]) if mesh is not None else np.inf  # body frame: axis = z
    for ax, k in zip(axes, picks):
        f = frames[k]
        pos, rad = f["positions"], f["radii"]
        y_mid = f["position"][1] if f["position"] is not None else np.median(pos[:, 1])
        sel = np.flatnonzero(np.abs(pos[:, 1] - y_mid) < half)
        sel = sel[np.argsort(-np.abs(pos[sel, 1] - y_mid))]  # those nearest the mid-plane on top
        d = 2.0 * rad[sel]
        ax.add_collection(EllipseCollection(d, d, np.zeros(len(sel)), units="xy", offsets=pos[sel][:, [0, 2]],
                                            offset_transform=ax.transData, facecolors=f["colors"][sel] / 255.0,
                                            edgecolors="none"))
        if mesh is not None and f["position"] is not None:
            w = mesh @ f["rotation"].T + f["position"]
            ring = w[:, [0, 2]][ConvexHull(w[:, [0, 2]]).vertices]
            ax.fill(ring[:, 0], ring[:, 1], facecolor=(0.2, 0.2, 0.2, 0.25), edgecolor="black", lw=1.0)
        ax.set_aspect("equal")
        ax.set_xlim(x0, x1)
        ax.set_ylim(z0 - 0.01, z1 + 0.12 * (x1 - x0))
        ax.set_ylabel("z [m]")
        ax.set_title(f"t = {f['time_s']:.3f} s", fontsize=9, loc="left")
    axes[-1].set_xlabel("x [m]")
    if title:
        fig.suptitle(title, fontsize=10)
    return fig
