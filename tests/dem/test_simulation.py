"""Run-loop contracts: time-step limits, health checks, determinism, observers, API shapes."""

import numpy as np
import pytest

import tiresnow.dem as dem
from tiresnow.dem.materials import rayleigh_timestep


def _pile(n_chunks=None, seed=0, **kw):
    m = dem.Material(young_modulus=1e7, cohesion_energy_density=1e4)
    rng = np.random.default_rng(seed)
    g = np.stack(np.meshgrid(*(np.arange(6),) * 3, indexing="ij"), -1).reshape(-1, 3)
    pos = (g + 0.5) * 0.0105 + rng.normal(0, 4e-4, g.shape)
    sim = dem.Simulation([m], n_chunks=n_chunks, domain=((-1, -1, -1), (1, 1, 1)), **kw)
    sim.add_spheres(pos, rng.uniform(0.0045, 0.005, len(pos)), velocities=rng.normal(0, 0.2, pos.shape))
    sim.add_plane((0, 0, 0), (0, 0, 1))
    return sim


def test_default_dt_is_a_fifth_of_the_rayleigh_step_of_the_smallest_sphere():
    sim = _pile()
    t_r = rayleigh_timestep(sim.radii.min(), sim.materials[0])
    assert sim.rayleigh_timestep() == pytest.approx(t_r)
    assert sim.dt == pytest.approx(0.2 * t_r)


def test_dt_above_the_stable_limit_is_refused_naming_the_limit():
    sim = _pile(dt=1e-3)
    with pytest.raises(ValueError, match=r"dt=1\.000e-03 s exceeds the stable limit .* s"):
        sim.run(0.01)


def test_stiff_bonds_lower_the_stable_limit():
    sim = _pile()
    t_r = sim.rayleigh_timestep()
    sim.add_bonds(dem.BondModel(young_modulus=1e11))
    assert sim.stable_timestep() < t_r


@pytest.mark.parametrize("spoil, match", [
    (lambda s: s.velocities.__setitem__((0, 0), np.nan), "non-finite"),
    (lambda s: s.velocities.__setitem__((0, 0), 1e3), "speed above v_max"),
    (lambda s: s.positions.__setitem__((0, 2), 5.0), "left the domain"),
])
def test_health_checks_stop_the_run_with_a_clear_error(spoil, match):
    sim = _pile()
    sim.run_steps(5)
    spoil(sim)
    with pytest.raises(dem.HealthError, match=match):
        sim.run_steps(5)
    assert sim.step_count <= 6 + 5  # stopped within a step of the fault


def test_same_inputs_seed_and_chunks_give_bit_identical_results():
    a, b = _pile(n_chunks=2), _pile(n_chunks=2)
    a.run(0.02)
    b.run(0.02)
    assert np.array_equal(a.positions, b.positions)
    assert np.array_equal(a.angular_velocities, b.angular_velocities)


def test_observers_do_not_change_the_trajectory_of_a_driven_body_run():
    # an observer splits the run into chunks; a disk on a velocity ramp and a load ramp, pressed
    # into the pile, reads the clock every step: the clock (step x dt) must not depend on the split
    def run(observe):
        sim = _pile(n_chunks=2)
        sim.add_body(dem.disk(0.02, 0.005, position=(0.03, 0.03, 0.066), mass=0.05,
                              free=(False, False, True, False, False, False),
                              velocity=([0.0, 0.04], [[0] * 6, [0.3, 0, 0, 0, 0, 0]]),
                              load=([0.0, 0.04], [[0] * 6, [0, 0, -2.0, 0, 0, 0]])))
        if observe:
            sim.add_observer(lambda s: None, every=7)
        sim.run(0.03)
        return sim

    a, b = run(False), run(True)
    assert a.time == b.time == a.step_count * a.dt
    assert np.array_equal(a.positions, b.positions)
    assert np.array_equal(a.body(0).position, b.body(0).position)


