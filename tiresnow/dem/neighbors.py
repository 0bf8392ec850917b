"""Neighbour search: a cell grid feeding Verlet lists with a skin, history carried across rebuilds.

Two lists are kept in CSR form (``start[i]:start[i+1]`` indexes particle i's entries):

* the **pair list**: every j > i with |x_i - x_j| < r_i + r_j + skin (no pair of two mirror images);
* the **wall list**: every plane or rigid body whose surface is closer than r_i + skin (planes)
  or r_i + body_skin (bodies) to particle i.

Both are valid until a contact could appear that is not listed, i.e. until (see
:func:`needs_rebuild`)

    2 max_i |x_i - x_i^build| > skin                      (pairs; the classical half-skin rule)
    max_i |x_i - x_i^build| + max_b s_b > body_skin        (bodies; s_b the largest displacement
                                                           of any point of body b's surface)

At a rebuild the contact history of every pair (tangential displacement, plastic overlap,
rolling torque) that is still listed is copied from the old list into the new one by searching
particle i's old row, so no contact forgets its history (tested in ``tests/dem/test_neighbors.py``).
"""

import numpy as np

from ._numba import FASTMATH, njit, prange
from .contact import HIST_WIDTH
from .geometry import plane_distance, rounded_cylinder_distance


@njit(cache=True)
def _bin_particles(pos, cell_size):
    """Counting-sort particles into a cubic grid over their bounding box."""
    n = pos.shape[0]
    lo = np.empty(3)
    dims = np.empty(3, dtype=np.int64)
    for c in range(3):
        lo[c] = pos[:, c].min()
        hi = pos[:, c].max()
        dims[c] = max(1, int((hi - lo[c]) / cell_size) + 1)
    cell = np.empty(n, dtype=np.int64)
    for i in range(n):
        cx = min(int((pos[i, 0] - lo[0]) / cell_size), dims[0] - 1)
        cy = min(int((pos[i, 1] - lo[1]) / cell_size), dims[1] - 1)
        cz = min(int((pos[i, 2] - lo[2]) / cell_size), dims[2] - 1)
        cell[i] = (cz * dims[1] + cy) * dims[0] + cx
    ncell = dims[0] * dims[1] * dims[2]
    cstart = np.zeros(ncell + 1, dtype=np.int64)
    for i in range(n):
        cstart[cell[i] + 1] += 1
    for c in range(ncell):
        cstart[c + 1] += cstart[c]
    fill = cstart[:-1].copy()
    members = np.empty(n, dtype=np.int64)
    for i in range(n):
        members[fill[cell[i]]] = i
        fill[cell[i]] += 1
    return lo, dims, cstart, members


MAX_CELLS_PER_PARTICLE = 64


@njit(cache=True)
def _cell_size(pos, cutoff):
    """The grid's cell size: the cutoff, doubled until the grid over the particles' bounding box
    has at most 64 cells per particle (+ 4096). Only a particle far from all others (a free flight
    in an unbounded domain) triggers it; any cell size >= the cutoff finds every pair."""
    n = pos.shape[0]
    ext = np.empty(3)
    for c in range(3):
        ext[c] = pos[:, c].max() - pos[:, c].min()
    size = cutoff
    while (ext[0] / size + 1.0) * (ext[1] / size + 1.0) * (ext[2] / size + 1.0) > MAX_CELLS_PER_PARTICLE * n + 4096:
        size *= 2.0
    return size


@njit(inline="always", cache=True)
def _carry_history(i, key, k, old_start, old_ids, old_hist, old_rhist, hist, rhist, copy_rolling):
    """Copy the history of particle i's old entry for ``key`` (a neighbour or wall id), if it
    had one, into new entry k."""
    for ko in range(old_start[i], old_start[i + 1]):
        if old_ids[ko] == key:
            hist[k, 0] = old_hist[ko, 0]
            hist[k, 1] = old_hist[ko, 1]
            hist[k, 2] = old_hist[ko, 2]
            hist[k, 3] = old_hist[ko, 3]
            if copy_rolling:
                rhist[k, 0] = old_rhist[ko, 0]
                rhist[k, 1] = old_rhist[ko, 1]
                rhist[k, 2] = old_rhist[ko, 2]
            return


@njit(fastmath=FASTMATH, cache=True, parallel=True, error_model="numpy")
def build_pair_list(pos, radius, skin, rolling, n_real, old_start, old_nbr, old_hist, old_rhist):
    """Half Verlet list (j > i) within r_i + r_j + skin, histories transferred from the old list.
    Spheres from ``n_real`` on are mirror images (:mod:`tiresnow.dem.mirror`): no pair of two
    images is listed (their rows are empty).

    Returns ``(start, nbr, hist, rhist)``; ``rhist`` has one row per entry when ``rolling``
    (the EPSD law keeps a rolling-torque history), else a single unused row.
    """
    n = pos.shape[0]
    rmax = radius.max()
    cell_size = _cell_size(pos, 2.0 * rmax + skin)
    lo, dims, cstart, members = _bin_particles(pos, cell_size)
    counts = np.zeros(n + 1, dtype=np.int64)
    for i in prange(n_real):
        counts[i + 1] = _scan(i, pos, radius, skin, lo, dims, cell_size, cstart, members,
                              counts, False, 0, old_start, old_nbr, old_hist, old_rhist,
                              old_nbr, old_hist, old_rhist)
    start = np.cumsum(counts)
    total = start[n]
    nbr = np.empty(total, dtype=np.int32)
    hist = np.zeros((total, HIST_WIDTH))
    rhist = np.zeros((total if rolling else 1, 3))
    for i in prange(n_real):
        _scan(i, pos, radius, skin, lo, dims, cell_size, cstart, members, counts, True, start[i],
              old_start, old_nbr, old_hist, old_rhist, nbr, hist, rhist)
    return start, nbr, hist, rhist


