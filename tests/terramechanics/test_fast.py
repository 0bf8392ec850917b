import numpy as np
import pytest

from tiresnow.terramechanics import (
    BekkerParams,
    improved_forces,
    improved_forces_batch,
    improved_forces_fast,
    improved_sinkage,
    improved_sinkage_batch,
    improved_sinkage_fast,
)

R, B = 0.31595, 0.205
H0 = [1e-4, 0.005, 0.025, 0.1, 0.25]
LAMBDAS = [0.0, 0.2, 0.5, 0.9, 0.999, 1.0]


def _args(soil):
    return soil.k_c, soil.k_phi, soil.n, R, B


@pytest.mark.parametrize("n,rtol", [(0.1, 1e-6), (0.5, 1e-9), (1.2, 1e-9), (2.8, 1e-9)])
def test_forward_matches_scipy_reference(n, rtol):
    """Stated tolerance of the 32-point rule: 1e-9 relative for n >= 0.5, 1e-6 for n >= 0.1."""
    soil = BekkerParams(1.0e5, 1.0e6, n)
    for h0 in H0:
        for lam in LAMBDAS:
            ref = improved_forces(h0, lam, R, B, soil)
            fz, rx = improved_forces_fast(h0, lam, *_args(soil))
            assert fz == pytest.approx(ref.vertical_force, rel=rtol)
            assert rx == pytest.approx(ref.motion_resistance, rel=1e-13, abs=0.0)


@pytest.mark.parametrize("n,rtol", [(0.3, 1e-6), (1.2, 1e-8), (2.8, 1e-8)])
def test_inverse_round_trip_and_reference(n, rtol):
    """Round trip to 1e-10 (the solver); against scipy to the quadrature tolerance of the forward model."""
    soil = BekkerParams(1.0e6, 1.56e7, n)
    for h0 in H0:
        for lam in LAMBDAS:
            fz, _ = improved_forces_fast(h0, lam, *_args(soil))
            assert improved_sinkage_fast(fz, lam, *_args(soil)) == pytest.approx(h0, rel=1e-10)
    for lam in (0.0, 0.5, 1.0):
        assert improved_sinkage_fast(4000.0, lam, *_args(soil)) == pytest.approx(
            improved_sinkage(4000.0, lam, R, B, soil), rel=rtol
        )


def test_batch_equals_scalar():
    soil = BekkerParams(1.0e6, 1.56e7, 1.2)
    h0 = np.linspace(0.005, 0.05, 7)
    lam = np.linspace(0.0, 1.0, 7)
    fz, rx = improved_forces_batch(h0, lam, *_args(soil))
    for j in range(7):
        assert (fz[j], rx[j]) == improved_forces_fast(h0[j], lam[j], *_args(soil))
    np.testing.assert_allclose(improved_sinkage_batch(fz, lam, *_args(soil)), h0, rtol=1e-10)


def test_bad_inputs():
    a = (1.0e6, 1.56e7, 1.2, R, B)
    with pytest.raises(ValueError, match="rebound_ratio must lie in"):
        improved_forces_fast(0.02, 1.5, *a)
    with pytest.raises(ValueError, match="h0 must satisfy"):
        improved_forces_fast(R, 0.5, *a)
    with pytest.raises(ValueError, match="n must be > 0"):
        improved_forces_fast(0.02, 0.5, 1.0e6, 1.56e7, 0.0, R, B)
    with pytest.raises(ValueError, match="load must be > 0"):
        improved_sinkage_fast(-1.0, 0.5, *a)
    with pytest.raises(ValueError, match="load must be below"):
        improved_sinkage_fast(1.0e12, 0.5, *a)
    with pytest.raises(ValueError, match="same length"):
        improved_forces_batch(np.ones(2) * 0.01, np.zeros(3), *a)
