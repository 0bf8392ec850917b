"""Velocity-Verlet time integration of spheres and rigid bodies, with list upkeep and health checks.

One call of :func:`advance` runs ``nsteps`` steps entirely in compiled code:

    v(t + dt/2) = v(t) + dt/2 a(t)                 (and w with torque / inertia)
    x(t + dt)   = x(t) + dt v(t + dt/2)            (bodies: R <- Rot(w dt) R, Rodrigues)
    rebuild the Verlet lists if a particle or body moved beyond the skin criterion
    a(t + dt)   = forces at x(t + dt)
    v(t + dt)   = v(t + dt/2) + dt/2 a(t + dt)

Spheres are rotation-invariant, so only their angular velocity is integrated. A body's DOF is
either prescribed (its velocity interpolated piecewise-linearly from a table, evaluated at the
half step and at the full step) or free: integrated under the summed contact force plus an applied
load table (and its weight, if it has gravity). Free rotations use a world-frame diagonal inertia,
exact for spin about a symmetry axis (the only free rotation the rigs use).

Health: after every step each particle is checked for NaN/inf, position outside the domain box
and speed above ``v_max`` (in that order); the first offence stops the run with a status code
(``STATUS_*``) and the particle's index, which :class:`~tiresnow.dem.simulation.Simulation`
turns into a :class:`~tiresnow.dem.simulation.HealthError`.
"""

import math

import numpy as np

from ._numba import FASTMATH, njit, prange
from .bonds import map_bonds
from .forces import compute_forces, sum_chunks, sum_walls
from .mirror import update_images
from .neighbors import build_pair_list, build_wall_list
from .sleep import update_sleep
from .state import Lists

STATUS_OK = 0
STATUS_NONFINITE = 1
STATUS_SPEED = 2
STATUS_DOMAIN = 3

# counters layout
C_REBUILDS, C_BROKEN, C_STATUS, C_INDEX, C_STEPS, C_ASLEEP, C_PAIRS, C_PAIRS_ASLEEP = range(8)
N_COUNTERS = 8


@njit(inline="always", cache=True)
def _table(times, values, count, t, c):
    """Piecewise-linear value of column ``c`` at time t (constant beyond the ends)."""
    if count == 1 or t <= times[0]:
        return values[0, c]
    for k in range(1, count):
        if t < times[k]:
            w = (t - times[k - 1]) / (times[k] - times[k - 1])
            return values[k - 1, c] + w * (values[k, c] - values[k - 1, c])
    return values[count - 1, c]


@njit(fastmath=FASTMATH, cache=True, error_model="numpy")
def _bodies_half_kick(t, half_dt, gravity, B, wall_out, offset):
    """Half-kick of the free DOFs of the :class:`~tiresnow.dem.state.Bodies` ``B``; body b's
    contact loads are row ``offset + b`` of ``wall_out``."""
    b_vel, b_omega, b_free = B.vel, B.omega, B.free
    for b in range(b_vel.shape[0]):
        for c in range(6):
            if b_free[b, c]:
                load = _table(B.ld_t[b], B.ld_v[b], B.ld_n[b], t, c)
                if c < 3:
                    f = wall_out[offset + b, c] + load - B.damping[b] * b_vel[b, c]
                    acc = f * B.inv_mass[b]
                    if B.gravity[b]:
                        acc += gravity[c]
                    b_vel[b, c] += half_dt * acc
                else:
                    b_omega[b, c - 3] += half_dt * (wall_out[offset + b, c] + load) * B.inv_inertia[b, c - 3]


@njit(fastmath=FASTMATH, cache=True, error_model="numpy")
def _bodies_prescribe(t, B):
    b_vel, b_omega, b_free = B.vel, B.omega, B.free
    for b in range(b_vel.shape[0]):
        for c in range(6):
            if not b_free[b, c]:
                v = _table(B.vt_t[b], B.vt_v[b], B.vt_n[b], t, c)
                if c < 3:
                    b_vel[b, c] = v
                else:
                    b_omega[b, c - 3] = v


