"""Rigid bodies: rounded cylinders (a Bekker plate, a wheel) with a 6-DOF state.

A body's shape is a rounded cylinder (see :mod:`tiresnow.dem.geometry`): radius, half-width
along its axis, edge rounding. Its six DOFs (vx, vy, vz, wx, wy, wz, world frame) are each
either **prescribed** — the velocity follows a piecewise-linear table of time — or **free** —
integrated under the summed particle contact loads plus an applied load table (a dead load, a
ramp) and, optionally, the body's own weight.

Tables are ``(times [s], values (K, 6))``: SI velocities [m/s, rad/s] or loads [N, N m]; a
single row is a constant. Values beyond the table's ends stay at the end values.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["RigidBody", "disk", "wheel", "as_table"]


def as_table(spec, name):
    """Normalise a constant 6-vector or a ``(times, values)`` pair to ``(times (K,), values (K, 6))``."""
    if isinstance(spec, tuple) and len(spec) == 2:
        times = np.asarray(spec[0], dtype=float).reshape(-1)
        values = np.asarray(spec[1], dtype=float).reshape(len(times), 6)
        if len(times) == 0 or np.any(np.diff(times) < 0):
            raise ValueError(f"{name}: times must be non-empty and non-decreasing")
    else:
        values = np.asarray(spec, dtype=float).reshape(1, 6)
        times = np.zeros(1)
    if not np.all(np.isfinite(values)) or not np.all(np.isfinite(times)):
        raise ValueError(f"{name}: values must be finite")
    return times, values


@dataclass
class RigidBody:
    """A rigid rounded cylinder and how each of its DOFs moves.

    Attributes:
        radius: outer radius R [m].
        half_width: half the extent along the axis [m].
        edge_radius: rounding of the edges [m], 0 <= e <= min(R, half_width).
        position: centre (3,) [m].
        axis: direction of the cylinder axis in the world frame (3,), normalised.
        material: material index for contact properties.
        mass: [kg] (used by free translational DOFs).
        inertia: world-frame diagonal moment of inertia (3,) [kg m^2] (free rotational DOFs).
        free: six booleans, True where the DOF is free (vx, vy, vz, wx, wy, wz).
        velocity: velocity table for the prescribed DOFs (see module docstring).
        load: applied force/torque table on the free DOFs [N, N m].
        gravity: whether the body's own weight acts on its free translational DOFs.
        damping: viscous damping c [N s/m] on the free translational DOFs, F_d = -c v (a load
            frame's damper: it removes the rattling of a light body on grains, and vanishes at rest).
    """

    radius: float
    half_width: float
    edge_radius: float = 0.0
    position: tuple = (0.0, 0.0, 0.0)
    axis: tuple = (0.0, 0.0, 1.0)
    material: int = 0
    mass: float = 1.0
    inertia: tuple = (1.0, 1.0, 1.0)
    free: tuple = (False,) * 6
    velocity: object = (0.0,) * 6
    load: object = (0.0,) * 6
    gravity: bool = False
    damping: float = 0.0
    _tables: dict = field(default_factory=dict, repr=False)

    def __post_init__(self):
        if not (self.radius > 0 and self.half_width > 0):
            raise ValueError(f"RigidBody: radius and half_width must be > 0, got {self.radius}, {self.half_width}")
        if not (0 <= self.edge_radius <= min(self.radius, self.half_width)):
            raise ValueError("RigidBody.edge_radius must be in [0, min(radius, half_width)], "
                             f"got {self.edge_radius}")
        if not self.damping >= 0:
            raise ValueError(f"RigidBody.damping must be >= 0 N s/m, got {self.damping}")
        if not self.mass > 0 or np.any(np.asarray(self.inertia) <= 0):
            raise ValueError("RigidBody: mass and inertia must be > 0")
        if len(self.free) != 6:
            raise ValueError("RigidBody.free: need six booleans (vx, vy, vz, wx, wy, wz)")
        axis = np.asarray(self.axis, dtype=float)
        norm = np.linalg.norm(axis)
        if not norm > 0:
            raise ValueError("RigidBody.axis must be a non-zero vector")
        self.axis = tuple(axis / norm)
        self._tables = {"velocity": as_table(self.velocity, "RigidBody.velocity"),
                        "load": as_table(self.load, "RigidBody.load")}

    def rotation(self):
        """A rotation matrix whose third column is ``axis`` (local z -> world axis)."""
        z = np.asarray(self.axis)
        helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        x = np.cross(helper, z)
        x /= np.linalg.norm(x)
        y = np.cross(z, x)
        return np.stack([x, y, z], axis=1)


def disk(radius, thickness, *, edge_radius=None, **kwargs):
    """A flat solid disk (the Bekker plate) with a vertical axis by default.

    ``edge_radius`` defaults to a quarter of the thickness (rounded rim, no knife edge).
    """
    edge = 0.25 * thickness if edge_radius is None else edge_radius
    return RigidBody(radius=radius, half_width=0.5 * thickness, edge_radius=edge, **kwargs)


def wheel(radius, width, *, shoulder_radius=0.0, axis=(0.0, 1.0, 0.0), **kwargs):
    """A rigid wheel of outer ``radius`` and ``width`` [m], shoulders rounded by ``shoulder_radius``,
    spinning about ``axis`` (the y axis by default: rolling along x)."""
    return RigidBody(radius=radius, half_width=0.5 * width, edge_radius=shoulder_radius, axis=axis, **kwargs)
