"""Settled beds: packing, reproducibility, save/load, static balance of the floor and of a loaded disk."""

import numpy as np
import pytest

import tiresnow.dem as dem
from tiresnow.dem.packing import load_bed, pack_bed

SNOW = dem.Material(young_modulus=1e7, restitution=0.3, friction=0.5, rolling_friction=0.1)


@pytest.fixture(scope="module")
def bed():
    return pack_bed((0.08, 0.08), 0.04, 0.004, SNOW, seed=7, n_chunks=2)


def test_bed_is_settled_trimmed_and_plausibly_packed(bed):
    top = bed.positions[:, 2] + bed.radii
    assert top.max() <= bed.height + 1e-12
    assert (bed.positions[:, 2] - bed.radii).min() > -1e-3  # nothing sank through the floor
    assert 0.40 < bed.packing_fraction() < 0.64
    assert bed.bulk_density() == pytest.approx(bed.packing_fraction() * 600.0)


def test_same_seed_same_bed_and_save_load_round_trip(bed, tmp_path):
    again = pack_bed((0.08, 0.08), 0.04, 0.004, SNOW, seed=7, n_chunks=2)
    assert np.array_equal(again.positions, bed.positions)
    other = pack_bed((0.08, 0.08), 0.04, 0.004, SNOW, seed=8, n_chunks=2)
    assert not np.array_equal(other.radii[:50], bed.radii[:50])
    bed.save(tmp_path / "bed.npz")
    back = load_bed(tmp_path / "bed.npz")
    assert np.array_equal(back.positions, bed.positions) and back.material == bed.material


def _static(bed, rolling="epsd", walls_friction=None):
    wall = dem.Material(young_modulus=1e7, restitution=0.3, friction=0.5, rolling_friction=0.1)
    inter = None if walls_friction is None else {(0, 1): {"friction": walls_friction}}
    sim = dem.Simulation([SNOW, wall], rolling_model=rolling, interactions=inter,
                         domain=((-0.1, -0.1, -0.1), (0.2, 0.2, 0.3)))
    bed.add_to(sim, wall_material=1)
    return sim


def test_walls_carry_the_weight_of_a_static_bed(bed):
    """Static bed: the walls' vertical reactions sum to the weight (within 1 %); with frictional
    side walls part of it hangs on them (Janssen), with frictionless ones the floor takes it all."""
    for friction, floor_share in ((None, (0.9, 1.0)), (0.0, (0.99, 1.01))):
        sim = _static(bed, walls_friction=friction)
        sim.run(0.4)
        weight = sim.masses.sum() * 9.81
        walls = -sum(sim.plane_load(k)[2] for k in range(5))
        v_rms = np.sqrt((sim.velocities**2).sum(1).mean())
        assert v_rms < 1e-3  # static (a loose surface grain may still rattle)
        assert walls == pytest.approx(weight, rel=0.01)
        assert floor_share[0] * weight < -sim.plane_load(0)[2] < floor_share[1] * weight


def test_disk_under_dead_load_comes_to_rest_with_contact_force_balancing_it(bed):
    sim = _static(bed)
    surface = bed.surface_height
    load = 20.0
    plate = sim.add_body(dem.disk(0.025, 0.01, position=(0.04, 0.04, surface + 0.0051), mass=0.2, damping=50.0,
                                  free=(False, False, True, False, False, False),
                                  load=((0.0, 0.05, 1.0), np.outer([0.0, 1.0, 1.0], [0, 0, -load, 0, 0, 0]))))
    sim.run(0.4)
    view = sim.body(plate)
    assert abs(view.velocity[2]) < 1e-3
    assert view.contact_force[2] == pytest.approx(load, rel=0.01)
    # normal and tangential parts add up to the total
    np.testing.assert_allclose(view.normal_force + view.tangential_force, view.contact_force, atol=1e-9)


