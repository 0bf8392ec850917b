"""Sleeping grains (tiresnow.dem.sleep): known answers on a small resting pile.

- a pile at rest falls asleep and its walls still carry exactly its weight (the wall contacts
  of sleeping grains are evaluated), a sleeping grain does not move at all, and the pair-step
  counters then count every listed pair as skipped;
- a plate lowered towards it wakes exactly the grains whose surface comes within the set
  distance of the plate's (and those touching a grain that moves), and the rest stay asleep;
- pressed into the pile, the plate meets the same force with sleep on as with every grain awake.
"""

import numpy as np
import pytest

import tiresnow.dem as dem
from tiresnow.dem.geometry import rounded_cylinder_distance
from tiresnow.dem.sleep import SleepCriterion

R = 0.005
N_SIDE, LAYERS = 6, 4


def _pile(sleep=None):
    """144 grains on a jittered cubic lattice in a box 6 x 6 grains wide, 4 layers."""
    mat = dem.Material(young_modulus=1e7, density=500.0, friction=0.5, restitution=0.3)
    rng = np.random.default_rng(3)
    g = np.stack(np.meshgrid(*(np.arange(k) for k in (N_SIDE, N_SIDE, LAYERS)), indexing="ij"), -1).reshape(-1, 3)
    pos = (g + 0.5) * 2.0 * R
    pos[:, :2] += 0.04 * R * (rng.random((len(pos), 2)) - 0.5)
    w = N_SIDE * 2.0 * R
    sim = dem.Simulation([mat], dt=2e-5, background_damping=40.0, domain=((-0.1,) * 3, (0.2, 0.2, 0.3)), sleep=sleep)
    sim.add_spheres(pos, R)
    sim.add_plane((0, 0, 0), (0, 0, 1))
    sim.add_plane((0, 0, 0), (1, 0, 0))
    sim.add_plane((w, 0, 0), (-1, 0, 0))
    sim.add_plane((0, 0, 0), (0, 1, 0))
    sim.add_plane((0, w, 0), (0, -1, 0))
    return sim, w


def _settled(sleep):
    """The pile settled (damped) to rest; from then on undamped, with ``sleep``."""
    sim, w = _pile()
    sim.run(0.15)
    sim.background_damping = 0.0
    sim.sleep = sleep
    return sim, w


CRIT = SleepCriterion(speed_m_s=2e-3, rest_time_s=2e-4, body_distance_m=2.0 * R)


def test_a_pile_at_rest_sleeps_and_its_walls_still_carry_its_weight():
    sim, _ = _settled(CRIT)
    assert float(np.abs(sim.velocities).max()) < CRIT.speed_m_s  # the pile is at rest
    sim.run(0.002)
    assert sim.n_asleep == sim.n_particles
    x = sim.positions.copy()
    pairs0, skipped0, steps0 = sim.pair_steps, sim.asleep_pair_steps, sim.step_count
    sim.run(0.002)
    assert np.array_equal(sim.positions, x)  # sleeping grains are not integrated
    # every listed pair had both grains asleep in each of these steps: the force loop skipped all
    assert sim.neighbor_count() > sim.n_particles
    assert sim.pair_steps - pairs0 == (sim.step_count - steps0) * sim.neighbor_count()
    assert sim.asleep_pair_steps - skipped0 == sim.pair_steps - pairs0
    weight = float(sim.masses.sum()) * 9.81
    walls_z = sum(sim.plane_load(k)[2] for k in range(5))  # floor + side walls (they carry some by friction)
    assert walls_z == pytest.approx(-weight, rel=2e-3)


def test_the_skipped_pair_count_is_the_listed_pairs_with_both_grains_asleep():
    """Part of the pile awake (a grain lifted off it stirs its neighbours): step by step, the force
    loop's count of skipped pairs equals a count over the pair list of the asleep flags it used."""
    sim, _ = _settled(CRIT)
    sim.run(0.002)
    top = int(np.argmax(sim.positions[:, 2]))
    sim.external_forces[top] = (0.0, 0.0, 50.0 * float(sim.masses[top]) * 9.81)
    partial = 0
    for _ in range(40):
        before = sim.asleep_pair_steps
        sim.run_steps(1)
        start, nbr = sim._lists.start, sim._lists.nbr
        rows = np.repeat(np.arange(sim.n_particles), np.diff(start))
        both = int(np.count_nonzero(sim.asleep[rows] & sim.asleep[nbr[: len(rows)]]))
        assert sim.asleep_pair_steps - before == both
        partial += 0 < both < len(rows)
    assert partial > 0  # the case is not all-or-nothing