@njit(fastmath=FASTMATH, cache=True, error_model="numpy")
def _bodies_drift(dt, b_pos, b_rot, b_vel, b_omega, b_axis):
    for b in range(b_pos.shape[0]):
        for c in range(3):
            b_pos[b, c] += dt * b_vel[b, c]
        wx = b_omega[b, 0]
        wy = b_omega[b, 1]
        wz = b_omega[b, 2]
        w = math.sqrt(wx * wx + wy * wy + wz * wz)
        if w > 0.0:
            ang = w * dt
            kx = wx / w
            ky = wy / w
            kz = wz / w
            s = math.sin(ang)
            cc = 1.0 - math.cos(ang)
            r = np.empty((3, 3))
            r[0, 0] = 1.0 - cc * (ky * ky + kz * kz)
            r[0, 1] = -s * kz + cc * kx * ky
            r[0, 2] = s * ky + cc * kx * kz
            r[1, 0] = s * kz + cc * kx * ky
            r[1, 1] = 1.0 - cc * (kx * kx + kz * kz)
            r[1, 2] = -s * kx + cc * ky * kz
            r[2, 0] = -s * ky + cc * kx * kz
            r[2, 1] = s * kx + cc * ky * kz
            r[2, 2] = 1.0 - cc * (kx * kx + ky * ky)
            b_rot[b] = r @ b_rot[b]
        for c in range(3):
            b_axis[b, c] = b_rot[b, c, 2]


@njit(fastmath=FASTMATH, cache=True, parallel=True, error_model="numpy")
def _kick_drift(dt, gravity, pos, vel, omega, force, torque, inv_mass, inv_inertia, asleep, pos_build, disp2,
                n_real):
    """First half-kick and drift of the awake real spheres (not the mirror images, from ``n_real``
    on); ``disp2[i]`` = squared displacement since the last build."""
    half = 0.5 * dt
    for i in prange(pos.shape[0]):
        im = inv_mass[i]
        if im > 0.0 and asleep[i] == 0 and i < n_real:
            for c in range(3):
                vel[i, c] += half * (force[i, c] * im + gravity[c])
                omega[i, c] += half * torque[i, c] * inv_inertia[i]
                pos[i, c] += dt * vel[i, c]
        dx = pos[i, 0] - pos_build[i, 0]
        dy = pos[i, 1] - pos_build[i, 1]
        dz = pos[i, 2] - pos_build[i, 2]
        disp2[i] = dx * dx + dy * dy + dz * dz


@njit(cache=True, parallel=True)  # no fast-math: LLVM folded isfinite() away under reassoc
def _reduce_kick_check(dt, gravity, damp_factor, f_buf, t_buf, ext_force, vel, omega, force, torque,
                       inv_mass, inv_inertia, asleep, pos, domain_lo, domain_hi, v_max, bad, n_real):
    """Sum the per-chunk force buffers (:func:`~tiresnow.dem.forces.sum_chunks`), second half-kick, optional background
    damping, and the health check (``bad[i]`` = status code). Returns the number of bad spheres."""
    half = 0.5 * dt
    v2max = v_max * v_max
    nbad = 0
    for i in prange(pos.shape[0]):
        sum_chunks(f_buf, t_buf, ext_force, force, torque, i)
        im = inv_mass[i]
        if im > 0.0 and asleep[i] == 0 and i < n_real:
            for c in range(3):
                vel[i, c] = (vel[i, c] + half * (force[i, c] * im + gravity[c])) * damp_factor
                omega[i, c] = (omega[i, c] + half * torque[i, c] * inv_inertia[i]) * damp_factor
        v2 = vel[i, 0] ** 2 + vel[i, 1] ** 2 + vel[i, 2] ** 2
        x = pos[i, 0]
        y = pos[i, 1]
        z = pos[i, 2]
        code = 0
        if not (math.isfinite(v2) and math.isfinite(x + y + z)):
            code = STATUS_NONFINITE
        elif i < n_real and (x < domain_lo[0] or x > domain_hi[0] or y < domain_lo[1] or y > domain_hi[1]
                             or z < domain_lo[2] or z > domain_hi[2]):  # (an image lies beyond its plane)
            code = STATUS_DOMAIN  # before the speed: an escape through a wall also flings it
        elif v2 > v2max:
            code = STATUS_SPEED
        bad[i] = code
        if code != 0:
            nbad += 1
    return nbad


@njit(cache=True)
def _body_displacement(b_pos, b_axis, b_pos_build, b_axis_build, b_geom):
    s = 0.0
    for b in range(b_pos.shape[0]):
        dp = 0.0
        da = 0.0
        for c in range(3):
            dp += (b_pos[b, c] - b_pos_build[b, c]) ** 2
            da += (b_axis[b, c] - b_axis_build[b, c]) ** 2
        s = max(s, math.sqrt(dp) + math.sqrt(da) * (b_geom[b, 0] + b_geom[b, 1]))
    return s


