import json

import numpy as np
import pandas as pd
import pytest

from tiresnow.analysis import fit_bekker, fit_bekker_table
from tiresnow.terramechanics import BekkerParams, circular_plate_sinkage

TRUE = BekkerParams(k_c=2.0e5, k_phi=3.0e6, n=1.3)
RADII = (0.10, 0.15, 0.20)
LOADS = (1000.0, 2000.0, 3000.0, 4000.0, 5000.0)


def _design(repeats):
    r = np.repeat(RADII, len(LOADS) * repeats)
    f = np.tile(np.repeat(LOADS, repeats), len(RADII))
    rep = np.tile(np.arange(repeats), len(RADII) * len(LOADS))
    return f, r, rep


def _data(seed, repeats=3, noise=0.01):
    f, r, rep = _design(repeats)
    z = circular_plate_sinkage(f, r, TRUE)
    rng = np.random.default_rng(seed)
    return z * (1 + noise * rng.standard_normal(z.size)), f, r, rep


def test_exact_data_recovers_parameters():
    f, r, _ = _design(1)
    fit = fit_bekker(circular_plate_sinkage(f, r, TRUE), f, r)
    assert (fit.k_c, fit.k_phi, fit.n) == pytest.approx((TRUE.k_c, TRUE.k_phi, TRUE.n), rel=1e-7)
    assert fit.r_squared == pytest.approx(1.0, abs=1e-12)
    assert fit.dof == 15 - 3 and fit.plate_radii == RADII


def test_noisy_fit_within_confidence_intervals_and_coverage():
    """Each seed's 95 % interval must hold the truth about 95 % of the time: 40 seeds, >= 33 hits per
    parameter (P(fewer | 95 %) < 1 %) and not all 40 for all three (the intervals are not too wide
    to fail; expected misses ~2 per parameter)."""
    hits = {"k_c": 0, "k_phi": 0, "n": 0}
    for seed in range(40):
        fit = fit_bekker(*_data(seed)[:3])
        for name in hits:
            lo, hi = fit.ci95[name]
            hits[name] += lo <= getattr(TRUE, name) <= hi
    assert all(h >= 33 for h in hits.values()), hits
    assert sum(hits.values()) < 120, hits
    fit = fit_bekker(*_data(0)[:3])
    assert fit.residuals.shape == (45,)
    assert 0.99 < fit.r_squared < 1.0


def test_single_plate_size_refused():
    f = np.array(LOADS)
    z = circular_plate_sinkage(f, 0.1, TRUE)
    with pytest.raises(ValueError, match="at least two plate sizes"):
        fit_bekker(z, f, np.full(5, 0.1))


def test_bad_data():
    with pytest.raises(ValueError, match="equal lengths"):
        fit_bekker([0.01, 0.02], [1.0], [0.1, 0.2])
    with pytest.raises(ValueError, match="sinkage must be finite and > 0"):
        fit_bekker([0.01, -0.02, 0.03, 0.04], [1.0, 2.0, 3.0, 4.0], [0.1, 0.2, 0.1, 0.2])


def test_bootstrap_over_repeats_and_json():
    z, f, r, rep = _data(3, repeats=10)
    fit = fit_bekker(z, f, r, repeat=rep, bootstrap=60, seed=1)
    b = fit.bootstrap
    assert b["n_resamples"] == 60 and b["n_repeats"] == 10
    for name in ("k_c", "k_phi", "n"):
        lo, hi = b["ci"][name]
        assert lo < getattr(fit, name) < hi
        # cluster-bootstrap and Jacobian standard errors agree to within a factor of 3
        assert 1 / 3 < b["stderr"][name] / fit.stderr[name] < 3
    json.dumps(fit.to_dict())
    with pytest.raises(ValueError, match="repeat"):
        fit_bekker(z, f, r, bootstrap=10)


def test_table_interface():
    z, f, r, rep = _data(5)
    t = pd.DataFrame({"sinkage_m": z, "load_N": f, "plate_radius_m": r, "repeat": rep})
    a, b = fit_bekker_table(t), fit_bekker(z, f, r)
    assert (a.k_c, a.k_phi, a.n) == (b.k_c, b.k_phi, b.n)
    assert a.params == BekkerParams(a.k_c, a.k_phi, a.n)
    np.testing.assert_allclose(a.predict_sinkage(f, r), z - a.residuals, rtol=1e-12)
    with pytest.raises(ValueError, match="plate_radius_m"):
        fit_bekker_table(t.drop(columns="plate_radius_m"))
