"""Tests of the rerun recording layer of the rigs and of the body meshes.

Recordings are written with synthetic numpy data and read back with
``rerun.chunk.RrdReader`` (through ``summarize_rrd``), so no DEM is needed.
"""

from __future__ import annotations

import subprocess
import sys
from collections import Counter

import numpy as np
import pytest

from tiresnow.rigs.meshes import rounded_cylinder_mesh, rounded_cylinder_volume, signed_volume
from tiresnow.rigs.recording import RunRecorder
from tiresnow.rigs.rrd import find_rrd, summarize_rrd
from tiresnow.rigs.viewer import view, viewer_command

# ---------------------------------------------------------------------- meshes

SHAPES = [
    # (radius, half_width, edge_radius, axis): tire, sharp plate, rounded plate, sphere, tall
    (0.30, 0.10, 0.05, "y"),
    (0.10, 0.01, 0.0, "z"),
    (0.10, 0.01, 0.01, "z"),
    (0.20, 0.20, 0.20, "x"),
    (0.10, 0.30, 0.10, "y"),
]
AXIS_INDEX = {"x": 0, "y": 1, "z": 2}


@pytest.mark.parametrize("radius, half_width, edge_radius, axis", SHAPES)
def test_mesh_extents_match_radius_and_half_width(radius, half_width, edge_radius, axis):
    v, f = rounded_cylinder_mesh(radius, half_width, edge_radius, axis=axis)
    assert v.dtype == np.float32 and v.shape[1] == 3
    assert f.dtype == np.uint32 and f.shape[1] == 3
    a = AXIS_INDEX[axis]
    radial = [i for i in range(3) if i != a]
    np.testing.assert_allclose(v[:, a].min(), -half_width, rtol=1e-6)
    np.testing.assert_allclose(v[:, a].max(), half_width, rtol=1e-6)
    np.testing.assert_allclose(np.linalg.norm(v[:, radial], axis=1).max(), radius, rtol=1e-6)


@pytest.mark.parametrize("radius, half_width, edge_radius, axis", SHAPES)
def test_mesh_is_closed_outward_and_has_the_analytic_volume(radius, half_width, edge_radius, axis):
    v, f = rounded_cylinder_mesh(radius, half_width, edge_radius, axis=axis)
    # Closed, consistently wound: each directed edge once, and its reverse once.
    directed = Counter()
    for t in f.astype(np.int64):
        for i in range(3):
            directed[(t[i], t[(i + 1) % 3])] += 1
    assert max(directed.values()) == 1
    assert all((b, a) in directed for a, b in directed)
    vol = signed_volume(v, f)
    exact = rounded_cylinder_volume(radius, half_width, edge_radius)
    assert vol > 0.0
    assert vol == pytest.approx(exact, rel=0.02)
    assert vol < exact  # inscribed polygon


def test_analytic_volume_limits():
    assert rounded_cylinder_volume(0.2, 0.1, 0.0) == pytest.approx(2 * np.pi * 0.2**2 * 0.1)
    assert rounded_cylinder_volume(0.2, 0.2, 0.2) == pytest.approx(4 / 3 * np.pi * 0.2**3)


def test_mesh_rejects_edge_radius_beyond_half_width():
    with pytest.raises(ValueError):
        rounded_cylinder_mesh(0.3, 0.1, 0.11)
    with pytest.raises(ValueError):
        rounded_cylinder_mesh(0.3, 0.1, -0.01)


# ------------------------------------------------------------------- recording


