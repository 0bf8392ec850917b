"""Contact laws: Hertz–Mindlin (no-slip) with history, rolling resistance, SJKR cohesion.

:func:`contact_law` evaluates a single contact; the pair, wall and body loops of
:mod:`tiresnow.dem.forces` all call it (inlined by numba). It is made of its parts, one function
each: :func:`normal_force` (Hertz, optionally elastic-plastic with a sintered neck, minus the
cohesion), :func:`tangential_force` (Mindlin with history, Coulomb cone) and
:func:`rolling_torque` (none, CDT or EPSD). The rolling model is chosen once from configuration as
an integer code (``ROLLING_*``), a loop-invariant argument, so LLVM hoists the branch out of the
contact loop; no string is looked at in the hot loop.

Notation: contact between body ``i`` and body ``j`` (a sphere, a wall or a rigid body); ``n`` is
the unit normal pointing from ``i`` to ``j``; ``delta > 0`` the overlap [m]; ``R*`` the effective
radius, ``m*`` the effective mass; ``v_rel = v_j(c) - v_i(c)`` the relative velocity of the two
surfaces at the contact point c; ``w_rel = w_i - w_j`` the relative angular velocity.

Normal (Hertz; EDEM "Hertz-Mindlin (no slip)", LIGGGHTS ``model hertz``):

    F_n = 4/3 E* sqrt(R*) delta^(3/2)  +  2 sqrt(5/6) beta sqrt(S_n m*) (v_rel . n)
    S_n = 2 E* sqrt(R* delta)                                              [N/m]

The force on i is ``-F_n n``; with ``beta <= 0`` and ``v_rel . n < 0`` while approaching, the
dashpot adds repulsion. F_n is not clipped at zero (LIGGGHTS default), which makes the rebound
speed ratio equal the input restitution exactly.

Tangential (Mindlin no-slip spring with history; LIGGGHTS ``tangential history``):

    xi_t <- proj_t(xi_t) + v_t dt        (xi_t kept per contact, rotated into the tangent plane)
    S_t  = 8 G* sqrt(R* delta)
    F_t  = S_t xi_t - 2 sqrt(5/6) beta sqrt(S_t m*) v_t        (force on i)
    |S_t xi_t| > mu |F_n|  ->  xi_t scaled to the Coulomb cone, F_t = S_t xi_t (no dashpot)

Rolling resistance on the relative rolling velocity w_r = w_rel - (w_rel . n) n:

* CDT, constant directional torque (EDEM default "type A", LIGGGHTS ``rolling_friction cdt``):
      M_r = -mu_r R* |F_n| w_r / |w_r|
* EPSD, elastic–plastic spring–dashpot (LIGGGHTS ``rolling_friction epsd2``; Iwashita & Oda
  1998; Ai et al. 2011):
      k_r = 2.25 k_n mu_r^2 R*^2,  k_n = 4/3 E* sqrt(R* delta)
      M_r <- proj_t(M_r) - k_r w_r dt,   |M_r| <= mu_r R* |F_n|
      M_d = -eta_r 2 sqrt(I* k_r) w_r   while the spring is below its limit (I* the pair's
            reduced moment of inertia; eta_r = 0 is LIGGGHTS epsd2, eta_r > 0 its epsd)
  It has an elastic branch and so a true static state (CDT jitters at rest).

Plastic yield and pressure sintering (optional, off when p_y = 0; after Thornton 1997 and the
EDEM "EEPA" idea that a crushed contact keeps its flat and glues it). Each contact keeps a plastic
overlap delta_p (>= 0, only grows while the contact lasts) and the Hertz spring acts on the elastic
part delta_e = max(delta - delta_p, 0):

    F_H = 4/3 E* sqrt(R*) delta_e^(3/2)
    F_H <= F_y = pi p_y R* delta          (mean pressure on the contact area pi R* delta <= p_y)

Loading past the envelope moves delta_p so that F_H = F_y (delta_e = (3 F_y / (4 E* sqrt R*))^(2/3));
Hertz meets the envelope at delta_y = R* (3 pi p_y / (4 E*))^2, where the plastic slope pi p_y R*
is 2/3 of Hertz's, so the time step is unchanged. Unloading is elastic (Hertz on delta_e), so a
crushed contact keeps a permanent indentation and returns only the elastic energy
8/15 E* sqrt(R*) delta_e^(5/2). The crushed flat sinters into a neck of strength sigma_s:

    F_s = sigma_s pi R* min(delta, delta_p)        (attraction; 0 once the grains part)

which needs sigma_s < p_y (else the neck alone would crush the contact further; checked by
:class:`tiresnow.dem.materials.Material` and :func:`~tiresnow.dem.materials.contact_table`). The
neck pulls in compression too, so a sintered contact carries pi R* (p_y delta - sigma_s delta_p)
on the envelope. The normal dashpot uses S_n = 2 E* sqrt(R* delta_e);
the tangential stiffness and the rolling spring use the geometric contact radius sqrt(R* delta),
which for p_y = 0 is Hertz's. Tests: ``tests/dem/test_plastic.py``.

Cohesion, simplified JKR (LIGGGHTS ``cohesion sjkr``):

    F_c = k A,   A = pi a^2 the area of the overlap circle,   k [J/m^3]
  acting as attraction (subtracted from F_n); it does not enter the Coulomb limit, which uses
  the repulsive part only (adhesion raises the shear strength of a contact).
"""

