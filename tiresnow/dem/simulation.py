"""The :class:`Simulation`: particle state, walls, bodies, bonds and the run loop.

The state lives in flat numpy arrays (SI units) that the compiled kernels update in place:

=====================  =========  ==========================================================
``positions``          (N, 3)     sphere centres [m]
``velocities``         (N, 3)     [m/s]
``angular_velocities`` (N, 3)     [rad/s]
``forces, torques``    (N, 3)     contact + bond + external loads at the current time [N, N m]
``external_forces``    (N, 3)     applied forces, set by the user between runs [N]
``radii``              (N,)       [m]
``masses``             (N,)       from the material density, 4/3 pi r^3 rho [kg]
``materials_index``    (N,)       material of each sphere
``fixed``              (N,)       True for spheres held in place (zero inverse mass)
``asleep``             (N,)       1 for a sleeping sphere (not integrated, :mod:`tiresnow.dem.sleep`)
=====================  =========  ==========================================================

With mirror planes (:meth:`Simulation.add_mirror_planes`, :mod:`tiresnow.dem.mirror`) the last
spheres are images of real ones: ``n_real`` are the simulated spheres, and every measurement of
the bed reads ``[:n_real]``.

The run loop (:meth:`Simulation.run`) advances in compiled chunks between the calls of updaters
(callables that change the state between steps, :meth:`Simulation.add_updater`, e.g. pressure
sintering, :mod:`tiresnow.dem.sintering`) and observers (callables that only read it).
An observer is any callable ``f(sim)`` registered with :meth:`Simulation.add_observer` to be
called every ``every`` steps; the engine knows no file format (probes, progress lines and
recorders live with their users, see :mod:`tiresnow.dem.observers`).
"""

from __future__ import annotations

import math
import time as _time

import numba
import numpy as np

from . import integrator as _int
from . import timestep as _ts
from .bodies import RigidBody
from .bonds import N_PAR, BondModel, find_bond_pairs, make_bonds, map_bonds
from .contact import ROLLING_MODELS
from .forces import allocate_buffers, compute_forces, reduce_buffers
from .materials import Material, contact_table
from .mirror import AXES, signs, update_images
from .neighbors import build_pair_list, build_wall_list, empty_lists, pad_start
from .sintering import PressureSintering
from .sleep import SleepCriterion
from .state import Bodies, Bonds, Lists, Particles, Planes, Scratch, Table, params

__all__ = ["Simulation", "HealthError", "BodyView"]


class HealthError(RuntimeError):
    """A run became unphysical (NaN/inf, runaway speed, particle outside the domain)."""


_STATUS_TEXT = {
    _int.STATUS_NONFINITE: "non-finite position or velocity (NaN/inf)",
    _int.STATUS_SPEED: "speed above v_max",
    _int.STATUS_DOMAIN: "particle left the domain box",
}


def _vec3(value, name):
    arr = np.asarray(value, dtype=float).reshape(-1)
    if arr.shape != (3,) or not np.all(np.isfinite(arr)):
        raise ValueError(f"{name}: need three finite numbers, got {value!r}")
    return arr