def test_a_bed_still_moving_is_refused_rather_than_returned_as_settled():
    from tiresnow.dem.packing import PackingError

    with pytest.raises(PackingError, match="did not come to rest within max_settle_time=0.02 s"):
        pack_bed((0.08, 0.08), 0.04, 0.004, SNOW, seed=7, n_chunks=2, max_settle_time=0.02)


def test_a_porous_skeleton_keeps_a_fraction_of_the_grains_all_bonded_and_at_rest():
    model = dem.BondModel(young_modulus=1.5e6, tensile_strength=5e5, shear_strength=5e5)
    dense = pack_bed((0.08, 0.08), 0.04, 0.004, SNOW, seed=7, n_chunks=2, bond_model=model)
    porous = pack_bed((0.08, 0.08), 0.04, 0.004, SNOW, seed=7, n_chunks=2, bond_model=model, removed_fraction=0.3)
    assert porous.n_particles < 0.75 * dense.n_particles
    assert porous.packing_fraction() < 0.8 * dense.packing_fraction()
    bonded = np.zeros(porous.n_particles, bool)
    bonded[porous.bond_pairs.reshape(-1)] = True
    assert bonded.all()  # no loose grain inside the skeleton
    with pytest.raises(ValueError, match="removed_fraction"):
        pack_bed((0.08, 0.08), 0.04, 0.004, SNOW, removed_fraction=0.3)  # no bonds


def test_random_gas_is_overlap_free_and_clear_of_walls_floor_and_mirror_plane():
    """The Poisson-disk gas: centres 2.02 r_max apart at least (any radii up to r_max fit), 1.01 r_max
    inside the box's sides and floor (so a grain on a mirror plane's side clears its own image),
    as many as asked, the lowest of the fill, and dense enough (> 0.27 of the box its centres
    fill) to keep the column short."""
    from scipy.spatial import cKDTree

    from tiresnow.dem.packing import _poisson_gas

    r, rmax, lx, ly, n = 0.004, 0.0044, 0.1, 0.06, 900
    pos = _poisson_gas(lx, ly, n, r, rmax, np.random.default_rng(3))
    assert pos.shape == (n, 3)
    d, _ = cKDTree(pos).query(pos, k=2)
    assert d[:, 1].min() >= 2.02 * rmax * (1 - 1e-12)
    gap = 1.01 * rmax * (1 - 1e-12)
    assert pos[:, :2].min() >= gap and pos[:, 2].min() >= gap
    assert (pos[:, 0] <= lx - gap).all() and (pos[:, 1] <= ly - gap).all()
    assert np.all(np.diff(pos[:, 2]) >= 0)
    solid = n * 4 / 3 * np.pi * r**3
    inner = (lx - 2 * gap) * (ly - 2 * gap) * (pos[:, 2].max() - gap)  # the box the centres may fill
    assert solid / inner > 0.27
    again = _poisson_gas(lx, ly, n, r, rmax, np.random.default_rng(3))
    assert np.array_equal(again, pos)


def test_random_insertion_settles_reproducibly_and_its_mirror_plane_keeps_grains_on_their_side():
    flat = pack_bed((0.08, 0.08), 0.04, 0.004, SNOW, seed=7, n_chunks=2, insertion="random")
    assert (flat.positions[:, 2] + flat.radii).max() <= flat.height + 1e-12
    assert 0.40 < flat.packing_fraction() < 0.64
    again = pack_bed((0.08, 0.08), 0.04, 0.004, SNOW, seed=7, n_chunks=2, insertion="random")
    assert np.array_equal(again.positions, flat.positions)
    half = pack_bed((0.08, 0.04), 0.04, 0.004, SNOW, seed=7, n_chunks=2, insertion="random", mirror=("y",))
    # a grain reaching across the plane would overlap its own image: the images push it back
    assert (half.positions[:, 1] / half.radii).min() > 0.9
    with pytest.raises(ValueError, match="insertion must be 'lattice' or 'random'"):
        pack_bed((0.08, 0.08), 0.04, 0.004, SNOW, insertion="hex")
