import math
import warnings

import pytest
from scipy.integrate import quad
from scipy.special import beta

from tiresnow.terramechanics import (
    BekkerParams,
    ShearParams,
    SmallSinkageWarning,
    bekker_closed_form_load,
    bekker_closed_form_sinkage,
    bekker_compaction_resistance,
    classical_forces,
    classical_normal_stress,
    classical_sinkage,
)

R, B = 0.3, 0.2
LINEAR = BekkerParams(k_c=0.0, k_phi=1.0e6, n=1.0)  # k = 1e6 N/m^3
Z30 = R * (1 - math.cos(math.pi / 6))  # sinkage giving theta_f = 30°: 0.0401924 m


def test_hand_worked_linear_soil():
    # n = 1: Fz = R^2 B k [θf/2 + sin(2θf)/4 - cos θf sin θf]
    #          = 0.09 * 0.2 * 1e6 * (0.2617994 + 0.2165064 - 0.4330127) = 18 000 * 0.0452930 = 815.2747 N
    # Rx = B k z0^2 / 2 = 0.2 * 1e6 * 0.0401924^2 / 2 = 161.5427 N
    f = classical_forces(Z30, R, B, LINEAR)
    assert f.vertical_force == pytest.approx(815.2746633547, rel=1e-10)
    assert f.motion_resistance == pytest.approx(161.5427318801, rel=1e-10)
    assert f.thrust == 0.0 and f.drawbar_pull == pytest.approx(-f.motion_resistance)


@pytest.mark.parametrize("n", [0.3, 1.2, 2.8])
def test_quadrature_matches_plain_integration_of_the_stress(n):
    soil = BekkerParams(2.0e5, 3.0e7, n)
    z0 = 0.03
    tf = math.acos(1 - z0 / R)
    sig = lambda th: float(classical_normal_stress(th, z0, R, B, soil))
    fz = R * B * quad(lambda th: sig(th) * math.cos(th), 0, tf, epsabs=0, epsrel=1e-11, limit=200)[0]
    f = classical_forces(z0, R, B, soil)
    assert f.vertical_force == pytest.approx(fz, rel=1e-9)
    # Rx equals Bekker's compaction resistance exactly (u = cos θ - cos θf turns R sinθ dθ into dz)
    assert f.motion_resistance == pytest.approx(bekker_compaction_resistance(z0, B, soil), rel=1e-11)


def test_stress_profile_is_zero_outside_contact():
    z0 = 0.02
    tf = math.acos(1 - z0 / R)
    assert classical_normal_stress(-0.01, z0, R, B, LINEAR) == 0.0
    assert classical_normal_stress(tf + 1e-6, z0, R, B, LINEAR) == 0.0
    assert float(classical_normal_stress(0.0, z0, R, B, LINEAR)) == pytest.approx(1e6 * z0, rel=1e-12)


@pytest.mark.parametrize("n", [0.5, 1.0, 1.2, 2.0, 2.8])
def test_closed_form_sinkage_versus_integral_at_small_sinkage(n):
    """z0_closed / z0_integral -> [(Beta(n+1,1/2)/2) / ((3-n)/3)]^(2/(2n+1)) as z0/D -> 0, with an
    O(z0/D) correction (parabolic contact); the limit is 1 only for n = 1 (and n = 0)."""
    soil = BekkerParams(1.0e4, 1.0e6, n)
    limit = ((beta(n + 1, 0.5) / 2) / ((3 - n) / 3)) ** (2 / (2 * n + 1))
    for z in (1e-4, 1e-3, 1e-2):
        fz = classical_forces(z, R, B, soil).vertical_force
        ratio = bekker_closed_form_sinkage(fz, R, B, soil) / z
        assert abs(ratio / limit - 1) <= 0.5 * z / (2 * R)
    if n == 1.0:
        assert limit == pytest.approx(1.0, rel=1e-14)


def test_closed_form_round_trip_and_hand_worked():
    soil = BekkerParams(1.0e4, 1.0e6, 1.0)
    # Fz = (3 - 1)(k_c + B k_phi) sqrt(2R) z0^1.5 / 3 = 2 * 2.1e5 * sqrt(0.6) * 0.01^1.5 / 3 = 108.444 N
    assert bekker_closed_form_load(0.01, R, B, soil) == pytest.approx(2 * 2.1e5 * math.sqrt(0.6) * 1e-3 / 3)
    assert bekker_closed_form_sinkage(bekker_closed_form_load(0.01, R, B, soil), R, B, soil) == pytest.approx(0.01)


def test_small_sinkage_warning():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        bekker_closed_form_sinkage(100.0, R, B, LINEAR)  # z0 ~ 1 cm, z0/D ~ 0.02
    with pytest.warns(SmallSinkageWarning, match="z0/D"):
        bekker_closed_form_sinkage(3.0e4, R, B, LINEAR)


def test_closed_form_refuses_n_at_least_3():
    with pytest.raises(ValueError, match="n must be < 3"):
        bekker_closed_form_sinkage(1000.0, R, B, BekkerParams(1.0, 1.0e6, 3.0))


@pytest.mark.parametrize("z0", [1e-3, 0.02, 0.12])
def test_sinkage_round_trip(z0):
    soil = BekkerParams(1.0e6, 1.56e7, 1.2)
    fz = classical_forces(z0, R, B, soil).vertical_force
    assert classical_sinkage(fz, R, B, soil) == pytest.approx(z0, rel=1e-10)


def test_bad_inputs():
    with pytest.raises(ValueError, match="load must be > 0"):
        classical_sinkage(-100.0, R, B, LINEAR)
    with pytest.raises(ValueError, match="sinkage must satisfy"):
        classical_forces(R, R, B, LINEAR)
    with pytest.raises(ValueError, match="load must be <"):
        classical_sinkage(1.0e9, R, B, LINEAR)


def test_cohesive_shear_closed_forms():
    """phi = 0 and K -> 0 make tau = c wherever j > 0 (all of 0 <= θ < θf when driving), so
    H = R B c sin θf, T = R^2 B c θf and the shear part of Fz = R B c (1 - cos θf)."""
    c = 2.0e3
    shear = ShearParams(cohesion=c, friction_angle=0.0, shear_modulus=1e-12)
    f = classical_forces(Z30, R, B, LINEAR, shear=shear, slip_ratio=0.2)
    tf = math.pi / 6
    assert f.thrust == pytest.approx(R * B * c * math.sin(tf), rel=1e-7)
    assert f.torque == pytest.approx(R * R * B * c * tf, rel=1e-7)
    assert f.vertical_force_shear == pytest.approx(R * B * c * (1 - math.cos(tf)), rel=1e-6)
    assert f.vertical_force == pytest.approx(815.2746633547 + f.vertical_force_shear, rel=1e-9)


def test_thrust_grows_with_slip():
    shear = ShearParams(cohesion=1.0e3, friction_angle=math.radians(20), shear_modulus=0.02)
    h = [classical_forces(0.03, R, B, LINEAR, shear=shear, slip_ratio=s).thrust for s in (0.0, 0.05, 0.15, 0.5)]
    assert all(a < b for a, b in zip(h, h[1:]))
