"""Wong's unloading modulus k_u from the plate runs' unload steps, with intervals.

Each plate load at rest with an unload step (a dead-load run, or a step of a load staircase with its
unload-reload cycle) gives one secant k_u,i = (p_u − p_a)/(z_u − z_a) between its loaded and its
unloaded rest states (:mod:`tiresnow.rigs.unload`). Over the loads, by ordinary least squares:

    k_u = k_0 + A_u z_u                    (Wong's form: the modulus grows with the unloading depth)

with t intervals on N − 2 degrees of freedom, and the mean k_u with its t interval on N − 1 (the
constant-modulus alternative, used when the slope's interval contains 0). The points are taken
as independent, one rest state each. They all come from one bed, the steps of a staircase from one
column loaded in turn, so the intervals are that bed's (as Bekker's NLS intervals over runs are),
not an interval over beds.
"""

from __future__ import annotations

import numpy as np
from scipy import stats


def unloading_modulus_from_states(p_u, z_u, p_a, z_a):
    """k_u = (p_u − p_a) / (z_u − z_a) [Pa/m]; NaN where the plate did not spring back (z_a >= z_u)."""
    p_u, z_u, p_a, z_a = (np.asarray(a, float) for a in (p_u, z_u, p_a, z_a))
    dz = z_u - z_a
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(dz > 0, (p_u - p_a) / dz, np.nan)


def fit_unloading_modulus(z_u, k_u, confidence=0.95) -> dict:
    """Fit k_u = k_0 + A_u z_u over runs (z_u [m], k_u [Pa/m]); NaN entries are dropped.

    Returns {"k0_Pa_m", "A_u_Pa_m2", "ci": {...}, "mean_Pa_m", "mean_ci", "n", "r2",
    "slope_significant", "model": "linear" | "constant"}: ``model`` is the form the intervals
    support (linear when the slope's interval excludes 0)."""
    z = np.asarray(z_u, float)
    k = np.asarray(k_u, float)
    ok = np.isfinite(z) & np.isfinite(k)
    z, k = z[ok], k[ok]
    n = len(k)
    if n < 3:
        raise ValueError(f"need >= 3 plate runs with an unload step at rest to fit k_u; got {n}")
    mean = float(k.mean())
    tq1 = stats.t.ppf(0.5 + 0.5 * confidence, n - 1)
    half = tq1 * float(k.std(ddof=1)) / np.sqrt(n)
    out = {"mean_Pa_m": mean, "mean_ci": [mean - half, mean + half], "n": int(n), "confidence": float(confidence)}
    if np.ptp(z) > 0:
        res = stats.linregress(z, k)
        tq = stats.t.ppf(0.5 + 0.5 * confidence, n - 2)
        ci_a = [res.slope - tq * res.stderr, res.slope + tq * res.stderr]
        ci_0 = [res.intercept - tq * res.intercept_stderr, res.intercept + tq * res.intercept_stderr]
        sig = not (ci_a[0] <= 0.0 <= ci_a[1])
        out.update({"k0_Pa_m": float(res.intercept), "A_u_Pa_m2": float(res.slope),
                    "ci": {"k0_Pa_m": [float(x) for x in ci_0], "A_u_Pa_m2": [float(x) for x in ci_a]},
                    "r2": float(res.rvalue**2), "slope_significant": bool(sig),
                    "model": "linear" if sig else "constant"})
    else:
        out.update({"k0_Pa_m": mean, "A_u_Pa_m2": 0.0, "ci": {"k0_Pa_m": out["mean_ci"], "A_u_Pa_m2": [0.0, 0.0]},
                    "r2": float("nan"), "slope_significant": False, "model": "constant"})
    return out


def unloading_modulus_at(fit: dict, z_u):
    """k_u [Pa/m] at unloading depth ``z_u`` [m] from :func:`fit_unloading_modulus` (its supported form)."""
    if fit["model"] == "linear":
        return fit["k0_Pa_m"] + fit["A_u_Pa_m2"] * np.asarray(z_u, float)
    return fit["mean_Pa_m"] + 0.0 * np.asarray(z_u, float)
