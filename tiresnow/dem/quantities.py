"""Measurements on a :class:`~tiresnow.dem.simulation.Simulation` (energies, packing).

With mirror planes (:mod:`tiresnow.dem.mirror`) they are of the simulated part of the symmetric
domain: the real spheres, and half of each pair with an image (the other half is its mirror pair's),
so that the whole domain's value is the simulated one times the number of parts."""

import math

import numpy as np

from ._numba import njit

__all__ = ["kinetic_energy", "potential_energy", "hertz_energy", "total_energy", "packing_fraction"]


def kinetic_energy(sim):
    """Translational + rotational kinetic energy of the free spheres [J]:
    sum 1/2 m v^2 + 1/2 (2/5 m r^2) w^2."""
    free = _free(sim)
    m = sim.masses[free]
    inertia = 0.4 * m * sim.radii[free] ** 2
    return float(0.5 * (m * (sim.velocities[free] ** 2).sum(1)).sum()
                 + 0.5 * (inertia * (sim.angular_velocities[free] ** 2).sum(1)).sum())


def _free(sim):
    """The free real spheres (not fixed, not mirror images)."""
    free = ~sim.fixed
    free[sim.n_real:] = False
    return free


def potential_energy(sim):
    """Gravitational potential energy -sum m g . x of the free spheres [J]."""
    free = _free(sim)
    return float(-(sim.masses[free] * (sim.positions[free] @ sim.gravity)).sum())


@njit(cache=True)
def _hertz_pairs(pos, radius, material, e_eff, start, nbr, n_real):
    e = 0.0
    for i in range(pos.shape[0]):
        for k in range(start[i], start[i + 1]):
            j = nbr[k]
            d = math.sqrt(((pos[j] - pos[i]) ** 2).sum())
            delta = radius[i] + radius[j] - d
            if delta > 0.0:
                r_eff = radius[i] * radius[j] / (radius[i] + radius[j])
                w = 0.5 if j >= n_real else 1.0  # a pair with an image: half of it is its mirror pair's
                e += w * 8.0 / 15.0 * e_eff[material[i], material[j]] * math.sqrt(r_eff) * delta**2.5
    return e


def hertz_energy(sim):
    """Elastic energy stored in the Hertz normal springs, 8/15 E* sqrt(R*) delta^(5/2) per
    sphere pair and per sphere-plane contact [J] (tangential springs and bodies excluded)."""
    sim._ensure_lists()
    start, nbr = sim._lists[0], sim._lists[1]
    e = _hertz_pairs(sim.positions, sim.radii, sim.materials_index, sim.table.e_eff, start, nbr, sim.n_real)
    for w in range(len(sim._p_mat)):
        d = (sim.positions - sim._p_point[w]) @ sim._p_normal[w]
        delta = sim.radii - d
        hit = delta > 0
        hit[sim.n_real:] = False  # images meet no wall
        ee = sim.table.e_eff[sim.materials_index[hit], sim._p_mat[w]]
        e += float((8.0 / 15.0 * ee * np.sqrt(sim.radii[hit]) * delta[hit] ** 2.5).sum())
    return float(e)


def total_energy(sim):
    """Kinetic + gravitational + Hertz elastic energy [J]."""
    return kinetic_energy(sim) + potential_energy(sim) + hertz_energy(sim)


def packing_fraction(sim, lo, hi):
    """Solid volume fraction of the box ``lo..hi`` [-], counting the spheres whose centres lie in it
    (exact for boxes much larger than a grain)."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    x = sim.positions[: sim.n_real]
    inside = np.all((x >= lo) & (x <= hi), axis=1)
    return float((4.0 / 3.0 * np.pi * sim.radii[: sim.n_real][inside] ** 3).sum() / np.prod(hi - lo))
