"""Janosi–Hanamoto fit: recovers known c, φ, K from synthetic shear curves, and its intervals cover
the truth at the stated rate when the noise is serially correlated (as a DEM curve's is)."""

import math

import numpy as np
import pytest

from tiresnow.analysis.shear_fit import fit_janosi_hanamoto, janosi_hanamoto_stress, mohr_coulomb_line

TRUE = dict(c=3000.0, phi=math.radians(28.0), k=0.006)
SIGMAS = (25e3, 50e3, 100e3, 150e3)


def ar1(rng, n, rho, sd):
    e = np.empty(n)
    e[0] = rng.normal(0, sd)
    innov = sd * math.sqrt(1 - rho * rho)
    for i in range(1, n):
        e[i] = rho * e[i - 1] + rng.normal(0, innov)
    return e


def curves(rng, rho=0.0, rel_sd=0.0, n=300):
    out = []
    for s in SIGMAS:
        j = np.linspace(0, 0.04, n)
        sig = s * 0.2 / (0.2 - j)  # the corrected area shrinks with the travel
        tau = janosi_hanamoto_stress(j, sig, TRUE["c"], TRUE["phi"], TRUE["k"])
        out.append((j, sig, tau + ar1(rng, n, rho, rel_sd * s * math.tan(TRUE["phi"]))))
    return out


def test_exact_curves_recover_parameters():
    fit = fit_janosi_hanamoto(curves(np.random.default_rng(0)))
    assert fit.cohesion_Pa == pytest.approx(TRUE["c"], rel=1e-6)
    assert fit.friction_angle_rad == pytest.approx(TRUE["phi"], rel=1e-8)
    assert fit.shear_modulus_m == pytest.approx(TRUE["k"], rel=1e-8)


def test_interval_coverage_with_correlated_noise():
    """95 % intervals must cover the truth in roughly 95 % of replicates; without the AR(1)
    correction (rho = 0.9) they would cover it in well under half."""
    rng = np.random.default_rng(2)
    hits = np.zeros(3)
    reps = 120
    for _ in range(reps):
        fit = fit_janosi_hanamoto(curves(rng, rho=0.9, rel_sd=0.05, n=200))
        for k, (name, true) in enumerate((("cohesion_Pa", TRUE["c"]), ("friction_angle_rad", TRUE["phi"]),
                                          ("shear_modulus_m", TRUE["k"]))):
            lo, hi = fit.ci[name]
            hits[k] += lo <= true <= hi
    cover = hits / reps
    assert np.all(cover >= 0.85), cover  # measured 0.92-0.94 (200 replicates); 0.30-0.34 uncorrected
    assert 0.8 < fit.rho < 0.95


def test_one_normal_stress_refused():
    c = curves(np.random.default_rng(0))[:1]
    with pytest.raises(ValueError, match=">= 2 normal stresses"):
        fit_janosi_hanamoto(c)


def test_mohr_coulomb_line_exact():
    s = np.array(SIGMAS)
    line = mohr_coulomb_line(s, 2000.0 + s * math.tan(math.radians(30)))
    assert line["cohesion_Pa"] == pytest.approx(2000.0)
    assert line["friction_angle_deg"] == pytest.approx(30.0)
