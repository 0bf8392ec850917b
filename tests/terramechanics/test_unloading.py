"""The wheel with Wong's unloading line on its rear arc, against independent quadrature and its
limits (k_u -> infinity: the classical wheel)."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from tiresnow.terramechanics import classical_forces
from tiresnow.terramechanics.unloading import (rebound_height, unloading_forces, unloading_motion_resistance,
                                               unloading_pressure, unloading_sinkage)

R_TIRE, B_TIRE = 0.31595, 0.205  # 205/55R16 (as tests/terramechanics/conftest.py)


def stress(th, h0, snow, ku):
    """Independent statement of the model's normal stress over the whole arc."""
    k = snow.modulus(B_TIRE)
    tf = math.acos(1 - h0 / R_TIRE)
    z = R_TIRE * (math.cos(th) - math.cos(tf))
    if th >= 0:
        return k * max(z, 0.0) ** snow.n
    return max(k * h0**snow.n - ku * (h0 - z), 0.0)


@pytest.mark.parametrize("ku", [2e7, 5e7, 4e8])
def test_resistance_closed_form_matches_quadrature(snow, ku):
    h0 = 0.022
    tf = math.acos(1 - h0 / R_TIRE)
    rx = R_TIRE * B_TIRE * quad(lambda t: stress(t, h0, snow, ku) * math.sin(t), -tf, tf, points=[0.0], limit=400,
                                epsabs=1e-10)[0]
    fz = R_TIRE * B_TIRE * quad(lambda t: stress(t, h0, snow, ku) * math.cos(t), -tf, tf, points=[0.0], limit=400,
                                epsabs=1e-10)[0]
    f = unloading_forces(h0, R_TIRE, B_TIRE, snow, ku)
    assert f.motion_resistance == pytest.approx(rx, rel=1e-7)
    assert f.vertical_force == pytest.approx(fz, rel=1e-7)


def test_stiff_unloading_is_the_classical_wheel(snow):
    h0 = 0.025
    c = classical_forces(h0, R_TIRE, B_TIRE, snow)
    u = unloading_forces(h0, R_TIRE, B_TIRE, snow, 1e15)
    # the rear arc's share of Fz falls only as k_u^(-1/2) (its length ~ sqrt(2 h1 / R)): ~1e-4 here
    assert u.vertical_force == pytest.approx(c.vertical_force, rel=2e-4)
    assert u.motion_resistance == pytest.approx(c.motion_resistance, rel=1e-7)  # less B p_u^2/(2 k_u)


def test_rebound_and_resistance_bounds(snow):
    """Rebound h1 = p_u/k_u; the recovered work lowers Rx below the classical value but never to 0."""
    h0 = 0.02
    pu = snow.modulus(B_TIRE) * h0**snow.n
    ku = 3 * pu / h0
    assert rebound_height(h0, B_TIRE, snow, ku) == pytest.approx(h0 / 3)
    assert unloading_pressure(h0 - h0 / 3, h0, pu, ku) == pytest.approx(0.0, abs=1e-9 * pu)
    rc = classical_forces(h0, R_TIRE, B_TIRE, snow).motion_resistance
    rx = unloading_motion_resistance(h0, B_TIRE, snow, ku)
    assert rx == pytest.approx(rc - B_TIRE * pu * (h0 / 3) / 2, rel=1e-12)
    assert 0 < rx < rc


def test_sinkage_inverts_forces(snow):
    ku = 8e7
    h = unloading_sinkage(4000.0, R_TIRE, B_TIRE, snow, ku)
    assert unloading_forces(h, R_TIRE, B_TIRE, snow, ku).vertical_force == pytest.approx(4000.0, rel=1e-9)
    # the rear arc carries load: it sinks less than the classical wheel
    from tiresnow.terramechanics import classical_sinkage

    assert h < classical_sinkage(4000.0, R_TIRE, B_TIRE, snow)


def test_depth_dependent_modulus_callable(snow):
    f1 = unloading_forces(0.02, R_TIRE, B_TIRE, snow, lambda z: 1e7 + 2e9 * z)
    f2 = unloading_forces(0.02, R_TIRE, B_TIRE, snow, 1e7 + 2e9 * 0.02)
    assert f1 == f2
    with pytest.raises(ValueError, match="unloading_modulus"):
        unloading_forces(0.02, R_TIRE, B_TIRE, snow, -1.0)
