"""Wong's unloading modulus: the secant recovers k_u from a synthetic unloading line, and the fit
over runs recovers k_0 and A_u with intervals covering the truth."""

import numpy as np
import pytest

from tiresnow.analysis.unloading_fit import fit_unloading_modulus, unloading_modulus_at, unloading_modulus_from_states


def test_secant_recovers_modulus_of_a_line():
    ku, zu, pu = 4.2e7, 0.02, 3.0e5
    z = np.linspace(zu, zu - pu / ku, 50)
    p = pu - ku * (zu - z)          # Wong's unloading line
    assert unloading_modulus_from_states(pu, zu, p[30], z[30]) == pytest.approx(ku, rel=1e-12)
    assert np.isnan(unloading_modulus_from_states(pu, zu, pu, zu + 1e-4))


def test_fit_recovers_linear_law_with_intervals():
    rng = np.random.default_rng(3)
    k0, a = 2.0e7, 1.5e9
    z = np.tile(np.linspace(0.003, 0.03, 5), 3)
    ku = k0 + a * z
    exact = fit_unloading_modulus(z, ku)
    assert exact["k0_Pa_m"] == pytest.approx(k0) and exact["A_u_Pa_m2"] == pytest.approx(a)
    hits = 0
    for _ in range(200):
        fit = fit_unloading_modulus(z, ku * (1 + 0.05 * rng.standard_normal(z.size)))
        lo, hi = fit["ci"]["A_u_Pa_m2"]
        hits += lo <= a <= hi
    assert 0.9 <= hits / 200 <= 0.99
    assert fit["model"] == "linear"
    assert unloading_modulus_at(fit, 0.01) == pytest.approx(fit["k0_Pa_m"] + 0.01 * fit["A_u_Pa_m2"])


def test_constant_modulus_when_slope_not_supported():
    rng = np.random.default_rng(4)
    z = np.linspace(0.003, 0.03, 15)
    fit = fit_unloading_modulus(z, 5e7 * (1 + 0.05 * rng.standard_normal(15)))
    assert fit["model"] == "constant"
    lo, hi = fit["mean_ci"]
    assert lo <= 5e7 <= hi
    with pytest.raises(ValueError, match=">= 3 plate runs"):
        fit_unloading_modulus([0.01, 0.02], [1e7, 2e7])