import math

from ._numba import FASTMATH, njit

ROLLING_NONE = 0
ROLLING_CDT = 1
ROLLING_EPSD = 2
ROLLING_MODELS = {"none": ROLLING_NONE, "cdt": ROLLING_CDT, "epsd": ROLLING_EPSD}

_SQRT_5_6 = math.sqrt(5.0 / 6.0)


@njit(inline="always", fastmath=FASTMATH, cache=True, error_model="numpy")
def surface_velocity(vel, omega, i, lever, nx, ny, nz):
    """Velocity [m/s] of the point of sphere i at ``lever`` [m] along the unit n from its centre:
    v_i + w_i x (lever n)."""
    return (vel[i, 0] + (omega[i, 1] * nz - omega[i, 2] * ny) * lever,
            vel[i, 1] + (omega[i, 2] * nx - omega[i, 0] * nz) * lever,
            vel[i, 2] + (omega[i, 0] * ny - omega[i, 1] * nx) * lever)


HIST_WIDTH = 4  # per-contact history: tangential displacement (3) [m], plastic overlap [m]


@njit(inline="always", cache=True)
def forget_history(hist, rhist, k, rolling_model):
    """Zero contact k's tangential (and EPSD rolling) history and plastic overlap once it has
    opened."""
    if hist[k, 0] != 0.0 or hist[k, 1] != 0.0 or hist[k, 2] != 0.0 or hist[k, 3] != 0.0:
        hist[k, 0] = 0.0
        hist[k, 1] = 0.0
        hist[k, 2] = 0.0
        hist[k, 3] = 0.0
    if rolling_model == ROLLING_EPSD:
        rhist[k, 0] = 0.0
        rhist[k, 1] = 0.0
        rhist[k, 2] = 0.0


@njit(inline="always", fastmath=FASTMATH, cache=True, error_model="numpy")
def rotate_into_plane(x, y, z, nx, ny, nz):
    """Project (x, y, z) onto the plane normal to the unit n and rescale it to its old length:
    how a stored tangential displacement, force or moment follows a contact that rotates."""
    m2 = x * x + y * y + z * z
    if m2 == 0.0:
        return x, y, z
    c = x * nx + y * ny + z * nz
    x -= c * nx
    y -= c * ny
    z -= c * nz
    p2 = x * x + y * y + z * z
    if p2 == 0.0:
        return x, y, z
    s = math.sqrt(m2 / p2)
    return x * s, y * s, z * s


