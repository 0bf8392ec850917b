"""Pressure sintering as an *updater*: a callable the run loop calls on its schedule that changes
the state (it adds bonds), unlike an observer, which only reads it (HOOMD-blue separates the two
the same way). :meth:`~tiresnow.dem.Simulation.enable_pressure_sintering` registers one.

Every ``every`` steps, each touching pair of the neighbour list not joined by an intact bond whose
Hertz mean contact pressure has reached ``min_pressure`` [Pa]
(:func:`~tiresnow.dem.bonds.pressed_pairs`) gets a ``model`` bond, glued where the pair is (no load
at gluing: it holds the compaction that formed it and resists what follows). The new bonds act
from the next force evaluation: the loads of the current step stay valid (re-evaluating them would
advance every contact's history a second time within one step).
"""

from __future__ import annotations

from .bonds import BondModel, pressed_pairs


class PressureSintering:
    """The updater; ``sim.bonds_sintered_total`` counts the bonds it made."""

    def __init__(self, model: BondModel, min_pressure):
        self.model = model
        self.min_pressure = float(min_pressure)

    def __call__(self, sim):
        start, nbr = sim._lists[0], sim._lists[1]
        pairs = pressed_pairs(sim.positions, sim.radii, sim.materials_index, sim.table.e_eff, start, nbr,
                              self.min_pressure, sim.bonds_ij, sim.bonds_broken)
        if len(pairs):
            # within the time-step bound checked when sintering was enabled
            sim._append_bonds(self.model, pairs, check=False, invalidate=False)
            sim.bonds_sintered_total += len(pairs)
