"""Mirror planes done with images: a symmetric domain simulated by one half (or one quarter).

A mirror plane is a coordinate plane through the origin, x = 0 or y = 0, with the simulated
(real) spheres on its positive side. Every real sphere within a band of a plane has an **image**:
a sphere of the same radius and material at the reflected position, with the reflected velocity
and spin. With two planes (x = 0 and y = 0), a sphere within the band of both also has the double
image through both (a half-turn about the z axis). For a reflection M (diagonal, entries -1 on the
mirrored axes) the image of a sphere at x with velocity v and spin w is at M x, moves with M v and
spins with det(M) M w (spin is a pseudo-vector: across one plane its component along the normal
is kept and the others flip). With the planes through coordinate 0 the reflection is a sign flip,
exact in floating point.

Images are the last K spheres of the simulation (indices n_real ... n - 1). They are never
integrated: after every drift and every second half-kick the compiled step sets each from its
source (:func:`update_images`), so the forces on them are discarded. What they take part in:

* **pairs with real spheres**, each with its own contact history, bond or sintered neck. The force
  on a real sphere from an image is the whole domain's force from the mirrored neighbour; the
  neighbour's own force comes from its own pair with the first sphere's image, so nothing is
  counted twice. A sphere near the plane meets its own image, which is what keeps it from
  crossing.
* **not**: image-image pairs, images against walls or bodies (a body cut by the plane feels only
  the real half; the rig halves its load and reports whole-body forces), sleeping (an image's
  state is its source's).

The band: an image exists for each real sphere whose centre is within ``band`` of the plane. A
pair with an image can only touch when the real sphere's centre is within 2 r_max of the plane, and
the pair list reaches r_i + r_j + skin, so the band must exceed 2 r_max + skin; between chunks the
simulation adds the images of spheres that have come within the band, and refuses to go on (a
:class:`~tiresnow.dem.simulation.HealthError`) if a sphere reached 2 r_max + skin of a plane with
no image (it crossed the band's margin within one chunk) or crossed a plane.

Reflection codes: bit 1 the plane x = 0, bit 2 the plane y = 0 (3: both).
"""

from __future__ import annotations

import numpy as np

from ._numba import njit, prange

AXES = {"x": 1, "y": 2}   # plane -> its reflection code bit


def signs(code):
    """(position/velocity signs (3,), spin signs (3,)) of reflection ``code``."""
    s = np.array([-1.0 if code & 1 else 1.0, -1.0 if code & 2 else 1.0, 1.0])
    return s, np.prod(s) * s


def reflect(points, code):
    """``points`` (K, 3) reflected by ``code``."""
    return np.asarray(points, float) * signs(code)[0]


@njit(cache=True, parallel=True)
def update_images(pos, vel, omega, asleep, img_src, img_sign, img_wsign):
    """Set every image's position, velocity and spin from its source (module docstring); an image
    is asleep when its source is (the pair of two sleeping grains is skipped as in the whole domain)."""
    n_img = img_src.shape[0]
    n_real = pos.shape[0] - n_img
    for k in prange(n_img):
        i = n_real + k
        s = img_src[k]
        for c in range(3):
            pos[i, c] = img_sign[k, c] * pos[s, c]
            vel[i, c] = img_sign[k, c] * vel[s, c]
            omega[i, c] = img_wsign[k, c] * omega[s, c]
        asleep[i] = asleep[s]
