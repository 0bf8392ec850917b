import math

import pytest

from tiresnow.terramechanics import (
    BekkerParams,
    ShearParams,
    classical_forces,
    contact_geometry,
    max_stress_angle,
    wong_reece_forces,
    wong_reece_normal_stress,
    wong_reece_sinkage,
)

R, B = 0.31595, 0.205
SOIL = BekkerParams(1.0e6, 1.56e7, 1.2)
SHEAR = ShearParams(cohesion=1.0e3, friction_angle=math.radians(20), shear_modulus=0.02)


def test_peak_at_bottom_and_no_rear_is_the_classical_wheel_with_shear():
    """c1 = c2 = 0 puts theta_m at 0, and λ = 0 leaves no rear region: the classical wheel exactly."""
    a = wong_reece_forces(0.03, 0.1, R, B, SOIL, SHEAR, c1=0.0, c2=0.0)
    b = classical_forces(0.03, R, B, SOIL, shear=SHEAR, slip_ratio=0.1)
    for name in ("vertical_force", "motion_resistance", "thrust", "torque", "vertical_force_shear"):
        assert getattr(a, name) == pytest.approx(getattr(b, name), rel=1e-8), name


def test_max_stress_angle():
    # s = 0.25 -> i = 0.2; theta_m = (0.4 + 0.15 * 0.2) theta_f = 0.43 theta_f
    assert max_stress_angle(0.5, 0.25) == pytest.approx(0.215)
    with pytest.raises(ValueError, match="c1 \\+ c2\\*i"):
        max_stress_angle(0.5, 0.25, c1=1.0)


@pytest.mark.parametrize("lam", [0.0, 0.5])
def test_stress_profile_shape(lam):
    h0, s = 0.03, 0.15
    g = contact_geometry(h0, lam, R)
    tm = max_stress_angle(g.theta_f, s)
    sig = lambda th: float(wong_reece_normal_stress(th, h0, s, R, B, SOIL, rebound_ratio=lam))
    peak = SOIL.modulus(B) * R**SOIL.n * (math.cos(tm) - math.cos(g.theta_f)) ** SOIL.n
    assert sig(tm) == pytest.approx(peak, rel=1e-12)
    assert sig(tm - 1e-9) == pytest.approx(peak, rel=1e-6)  # continuous at theta_m
    assert sig(g.theta_f) == 0.0 and sig(-g.theta_r) == pytest.approx(0.0, abs=1e-6 * peak)
    assert sig(0.5 * (tm + g.theta_f)) < peak and sig(0.5 * (tm - g.theta_r)) < peak


def test_slip_raises_thrust_and_drawbar_pull():
    res = [wong_reece_forces(0.03, s, R, B, SOIL, SHEAR) for s in (0.0, 0.05, 0.15, 0.5)]
    dp = [r.drawbar_pull for r in res]
    assert all(a < b for a, b in zip(dp, dp[1:]))
    assert dp[0] < 0.0 < dp[-1]  # free rolling needs a push; enough slip pulls
    assert all(r.torque > 0 for r in res)
    # torque is the moment of tau: T = R^2 B ∫ tau  >=  R H = R^2 B ∫ tau cos θ
    assert all(r.torque >= R * r.thrust for r in res)


def test_sinkage_round_trip():
    fz = wong_reece_forces(0.025, 0.1, R, B, SOIL, SHEAR, rebound_ratio=0.2).vertical_force
    assert wong_reece_sinkage(fz, 0.1, R, B, SOIL, SHEAR, rebound_ratio=0.2) == pytest.approx(0.025, rel=1e-9)


def test_bad_inputs():
    with pytest.raises(ValueError, match="friction_angle"):
        ShearParams(1.0, 2.0, 0.01)
    with pytest.raises(ValueError, match="shear_modulus"):
        ShearParams(1.0, 0.3, 0.0)
    with pytest.raises(ValueError, match="h0 must satisfy"):
        wong_reece_forces(0.4, 0.1, R, B, SOIL, SHEAR)
    with pytest.raises(ValueError, match="load must be > 0"):
        wong_reece_sinkage(0.0, 0.1, R, B, SOIL, SHEAR)
