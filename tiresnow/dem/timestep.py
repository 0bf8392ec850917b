"""The time-step policy: the largest step tiresnow accepts, the default step, and the check.

    T_R    = the smallest Rayleigh step over the spheres (:func:`~tiresnow.dem.materials.rayleigh_timestep`)
    dt_max = min(T_R, 1 / omega_bond,max)                      (:func:`stable_timestep`)
    dt     = min(dt_fraction T_R, 0.5 / omega_bond,max)        (:func:`default_timestep`, when none is given)

Hertz contacts are stable well past T_R for the overlaps of a sane run; omega_bond,max is the
stiffest sphere on all of its bonds (:func:`~tiresnow.dem.bonds.bond_critical_timestep`), counted
with room for the bonds pressure sintering may still add when it is enabled. Velocity Verlet needs
omega dt < 2; the limit keeps a factor 2 of margin, the default another factor 2 (~13 steps per
period of the stiffest bond). Why the bonded default is 0.12 T_R: docs/performance.md.
"""

from __future__ import annotations

from .bonds import bond_critical_timestep
from .materials import rayleigh_timestep


def smallest_rayleigh_timestep(radii, materials_index, materials):
    """Smallest Rayleigh time step over the spheres [s]."""
    if len(radii) == 0:
        raise ValueError("rayleigh_timestep: no spheres")
    return min(rayleigh_timestep(r, materials[m])
               for r, m in {(float(r), int(m)) for r, m in zip(radii, materials_index)})


def stable_timestep(t_rayleigh, bonds_ij, bonds_par, masses, radii, sintering=None):
    """dt_max [s] (module docstring); ``sintering``: the BondModel of bonds that may still form."""
    return min(t_rayleigh, bond_critical_timestep(bonds_ij, bonds_par, masses, radii, sintering))


def default_timestep(t_rayleigh, dt_fraction, bonds_ij, bonds_par, masses, radii):
    """The default dt [s]: ``dt_fraction`` T_R, or half the bond limit if that is smaller."""
    return min(dt_fraction * t_rayleigh, 0.5 * bond_critical_timestep(bonds_ij, bonds_par, masses, radii))


def check_timestep(dt, limit, t_rayleigh, sintering=False):
    """Refuse (ValueError, one line naming the limit) a ``dt`` above ``limit``."""
    if dt > limit:
        raise ValueError(f"dt={dt:.3e} s exceeds the stable limit {limit:.3e} s "
                         f"(min of the Rayleigh step {t_rayleigh:.3e} s and the bond limit"
                         f"{', with room for pressure-sintered bonds' if sintering else ''})")
