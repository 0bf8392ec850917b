"""Sliding, rolling and rolling resistance of a sphere on a plane against rigid-body mechanics."""

import math

import numpy as np
import pytest

import tiresnow.dem as dem

G = 9.81


def _sphere_on_plane(mu, mu_r, rolling_model, v0=1.0, w0=0.0, r=0.005):
    m = dem.Material(young_modulus=1e8, restitution=0.5, friction=mu, rolling_friction=mu_r)
    sim = dem.Simulation([m], rolling_model=rolling_model, dt_fraction=0.1, domain=((-5, -5, -1), (5, 5, 1)))
    sim.add_spheres([[0, 0, r]], r)
    sim.add_plane((0, 0, 0), (0, 0, 1))
    sim.run(0.02)  # settle onto the plane (static overlap)
    sim.velocities[0] = (v0, 0, 0)
    sim.angular_velocities[0] = (0, w0, 0)
    return sim


def test_sliding_sphere_decelerates_at_mu_g_then_rolls_at_five_sevenths():
    """Launched sliding (w = 0): v(t) = v0 - mu g t until v = r w, reached at v = 5/7 v0
    (linear momentum lost = angular momentum gained: m (v0 - v) r = 2/5 m r^2 v / r)."""
    mu, v0, r = 0.3, 1.0, 0.005
    sim = _sphere_on_plane(mu, 0.0, "none", v0=v0, r=r)
    t0 = sim.time
    t_slip = 2 * v0 / (7 * mu * G)
    sim.run(0.5 * t_slip)
    a = (v0 - sim.velocities[0, 0]) / (sim.time - t0)
    assert a == pytest.approx(mu * G, rel=0.01)
    sim.run(1.5 * t_slip)
    v = sim.velocities[0, 0]
    assert v == pytest.approx(5 / 7 * v0, rel=0.01)
    assert sim.angular_velocities[0, 1] * r == pytest.approx(v, rel=0.01)  # rolling without slip


@pytest.mark.parametrize("model", ["cdt", "epsd"])
def test_rolling_friction_deceleration(model):
    """Rolling sphere with resisting torque mu_r R* F_n (R* = r on a plane):
    m a = F, I a / r = -F r - mu_r r m g  ->  a = -5/7 mu_r g."""
    mu_r, v0, r = 0.05, 0.5, 0.005
    sim = _sphere_on_plane(0.5, mu_r, model, v0=v0, w0=v0 / r, r=r)
    t0, vs = sim.time, sim.velocities[0, 0]
    sim.run(0.3 * v0 / (5 / 7 * mu_r * G))
    a = (vs - sim.velocities[0, 0]) / (sim.time - t0)
    assert a == pytest.approx(5 / 7 * mu_r * G, rel=0.01)


def test_epsd_holds_a_static_state_cdt_does_not_need_to():
    """EPSD has an elastic rolling spring: a sphere nudged into rolling with mu_r large comes to
    rest (|w| -> 0 within numerical noise); the spring torque stays below its plastic limit."""
    r = 0.005
    sim = _sphere_on_plane(0.5, 0.3, "epsd", v0=0.01, w0=0.01 / r, r=r)
    sim.run(0.2)
    assert abs(sim.velocities[0, 0]) < 1e-5
    assert abs(sim.angular_velocities[0, 1]) < 1e-3


def test_frictionless_plane_keeps_the_spin_and_speed():
    sim = _sphere_on_plane(0.0, 0.0, "none", v0=1.0, w0=3.0)
    sim.run(0.05)
    assert sim.velocities[0, 0] == pytest.approx(1.0, rel=1e-9)
    assert sim.angular_velocities[0, 1] == pytest.approx(3.0, rel=1e-9)
