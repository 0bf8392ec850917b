"""Geometry of walls and rigid bodies: signed distances and outward normals.

Two shapes cover the study:

* an infinite **plane** through ``point`` with unit ``normal`` pointing into the domain;
* a **rounded cylinder** (a solid disk or a wheel): outer radius ``R``, half-width ``h``
  along its unit axis ``a``, edges rounded with radius ``e`` (0 <= e <= min(R, h)). It is the
  Minkowski sum of a flat core disk (radius R - e, half-thickness h - e) and a sphere of radius
  e, so its surface distance is the distance to the core minus e:

      y = (x - X) . a,   rho = |(x - X) - y a|
      q = X + clamp(y, -(h-e), h-e) a + min(rho, R-e) (x - X - y a)/rho
      distance = |x - q| - e,   outward normal u = (x - q) / |x - q|

  The Bekker plate is a rounded cylinder with a vertical axis, the tire one with its axis
  along the wheel's spin axis. The shape is invariant under spin about ``a``, so only the centre
  and the axis enter the contact geometry.
"""

import math

from ._numba import FASTMATH, njit


@njit(inline="always", fastmath=FASTMATH, cache=True, error_model="numpy")
def plane_distance(x, y, z, px, py, pz, nx, ny, nz):
    """Signed distance [m] of point (x, y, z) from the plane (positive on the normal's side)."""
    return (x - px) * nx + (y - py) * ny + (z - pz) * nz


@njit(inline="always", fastmath=FASTMATH, cache=True, error_model="numpy")
def rounded_cylinder_distance(x, y, z, cx, cy, cz, ax, ay, az, radius, half_width, edge):
    """Distance [m] from point to a rounded cylinder's surface and the outward unit normal.

    Returns ``(distance, ux, uy, uz)``; distance < 0 means the point is inside the rounded
    shell (the core itself is never reached by a sphere centre in a sane run; there the
    nearest-face normal is returned).
    """
    rx = x - cx
    ry = y - cy
    rz = z - cz
    ya = rx * ax + ry * ay + rz * az
    px = rx - ya * ax
    py = ry - ya * ay
    pz = rz - ya * az
    rho = math.sqrt(px * px + py * py + pz * pz)
    hc = half_width - edge
    rc = radius - edge
    yc = min(max(ya, -hc), hc)
    qx = yc * ax
    qy = yc * ay
    qz = yc * az
    if rho > rc:
        s = rc / rho
        qx += px * s
        qy += py * s
        qz += pz * s
    else:
        qx += px
        qy += py
        qz += pz
    dx = rx - qx
    dy = ry - qy
    dz = rz - qz
    d = math.sqrt(dx * dx + dy * dy + dz * dz)
    if d > 0.0:
        return d - edge, dx / d, dy / d, dz / d
    # centre inside the core: leave through the nearest face
    gap_axial = hc - abs(ya)
    gap_radial = rc - rho
    if gap_axial < gap_radial or rho == 0.0:
        sgn = 1.0 if ya >= 0.0 else -1.0
        return -gap_axial - edge, sgn * ax, sgn * ay, sgn * az
    return -gap_radial - edge, px / rho, py / rho, pz / rho
