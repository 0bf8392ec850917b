"""Sensitivities and intervals of the calibrated parameters, from the evaluations near the best.

Each evaluation stores its residual vector r (the log errors ln(z_DEM / z_measured) per target
point, plus the weighted density term). Around the best evaluation the residuals are fitted by a
plane in the parameters' coordinates u (ln of a log-scale parameter, the value of a linear one):

    r(u) = r0 + J (u - u_best)          (least squares over the m = 2 (p + 1) evaluations nearest the best)

J are the sensitivities (for log parameters the elasticities d ln z / d ln theta: a 10 % stiffer
parameter changes the sinkage by ~J x 10 %). The linearised least-squares optimum is
u* = u_best - (J'J)^-1 J' r0 and its covariance s^2 (J'J)^-1 (Bates and Watts, Nonlinear
Regression Analysis, ch. 2), with s^2 the per-point residual variance: the residuals left at u*
(r* = r0 + J (u* - u_best), N - p degrees of freedom) plus the scatter of the evaluations about
the plane (noise and curvature, m - p - 1 degrees of freedom). The interval of each parameter is
u*_i +- t_{(1+c)/2, N-p} sqrt(C_ii), mapped back to the parameter (asymmetric for a log one).
The preset is the best evaluation (its response was measured); u* is where the plane says the
optimum is, reported beside it.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import stats

from .parameters import Parameter

__all__ = ["local_fit", "succeeded"]


def succeeded(evaluations) -> list[dict]:
    """The evaluations that measured a response (not ``failed``)."""
    return [e for e in evaluations if not e.get("failed")]


def local_fit(state, confidence: float = 0.95, neighbours: int | None = None) -> dict:
    params = [Parameter(**p) for p in state["parameters"]]
    ev = succeeded(state["evaluations"])  # a failed candidate has no residuals to fit
    p = len(params)
    if len(ev) < p + 2:
        n_failed = len(state["evaluations"]) - len(ev)
        raise ValueError(f"the local fit needs at least {p + 2} evaluations, got {len(ev)}"
                         + (f" ({n_failed} more failed)" if n_failed else ""))
    unit = np.array([[q.to_unit(e["values"][q.key]) for q in params] for e in ev])
    u = np.array([[q.transform(e["values"][q.key]) for q in params] for e in ev])
    R = np.array([e["residuals"] for e in ev], float)
    ib = int(np.argmin([e["misfit"] for e in ev]))
    m = min(len(ev), neighbours or 2 * (p + 1))
    near = np.argsort(np.linalg.norm(unit - unit[ib], axis=1), kind="stable")[:m]
    du = u[near] - u[ib]
    A = np.column_stack([np.ones(m), du])
    coef, *_ = np.linalg.lstsq(A, R[near], rcond=None)       # (1 + p) x N
    J = coef[1:].T                                          # N x p
    n_pts = R.shape[1]
    r0 = R[ib]
    JtJ = J.T @ J
    cond = np.linalg.cond(JtJ)
    if not np.isfinite(cond) or cond > 1e12:
        raise ValueError("the parameters are not identified by these targets near the best evaluation "
                         f"(J'J condition number {cond:.3g})")
    JtJ_inv = np.linalg.inv(JtJ)
    step = -JtJ_inv @ J.T @ r0
    r_star = r0 + J @ step
    dof = max(n_pts - p, 1)
    scatter = R[near] - A @ coef
    dof_scatter = max(m - p - 1, 1)
    s2 = float(r_star @ r_star) / dof + float(np.sum(scatter**2)) / (dof_scatter * n_pts)
    C = s2 * JtJ_inv
    t = stats.t.ppf(0.5 + 0.5 * confidence, dof)
    out = {"confidence": confidence, "neighbours": int(m), "dof": int(dof), "residual_std": math.sqrt(s2),
           "best_k": ev[ib]["k"], "parameters": {}}
    for i, q in enumerate(params):
        centre = u[ib, i] + step[i]
        half = t * math.sqrt(C[i, i])
        back = (lambda x: math.exp(x)) if q.log else (lambda x: x)
        out["parameters"][q.key] = {
            "best": ev[ib]["values"][q.key], "linearised_optimum": back(centre),
            "interval": [back(centre - half), back(centre + half)],
            "std_log" if q.log else "std": math.sqrt(C[i, i]),
            "sensitivity": J[:, i].tolist(),
            "sensitivity_rms": float(np.sqrt(np.mean(J[:, i] ** 2))),
            "scale": q.scale,
        }
    out["correlation"] = (C / np.sqrt(np.outer(np.diag(C), np.diag(C)))).tolist()
    return out
