"""Parallel bonds: breakage at the tensile and compressive strengths, cantilever stiffness of the bond law."""

import math

import numpy as np
import pytest

import tiresnow.dem as dem

R = 0.005
SNOW = dem.Material(young_modulus=1e8, restitution=0.5, friction=0.5, rolling_friction=0.0)


def _bonded_pair(model):
    sim = dem.Simulation([SNOW], gravity=(0, 0, 0), rolling_model="none", domain=((-1, -1, -1), (1, 1, 1)))
    sim.add_spheres([[0, 0, 0], [2 * R, 0, 0]], R, fixed=[True, False])
    assert sim.add_bonds(model) == 1
    return sim


def test_bond_breaks_at_its_tensile_strength():
    """Pull j away from a fixed i with a slowly ramped force: sigma = F / A reaches sigma_c,
    so F_break = sigma_c pi rb^2 (no moment in pure tension)."""
    model = dem.BondModel(young_modulus=5e6, radius_ratio=0.5, tensile_strength=2e4,
                          shear_strength=1e9, damping=0.7)
    sim = _bonded_pair(model)
    area = math.pi * (0.5 * R) ** 2
    f_break = model.tensile_strength * area
    ramp_time = 0.2
    history = []

    def ramp(s):
        intact = s.n_bonds_intact
        history.append((s.external_forces[1, 0], intact))
        s.external_forces[1, 0] = 1.5 * f_break * s.time / ramp_time if intact else 0.0

    sim.add_observer(ramp, every=1)
    sim.run(ramp_time)
    f_ext = np.array([h[0] for h in history])
    intact = np.array([h[1] for h in history])
    assert intact[-1] == 0 and sim.bonds_broken_total == 1
    f_at_break = f_ext[np.argmax(intact == 0)]
    assert f_at_break == pytest.approx(f_break, rel=0.02)
    # beyond the break the pair flies apart (no cohesion): the bond carries nothing
    assert sim.positions[1, 0] > 2 * R + 1e-4


@pytest.mark.parametrize("compressive_strength", [2e4, 0.0])
def test_bond_crushes_at_its_compressive_strength(compressive_strength):
    """Push j onto a fixed i across a gap (0.04 R, so the grains never touch): the bond alone
    carries F = kn A (d0 - d) and crushes at sigma_cc pi rb^2; without a compressive strength
    (0, the PFC bond) it holds 1.5 times that load."""
    model = dem.BondModel(young_modulus=5e6, radius_ratio=0.5, tensile_strength=1e9, shear_strength=1e9,
                          compressive_strength=compressive_strength, damping=0.7)
    sim = dem.Simulation([SNOW], gravity=(0, 0, 0), rolling_model="none", domain=((-1, -1, -1), (1, 1, 1)))
    sim.add_spheres([[0, 0, 0], [2.04 * R, 0, 0]], R, fixed=[True, False])
    assert sim.add_bonds(model) == 1
    f_crush = 2e4 * math.pi * (0.5 * R) ** 2
    ramp_time = 0.2
    history = []

    def ramp(s):
        intact = s.n_bonds_intact
        history.append((-s.external_forces[1, 0], intact))
        s.external_forces[1, 0] = -1.5 * f_crush * min(s.time / ramp_time, 1.0) if intact else 0.0

    sim.add_observer(ramp, every=1)
    sim.run(ramp_time * 1.1)
    f_ext = np.array([h[0] for h in history])
    intact = np.array([h[1] for h in history])
    if compressive_strength > 0:
        assert intact[-1] == 0 and sim.bonds_broken_total == 1
        assert f_ext[np.argmax(intact == 0)] == pytest.approx(f_crush, rel=0.02)
    else:
        assert intact.all() and f_ext.max() == pytest.approx(1.5 * f_crush, rel=1e-3)
        assert sim.positions[1, 0] > 2 * R  # the bond, not a contact, carried it


def test_bonded_cantilever_deflects_as_the_bond_law_predicts():
    """Fixed i, transverse static load P on j (touching spheres, bond at the midpoint, arm L/2):

        shear:   F_s = -ks A u_s            -> u_s = P / (ks A)
        bending: M_b = -kn I theta, M_b = -(L/2) P  -> theta = P L / (2 kn I)
        tip:     u = u_s + theta L / 2 = P / (ks A) + P L^2 / (4 kn I)
    """
    model = dem.BondModel(young_modulus=5e6, stiffness_ratio=2.5, radius_ratio=0.5,
                          tensile_strength=1e9, shear_strength=1e9, damping=0.7)
    sim = _bonded_pair(model)
    rb, L = 0.5 * R, 2 * R
    kn = model.young_modulus / (2 * R)
    ks = kn / model.stiffness_ratio
    area, inertia = math.pi * rb**2, math.pi * rb**4 / 4
    P = 1e-3
    sim.external_forces[1, 1] = P
    sim.run(0.3)
    u_expected = P / (ks * area) + P * L**2 / (4 * kn * inertia)
    assert sim.positions[1, 1] == pytest.approx(u_expected, rel=0.01)
    assert sim.angular_velocities[1, 2] == pytest.approx(0.0, abs=1e-6)
    assert abs(sim.velocities[1]).max() < 1e-6


def test_broken_bonds_stay_broken_and_are_counted():
    model = dem.BondModel(young_modulus=5e6, tensile_strength=1e3, shear_strength=1e3, damping=0.2)
    sim = _bonded_pair(model)
    sim.velocities[1] = (1.0, 0, 0)
    sim.run(0.01)
    assert sim.n_bonds_intact == 0 and sim.bonds_broken_total == 1
    sim.velocities[1] = (-0.5, 0, 0)  # bring them back together: no re-bonding
    sim.run(0.01)
    assert sim.n_bonds_intact == 0
