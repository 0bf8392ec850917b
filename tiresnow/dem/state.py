"""The engine state as the compiled step sees it: a few named records of arrays.

:func:`~tiresnow.dem.integrator.advance` and :func:`~tiresnow.dem.forces.compute_forces` take
these records instead of one positional argument per array, so a field is added in one place (its
record here, the :class:`~tiresnow.dem.simulation.Simulation` method that fills it, and the kernel
that reads it). They are ``collections.namedtuple`` classes, which numba compiles as typed tuples:
fields are read by name in nopython code at no cost, the arrays stay shared with the Python side
(the kernels update them in place), and the tuples themselves are immutable (a rebuilt neighbour
list is returned as a new :class:`Lists`). All SI units.

=============  ===============================================================================
record         fields
=============  ===============================================================================
Particles      ``pos, vel, omega, force, torque`` (N, 3) [m, m/s, rad/s, N, N m];
               ``ext_force`` (N, 3) applied forces [N]; ``radius, mass`` (N,) [m, kg];
               ``inv_mass, inv_inertia`` (N,) (0: fixed sphere) [1/kg, 1/(kg m^2)];
               ``material`` (N,) int64; ``pos_build`` (N, 3) centres at the last list build [m];
               ``asleep`` (N,) uint8 (1: not integrated, :mod:`tiresnow.dem.sleep`), ``quiet``
               (N,) int32 steps spent at rest; the mirror images (:mod:`tiresnow.dem.mirror`), the
               last K spheres: ``img_src`` (K,) int64 each one's source sphere, ``img_sign`` (K, 3)
               its position's and velocity's sign per axis, ``img_wsign`` (K, 3) its spin's
Planes         ``point, normal`` (P, 3) [m, -] (unit normal into the domain); ``mat`` (P,) int64
Bodies         ``pos`` (B, 3), ``rot`` (B, 3, 3) local->world, ``axis`` (B, 3) (rot's 3rd column),
               ``vel, omega`` (B, 3); ``geom`` (B, 3) radius, half-width, edge radius [m];
               ``mat`` (B,) int64; ``inv_mass`` (B,), ``inv_inertia`` (B, 3); ``free`` (B, 6) bool
               (DOF integrated, else prescribed); ``gravity`` (B,) bool; ``damping`` (B,) [N s/m];
               velocity table ``vt_t`` (B, K) [s], ``vt_v`` (B, K, 6), ``vt_n`` (B,) rows used;
               load table ``ld_t, ld_v, ld_n`` likewise [N, N m];
               ``pos_build, axis_build`` (B, 3) pose at the last list build
Bonds          ``ij`` (M, 2) int64, ``par`` (M, N_PAR), ``state`` (M, 9), ``broken`` (M,) uint8
               (:mod:`tiresnow.dem.bonds`)
Lists          ``start`` (N+1,) CSR offsets of the half pair list ``nbr`` (j > i), its contact
               histories ``hist`` (K, 4), ``rhist`` (K, 3); ``wstart, wid, whist, wrhist`` the
               same for wall contacts (id < P: plane, else body id + P)
               (:mod:`tiresnow.dem.neighbors`); ``pair_bond`` (K,) int32 bond of each pair
               entry or -1, ``orphans`` intact bonds whose pair is not listed
               (:func:`~tiresnow.dem.bonds.map_bonds`)
Table          the material-pair contact table, each (M, M): ``e_eff, g_eff, beta, mu, mu_r,
               coh, yield_p, sinter`` (:func:`~tiresnow.dem.materials.contact_table`)
Params         run constants: ``dt`` [s], ``gravity`` (3,) [m/s^2], ``damp_factor`` (background
               damping per step, exp(-c dt)), ``skin, body_skin`` [m], ``rolling_model`` (int,
               :data:`~tiresnow.dem.contact.ROLLING_MODELS`), ``eta_r`` [-], ``domain_lo,
               domain_hi`` (3,) health-check box [m], ``v_max`` [m/s]; sleeping grains
               (:mod:`tiresnow.dem.sleep`): ``sleep_speed`` [m/s], ``sleep_steps`` (rest time in
               steps; 0: nobody sleeps), ``sleep_body_distance`` [m]
Scratch        per-run work arrays: ``f_buf, t_buf`` (nt, N, 3), ``wall_buf`` (nt, P + B, 12)
               per-chunk buffers; ``wall_out`` (P + B, 12) walls' and bodies' loads
               (:mod:`tiresnow.dem.forces`); ``disp2`` (N,) squared displacement since the
               build [m^2]; ``bad`` (N,) int64 health status per sphere; ``stir`` (N,) uint8
               (:func:`~tiresnow.dem.sleep.update_sleep`)
=============  ===============================================================================

Field types must not vary between calls (a float where an int was, an int32 array where an
int64 was): numba compiles one version per record type. The constructors below fix them.
"""

from __future__ import annotations

from collections import namedtuple

import numpy as np

Particles = namedtuple("Particles", "pos vel omega force torque ext_force radius mass inv_mass inv_inertia "
                                    "material pos_build asleep quiet img_src img_sign img_wsign")
Planes = namedtuple("Planes", "point normal mat")
Bodies = namedtuple("Bodies", "pos rot axis vel omega geom mat inv_mass inv_inertia free gravity damping "
                              "vt_t vt_v vt_n ld_t ld_v ld_n pos_build axis_build")
Bonds = namedtuple("Bonds", "ij par state broken")
Lists = namedtuple("Lists", "start nbr hist rhist wstart wid whist wrhist pair_bond orphans")
Table = namedtuple("Table", "e_eff g_eff beta mu mu_r coh yield_p sinter")
Params = namedtuple("Params", "dt gravity damp_factor skin body_skin rolling_model eta_r domain_lo domain_hi v_max "
                              "sleep_speed sleep_steps sleep_body_distance")
Scratch = namedtuple("Scratch", "f_buf t_buf wall_buf wall_out disp2 bad stir")


def params(dt, gravity, damp_factor, skin, body_skin, rolling_model, eta_r, domain_lo, domain_hi, v_max,
           sleep_speed=0.0, sleep_steps=0, sleep_body_distance=0.0):
    """A :class:`Params` with its field types fixed (floats, an int, float64 vectors)."""
    return Params(float(dt), np.asarray(gravity, dtype=np.float64), float(damp_factor), float(skin),
                  float(body_skin), int(rolling_model), float(eta_r), np.asarray(domain_lo, dtype=np.float64),
                  np.asarray(domain_hi, dtype=np.float64), float(v_max), float(sleep_speed), int(sleep_steps),
                  float(sleep_body_distance))
