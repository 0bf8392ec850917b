"""Plate-sinkage rig: physical sanity that would fail if the rig or the snow were wrong."""

import json
import math

import pandas as pd
import pytest

from tiresnow.rigs import make_plate_bed, run_plate_test, summarize_rrd


@pytest.fixture(scope="module")
def bed(cfg):
    return make_plate_bed(cfg)


@pytest.fixture(scope="module")
def runs(cfg, bed, tmp_path_factory):
    out = {}
    for radius, load in ((0.07, 500.0), (0.07, 1000.0), (0.1, 1000.0)):
        d = tmp_path_factory.mktemp(f"plate_{radius}_{load}")
        out[(radius, load)] = (run_plate_test(cfg, bed, radius, load, d, progress=False), d)
    return out


def test_a_plate_at_rest_stays_there_when_held_longer(runs, cfg, bed, tmp_path):
    """'At rest' is tested by what it means, not by the criterion that declares it: the same plate
    held four times as long (a stricter hold) settles at the same sinkage, within a tenth of a
    grain radius, and every plate sits above the floor's reach."""
    for (radius, load), (s, _) in runs.items():
        assert s["equilibrium"], (radius, load)
        assert 0 < s["sinkage_m"] < 0.5 * s["bed_depth_m"]
    p = cfg["plate_test"]
    strict = {**cfg, "plate_test": {**p, "equilibrium_hold_s": 4 * p["equilibrium_hold_s"],
                                    "max_time_s": p["max_time_s"] + 4 * p["equilibrium_hold_s"]}}
    s0 = runs[(0.07, 1000.0)][0]
    s1 = run_plate_test(strict, bed, 0.07, 1000.0, tmp_path, progress=False)
    assert s1["sim_time_s"] > s0["sim_time_s"]
    assert s1["sinkage_m"] == pytest.approx(s0["sinkage_m"], abs=0.1 * cfg["snow"]["particle_radius_m"])


def test_the_sinkage_zero_is_the_plates_first_contact(runs, bed):
    """The zero is the highest grain top under the face (where the plate first touches), above
    the mean of the column maxima by the surface roughness (less than a grain diameter)."""
    s = runs[(0.07, 1000.0)][0]
    r = float(bed.radii.mean())
    assert 0 <= s["zero_offset_m"] < 2 * r
    assert s["surface_m"] == pytest.approx(s["surface_mean_m"] + s["zero_offset_m"])


def test_sinkage_rises_with_load_and_falls_with_plate_size(runs):
    z = {k: v[0]["sinkage_m"] for k, v in runs.items()}
    assert z[(0.07, 1000.0)] > z[(0.07, 500.0)]
    assert z[(0.1, 1000.0)] < z[(0.07, 1000.0)]


