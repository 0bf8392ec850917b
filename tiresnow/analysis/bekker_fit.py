"""Bekker regression: k_c, k_phi, n jointly from plate-sinkage tests of two or more plate sizes.

Model for a circular plate of radius r [m] under load F [N] (docs/paper.md §1), fitted in the
measured quantity, the sinkage z [m]:

    z = ( F / (pi r^2 (k_c/r + k_phi)) )^(1/n)

by nonlinear least squares (scipy curve_fit, trust-region reflective), starting from the classic
log-linear Bekker procedure (common slope n of ln F on ln z, then k_c/r + k_phi linear in 1/r). At
least two plate sizes are needed: with one, only k_c/r + k_phi is identified. Standard errors come
from the Jacobian at the optimum scaled by the residual variance; 95 % intervals use Student's t with
N - 3 degrees of freedom. An optional cluster bootstrap resamples whole repeats (scipy.stats.bootstrap,
percentile intervals). Units: k_c [N/m^(n+1)], k_phi [N/m^(n+2)], n [-].
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy import stats

from tiresnow.terramechanics import BekkerParams

from ._nls import r_squared, scaled_curve_fit, t_intervals

NAMES = ("k_c", "k_phi", "n")


def _model(x, k_c, k_phi, n):
    load, radius = x
    k_eq = np.maximum(k_c / radius + k_phi, 1e-300)
    return (load / (math.pi * radius**2 * k_eq)) ** (1.0 / n)


@dataclass(frozen=True)
class BekkerFit:
    """Result of :func:`fit_bekker` (SI). ``residuals`` = observed - fitted sinkage [m]."""

    k_c: float
    k_phi: float
    n: float
    stderr: dict
    ci95: dict
    covariance: np.ndarray
    residuals: np.ndarray
    r_squared: float
    rmse: float
    n_obs: int
    dof: int
    plate_radii: tuple
    confidence: float = 0.95
    bootstrap: dict | None = field(default=None)

    @property
    def params(self) -> BekkerParams:
        return BekkerParams(self.k_c, self.k_phi, self.n)

    def predict_sinkage(self, load, plate_radius):
        """Fitted sinkage [m] for load [N] on a plate of radius [m]."""
        return _model((np.asarray(load, float), np.asarray(plate_radius, float)), self.k_c, self.k_phi, self.n)

    def to_dict(self) -> dict:
        """JSON-ready summary (floats, lists)."""
        return {
            "k_c": self.k_c,
            "k_phi": self.k_phi,
            "n": self.n,
            "units": {"k_c": "N/m^(n+1)", "k_phi": "N/m^(n+2)", "n": "-"},
            "stderr": dict(self.stderr),
            "ci": {k: list(v) for k, v in self.ci95.items()},
            "confidence": self.confidence,
            "covariance": self.covariance.tolist(),
            "r_squared": self.r_squared,
            "rmse_m": self.rmse,
            "n_obs": self.n_obs,
            "dof": self.dof,
            "plate_radii_m": list(self.plate_radii),
            "residuals_m": self.residuals.tolist(),
            "bootstrap": self.bootstrap,
        }


def _check_data(sinkage, load, plate_radius):
    z = np.asarray(sinkage, float).ravel()
    f = np.asarray(load, float).ravel()
    r = np.asarray(plate_radius, float).ravel()
    if not z.size == f.size == r.size:
        raise ValueError(f"sinkage, load and plate_radius must have equal lengths; got {z.size}, {f.size}, {r.size}")
    for name, a in (("sinkage", z), ("load", f), ("plate_radius", r)):
        if not np.all(np.isfinite(a)) or np.any(a <= 0):
            raise ValueError(f"{name} must be finite and > 0 everywhere")
    radii = np.unique(np.round(r, 12))
    if radii.size < 2:
        raise ValueError(
            f"plate_radius: at least two plate sizes are needed to separate k_c from k_phi "
            f"(one size only identifies k_c/r + k_phi); got only r = {radii[0]:g} m"
        )
    if z.size < 4:
        raise ValueError(f"need at least 4 observations to fit 3 parameters with an error estimate; got {z.size}")
    return z, f, r, radii


def _initial_guess(z, f, r, radii):
    """Log-linear Bekker procedure: ln(F/(pi r^2)) = ln k_eq(r) + n ln z with a common n (lstsq),
    then k_eq(r) = k_c/r + k_phi by a straight line in 1/r."""
    idx = np.searchsorted(radii, np.round(r, 12))
    a = np.zeros((z.size, 1 + radii.size))
    a[:, 0] = np.log(z)
    a[np.arange(z.size), 1 + idx] = 1.0
    coef = np.linalg.lstsq(a, np.log(f / (math.pi * r**2)), rcond=None)[0]
    n0 = float(coef[0])
    k_eq = np.exp(coef[1:])
    (k_c0, k_phi0) = np.linalg.lstsq(np.column_stack([1.0 / radii, np.ones_like(radii)]), k_eq, rcond=None)[0]
    if n0 <= 0:
        n0 = 1.0
    return float(k_c0), float(k_phi0), n0


def _solve(z, f, r, p0):
    return scaled_curve_fit(_model, (f, r), z, p0, lower=[-np.inf, -np.inf, 1e-3], upper=[np.inf, np.inf, 50.0])


def fit_bekker(
    sinkage, load, plate_radius, *, repeat=None, bootstrap: int = 0, confidence: float = 0.95, seed: int = 0
) -> BekkerFit:
    """Fit k_c, k_phi, n from plate tests: ``sinkage`` [m], ``load`` [N], ``plate_radius`` [m] per row.

    ``bootstrap`` > 0 resamples whole repeats (``repeat``: one id per row, e.g. the DEM packing seed)
    that many times and adds percentile intervals and bootstrap standard errors under ``bootstrap``.
    """
    z, f, r, radii = _check_data(sinkage, load, plate_radius)
    p0 = _initial_guess(z, f, r, radii)
    p, cov = _solve(z, f, r, p0)
    resid = z - _model((f, r), *p)
    dof = z.size - 3
    se = np.sqrt(np.diag(cov))
    lo, hi, _ = t_intervals(p, se, dof, confidence)
    r2, _ = r_squared(z, resid, 3)
    boot = None
    if bootstrap:
        boot = _bootstrap(z, f, r, repeat, int(bootstrap), confidence, seed, p)
    return BekkerFit(
        k_c=float(p[0]),
        k_phi=float(p[1]),
        n=float(p[2]),
        stderr=dict(zip(NAMES, map(float, se))),
        ci95={k: (float(a), float(b)) for k, a, b in zip(NAMES, lo, hi)},
        covariance=cov,
        residuals=resid,
        r_squared=r2,
        rmse=float(np.sqrt(np.mean(resid**2))),
        n_obs=int(z.size),
        dof=dof,
        plate_radii=tuple(float(x) for x in radii),
        confidence=confidence,
        bootstrap=boot,
    )


def _bootstrap(z, f, r, repeat, n_resamples, confidence, seed, p_hat):
    if repeat is None:
        raise ValueError("repeat: the bootstrap resamples whole repeats; pass one repeat id per row")
    rep = np.asarray(repeat).ravel()
    if rep.size != z.size:
        raise ValueError(f"repeat must have one id per row ({z.size}); got {rep.size}")
    ids, inverse = np.unique(rep, return_inverse=True)
    if ids.size < 2:
        raise ValueError(f"repeat: the bootstrap needs at least 2 distinct repeats; got {ids.size}")
    rows = [np.flatnonzero(inverse == j) for j in range(ids.size)]

    def statistic(sample):
        sel = np.concatenate([rows[int(j)] for j in sample])
        return _solve(z[sel], f[sel], r[sel], p_hat)[0]

    res = stats.bootstrap(
        (np.arange(ids.size),), statistic, n_resamples=n_resamples, vectorized=False, method="percentile",
        confidence_level=confidence, rng=np.random.default_rng(seed),
    )
    return {
        "n_resamples": n_resamples,
        "n_repeats": int(ids.size),
        "stderr": dict(zip(NAMES, map(float, res.standard_error))),
        "ci": {k: [float(a), float(b)] for k, a, b in zip(NAMES, res.confidence_interval.low, res.confidence_interval.high)},
    }


def fit_bekker_table(table, *, bootstrap: int = 0, confidence: float = 0.95, seed: int = 0) -> BekkerFit:
    """:func:`fit_bekker` on a DataFrame with columns ``sinkage_m``, ``load_N``, ``plate_radius_m`` and,
    for the bootstrap, ``repeat``."""
    for col in ("sinkage_m", "load_N", "plate_radius_m"):
        if col not in table:
            raise ValueError(f"table must have a column {col!r}; has {list(table.columns)}")
    return fit_bekker(
        table["sinkage_m"].to_numpy(), table["load_N"].to_numpy(), table["plate_radius_m"].to_numpy(),
        repeat=table["repeat"].to_numpy() if "repeat" in table else None,
        bootstrap=bootstrap, confidence=confidence, seed=seed,
    )
