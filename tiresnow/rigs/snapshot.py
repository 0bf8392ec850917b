"""A picture of a run without a viewer: the last frame as a small PNG.

Two panels, coloured like the run's recording (:mod:`tiresnow.rigs.recording`: the same colour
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

from .recording import _COLORMAPS, _DESCRIPTION, _UNITS, DEFAULT_COLOR_RANGES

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
    raise ValueError(f"color_by must be one of {sorted(_COLORMAPS)}, got {color_by!r}")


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
        :data:`~tiresnow.rigs.recording.DEFAULT_COLOR_RANGES`).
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
    cmap = colormaps[_COLORMAPS[color_by]]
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
    cb.set_label(f"{_DESCRIPTION[color_by]} [{_UNITS[color_by]}]")
    if title:
        fig.suptitle(title, fontsize=10)
    return fig


def write_snapshot(path, positions, radii, reference_positions, *, dpi=80, **kwargs):
    """Draw :func:`snapshot_figure` and write it as a PNG atomically (temp file + rename)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig = snapshot_figure(positions, radii, reference_positions, **kwargs)
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    fig.savefig(tmp, dpi=dpi, format="png")
    os.replace(tmp, path)
    return path
