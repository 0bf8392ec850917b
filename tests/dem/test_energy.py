"""Energy: conservation without dissipation, and no growth with friction and damping."""

import numpy as np
import pytest

import tiresnow.dem as dem
from tiresnow.dem.quantities import hertz_energy, kinetic_energy, total_energy


def test_frictionless_elastic_bouncing_conserves_energy():
    """Spheres bouncing on a floor and on each other, e = 1, mu = 0: drift < 0.1 % over > 20 impacts.

    Drift is read between impacts (no contact open): velocity Verlet is symplectic, so inside a
    contact the sampled energy fluctuates by O(dt^2) but does not accumulate. Each impact's
    onset between two steps costs O(dt^2) of energy at random sign: at dt = 0.1 T_R the worst
    excursion measured is 2.4e-4 of E; at the default 0.2 T_R it is 1.2e-3 (so this test uses 0.1).
    """
    m = dem.Material(young_modulus=1e7, restitution=1.0, friction=0.0, rolling_friction=0.0)
    sim = dem.Simulation([m], rolling_model="none", domain=((-1, -1, -1), (1, 1, 1)), dt_fraction=0.1)
    sim.add_spheres([[0, 0, 0.02], [0.0, 0.0, 0.045], [0.03, 0.0, 0.02]], 0.005)
    sim.add_plane((0, 0, 0), (0, 0, 1))
    e0 = total_energy(sim)
    impacts = 0
    energies = []

    def probe(s):
        if hertz_energy(s) == 0.0:
            energies.append(total_energy(s))

    sim.add_observer(probe, every=50)
    last_vz = sim.velocities[:, 2].copy()
    for _ in range(40):
        sim.run(0.02)
        impacts += int(((last_vz < 0) & (sim.velocities[:, 2] > 0)).sum())
        last_vz = sim.velocities[:, 2].copy()
    assert impacts >= 20 and len(energies) > 100
    assert max(abs(np.asarray(energies) - e0)) / e0 < 1e-3


def test_damped_frictional_pile_never_gains_energy():
    """A heap of frictional, damped, cohesive, rolling-resisted spheres settling on a floor:
    E(t) never rises (a wrong sign in a tangential or rolling dashpot would make it grow), and the
    heap does settle: after 0.1 s its kinetic energy is under 2 % of the initial (measured 0.8 %
    for both rolling models; with the dashpots gone, friction alone leaves 6-8 %)."""
    m = dem.Material(young_modulus=1e7, restitution=0.5, friction=0.5, rolling_friction=0.1,
                     cohesion_energy_density=2e4)
    rng = np.random.default_rng(1)
    g = np.stack(np.meshgrid(*(np.arange(5),) * 3, indexing="ij"), -1).reshape(-1, 3)
    pos = (g + 0.5) * 0.0105 + rng.normal(0, 5e-4, g.shape)
    pos[:, 2] += 0.005
    vel = rng.normal(0, 0.3, pos.shape)
    for model in ("cdt", "epsd"):
        sim = dem.Simulation([m], rolling_model=model, domain=((-1, -1, -1), (1, 1, 1)))
        sim.add_spheres(pos, 0.005, velocities=vel)
        for p, n in (((0, 0, 0), (0, 0, 1)), ((0, 0, 0), (1, 0, 0)), ((0.0525, 0, 0), (-1, 0, 0)),
                     ((0, 0, 0), (0, 1, 0)), ((0, 0.0525, 0), (0, -1, 0))):
            sim.add_plane(p, n)
        energies, kinetic = [], []

        def probe(s):
            energies.append(total_energy(s))
            kinetic.append(kinetic_energy(s))

        sim.add_observer(probe, every=20)
        sim.run(0.1)
        e = np.asarray(energies)
        rises = np.diff(e)
        # sampling the Hertz energy at discrete steps is accurate to ~1e-4 of the scale
        assert rises.max() < 1e-3 * (e[0] - e[-1]), model
        # the dashpots dissipate: never rising is not enough (energy kept by undamped contacts
        # does not rise either); 2 % lies between 0.8 % (damped) and 6-8 % (beta = 0)
        assert kinetic[-1] < 0.02 * kinetic[0], (model, kinetic[-1] / kinetic[0])
