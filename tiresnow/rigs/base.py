"""The bed's base: how the snow is held on its floor at z = 0 (``snow.base``).

* ``frictional``: the steel floor plane alone; the bed rests on it by contact friction
  (``contact.snow_steel.friction``) and can slide on it.
* ``rough``: the grains touching the floor are held fixed (a fixed layer of grains, the bed's own
  bottom grains in their packed places) and their bonds to the free grains are removed, so the
  bed above rests on a rough floor of grains by friction and interlocking. (Pressure sintering
  may still glue pressed grains to it during a run.)
* ``frozen``: every grain touching the floor is bonded to a fixed *anchor* sphere of its own radius
  straight below it, below the floor plane, its top ``ANCHOR_GAP`` radii below the grain's bottom (so
  the two never touch and the plane alone carries the contact); the bond has ``snow.bonds``' law,
  modulus, radius ratio, stiffness ratio, damping and compressive strength, with tensile = shear
  strength ``snow.base.strength_Pa``. Once a base bond breaks the grain is back on the frictional
  floor. A bond of shear stiffness k_s A carries a horizontal pull F with an elastic slip F / (k_s A)
  and breaks in shear at F = strength x pi r_b^2 (r_b = radius_ratio x r) when bending stays below the
  tensile strength (``tests/rigs/test_base.py`` checks both on a slab).

"Touching the floor": centre height - radius < ``snow.bonds.gap_tolerance`` x radius (the bed
bonds' rule for touching grains). The base is applied when a rig builds its simulation from a bed
packed on the frictional floor, in its rest state; the bed records the base it was made for
(:attr:`~tiresnow.dem.packing.Bed.base`) and a rig refuses a bed made for another base (a bed
without the record, packed before bases existed, counts as ``frictional``).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from .snowspec import snow_spec

KINDS = ("frictional", "rough", "frozen")
ANCHOR_GAP = 0.25  # frozen: an anchor's top lies this many grain radii below its grain's bottom
BOTTOM_LAYER_RADII = 1.6  # the bottom layer: free grains whose centres start this many mean radii above the base


def base_spec(cfg) -> dict:
    """What identifies the base of ``cfg`` (stored in the bed, compared by the rigs)."""
    return dict(snow_spec(cfg).base)


def bed_base(bed) -> dict:
    """The base a bed was made for (``frictional`` for a bed packed before bases existed)."""
    return dict(bed.base) if bed.base is not None else {"kind": "frictional"}


def with_base(bed, cfg):
    """The same grains, recorded for the base of ``cfg`` (a base is applied when a rig builds its
    simulation, so one packing serves every base: side-by-side comparisons on the same grains)."""
    return replace(bed, base=base_spec(cfg))


def check_base(cfg, bed):
    """Refuse a bed made for another base than ``snow.base`` (one line naming the key)."""
    _check_base(base_spec(cfg), bed)


def _check_base(want, bed):
    have = bed_base(bed)
    if want != have:
        raise ValueError(f"snow.base = {want} but the bed was made for base {have}: pack the bed again "
                         f"for this base (a bed is not reused across bases)")


def floor_grains(positions, radii, gap_tolerance):
    """Mask of the grains touching the floor z = 0: centre - radius < gap_tolerance x radius."""
    return positions[:, 2] - radii < gap_tolerance * radii


@dataclass
class Base:
    """A base as applied to a simulation: ``kind``, the fixed spheres (``fixed``: sphere indices of
    the rough layer or the anchors) and the base bonds (``bonds``: bond indices)."""

    kind: str
    fixed: np.ndarray
    bonds: np.ndarray

    @classmethod
    def of(cls, sim, snow):
        """The base as it stands in ``sim``: its fixed spheres, and the bonds with exactly one end
        fixed (a frozen base's bonds, and any neck pressure-sintered onto a rough layer)."""
        fixed = np.flatnonzero(sim.fixed)
        ends = sim.fixed[sim.bonds_ij] if len(sim.bonds_ij) else np.zeros((0, 2), bool)
        return cls(snow.base["kind"], fixed, np.flatnonzero(ends.sum(axis=1) == 1))

    def broken(self, sim) -> int:
        """Base bonds broken so far."""
        return int(sim.bonds_broken[self.bonds].sum()) if len(self.bonds) else 0

    def bottom_cut(self, mean_radius):
        """Centre height [m] below which a free grain starts in the bottom layer: within
        ``BOTTOM_LAYER_RADII`` mean radii of the floor, or of one grain diameter above it on a rough
        base (whose first diameter is the fixed layer)."""
        return (BOTTOM_LAYER_RADII + (2.0 if self.kind == "rough" else 0.0)) * mean_radius


def add_bed(sim, snow, bed, material):
    """Put ``bed`` into ``sim`` (spheres and bonds, no walls: the rig adds its own; the bed's mirror
    planes, if it has any) on the base of the snow (a :class:`~tiresnow.rigs.snowspec.SnowSpec`), as
    its ``material`` (also the anchors'). Refuses a bed made for another base. Returns ``(sphere
    indices of the bed's grains, Base)``. The spheres come first (the bed's, then a frozen base's
    anchors), then the mirror planes, so the anchors near a plane have images too, then the bonds."""
    _check_base(dict(snow.base), bed)
    kind = snow.base["kind"]
    if kind not in KINDS:
        raise ValueError(f"snow.base.kind = {kind!r}; allowed: {', '.join(KINDS)}")
    none = np.zeros(0, dtype=np.int64)
    idx = bed.add_spheres(sim, material)
    on_floor = np.flatnonzero(floor_grains(bed.positions, bed.radii, snow.gap_tolerance))
    if kind == "frictional":
        bed.add_bonds(sim, idx)
        return idx, Base(kind, none, none)
    if kind == "rough":
        pairs = bed.bond_pairs  # a pair's second grain may be an image: held as its source is
        held = np.isin(pairs, on_floor)
        keep = ~(held.any(axis=1) & ~held.all(axis=1))  # no bond to a free grain
        bed.add_bonds(sim, idx, pairs[keep], bed.bond_codes[keep])  # glued free, as packed; then held
        sim.fixed[idx[on_floor]] = True
        return idx, Base(kind, idx[on_floor].astype(np.int64), none)
    grains = idx[on_floor]
    r = sim.radii[grains]
    anchors = sim.positions[grains].copy()
    anchors[:, 2] -= (2.0 + ANCHOR_GAP) * r  # the anchor's top ANCHOR_GAP r below the grain's bottom
    a_idx = sim.add_spheres(anchors, r, material=material, fixed=True)
    bed.add_bonds(sim, idx)
    b0 = len(sim.bonds_ij)
    try:
        sim.add_bonds(snow.base_bond, pairs=np.stack([grains, a_idx], axis=1))
    except ValueError as err:
        raise ValueError(f"snow.base.strength_Pa / snow.bonds (the frozen base's bonds): {err}") from None
    return idx, Base(kind, a_idx.astype(np.int64), np.arange(b0, len(sim.bonds_ij)))