def test_an_applied_force_wakes_a_sleeping_grain():
    sim, _ = _settled(CRIT)
    sim.run(0.002)
    assert sim.n_asleep == sim.n_particles
    top = int(np.argmax(sim.positions[:, 2]))
    x = sim.positions[top].copy()
    sim.external_forces[top] = (0.0, 0.0, 50.0 * float(sim.masses[top]) * 9.81)  # lifts it off the pile
    sim.run(0.002)
    assert sim.asleep[top] == 0
    assert sim.positions[top, 2] > x[2] + 0.1 * R


def test_a_fixed_sphere_never_sleeps_nor_counts_as_asleep():
    sim, _ = _pile()
    bottom = sim.positions[:, 2] < 2.0 * R
    sim.fixed[bottom] = True  # the bottom layer held fixed (a rough base)
    sim.run(0.15)
    sim.background_damping = 0.0
    sim.sleep = CRIT
    sim.run(0.002)
    free = sim.n_particles - N_SIDE * N_SIDE
    assert bottom.sum() == N_SIDE * N_SIDE
    assert sim.n_asleep == free and not sim.asleep[bottom].any()
    assert sim.asleep_fraction() <= 1.0
    steps0, asleep0 = sim.step_count, sim.asleep_sphere_steps
    sim.run(0.001)
    assert sim.asleep_sphere_steps - asleep0 == free * (sim.step_count - steps0)  # the free grains, not the fixed


def test_a_plate_wakes_the_grains_within_the_set_distance_and_no_others():
    sim, w = _settled(CRIT)
    sim.run(0.002)
    assert sim.n_asleep == sim.n_particles
    top = float((sim.positions[:, 2] + sim.radii).max())
    # a plate 0.4 of the pile wide, its underside 1 mm beyond the distance above the top, coming
    # down at 0.1 m/s (2 mm in the 1 000 steps)
    plate = dem.disk(0.2 * w, 0.004, position=(0.5 * w, 0.5 * w, top + CRIT.body_distance_m + 0.001 + 0.002),
                     velocity=(0, 0, -0.1, 0, 0, 0))
    sim.add_body(plate)
    seen_awake_far = 0
    for _ in range(40):
        sim.run_steps(25)
        b = sim.body(0)
        gaps = np.array([rounded_cylinder_distance(*p, *b.position, *b.axis, 0.2 * w, 0.002, 0.001)[0] - R
                         for p in sim.positions])
        near = gaps < CRIT.body_distance_m
        assert not sim.asleep[near].any()          # every grain within the distance is awake
        far = gaps > CRIT.body_distance_m + 4 * R  # beyond anything a moving neighbour could reach yet
        seen_awake_far += int((sim.asleep[far] == 0).sum())
    assert near.any()
    assert seen_awake_far == 0
    assert sim.n_asleep > 0.3 * sim.n_particles


def _press(sleep):
    sim, w = _settled(sleep)
    sim.run(0.002)
    top = float((sim.positions[:, 2] + sim.radii).max())
    t0 = sim.time  # down 1 mm at 0.05 m/s, then held for 0.02 s
    sim.add_body(dem.disk(0.2 * w, 0.004, position=(0.5 * w, 0.5 * w, top + 0.002 + 0.0002),
                          velocity=([t0, t0 + 0.02, t0 + 0.0201], [[0, 0, -0.05, 0, 0, 0]] * 2 + [[0] * 6])))
    sim.run(0.04)
    return sim, sim.body(0).contact_force[2]


def test_a_plate_pressed_into_a_sleeping_pile_meets_the_all_awake_force():
    awake, f_awake = _press(None)
    dozing, f_dozing = _press(CRIT)
    assert f_awake > 1.0  # the plate is in the pile (0.8 mm below its top)
    assert dozing.n_asleep > 0.2 * dozing.n_particles  # the test exercises sleeping grains
    assert f_dozing == pytest.approx(f_awake, rel=5e-3)


def test_bad_sleep_criteria_are_refused_naming_the_key():
    with pytest.raises(ValueError, match="speed_m_s"):
        SleepCriterion(0.0, 1e-3, 0.01)
    with pytest.raises(ValueError, match="rest_time_s"):
        SleepCriterion(1e-3, -1.0, 0.01)
    with pytest.raises(ValueError, match="body_distance_m"):
        SleepCriterion(1e-3, 1e-3, float("nan"))
    with pytest.raises(ValueError, match="rest_time_s"):  # more steps than the int32 counter holds
        SleepCriterion(1e-3, 3.0e4, 0.01).rest_steps(1e-5)
    assert SleepCriterion(1e-3, 2.0e4, 0.01).rest_steps(1e-5) == 2_000_000_000
