"""The run picture (tiresnow.rigs.snapshot): the grains it picks for each view, the body's
outline, and the colours it draws, on synthetic beds with known answers."""

from __future__ import annotations

import numpy as np
import pytest
from matplotlib import colormaps

from tiresnow.rigs.snapshot import body_outline, section_mask, snapshot_figure, top_layer, write_snapshot

R_GRAIN = 0.01


def lattice(nx=40, ny=20, layers=2):
    """Grains on a square lattice of spacing 2r, ``layers`` deep (z = r, 3r, ...)."""
    x, y, z = np.meshgrid(np.arange(nx), np.arange(ny), np.arange(layers), indexing="ij")
    p = np.stack([x, y, z], -1).reshape(-1, 3) * 2 * R_GRAIN + R_GRAIN
    return p.astype(float), np.full(len(p), R_GRAIN)


def test_top_layer_is_the_highest_grain_of_every_column():
    p, r = lattice(layers=3)
    # jitter within the cells so that the binning, not the lattice, does the work
    p[:, :2] += np.random.default_rng(0).uniform(-0.3, 0.3, (len(p), 2)) * R_GRAIN
    idx = top_layer(p, r, 2 * R_GRAIN)
    assert len(idx) == 40 * 20
    assert np.allclose(p[idx, 2], 5 * R_GRAIN)  # all from the top (third) layer
    assert np.all(np.diff(p[idx, 2] + r[idx]) >= 0)  # drawn lowest first


def test_section_keeps_the_slab_only():
    p, _ = lattice()
    m = section_mask(p, 0.2, 0.05)
    assert np.all(np.abs(p[m, 1] - 0.2) < 0.025) and np.all(np.abs(p[~m, 1] - 0.2) >= 0.025)


def _tire_rotation():
    # the rig's convention: third column = the body's axis (here world y)
    return np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])


@pytest.mark.parametrize("kind", ["tire", "plate"])
def test_body_outline_is_the_projected_cylinder(kind):
    R, hw, e, c = 0.3, 0.1, 0.03, np.array([0.5, 0.2, 0.4])
    rot = _tire_rotation() if kind == "tire" else np.eye(3)
    xz = body_outline(R, hw, e, c, rot, "xz")
    xy = body_outline(R, hw, e, c, rot, "xy")
    for ring in (xz, xy):
        assert np.allclose(ring[0], ring[-1])  # closed
    if kind == "tire":  # side: a circle of radius R; top: the 2R x 2hw tread rectangle
        d = np.hypot(xz[:, 0] - c[0], xz[:, 1] - c[2])
        assert d.max() == pytest.approx(R, rel=1e-6) and d.min() > 0.98 * R
        assert np.ptp(xy[:, 0]) == pytest.approx(2 * R, rel=1e-6) and np.ptp(xy[:, 1]) == pytest.approx(2 * hw, rel=1e-6)
    else:  # plate: the other way round
        d = np.hypot(xy[:, 0] - c[0], xy[:, 1] - c[1])
        assert d.max() == pytest.approx(R, rel=1e-6) and d.min() > 0.98 * R
        assert np.ptp(xz[:, 0]) == pytest.approx(2 * R, rel=1e-6) and np.ptp(xz[:, 1]) == pytest.approx(2 * hw, rel=1e-6)


def test_picture_is_coloured_by_displacement_like_the_recording(tmp_path):
    """Left half of the bed pushed down 0.1 m (past the -0.05 m end of the range), right half
    untouched: the top view shows coolwarm's low end on the left and its middle on the right,
    and the side section the same at the section's depth."""
    ref, r = lattice(nx=60, ny=30)
    pos = ref.copy()
    pos[pos[:, 0] < 0.6, 2] -= 0.1
    fig = snapshot_figure(pos, r, ref)
    fig.canvas.draw()
    img = np.asarray(fig.canvas.buffer_rgba())[..., :3] / 255.0
    h = img.shape[0]
    low = np.array(colormaps["coolwarm"](0.0)[:3])
    mid = np.array(colormaps["coolwarm"](0.5)[:3])

    def colour_at(ax, x, y, half=1):
        px, py = ax.transData.transform((x, y))
        row, col = int(round(h - py)), int(round(px))
        return img[row - half:row + half + 1, col - half:col + half + 1].reshape(-1, 3).mean(0)

    side, top = fig.axes[0], fig.axes[1]
    for ax, y_left, y_right in ((top, 0.31, 0.31), (side, -0.1 + 3 * R_GRAIN, 3 * R_GRAIN)):
        # on a grain centre of each half (lattice points: odd multiples of r)
        assert np.linalg.norm(colour_at(ax, 0.31, y_left) - low) < 0.08
        assert np.linalg.norm(colour_at(ax, 0.91, y_right) - mid) < 0.08

    path = write_snapshot(tmp_path / "snapshot.png", pos, r, ref, dpi=60)
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and not list(tmp_path.glob(".*tmp*"))


def test_frames_read_back_from_a_recording_are_the_ones_logged(tmp_path):
    """read_frames returns each logged frame's time, positions, radii, colours and body pose."""
    from tiresnow.rigs.meshes import rounded_cylinder_mesh
    from tiresnow.rigs.recording import RunRecorder
    from tiresnow.rigs.snapshot import read_frames, sequence_figure

    ref, r = lattice(nx=10, ny=5)
    rot = _tire_rotation()
    path = tmp_path / "recording.rrd"
    logged = []
    with RunRecorder(path, frame_interval_s=0.01) as rec:
        v, f = rounded_cylinder_mesh(0.1, 0.03, 0.01, axis="z")
        rec.log_static_body("tire", v, f, color=(40, 40, 40))
        for k in range(4):
            t = 0.01 * k
            pos = ref + [0.0, 0.0, -0.02 * k]
            rec.log_particles(t, pos, r)
            rec.log_body_pose("tire", t, [0.1 * k, 0.05, 0.2], rot)
            logged.append((t, pos, rec._colors(pos[:, 2] - ref[:, 2])))
    frames, mesh = read_frames(path, body="tire")
    assert len(frames) == 4 and mesh.shape == v.shape
    for fr, (t, pos, colours) in zip(frames, logged):
        assert fr["time_s"] == pytest.approx(t, abs=1e-9)
        assert np.allclose(fr["positions"], pos, atol=1e-6) and np.allclose(fr["radii"], r)
        assert np.array_equal(fr["colors"], colours)
        assert np.allclose(fr["position"], [0.1 * round(t / 0.01), 0.05, 0.2], atol=1e-6)
        assert np.allclose(fr["rotation"], rot, atol=1e-6)
    fig = sequence_figure(frames, mesh, n=3)
    assert [ax.get_title(loc="left") for ax in fig.axes] == ["t = 0.000 s", "t = 0.020 s", "t = 0.030 s"]