@njit(inline="always", fastmath=FASTMATH, cache=True, error_model="numpy")
def normal_force(delta, sq, vn, r_eff, m_eff, e_eff, beta, k_coh, area, p_y, sig_s, hist, k):
    """The normal part: ``(fn, fn_rep)``, the signed normal force on the pair (repulsion positive,
    the cohesion and a sintered neck subtracted) and its repulsive Hertz + dashpot part, whose
    magnitude bounds the tangential and rolling parts. ``sq`` = sqrt(R* delta); with ``p_y > 0`` the
    pair yields and ``hist[k, 3]`` (its plastic overlap) is updated; ``p_y = 0``: the pair is
    elastic (a material property of the pair, not a model switch)."""
    if p_y > 0.0:
        dp = hist[k, 3]
        de = delta - dp if delta > dp else 0.0
        sqe = math.sqrt(r_eff * de)
        fh = 4.0 / 3.0 * e_eff * sqe * de
        fy = math.pi * p_y * r_eff * delta
        if fh > fy:  # plastic flow: put the elastic overlap back on the envelope
            de = (0.75 * fy / (e_eff * math.sqrt(r_eff))) ** (2.0 / 3.0)
            hist[k, 3] = delta - de
            sqe = math.sqrt(r_eff * de)
            fh = fy
        fn_rep = fh + 2.0 * _SQRT_5_6 * beta * math.sqrt(2.0 * e_eff * sqe * m_eff) * vn
        fn = fn_rep - k_coh * area - sig_s * math.pi * r_eff * min(delta, hist[k, 3])
    else:
        fn_rep = 4.0 / 3.0 * e_eff * sq * delta + 2.0 * _SQRT_5_6 * beta * math.sqrt(2.0 * e_eff * sq * m_eff) * vn
        fn = fn_rep - k_coh * area
    return fn, fn_rep


@njit(inline="always", fastmath=FASTMATH, cache=True, error_model="numpy")
def tangential_force(nx, ny, nz, vx, vy, vz, vn, sq, m_eff, g_eff, beta, mu, afn, dt, hist, k):
    """The tangential part on i: the Mindlin spring on the stored displacement ``hist[k, :3]``
    (rotated into the current tangent plane, incremented, written back), its dashpot, and the
    Coulomb cone ``mu |F_n,rep|`` (``afn``), on which the displacement is scaled and the dashpot off."""
    vtx = vx - vn * nx
    vty = vy - vn * ny
    vtz = vz - vn * nz
    hx, hy, hz = rotate_into_plane(hist[k, 0], hist[k, 1], hist[k, 2], nx, ny, nz)
    hx += vtx * dt
    hy += vty * dt
    hz += vtz * dt
    st = 8.0 * g_eff * sq
    ftx = st * hx
    fty = st * hy
    ftz = st * hz
    fs2 = ftx * ftx + fty * fty + ftz * ftz
    flim = mu * afn
    if fs2 > flim * flim:
        ratio = flim / math.sqrt(fs2)
        hx *= ratio
        hy *= ratio
        hz *= ratio
        ftx *= ratio
        fty *= ratio
        ftz *= ratio
    else:
        gt = -2.0 * _SQRT_5_6 * beta * math.sqrt(st * m_eff)
        ftx += gt * vtx
        fty += gt * vty
        ftz += gt * vtz
    hist[k, 0] = hx
    hist[k, 1] = hy
    hist[k, 2] = hz
    return ftx, fty, ftz


@njit(inline="always", fastmath=FASTMATH, cache=True, error_model="numpy")
def rolling_torque(nx, ny, nz, wx, wy, wz, sq, r_eff, e_eff, mu_r, afn, dt, rhist, k, rolling_model, i_eff, eta_r):
    """The rolling resistance torque on i (``rolling_model``: none, CDT, or EPSD with its spring
    history ``rhist[k]`` and dashpot ratio ``eta_r``), limited to ``mu_r R* |F_n,rep|``."""
    mrx = 0.0
    mry = 0.0
    mrz = 0.0
    if rolling_model != ROLLING_NONE and mu_r > 0.0:
        wn = wx * nx + wy * ny + wz * nz
        wrx = wx - wn * nx
        wry = wy - wn * ny
        wrz = wz - wn * nz
        mlim = mu_r * r_eff * afn
        if rolling_model == ROLLING_CDT:
            wr = math.sqrt(wrx * wrx + wry * wry + wrz * wrz)
            if wr > 0.0:
                c = -mlim / wr
                mrx = c * wrx
                mry = c * wry
                mrz = c * wrz
        else:
            mx, my, mz = rotate_into_plane(rhist[k, 0], rhist[k, 1], rhist[k, 2], nx, ny, nz)
            kr = 2.25 * (4.0 / 3.0 * e_eff * sq) * mu_r * mu_r * r_eff * r_eff
            mx -= kr * wrx * dt
            my -= kr * wry * dt
            mz -= kr * wrz * dt
            mm2 = mx * mx + my * my + mz * mz
            cr = 0.0
            if mm2 > mlim * mlim:
                s = mlim / math.sqrt(mm2)
                mx *= s
                my *= s
                mz *= s
            elif eta_r > 0.0:
                cr = eta_r * 2.0 * math.sqrt(i_eff * kr)
            rhist[k, 0] = mx
            rhist[k, 1] = my
            rhist[k, 2] = mz
            mrx = mx - cr * wrx
            mry = my - cr * wry
            mrz = mz - cr * wrz
    return mrx, mry, mrz