class Simulation:
    """A DEM simulation of spheres, planes, rigid bodies and parallel bonds.

    Args:
        materials: list of :class:`Material`; spheres, planes and bodies refer to them by index.
        gravity: acceleration (3,) [m/s^2].
        dt: time step [s]; ``None`` -> ``dt_fraction`` times the smallest Rayleigh step, or half
            the bond limit 1/omega_b if that is smaller (omega_b dt = 0.5: ~13 steps per period
            of the stiffest bond). A dt above the stable limit (:meth:`stable_timestep`) is
            refused at the first run.
        dt_fraction: fraction of the Rayleigh step used when ``dt`` is None (default 0.2).
        rolling_model: "cdt" (EDEM default), "epsd" (LIGGGHTS epsd2/epsd) or "none".
        rolling_damping: EPSD rolling dashpot ratio eta_r [-] in [0, 1] (0: epsd2).
        interactions: pair overrides ``{(i, j): {"friction": ..., ...}}`` (see ``contact_table``).
        skin: Verlet skin [m]; default 0.2 of the largest radius.
        body_skin: skin for rigid-body contacts [m]; default max(skin, largest radius).
        domain: ``(lo, hi)`` box [m]; a particle leaving it stops the run. Default (resolved at the
            first run, :meth:`default_domain`): bounded only where an axis-aligned plane bounds the
            particles, 10 radii behind it (a centre that far behind a wall passed through it);
            unbounded (+-inf) in every other direction, so a sphere rolling or flying freely is
            never stopped by a box it did not know about.
        v_max: speed above which a particle is reported as runaway [m/s].
        background_damping: viscous damping rate c [1/s] on all sphere velocities,
            v <- v exp(-c dt) each step; 0 (default) for physics, > 0 only to settle a bed faster.
        n_chunks: number of static work chunks of the force loop (default: numba's thread
            count). Results are bit-identical for a given ``n_chunks``, whatever the thread count.
        sleep: a :class:`~tiresnow.dem.sleep.SleepCriterion` to let grains at rest far from the
            bodies sleep (:mod:`tiresnow.dem.sleep`); None (default): every grain is integrated.
    """

    def __init__(self, materials, gravity=(0.0, 0.0, -9.81), dt=None, *, dt_fraction=0.2,
                 rolling_model="cdt", rolling_damping=0.3, interactions=None, skin=None, body_skin=None, domain=None,
                 v_max=50.0, background_damping=0.0, n_chunks=None, sleep=None):
        self.materials = list(materials)
        for k, m in enumerate(self.materials):
            if not isinstance(m, Material):
                raise TypeError(f"materials[{k}] must be a tiresnow.dem.Material")
        self.table = contact_table(self.materials, interactions)
        self.gravity = _vec3(gravity, "gravity")
        if rolling_model not in ROLLING_MODELS:
            raise ValueError(f"rolling_model must be one of {sorted(ROLLING_MODELS)}, got {rolling_model!r}")
        self.rolling_model = rolling_model
        if not 0 <= rolling_damping <= 1:
            raise ValueError(f"rolling_damping must be in [0, 1], got {rolling_damping!r}")
        self.rolling_damping = float(rolling_damping)
        if dt is not None and not (dt > 0 and math.isfinite(dt)):
            raise ValueError(f"dt must be > 0 seconds, got {dt!r}")
        if not (0 < dt_fraction <= 1):
            raise ValueError(f"dt_fraction must be in (0, 1], got {dt_fraction!r}")
        self._dt_user = dt
        self.dt_fraction = dt_fraction
        self._dt = None
        for key, val in (("skin", skin), ("body_skin", body_skin)):
            if val is not None and not val > 0:
                raise ValueError(f"{key} must be > 0 metres, got {val!r}")
        self._skin = skin
        self._body_skin = body_skin
        self.domain = None if domain is None else (_vec3(domain[0], "domain[0]"), _vec3(domain[1], "domain[1]"))
        if not v_max > 0:
            raise ValueError(f"v_max must be > 0 m/s, got {v_max!r}")
        self.v_max = float(v_max)
        if not background_damping >= 0:
            raise ValueError(f"background_damping must be >= 0 1/s, got {background_damping!r}")
        self.background_damping = float(background_damping)
        self.n_chunks = int(n_chunks or numba.get_num_threads())
        if sleep is not None and not isinstance(sleep, SleepCriterion):
            raise TypeError("sleep: need a tiresnow.dem.sleep.SleepCriterion or None")
        self.sleep = sleep
        self.step_count = 0
        self.n_rebuilds = 0
        self.bonds_broken_total = 0
        self.bonds_sintered_total = 0
        self.asleep_sphere_steps = 0   # sum over the steps run of the spheres asleep (tiresnow.dem.sleep)
        self.pair_steps = 0            # sum over the steps run of the pair-list entries
        self.asleep_pair_steps = 0     # ... of those with both grains asleep (skipped by the force loop)
        self.sintering = None   # (BondModel, min_pressure) once enable_pressure_sintering is called
        self._observers = []
        self._updaters = []
        self._run_end = None

        self.positions = np.zeros((0, 3))
        self.velocities = np.zeros((0, 3))
        self.angular_velocities = np.zeros((0, 3))
        self.forces = np.zeros((0, 3))
        self.external_forces = np.zeros((0, 3))
        self.torques = np.zeros((0, 3))
        self.radii = np.zeros(0)
        self.masses = np.zeros(0)
        self.materials_index = np.zeros(0, dtype=np.int64)
        self.fixed = np.zeros(0, dtype=bool)
        self.asleep = np.zeros(0, dtype=np.uint8)
        self.quiet = np.zeros(0, dtype=np.int32)

        self.mirror_codes = ()   # the mirror planes' reflection bits (tiresnow.dem.mirror), once added
        self.mirror_band = 0.0
        self._img_src = np.zeros(0, dtype=np.int64)
        self._img_code = np.zeros(0, dtype=np.int64)
        self._img_sign = np.zeros((0, 3))
        self._img_wsign = np.zeros((0, 3))
        self._img_index = {}     # (source, code) -> image index

        self._p_point = np.zeros((0, 3))
        self._p_normal = np.zeros((0, 3))
        self._p_mat = np.zeros(0, dtype=np.int64)

        self.bodies: list[RigidBody] = []
        self._b = None  # body arrays, built by _pack_bodies

        self.bond_model = None
        self.bonds_ij = np.zeros((0, 2), dtype=np.int64)
        self.bonds_par = np.zeros((0, N_PAR))
        self.bonds_state = np.zeros((0, 9))
        self.bonds_broken = np.zeros(0, dtype=np.uint8)

        self._lists = None      # a tiresnow.dem.state.Lists once built
        self._needs_rebuild = True
        self._forces_valid = False

    # ------------------------------------------------------------------ building
    def add_spheres(self, positions, radii, material=0, velocities=None, angular_velocities=None,
                    fixed=False):
        """Add spheres; returns their indices (an int array). Not after mirror planes (their images
        are the last spheres).

        Args:
            positions: (K, 3) centres [m].
            radii: scalar or (K,) radii [m], > 0.
            material: material index (scalar or (K,)).
            velocities, angular_velocities: (K, 3) initial values [m/s, rad/s] (default 0).
            fixed: held in place (infinite mass), scalar or (K,).
        """
        if self.mirror_codes:
            raise ValueError("add_spheres: add the spheres before the mirror planes (their images come last)")
        return self._add_spheres(positions, radii, material, velocities, angular_velocities, fixed)

    def _add_spheres(self, positions, radii, material=0, velocities=None, angular_velocities=None, fixed=False):
        pos = np.asarray(positions, dtype=float).reshape(-1, 3)
        k = len(pos)
        rad = np.broadcast_to(np.asarray(radii, dtype=float), (k,)).copy()
        mat = np.broadcast_to(np.asarray(material, dtype=np.int64), (k,)).copy()
        if not np.all(np.isfinite(pos)):
            raise ValueError("positions: must be finite")
        if not np.all(rad > 0):
            raise ValueError("radii: must be > 0 metres")
        if np.any((mat < 0) | (mat >= len(self.materials))):
            raise ValueError(f"material: index must be in [0, {len(self.materials) - 1}]")
        vel = np.zeros((k, 3)) if velocities is None else np.asarray(velocities, float).reshape(k, 3)
        ang = np.zeros((k, 3)) if angular_velocities is None else np.asarray(angular_velocities, float).reshape(k, 3)
        dens = np.array([self.materials[m].density for m in mat])
        n0 = len(self.radii)
        self.positions = np.concatenate([self.positions, pos])
        self.velocities = np.concatenate([self.velocities, vel])
        self.angular_velocities = np.concatenate([self.angular_velocities, ang])
        self.forces = np.concatenate([self.forces, np.zeros((k, 3))])
        self.external_forces = np.concatenate([self.external_forces, np.zeros((k, 3))])
        self.torques = np.concatenate([self.torques, np.zeros((k, 3))])
        self.radii = np.concatenate([self.radii, rad])
        self.masses = np.concatenate([self.masses, 4.0 / 3.0 * np.pi * rad**3 * dens])
        self.materials_index = np.concatenate([self.materials_index, mat])
        self.fixed = np.concatenate([self.fixed, np.broadcast_to(np.asarray(fixed, bool), (k,))])
        self.asleep = np.concatenate([self.asleep, np.zeros(k, dtype=np.uint8)])
        self.quiet = np.concatenate([self.quiet, np.zeros(k, dtype=np.int32)])
        self._invalidate(particles_changed=True)
        return np.arange(n0, n0 + k)

    def add_mirror_planes(self, planes, band=None):
        """Make the coordinate planes ``planes`` (``"x"``: x = 0, ``"y"``: y = 0, or both) mirror
        planes done with images (:mod:`tiresnow.dem.mirror`): the real spheres, all added before,
        must lie on their positive side. ``band`` [m]: spheres whose centre is nearer a plane get an
        image; default 4 r_max + skin (twice the reach of a pair with an image, so a sphere must
        move 2 r_max within one chunk to outrun it). Call once, before bonds across the planes are
        added (:meth:`image_index` names an image for a bond pair); returns the images' count."""
        if self.mirror_codes:
            raise ValueError("add_mirror_planes: already added")
        planes = [planes] if isinstance(planes, str) else list(planes)
        if not planes or any(p not in AXES for p in planes) or len(set(planes)) != len(planes):
            raise ValueError(f"planes: one or both of {sorted(AXES)}, got {planes!r}")
        if not len(self.radii):
            raise ValueError("add_mirror_planes: add the spheres first")
        for p in planes:
            c = AXES[p] - 1
            if self.positions[:, c].min() < 0.0:
                raise ValueError(f"add_mirror_planes: the spheres must lie on the positive side of {p} = 0 "
                                 f"(the smallest {p} is {self.positions[:, c].min():.4g} m)")
        reach = 2.0 * float(self.radii.max()) + self.skin
        band = 2.0 * float(self.radii.max()) + reach if band is None else float(band)
        if not band > reach:
            raise ValueError(f"band must exceed 2 r_max + skin = {reach:.4g} m (a pair with an image reaches "
                             f"that far), got {band!r}")
        bits = [AXES[p] for p in planes]
        self.mirror_codes = tuple(sorted(set(bits + ([3] if len(bits) == 2 else []))))
        self.mirror_band = band
        return self._maintain_images(check=False)

    @property
    def n_real(self):
        """The simulated spheres (all but the mirror images, which are the last ones)."""
        return len(self.radii) - len(self._img_src)

    def image_index(self, source, code):
        """Index of the image of real sphere ``source`` by reflection ``code`` (1: x = 0, 2: y = 0,
        3: both; :mod:`tiresnow.dem.mirror`), or -1 if it has none (outside the band)."""
        return self._img_index.get((int(source), int(code)), -1)

    def _plane_distance(self, code):
        """Distance [m] of each real sphere's centre from the planes of ``code`` (the larger of two)."""
        x = self.positions[: self.n_real]
        if code == 3:
            return np.maximum(x[:, 0], x[:, 1])
        return x[:, code - 1].copy()

    def _maintain_images(self, check=True):
        """Give every real sphere within the band its images (:meth:`add_mirror_planes`); with
        ``check``, first refuse a state where a sphere crossed a plane or came within a pair's reach
        of one without its image. Returns the images added."""
        if not self.mirror_codes:
            return 0
        n_real = self.n_real
        reach = 2.0 * float(self.radii[:n_real].max()) + self.skin
        new_src, new_code = [], []
        for code in self.mirror_codes:
            d = self._plane_distance(code)
            have = np.zeros(n_real, bool)
            have[self._img_src[self._img_code == code]] = True
            if check:
                crossed = np.flatnonzero(d < 0.0) if code != 3 else np.zeros(0, np.int64)
                outran = np.flatnonzero((d < reach) & ~have)
                plane = f"the plane{'s' if code == 3 else ''} {['x', 'y', 'x, y'][code - 1]} = 0"
                for bad, what in ((crossed, f"crossed {plane}"),
                                  (outran, f"came within a pair's reach (2 r_max + skin) of {plane} without its image "
                                           f"(band {self.mirror_band:.4g} m: raise it or shorten the chunks)")):
                    if len(bad):
                        i = int(bad[0])
                        raise HealthError(f"mirror plane: sphere {i} {what} at t={self.time:.6g} s "
                                          f"(x={self.positions[i].tolist()})")
            add = np.flatnonzero((d < self.mirror_band) & ~have)
            new_src.append(add)
            new_code.append(np.full(len(add), code, dtype=np.int64))
        src = np.concatenate(new_src)
        if not len(src):
            return 0
        code = np.concatenate(new_code)
        sgn = np.stack([signs(c)[0] for c in code])
        wsg = np.stack([signs(c)[1] for c in code])
        forces_valid = self._forces_valid
        first = self._add_spheres(self.positions[src] * sgn, self.radii[src], self.materials_index[src],
                                  self.velocities[src] * sgn, self.angular_velocities[src] * wsg)[0]
        self.asleep[first:] = self.asleep[src]
        for k, (i, c) in enumerate(zip(src.tolist(), code.tolist())):
            self._img_index[(i, c)] = first + k
        self._img_src = np.concatenate([self._img_src, src])
        self._img_code = np.concatenate([self._img_code, code])
        self._img_sign = np.concatenate([self._img_sign, sgn])
        self._img_wsign = np.concatenate([self._img_wsign, wsg])
        if forces_valid and check:
            # the new images touch nothing yet (their sources are beyond a pair's reach of the plane):
            # their loads are zero and every other load stands, so the step goes on without a re-evaluation
            self._forces_valid = True
        return len(src)

    def add_plane(self, point, normal, material=0):
        """Add an infinite wall through ``point`` whose unit ``normal`` points into the domain."""
        p = _vec3(point, "point")
        nrm = _vec3(normal, "normal")
        if not np.linalg.norm(nrm) > 0:
            raise ValueError("normal: must be a non-zero vector")
        if not 0 <= material < len(self.materials):
            raise ValueError(f"material: index must be in [0, {len(self.materials) - 1}]")
        if self.bodies:
            raise ValueError("add_plane: add planes before rigid bodies (walls are indexed planes first)")
        self._p_point = np.vstack([self._p_point, p])
        self._p_normal = np.vstack([self._p_normal, nrm / np.linalg.norm(nrm)])
        self._p_mat = np.append(self._p_mat, material)
        self._invalidate()
        return len(self._p_mat) - 1

    def add_body(self, body: RigidBody):
        """Add a rigid body; returns its index (see :meth:`body`)."""
        if not isinstance(body, RigidBody):
            raise TypeError("add_body: need a tiresnow.dem.RigidBody")
        if not 0 <= body.material < len(self.materials):
            raise ValueError(f"body.material: index must be in [0, {len(self.materials) - 1}]")
        self.bodies.append(body)
        self._pack_bodies(new=body)
        self._invalidate()
        return len(self.bodies) - 1

    def add_bonds(self, model: BondModel, pairs=None):
        """Glue parallel bonds between touching spheres (or the given ``pairs``); returns their count.

        Pairs default to every listed neighbour pair whose surface gap is below
        ``model.gap_tolerance * min(r_i, r_j)``. Existing bonds are kept.
        """
        if not isinstance(model, BondModel):
            raise TypeError("add_bonds: need a tiresnow.dem.BondModel")
        if pairs is None:
            self._ensure_lists()
            start, nbr = self._lists[0], self._lists[1]
            pairs = find_bond_pairs(self.positions, self.radii, model.gap_tolerance, start, nbr)
        self.bond_model = model
        return self._append_bonds(model, pairs)

    def _append_bonds(self, model, pairs, check=True, invalidate=True):
        ij, par, state, broken = make_bonds(pairs, self.positions, self.radii, *self._inv(), model)
        self.bonds_ij = np.concatenate([self.bonds_ij, ij])
        self.bonds_par = np.concatenate([self.bonds_par, par])
        self.bonds_state = np.concatenate([self.bonds_state, state])
        self.bonds_broken = np.concatenate([self.bonds_broken, broken])
        if check and self._dt is not None:
            self._check_dt(self._dt)
        self._map_bonds()
        if invalidate:
            self._forces_valid = False
        return len(ij)

    def enable_pressure_sintering(self, model: BondModel, min_pressure, every_s):
        """Let pressed contacts sinter during the run: every ``every_s`` seconds [s], each touching
        pair not joined by an intact bond whose Hertz mean contact pressure has reached
        ``min_pressure`` [Pa] (:func:`~tiresnow.dem.bonds.pressed_pairs`) gets a ``model`` bond,
        glued where the pair is (no load at gluing: it holds the compaction that formed it and
        resists what follows). The time step is checked against the bond limit with room for
        ``MAX_SINTERED`` such bonds per sphere (:func:`~tiresnow.dem.bonds.bond_critical_timestep`),
        so a neck stiff enough to destabilise the run is refused now, not part-way through it.
        The count of bonds made is ``bonds_sintered_total``."""
        if not isinstance(model, BondModel):
            raise TypeError("enable_pressure_sintering: need a tiresnow.dem.BondModel")
        if not (min_pressure > 0 and math.isfinite(min_pressure)):
            raise ValueError(f"min_pressure must be > 0 Pa, got {min_pressure!r}")
        if not (every_s > 0 and math.isfinite(every_s)):
            raise ValueError(f"every_s must be > 0 seconds, got {every_s!r}")
        if self.sintering is not None:
            raise ValueError("enable_pressure_sintering: already enabled")
        resolved = self._dt is not None
        self.sintering = (model, float(min_pressure))
        try:
            if resolved:
                self._check_dt(self._dt)
            dt = self.dt
        except ValueError:
            self.sintering = None
            if not resolved:
                self._dt = None
            raise

        self.add_updater(PressureSintering(model, min_pressure), every=max(1, int(round(every_s / dt))))

    def add_observer(self, callback, every):
        """Call ``callback(sim)`` every ``every`` steps (> 0) during :meth:`run`. An observer only
        reads the state (a probe, a recorder, a progress line); one that changes it is an updater."""
        every = int(every)
        if every < 1:
            raise ValueError(f"every: must be >= 1 step, got {every}")
        self._observers.append([callback, every, self.step_count + every])
        return callback

    def add_updater(self, callback, every):
        """Call ``callback(sim)`` every ``every`` steps (> 0) during :meth:`run`, before the
        observers due at the same step: a callable that changes the state between steps (adds
        bonds, e.g. :class:`~tiresnow.dem.sintering.PressureSintering`)."""
        every = int(every)
        if every < 1:
            raise ValueError(f"every: must be >= 1 step, got {every}")
        self._updaters.append([callback, every, self.step_count + every])
        return callback

    def remove_observer(self, callback):
        self._observers = [o for o in self._observers if o[0] is not callback]

    def _schedule(self):
        """Updaters then observers, in registration order: the run loop's call list."""
        return self._updaters + self._observers

    # ------------------------------------------------------------------ time step
    def rayleigh_timestep(self):
        """Smallest Rayleigh time step over the spheres [s] (:mod:`tiresnow.dem.timestep`)."""
        return _ts.smallest_rayleigh_timestep(self.radii, self.materials_index, self.materials)

    def stable_timestep(self):
        """The largest time step tiresnow accepts [s], min(T_R, 1 / omega_bond,max), counting the
        bonds pressure sintering may add (:func:`tiresnow.dem.timestep.stable_timestep`)."""
        sinter = None if self.sintering is None else self.sintering[0]
        return _ts.stable_timestep(self.rayleigh_timestep(), self.bonds_ij, self.bonds_par, self.masses,
                                   self.radii, sinter)

    def _check_dt(self, dt):
        _ts.check_timestep(dt, self.stable_timestep(), self.rayleigh_timestep(), self.sintering is not None)

    @property
    def time(self):
        """Simulated time [s]: ``step_count * dt``, one rounding, so it does not depend on how the
        run was split into chunks (observers, updaters, checkpoints)."""
        return self.step_count * self._dt if self.step_count else 0.0

    @property
    def dt(self):
        """Time step [s] (resolved at the first run when not given; :mod:`tiresnow.dem.timestep`)."""
        if self._dt is None:
            self._dt = (self._dt_user if self._dt_user is not None
                        else _ts.default_timestep(self.rayleigh_timestep(), self.dt_fraction, self.bonds_ij,
                                                  self.bonds_par, self.masses, self.radii))
            self._check_dt(self._dt)
        return self._dt

    @property
    def skin(self):
        return self._skin if self._skin is not None else 0.2 * float(self.radii.max())

    @property
    def body_skin(self):
        return self._body_skin if self._body_skin is not None else max(self.skin, float(self.radii.max()))

    # ------------------------------------------------------------------ bodies
    def _pack_bodies(self, new=None):
        """(Re)build the padded body arrays the kernels read, keeping the current body states."""
        nb = len(self.bodies)
        old = self._b
        kv = max([len(b._tables["velocity"][0]) for b in self.bodies] + [1])
        kl = max([len(b._tables["load"][0]) for b in self.bodies] + [1])
        a = {
            "pos": np.zeros((nb, 3)), "rot": np.zeros((nb, 3, 3)), "axis": np.zeros((nb, 3)),
            "vel": np.zeros((nb, 3)), "omega": np.zeros((nb, 3)), "geom": np.zeros((nb, 3)),
            "mat": np.zeros(nb, dtype=np.int64), "inv_mass": np.zeros(nb), "inv_inertia": np.zeros((nb, 3)),
            "free": np.zeros((nb, 6), dtype=np.bool_), "gravity": np.zeros(nb, dtype=np.bool_),
            "damping": np.zeros(nb),
            "vt_t": np.zeros((nb, kv)), "vt_v": np.zeros((nb, kv, 6)), "vt_n": np.ones(nb, dtype=np.int64),
            "ld_t": np.zeros((nb, kl)), "ld_v": np.zeros((nb, kl, 6)), "ld_n": np.ones(nb, dtype=np.int64),
        }
        for k, body in enumerate(self.bodies):
            if old is not None and k < len(old["pos"]) and body is not new:
                for key in ("pos", "rot", "axis", "vel", "omega"):
                    a[key][k] = old[key][k]
            else:
                a["pos"][k] = body.position
                a["rot"][k] = body.rotation()
                a["axis"][k] = a["rot"][k][:, 2]
                vt = body._tables["velocity"]
                a["vel"][k] = [np.interp(self.time, vt[0], vt[1][:, c]) for c in range(3)]
                a["omega"][k] = [np.interp(self.time, vt[0], vt[1][:, c]) for c in range(3, 6)]
            a["geom"][k] = (body.radius, body.half_width, body.edge_radius)
            a["mat"][k] = body.material
            a["inv_mass"][k] = 1.0 / body.mass
            a["inv_inertia"][k] = 1.0 / np.asarray(body.inertia, float)
            a["free"][k] = body.free
            a["gravity"][k] = body.gravity
            a["damping"][k] = body.damping
            for name, (tt, vv) in (("vt", body._tables["velocity"]), ("ld", body._tables["load"])):
                a[f"{name}_t"][k, : len(tt)] = tt
                a[f"{name}_v"][k, : len(tt)] = vv
                a[f"{name}_n"][k] = len(tt)
        if old is not None and len(old["pos"]) == nb:
            a["pos_build"], a["axis_build"] = old["pos_build"], old["axis_build"]
        else:  # a new body: the lists are rebuilt before the next step anyway
            a["pos_build"], a["axis_build"] = a["pos"].copy(), a["axis"].copy()
        self._b = a

    def body(self, index) -> "BodyView":
        """A live view of rigid body ``index`` (pose, velocities, contact loads)."""
        return BodyView(self, index)

    # ------------------------------------------------------------------ lists and forces
    def _invalidate(self, particles_changed=False):
        if particles_changed and self._lists is not None:
            n = len(self.radii)
            self._lists = self._lists._replace(start=pad_start(self._lists.start, n),
                                               wstart=pad_start(self._lists.wstart, n))
        self._needs_rebuild = True
        self._forces_valid = False

    def _ensure_lists(self):
        if self._lists is not None and not self._needs_rebuild:
            return
        if self._b is None:
            self._pack_bodies()
        rolling = self.rolling_model == "epsd"
        old = self._lists
        if old is None:
            s0, n0, h0, r0 = empty_lists()
            old = (s0, n0, h0, r0, s0, n0, h0, r0)
        update_images(self.positions, self.velocities, self.angular_velocities, self.asleep, self._img_src,
                      self._img_sign, self._img_wsign)
        n_real = self.n_real
        start, nbr, hist, rhist = build_pair_list(self.positions, self.radii, self.skin, rolling, n_real, *old[:4])
        b = self._b
        wlists = build_wall_list(self.positions, self.radii, self.skin, self.body_skin, rolling, n_real,
                                 self._p_point, self._p_normal, b["pos"], b["axis"], b["geom"], *old[4:8])
        self._set_lists(start, nbr, hist, rhist, *wlists)
        self._pos_build = self.positions.copy()
        b["pos_build"] = b["pos"].copy()
        b["axis_build"] = b["axis"].copy()
        self._needs_rebuild = False
        self.n_rebuilds += 1

    def _set_lists(self, start, nbr, hist, rhist, wstart, wid, whist, wrhist):
        """Install built (or restored) lists, with the bonds placed in them."""
        self._lists = Lists(start, nbr, hist, rhist, wstart, wid, whist, wrhist,
                            np.zeros(0, dtype=np.int32), np.zeros(0, dtype=np.int64))
        self._map_bonds()

    def _map_bonds(self):
        """Place the bonds in the pair list (:func:`~tiresnow.dem.bonds.map_bonds`)."""
        if self._lists is not None:
            pair_bond, orphans = map_bonds(self._lists.start, self._lists.nbr, self.bonds_ij, self.bonds_broken)
            self._lists = self._lists._replace(pair_bond=pair_bond, orphans=orphans)

    def _buffers(self):
        nw = len(self._p_mat) + len(self.bodies)
        bufs = getattr(self, "_bufs", None)
        if bufs is None or bufs[0].shape[1] != len(self.radii) or bufs[2].shape[1] != nw:
            self._bufs = allocate_buffers(len(self.radii), nw, self.n_chunks)
            if getattr(self, "wall_loads", None) is None or self.wall_loads.shape[0] != nw:  # new spheres alone keep them
                self.wall_loads = np.zeros((nw, 12))
        return self._bufs

    def _inv(self):
        """Inverse masses and moments of inertia (0: a fixed sphere). A mirror image has its
        source's, so a pair's dashpots see the whole domain's masses; the integrator never moves an
        image (it is set from its source, :mod:`tiresnow.dem.mirror`)."""
        held = self.fixed.copy()
        held[self.n_real:] = self.fixed[self._img_src]
        inv_mass = np.where(held, 0.0, 1.0 / self.masses)
        inv_inertia = np.where(held, 0.0, 1.0 / (0.4 * self.masses * self.radii**2))
        return inv_mass, inv_inertia

    # the records the compiled step reads (tiresnow.dem.state); they share the arrays above
    def _particles(self, inv_mass, inv_inertia):
        return Particles(self.positions, self.velocities, self.angular_velocities, self.forces, self.torques,
                         self.external_forces, self.radii, self.masses, inv_mass, inv_inertia,
                         self.materials_index, self._pos_build, self.asleep, self.quiet, self._img_src,
                         self._img_sign, self._img_wsign)

    def _planes(self):
        return Planes(self._p_point, self._p_normal, self._p_mat)

    def _bodies(self):
        return Bodies(**self._b)

    def _bonds(self):
        return Bonds(self.bonds_ij, self.bonds_par, self.bonds_state, self.bonds_broken)

    def _table(self):
        t = self.table
        return Table(t.e_eff, t.g_eff, t.beta, t.friction, t.rolling_friction, t.cohesion, t.yield_pressure,
                     t.sinter_strength)

    def _compute_forces_now(self):
        """Evaluate the loads at the current state (used once before the first step)."""
        update_images(self.positions, self.velocities, self.angular_velocities, self.asleep, self._img_src,
                      self._img_sign, self._img_wsign)
        self._ensure_lists()
        f_buf, t_buf, w_buf = self._buffers()
        broken, _ = compute_forces(
            self._particles(*self._inv()), self._planes(), self._bodies(), self._bonds(), self._lists,
            self._table(), ROLLING_MODELS[self.rolling_model], self.rolling_damping, self.dt, f_buf, t_buf, w_buf)
        self.bonds_broken_total += broken
        reduce_buffers(f_buf, t_buf, w_buf, self.external_forces, self.forces, self.torques, self.wall_loads)
        self._forces_valid = True

    # ------------------------------------------------------------------ running
    def default_domain(self):
        """The default health-check box ``(lo, hi)`` [m]: on each axis side faced by a plane whose
        normal is that axis (a floor, a side wall), the plane's coordinate minus 10 of the largest
        radii (or the particles' own extent minus as much, if some already lie beyond it); +-inf
        where no such plane bounds the particles. Inclined planes and bodies bound nothing (a
        body moves; an inclined plane bounds no axis)."""
        pad = 10.0 * float(self.radii.max())
        lo = np.full(3, -np.inf)
        hi = np.full(3, np.inf)
        pmin, pmax = self.positions.min(axis=0), self.positions.max(axis=0)
        for point, normal in zip(self._p_point, self._p_normal):
            axis = np.flatnonzero(np.abs(normal) > 1.0 - 1e-12)
            if len(axis) != 1:
                continue
            c = int(axis[0])
            if normal[c] > 0:   # the domain is on the +c side of the plane
                lo[c] = max(lo[c], min(point[c], pmin[c]) - pad)
            else:
                hi[c] = min(hi[c], max(point[c], pmax[c]) + pad)
        return lo, hi

    def _resolve_domain(self):
        if self.domain is None:
            self.domain = self.default_domain()

    def run(self, duration):
        """Advance the simulation by ``duration`` seconds (rounded to whole steps)."""
        if not (duration >= 0 and math.isfinite(duration)):
            raise ValueError(f"duration must be >= 0 seconds, got {duration!r}")
        self.run_steps(int(round(duration / self.dt)))

    def run_steps(self, nsteps):
        """Advance by ``nsteps`` time steps, calling the observers on their schedule."""
        if len(self.radii) == 0:
            raise ValueError("run: no spheres in the simulation")
        dt = self.dt
        self._resolve_domain()
        if not self._forces_valid:
            self._compute_forces_now()
        target = self.step_count + int(nsteps)
        self._run_end = (target, _time.perf_counter(), self.step_count)
        inv_mass, inv_inertia = self._inv()
        prm = params(dt, self.gravity, math.exp(-self.background_damping * dt), self.skin, self.body_skin,
                     ROLLING_MODELS[self.rolling_model], self.rolling_damping, self.domain[0], self.domain[1],
                     self.v_max, *self._sleep_params(dt))
        n = len(self.radii)
        scratch = Scratch(*self._buffers(), self.wall_loads, np.zeros(n), np.zeros(n, dtype=np.int64),
                          np.zeros(n, dtype=np.uint8))
        while self.step_count < target:
            chunk_end = min([target] + [o[2] for o in self._schedule()])
            n = chunk_end - self.step_count
            if n > 0:
                self._advance(n, prm, inv_mass, inv_inertia, scratch)
                if self.mirror_codes and self._maintain_images():  # new images: new array sizes
                    inv_mass, inv_inertia = self._inv()
                    m = len(self.radii)
                    scratch = Scratch(*self._buffers(), self.wall_loads, np.zeros(m), np.zeros(m, dtype=np.int64),
                                      np.zeros(m, dtype=np.uint8))
            for obs in self._schedule():
                if obs[2] <= self.step_count:
                    obs[2] = self.step_count + obs[1]
                    obs[0](self)

    def _sleep_params(self, dt):
        """(speed [m/s], rest steps, body distance [m]) of the sleep criterion; 0 steps: off."""
        if self.sleep is None:
            self.asleep[:] = 0
            return 0.0, 0, 0.0
        return self.sleep.speed_m_s, self.sleep.rest_steps(dt), self.sleep.body_distance_m

    def _advance(self, n, prm, inv_mass, inv_inertia, scratch):
        if self._needs_rebuild:
            self._ensure_lists()
        counters = np.zeros(_int.N_COUNTERS, dtype=np.int64)
        self._lists = _int.advance(n, self.step_count, prm, self._particles(inv_mass, inv_inertia), self._planes(),
                                   self._bodies(), self._bonds(), self._lists, self._table(), scratch, counters)
        dt = prm.dt
        done = int(counters[_int.C_STEPS])
        self.step_count += done
        self.n_rebuilds += int(counters[_int.C_REBUILDS])
        self.bonds_broken_total += int(counters[_int.C_BROKEN])
        self.asleep_sphere_steps += int(counters[_int.C_ASLEEP])
        self.pair_steps += int(counters[_int.C_PAIRS])
        self.asleep_pair_steps += int(counters[_int.C_PAIRS_ASLEEP])
        status = int(counters[_int.C_STATUS])
        if status != _int.STATUS_OK:
            i = int(counters[_int.C_INDEX])
            raise HealthError(
                f"DEM health check failed at t={self.time:.6g} s (step {self.step_count}): "
                f"{_STATUS_TEXT[status]} for particle {i} at x={self.positions[i].tolist()}, "
                f"v={self.velocities[i].tolist()} (v_max={self.v_max} m/s, domain={self.domain[0].tolist()}"
                f"..{self.domain[1].tolist()}); dt={dt:.3e} s")

    # ------------------------------------------------------------------ measurements
    @property
    def n_particles(self):
        return len(self.radii)

    @property
    def n_asleep(self):
        """Number of real spheres asleep now (:mod:`tiresnow.dem.sleep`; fixed spheres never sleep)."""
        return int(self.asleep[: self.n_real].sum())

    def asleep_fraction(self):
        """Mean fraction of the free (not fixed) real spheres asleep over the steps run so far (0
        without sleeping)."""
        free = self.n_real - int(self.fixed[: self.n_real].sum())
        return self.asleep_sphere_steps / (free * self.step_count) if self.step_count and free else 0.0

    def asleep_pair_fraction(self):
        """Fraction of the pair-list entries, summed over the steps run, with both grains asleep:
        the pair evaluations the force loop skipped (0 without sleeping)."""
        return self.asleep_pair_steps / self.pair_steps if self.pair_steps else 0.0

    @property
    def n_bonds_intact(self):
        return int(len(self.bonds_broken) - self.bonds_broken.sum())

    def progress(self):
        """(steps done in the current run, steps in it, wall seconds since it began)."""
        if self._run_end is None:
            return 0, 0, 0.0
        target, t0, s0 = self._run_end
        return self.step_count - s0, target - s0, _time.perf_counter() - t0

    def plane_load(self, index):
        """Contact force (3,) [N] that the spheres exert on plane ``index`` at the current time."""
        if not self._forces_valid:
            self._compute_forces_now()
        return self.wall_loads[index, 0:3].copy()

    def neighbor_count(self):
        """Number of entries of the pair list (a memory and cost figure)."""
        self._ensure_lists()
        return int(self._lists[0][-1])

    def memory_bytes(self):
        """Bytes held by the particle state, lists, histories, bonds and buffers."""
        arrays = [self.positions, self.velocities, self.angular_velocities, self.forces, self.torques,
                  self.radii, self.masses, self.materials_index, self.fixed, self.asleep, self.quiet, self.bonds_ij,
                  self.bonds_par, self.bonds_state, self.bonds_broken, getattr(self, "_pos_build", np.zeros(0))]
        arrays += list(self._lists or ()) + list(getattr(self, "_bufs", ()))
        return int(sum(a.nbytes for a in arrays)) + 2 * 8 * 4 * self.n_particles  # + run scratch (disp2, bad, inv)


