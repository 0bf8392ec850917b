"""Triangle meshes of the rigid bodies the rigs drive into the snow.

The plate of the plate-sinkage rig and the tire of the tire rig are both solids
of revolution: a cylinder whose two circular edges are rounded by a torus. One
generator, :func:`rounded_cylinder_mesh`, builds both (plate: ``axis="z"``,
tire: ``axis="y"``).

The meshes are for display and for geometric checks; they are not the contact
geometry of the DEM (that lives in ``tiresnow.dem``).

Conventions
-----------
* SI units: lengths in metres, volumes in cubic metres.
* Vertices are ``float32`` of shape ``(V, 3)``, triangles ``uint32`` of shape
  ``(T, 3)`` indexing into the vertices.
* Triangles are wound counter-clockwise seen from outside, so the right-hand
  normal ``(v1 - v0) x (v2 - v0)`` points out of the solid and the signed volume
  (:func:`signed_volume`) is positive.
* The mesh is closed and edge-manifold: every edge is shared by exactly two
  triangles, which traverse it in opposite directions.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = [
    "rounded_cylinder_mesh",
    "rounded_cylinder_volume",
    "signed_volume",
    "vertex_normals",
]

# Each local axis is reached from the z-axis construction by a cyclic
# permutation of coordinates; cyclic permutations are proper rotations, so the
# outward winding is preserved.  Values: column order of (u, v, a) where
# u = r cos(theta), v = r sin(theta), a = axial coordinate.
_AXIS_PERMUTATION = {
    "z": (0, 1, 2),  # (x, y, z) = (u, v, a)
    "x": (2, 0, 1),  # (x, y, z) = (a, u, v)
    "y": (1, 2, 0),  # (x, y, z) = (v, a, u)
}


def _profile(radius: float, half_width: float, edge_radius: float, n_edge: int) -> np.ndarray:
    """Meridian profile ``(P, 2)`` of (r, a) from the top pole to the bottom pole.

    The profile runs from ``(0, +h)`` across the top face, around the upper
    rounded edge (a quarter circle of radius ``e`` centred at
    ``(R - e, h - e)``), down the cylindrical side, around the lower edge and
    back to ``(0, -h)``.  Consecutive duplicate points (which appear when
    ``e == 0``, ``e == h`` or ``e == R``) are removed, so no triangle is
    degenerate.
    """
    R, h, e = radius, half_width, edge_radius
    pts = [(0.0, h)]
    # Upper edge: angle from +a (pi/2) down to +r (0), measured from the r axis.
    for phi in np.linspace(0.5 * math.pi, 0.0, n_edge + 1):
        pts.append((R - e + e * math.cos(phi), h - e + e * math.sin(phi)))
    # Lower edge: from +r (0) down to -a (-pi/2).
    for phi in np.linspace(0.0, -0.5 * math.pi, n_edge + 1):
        pts.append((R - e + e * math.cos(phi), -h + e + e * math.sin(phi)))
    pts.append((0.0, -h))

    tol = 1e-12 * max(R, h)
    out = [pts[0]]
    for p in pts[1:]:
        if abs(p[0] - out[-1][0]) > tol or abs(p[1] - out[-1][1]) > tol:
            out.append(p)
    prof = np.asarray(out, dtype=np.float64)
    prof[0, 0] = 0.0
    prof[-1, 0] = 0.0
    return prof


def rounded_cylinder_mesh(
    radius: float,
    half_width: float,
    edge_radius: float,
    axis: str = "y",
    n_around: int = 48,
    n_edge: int = 6,
) -> tuple[np.ndarray, np.ndarray]:
    """Closed triangle mesh of a solid cylinder with torus-rounded edges.

    The solid is centred at the origin, with its symmetry axis along the local
    ``axis``; it spans ``[-half_width, +half_width]`` along the axis and has
    outer radius ``radius`` perpendicular to it.  Each circular edge is rounded
    by a torus of tube radius ``edge_radius``, so ``edge_radius == 0`` gives a
    sharp-edged disc (Bekker plate) and ``edge_radius == half_width`` a fully
    rounded tread (tire); ``edge_radius == radius == half_width`` gives a sphere.

    Parameters
    ----------
    radius : float
        Outer radius R of the cylinder, m (> 0).
    half_width : float
        Half thickness h along the axis, m (> 0).
    edge_radius : float
        Rounding radius e of both circular edges, m, with
        ``0 <= e <= min(R, h)``.
    axis : {"x", "y", "z"}
        Local axis of symmetry.  The tire rolls about ``"y"``; the plate presses
        along ``"z"``.
    n_around : int
        Number of segments around the axis (>= 3).
    n_edge : int
        Number of segments along each quarter-circle edge (>= 1; ignored when
        ``edge_radius == 0``).

    Returns
    -------
    vertices : ndarray, shape (V, 3), float32
        Vertex positions, m.
    triangles : ndarray, shape (T, 3), uint32
        Vertex indices of each triangle, wound counter-clockwise seen from
        outside (outward right-hand normals).

    Notes
    -----
    The polygonal mesh is inscribed in the smooth surface, so its volume is
    slightly below :func:`rounded_cylinder_volume`: the azimuthal faceting
    costs about ``(2 pi / n_around)**2 / 6`` (0.3 % at ``n_around=48``) and the
    faceted edges add a term that grows with ``edge_radius``.  At the defaults
    the deficit is 0.3-1 % for plate and tire shapes and 2 % for a sphere.
    """
    R, h, e = float(radius), float(half_width), float(edge_radius)
    if not (R > 0.0 and h > 0.0):
        raise ValueError(f"radius and half_width must be > 0, got {R=}, {h=}")
    if not (0.0 <= e <= min(R, h)):
        raise ValueError(f"edge_radius must satisfy 0 <= e <= min(radius, half_width), got e={e}")
    if axis not in _AXIS_PERMUTATION:
        raise ValueError(f"axis must be one of 'x', 'y', 'z', got {axis!r}")
    if n_around < 3 or n_edge < 1:
        raise ValueError(f"need n_around >= 3 and n_edge >= 1, got {n_around=}, {n_edge=}")

    prof = _profile(R, h, e, n_edge)
    rings = prof[1:-1]  # (K, 2) profile points off the axis
    K = len(rings)
    theta = 2.0 * math.pi * np.arange(n_around) / n_around

    # Vertex 0: top pole, 1 .. K*n_around: rings (ring-major), last: bottom pole.
    u = rings[:, 0:1] * np.cos(theta)[None, :]
    v = rings[:, 0:1] * np.sin(theta)[None, :]
    a = np.broadcast_to(rings[:, 1:2], u.shape)
    uva = np.concatenate(
        [
            [[0.0, 0.0, prof[0, 1]]],
            np.stack([u.ravel(), v.ravel(), a.ravel()], axis=1),
            [[0.0, 0.0, prof[-1, 1]]],
        ]
    )
    vertices = uva[:, list(_AXIS_PERMUTATION[axis])].astype(np.float32)

    top, bottom = 0, 1 + K * n_around
    j = np.arange(n_around)
    jn = (j + 1) % n_around

    def ring(k: int, jj: np.ndarray) -> np.ndarray:
        return 1 + k * n_around + jj

    tris = [np.stack([np.full(n_around, top), ring(0, j), ring(0, jn)], axis=1)]
    for k in range(K - 1):
        tris.append(np.stack([ring(k, j), ring(k + 1, j), ring(k, jn)], axis=1))
        tris.append(np.stack([ring(k + 1, j), ring(k + 1, jn), ring(k, jn)], axis=1))
    tris.append(np.stack([np.full(n_around, bottom), ring(K - 1, jn), ring(K - 1, j)], axis=1))
    triangles = np.concatenate(tris).astype(np.uint32)
    return vertices, triangles


def rounded_cylinder_volume(radius: float, half_width: float, edge_radius: float) -> float:
    """Analytic volume of the smooth rounded cylinder, m^3.

    By Pappus' theorem: the sharp cylinder ``2 pi R^2 h`` minus, for each of the
    two rounded edges, the revolved corner region (an ``e x e`` square less a
    quarter disc), whose area-weighted radial centroid is
    ``e^2 (R - e/2) - (pi e^2 / 4)(R - e) - e^3 / 3``:

        V = 2 pi R^2 h - 4 pi [e^2 (R - e/2) - pi e^2 (R - e) / 4 - e^3 / 3]

    Checks: ``e = 0`` gives ``2 pi R^2 h``; ``e = R = h`` gives ``4/3 pi R^3``.
    """
    R, h, e = float(radius), float(half_width), float(edge_radius)
    corner = e * e * (R - 0.5 * e) - 0.25 * math.pi * e * e * (R - e) - e**3 / 3.0
    return 2.0 * math.pi * R * R * h - 4.0 * math.pi * corner


def signed_volume(vertices: np.ndarray, triangles: np.ndarray) -> float:
    """Signed volume enclosed by a closed triangle mesh, in vertex units cubed.

    ``sum over triangles of v0 . (v1 x v2) / 6`` (divergence theorem); positive
    when the triangles are wound with outward normals.
    """
    v = np.asarray(vertices, dtype=np.float64)
    t = np.asarray(triangles, dtype=np.int64)
    v0, v1, v2 = v[t[:, 0]], v[t[:, 1]], v[t[:, 2]]
    return float(np.einsum("ij,ij->", v0, np.cross(v1, v2)) / 6.0)


def vertex_normals(vertices: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Unit vertex normals ``(V, 3)`` float32: area-weighted mean of face normals.

    Used for smooth shading in the viewer.  At sharp edges (``edge_radius == 0``)
    the shared vertices get an averaged normal, so such edges look softened.
    """
    v = np.asarray(vertices, dtype=np.float64)
    t = np.asarray(triangles, dtype=np.int64)
    face = np.cross(v[t[:, 1]] - v[t[:, 0]], v[t[:, 2]] - v[t[:, 0]])  # |face| = 2 * area
    n = np.zeros_like(v)
    for c in range(3):
        np.add.at(n, t[:, c], face)
    norm = np.linalg.norm(n, axis=1, keepdims=True)
    return (n / np.where(norm > 0.0, norm, 1.0)).astype(np.float32)