@njit(inline="always", fastmath=FASTMATH, cache=True, error_model="numpy")
def contact_law(nx, ny, nz, delta, r_eff, m_eff, e_eff, g_eff, beta, mu, mu_r, k_coh, area, p_y, sig_s,
                vx, vy, vz, wx, wy, wz, dt, hist, rhist, k, rolling_model, i_eff, eta_r):
    """Force and rolling torque on body i for one contact (see module docstring): the normal
    (:func:`normal_force`), tangential (:func:`tangential_force`) and rolling (:func:`rolling_torque`)
    parts, each bounded by the repulsive normal force.

    Args:
        nx, ny, nz: unit normal from i to j.
        delta: overlap [m] (> 0).
        r_eff, m_eff: R* [m], m* [kg].
        e_eff, g_eff, beta, mu, mu_r, k_coh: pair properties (see ``ContactTable``).
        area: contact area for cohesion [m^2].
        p_y: yield pressure [Pa] (0: elastic, no plastic overlap); sig_s: sintered-neck strength
            [Pa] (acts only on a plastic overlap).
        vx, vy, vz: relative surface velocity v_j(c) - v_i(c) [m/s].
        wx, wy, wz: relative angular velocity w_i - w_j [rad/s].
        dt: time step [s].
        hist: (K, 4) tangential displacement [m] and plastic overlap delta_p [m]; row ``k`` is
            updated in place.
        rhist: (K, 3) rolling torque history [N m] (EPSD only); row ``k`` updated in place.
        rolling_model: ROLLING_NONE, ROLLING_CDT or ROLLING_EPSD.
        i_eff: reduced moment of inertia I* [kg m^2] (EPSD dashpot).
        eta_r: EPSD rolling damping ratio [-].

    Returns:
        (fn_x, fn_y, fn_z, ft_x, ft_y, ft_z, mr_x, mr_y, mr_z): the normal-force part, the
        tangential-force part (both on i) and the rolling torque on i.
    """
    sq = math.sqrt(r_eff * delta)   # geometric contact radius
    vn = vx * nx + vy * ny + vz * nz
    fn, fn_rep = normal_force(delta, sq, vn, r_eff, m_eff, e_eff, beta, k_coh, area, p_y, sig_s, hist, k)
    afn = abs(fn_rep)
    ftx, fty, ftz = tangential_force(nx, ny, nz, vx, vy, vz, vn, sq, m_eff, g_eff, beta, mu, afn, dt, hist, k)
    mrx, mry, mrz = rolling_torque(nx, ny, nz, wx, wy, wz, sq, r_eff, e_eff, mu_r, afn, dt, rhist, k,
                                   rolling_model, i_eff, eta_r)
    return (-fn * nx, -fn * ny, -fn * nz, ftx, fty, ftz, mrx, mry, mrz)


@njit(inline="always", fastmath=FASTMATH, cache=True, error_model="numpy")
def sphere_overlap_area(dist, ri, rj):
    """Area pi a^2 of the circle where two overlapping spheres intersect [m^2].

        a^2 = ri^2 - ((d^2 - rj^2 + ri^2) / (2 d))^2
    """
    x = (dist * dist - rj * rj + ri * ri) / (2.0 * dist)
    a2 = ri * ri - x * x
    return math.pi * a2 if a2 > 0.0 else 0.0


@njit(inline="always", fastmath=FASTMATH, cache=True, error_model="numpy")
def wall_overlap_area(r, delta):
    """Area pi (2 r delta - delta^2) of a sphere's cap cut by a plane [m^2]."""
    return math.pi * delta * (2.0 * r - delta)