def _rotation_z(angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _write_synthetic(path, *, n=5000, n_frames=20, max_particles=1000, color_by="displacement_z", seed=0):
    """A run of n_frames particle frames, a tire with changing pose and 3 series."""
    rng = np.random.default_rng(42)
    p0 = rng.uniform([-0.5, -0.2, 0.0], [0.5, 0.2, 0.3], size=(n, 3))
    radii = rng.uniform(0.004, 0.006, size=n)
    rec = RunRecorder(path, max_particles=max_particles, frame_interval_s=0.01, color_by=color_by, seed=seed)
    v, f = rounded_cylinder_mesh(0.3, 0.1, 0.05, axis="y")
    rec.log_static_body("tire", v, f, color=(60, 60, 60))
    logged = []
    dt = 0.001
    for step in range(n_frames * 10):
        t = step * dt
        rec.log_scalars(t, {"sinkage_m": -0.1 * t, "force/z_N": 100.0 * t, "force/x_N": 5.0 * t})
        if rec.should_log_frame(t):
            pos = p0 + np.array([0.0, 0.0, -0.2 * t])
            vel = np.broadcast_to([0.0, 0.0, -0.2], (n, 3))
            rec.log_particles(t, pos, radii, vel)
            rec.log_body_pose("tire", t, [0.5 * t, 0.0, 0.35], _rotation_z(t))
            logged.append(pos)
    rec.close()
    return rec, logged


EXPECTED_ENTITIES = {
    "/particles",
    "/bodies/tire",
    "/plots/sinkage_m",
    "/plots/force/z_N",
    "/plots/force/x_N",
    "/legend",
}


def test_recording_reads_back_with_entities_frames_and_subset(tmp_path):
    path = tmp_path / "run" / "run.rrd"
    rec, logged = _write_synthetic(path)
    assert len(logged) == 20 and rec.n_frames == 20

    s = summarize_rrd(path)
    assert s["application_id"] == "tiresnow"
    assert EXPECTED_ENTITIES <= set(s["entities"])
    assert s["frames"]["/particles"] == 20
    assert s["frames"]["/bodies/tire"] == 20
    for key in ("sinkage_m", "force/z_N", "force/x_N"):
        assert s["frames"][f"/plots/{key}"] == 200
    assert s["frames"]["/legend"] == 0  # static
    assert s["max_points"]["/particles"] == 1000 <= rec.max_particles
    assert s["has_blueprint"]


def test_particle_subset_is_fixed_seeded_and_what_is_stored(tmp_path):
    from rerun.chunk import RrdReader

    rec, logged = _write_synthetic(tmp_path / "a.rrd", n_frames=3)
    idx = rec.particle_indices
    assert len(idx) == 1000 and np.all(np.diff(idx) > 0)
    again, _ = _write_synthetic(tmp_path / "b.rrd", n_frames=3)
    other, _ = _write_synthetic(tmp_path / "c.rrd", n_frames=3, seed=1)
    np.testing.assert_array_equal(again.particle_indices, idx)
    assert not np.array_equal(other.particle_indices, idx)

    # Every stored frame holds exactly the same subset of the logged positions.
    # Chunks come back in no particular time order: sort rows by sim_time.
    stored = []
    for chunk in RrdReader(tmp_path / "a.rrd").stream():
        if chunk.entity_path == "/particles" and not chunk.is_static:
            batch = chunk.to_record_batch()
            times = batch.column("sim_time").cast("int64").to_pylist()
            rows = batch.column("Points3D:positions").to_pylist()
            stored += [(t, np.asarray(row, dtype=np.float32)) for t, row in zip(times, rows, strict=True)]
    stored = [row for _, row in sorted(stored, key=lambda item: item[0])]
    assert len(stored) == 3
    for pos, got in zip(logged, stored, strict=True):
        np.testing.assert_allclose(got, pos[idx].astype(np.float32), rtol=0, atol=1e-7)


def test_frame_gate_follows_the_interval_grid_without_drift(tmp_path):
    with RunRecorder(tmp_path / "g.rrd", frame_interval_s=0.01) as rec:
        pos = np.zeros((10, 3))
        # 0.0007 s ticks do not divide the 0.01 s interval; last tick at 0.6993 s.
        times = 0.0007 * np.arange(1, 1000)
        for t in times:
            if rec.should_log_frame(t):
                assert rec.should_log_frame(t)  # pure query: asking twice is harmless
                rec.log_particles(t, pos, 0.005)
        # The first tick, then the first tick past each of 0.01, 0.02, ..., 0.69 s.
        assert rec.n_frames == 1 + 69


def test_speed_colouring_needs_velocities_and_fixed_particle_count(tmp_path):
    with RunRecorder(tmp_path / "s.rrd", color_by="speed") as rec:
        with pytest.raises(ValueError, match="velocities"):
            rec.log_particles(0.0, np.zeros((5, 3)), 0.005)
        rec.log_particles(0.0, np.zeros((5, 3)), 0.005, np.ones((5, 3)))
        with pytest.raises(ValueError, match="particle count"):
            rec.log_particles(0.01, np.zeros((6, 3)), 0.005, np.ones((6, 3)))
        with pytest.raises(ValueError):
            rec.log_scalars(0.0, {"bad key": 1.0})


def test_colours_use_the_documented_fixed_range(tmp_path):
    from rerun.chunk import RrdReader

    path = tmp_path / "c.rrd"
    ref = np.zeros((3, 3))
    with RunRecorder(path, reference_positions=ref) as rec:
        lo, hi = rec.color_range
        assert (lo, hi) == (-0.05, 0.05)
        # below range, inside, above range
        rec.log_particles(0.0, np.array([[0, 0, -1.0], [0, 0, 0.0], [0, 0, 1.0]]), 0.005)
        rec.log_particles(0.01, np.array([[0, 0, lo], [0, 0, 0.0], [0, 0, hi]]), 0.005)
    colors = []
    for chunk in RrdReader(path).stream():
        if chunk.entity_path == "/particles" and not chunk.is_static:
            colors += chunk.to_record_batch().column("Points3D:colors").to_pylist()
    assert len(colors) == 2
    assert colors[0] == colors[1]  # clipped to the end colours of the fixed range
    assert colors[0][0] != colors[0][2]


def test_default_sized_run_stays_under_5_mb(tmp_path):
    """3000 particles x 100 frames + 3 series x 2000 samples (the default budget).

    Worst case for size: random-walk positions (incompressible float mantissas)
    and speed colours spread over the whole colour range.
    """
    rng = np.random.default_rng(0)
    n, n_frames, n_samples = 6000, 100, 2000
    p0 = rng.uniform(0.0, 0.3, size=(n, 3))
    radii = rng.uniform(0.004, 0.006, size=n)
    path = tmp_path / "default.rrd"
    with RunRecorder(path, color_by="speed") as rec:  # defaults: 3000 particles, 0.01 s frames
        v, f = rounded_cylinder_mesh(0.3, 0.1, 0.05)
        rec.log_static_body("tire", v, f, color=(60, 60, 60))
        dt = rec.frame_interval_s * n_frames / n_samples
        for k in range(n_samples):
            t = k * dt
            rec.log_scalars(t, {"a": np.sin(t), "b": np.cos(t), "c": t})
            if rec.should_log_frame(t):
                pos = p0 + 1e-3 * rng.standard_normal((n, 3))
                vel = rng.uniform(-0.3, 0.3, size=(n, 3))
                rec.log_particles(t, pos, radii, vel)
                rec.log_body_pose("tire", t, [t, 0.0, 0.3], np.eye(3))
    s = summarize_rrd(path)
    assert s["frames"]["/particles"] == n_frames
    assert s["max_points"]["/particles"] == 3000
    print(f"default-sized run: {s['size_bytes'] / 1e6:.2f} MB")
    assert s["size_bytes"] <= 5_000_000


def test_rerun_cli_verifies_the_file(tmp_path):
    path = tmp_path / "v.rrd"
    _write_synthetic(path, n=500, n_frames=2, max_particles=100)
    cmd = [sys.executable, "-m", "rerun", "rrd", "verify", str(path)]
    out = subprocess.run(cmd, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr


# ---------------------------------------------------------------------- viewer


def test_view_binds_localhost_only_and_finds_the_rrd(tmp_path, capsys):
    run_dir = tmp_path / "results" / "run1"
    (run_dir / "rerun").mkdir(parents=True)
    rrd = run_dir / "rerun" / "run.rrd"
    rrd.write_bytes(b"")
    assert find_rrd(run_dir) == rrd
    cmd = viewer_command(run_dir)
    i = cmd.index("--bind")
    assert cmd[i + 1] == "127.0.0.1"
    assert cmd[-1] == str(rrd)
    assert view(run_dir, dry_run=True) == 0
    assert "--bind 127.0.0.1" in capsys.readouterr().out

    (run_dir / "rerun" / "other.rrd").write_bytes(b"")
    with pytest.raises(ValueError, match="several"):
        find_rrd(run_dir)
    with pytest.raises(FileNotFoundError):
        find_rrd(tmp_path / "empty_dir_that_does_not_exist")


def test_viewer_cli_still_has_the_bind_flag():
    out = subprocess.run([sys.executable, "-m", "rerun", "--help"], capture_output=True, text=True)
    assert out.returncode == 0
    assert "--bind" in out.stdout
