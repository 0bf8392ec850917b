import math

import pytest
from scipy.special import beta

from tiresnow.terramechanics import (
    BekkerParams,
    bekker_compaction_resistance,
    classical_forces,
    classical_sinkage,
    consistent_epsilon,
    theoretical_load,
    theoretical_model,
    theoretical_sinkage,
)

R, B = 0.3, 0.2
LINEAR = BekkerParams(k_c=0.0, k_phi=1.0e6, n=1.0)
Z30 = R * (1 - math.cos(math.pi / 6))  # theta_f = 30°


def test_hand_worked():
    # R B θf k z0 = 0.3 * 0.2 * (pi/6) * 1e6 * 0.0401924 = 1262.681 N;  / epsilon 1.5 = 841.787 N
    assert theoretical_load(Z30, R, B, LINEAR, 1.5) == pytest.approx(841.7872144769, rel=1e-10)
    assert theoretical_sinkage(841.7872144769, R, B, LINEAR, 1.5) == pytest.approx(Z30, rel=1e-10)


def test_model_fields():
    m = theoretical_model(841.7872144769, R, B, LINEAR, 1.5)
    area = R * B * math.pi / 6
    assert m.contact_area == pytest.approx(area, rel=1e-9)
    assert m.mean_pressure == pytest.approx(841.7872144769 / area, rel=1e-9)
    assert m.peak_pressure == pytest.approx(1.5 * m.mean_pressure, rel=1e-9)  # epsilon = sigma0/p_mean
    assert m.motion_resistance == pytest.approx(bekker_compaction_resistance(Z30, B, LINEAR), rel=1e-9)
    assert m.vertical_force == pytest.approx(classical_forces(Z30, R, B, LINEAR).vertical_force, rel=1e-9)
    assert set(m.to_dict()) >= {"sinkage", "epsilon", "vertical_force"}


@pytest.mark.parametrize("n", [0.5, 1.0, 2.8])
def test_consistent_epsilon_small_sinkage_limit(n):
    """Fz_classical -> B k sqrt(D) z0^(n+1/2) Beta(n+1,1/2)/2 and S -> B sqrt(D z0), so
    epsilon -> 2 / Beta(n+1, 1/2) (1.5 for n = 1) with an O(z0/D) correction."""
    soil = BekkerParams(1.0e4, 1.0e6, n)
    z0 = 1e-5
    assert consistent_epsilon(z0, R, B, soil) == pytest.approx(2 / beta(n + 1, 0.5), rel=1e-4)


def test_consistent_epsilon_reproduces_classical_sinkage():
    soil = BekkerParams(1.0e6, 1.56e7, 1.2)
    z0 = classical_sinkage(4000.0, R, B, soil)
    eps = consistent_epsilon(z0, R, B, soil)
    assert theoretical_sinkage(4000.0, R, B, soil, eps) == pytest.approx(z0, rel=1e-10)


def test_bad_inputs():
    with pytest.raises(ValueError, match="epsilon must be > 0"):
        theoretical_sinkage(1000.0, R, B, LINEAR, 0.0)
    with pytest.raises(ValueError, match="load must be > 0"):
        theoretical_sinkage(-1000.0, R, B, LINEAR, 1.5)
    with pytest.raises(ValueError, match="load must be <"):
        theoretical_sinkage(1.0e9, R, B, LINEAR, 1.5)
    with pytest.raises(ValueError, match="sinkage must satisfy"):
        theoretical_load(0.31, R, B, LINEAR, 1.5)
