"""Sleeping grains: grains at rest far from every rigid body stop being integrated.

The criterion (:class:`SleepCriterion`, config ``dem.sleep.*``), checked every step after the
drift and before the forces:

* a grain is *moving* when its speed, or its surface speed |omega| r, exceeds ``speed_m_s``;
* a grain is *stirred* when it touches, or is bonded to, an awake moving grain, when the
  surface of a rigid body is closer than ``body_distance_m`` to its surface, or when an external
  force is applied to it (``Simulation.external_forces``);
* an awake grain that has been neither moving nor stirred for ``rest_time_s`` falls asleep: its
  velocity and spin are set to zero (so an awake neighbour's dashpot sees a grain at rest, as
  its frozen position says) and it is no longer kicked or drifted;
* a sleeping grain that is stirred wakes at once, before this step's forces are evaluated, so
  the step that follows integrates it under the full load.

Fixed spheres (a rough base's layer, a frozen base's anchors) are never integrated and never
asleep, so the pairs they are in are evaluated as with sleep off and they do not count as
sleeping grains. A sleeping grain still pushes on awake ones: every pair with an awake grain, and every wall
contact, is evaluated as before. Pairs of two sleeping grains are skipped in the force loop
(they stay listed, so their contact history and bond state are kept as they were: with both
grains frozen, neither would change). Since the skipped pairs are the expensive part of a step,
the saving is about the fraction of pairs with both grains asleep.

Waking spreads one contact per step, ~2 r / dt (500-1 000 m/s on the default beds), faster
than an elastic wave in the bed (sqrt(E / rho) ~ 130 m/s at E = 10 MPa), so a disturbance never
outruns the awake region.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ._numba import njit
from .geometry import rounded_cylinder_distance


@dataclass(frozen=True)
class SleepCriterion:
    """When a grain may sleep (module docstring).

    Args:
        speed_m_s: a grain faster than this (or with |omega| r above it) is moving [m/s], > 0.
        rest_time_s: how long a grain must be neither moving nor stirred before it sleeps [s], > 0.
        body_distance_m: a grain whose surface is closer than this to a rigid body's stays (or
            becomes) awake [m], >= 0.
    """

    speed_m_s: float
    rest_time_s: float
    body_distance_m: float

    def __post_init__(self):
        for key, val, lo in (("speed_m_s", self.speed_m_s, 0.0), ("rest_time_s", self.rest_time_s, 0.0)):
            if not (val > lo and math.isfinite(val)):
                raise ValueError(f"sleep.{key} must be > 0, got {val!r}")
        if not (self.body_distance_m >= 0 and math.isfinite(self.body_distance_m)):
            raise ValueError(f"sleep.body_distance_m must be >= 0 metres, got {self.body_distance_m!r}")

    def rest_steps(self, dt):
        """The rest time in whole steps (at least 1; the per-grain counter is an int32)."""
        n = max(1, int(math.ceil(self.rest_time_s / dt - 1e-9)))
        if n > 2**31 - 1:
            raise ValueError(f"sleep.rest_time_s = {self.rest_time_s!r} s is {n} steps of {dt:g} s, "
                             f"more than the counter holds (2**31 - 1)")
        return n


MOVING = 2   # stir flags: an awake grain faster than the criterion
STIRRED = 1  # ... a grain near a body, or touching / bonded to a moving one


@njit(cache=True)
def update_sleep(speed, rest_steps, body_distance, P, B, BD, L, stir):
    """Apply the criterion (module docstring) to ``P.asleep`` and ``P.quiet`` (steps spent neither
    moving nor stirred), in place. ``stir`` (N,) uint8 scratch (flags ``MOVING``, ``STIRRED``).
    Returns the number of grains asleep after the update.

    Cost: one pass over the grains (speeds, and the distance to a body only for grains inside its
    bounding sphere grown by ``body_distance``), one over the pair list reading one flag byte per
    grain, and the distance of a pair only where one of its grains moves."""
    pos, vel, omega, radius = P.pos, P.vel, P.omega, P.radius
    asleep, quiet = P.asleep, P.quiet
    start, nbr = L.start, L.nbr
    pair_bond, broken = L.pair_bond, BD.broken
    n = pos.shape[0]
    v2 = speed * speed
    r_max = radius.max() if n > 0 else 0.0
    # a grain moving, and a grain near a rigid body (the exact distance only inside the body's
    # bounding sphere, radius^2 + half-width^2, grown by body_distance and the largest grain)
    nb = B.pos.shape[0]
    ext = P.ext_force
    for i in range(n):
        stir[i] = MOVING if (asleep[i] == 0 and _moving(vel, omega, radius, i, v2)) else 0
        if ext[i, 0] != 0.0 or ext[i, 1] != 0.0 or ext[i, 2] != 0.0:
            stir[i] |= STIRRED  # an applied force: the grain must answer it
    for b in range(nb):
        reach = math.sqrt(B.geom[b, 0] ** 2 + B.geom[b, 1] ** 2) + body_distance + r_max
        reach2 = reach * reach
        cx, cy, cz = B.pos[b, 0], B.pos[b, 1], B.pos[b, 2]
        for i in range(n):
            x, y, z = pos[i, 0], pos[i, 1], pos[i, 2]
            if (x - cx) ** 2 + (y - cy) ** 2 + (z - cz) ** 2 >= reach2 or stir[i] & STIRRED:
                continue
            dist, ux, uy, uz = rounded_cylinder_distance(
                x, y, z, cx, cy, cz, B.axis[b, 0], B.axis[b, 1], B.axis[b, 2],
                B.geom[b, 0], B.geom[b, 1], B.geom[b, 2])
            if dist - radius[i] < body_distance:
                stir[i] |= STIRRED
    # a grain touching or bonded to an awake moving one (the half list holds each pair once)
    for i in range(n):
        mi = stir[i] & MOVING
        for k in range(start[i], start[i + 1]):
            j = nbr[k]
            mj = stir[j] & MOVING
            if not (mi or mj):
                continue
            if (not mj or stir[i] & STIRRED) and (not mi or stir[j] & STIRRED):
                continue  # nothing this pair could add
            bk = pair_bond[k]
            linked = bk >= 0 and broken[bk] == 0
            if not linked:
                dx = pos[j, 0] - pos[i, 0]
                dy = pos[j, 1] - pos[i, 1]
                dz = pos[j, 2] - pos[i, 2]
                rs = radius[i] + radius[j]
                linked = dx * dx + dy * dy + dz * dz < rs * rs
            if linked:
                if mj:
                    stir[i] |= STIRRED
                if mi:
                    stir[j] |= STIRRED
    # bonds whose pair is not listed
    for q in range(L.orphans.shape[0]):
        k = L.orphans[q]
        if broken[k]:
            continue
        i = BD.ij[k, 0]
        j = BD.ij[k, 1]
        if stir[j] & MOVING:
            stir[i] |= STIRRED
        if stir[i] & MOVING:
            stir[j] |= STIRRED
    dozing = 0
    inv_mass = P.inv_mass
    n_real = n - P.img_src.shape[0]
    for i in range(n):
        if inv_mass[i] == 0.0 or i >= n_real:  # a fixed sphere (a base's anchor) is never integrated: it does
            # not sleep; a mirror image sleeps with its source (tiresnow.dem.mirror.update_images)
            asleep[i] = 0
            continue
        if asleep[i]:
            if stir[i] & STIRRED:
                asleep[i] = 0
                quiet[i] = 0
            else:
                dozing += 1
        elif stir[i]:
            quiet[i] = 0
        else:
            quiet[i] += 1
            if quiet[i] >= rest_steps:
                asleep[i] = 1
                dozing += 1
                for c in range(3):
                    vel[i, c] = 0.0
                    omega[i, c] = 0.0
    return dozing


@njit(inline="always", cache=True)
def _moving(vel, omega, radius, i, v2):
    s2 = vel[i, 0] ** 2 + vel[i, 1] ** 2 + vel[i, 2] ** 2
    w2 = (omega[i, 0] ** 2 + omega[i, 1] ** 2 + omega[i, 2] ** 2) * radius[i] * radius[i]
    return s2 > v2 or w2 > v2

