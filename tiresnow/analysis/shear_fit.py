"""Janosi–Hanamoto fit of shear-box curves: cohesion c, friction angle φ, shear deformation
modulus K, with intervals.

    tau(j, sigma) = (c + sigma tan phi) (1 - exp(-j / K))

fitted by nonlinear least squares to every point of every curve (τ, σ and the shear displacement
j at each sample; σ per point, since the corrected area shrinks as the box travels), weighted by
1/σ (the residual τ/σ − model/σ: the stress fluctuates in proportion to σ). The samples
of one curve are serially correlated (the DEM's stress fluctuates over many samples), so the
Jacobian covariance alone would be far too narrow. The residuals' lag-1 autocorrelation ρ (pooled
over the curves) gives the effective sample size of an AR(1) process, n_eff = n (1 − ρ)/(1 + ρ);
the covariance is scaled by n / n_eff and the t intervals use n_eff − 3 degrees of freedom
(tested for coverage on synthetic curves with AR(1) noise, ``tests/analysis/test_shear_fit.py``).

Also the Mohr–Coulomb lines of the curves' peaks and residuals (ordinary least squares of τ on σ
over the curves, t intervals on N − 2 degrees of freedom): the peak line is what a brittle,
bonded snow gives at failure, the residual one what it keeps after its bonds broke.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np
from scipy import stats

from ._nls import r_squared, scaled_curve_fit, t_intervals


@dataclass(frozen=True)
class ShearFit:
    """Janosi–Hanamoto parameters (SI: c [Pa], phi [rad], K [m]) with standard errors and
    ``confidence`` intervals; ``rho`` the residuals' lag-1 autocorrelation, ``n_eff`` the
    effective number of independent samples, ``r2`` the fit's R²."""

    cohesion_Pa: float
    friction_angle_rad: float
    shear_modulus_m: float
    stderr: dict
    ci: dict
    confidence: float
    n_points: int
    n_curves: int
    rho: float
    n_eff: float
    r2: float
    rms_residual_Pa: float
    covariance: list  # 3 x 3, (c [Pa], phi [rad], K [m]), AR(1)-scaled
    at_bound: tuple = ()  # parameters that ended on a bound (K at 10x the longest travel: no saturation seen)

    @property
    def friction_angle_deg(self) -> float:
        return math.degrees(self.friction_angle_rad)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["friction_angle_deg"] = self.friction_angle_deg
        d["ci"]["friction_angle_deg"] = [math.degrees(x) for x in self.ci["friction_angle_rad"]]
        return d

    def params(self):
        """:class:`tiresnow.terramechanics.ShearParams` (c clipped at 0: a negative intercept
        within its interval of 0 is no cohesion)."""
        from tiresnow.terramechanics import ShearParams

        return ShearParams(max(self.cohesion_Pa, 0.0), self.friction_angle_rad, self.shear_modulus_m)


def janosi_hanamoto_stress(j, sigma, c, phi, k):
    """τ = (c + σ tan φ)(1 − exp(−j/K)) [Pa] for j ≥ 0 [m], σ [Pa]."""
    return (c + np.asarray(sigma) * math.tan(phi)) * (1.0 - np.exp(-np.asarray(j) / k))


def _lag1(residuals_by_curve):
    num = den = 0.0
    for r in residuals_by_curve:
        r = np.asarray(r, float) - np.mean(r)
        num += float(np.sum(r[1:] * r[:-1]))
        den += float(np.sum(r * r))
    return num / den if den > 0 else 0.0


