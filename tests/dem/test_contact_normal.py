"""Hertz normal impact and restitution against theory (Chung & Ooi 2011 benchmark tests 1-2)."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

import tiresnow.dem as dem

GLASS = dem.Material(young_modulus=4.8e10, poisson_ratio=0.2, density=2800.0, restitution=1.0,
                     friction=0.0, rolling_friction=0.0)
RIGID = dem.Material(young_modulus=1e20, poisson_ratio=0.2, density=2800.0, restitution=1.0,
                     friction=0.0, rolling_friction=0.0)


def hertz_theory(e_eff, r_eff, m_eff, v):
    """Elastic Hertz impact at relative speed v (Johnson 1985, §11.4):

        delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5)
        F_max     = 4/3 E* sqrt(R*) delta_max^(3/2)
        t_c       = 2 (delta_max / v) * int_0^1 dx / sqrt(1 - x^(5/2))   (= 2.9432 delta_max / v)
    """
    dmax = (15 * m_eff * v**2 / (16 * e_eff * math.sqrt(r_eff))) ** 0.4
    fmax = 4 / 3 * e_eff * math.sqrt(r_eff) * dmax**1.5
    tc = 2 * dmax / v * quad(lambda x: 1 / math.sqrt(1 - x**2.5), 0, 1)[0]
    return dmax, fmax, tc


def _impact(sim, overlap_fn, force_fn, n_steps):
    t, d, f = [], [], []

    def probe(s):
        t.append(s.time)
        d.append(overlap_fn(s))
        f.append(force_fn(s))

    sim.add_observer(probe, every=1)
    sim.run_steps(n_steps)
    t, d, f = map(np.asarray, (t, d, f))
    touching = d > 0
    duration = touching.sum() * sim.dt
    return duration, d.max(), f.max()


def test_sphere_sphere_elastic_impact_matches_hertz():
    r, v = 0.01, 10.0
    # dt_fraction 0.002: ~1500 steps per contact, so the sampled duration is resolved to < 0.1 %
    sim = dem.Simulation([GLASS], gravity=(0, 0, 0), rolling_model="none", dt_fraction=0.002)
    sim.add_spheres([[0, 0, 0], [2 * r + 1e-5, 0, 0]], r, velocities=[[v / 2, 0, 0], [-v / 2, 0, 0]])
    m = 4 / 3 * math.pi * r**3 * GLASS.density
    e_eff = GLASS.young_modulus / (2 * (1 - GLASS.poisson_ratio**2))
    dmax, fmax, tc = hertz_theory(e_eff, r / 2, m / 2, v)
    steps = int(2.5 * tc / sim.dt)
    dur, dm, fm = _impact(sim, lambda s: 2 * r - np.linalg.norm(s.positions[1] - s.positions[0]),
                          lambda s: abs(s.forces[0, 0]), steps)
    assert dm == pytest.approx(dmax, rel=0.01)
    assert fm == pytest.approx(fmax, rel=0.01)
    assert dur == pytest.approx(tc, rel=0.01)
    # elastic: the spheres separate with their initial speed
    assert sim.velocities[1, 0] == pytest.approx(v / 2, rel=1e-3)


def test_sphere_wall_elastic_impact_matches_hertz():
    r, v = 0.01, 10.0
    sim = dem.Simulation([GLASS, RIGID], gravity=(0, 0, 0), rolling_model="none", dt_fraction=0.002)
    sim.add_spheres([[0, 0, r + 1e-5]], r, velocities=[[0, 0, -v]])
    sim.add_plane((0, 0, 0), (0, 0, 1), material=1)
    m = 4 / 3 * math.pi * r**3 * GLASS.density
    e_eff = 1 / ((1 - 0.2**2) / GLASS.young_modulus + (1 - 0.2**2) / RIGID.young_modulus)
    dmax, fmax, tc = hertz_theory(e_eff, r, m, v)
    dur, dm, fm = _impact(sim, lambda s: r - s.positions[0, 2], lambda s: s.plane_load(0)[2] * -1, int(2.5 * tc / sim.dt))
    assert dm == pytest.approx(dmax, rel=0.01)
    assert fm == pytest.approx(fmax, rel=0.01)
    assert dur == pytest.approx(tc, rel=0.01)
    assert sim.velocities[0, 2] == pytest.approx(v, rel=1e-3)


@pytest.mark.parametrize("e", [0.3, 0.5, 0.8])
@pytest.mark.parametrize("target", ["sphere", "wall"])
def test_restitution_coefficient(e, target):
    snow = dem.Material(young_modulus=1e8, density=600.0, restitution=e, friction=0.0, rolling_friction=0.0)
    r, v = 0.005, 1.0
    sim = dem.Simulation([snow], gravity=(0, 0, 0), rolling_model="none", dt_fraction=0.02)
    if target == "sphere":
        sim.add_spheres([[0, 0, 0], [2 * r + 1e-6, 0, 0]], r, velocities=[[v / 2, 0, 0], [-v / 2, 0, 0]])
        sim.run(0.002)
        ratio = (sim.velocities[1, 0] - sim.velocities[0, 0]) / v
    else:
        sim.add_spheres([[0, 0, r + 1e-6]], r, velocities=[[0, 0, -v]])
        sim.add_plane((0, 0, 0), (0, 0, 1))
        sim.run(0.002)
        ratio = sim.velocities[0, 2] / v
    assert ratio == pytest.approx(e, rel=0.02)


def test_restitution_is_speed_independent():
    """With the sqrt(S_n m*) dashpot the Hertz restitution does not depend on impact speed."""
    snow = dem.Material(young_modulus=1e8, restitution=0.5, friction=0.0, rolling_friction=0.0)
    ratios = []
    for v in (0.1, 1.0, 5.0):
        sim = dem.Simulation([snow], gravity=(0, 0, 0), rolling_model="none", dt_fraction=0.02)
        sim.add_spheres([[0, 0, 0.005 + 1e-7]], 0.005, velocities=[[0, 0, -v]])
        sim.add_plane((0, 0, 0), (0, 0, 1))
        sim.run(0.01)
        ratios.append(sim.velocities[0, 2] / v)
    assert np.ptp(ratios) < 0.01
