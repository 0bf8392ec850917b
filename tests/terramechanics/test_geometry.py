import math

import pytest

from tiresnow.terramechanics import (
    angular_speed_from_slip,
    contact_geometry,
    contact_regime,
    parse_tire_size,
    slip,
    wong_slip,
)


def test_study_tire_size():
    t = parse_tire_size("205/55R16")
    assert t.width == pytest.approx(0.205)
    assert t.aspect_ratio == pytest.approx(0.55)
    assert t.rim_diameter == pytest.approx(16 * 0.0254)
    # R = 16 * 0.0254 / 2 + 0.55 * 0.205 = 0.2032 + 0.11275 = 0.31595 m
    assert t.unloaded_radius == pytest.approx(0.31595, abs=1e-12)
    assert t.to_dict()["unloaded_radius"] == pytest.approx(0.31595)


@pytest.mark.parametrize(
    "code,width,rim_in", [("P215/60 R15 94H", 0.215, 15), ("225/45ZR17", 0.225, 17), (" 175/70r13 ", 0.175, 13)]
)
def test_other_size_codes(code, width, rim_in):
    t = parse_tire_size(code)
    assert t.width == pytest.approx(width)
    assert t.rim_diameter == pytest.approx(rim_in * 0.0254)


@pytest.mark.parametrize("code", ["205-55R16", "205/55", "R16", "", "205/55R", "20/55R16", "205/55R99", "205/5R16"])
def test_malformed_size_codes(code):
    with pytest.raises(ValueError, match="size_code"):
        parse_tire_size(code)


def test_size_code_must_be_string():
    with pytest.raises(ValueError, match="size_code"):
        parse_tire_size(205)


def test_slip_hand_worked_and_inverse():
    # omega = 10 rad/s, R = 0.316 m: omega R = 3.16 m/s; v = 3 m/s -> s = 0.16/3 = 0.05333...
    assert slip(10.0, 3.0, 0.316) == pytest.approx(0.16 / 3.0, rel=1e-12)
    for s in (-0.2, 0.0, 0.05, 0.15):
        assert slip(angular_speed_from_slip(s, 3.0, 0.316), 3.0, 0.316) == pytest.approx(s, abs=1e-14)
    assert wong_slip(0.25) == pytest.approx(0.2)  # i = s/(1+s)
    with pytest.raises(ValueError, match="ground_speed"):
        slip(10.0, 0.0, 0.316)
    with pytest.raises(ValueError, match="slip_ratio"):
        wong_slip(-1.0)


def test_contact_angles_hand_worked():
    r = 0.3
    h0 = r * (1 - math.cos(math.radians(30)))  # entry at 30 degrees
    g = contact_geometry(h0, 0.0, r)
    assert g.theta_f == pytest.approx(math.radians(30), rel=1e-12)
    assert g.l_f == pytest.approx(0.15, rel=1e-12)  # R sin 30° = 0.15 m
    assert g.theta_r == 0.0 and g.l_r == 0.0 and g.regime == "no_rear_contact"
    g1 = contact_geometry(h0, 1.0, r)
    assert g1.theta_r == pytest.approx(g1.theta_f) and g1.contact_length == pytest.approx(0.3)
    assert g1.regime == "symmetric"
    assert contact_geometry(h0, 0.5, r).regime == "partial_rebound"
    assert contact_geometry(h0, 0.5, r).h1 == pytest.approx(0.5 * h0)


@pytest.mark.parametrize("lam", [-0.1, 1.2, float("nan")])
def test_rebound_ratio_outside_unit_interval(lam):
    with pytest.raises(ValueError, match="rebound_ratio"):
        contact_geometry(0.02, lam, 0.3)
    with pytest.raises(ValueError, match="rebound_ratio"):
        contact_regime(lam)


@pytest.mark.parametrize("h0", [0.0, -0.01, 0.3, 0.5])
def test_sinkage_outside_radius(h0):
    with pytest.raises(ValueError, match=r"h0 must satisfy 0 < h0 < radius"):
        contact_geometry(h0, 0.0, 0.3)
