"""Verlet lists: contact history survives rebuilds; lists are complete."""

import numpy as np
import pytest

import tiresnow.dem as dem


def _loaded_sphere_on_fixed_bed(skin, yield_pressure=0.0):
    """A sphere resting on a fixed sphere and a floor, pushed sideways by a load below the
    Coulomb limit: it must hold still on its tangential springs (history!). With a yield
    pressure its contacts also rest on their plastic overlaps (more history)."""
    m = dem.Material(young_modulus=1e7, restitution=0.3, friction=0.5, rolling_friction=0.2,
                     yield_pressure=yield_pressure)
    sim = dem.Simulation([m], rolling_model="epsd", skin=skin, domain=((-1, -1, -1), (1, 1, 1)))
    r = 0.005
    sim.add_spheres([[0, 0, r], [0.0085, 0, 0.01]], r, fixed=[True, False])
    sim.add_plane((0, 0, 0), (0, 0, 1))
    sim.run(0.05)
    sim.external_forces[1, 1] = 0.2 * 0.5 * sim.masses[1] * 9.81
    sim.run(0.2)
    return sim


@pytest.mark.parametrize("yield_pressure", [0.0, 3e4])
def test_history_survives_frequent_rebuilds(yield_pressure):
    coarse = _loaded_sphere_on_fixed_bed(skin=2e-3, yield_pressure=yield_pressure)
    fine = _loaded_sphere_on_fixed_bed(skin=1e-9, yield_pressure=yield_pressure)  # rebuilds ~every step
    if yield_pressure:
        # the floor contact has yielded (3e4 Pa; the grain slid off the fixed one): were its plastic
        # overlap lost at a rebuild, Hertz on the whole overlap would throw the grain up
        assert (fine._lists[6][:, 3] > 1e-5).any()
    assert fine.n_rebuilds > 20 * coarse.n_rebuilds
    # no creep: history kept, the sphere rests on its springs
    assert abs(fine.velocities[1]).max() < 1e-5
    np.testing.assert_allclose(fine.positions, coarse.positions, rtol=0, atol=1e-9)
    np.testing.assert_allclose(fine.angular_velocities, coarse.angular_velocities, atol=1e-6)


def test_pair_list_is_complete_against_brute_force():
    rng = np.random.default_rng(3)
    pos = rng.random((400, 3)) * 0.1
    radii = rng.uniform(0.003, 0.005, 400)
    sim = dem.Simulation([dem.Material()], skin=1e-3)
    sim.add_spheres(pos, radii)
    sim._ensure_lists()
    start, nbr = sim._lists[0], sim._lists[1]
    listed = {(i, int(j)) for i in range(400) for j in nbr[start[i]:start[i + 1]]}
    d = np.linalg.norm(pos[:, None] - pos[None], axis=-1)
    cut = radii[:, None] + radii[None] + 1e-3
    brute = {(i, j) for i in range(400) for j in range(i + 1, 400) if d[i, j] < cut[i, j]}
    assert listed == brute
