"""Response surfaces of steady sinkage on load and slip (paper §3.1; docs/paper.md §5).

1. The paper's power law, by nonlinear least squares (scipy curve_fit):

       h = a Fz^b (1 - c s)        h [m], Fz [N], s [-], a [m/N^b]

   with standard errors, t intervals, p-values (H0: parameter = 0), R², adjusted R², and predictions
   with confidence and prediction intervals by the delta method. The paper reports a = 0.021,
   b = 0.55, c = 0.12 with unstated units; they do not reproduce its own medians (docs/paper.md §7).

2. The full second-order polynomial by statsmodels OLS (formula API):

       h ~ Fz + s + Fz^2 + s^2 + Fz:s

   with statsmodels' summary, a type-II ANOVA table (anova_lm), R², adjusted R², p-values and
   get_prediction intervals.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
import statsmodels.formula.api as smf
from scipy import stats
from statsmodels.stats.anova import anova_lm

from ._nls import r_squared, scaled_curve_fit, t_intervals

PAPER_POWER_LAW = {"a": 0.021, "b": 0.55, "c": 0.12}
"""The paper's reported coefficients (units of h not stated; not reproducible from its medians)."""

_NAMES = ("a", "b", "c")


def _power(x, a, b, c):
    load, slip = x
    return a * load**b * (1.0 - c * slip)


def _power_grad(load, slip, a, b, c):
    """d h / d(a, b, c), rows per point."""
    base = load**b * (1.0 - c * slip)
    return np.column_stack([base, a * base * np.log(load), -a * load**b * slip])


@dataclass(frozen=True)
class PowerLawFit:
    """Result of :func:`fit_power_law` (SI: a [m/N^b], b [-], c [-]); residuals = observed - fitted [m]."""

    a: float
    b: float
    c: float
    stderr: dict
    ci: dict
    p_values: dict
    covariance: np.ndarray
    residuals: np.ndarray
    r_squared: float
    adj_r_squared: float
    rmse: float
    n_obs: int
    dof: int
    confidence: float = 0.95

    def predict(self, load, slip, *, alpha: float = 0.05) -> pd.DataFrame:
        """Fitted sinkage [m] with (1 - alpha) confidence (``mean_ci_*``) and prediction
        (``obs_ci_*``) intervals, delta method with Student's t on ``dof``."""
        f = np.atleast_1d(np.asarray(load, float))
        s = np.atleast_1d(np.asarray(slip, float))
        f, s = np.broadcast_arrays(f, s)
        mean = _power((f, s), self.a, self.b, self.c)
        g = _power_grad(f, s, self.a, self.b, self.c)
        se_mean = np.sqrt(np.einsum("ij,jk,ik->i", g, self.covariance, g))
        sigma2 = float(np.sum(self.residuals**2)) / self.dof
        se_obs = np.sqrt(se_mean**2 + sigma2)
        t = stats.t.ppf(1.0 - alpha / 2.0, self.dof)
        return pd.DataFrame(
            {
                "load_N": f, "slip": s, "mean": mean, "mean_se": se_mean,
                "mean_ci_lower": mean - t * se_mean, "mean_ci_upper": mean + t * se_mean,
                "obs_ci_lower": mean - t * se_obs, "obs_ci_upper": mean + t * se_obs,
            }
        )

    def to_dict(self) -> dict:
        return {
            "model": "h = a Fz^b (1 - c s)",
            "units": {"h": "m", "Fz": "N", "a": "m/N^b", "b": "-", "c": "-"},
            "a": self.a, "b": self.b, "c": self.c,
            "stderr": dict(self.stderr), "ci": {k: list(v) for k, v in self.ci.items()},
            "confidence": self.confidence, "p_values": dict(self.p_values),
            "covariance": self.covariance.tolist(), "r_squared": self.r_squared,
            "adj_r_squared": self.adj_r_squared, "rmse_m": self.rmse, "n_obs": self.n_obs, "dof": self.dof,
            "paper": dict(PAPER_POWER_LAW),
        }