def test_outputs_are_complete_and_consistent(runs):
    s, d = runs[(0.07, 1000.0)]
    assert json.loads((d / "summary.json").read_text()) == s
    ts = pd.read_csv(d / "timeseries.csv")
    assert list(ts.columns) == ["time_s", "depth_m", "contact_force_N", "velocity_m_s", "load_N"]
    assert ts["time_s"].is_monotonic_increasing and ts["time_s"].iloc[-1] == pytest.approx(s["sim_time_s"], abs=0.01)
    assert s["pressure_Pa"] == pytest.approx(1000.0 / (math.pi * 0.07**2))
    assert not list(d.glob(".*tmp*"))  # no temporary left behind
    assert (d / "snapshot.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"  # the last-frame picture
    rrd = summarize_rrd(d / "recording.rrd")
    assert {"/particles", "/bodies/plate", "/plots/depth_m", "/plots/contact_force_N"} <= set(rrd["entities"])
    assert rrd["frames"]["/particles"] >= 5 and rrd["frames"]["/plots/depth_m"] == len(ts)
    assert rrd["size_bytes"] < 5e6


def test_too_small_a_plate_is_refused_naming_the_floor(cfg, bed, tmp_path):
    with pytest.raises(ValueError, match="fidelity floor is 10"):
        run_plate_test(cfg, bed, 0.05, 1000.0, tmp_path)
    with pytest.raises(ValueError, match="load_N must be > 0"):
        run_plate_test(cfg, bed, 0.1, -1.0, tmp_path)
    assert not any(tmp_path.iterdir())


def test_unload_step_rebounds_inside_the_loading_curve(runs, cfg):
    """The unload step (tiresnow/rigs/unload.py): the plate comes to rest again at the lowered load,
    the snow springs back, but not past the loading curve (a dissipative bed: the 1000 N plate
    unloaded to 500 N stays deeper than the 500 N plate loaded on the same bed), and k_u is the
    secant of the two rest states."""
    frac = cfg["plate_test"]["unload"]["to_load_fraction"]
    for (radius, load), (s, d) in runs.items():
        assert s["unload_equilibrium"], (radius, load)
        assert s["unload_contact_force_N"] == pytest.approx(frac * load, rel=0.05)
        assert 0 < s["unload_rebound_m"] < s["sinkage_m"]
        area = math.pi * radius**2
        secant = (s["contact_force_N"] - s["unload_contact_force_N"]) / area / s["unload_rebound_m"]
        assert s["unloading_modulus_Pa_m"] == pytest.approx(secant, rel=1e-9)
        ts = pd.read_csv(d / "timeseries.csv")
        assert ts["load_N"].iloc[-1] == pytest.approx(frac * load)  # the applied-load column follows the unload
    assert runs[(0.07, 1000.0)][0]["unload_sinkage_m"] > runs[(0.07, 500.0)][0]["sinkage_m"]


def footprint_error(bed, radius, share):
    """Relative standard error of a column's density counted by grain centres in the footprint of a
    disk of ``radius`` (the 1/``share`` of it inside the simulated bed), from the grains alone:
    the N grains of the column put each its whole mass in or out by where its centre lies, so the
    N_e = N 4 r / R of them whose centre lies within a grain radius r of the disk's edge fall in or
    out as a coin does (variance N_e / 4), and the grains' masses scatter by their CV (variance
    N CV^2): sigma = sqrt(N_e / 4 + N CV^2) / N. For the CI bed (r = 7 mm, radii +-10 %, a
    quarter disk): 3.4 % at R = 0.07 m (N = 111), 2.1 % at R = 0.1 m (N = 226); the same
    footprints at the bed's three other corners scatter by 3.8 % and 2.6 %."""
    m = bed.material.density * 4 / 3 * math.pi * bed.radii**3
    n = bed.bulk_density() * bed.surface_height * math.pi * radius**2 / share / m.mean()
    n_edge = n * 4 * float(bed.radii.mean()) / radius
    return math.sqrt(n_edge / 4 + n * (m.std() / m.mean()) ** 2) / n


def test_the_snow_under_a_loaded_plate_is_denser_than_the_bed_and_keeps_its_mass(runs, cfg, bed):
    """Before loading, the column under the disk holds the bed's own mass per unit area (an
    independent measure: the packed bed's solid fraction times its mean height, over the column's
    height, the first contact, which the surface's roughness puts above the mean surface), to 2.5
    times the error of counting whole grains in a footprint (:func:`footprint_error`: 8.5 % at
    R = 0.07 m, 5.2 % at 0.1 m; this bed is off by +0.8 % and +3.2 %): a footprint 10 % too large
    fails at 0.1 m (-6.2 %), one 10 % too small, or drawn half a grain inside the disk's edge, at
    both (+12 %, +15 %; +12 %, +11 %). Under the load it is denser (the plate compacts, never
    dilates, what it rests on) and holds at most the mass it had (grains leave a loaded column
    sideways, none are pulled in). A wrong footprint area, column height or grain mass fails."""
    share = 4.0 if cfg["plate_test"]["symmetry"] == "quarter" else 1.0
    for (radius, load), (s, _) in runs.items():
        expected = bed.bulk_density() * s["surface_mean_m"] / s["surface_m"]
        tol = 2.5 * footprint_error(bed, radius, share)
        assert s["density_before_kg_m3"] == pytest.approx(expected, rel=tol), (radius, load, tol)
        assert s["density_under_plate_kg_m3"] > s["density_before_kg_m3"]
        assert 0.7 < s["column_mass_retained"] <= 1.02
