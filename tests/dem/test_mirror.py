"""Mirror planes by images (tiresnow.dem.mirror) against the symmetric whole domain they stand for.

A bonded bed of grains with bonds across the plane and a plate centred on it is built twice: as
the whole, mirror-symmetric configuration (the real half and its reflection, every bond and its
mirror), and as the real half with the mirror plane (the plate at half its mass and load). Over
1 200 steps, with the bed pressed until bonds break and the grains slide, the real grains follow
the same trajectories to round-off, the plate the same path, and the half plate carries half the
whole plate's contact force. The same for two planes (a quarter, the double image near the axis),
and with rolling resistance, cohesion and sintering of pressed pairs on. A sphere that comes
within a pair's reach of the plane gets its image between chunks; one that outran the band is
refused in one line.
"""

import numpy as np
import pytest

import tiresnow.dem as dem
from tiresnow.dem.mirror import reflect
from tiresnow.dem.simulation import HealthError

R = 0.004
SPACING = 2.1 * R
GRAIN = dem.Material(young_modulus=2e7, density=600.0, friction=0.5, rolling_friction=0.1, restitution=0.3,
                     cohesion_energy_density=2e3)
PLATE = dem.Material(young_modulus=2e8, friction=0.3)
BOND = dem.BondModel(young_modulus=2e6, tensile_strength=5e3, shear_strength=5e3, gap_tolerance=0.3)
SINTER = dem.BondModel(young_modulus=2e6, tensile_strength=5e4, shear_strength=5e4, gap_tolerance=0.0)
SINTER_PRESSURE = 5e4


def _lattice(nx, ny, nz, quarter, seed=1, y0=0.5 * SPACING):
    """A jittered cubic lattice on the positive side of y = 0 (and of x = 0 when ``quarter``): the
    grains nearest a plane sit ``y0`` from it (by default 0.05 R from touching their own image, so
    bonds form across it)."""
    rng = np.random.default_rng(seed)
    g = np.stack(np.meshgrid(np.arange(nx), np.arange(ny), np.arange(nz), indexing="ij"), -1).reshape(-1, 3)
    x0 = 0.5 * SPACING if quarter else 2 * R
    pos = np.column_stack([x0 + SPACING * g[:, 0], y0 + SPACING * g[:, 1], R * 1.05 + SPACING * g[:, 2]])
    pos += rng.uniform(-0.02, 0.02, pos.shape) * R
    radii = R * (1 + rng.uniform(-0.03, 0.03, len(pos)))
    return pos, radii


def _sim(rolling="epsd"):
    return dem.Simulation([GRAIN, PLATE], rolling_model=rolling, dt=2e-6, domain=((-1, -1, -1), (1, 1, 1)))


def _walls(sim, lx, ly, lo_x, lo_y):
    sim.add_plane((0, 0, 0), (0, 0, 1), 1)
    sim.add_plane((lx, 0, 0), (-1, 0, 0), 1)
    sim.add_plane((0, ly, 0), (0, -1, 0), 1)
    if lo_x is not None:
        sim.add_plane((lo_x, 0, 0), (1, 0, 0), 1)
    if lo_y is not None:
        sim.add_plane((0, lo_y, 0), (0, 1, 0), 1)


def _plate(sim, centre, top, share, load=60.0):
    return sim.add_body(dem.disk(0.02, 0.006, position=(*centre, top + 0.003 + 1e-4), material=1, mass=0.2 / share,
                                 free=(False, False, True, False, False, False),
                                 load=([0.0, 4e-4], [[0, 0, 0, 0, 0, 0], [0, 0, -load / share, 0, 0, 0]]),
                                 damping=5.0 / share))


def _pair(quarter, sinter=False, rolling="epsd", bond=BOND, y0=0.5 * SPACING):
    """(half or quarter with mirror planes, the whole domain, real count, reflection codes)."""
    nx, ny, nz = (5, 4, 4) if quarter else (9, 4, 4)
    pos, radii = _lattice(nx, ny, nz, quarter, y0=y0)
    lx = pos[:, 0].max() + 2 * R
    ly = pos[:, 1].max() + 2 * R
    top = (pos[:, 2] + radii).max()
    codes = (1, 2, 3) if quarter else (2,)
    half = _sim(rolling)
    half.add_spheres(pos, radii)
    half.add_mirror_planes(("x", "y") if quarter else "y")
    _walls(half, lx, ly, None if quarter else 0.0, None)
    whole = _sim(rolling)
    whole.add_spheres(np.concatenate([pos] + [reflect(pos, c) for c in codes]), np.tile(radii, 1 + len(codes)))
    _walls(whole, lx, ly, -lx if quarter else 0.0, -ly)
    for sim in (half, whole):
        if bond is not None:
            sim.add_bonds(bond)
        if sinter:
            sim.enable_pressure_sintering(SINTER, SINTER_PRESSURE, 1e-4)
    share = 4.0 if quarter else 2.0
    centre = (0.0, 0.0) if quarter else (0.5 * lx, 0.0)
    plates = (_plate(half, centre, top, share), _plate(whole, centre, top, 1.0))
    return half, whole, len(pos), codes, plates, share


