import pytest

from tiresnow.terramechanics import (
    FrictionTable,
    brush_longitudinal_force,
    brush_slip_stiffness,
    contact_geometry,
    snow_brush_force,
    snow_contact_half_length,
)

A, CP = 0.05, 1.0e7  # half-length [m], bristle stiffness [N/m^2]


def test_slip_stiffness_hand_worked():
    # C = 2 c_p a^2 = 2 * 1e7 * 0.0025 = 5e4 N; at s = 1e-5 the force is C sigma_x to O(theta sigma)
    assert brush_slip_stiffness(A, CP) == pytest.approx(5.0e4)
    s = 1e-5
    assert brush_longitudinal_force(s, 4000.0, A, CP, 0.5) == pytest.approx(5.0e4 * s / (1 + s), rel=1e-4)


def test_mid_range_hand_worked():
    # mu Fz = 2000 N, theta = 5e4 / (3 * 2000) = 8.3333; sigma_x = 0.06 -> theta sigma = 0.5
    # Fx = 3 * 2000 * 0.5 * (1 - 0.5 + 0.25/3) = 1750 N;  s = sigma/(1 - sigma) = 0.06/0.94
    assert brush_longitudinal_force(0.06 / 0.94, 4000.0, A, CP, 0.5) == pytest.approx(1750.0, rel=1e-12)


def test_sliding_limit_continuity_and_symmetry():
    sigma_sl = 6000.0 / 5.0e4  # 1/theta
    s_sl = sigma_sl / (1 - sigma_sl)
    assert brush_longitudinal_force(s_sl * (1 - 1e-9), 4000.0, A, CP, 0.5) == pytest.approx(2000.0, rel=1e-8)
    assert brush_longitudinal_force(0.5, 4000.0, A, CP, 0.5) == 2000.0  # full sliding: mu Fz
    for sig in (0.02, 0.08, 0.3):  # odd in sigma_x: s(-sigma) = -sigma/(1+sigma)
        fp = brush_longitudinal_force(sig / (1 - sig), 4000.0, A, CP, 0.5)
        fm = brush_longitudinal_force(-sig / (1 + sig), 4000.0, A, CP, 0.5)
        assert fm == pytest.approx(-fp, rel=1e-12)


def test_friction_table_and_callable():
    table = FrictionTable(slip=(0.05, 0.10, 0.15), mu=(0.21, 0.23, 0.24))
    assert table(0.075) == pytest.approx(0.22)
    assert table(0.0) == 0.21 and table(0.5) == 0.24  # held beyond the ends
    f_tab = brush_longitudinal_force(0.5, 4000.0, A, CP, table)
    f_fun = brush_longitudinal_force(0.5, 4000.0, A, CP, lambda s: 0.24)
    assert f_tab == pytest.approx(0.24 * 4000.0) == f_fun
    with pytest.raises(ValueError, match="strictly increasing"):
        FrictionTable(slip=(0.1, 0.05), mu=(0.2, 0.2))
    with pytest.raises(ValueError, match="mu must be"):
        FrictionTable(slip=(0.1, 0.2), mu=(0.2, -0.1))


def test_snow_contact_length_from_sinkage_geometry():
    r, h0 = 0.31595, 0.025
    g0, g1 = contact_geometry(h0, 0.0, r), contact_geometry(h0, 1.0, r)
    assert snow_contact_half_length(h0, 0.0, r) == pytest.approx(0.5 * g0.l_f)
    assert snow_contact_half_length(h0, 1.0, r) == pytest.approx(g1.l_f)
    # a longer contact is stiffer: more force at the same small slip
    f0 = snow_brush_force(0.01, 4000.0, h0, 0.0, r, CP, 0.23)
    f1 = snow_brush_force(0.01, 4000.0, h0, 1.0, r, CP, 0.23)
    assert f1 > f0 > 0
    a = 0.5 * g0.l_f
    assert f0 == pytest.approx(brush_longitudinal_force(0.01, 4000.0, a, CP, 0.23))


def test_bad_inputs():
    with pytest.raises(ValueError, match="load must be >= 0"):
        brush_longitudinal_force(0.1, -1.0, A, CP, 0.3)
    with pytest.raises(ValueError, match="slip_ratio must be > -1"):
        brush_longitudinal_force(-1.0, 100.0, A, CP, 0.3)
    with pytest.raises(ValueError, match="friction must be >= 0"):
        brush_longitudinal_force(0.1, 100.0, A, CP, lambda s: -0.1)
    with pytest.raises(ValueError, match="bristle_stiffness"):
        brush_longitudinal_force(0.1, 100.0, A, 0.0, 0.3)