@njit(cache=True)
def advance(nsteps, step0, prm, P, W, B, BD, L, T, S, counters):
    """Run ``nsteps`` velocity-Verlet steps from step ``step0``, time ``step0 * dt`` (see module
    docstring). The time of step k is computed as ``k * dt``, one rounding, so a run split into
    chunks (by observers or updaters) sees the same clock to the bit as an unsplit one.

    Records (:mod:`tiresnow.dem.state`): ``prm`` :class:`~tiresnow.dem.state.Params`, ``P``
    Particles, ``W`` Planes, ``B`` Bodies, ``BD`` Bonds, ``L`` Lists, ``T`` Table, ``S`` Scratch.
    ``P.force, P.torque, S.wall_out`` must hold the loads at the start time on entry and hold
    those at the end time on return. Returns the lists, rebuilt or not (a new
    :class:`~tiresnow.dem.state.Lists`). ``counters`` (int64, ``N_COUNTERS``): rebuilds, bonds broken,
    status, offending particle, steps completed, sphere-steps asleep, pair-list entries summed over
    the steps, and those of them with both grains asleep (skipped by the force loop).
    """
    dt = prm.dt
    gravity = prm.gravity
    half = 0.5 * dt
    rolling = prm.rolling_model == 2
    n_planes = W.point.shape[0]
    pos = P.pos
    disp2 = S.disp2
    bad = S.bad
    wall_out = S.wall_out
    t = step0 * dt
    images = P.img_src.shape[0] > 0
    n_real = pos.shape[0] - P.img_src.shape[0]
    for step in range(nsteps):
        _bodies_half_kick(t, half, gravity, B, wall_out, n_planes)
        _bodies_prescribe(t + half, B)
        _kick_drift(dt, gravity, pos, P.vel, P.omega, P.force, P.torque, P.inv_mass, P.inv_inertia,
                    P.asleep, P.pos_build, disp2, n_real)
        if images:
            update_images(pos, P.vel, P.omega, P.asleep, P.img_src, P.img_sign, P.img_wsign)
        _bodies_drift(dt, B.pos, B.rot, B.vel, B.omega, B.axis)
        t = (step0 + step + 1) * dt
        dmax = math.sqrt(disp2.max()) if disp2.shape[0] > 0 else 0.0
        if (2.0 * dmax > prm.skin
                or dmax + _body_displacement(B.pos, B.axis, B.pos_build, B.axis_build, B.geom) > prm.body_skin):
            start, nbr, hist, rhist = build_pair_list(pos, P.radius, prm.skin, rolling, n_real,
                                                      L.start, L.nbr, L.hist, L.rhist)
            wstart, wid, whist, wrhist = build_wall_list(pos, P.radius, prm.skin, prm.body_skin, rolling, n_real,
                                                         W.point, W.normal, B.pos, B.axis, B.geom,
                                                         L.wstart, L.wid, L.whist, L.wrhist)
            pair_bond, orphans = map_bonds(start, nbr, BD.ij, BD.broken)
            L = Lists(start, nbr, hist, rhist, wstart, wid, whist, wrhist, pair_bond, orphans)
            P.pos_build[:] = pos
            B.pos_build[:] = B.pos
            B.axis_build[:] = B.axis
            counters[C_REBUILDS] += 1
        counters[C_PAIRS] += L.start[L.start.shape[0] - 1]
        if prm.sleep_steps > 0:
            counters[C_ASLEEP] += update_sleep(prm.sleep_speed, prm.sleep_steps, prm.sleep_body_distance,
                                               P, B, BD, L, S.stir)
            if images:  # an image sleeps with its source (update_sleep keeps held spheres awake)
                update_images(pos, P.vel, P.omega, P.asleep, P.img_src, P.img_sign, P.img_wsign)
        broken, skipped = compute_forces(P, W, B, BD, L, T, prm.rolling_model, prm.eta_r, dt,
                                         S.f_buf, S.t_buf, S.wall_buf)
        counters[C_BROKEN] += broken
        counters[C_PAIRS_ASLEEP] += skipped
        nbad = _reduce_kick_check(dt, gravity, prm.damp_factor, S.f_buf, S.t_buf, P.ext_force, P.vel, P.omega,
                                  P.force, P.torque, P.inv_mass, P.inv_inertia, P.asleep, pos, prm.domain_lo,
                                  prm.domain_hi, prm.v_max, bad, n_real)
        if images:
            update_images(pos, P.vel, P.omega, P.asleep, P.img_src, P.img_sign, P.img_wsign)
        sum_walls(S.wall_buf, wall_out)
        _bodies_half_kick(t, half, gravity, B, wall_out, n_planes)
        _bodies_prescribe(t, B)
        counters[C_STEPS] += 1
        if nbad > 0:
            for i in range(bad.shape[0]):
                if bad[i] != 0:
                    counters[C_STATUS] = bad[i]
                    counters[C_INDEX] = i
                    break
            break
    return L
