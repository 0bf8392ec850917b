"""Force evaluation: sphere pairs, sphere–wall/body contacts and parallel bonds.

All loops are split into ``nt`` static, contiguous chunks (one per thread); each chunk
accumulates into its own buffer row, and the buffers are summed in a fixed order. So the
result is bit-identical for a given thread count, whatever the OS scheduler does.

Wall accumulator layout (``wall_buf[t, w, :]``, one row per plane then per body, 12 values,
force and torque *on the wall*): ``0:3`` total contact force [N], ``3:6`` torque about the body
centre (a plane: about its ``point``) [N m],
``6:9`` sum of the normal-force parts [N], ``9:12`` sum of the tangential-force parts [N].
"""

import math

import numpy as np

from ._numba import FASTMATH, njit, prange
from .bonds import bond_force, bond_load
from .contact import contact_law, forget_history, sphere_overlap_area, surface_velocity, wall_overlap_area
from .geometry import plane_distance, rounded_cylinder_distance

WALL_FIELDS = 12


@njit(fastmath=FASTMATH, cache=True, parallel=True, error_model="numpy")
def compute_forces(P, W, B, BD, L, T, rolling_model, eta_r, dt, f_buf, t_buf, wall_buf):
    """Add every contact and bond force to the per-chunk buffers (see module docstring).

    Records (:mod:`tiresnow.dem.state`): ``P`` :class:`~tiresnow.dem.state.Particles`, ``W``
    :class:`~tiresnow.dem.state.Planes`, ``B`` :class:`~tiresnow.dem.state.Bodies`, ``BD``
    :class:`~tiresnow.dem.state.Bonds`, ``L`` :class:`~tiresnow.dem.state.Lists` (a bond is
    evaluated where its pair is visited, with the contact's geometry and relative motion; the
    orphans apart), ``T`` :class:`~tiresnow.dem.state.Table`; ``rolling_model`` (int),
    ``eta_r`` [-], ``dt`` [s]; ``f_buf, t_buf`` (nt, N, 3), ``wall_buf`` (nt, P + B, 12).
    ``f_buf`` and ``t_buf`` must be zero on entry (the reductions leave them so).
    Returns ``(broken, skipped)``: the bonds broken during this call, and the pair-list entries
    skipped because both grains are asleep (:mod:`tiresnow.dem.sleep`).
    """
    # the fields as locals: the parallel loop below reads plain arrays
    pos, vel, omega, radius, mass = P.pos, P.vel, P.omega, P.radius, P.mass
    inv_mass, inv_inertia, material = P.inv_mass, P.inv_inertia, P.material
    start, nbr, hist, rhist = L.start, L.nbr, L.hist, L.rhist
    wstart, wid, whist, wrhist = L.wstart, L.wid, L.whist, L.wrhist
    pair_bond, orphans = L.pair_bond, L.orphans
    p_point, p_normal, p_mat = W.point, W.normal, W.mat
    b_pos, b_axis, b_vel, b_omega, b_geom, b_mat = B.pos, B.axis, B.vel, B.omega, B.geom, B.mat
    bonds_ij, bonds_par, bonds_state, bonds_broken = BD.ij, BD.par, BD.state, BD.broken
    e_eff, g_eff, beta, mu, mu_r, coh = T.e_eff, T.g_eff, T.beta, T.mu, T.mu_r, T.coh
    yield_p, sinter = T.yield_p, T.sinter
    asleep = P.asleep
    n = pos.shape[0]
    nt = f_buf.shape[0]
    n_planes = p_point.shape[0]
    n_orphans = orphans.shape[0]
    plastic = yield_p.max() > 0.0  # loop-invariant: an elastic table keeps the elastic loop
    dozing = n > 0 and asleep.max() > 0  # loop-invariant: skip pairs of two sleeping grains
    broken_now = 0
    skipped = 0
    for t in prange(nt):
        fb = f_buf[t]
        tb = t_buf[t]
        bb = wall_buf[t]
        bb[:] = 0.0  # (f_buf and t_buf come zeroed from the previous reduction)
        i0 = t * n // nt
        i1 = (t + 1) * n // nt
        for i in range(i0, i1):
            xi = pos[i, 0]
            yi = pos[i, 1]
            zi = pos[i, 2]
            ri = radius[i]
            mi = material[i]
            ii = inv_mass[i]
            si = dozing and asleep[i] != 0
            # ---------------- sphere-sphere (contact and bond, where the pair is visited) ----------------
            for k in range(start[i], start[i + 1]):
                j = nbr[k]
                if si and asleep[j] != 0:
                    skipped += 1
                    continue  # both frozen: history and bond state stay as they are (tiresnow.dem.sleep)
                dx = pos[j, 0] - xi
                dy = pos[j, 1] - yi
                dz = pos[j, 2] - zi
                rj = radius[j]
                rs = ri + rj
                d2 = dx * dx + dy * dy + dz * dz
                touching = d2 < rs * rs
                if not touching:
                    forget_history(hist, rhist, k, rolling_model)
                bk = pair_bond[k]
                bonded = bk >= 0 and bonds_broken[bk] == 0
                if not (touching or bonded):
                    continue
                inv_sum = ii + inv_mass[j]
                if inv_sum == 0.0:
                    continue
                d = math.sqrt(d2)
                inv_d = 1.0 / d
                nx = dx * inv_d
                ny = dy * inv_d
                nz = dz * inv_d
                delta = rs - d
                li = ri - 0.5 * delta      # lever arm from i's centre to the contact point (= bond centre)
                lj = rj - 0.5 * delta
                # surface velocities at the contact point
                vix, viy, viz = surface_velocity(vel, omega, i, li, nx, ny, nz)
                vjx, vjy, vjz = surface_velocity(vel, omega, j, -lj, nx, ny, nz)
                fx = 0.0   # force on i
                fy = 0.0
                fz = 0.0
                gx = 0.0   # the part of it with a moment about the centres (contact: tangential)
                gy = 0.0
                gz = 0.0
                mx = 0.0   # moment on i (rolling resistance, bond twist and bending)
                my = 0.0
                mz = 0.0
                if touching:
                    mj = material[j]
                    kc = coh[mi, mj]
                    area = sphere_overlap_area(d, ri, rj) if kc > 0.0 else 0.0
                    (fnx, fny, fnz, ftx, fty, ftz, mrx, mry, mrz) = contact_law(
                        nx, ny, nz, delta, ri * rj / rs, 1.0 / inv_sum,
                        e_eff[mi, mj], g_eff[mi, mj], beta[mi, mj], mu[mi, mj], mu_r[mi, mj], kc, area,
                        yield_p[mi, mj] if plastic else 0.0, sinter[mi, mj] if plastic else 0.0,
                        vjx - vix, vjy - viy, vjz - viz,
                        omega[i, 0] - omega[j, 0], omega[i, 1] - omega[j, 1], omega[i, 2] - omega[j, 2],
                        dt, hist, rhist, k, rolling_model, 1.0 / (inv_inertia[i] + inv_inertia[j]), eta_r)
                    fx = fnx + ftx
                    fy = fny + fty
                    fz = fnz + ftz
                    gx = ftx
                    gy = fty
                    gz = ftz
                    mx = mrx
                    my = mry
                    mz = mrz
                if bonded:
                    broke, bfx, bfy, bfz, bmx, bmy, bmz = bond_load(
                        bk, nx, ny, nz, d, vjx - vix, vjy - viy, vjz - viz,
                        omega[j, 0] - omega[i, 0], omega[j, 1] - omega[i, 1], omega[j, 2] - omega[i, 2],
                        bonds_par, bonds_state, bonds_broken, dt)
                    broken_now += broke
                    fx -= bfx   # (the bond's loads are those on j)
                    fy -= bfy
                    fz -= bfz
                    gx -= bfx
                    gy -= bfy
                    gz -= bfz
                    mx -= bmx
                    my -= bmy
                    mz -= bmz
                fb[i, 0] += fx
                fb[i, 1] += fy
                fb[i, 2] += fz
                fb[j, 0] -= fx
                fb[j, 1] -= fy
                fb[j, 2] -= fz
                # moments: (+li n) x G + M on i, (-lj n) x (-G) - M on j
                cx = ny * gz - nz * gy
                cy = nz * gx - nx * gz
                cz = nx * gy - ny * gx
                tb[i, 0] += li * cx + mx
                tb[i, 1] += li * cy + my
                tb[i, 2] += li * cz + mz
                tb[j, 0] += lj * cx - mx
                tb[j, 1] += lj * cy - my
                tb[j, 2] += lj * cz - mz
            # ---------------- sphere-wall and sphere-body ----------------
            # (a fixed sphere still meets bodies: a rigid floor of grains; never planes)
            for k in range(wstart[i], wstart[i + 1]):
                w = wid[k]
                if ii == 0.0 and w < n_planes:
                    continue
                wvx = 0.0
                wvy = 0.0
                wvz = 0.0
                wwx = 0.0
                wwy = 0.0
                wwz = 0.0
                ox = 0.0
                oy = 0.0
                oz = 0.0
                if w < n_planes:
                    dist = plane_distance(xi, yi, zi, p_point[w, 0], p_point[w, 1], p_point[w, 2],
                                          p_normal[w, 0], p_normal[w, 1], p_normal[w, 2])
                    ux = p_normal[w, 0]
                    uy = p_normal[w, 1]
                    uz = p_normal[w, 2]
                    mw = p_mat[w]
                else:
                    b = w - n_planes
                    dist, ux, uy, uz = rounded_cylinder_distance(
                        xi, yi, zi, b_pos[b, 0], b_pos[b, 1], b_pos[b, 2],
                        b_axis[b, 0], b_axis[b, 1], b_axis[b, 2], b_geom[b, 0], b_geom[b, 1], b_geom[b, 2])
                    mw = b_mat[b]
                    wwx = b_omega[b, 0]
                    wwy = b_omega[b, 1]
                    wwz = b_omega[b, 2]
                delta = ri - dist
                if delta <= 0.0:
                    forget_history(whist, wrhist, k, rolling_model)
                    continue
                li = ri - 0.5 * delta
                # contact normal from the sphere into the wall is -u
                nx = -ux
                ny = -uy
                nz = -uz
                cpx = xi + li * nx
                cpy = yi + li * ny
                cpz = zi + li * nz
                if w >= n_planes:
                    b = w - n_planes
                    ox = cpx - b_pos[b, 0]
                    oy = cpy - b_pos[b, 1]
                    oz = cpz - b_pos[b, 2]
                    wvx = b_vel[b, 0] + wwy * oz - wwz * oy
                    wvy = b_vel[b, 1] + wwz * ox - wwx * oz
                    wvz = b_vel[b, 2] + wwx * oy - wwy * ox
                else:
                    ox = cpx - p_point[w, 0]
                    oy = cpy - p_point[w, 1]
                    oz = cpz - p_point[w, 2]
                vix, viy, viz = surface_velocity(vel, omega, i, li, nx, ny, nz)
                kc = coh[mi, mw]
                area = wall_overlap_area(ri, delta) if kc > 0.0 else 0.0
                (fnx, fny, fnz, ftx, fty, ftz, mrx, mry, mrz) = contact_law(
                    nx, ny, nz, delta, ri, mass[i],
                    e_eff[mi, mw], g_eff[mi, mw], beta[mi, mw], mu[mi, mw], mu_r[mi, mw], kc, area,
                    yield_p[mi, mw] if plastic else 0.0, sinter[mi, mw] if plastic else 0.0,
                    wvx - vix, wvy - viy, wvz - viz,
                    omega[i, 0] - wwx, omega[i, 1] - wwy, omega[i, 2] - wwz,
                    dt, whist, wrhist, k, rolling_model, 0.4 * mass[i] * ri * ri, eta_r)
                fx = fnx + ftx
                fy = fny + fty
                fz = fnz + ftz
                fb[i, 0] += fx
                fb[i, 1] += fy
                fb[i, 2] += fz
                tb[i, 0] += li * (ny * ftz - nz * fty) + mrx
                tb[i, 1] += li * (nz * ftx - nx * ftz) + mry
                tb[i, 2] += li * (nx * fty - ny * ftx) + mrz
                # reaction on the wall: -F at the contact point, minus the rolling torque
                bb[w, 0] -= fx
                bb[w, 1] -= fy
                bb[w, 2] -= fz
                bb[w, 3] -= oy * fz - oz * fy + mrx
                bb[w, 4] -= oz * fx - ox * fz + mry
                bb[w, 5] -= ox * fy - oy * fx + mrz
                bb[w, 6] -= fnx
                bb[w, 7] -= fny
                bb[w, 8] -= fnz
                bb[w, 9] -= ftx
                bb[w, 10] -= fty
                bb[w, 11] -= ftz
        # ---------------- bonds whose pair is not listed (map_bonds) ----------------
        k0 = t * n_orphans // nt
        k1 = (t + 1) * n_orphans // nt
        for q in range(k0, k1):
            k = orphans[q]
            if bonds_broken[k]:
                continue
            broken_now += bond_force(k, pos, vel, omega, radius, inv_mass, bonds_ij, bonds_par,
                                     bonds_state, bonds_broken, dt, fb, tb)
    return broken_now, skipped


