"""Pressure sintering: pressed contacts glue a bond where they are; it then holds the compaction.

Closed form used: two spheres (one fixed) pressed by a force F come to rest at the Hertz overlap

    F = 4/3 E* sqrt(R*) delta0^(3/2),   mean contact pressure p_m = 4 E* / (3 pi) sqrt(delta0 / R*).

A bond glued there (no load at gluing) and the force then removed, the pair settles where the
bond's tension balances the contact's push:

    4/3 E* sqrt(R*) delta1^(3/2) = kn A (delta0 - delta1),   kn = E_b / (2R), A = pi rb^2.

Without the bond (threshold above p_m) nothing holds the pair: it separates.
"""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

import tiresnow.dem as dem
from tiresnow.dem.bonds import pressed_pairs

R = 0.005
SNOW = dem.Material(young_modulus=1e7, poisson_ratio=0.3, restitution=0.5, friction=0.5, rolling_friction=0.0)
E_STAR = 1e7 / (2 * (1 - 0.3**2))
R_STAR = R / 2
NECK = dem.BondModel(young_modulus=4e6, radius_ratio=0.8, tensile_strength=1e9, shear_strength=1e9, damping=0.5)
F_PRESS = 5.0


def _hertz(delta):
    return 4.0 / 3.0 * E_STAR * math.sqrt(R_STAR) * delta**1.5


def _pressed_pair():
    """j pressed onto the fixed i by F_PRESS along -x, settled (background damping) to rest."""
    sim = dem.Simulation([SNOW], gravity=(0, 0, 0), rolling_model="none", background_damping=300.0, dt_fraction=0.1,
                         domain=((-1, -1, -1), (1, 1, 1)))
    sim.add_spheres([[0, 0, 0], [2 * R - 1e-5, 0, 0]], R, fixed=[True, False])
    sim.external_forces[1, 0] = -F_PRESS
    sim.run(0.03)
    return sim


def _overlap(sim):
    return 2 * R - float(np.linalg.norm(sim.positions[1] - sim.positions[0]))


def test_a_pressed_pair_sinters_and_its_bond_holds_the_compaction():
    sim = _pressed_pair()
    delta0 = (3 * F_PRESS / (4 * E_STAR * math.sqrt(R_STAR))) ** (2 / 3)
    assert _overlap(sim) == pytest.approx(delta0, rel=1e-3)
    p_mean = 4 * E_STAR / (3 * math.pi) * math.sqrt(delta0 / R_STAR)
    sim.enable_pressure_sintering(NECK, 0.9 * p_mean, every_s=1e-3)
    sim.run(0.003)
    assert sim.bonds_sintered_total == 1 and len(sim.bonds_ij) == 1  # once, not at every search
    sim.external_forces[1, 0] = 0.0
    sim.run(0.05)
    k_bond = NECK.young_modulus / (2 * R) * math.pi * (NECK.radius_ratio * R) ** 2
    delta1 = brentq(lambda d: _hertz(d) - k_bond * (delta0 - d), 1e-12, delta0)
    assert 0.2 * delta0 < delta1 < 0.8 * delta0  # a real test: neither full rebound nor none
    assert _overlap(sim) == pytest.approx(delta1, rel=0.01)
    assert len(sim.bonds_ij) == 1 and sim.n_bonds_intact == 1


def test_below_the_sintering_pressure_nothing_forms_and_the_pair_separates():
    sim = _pressed_pair()
    delta0 = _overlap(sim)
    p_mean = 4 * E_STAR / (3 * math.pi) * math.sqrt(delta0 / R_STAR)
    sim.enable_pressure_sintering(NECK, 1.1 * p_mean, every_s=1e-3)
    sim.external_forces[1, 0] = 0.0
    sim.run(0.02)
    assert sim.bonds_sintered_total == 0 and len(sim.bonds_ij) == 0
    assert _overlap(sim) < 0  # nothing holds it: the contact pushed it off


def test_pressed_pairs_skips_intact_bonds_and_lets_broken_ones_sinter_again():
    pos = np.array([[0.0, 0, 0], [2 * R - 5e-4, 0, 0], [0, 2 * R + 1e-4, 0]])  # 0-1 pressed, 0-2 apart
    radii = np.full(3, R)
    start = np.array([0, 2, 2, 2])
    nbr = np.array([1, 2])
    e_eff = np.array([[E_STAR]])
    mats = np.zeros(3, dtype=np.int64)
    none = np.zeros((0, 2), dtype=np.int64)
    found = pressed_pairs(pos, radii, mats, e_eff, start, nbr, 1e5, none, np.zeros(0, dtype=np.uint8))
    assert found.tolist() == [[0, 1]]
    bonded = np.array([[1, 0]])
    assert len(pressed_pairs(pos, radii, mats, e_eff, start, nbr, 1e5, bonded, np.array([0], np.uint8))) == 0
    assert pressed_pairs(pos, radii, mats, e_eff, start, nbr, 1e5, bonded, np.array([1], np.uint8)).tolist() == [[0, 1]]
    p_mean = 4 * E_STAR / (3 * math.pi) * math.sqrt(5e-4 / R_STAR)
    assert len(pressed_pairs(pos, radii, mats, e_eff, start, nbr, 1.01 * p_mean, none, np.zeros(0, np.uint8))) == 0


def test_a_neck_too_stiff_for_the_time_step_is_refused_before_the_run():
    sim = _pressed_pair()
    dt = sim.dt
    stiff = dem.BondModel(young_modulus=1e10, radius_ratio=1.0, tensile_strength=1e9, shear_strength=1e9)
    with pytest.raises(ValueError, match="pressure-sintered"):
        sim.enable_pressure_sintering(stiff, 1e5, every_s=1e-3)
    assert sim.sintering is None and sim.dt == dt  # refused: the run goes on as before
    sim.enable_pressure_sintering(NECK, 1e5, every_s=1e-3)  # a sane neck is accepted afterwards
