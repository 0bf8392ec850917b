import math

import numpy as np
import pytest

from tiresnow.terramechanics import (
    BekkerParams,
    circular_plate_load,
    circular_plate_sinkage,
    pressure,
    rectangular_plate_load,
    rectangular_plate_sinkage,
)

# n = 1 so k_c is in N/m^2 and k_phi in N/m^3
SOIL = BekkerParams(k_c=1.0e4, k_phi=1.0e6, n=1.0)


def test_pressure_hand_worked():
    # k = 1e4/0.1 + 1e6 = 1.1e6 N/m^3;  p = 1.1e6 * 0.02 = 22 000 Pa
    assert pressure(0.02, 0.1, SOIL) == pytest.approx(22_000.0, rel=1e-12)


def test_circular_plate_hand_worked():
    # F = pi r^2 k z = pi * 0.01 * 1.1e6 * 0.02 = 691.150... N
    assert circular_plate_load(0.02, 0.1, SOIL) == pytest.approx(220.0 * math.pi, rel=1e-12)


def test_rectangular_plate_uses_smaller_side():
    # b = min(0.1, 0.3) = 0.1 -> same k as above; F = 0.03 m^2 * 22 000 Pa = 660 N
    assert rectangular_plate_load(0.02, 0.1, 0.3, SOIL) == pytest.approx(660.0, rel=1e-12)
    assert rectangular_plate_load(0.02, 0.3, 0.1, SOIL) == pytest.approx(660.0, rel=1e-12)


@pytest.mark.parametrize("n", [0.4, 1.0, 2.8])
def test_plate_round_trips(n):
    soil = BekkerParams(2.0e4, 6.0e5, n)
    z = np.array([1e-3, 0.01, 0.05])
    r = np.array([0.10, 0.15, 0.20])
    np.testing.assert_allclose(circular_plate_sinkage(circular_plate_load(z, r, soil), r, soil), z, rtol=1e-12)
    f = rectangular_plate_load(z, 0.1, 0.4, soil)
    np.testing.assert_allclose(rectangular_plate_sinkage(f, 0.1, 0.4, soil), z, rtol=1e-12)


def test_two_plate_sizes_separate_kc_and_kphi():
    # at equal sinkage, p(r1)/p(r2) = (k_c/r1 + k_phi)/(k_c/r2 + k_phi): k_c shows only through 1/r
    p1 = circular_plate_load(0.01, 0.1, SOIL) / (math.pi * 0.1**2)
    p2 = circular_plate_load(0.01, 0.2, SOIL) / (math.pi * 0.2**2)
    k_c = (p1 - p2) / 0.01 / (1 / 0.1 - 1 / 0.2)
    assert k_c == pytest.approx(SOIL.k_c, rel=1e-10)


@pytest.mark.parametrize("n", [0.0, -1.0, float("nan")])
def test_bad_exponent(n):
    with pytest.raises(ValueError, match="n must be"):
        BekkerParams(1.0, 1.0, n)


def test_bad_inputs_name_the_argument():
    with pytest.raises(ValueError, match="load must be"):
        circular_plate_sinkage(-1.0, 0.1, SOIL)
    with pytest.raises(ValueError, match="sinkage must be"):
        circular_plate_load(-0.01, 0.1, SOIL)
    with pytest.raises(ValueError, match="radius must be"):
        circular_plate_load(0.01, 0.0, SOIL)
    with pytest.raises(ValueError, match=r"k_c/b \+ k_phi must be > 0"):
        BekkerParams(-1.0e6, 1.0e6, 1.0).modulus(0.1)
