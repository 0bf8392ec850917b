"""Traction analysis: the brush parameters from the shear box saturate where the closed form says,
the interface limit keeps the snow's shear stiffness, saturation slips are claimed only inside the
studied range, and the tire kinematics recover the imposed slip."""

import math

import numpy as np
import pandas as pd
import pytest

from tiresnow import terramechanics as tm
from tiresnow.analysis import traction as tr

R, B = 0.31595, 0.205
SHEAR = tm.ShearParams(5e3, math.radians(30.0), 0.01)


def test_brush_from_box_saturates_at_three_K_over_a():
    load, h0, lam = 4000.0, 0.022, 0.8
    a, mu, cp = tr.brush_parameters(load, h0, lam, R, B, SHEAR)
    sx = 3 * SHEAR.shear_modulus / a  # full sliding from sigma_x = 3K/a (theta = a / 3K)
    s_sat = sx / (1 - sx)
    assert tm.brush_longitudinal_force(s_sat * 1.001, load, a, cp, mu) == pytest.approx(mu * load, rel=1e-12)
    s_half = 0.5 * sx / (1 - 0.5 * sx)  # theta sigma_x = 1/2: Fx = mu Fz (1 - (1 - 1/2)^3)
    assert tm.brush_longitudinal_force(s_half, load, a, cp, mu) == pytest.approx(mu * load * (1 - 0.5**3), rel=1e-12)
    sigma = load / (B * 2 * a)
    assert mu == pytest.approx((SHEAR.cohesion + sigma * math.tan(SHEAR.friction_angle)) / sigma)


def test_interface_limit_keeps_initial_stiffness():
    load, h0, lam = 4000.0, 0.022, 0.8
    eff, limit = tr.effective_shear(SHEAR, load, h0, lam, R, B, 0.3)
    a = tm.snow_contact_half_length(h0, lam, R)
    sigma = load / (B * 2 * a)
    snow = SHEAR.cohesion + sigma * math.tan(SHEAR.friction_angle)
    assert limit == "interface" and eff.cohesion == 0.0 and math.tan(eff.friction_angle) == pytest.approx(0.3)
    assert 0.3 * sigma / eff.shear_modulus == pytest.approx(snow / SHEAR.shear_modulus, rel=1e-12)
    same, which = tr.effective_shear(SHEAR, load, h0, lam, R, B, 5.0)  # a grippier interface: the snow shears
    assert which == "snow" and same == SHEAR


def _cells(traction):
    rows = []
    for s, t in zip((0.05, 0.1, 0.15), traction):
        rows.append({"load_N": 3000.0, "slip": s, "sinkage_m": 0.02, "rebound_ratio": 0.5, "traction_N": t,
                     "motion_resistance_N": 100.0, "longitudinal_force_N": t - 100.0, "torque_Nm": 0.3 * t})
    return pd.DataFrame(rows)


def test_dem_saturation_only_inside_studied_range():
    from tiresnow.analysis.shear_fit import ShearFit

    fit = ShearFit(5e3, math.radians(30), 0.01, {}, {}, 0.95, 100, 2, 0.5, 30.0, 0.99, 1.0,
                   covariance=np.diag([1e4, 1e-6, 1e-8]).tolist())
    soil = tm.BekkerParams(4e5, 6e6, 1.2)
    rising = _cells([600.0, 800.0, 1000.0])
    curves = tr.traction_curves(rising, soil, fit, radius=R, width=B, slips=np.linspace(0, 1, 11), n_draws=5,
                                interface_friction=0.45)
    sat = tr.saturation_slips(curves, rising, fit, radius=R, width=B, interface_friction=0.45)
    dem = sat[sat["source"] == "dem"].iloc[0]
    assert math.isnan(dem["saturation_slip"]) and "not reached" in dem["note"]
    m = curves[curves["source"] != "dem"]
    assert (m["extrapolated"] == ((m["slip"] < 0.05) | (m["slip"] > 0.15))).all()
    flat = _cells([900.0, 1000.0, 1001.0])
    sat2 = tr.saturation_slips(tr.traction_curves(flat, soil, fit, radius=R, width=B, slips=[0.1], n_draws=3),
                               flat, fit, radius=R, width=B)
    assert sat2[sat2["source"] == "dem"].iloc[0]["saturation_slip"] == pytest.approx(0.1)


def test_kinematics_recover_imposed_slip():
    tire_test = {"drop_time_s": 0.1, "speed_m_s": 3.0}
    t = np.linspace(0, 0.3, 151)
    x = 0.2 + np.where(t > 0.12, 3.0 * (t - 0.12), 0.0)
    k = tr.tire_kinematics(pd.DataFrame({"time_s": t, "x_m": x}), 0.1, tire_test, R)
    late = k[k["time_s"] > 0.15]
    assert np.allclose(late["speed_m_s"], 3.0) and np.allclose(late["slip"], 0.1)
    assert k.loc[k["time_s"] < 0.1, "omega_rad_s"].eq(0).all()
