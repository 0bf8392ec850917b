"""SJKR cohesion against its static balance, and the limit beyond which the engine refuses it.

At rest without gravity a cohesive contact sits where the Hertz repulsion balances the attraction:

    4/3 E* sqrt(R*) delta^(3/2) = k A(delta)

with A the exact overlap area (the intersection circle of two spheres, the cap of a sphere cut
by a plane). A wrong area, sign or factor in the kernel moves the rest overlap off this root.
"""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

import tiresnow.dem as dem
from tiresnow.dem.materials import MAX_COHESIVE_OVERLAP, cohesive_overlap, contact_table

K = 1.5e5  # J/m^3, inside the validity limit for these grains (delta_c/R* ~ 0.017)
SNOW = dem.Material(young_modulus=1e7, poisson_ratio=0.3, density=600.0, restitution=0.2,
                    friction=0.5, rolling_friction=0.0, cohesion_energy_density=K)
R = 0.005


def _settle(sim):
    sim.run(0.3)
    assert np.abs(sim.velocities).max() < 1e-6  # at rest
    return sim


def test_two_spheres_rest_where_hertz_balances_the_cohesive_pull():
    e_eff = contact_table([SNOW]).e_eff[0, 0]
    r_eff = R / 2

    def balance(d):  # area of the intersection circle of two equal spheres at overlap d
        return 4 / 3 * e_eff * math.sqrt(r_eff) * d**1.5 - K * math.pi * (R * d - d * d / 4)

    expected = brentq(balance, 1e-9, 0.5 * R)
    sim = dem.Simulation([SNOW], gravity=(0, 0, 0), domain=((-0.1,) * 3, (0.1,) * 3), background_damping=20.0)
    sim.add_spheres(np.array([[0.0, 0, 0], [2 * R - 1e-6, 0, 0]]), np.full(2, R))
    _settle(sim)
    overlap = 2 * R - np.linalg.norm(sim.positions[1] - sim.positions[0])
    assert overlap == pytest.approx(expected, rel=0.01)
    assert expected / r_eff == pytest.approx(cohesive_overlap(K, e_eff), rel=0.05)  # the small-overlap estimate


def test_sphere_rests_on_a_plane_where_hertz_balances_the_cohesive_pull():
    e_eff = contact_table([SNOW]).e_eff[0, 0]

    def balance(d):  # cap of a sphere cut by the plane; R* = R
        return 4 / 3 * e_eff * math.sqrt(R) * d**1.5 - K * math.pi * d * (2 * R - d)

    expected = brentq(balance, 1e-9, 0.5 * R)
    sim = dem.Simulation([SNOW], gravity=(0, 0, 0), domain=((-0.1,) * 3, (0.1,) * 3), background_damping=20.0)
    sim.add_spheres(np.array([[0.0, 0, R - 1e-6]]), np.full(1, R))
    sim.add_plane((0, 0, 0), (0, 0, 1), 0)
    _settle(sim)
    assert R - sim.positions[0, 2] == pytest.approx(expected, rel=0.01)


def test_cohesion_that_would_squash_the_contact_is_refused_with_its_bound():
    e_eff = contact_table([SNOW]).e_eff[0, 0]
    k_max = 2 * e_eff * math.sqrt(MAX_COHESIVE_OVERLAP) / (3 * math.pi)
    contact_table([dem.Material(young_modulus=1e7, cohesion_energy_density=0.99 * k_max)])
    with pytest.raises(ValueError, match=r"keep it <= 2\.61e\+05 J/m\^3"):
        contact_table([dem.Material(young_modulus=1e7, cohesion_energy_density=1e6)])
    with pytest.raises(ValueError, match="pair \\(0, 1\\)"):  # a pair value is checked too
        contact_table([SNOW, SNOW], {(0, 1): {"cohesion_energy_density": 1e6}})
