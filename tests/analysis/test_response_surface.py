import json

import numpy as np
import pandas as pd
import pytest

import statsmodels.api as sm

from tiresnow.analysis import PAPER_POWER_LAW, fit_power_law, fit_quadratic_surface
from tiresnow.analysis.response_surface import PHYSICAL_TERMS, cluster_sandwich

LOADS = (3000.0, 4000.0, 5000.0)
SLIPS = (0.05, 0.08, 0.10, 0.12, 0.15)
A, B, C = 2.0e-4, 0.6, 0.7  # h in m: 23.1 mm at 3 kN, 5 % slip


def _grid(repeats=15):
    f = np.repeat(LOADS, len(SLIPS) * repeats)
    s = np.tile(np.repeat(SLIPS, repeats), len(LOADS))
    return f, s


def _truth(f, s):
    return A * f**B * (1 - C * s)


def test_power_law_exact_data():
    f, s = _grid(1)
    fit = fit_power_law(f, s, _truth(f, s))
    assert (fit.a, fit.b, fit.c) == pytest.approx((A, B, C), rel=1e-7)
    assert fit.r_squared == pytest.approx(1.0, abs=1e-12)


def test_power_law_noisy_recovery_and_intervals():
    f, s = _grid()
    rng = np.random.default_rng(0)
    fit = fit_power_law(f, s, _truth(f, s) + 8e-4 * rng.standard_normal(f.size))
    for name, true in zip("abc", (A, B, C)):
        lo, hi = fit.ci[name]
        assert lo <= true <= hi, (name, lo, hi)
        assert fit.p_values[name] < 1e-3
    assert fit.adj_r_squared < fit.r_squared < 1
    # adjusted R^2 = 1 - (1 - R^2)(N - 1)/(N - 3)
    assert fit.adj_r_squared == pytest.approx(1 - (1 - fit.r_squared) * 224 / 222, rel=1e-12)
    # prediction intervals: about 95 % of fresh observations fall inside
    pred = fit.predict(f, s)
    fresh = _truth(f, s) + 8e-4 * rng.standard_normal(f.size)
    inside = np.mean((pred.obs_ci_lower <= fresh) & (fresh <= pred.obs_ci_upper))
    assert 0.90 < inside < 0.99
    assert np.all(pred.mean_ci_lower < pred["mean"]) and np.all(pred.obs_ci_lower < pred.mean_ci_lower)
    json.dumps(fit.to_dict())


def test_paper_formula_does_not_give_millimetres():
    # docs/paper.md §5: 3000^0.55 = exp(0.55 ln 3000) = exp(4.4035) = 81.74;
    # 0.021 * 81.74 * (1 - 0.12 * 0.05) = 1.7165 * 0.994 = 1.706 -- not the 23.4 mm median in m or mm
    p = PAPER_POWER_LAW
    assert p["a"] * 3000 ** p["b"] * (1 - p["c"] * 0.05) == pytest.approx(1.7062, rel=1e-4)


def test_power_law_bad_input():
    with pytest.raises(ValueError, match="two distinct loads"):
        fit_power_law([3000.0] * 5, [0.05, 0.08, 0.1, 0.12, 0.15], [0.02] * 5)
    with pytest.raises(ValueError, match="load and sinkage must be finite and > 0"):
        fit_power_law([-3000.0, 4000, 5000, 3000], [0.05, 0.1, 0.15, 0.1], [0.02] * 4)


def _quadratic_table(seed=1, noise=5e-4):
    f, s = _grid()
    beta = dict(b0=5e-3, bf=6e-6, bs=-0.02, bff=-2e-10, bss=0.05, bfs=-4e-6)
    mean = beta["b0"] + beta["bf"] * f + beta["bs"] * s + beta["bff"] * f**2 + beta["bss"] * s**2 + beta["bfs"] * f * s
    rng = np.random.default_rng(seed)
    return pd.DataFrame({"load_N": f, "slip": s, "sinkage_m": mean + noise * rng.standard_normal(f.size)}), mean, beta


