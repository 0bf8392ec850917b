"""Plastic yield and sintered necks (tiresnow.dem.contact) against their closed forms.

Elastic-plastic Hertz: F = 4/3 E* sqrt(R*) delta^1.5 up to delta_y = R* (3 pi p_y / (4 E*))^2, then
the envelope F = pi p_y R* delta; unloading is Hertz on delta - delta_p. An undamped impact at
speed v therefore reaches (energy balance)

    1/2 m* v^2 = 8/15 E* sqrt(R*) delta_y^2.5 + pi p_y R* (delta_m^2 - delta_y^2) / 2

and leaves with the elastic energy 8/15 E* sqrt(R*) delta_e^2.5, delta_e = (3 pi p_y R* delta_m /
(4 E* sqrt R*))^(2/3), after the force has vanished at delta_p = delta_m - delta_e.
"""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

import tiresnow.dem as dem
from tiresnow.dem.contact import ROLLING_NONE, contact_law

E, NU, RHO, P_Y = 1e7, 0.3, 600.0, 2e5


def plastic_impact(e_eff, r_eff, m_eff, p_y, v):
    """(delta_m, delta_p, rebound speed) of an undamped elastic-plastic Hertz impact."""
    c = 4 / 3 * e_eff * math.sqrt(r_eff)
    d_y = r_eff * (3 * math.pi * p_y / (4 * e_eff)) ** 2
    e_in = 0.5 * m_eff * v * v
    e_y = 0.4 * c * d_y**2.5
    assert e_in > 10 * e_y, "the test impact must be well into the plastic range"
    d_m = math.sqrt(d_y**2 + 2 * (e_in - e_y) / (math.pi * p_y * r_eff))
    d_e = (math.pi * p_y * r_eff * d_m / c) ** (2 / 3)
    return d_m, d_m - d_e, math.sqrt(2 * 0.4 * c * d_e**2.5 / m_eff)


def snow(**kw):
    return dem.Material(young_modulus=E, poisson_ratio=NU, density=RHO, restitution=kw.pop("restitution", 1.0),
                        friction=0.0, rolling_friction=0.0, yield_pressure=P_Y, **kw)


RIGID = dem.Material(young_modulus=1e20, poisson_ratio=NU, density=RHO, restitution=1.0, friction=0.0,
                     rolling_friction=0.0)


def _impact(sim, overlap, force, steps):
    d, f = [], []
    sim.add_observer(lambda s: (d.append(overlap(s)), f.append(force(s))), every=1)
    sim.run_steps(steps)
    d, f = np.asarray(d), np.asarray(f)
    k = int(d.argmax())
    after = np.nonzero(f[k:] <= 0.0)[0]
    return d.max(), d[k + after[0]]


@pytest.mark.parametrize("target", ["sphere", "wall"])
def test_undamped_plastic_impact_matches_energy_balance(target):
    r, v = 0.007, 2.0
    m = 4 / 3 * math.pi * r**3 * RHO
    e_s = E / (2 * (1 - NU**2))
    if target == "sphere":
        sim = dem.Simulation([snow()], gravity=(0, 0, 0), rolling_model="none", dt_fraction=0.005)
        sim.add_spheres([[0, 0, 0], [2 * r + 1e-6, 0, 0]], r, velocities=[[v / 2, 0, 0], [-v / 2, 0, 0]])
        e_eff, r_eff, m_eff = e_s, r / 2, m / 2
        overlap = lambda s: 2 * r - np.linalg.norm(s.positions[1] - s.positions[0])  # noqa: E731
        force = lambda s: -s.forces[0, 0]  # noqa: E731  (repulsion pushes sphere 0 to -x)
        speed = lambda s: s.velocities[1, 0] - s.velocities[0, 0]  # noqa: E731
    else:
        sim = dem.Simulation([snow(), RIGID], gravity=(0, 0, 0), rolling_model="none", dt_fraction=0.005)
        sim.add_spheres([[0, 0, r + 1e-6]], r, velocities=[[0, 0, -v]])
        sim.add_plane((0, 0, 0), (0, 0, 1), material=1)
        e_eff = 1 / ((1 - NU**2) / E + (1 - NU**2) / 1e20)
        r_eff, m_eff = r, m
        overlap = lambda s: r - s.positions[0, 2]  # noqa: E731
        force = lambda s: s.forces[0, 2]  # noqa: E731
        speed = lambda s: s.velocities[0, 2]  # noqa: E731
    d_m, d_p, v_out = plastic_impact(e_eff, r_eff, m_eff, P_Y, v)
    t_c = 6 * d_m / v
    dm, dp = _impact(sim, overlap, force, int(t_c / sim.dt))
    assert dm == pytest.approx(d_m, rel=0.01)
    assert dp == pytest.approx(d_p, rel=0.02)
    assert speed(sim) == pytest.approx(v_out, rel=0.01)
    assert 0 < v_out < 0.5 * v  # a genuinely plastic impact: most of the energy is gone


def _law(delta, hist, p_y=P_Y, sig_s=0.0, e_eff=5e6, r_eff=0.0035):
    out = contact_law(1.0, 0.0, 0.0, delta, r_eff, 1e-3, e_eff, 2e6, 0.0, 0.0, 0.0, 0.0, 0.0, p_y, sig_s,
                      0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1e-6, hist, np.zeros((1, 3)), 0, ROLLING_NONE, 1e-9, 0.0)
    return -out[0]  # repulsion positive (force on i is -F n)