def test_observers_fire_on_schedule_and_progress_is_reported():
    from tiresnow.dem.observers import TimeSeriesProbe

    sim = _pile()
    calls = []
    sim.add_observer(lambda s: calls.append(s.step_count), every=7)
    probe = sim.add_observer(TimeSeriesProbe(n=lambda s: s.n_particles), every=10)
    sim.run_steps(50)
    assert calls == list(range(7, 50, 7))
    cols = probe.columns()
    assert np.allclose(cols["time_s"], np.arange(1, 6) * 10 * sim.dt) and (cols["n"] == sim.n_particles).all()
    done, total, wall = sim.progress()
    assert (done, total) == (50, 50) and wall > 0
    sim.remove_observer(probe)
    sim.run_steps(10)
    assert len(probe.rows) == 5


def test_api_shapes_and_units():
    sim = _pile()
    n = sim.n_particles
    sim.run(0.001)
    assert sim.positions.shape == sim.velocities.shape == sim.angular_velocities.shape == (n, 3)
    assert sim.time == pytest.approx(round(0.001 / sim.dt) * sim.dt)
    assert sim.masses == pytest.approx(4 / 3 * np.pi * sim.radii**3 * 600.0)


@pytest.mark.parametrize("kwargs, match", [
    ({"rolling_model": "cdt2"}, "rolling_model"),
    ({"dt": -1.0}, "dt must be > 0"),
    ({"skin": 0.0}, "skin must be > 0"),
    ({"v_max": 0.0}, "v_max"),
])
def test_bad_simulation_arguments_are_refused(kwargs, match):
    with pytest.raises(ValueError, match=match):
        dem.Simulation([dem.Material()], **kwargs)


@pytest.mark.parametrize("kwargs, match", [
    ({"young_modulus": -1.0}, "young_modulus"),
    ({"poisson_ratio": 0.5}, "poisson_ratio"),
    ({"restitution": 0.0}, "restitution"),
    ({"friction": -0.1}, "friction"),
])
def test_bad_material_is_refused(kwargs, match):
    with pytest.raises(ValueError, match=match):
        dem.Material(**kwargs)


def test_default_domain_lets_a_sphere_roll_and_matches_the_closed_form():
    """A solid sphere launched at v0 = 1 m/s without spin on a plane (mu = 0.3) slides while
    friction mu g decelerates it and spins it up (d(w)/dt = 5 mu g / (2 r)); it rolls from
    t* = 2 v0 / (7 mu g) on at v = 5/7 v0, having slid (v0^2 - v*^2) / (2 mu g) = 83 mm. With the
    default domain (no box given) it must roll on past 0.1 m; the old default (the particles'
    extent + 10 radii) stopped it at 0.1 m. Bounded below by the floor: a sphere pushed through
    it is still stopped."""
    mu, v0, r, g = 0.3, 1.0, 0.005, 9.81
    m = dem.Material(young_modulus=1e7, friction=mu, rolling_friction=0.0, restitution=0.5)
    sim = dem.Simulation([m], rolling_model="none")
    sim.add_plane((0, 0, 0), (0, 0, 1))
    sim.add_spheres([[0.0, 0.0, r]], r, velocities=[[v0, 0, 0]])
    t_star = 2 * v0 / (7 * mu * g)
    slip_t = []

    def watch(s):
        slip_t.append((s.time, s.velocities[0, 0] - s.angular_velocities[0, 1] * r))

    sim.add_observer(watch, every=10)
    sim.run(0.4)
    lo, hi = sim.domain
    assert np.isinf(hi).all() and np.isinf(lo[:2]).all() and lo[2] == pytest.approx(-10 * r)
    x_star = (v0**2 - (5 / 7 * v0) ** 2) / (2 * mu * g)
    assert sim.positions[0, 0] == pytest.approx(x_star + 5 / 7 * v0 * (0.4 - t_star), rel=0.02)
    assert sim.velocities[0, 0] == pytest.approx(5 / 7 * v0, rel=0.01)
    assert sim.angular_velocities[0, 1] * r == pytest.approx(5 / 7 * v0, rel=0.01)  # rolling: v = w r
    t_roll = next(t for t, s in slip_t if s < 0.01 * v0)
    assert t_roll == pytest.approx(t_star, rel=0.05)
    sim.positions[0, 2] = -20 * r  # through the floor: a real escape
    with pytest.raises(dem.HealthError, match="left the domain"):
        sim.run_steps(2)