class BodyView:
    """Live view of a rigid body in a :class:`Simulation` (all SI, world frame).

    Attributes (read-only unless noted): ``position`` (3,) [m]; ``rotation`` (3, 3) local->world;
    ``axis`` (3,); ``velocity`` (3,) [m/s]; ``angular_velocity`` (3,) [rad/s];
    ``contact_force`` / ``contact_torque`` (3,) the particles' loads on the body [N, N m] (torque
    about its centre); ``normal_force`` / ``tangential_force`` (3,) the sums of the normal and
    the tangential parts of those contact forces [N].
    """

    def __init__(self, sim, index):
        self._sim = sim
        self._k = index

    def _row(self):
        sim = self._sim
        if not sim._forces_valid and sim.n_particles:
            sim._compute_forces_now()
        return sim.wall_loads[len(sim._p_mat) + self._k] if hasattr(sim, "wall_loads") else np.zeros(12)

    position = property(lambda s: s._sim._b["pos"][s._k].copy())
    rotation = property(lambda s: s._sim._b["rot"][s._k].copy())
    axis = property(lambda s: s._sim._b["axis"][s._k].copy())
    velocity = property(lambda s: s._sim._b["vel"][s._k].copy())
    angular_velocity = property(lambda s: s._sim._b["omega"][s._k].copy())
    contact_force = property(lambda s: s._row()[0:3].copy())
    contact_torque = property(lambda s: s._row()[3:6].copy())
    normal_force = property(lambda s: s._row()[6:9].copy())
    tangential_force = property(lambda s: s._row()[9:12].copy())