def fit_power_law(load, slip, sinkage, *, confidence: float = 0.95) -> PowerLawFit:
    """Fit h = a Fz^b (1 - c s) to ``sinkage`` h > 0 [m] at ``load`` Fz > 0 [N] and ``slip`` s [-].

    Start: OLS of ln h on ln Fz and s (ln(1 - c s) ~ -c s); then NLS in h. c is kept below 1/max(s)
    so that the model stays positive on the data.
    """
    f = np.asarray(load, float).ravel()
    s = np.asarray(slip, float).ravel()
    h = np.asarray(sinkage, float).ravel()
    if not f.size == s.size == h.size:
        raise ValueError(f"load, slip and sinkage must have equal lengths; got {f.size}, {s.size}, {h.size}")
    if np.any(f <= 0) or np.any(h <= 0) or not np.all(np.isfinite(np.r_[f, s, h])):
        raise ValueError("load and sinkage must be finite and > 0, slip finite")
    if f.size < 4 or np.unique(f).size < 2 or np.unique(s).size < 2:
        raise ValueError("need >= 4 points with at least two distinct loads and two distinct slips")
    x = np.column_stack([np.ones_like(f), np.log(f), -s])
    ln_a, b0, c0 = np.linalg.lstsq(x, np.log(h), rcond=None)[0]
    s_max = float(np.max(s))
    c_hi = 1.0 / s_max if s_max > 0 else np.inf
    c0 = min(c0, 0.5 * c_hi) if np.isfinite(c_hi) else c0
    p, cov = scaled_curve_fit(
        _power, (f, s), h, [np.exp(ln_a), b0, c0 if c0 != 0 else 1e-3],
        lower=[0.0, -np.inf, -np.inf], upper=[np.inf, np.inf, c_hi * (1 - 1e-9) if np.isfinite(c_hi) else np.inf],
    )
    resid = h - _power((f, s), *p)
    dof = h.size - 3
    se = np.sqrt(np.diag(cov))
    lo, hi, pv = t_intervals(p, se, dof, confidence)
    r2, adj = r_squared(h, resid, 3)
    return PowerLawFit(
        a=float(p[0]), b=float(p[1]), c=float(p[2]),
        stderr=dict(zip(_NAMES, map(float, se))),
        ci={k: (float(u), float(w)) for k, u, w in zip(_NAMES, lo, hi)},
        p_values=dict(zip(_NAMES, map(float, pv))),
        covariance=cov, residuals=resid, r_squared=r2, adj_r_squared=adj,
        rmse=float(np.sqrt(np.mean(resid**2))), n_obs=int(h.size), dof=dof, confidence=confidence,
    )


@dataclass(frozen=True)
class QuadraticSurfaceFit:
    """Full second-order OLS surface; ``result`` is the statsmodels RegressionResults."""

    formula: str
    result: object
    anova: pd.DataFrame

    @property
    def summary(self) -> str:
        """statsmodels' summary table as text."""
        return str(self.result.summary())

    @property
    def r_squared(self) -> float:
        return float(self.result.rsquared)

    @property
    def adj_r_squared(self) -> float:
        return float(self.result.rsquared_adj)

    @property
    def f_pvalue(self) -> float:
        """p-value of the overall F test (all slopes zero)."""
        return float(self.result.f_pvalue)

    @property
    def params(self) -> pd.Series:
        return self.result.params

    @property
    def p_values(self) -> pd.Series:
        return self.result.pvalues

    def predict(self, table: pd.DataFrame, *, alpha: float = 0.05) -> pd.DataFrame:
        """Predictions for the factor columns of ``table`` with statsmodels' ``mean_ci_*`` and
        ``obs_ci_*`` (1 - alpha) intervals."""
        return self.result.get_prediction(table).summary_frame(alpha=alpha).reset_index(drop=True)

    def to_dict(self) -> dict:
        ci = self.result.conf_int()
        return {
            "formula": self.formula,
            "params": self.params.to_dict(),
            "stderr": self.result.bse.to_dict(),
            "p_values": self.p_values.to_dict(),
            "ci_lower": ci[0].to_dict(),
            "ci_upper": ci[1].to_dict(),
            "r_squared": self.r_squared,
            "adj_r_squared": self.adj_r_squared,
            "f_pvalue": self.f_pvalue,
            "n_obs": int(self.result.nobs),
            "anova": self.anova.reset_index(names="term").to_dict(orient="records"),
        }


def fit_quadratic_surface(
    table: pd.DataFrame, *, response: str = "sinkage_m", load: str = "load_N", slip: str = "slip"
) -> QuadraticSurfaceFit:
    """OLS of ``response`` ~ load + slip + load^2 + slip^2 + load:slip on the columns of ``table``."""
    for col in (response, load, slip):
        if col not in table:
            raise ValueError(f"table must have a column {col!r}; has {list(table.columns)}")
    if len(table) < 7:
        raise ValueError(f"a full second-order surface has 6 coefficients; need >= 7 rows, got {len(table)}")
    formula = f"{response} ~ {load} + {slip} + I({load}**2) + I({slip}**2) + {load}:{slip}"
    result = smf.ols(formula, data=table).fit()
    return QuadraticSurfaceFit(formula, result, anova_lm(result, typ=2))