def fit_janosi_hanamoto(curves, confidence=0.95) -> ShearFit:
    """Fit c, φ, K to shear curves.

    ``curves``: a list of ``(j, sigma, tau)`` arrays (one per shear run, samples in time order;
    j ≥ 0 [m], σ > 0 [Pa], τ [Pa]). At least two curves at different σ (c and φ are not separable
    from one)."""
    js, ss, ts, lens = [], [], [], []
    for j, s, t in curves:
        j, s, t = (np.asarray(a, float) for a in (j, s, t))
        if not (j.shape == s.shape == t.shape and j.ndim == 1 and len(j) >= 5):
            raise ValueError("each shear curve needs equal-length 1-D j, sigma, tau with >= 5 samples")
        ok = np.isfinite(j) & np.isfinite(s) & np.isfinite(t) & (j >= 0)
        js.append(j[ok]), ss.append(s[ok]), ts.append(t[ok]), lens.append(int(ok.sum()))
    if len(lens) < 2:
        raise ValueError(f"need shear curves at >= 2 normal stresses to separate c from phi; got {len(lens)}")
    means = [float(np.mean(s)) for s in ss]
    if np.ptp(means) <= 0.05 * max(means):
        raise ValueError(f"the curves' normal stresses {means} Pa differ by < 5 %: c and phi are not separable")
    j, s, t = np.concatenate(js), np.concatenate(ss), np.concatenate(ts)

    # start: a Mohr-Coulomb line through each curve's upper plateau, K from the 63 % rise
    plateau = [np.percentile(tt, 90) for tt in ts]
    slope, icept = np.polyfit(means, plateau, 1)
    phi0 = math.atan(max(slope, 1e-3))
    c0 = max(icept, 0.01 * max(plateau))
    k0 = float(np.median([jj[np.argmax(tt >= 0.63 * p)] if np.any(tt >= 0.63 * p) else jj[-1] / 3
                          for jj, tt, p in zip(js, ts, plateau)]))
    k0 = max(k0, 1e-3 * float(j.max()))

    def model(x, c, phi, k):  # weighted by 1/sigma: the DEM's stress fluctuations scale with sigma
        return janosi_hanamoto_stress(x[0], x[1], c, phi, k) / x[1]

    x = np.vstack([j, s])
    k_max = 10.0 * float(j.max())  # beyond this the curve is a straight line: K is not identified
    p, cov = scaled_curve_fit(model, x, t / s, [c0, phi0, min(k0, 0.5 * k_max)],
                              lower=[-np.inf, 0.0, 1e-9], upper=[np.inf, 0.5 * math.pi - 1e-6, k_max])
    at_bound = [name for name, val, hi in (("friction_angle_rad", p[1], 0.5 * math.pi - 1e-6),
                                           ("shear_modulus_m", p[2], k_max)) if val >= hi * (1 - 1e-6)]
    resid = t / s - model(x, *p)
    splits = np.cumsum(lens)[:-1]
    rho = min(max(_lag1(np.split(resid, splits)), 0.0), 0.999)
    n = len(t)
    n_eff = max(n * (1.0 - rho) / (1.0 + rho), 4.0)
    cov = cov * n / n_eff
    se = np.sqrt(np.diag(cov))
    lo, hi, _ = t_intervals(p, se, max(int(n_eff) - 3, 1), confidence)
    lo[1], hi[1] = max(lo[1], 0.0), min(hi[1], 0.5 * math.pi)  # an interval reaching past a domain end
    lo[2] = max(lo[2], 0.0)                                    # stops there (phi in [0, 90 deg], K > 0)
    r2, _ = r_squared(t, resid * s, 3)
    names = ("cohesion_Pa", "friction_angle_rad", "shear_modulus_m")
    return ShearFit(float(p[0]), float(p[1]), float(p[2]),
                    stderr=dict(zip(names, map(float, se))),
                    ci={k: [float(a), float(b)] for k, a, b in zip(names, lo, hi)},
                    confidence=float(confidence), n_points=int(n), n_curves=len(lens), rho=float(rho),
                    n_eff=float(n_eff), r2=float(r2), rms_residual_Pa=float(np.sqrt(np.mean((resid * s) ** 2))),
                    covariance=cov.tolist(), at_bound=tuple(at_bound))


def mohr_coulomb_line(normal_stress, shear_stress, confidence=0.95) -> dict:
    """τ = c + σ tan φ by OLS over points (e.g. each curve's peak): c [Pa], φ [rad and deg] with t
    intervals on N − 2 dof (NaN intervals for N = 2, where the line is exact)."""
    x = np.asarray(normal_stress, float)
    y = np.asarray(shear_stress, float)
    if len(x) < 2 or np.ptp(x) <= 0:
        raise ValueError("a Mohr-Coulomb line needs >= 2 distinct normal stresses")
    res = stats.linregress(x, y)
    dof = len(x) - 2
    tq = stats.t.ppf(0.5 + 0.5 * confidence, dof) if dof > 0 else float("nan")
    c_ci = [res.intercept - tq * res.intercept_stderr, res.intercept + tq * res.intercept_stderr] if dof > 0 \
        else [float("nan")] * 2
    s_ci = [res.slope - tq * res.stderr, res.slope + tq * res.stderr] if dof > 0 else [float("nan")] * 2
    phi = math.atan(res.slope)
    return {"cohesion_Pa": float(res.intercept), "friction_angle_rad": float(phi),
            "friction_angle_deg": math.degrees(phi), "tan_phi": float(res.slope),
            "ci": {"cohesion_Pa": [float(v) for v in c_ci], "tan_phi": [float(v) for v in s_ci],
                   "friction_angle_deg": [math.degrees(math.atan(v)) if math.isfinite(v) else float("nan")
                                          for v in s_ci]},
            "n": int(len(x)), "r2": float(res.rvalue**2), "confidence": float(confidence)}
