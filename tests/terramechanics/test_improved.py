import math

import pytest
from scipy.integrate import quad

from tiresnow.terramechanics import (
    BekkerParams,
    classical_forces,
    classical_sinkage,
    contact_geometry,
    improved_forces,
    improved_motion_resistance,
    improved_normal_stress,
    improved_sinkage,
)

R, B = 0.31595, 0.205
LINEAR = BekkerParams(k_c=0.0, k_phi=1.0e6, n=1.0)
SOILS = [BekkerParams(1.0e6, 1.56e7, 1.2), BekkerParams(2.0e4, 6.0e5, 0.5), BekkerParams(2.1e4, 6.4e2, 2.8)]


def _plain(h0, lam, soil, weight, part="all"):
    """Direct quadrature of R B ∫ sigma(θ) w(θ) dθ over -θr..θf (or its rear/front part), independent
    of the QAWS path."""
    g = contact_geometry(h0, lam, R)
    lo, hi = {"all": (-g.theta_r, g.theta_f), "rear": (-g.theta_r, 0.0), "front": (0.0, g.theta_f)}[part]
    sig = lambda th: float(improved_normal_stress(th, h0, lam, R, B, soil))
    return R * B * quad(lambda th: sig(th) * weight(th), lo, hi, epsabs=1e-12, epsrel=1e-11, limit=400)[0]


@pytest.mark.parametrize("soil", SOILS)
@pytest.mark.parametrize("h0", [0.005, 0.03, 0.1])
def test_lambda_zero_is_the_classical_wheel(soil, h0):
    a = improved_forces(h0, 0.0, R, B, soil)
    b = classical_forces(h0, R, B, soil)
    assert a.vertical_force == pytest.approx(b.vertical_force, rel=1e-13)
    assert a.motion_resistance == pytest.approx(b.motion_resistance, rel=1e-13)


@pytest.mark.parametrize("soil", SOILS)
def test_lambda_one_is_symmetric(soil):
    """λ = 1: σ(θ) is even, so Rx = 0 by integration and Fz is twice the front (classical) integral."""
    h0 = 0.03
    front = classical_forces(h0, R, B, soil)
    rear, fore = _plain(h0, 1.0, soil, math.sin, "rear"), _plain(h0, 1.0, soil, math.sin, "front")
    assert fore == pytest.approx(front.motion_resistance, rel=1e-9)
    assert abs(rear + fore) <= 1e-10 * fore
    assert improved_forces(h0, 1.0, R, B, soil).motion_resistance == 0.0
    assert improved_forces(h0, 1.0, R, B, soil).vertical_force == pytest.approx(2 * front.vertical_force, rel=1e-11)


@pytest.mark.parametrize("soil", SOILS)
@pytest.mark.parametrize("lam", [0.2, 0.5, 0.8])
def test_closed_form_resistance_and_force_match_direct_integration(soil, lam):
    """Rx = B k ((1-λ) h0)^(n+1)/(n+1): exact, so it must agree with the integral to quadrature accuracy."""
    h0 = 0.03
    f = improved_forces(h0, lam, R, B, soil)
    assert f.motion_resistance == pytest.approx(_plain(h0, lam, soil, math.sin), rel=1e-8)
    assert f.vertical_force == pytest.approx(_plain(h0, lam, soil, math.cos), rel=1e-9)
    assert improved_motion_resistance(h0, lam, B, soil) == f.motion_resistance


def test_hand_worked_partial_rebound_linear_soil():
    """n = 1, R = 0.3, B = 0.2, k = 1e6, θf = 30° (h0 = 0.0401924 m), λ = 0.5:
    θr = arccos(1 - 0.0200962/0.3) = 0.3681001 rad,
    ∫(cos θ - cos θf) cos θ dθ = [θ/2 + sin 2θ/4 - cos θf sin θ] from -θr to θf = 0.0855788,
    Fz = R^2 B k * 0.0855788 = 18 000 * 0.0855788 = 1540.418 N;
    Rx = B k (h0/2)^2 / 2 = 0.2e6 * 0.0200962^2 / 2 = 40.386 N."""
    r, b = 0.3, 0.2
    h0 = r * (1 - math.cos(math.pi / 6))
    f = improved_forces(h0, 0.5, r, b, LINEAR)
    assert f.vertical_force == pytest.approx(1540.4178542168, rel=1e-10)
    assert f.motion_resistance == pytest.approx(0.2e6 * (h0 / 2) ** 2 / 2, rel=1e-12)
    assert f.motion_resistance == pytest.approx(40.3857, rel=1e-5)


def test_stress_jumps_at_partial_exit_and_vanishes_outside():
    soil = SOILS[0]
    h0, lam = 0.03, 0.5
    g = contact_geometry(h0, lam, R)
    k = soil.modulus(B)
    at_exit = float(improved_normal_stress(-g.theta_r, h0, lam, R, B, soil))
    assert at_exit == pytest.approx(k * ((1 - lam) * h0) ** soil.n, rel=1e-9)  # σ at exit = k (h0-h1)^n
    assert improved_normal_stress(-g.theta_r - 1e-9, h0, lam, R, B, soil) == 0.0


@pytest.mark.parametrize("lam", [0.0, 0.3, 1.0])
def test_force_grows_with_sinkage_and_rebound(lam):
    soil = SOILS[0]
    fz = [improved_forces(h, lam, R, B, soil).vertical_force for h in (0.01, 0.02, 0.04)]
    assert fz[0] < fz[1] < fz[2]
    assert improved_forces(0.02, 0.0, R, B, soil).vertical_force < improved_forces(0.02, 0.3, R, B, soil).vertical_force


@pytest.mark.parametrize("lam", [0.0, 0.4, 1.0])
def test_inverse_round_trip(lam):
    soil = SOILS[0]
    for h0 in (0.002, 0.025, 0.1):
        fz = improved_forces(h0, lam, R, B, soil).vertical_force
        assert improved_sinkage(fz, lam, R, B, soil) == pytest.approx(h0, rel=1e-10)
    assert improved_sinkage(4000.0, 0.0, R, B, soil) == pytest.approx(classical_sinkage(4000.0, R, B, soil), rel=1e-10)


def test_bad_inputs():
    soil = SOILS[0]
    with pytest.raises(ValueError, match="rebound_ratio must lie in"):
        improved_forces(0.02, 1.01, R, B, soil)
    with pytest.raises(ValueError, match="h0 must satisfy"):
        improved_forces(R, 0.5, R, B, soil)
    with pytest.raises(ValueError, match="load must be > 0"):
        improved_sinkage(-5.0, 0.5, R, B, soil)
    with pytest.raises(ValueError, match="width must be > 0"):
        improved_forces(0.02, 0.5, R, -B, soil)