def _bond_set(sim, n, codes):
    """The bonds of ``sim`` as (i, j, code) over the real grains (code 0: both real)."""
    out = set()
    for i, j in sim.bonds_ij.tolist():
        code = 0
        if j >= sim.n_real:  # half with images
            k = j - sim.n_real
            j, code = int(sim._img_src[k]), int(sim._img_code[k])
        elif j >= n:  # whole: the mirrored copies follow the real grains, one block per code
            code = [1, 2, 3][j // n - 1] if sim.n_real > 2 * n else 2
            j = j % n
        if i < n:
            out.add((i, j, code))
    return out


@pytest.mark.parametrize("quarter", [False, True], ids=["half", "quarter"])
def test_the_half_domain_follows_the_whole_one_to_round_off(quarter):
    half, whole, n, codes, (ph, pw), share = _pair(quarter)
    assert half.n_real == n and whole.n_real == whole.n_particles
    assert half.n_particles > n  # the band's images
    # the same bond network, across the plane included (whole: the real grains' bonds to any grain)
    cross = {b for b in _bond_set(half, n, codes) if b[2]}
    assert cross and _bond_set(half, n, codes) == _bond_set(whole, n, codes)
    top0 = (whole.positions[:, 2] + whole.radii).max()
    for _ in range(6):
        half.run_steps(200)
        whole.run_steps(200)
        scale = np.abs(whole.positions[:n]).max()
        assert np.abs(half.positions[:n] - whole.positions[:n]).max() < 1e-11 * scale
        vs = np.abs(whole.velocities[:n]).max()
        assert np.abs(half.velocities[:n] - whole.velocities[:n]).max() < 1e-8 * vs + 1e-12
        assert np.abs(half.angular_velocities[:n] - whole.angular_velocities[:n]).max() < \
            1e-8 * np.abs(whole.angular_velocities[:n]).max() + 1e-9
        assert half.body(ph).position[2] == pytest.approx(whole.body(pw).position[2], rel=1e-12)
        assert share * half.body(ph).contact_force[2] == pytest.approx(whole.body(pw).contact_force[2], rel=1e-8)
    # the plate went in and broke bonds (the test is not of a bed at rest), mirrored in both
    assert whole.body(pw).position[2] - 0.003 < top0 - 0.1 * R  # its face below the bed's top as packed
    assert half.bonds_broken_total > 0
    # the images are their sources, reflected (position, velocity; spin as a pseudo-vector)
    k = np.arange(half.n_real, half.n_particles)
    src, code = half._img_src, half._img_code
    for c in set(code.tolist()):
        m = code == c
        s = np.array([-1.0 if c & 1 else 1.0, -1.0 if c & 2 else 1.0, 1.0])
        assert np.array_equal(half.positions[k[m]], half.positions[src[m]] * s)
        assert np.array_equal(half.velocities[k[m]], half.velocities[src[m]] * s)
        assert np.array_equal(half.angular_velocities[k[m]], half.angular_velocities[src[m]] * s * s.prod())


def test_sintering_across_the_plane_follows_the_whole_domain():
    # no glued bonds; the grains nearest the plane 0.02 R from their images: pressed, they sinter to them
    half, whole, n, codes, (ph, pw), share = _pair(False, sinter=True, rolling="cdt", bond=None, y0=1.02 * R)
    for _ in range(6):
        half.run_steps(200)
        whole.run_steps(200)
    necks = _bond_set(half, n, codes)
    assert half.bonds_sintered_total == len(necks) and any(code for _, _, code in necks)  # across the plane too
    assert necks == _bond_set(whole, n, codes)  # the same necks as the whole domain's
    scale = np.abs(whole.positions[:n]).max()
    assert np.abs(half.positions[:n] - whole.positions[:n]).max() < 1e-11 * scale
    assert share * half.body(ph).contact_force[2] == pytest.approx(whole.body(pw).contact_force[2], rel=1e-8)


def test_a_sphere_entering_the_band_gets_its_image_and_one_that_outran_it_is_refused():
    sim = dem.Simulation([GRAIN], dt=2e-6, gravity=(0, 0, 0), domain=((-1, -1, -1), (1, 1, 1)))
    sim.add_spheres([[0.05, 0.05, 0.05], [0.05, 0.2, 0.05]], R, velocities=[[0, -2.0, 0], [0, 0, 0]])
    sim.add_mirror_planes("y", band=0.03)
    assert sim.n_particles == 2  # both beyond the band
    sim.run_steps(6000)  # 12 ms at 2 m/s: 24 mm, the first now within the band
    assert sim.n_particles == 3 and sim.image_index(0, 2) == 2 and sim.image_index(1, 2) == -1
    assert sim.positions[2].tolist() == (sim.positions[0] * [1, -1, 1]).tolist()
    sim.run_steps(7000)  # it meets its own image: turned back, never across
    assert sim.positions[0, 1] > 0 and sim.velocities[0, 1] > 0
    fast = dem.Simulation([GRAIN], dt=2e-6, gravity=(0, 0, 0), domain=((-1, -1, -1), (1, 1, 1)))
    fast.add_spheres([[0.05, 0.05, 0.05]], R, velocities=[[0, -40.0, 0]])
    fast.add_mirror_planes("y", band=0.03)
    with pytest.raises(HealthError, match=r"sphere 0 came within a pair's reach .* of the plane y = 0 without its image"):
        fast.run_steps(600)  # 48 mm in one chunk


def test_mirror_planes_refuse_bad_arguments():
    sim = dem.Simulation([GRAIN])
    with pytest.raises(ValueError, match="add the spheres first"):
        sim.add_mirror_planes("y")
    sim.add_spheres([[0.0, -0.01, 0.0]], R)
    with pytest.raises(ValueError, match="positive side of y = 0"):
        sim.add_mirror_planes("y")
    with pytest.raises(ValueError, match="one or both of"):
        sim.add_mirror_planes("z")
    ok = dem.Simulation([GRAIN])
    ok.add_spheres([[0.0, 0.01, 0.0]], R)
    with pytest.raises(ValueError, match="band must exceed"):
        ok.add_mirror_planes("y", band=R)
    ok.add_mirror_planes("y")
    with pytest.raises(ValueError, match="before the mirror planes"):
        ok.add_spheres([[0.0, 0.05, 0.0]], R)
