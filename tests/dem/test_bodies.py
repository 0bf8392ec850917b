"""Rigid bodies: free DOFs under load tables, prescribed DOFs, geometry of the rounded cylinder."""

import math

import numpy as np
import pytest

import tiresnow.dem as dem
from tiresnow.dem.geometry import rounded_cylinder_distance


def _lone_body(**kw):
    sim = dem.Simulation([dem.Material()], domain=((-2, -2, -2), (2, 2, 2)))
    sim.add_spheres([[1.5, 1.5, 1.5]], 0.005, fixed=True)
    return sim, sim.add_body(dem.disk(0.1, 0.02, position=(0, 0, 0), mass=2.5, **kw))


def test_free_dof_follows_a_ramped_load_exactly():
    """F(t) = -F0 t / T on a free mass: v(t) = -(F0 / m) t^2 / (2 T) (Verlet is exact for it)."""
    sim, b = _lone_body(free=(False, False, True, False, False, False),
                        load=([0.0, 0.15], [[0] * 6, [0, 0, -250.0, 0, 0, 0]]))
    sim.run(0.1)
    t = sim.time
    assert sim.body(b).velocity[2] == pytest.approx(-250.0 / 2.5 * t * t / 0.3, rel=1e-9)
    sim.run(0.1)  # beyond the table's end the load stays at -250 N
    v_end = -250.0 / 2.5 * 0.15 / 2 - 100.0 * (sim.time - 0.15)
    assert sim.body(b).velocity[2] == pytest.approx(v_end, rel=1e-6)  # O(dt) at the table's kink


def test_prescribed_velocity_table_is_followed_and_integrated():
    sim, b = _lone_body(velocity=([0.0, 0.1, 0.2], [[0] * 6, [1.0, 0, 0, 0, 0, 2.0], [1.0, 0, 0, 0, 0, 2.0]]))
    sim.run(0.2)
    view = sim.body(b)
    assert view.velocity[0] == pytest.approx(1.0) and view.angular_velocity[2] == pytest.approx(2.0)
    # x = area under the table: 0.05 (ramp) + 0.1 (hold); spin angle 0.1 + 0.2 = 0.3 rad about z
    assert view.position[0] == pytest.approx(0.15, rel=1e-3)
    r = view.rotation
    assert math.atan2(r[1, 0], r[0, 0]) - math.atan2(sim.bodies[b].rotation()[1, 0],
                                                     sim.bodies[b].rotation()[0, 0]) == pytest.approx(0.3, rel=1e-3)
    np.testing.assert_allclose(r @ r.T, np.eye(3), atol=1e-12)


@pytest.mark.parametrize("point, expected", [
    ((0.0, 0.0, 0.5), 0.5 - 0.1),          # above the flat face (half-width 0.1 along z)
    ((0.0, 0.7, 0.0), 0.7 - 0.3),          # beside the rim (radius 0.3)
    ((0.0, 0.3, 0.1 + 0.05), None),        # over the rounded edge (edge radius 0.05)
])
def test_rounded_cylinder_distance(point, expected):
    r, h, e = 0.3, 0.1, 0.05
    d, ux, uy, uz = rounded_cylinder_distance(*point, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, r, h, e)
    if expected is None:  # distance to the edge torus: from its core circle (rho = 0.25, z = 0.05)
        expected = math.hypot(0.3 - 0.25, 0.15 - 0.05) - e
    assert d == pytest.approx(expected)
    assert math.hypot(ux, uy, uz) == pytest.approx(1.0)


def test_body_contact_loads_split_into_normal_and_tangential_parts():
    """A sphere resting on a slowly spinning wheel's top: the normal part is vertical, the
    tangential part horizontal; they add up to the total; the torque about the axle is
    (r x F)_y = R F_t,x with the lever R at the contact point on top."""
    snow = dem.Material(young_modulus=1e7, friction=0.5, rolling_friction=0.0)
    sim = dem.Simulation([snow], rolling_model="none", domain=((-1, -1, -1), (1, 1, 1)))
    sim.add_spheres([[0, 0, 0.2 + 0.005]], 0.005)
    w = sim.add_body(dem.wheel(0.2, 0.1, shoulder_radius=0.01, velocity=(0, 0, 0, 0, 1e-3, 0)))
    sim.run(0.02)
    view = sim.body(w)
    np.testing.assert_allclose(view.normal_force + view.tangential_force, view.contact_force, atol=1e-12)
    assert abs(view.normal_force[0]) < 1e-3 * abs(view.normal_force[2])
    assert abs(view.tangential_force[2]) < 1e-3 * abs(view.tangential_force[0])
    assert abs(view.tangential_force[0]) > 0
    assert view.contact_torque[1] == pytest.approx(0.2 * view.tangential_force[0], rel=2e-2)
