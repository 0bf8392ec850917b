"""Parallel bonds: sintered necks between snow grains (Potyondy & Cundall 2004).

A bond is a cylinder of cement of radius ``rb = radius_ratio * min(r_i, r_j)`` glued between two
spheres at the moment the bed is made. It acts in parallel with the Hertz–Mindlin contact and
carries a normal force, a shear force, a twisting and a bending moment, with area, second moment
and polar moment

    A = pi rb^2,   I = pi rb^4 / 4,   J = pi rb^4 / 2

and normal/shear stiffness per unit area ``kn = E_b / (r_i + r_j)``, ``ks = kn / stiffness_ratio``
[Pa/m] (PFC's convention). With ``d`` the centre distance and ``d0`` its value at bonding,
``n`` the unit normal from i to j, the loads on j are

    F_n = kn A (d0 - d) n                              (total form: no drift)
    F_s <- proj_t(F_s) - ks A v_t dt                   (incremental, rotated with the contact)
    M_t <- (M_t . n) n - ks J w_n dt                   (twist,   w_n = (w_rel . n) n)
    M_b <- proj_t(M_b) - kn I w_b dt                   (bending, w_b = w_rel - w_n)

with ``v_t`` the tangential relative velocity of j's surface at the bond centre and
``w_rel = w_j - w_i``; i receives the opposite loads, plus the moments of the forces about the
two centres. Viscous dashpots of critical-damping ratio ``damping`` act on each component.
The bond breaks, irreversibly, when (Potyondy & Cundall 2004, eq. 12)

    sigma = -|F_n|_signed / A + |M_b| rb / I  >=  tensile_strength     (tension positive)
    tau   = |F_s| / A + |M_t| rb / J          >=  shear_strength

or, with a compressive strength (snow's necks crush; 0 = never, the PFC bond), when

    sigma_c = |F_n|_signed / A + |M_b| rb / I  >=  compressive_strength   (compression positive)

Pressure sintering (:meth:`~tiresnow.dem.Simulation.enable_pressure_sintering`): during a run,
a touching pair without an intact bond whose Hertz mean contact pressure reaches a threshold
(:func:`pressed_pairs`) gets a bond of its own model, glued where the pair is (d0 = d, no load), so
it holds the compaction that formed it and resists what follows.

Storage (B bonds): ``bonds_ij`` (B, 2) int64; ``bonds_par`` (B, 12) = d0, rb, kn, ks,
tensile_strength, shear_strength, damping ratio, then the dashpot coefficients c_n, c_s
[N s/m] and c_b, c_t [N m s] (``2 zeta sqrt(k m*)`` with the pair's reduced mass and moment of
inertia, fixed at bonding), then compressive_strength (0: none); ``bonds_state`` (B, 9) = F_s,
M_t, M_b on j; ``bonds_broken`` (B,) uint8.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._numba import FASTMATH, njit
from .contact import rotate_into_plane, surface_velocity

__all__ = ["BondModel", "find_bond_pairs", "make_bonds", "pressed_pairs"]

MAX_SINTERED = 12  # new bonds a sphere may gather by pressure sintering (its kissing number)

PAR_D0, PAR_RB, PAR_KN, PAR_KS, PAR_SIGMA, PAR_TAU, PAR_ZETA, PAR_CN, PAR_CS, PAR_CB, PAR_CT, PAR_COMP = range(12)
N_PAR = 12


@dataclass(frozen=True)
class BondModel:
    """Parameters of the parallel bond.

    Attributes:
        young_modulus: bond modulus E_b [Pa]; kn = E_b / (r_i + r_j) [Pa/m].
        stiffness_ratio: kn / ks [-].
        radius_ratio: rb / min(r_i, r_j) [-], in (0, 1].
        tensile_strength: sigma_c [Pa].
        shear_strength: tau_c [Pa].
        compressive_strength: sigma_cc [Pa]; 0: the bond never fails in compression.
        damping: critical-damping ratio of the bond dashpots [-], in [0, 1].
        gap_tolerance: pairs whose surface gap is below ``gap_tolerance * min(r_i, r_j)`` at
            bonding time get a bond [-].
    """

    young_modulus: float = 5e6
    stiffness_ratio: float = 2.5
    radius_ratio: float = 0.5
    tensile_strength: float = 1e5
    shear_strength: float = 1e5
    compressive_strength: float = 0.0
    damping: float = 0.2
    gap_tolerance: float = 0.05

    def __post_init__(self):
        rules = {
            "young_modulus": self.young_modulus > 0,
            "stiffness_ratio": self.stiffness_ratio > 0,
            "radius_ratio": 0 < self.radius_ratio <= 1,
            "tensile_strength": self.tensile_strength > 0,
            "shear_strength": self.shear_strength > 0,
            "compressive_strength": self.compressive_strength >= 0,
            "damping": 0 <= self.damping <= 1,
            "gap_tolerance": 0 <= self.gap_tolerance <= 1,
        }
        allowed = {"compressive_strength": ">= 0", "radius_ratio": "in (0, 1]", "damping": "in [0, 1]",
                   "gap_tolerance": "in [0, 1]"}
        for key, ok in rules.items():
            value = getattr(self, key)
            if not (math.isfinite(value) and ok):
                raise ValueError(f"BondModel.{key} must be {allowed.get(key, '> 0')}, got {value!r}")


def _listed_pairs(positions, radii, start, nbr):
    """(rows, cols, gap) of every pair of the neighbour list: gap = |x_j - x_i| - r_i - r_j [m]."""
    rows = np.repeat(np.arange(len(radii)), np.diff(start))
    cols = nbr[: len(rows)]
    gap = np.linalg.norm(positions[cols] - positions[rows], axis=1) - radii[rows] - radii[cols]
    return rows, cols, gap


def find_bond_pairs(positions, radii, gap_tolerance, start, nbr):
    """Pairs (i, j) of the neighbour list whose surface gap < gap_tolerance * min(r_i, r_j)."""
    rows, cols, gap = _listed_pairs(positions, radii, start, nbr)
    keep = gap < gap_tolerance * np.minimum(radii[rows], radii[cols])
    return np.stack([rows[keep], cols[keep]], axis=1).astype(np.int64)


def make_bonds(pairs, positions, radii, inv_mass, inv_inertia, model: BondModel):
    """Bond arrays (ij, par, state, broken) for ``pairs`` at the current ``positions``;
    ``inv_mass``, ``inv_inertia`` (N,) of the spheres (0 for fixed ones) set the dashpots."""
    pairs = np.asarray(pairs, dtype=np.int64).reshape(-1, 2)
    i, j = pairs[:, 0], pairs[:, 1]
    par = np.zeros((len(pairs), N_PAR))
    par[:, PAR_D0] = np.linalg.norm(positions[j] - positions[i], axis=1)
    par[:, PAR_RB] = model.radius_ratio * np.minimum(radii[i], radii[j])
    par[:, PAR_KN] = model.young_modulus / (radii[i] + radii[j])
    par[:, PAR_KS] = par[:, PAR_KN] / model.stiffness_ratio
    par[:, PAR_SIGMA] = model.tensile_strength
    par[:, PAR_TAU] = model.shear_strength
    par[:, PAR_ZETA] = model.damping
    par[:, PAR_COMP] = model.compressive_strength
    rb = par[:, PAR_RB]
    area, inertia = np.pi * rb**2, np.pi * rb**4 / 4
    with np.errstate(divide="ignore"):
        m_eff = 1.0 / (inv_mass[i] + inv_mass[j])
        i_eff = 1.0 / (inv_inertia[i] + inv_inertia[j])
    m_eff[~np.isfinite(m_eff)] = 0.0  # both fixed: the bond never acts
    i_eff[~np.isfinite(i_eff)] = 0.0
    z2 = 2.0 * model.damping
    par[:, PAR_CN] = z2 * np.sqrt(par[:, PAR_KN] * area * m_eff)
    par[:, PAR_CS] = z2 * np.sqrt(par[:, PAR_KS] * area * m_eff)
    par[:, PAR_CB] = z2 * np.sqrt(par[:, PAR_KN] * inertia * i_eff)
    par[:, PAR_CT] = z2 * np.sqrt(par[:, PAR_KS] * 2 * inertia * i_eff)
    return pairs, par, np.zeros((len(pairs), 9)), np.zeros(len(pairs), dtype=np.uint8)


def pressed_pairs(positions, radii, materials_index, e_eff, start, nbr, min_pressure, bonds_ij, bonds_broken):
    """Touching pairs (i < j) of the neighbour list, not joined by an intact bond, whose Hertz
    mean contact pressure has reached ``min_pressure`` [Pa]: pressure sintering.

        p_m = F_n / (pi a^2) = 4 E* / (3 pi) sqrt(delta / R*),   a = sqrt(R* delta)

    (the elastic Hertz estimate; ``e_eff`` is the (M, M) table of E*). A pair whose bond broke may
    sinter again. Returns an (K, 2) int64 array.
    """
    rows, cols, gap = _listed_pairs(positions, radii, start, nbr)
    touching = gap < 0
    rows, cols, delta = rows[touching], cols[touching], -gap[touching]
    ri, rj = radii[rows], radii[cols]
    p_mean = 4.0 * e_eff[materials_index[rows], materials_index[cols]] / (3.0 * math.pi) * np.sqrt(
        delta * (ri + rj) / (ri * rj))
    hot = p_mean >= min_pressure
    if not hot.any():
        return np.zeros((0, 2), dtype=np.int64)
    i, j = np.minimum(rows[hot], cols[hot]), np.maximum(rows[hot], cols[hot])
    n = len(radii)
    bi, bj = bonds_ij[bonds_broken == 0].T
    new = ~np.isin(i * n + j, np.minimum(bi, bj) * n + np.maximum(bi, bj))
    return np.stack([i[new], j[new]], axis=1).astype(np.int64)


def bond_critical_timestep(bonds_ij, bonds_par, masses, radii, sintering: BondModel | None = None):
    """1/omega_max [s] of the stiffest sphere on its bonds (0 bonds: inf).

    Each sphere i is an oscillator on all of its bonds at once (the grains of a sintered bed carry
    up to ~8), translating and rotating:

        omega_t^2 = sum_b kn_b A_b / m_i
        omega_r^2 = sum_b (kn_b I_b + ks_b A_b r_i^2) / I_i,   I_i = 2/5 m_i r_i^2

    (the shear spring acts at the lever r_i and dominates the rotation). Velocity Verlet is stable
    for omega dt < 2; tiresnow's limit is dt <= 1/omega_max (a factor 2 of margin). A per-bond
    estimate is not enough: it let a bonded bed at dt = 0.2 T_R vibrate ("boil") and creep under a
    plate, which a smaller dt removed (measured, see docs/performance.md).

    ``sintering``: the model of bonds that may still form during the run (pressure sintering);
    every sphere is then charged ``MAX_SINTERED`` more of them, each to the smallest sphere (the
    stiffest such bond), on top of the bonds it has: a bound that holds whatever forms later.
    """
    n = len(masses)
    if n == 0 or (len(bonds_ij) == 0 and sintering is None):
        return math.inf
    rb = bonds_par[:, PAR_RB]
    kn, ks = bonds_par[:, PAR_KN], bonds_par[:, PAR_KS]
    area, inertia = math.pi * rb**2, math.pi * rb**4 / 4
    k_t = np.zeros(n)
    k_r = np.zeros(n)
    for side in (0, 1):
        idx = bonds_ij[:, side]
        np.add.at(k_t, idx, kn * area)
        np.add.at(k_r, idx, kn * inertia + ks * area * radii[idx] ** 2)
    if sintering is not None:
        r_min = float(radii.min())
        kn = sintering.young_modulus / (radii + r_min)
        rb = sintering.radius_ratio * np.minimum(radii, r_min)
        area = math.pi * rb**2
        k_t = k_t + MAX_SINTERED * kn * area
        k_r = k_r + MAX_SINTERED * (kn * math.pi * rb**4 / 4 + kn / sintering.stiffness_ratio * area * radii**2)
    omega2 = np.maximum(k_t / masses, k_r / (0.4 * masses * radii**2))
    return float(1.0 / math.sqrt(omega2.max())) if omega2.max() > 0 else math.inf


@njit(inline="always", fastmath=FASTMATH, cache=True, error_model="numpy")
def bond_load(k, nx, ny, nz, d, vx, vy, vz, wx, wy, wz, bonds_par, bonds_state, bonds_broken, dt):
    """Bond ``k``'s force and moment on j, ``(broke, fx, fy, fz, mx, my, mz)``, from the pair's
    geometry (unit normal n from i to j, centre distance d) and relative motion (v: velocity of
    j's surface w.r.t. i's at the bond centre; w = w_j - w_i); updates the bond's state, or marks
    it broken (then the loads are zero). The caller applies -F, -M to i and the moments of the
    forces about both centres (levers +li n for i, -lj n for j)."""
    d0 = bonds_par[k, PAR_D0]
    rb = bonds_par[k, PAR_RB]
    kn = bonds_par[k, PAR_KN]
    ks = bonds_par[k, PAR_KS]
    area = math.pi * rb * rb
    inertia = 0.25 * math.pi * rb * rb * rb * rb
    polar = 2.0 * inertia
    vn = vx * nx + vy * ny + vz * nz
    vtx = vx - vn * nx
    vty = vy - vn * ny
    vtz = vz - vn * nz
    wn = wx * nx + wy * ny + wz * nz
    wbx = wx - wn * nx
    wby = wy - wn * ny
    wbz = wz - wn * nz
    st = bonds_state[k]
    # shear force: rotate into the tangent plane keeping its magnitude, then increment
    sx, sy, sz = rotate_into_plane(st[0], st[1], st[2], nx, ny, nz)
    sx -= ks * area * vtx * dt
    sy -= ks * area * vty * dt
    sz -= ks * area * vtz * dt
    # twist moment: keep along n
    mt = st[3] * nx + st[4] * ny + st[5] * nz - ks * polar * wn * dt
    # bending moment: rotate into the tangent plane, then increment
    bx, by, bz = rotate_into_plane(st[6], st[7], st[8], nx, ny, nz)
    bx -= kn * inertia * wbx * dt
    by -= kn * inertia * wby * dt
    bz -= kn * inertia * wbz * dt
    fn = kn * area * (d0 - d)
    bend = math.sqrt(bx * bx + by * by + bz * bz) * rb / inertia
    sigma = -fn / area + bend
    tau = math.sqrt(sx * sx + sy * sy + sz * sz) / area + abs(mt) * rb / polar
    comp = bonds_par[k, PAR_COMP]
    if sigma >= bonds_par[k, PAR_SIGMA] or tau >= bonds_par[k, PAR_TAU] or (comp > 0.0 and fn / area + bend >= comp):
        bonds_broken[k] = 1
        return 1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    st[0] = sx
    st[1] = sy
    st[2] = sz
    st[3] = mt * nx
    st[4] = mt * ny
    st[5] = mt * nz
    st[6] = bx
    st[7] = by
    st[8] = bz
    # dashpots (critical-damping ratio zeta on the axial, shear, twist and bending oscillators)
    cn = bonds_par[k, PAR_CN]
    cs = bonds_par[k, PAR_CS]
    cb = bonds_par[k, PAR_CB]
    ct = bonds_par[k, PAR_CT]
    fnt = fn - cn * vn
    return (0, fnt * nx + sx - cs * vtx, fnt * ny + sy - cs * vty, fnt * nz + sz - cs * vtz,
            mt * nx - ct * wn * nx + bx - cb * wbx, mt * ny - ct * wn * ny + by - cb * wby,
            mt * nz - ct * wn * nz + bz - cb * wbz)


@njit(inline="always", fastmath=FASTMATH, cache=True, error_model="numpy")
def bond_force(k, pos, vel, omega, radius, inv_mass, bonds_ij, bonds_par, bonds_state,
               bonds_broken, dt, fb, tb):
    """Add bond ``k``'s loads to the force/torque buffers ``fb, tb``; return 1 if it broke.
    (The force loop evaluates a bond where it visits its pair; this is for the bonds whose pair
    is not in the neighbour list, see :func:`map_bonds`.)"""
    i = bonds_ij[k, 0]
    j = bonds_ij[k, 1]
    if inv_mass[i] + inv_mass[j] == 0.0:
        return 0
    ri = radius[i]
    rj = radius[j]
    dx = pos[j, 0] - pos[i, 0]
    dy = pos[j, 1] - pos[i, 1]
    dz = pos[j, 2] - pos[i, 2]
    d = math.sqrt(dx * dx + dy * dy + dz * dz)
    nx = dx / d
    ny = dy / d
    nz = dz / d
    li = ri + 0.5 * (d - ri - rj)      # bond centre distance from i's and j's centres
    lj = d - li
    # relative velocity of j's surface w.r.t. i's at the bond centre
    vix, viy, viz = surface_velocity(vel, omega, i, li, nx, ny, nz)
    vjx, vjy, vjz = surface_velocity(vel, omega, j, -lj, nx, ny, nz)
    broke, fjx, fjy, fjz, mjx, mjy, mjz = bond_load(
        k, nx, ny, nz, d, vjx - vix, vjy - viy, vjz - viz, omega[j, 0] - omega[i, 0], omega[j, 1] - omega[i, 1],
        omega[j, 2] - omega[i, 2], bonds_par, bonds_state, bonds_broken, dt)
    if broke:
        return 1
    fb[j, 0] += fjx
    fb[j, 1] += fjy
    fb[j, 2] += fjz
    fb[i, 0] -= fjx
    fb[i, 1] -= fjy
    fb[i, 2] -= fjz
    # moments of the forces: j's lever is -lj n, i's lever is +li n (force -F_j)
    cx = ny * fjz - nz * fjy
    cy = nz * fjx - nx * fjz
    cz = nx * fjy - ny * fjx
    tb[j, 0] += -lj * cx + mjx
    tb[j, 1] += -lj * cy + mjy
    tb[j, 2] += -lj * cz + mjz
    tb[i, 0] += -li * cx - mjx
    tb[i, 1] += -li * cy - mjy
    tb[i, 2] += -li * cz - mjz
    return 0


@njit(cache=True)
def map_bonds(start, nbr, bonds_ij, bonds_broken):
    """Where each intact bond's pair sits in the half neighbour list: ``pair_bond`` (K,) int32,
    the bond index of list entry k or -1, and ``orphans``, the intact bonds whose pair (i < j
    stored as such) is not listed (a bond stretched beyond the list's cutoff, or one stored as
    i > j): the force loop evaluates the first where it visits the pair, the second on their own."""
    pair_bond = np.full(nbr.shape[0], -1, dtype=np.int32)
    orphan = np.zeros(bonds_ij.shape[0], dtype=np.bool_)
    n = start.shape[0] - 1
    for b in range(bonds_ij.shape[0]):
        if bonds_broken[b]:
            continue
        i = bonds_ij[b, 0]
        j = bonds_ij[b, 1]
        found = False
        if i < j and i < n:
            for k in range(start[i], start[i + 1]):
                if nbr[k] == j:
                    if pair_bond[k] < 0:  # a second intact bond on the same pair goes on its own
                        pair_bond[k] = b
                        found = True
                    break
        if not found:
            orphan[b] = True
    return pair_bond, np.nonzero(orphan)[0]
