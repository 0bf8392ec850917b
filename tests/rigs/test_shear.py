"""The shear-box rig: fidelity floors refused naming the key; on a frictional, cohesionless bed
the rig obeys Coulomb's closed form (the peak shear stress at a second normal stress is σ tan φ of
the friction angle measured at the first, no intercept), the upper and lower box carry equal and
opposite shear forces (momentum balance), and the shear plane carries the lid's load (dead load
plus the damper's resistance to the lid's motion) plus the grains above it (vertical balance)."""

import math

import numpy as np
import pandas as pd
import pytest

from tiresnow.config import ConfigError, load_config
from tiresnow.rigs.shear import check_shear_fidelity, make_shear_bed, run_shear_test

BOX = {"box_length_m": 0.14, "box_width_m": 0.14, "box_height_m": 0.084, "load_ramp_s": 0.05, "settle_s": 0.03,
       "shear_speed_m_s": 0.2, "shear_displacement_m": 0.015}


def cohesionless_config(**shear):
    return load_config(overrides={
        # the paper's 100 MPa grains: sigma/E <= 6e-4, the rigid-grain limit in which Coulomb's constant
        # friction angle holds (with the default 10 MPa grains the 60 kPa box's stress ratio is 18 % below
        # the 20 kPa one's: soft grains squash instead of dilating; measured)
        "snow": {"particle_radius_m": 0.007, "young_modulus_Pa": 1.0e8, "cohesion_energy_density_J_m3": 0.0,
                 "bonds": {"enabled": False},
                 "pressure_sintering": {"pressure_Pa": 0.0}},
        "shear_test": {**BOX, **shear}, "recording": {"enabled": False}})


@pytest.mark.parametrize("key, value, floor", [("box_length_m", 0.12, "fidelity floor is 10"),
                                               ("box_width_m", 0.1, "fidelity floor is 10"),
                                               ("box_height_m", 0.07, "fidelity floor is 6"),
                                               ("shear_displacement_m", 0.05, "0.25 of shear_test.box_length_m"),
                                               ("shear_gap_m", 0.011, "1.5 grain radii")])
def test_floors_refused_naming_the_key(key, value, floor):
    cfg = cohesionless_config()
    cfg["shear_test"][key] = value
    with pytest.raises(ValueError) as err:
        check_shear_fidelity(cfg)
    msg = str(err.value)
    assert f"shear_test.{key}" in msg and floor in msg and "\n" not in msg
    with pytest.raises(ConfigError, match=f"shear_test.{key}"):  # refused before any job, by the config check
        from tiresnow.config import check_fidelity

        check_fidelity(cfg)


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    cfg = cohesionless_config()
    bed = make_shear_bed(cfg)
    out = tmp_path_factory.mktemp("shear")
    res = {}
    for sigma in (20e3, 60e3):
        s = run_shear_test(cfg, bed, sigma, out / f"s{int(sigma)}", progress=False)
        res[sigma] = (s, pd.read_csv(out / f"s{int(sigma)}" / "timeseries.csv"))
    return cfg, bed, res


def test_coulomb_closed_form_on_cohesionless_bed(runs):
    _, _, res = runs
    (s1, _), (s2, _) = res[20e3], res[60e3]
    tan_phi = s1["peak_shear_stress_Pa"] / s1["peak_normal_stress_Pa"]
    assert 0.2 < tan_phi < 1.5  # a frictional bed: some friction angle
    predicted = s2["peak_normal_stress_Pa"] * tan_phi
    assert s2["peak_shear_stress_Pa"] == pytest.approx(predicted, rel=0.15)


def test_momentum_and_vertical_balance(runs):
    cfg, bed, res = runs
    s = cfg["shear_test"]
    for sigma, (summ, ts) in res.items():
        assert summ["force_balance"] < 0.05
        step = s["shear_speed_m_s"] * cfg["dem"]["output_interval_s"]  # one sample of travel
        assert ts["shear_displacement_m"].max() == pytest.approx(s["shear_displacement_m"], abs=step)
        sh = ts[(ts["time_s"] >= summ["shear_start_s"]) & (ts["shear_displacement_m"] > 0)]
        load = sigma * s["box_length_m"] * s["box_width_m"]
        # the lid carries the dead load plus its damper's resistance c v (v: the lid's rise); the plane
        # carries that plus the grains above it
        v = np.gradient(sh["dilation_m"].to_numpy(), sh["time_s"].to_numpy())
        lid = load + s["damping_N_s_m"] * v  # N_c = F + c v: the damper resists the lid's motion
        weight = 9.81 * 600.0 * bed.packing_fraction() * s["box_length_m"] * s["box_width_m"] * 0.5 * bed.surface_height
        assert np.mean(sh["normal_force_N"].to_numpy() - lid) == pytest.approx(weight, abs=0.03 * load)
        # corrected area: sigma * A(u) is the normal force
        assert np.allclose(sh["normal_stress_Pa"] * sh["area_m2"], sh["normal_force_N"], rtol=1e-9)
        assert np.allclose(sh["area_m2"], s["box_width_m"] * (s["box_length_m"] - sh["shear_displacement_m"]), rtol=1e-9)