def test_quadratic_surface_exact_and_noisy():
    """Fitted on factors coded to [-1, 1]; the physical coefficients mapped back from the coded
    ones recover the generating polynomial exactly, and the coded design is well conditioned."""
    t, mean, beta = _quadratic_table(noise=0.0)
    fit = fit_quadratic_surface(t.assign(sinkage_m=mean))
    phys = fit.physical_params
    for name, key in zip(PHYSICAL_TERMS, ("b0", "bf", "bs", "bff", "bss", "bfs")):
        assert phys[name] == pytest.approx(beta[key], rel=1e-6, abs=1e-12), name
    assert fit.condition_number < 20  # raw SI units: ~1e10
    t, mean, beta = _quadratic_table()
    fit = fit_quadratic_surface(t)
    lo = fit.physical_params - 1.97 * fit.physical_stderr
    hi = fit.physical_params + 1.97 * fit.physical_stderr
    true = dict(zip(PHYSICAL_TERMS, [beta[k] for k in ("b0", "bf", "bs", "bff", "bss", "bfs")]))
    inside = sum(lo[k] <= v <= hi[k] for k, v in true.items())
    assert inside >= 5  # 6 intervals at 95 %
    resid = t.sinkage_m - fit.result.fittedvalues
    r2 = 1 - np.sum(resid**2) / np.sum((t.sinkage_m - t.sinkage_m.mean()) ** 2)
    assert fit.r_squared == pytest.approx(r2, rel=1e-10)
    assert fit.adj_r_squared == pytest.approx(1 - (1 - r2) * (225 - 1) / (225 - 6), rel=1e-10)
    assert fit.f_pvalue < 1e-10 and fit.p_values["x_load"] < 1e-3
    assert list(fit.anova.index) == ["x_load", "x_slip", "I(x_load ** 2)", "I(x_slip ** 2)", "x_load:x_slip",
                                     "Residual"]
    assert "OLS Regression Results" in fit.summary
    pred = fit.predict(pd.DataFrame({"load_N": [4000.0], "slip": [0.1]}))
    assert pred.loc[0, "mean_ci_lower"] < pred.loc[0, "mean"] < pred.loc[0, "mean_ci_upper"]
    assert pred.loc[0, "obs_ci_lower"] < pred.loc[0, "mean_ci_lower"]
    json.dumps(fit.to_dict())


def test_shared_beds_widen_the_intervals_and_the_sandwich_matches_statsmodels():
    """15 repeats whose bed offsets every cell alike (a random effect per repeat): the cluster-robust
    interval of the surface's level is wider than the one that treats 225 runs as independent; and the
    hand-written sandwich of the NLS power law equals statsmodels' cluster covariance on a linear fit."""
    f, s = _grid()
    rng = np.random.default_rng(3)
    rep = np.tile(np.arange(15), f.size // 15)
    bed = 1.5e-3 * rng.standard_normal(15)
    h = _truth(f, s) + bed[rep] + 2e-4 * rng.standard_normal(f.size)
    plain = fit_power_law(f, s, h)
    clustered = fit_power_law(f, s, h, groups=rep)
    assert clustered.covariance_type.startswith("cluster") and clustered.dof == 14
    se = lambda fit: fit.predict(4000.0, 0.1)["mean_se"].iloc[0]  # noqa: E731
    # the level of the surface is known to about SD(bed)/sqrt(15) = 0.39 mm, not SD/sqrt(225)
    assert se(clustered) > 2.5 * se(plain)
    assert se(clustered) == pytest.approx(1.5e-3 / np.sqrt(15), rel=0.5)
    x = np.column_stack([np.ones_like(f), f, s])
    ols = sm.OLS(h, x).fit()
    cov, dof = cluster_sandwich(x, ols.resid, rep)
    ref = sm.OLS(h, x).fit(cov_type="cluster", cov_kwds={"groups": rep}).cov_params()
    assert dof == 14 and np.allclose(cov, ref, rtol=1e-10)
    back = type(clustered).from_dict(clustered.to_dict())
    assert back.predict(4000.0, 0.1)["mean_ci_upper"].iloc[0] == pytest.approx(
        clustered.predict(4000.0, 0.1)["mean_ci_upper"].iloc[0])


def test_a_single_repeat_falls_back_to_the_plain_covariance():
    """One repeat (one bed, e.g. a study run with tire_test.repeats: 1) gives no cluster to be
    robust over: the power law keeps its NLS covariance and intervals, identical to a fit without
    groups, instead of failing."""
    f, s = _grid()
    rng = np.random.default_rng(4)
    h = _truth(f, s) + 2e-4 * rng.standard_normal(f.size)
    one = fit_power_law(f, s, h, groups=np.zeros(f.size, int))
    plain = fit_power_law(f, s, h)
    assert one.covariance_type == "nonrobust" and one.dof == f.size - 3
    assert np.array_equal(one.covariance, plain.covariance) and one.ci == plain.ci


def test_quadratic_surface_bad_input():
    t, _, _ = _quadratic_table()
    with pytest.raises(ValueError, match="sinkage_m"):
        fit_quadratic_surface(t.drop(columns="sinkage_m"))
    with pytest.raises(ValueError, match="need >= 7 rows"):
        fit_quadratic_surface(t.iloc[:6])