@njit(inline="always", fastmath=FASTMATH, cache=True, error_model="numpy")
def _scan(i, pos, radius, skin, lo, dims, cell_size, cstart, members, counts, write, offset,
          old_start, old_nbr, old_hist, old_rhist, nbr, hist, rhist):
    """Count (or write, with history transfer) the neighbours j > i of particle i."""
    xi = pos[i, 0]
    yi = pos[i, 1]
    zi = pos[i, 2]
    ri = radius[i]
    cx = min(int((xi - lo[0]) / cell_size), dims[0] - 1)
    cy = min(int((yi - lo[1]) / cell_size), dims[1] - 1)
    cz = min(int((zi - lo[2]) / cell_size), dims[2] - 1)
    m = 0
    have_old = old_start.shape[0] == pos.shape[0] + 1
    copy_rolling = rhist.shape[0] == nbr.shape[0] and old_rhist.shape[0] == old_nbr.shape[0]
    for gz in range(max(cz - 1, 0), min(cz + 2, dims[2])):
        for gy in range(max(cy - 1, 0), min(cy + 2, dims[1])):
            for gx in range(max(cx - 1, 0), min(cx + 2, dims[0])):
                c = (gz * dims[1] + gy) * dims[0] + gx
                for q in range(cstart[c], cstart[c + 1]):
                    j = members[q]
                    if j <= i:
                        continue
                    dx = pos[j, 0] - xi
                    dy = pos[j, 1] - yi
                    dz = pos[j, 2] - zi
                    cut = ri + radius[j] + skin
                    if dx * dx + dy * dy + dz * dz < cut * cut:
                        if write:
                            k = offset + m
                            nbr[k] = j
                            if have_old:
                                _carry_history(i, j, k, old_start, old_nbr, old_hist, old_rhist, hist, rhist,
                                               copy_rolling)
                        m += 1
    return m


@njit(fastmath=FASTMATH, cache=True, parallel=True, error_model="numpy")
def build_wall_list(pos, radius, skin, body_skin, rolling, n_real, p_point, p_normal, b_pos, b_axis, b_geom,
                    old_start, old_wid, old_hist, old_rhist):
    """Wall list (planes then bodies) with history transfer; returns ``(start, wid, hist, rhist)``.
    Mirror images (spheres from ``n_real`` on) meet no wall or body (their rows are empty)."""
    n = pos.shape[0]
    n_planes = p_point.shape[0]
    n_walls = n_planes + b_pos.shape[0]
    counts = np.zeros(n + 1, dtype=np.int64)
    for i in prange(n_real):
        m = 0
        for w in range(n_walls):
            if _wall_near(i, w, pos, radius, skin, body_skin, p_point, p_normal, b_pos, b_axis, b_geom):
                m += 1
        counts[i + 1] = m
    start = np.cumsum(counts)
    total = start[n]
    wid = np.empty(total, dtype=np.int32)
    hist = np.zeros((total, HIST_WIDTH))
    rhist = np.zeros((total if rolling else 1, 3))
    have_old = old_start.shape[0] == n + 1
    copy_rolling = rolling and old_rhist.shape[0] == old_wid.shape[0]
    for i in prange(n_real):
        k = start[i]
        for w in range(n_walls):
            if _wall_near(i, w, pos, radius, skin, body_skin, p_point, p_normal, b_pos, b_axis, b_geom):
                wid[k] = w
                if have_old:
                    _carry_history(i, w, k, old_start, old_wid, old_hist, old_rhist, hist, rhist, copy_rolling)
                k += 1
    return start, wid, hist, rhist


@njit(inline="always", fastmath=FASTMATH, cache=True, error_model="numpy")
def _wall_near(i, w, pos, radius, skin, body_skin, p_point, p_normal, b_pos, b_axis, b_geom):
    n_planes = p_point.shape[0]
    x = pos[i, 0]
    y = pos[i, 1]
    z = pos[i, 2]
    if w < n_planes:
        d = plane_distance(x, y, z, p_point[w, 0], p_point[w, 1], p_point[w, 2],
                           p_normal[w, 0], p_normal[w, 1], p_normal[w, 2])
        return d < radius[i] + skin
    b = w - n_planes
    d, ux, uy, uz = rounded_cylinder_distance(x, y, z, b_pos[b, 0], b_pos[b, 1], b_pos[b, 2],
                                              b_axis[b, 0], b_axis[b, 1], b_axis[b, 2],
                                              b_geom[b, 0], b_geom[b, 1], b_geom[b, 2])
    return d < radius[i] + body_skin


def empty_lists():
    """Placeholder 'old' lists ``(start, ids, hist, rhist)`` for a first build (no history)."""
    return (np.zeros(1, dtype=np.int64), np.zeros(0, dtype=np.int32), np.zeros((0, HIST_WIDTH)),
            np.zeros((0, 3)))


def pad_start(start, n):
    """Extend CSR offsets to ``n`` rows (new particles get empty rows), keeping old histories."""
    if len(start) >= n + 1:
        return start
    return np.concatenate([start, np.full(n + 1 - len(start), start[-1], dtype=start.dtype)])