@njit(inline="always", cache=True)
def sum_chunks(f_buf, t_buf, ext_force, force, torque, i):
    """The one force reduction: sphere i's force = ext_force[i] + the chunk buffers in chunk
    order, its torque = the buffers in chunk order; the buffers are left zeroed for the next
    :func:`compute_forces` (which only adds to them)."""
    nt = f_buf.shape[0]
    for c in range(3):
        sf = ext_force[i, c]
        st = 0.0
        for t in range(nt):
            sf += f_buf[t, i, c]
            st += t_buf[t, i, c]
            f_buf[t, i, c] = 0.0
            t_buf[t, i, c] = 0.0
        force[i, c] = sf
        torque[i, c] = st


@njit(cache=True)
def sum_walls(wall_buf, wall_out):
    """The walls' and bodies' loads: the chunk buffers summed in chunk order."""
    wall_out[:] = 0.0
    for t in range(wall_buf.shape[0]):
        wall_out += wall_buf[t]


@njit(cache=True, parallel=True)
def reduce_buffers(f_buf, t_buf, wall_buf, ext_force, force, torque, wall_out):
    """Sum the per-thread buffers (:func:`sum_chunks`, :func:`sum_walls`) into ``force``,
    ``torque``, ``wall_out``; ``ext_force`` (N, 3) [N] is added to the spheres' forces. (The run
    loop does the same sum fused with its half-kick, ``integrator._reduce_kick_check``.)"""
    for i in prange(force.shape[0]):
        sum_chunks(f_buf, t_buf, ext_force, force, torque, i)
    sum_walls(wall_buf, wall_out)


def allocate_buffers(n_particles, n_walls, n_chunks):
    """Per-chunk force, torque and wall buffers for :func:`compute_forces`."""
    return (np.zeros((n_chunks, n_particles, 3)), np.zeros((n_chunks, n_particles, 3)),
            np.zeros((n_chunks, n_walls, WALL_FIELDS)))