def test_loading_follows_hertz_then_the_envelope_and_unloading_is_elastic():
    e_eff, r_eff, sig_s = 5e6, 0.0035, 5e4
    c = 4 / 3 * e_eff * math.sqrt(r_eff)
    d_y = r_eff * (3 * math.pi * P_Y / (4 * e_eff)) ** 2
    hist = np.zeros((1, 4))
    d_m = 20 * d_y
    for d in np.linspace(d_y / 50, d_m, 400):
        f = _law(d, hist, sig_s=sig_s)
        dp = hist[0, 3]
        hertz = c * d**1.5
        envelope = math.pi * P_Y * r_eff * d
        expected = hertz if d <= d_y else envelope
        assert f + sig_s * math.pi * r_eff * min(d, dp) == pytest.approx(expected, rel=1e-9)
    d_p = hist[0, 3]
    assert d_p == pytest.approx(d_m - (math.pi * P_Y * r_eff * d_m / c) ** (2 / 3), rel=1e-9)
    # unload and reload below the old maximum: elastic, no further yield
    for d in np.concatenate([np.linspace(d_m, d_p, 50), np.linspace(d_p, 0.99 * d_m, 50)]):
        f = _law(d, hist, sig_s=sig_s)
        assert hist[0, 3] == pytest.approx(d_p, rel=1e-12)
        neck = sig_s * math.pi * r_eff * min(d, d_p)
        assert f == pytest.approx(c * max(d - d_p, 0.0) ** 1.5 - neck, rel=1e-9, abs=1e-12)
    # below the plastic overlap the contact is held by its neck alone, shrinking with the overlap
    assert _law(0.5 * d_p, hist, sig_s=sig_s) == pytest.approx(-sig_s * math.pi * r_eff * 0.5 * d_p, rel=1e-9)


def test_elastic_when_yield_pressure_is_zero():
    hist = np.zeros((1, 4))
    d = 1e-4
    assert _law(d, hist, p_y=0.0) == pytest.approx(4 / 3 * 5e6 * math.sqrt(0.0035) * d**1.5, rel=1e-12)
    assert hist[0, 3] == 0.0


def test_a_sintered_contact_holds_below_its_neck_strength_and_parts_above():
    """A grain pressed into a rigid floor past yield, then pulled off by an external force F:
    the neck holds F < sigma_s pi R* delta_p and lets go of F > that."""
    r, sig_s = 0.007, 1e5
    results = {}
    for frac in (0.8, 1.2):
        # the floor does not sinter (strength 0), so the pair value is given
        sim = dem.Simulation([snow(restitution=0.3), RIGID], interactions={(0, 1): {"sinter_strength": sig_s}},
                             gravity=(0, 0, 0),
                             rolling_model="none", dt_fraction=0.05, domain=((-0.1, -0.1, -0.1), (0.1, 0.1, 1.0)))
        sim.add_spheres([[0, 0, r]], r)
        sim.add_plane((0, 0, 0), (0, 0, 1), material=1)
        press = 5.0  # [N], well past yield (which starts at ~0.01 N here)
        sim.external_forces[0] = (0, 0, -press)
        sim.run(0.02)
        # at rest: Hertz on delta - delta_p balances the press plus the neck's pull, which fixes
        # delta_p (the dynamic press overshoots, so the grain rests inside the envelope)
        c = 4 / 3 * E / (1 - NU**2) * math.sqrt(r)  # against a rigid floor
        delta = r - sim.positions[0, 2]
        d_p = brentq(lambda x: c * (delta - x) ** 1.5 - sig_s * math.pi * r * x - press, 0.0, delta)
        assert c * (delta - d_p) ** 1.5 <= math.pi * P_Y * r * delta  # inside the envelope
        pull = frac * sig_s * math.pi * r * d_p
        for f in np.linspace(0.0, pull, 41):  # pull quasi-statically (a sudden pull overshoots)
            sim.external_forces[0] = (0, 0, f)
            sim.run(0.001)
        # held: Hertz on delta - delta_p = neck - pull, i.e. the grain rests just outside delta_p
        held = d_p + ((sig_s * math.pi * r * d_p - pull) / c) ** (2 / 3) if frac < 1 else None
        results[frac] = (r - sim.positions[0, 2], held, d_p)
    delta, held, d_p = results[0.8]
    assert d_p > 0.5 * delta > 0
    assert delta == pytest.approx(held, rel=1e-3)
    assert results[1.2][0] < 0           # parted


def test_pair_values_yield_of_the_softer_material_and_a_neck_below_it():
    soft = dem.Material(yield_pressure=2e5, sinter_strength=5e4)
    hard = dem.Material(yield_pressure=1e6)
    t = dem.contact_table([soft, hard, RIGID])
    assert t.yield_pressure[0, 1] == 2e5 and t.yield_pressure[1, 2] == 1e6 and t.yield_pressure[2, 2] == 0.0
    assert t.sinter_strength[0, 0] == 5e4 and t.sinter_strength[0, 1] == 0.0  # hard grains do not sinter
    with pytest.raises(ValueError, match="sinter_strength"):
        dem.Material(yield_pressure=1e5, sinter_strength=1e5)
    with pytest.raises(ValueError, match="sinter_strength"):
        dem.contact_table([soft, hard], {(0, 1): {"sinter_strength": 3e5}})


def test_cohesion_and_neck_that_outpull_the_yield_envelope_are_refused():
    # SJKR pulls with k * 2 pi R* delta, the neck with sigma_s pi R* delta_p, the envelope pushes
    # with pi p_y R* delta: 2 k + sigma_s >= p_y would squash a yielding contact without bound
    ok = dem.Material(yield_pressure=5e6, sinter_strength=2e6, cohesion_energy_density=1e6)
    dem.contact_table([ok])
    bad = dem.Material(yield_pressure=5e6, sinter_strength=4e6, cohesion_energy_density=1e6)
    with pytest.raises(ValueError, match=r"2 k \+ sigma_s < yield_pressure"):
        dem.contact_table([bad])
