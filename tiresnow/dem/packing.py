"""Settled, sintered snow beds: build, measure, save and load.

:func:`pack_bed` makes a bed of spheres in a box with a floor at z = 0:

1. insert spheres without overlap, the lowest ones holding ``fill_ratio`` times the solid volume
   of a bed of packing fraction 0.6 and the target height (radii uniform in r (1 +- spread)):
   ``insertion="lattice"`` on a jittered hexagonal close-packed lattice (cells of radius
   1.08 r_max), ``"random"`` as a Poisson-disk gas (centres 2.02 r_max apart or more, solid
   fraction ~0.30). The grains fall straight and keep much of where they started: the lattice
   packs denser, and its walls and mirror planes loosen the bed beside them more
   (docs/domain.md);
2. settle under gravity (contacts with the material's own cohesion, so cohesive snow forms a
   looser skeleton than the ~0.6 of cohesionless spheres) until the mean speed falls below
   ``settle_speed``;
3. trim every sphere reaching above the target height, settle again;
4. glue parallel bonds between touching spheres (the sintered necks);
5. optionally (``removed_fraction`` f > 0, a porous skeleton like snow's): remove a random
   fraction f of the grains before gluing, drop the grains left without a bond, glue, and settle
   once more with the bonds carrying the skeleton.

The spheres are stored in cell order (sorted along z, y, x cells of one diameter) so that
neighbours are close in memory. Same arguments and seed => the same bed, bit for bit, for a
given ``n_chunks``.

With ``mirror`` planes (``"y"``: y = 0, ``"x"``: x = 0; :mod:`tiresnow.dem.mirror`) the box's wall
on that side is a mirror plane done with images instead: the bed is one half (or quarter) of a
mirror-symmetric bed, packed and bonded with its images, so the packing and the bond network are
continuous across the plane. A bond to an image is stored as the pair (grain, source grain) with
the image's reflection code (:attr:`Bed.bond_codes`).
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field, replace

import numpy as np

from .bonds import BondModel
from .materials import Material
from .quantities import kinetic_energy
from .simulation import Simulation

__all__ = ["Bed", "PackingError", "pack_bed", "load_bed", "box_walls"]


class PackingError(ValueError):
    """The snow itself would not pack: the bed did not come to rest, or settled lower than asked.
    A property of the material (a calibration candidate can fail this way), not of the call."""


@dataclass
class Bed:
    """A settled bed (SI). ``bond_pairs`` (B, 2) are the sphere pairs glued at bonding time;
    ``bond_codes`` (B,) the reflection code of each pair's second grain (0: the grain itself; else
    its image across the bed's ``mirror`` planes, :mod:`tiresnow.dem.mirror`)."""

    positions: np.ndarray
    radii: np.ndarray
    size: tuple            # (length_x, width_y) [m]
    height: float          # target depth [m]
    material: Material
    bond_pairs: np.ndarray = field(default_factory=lambda: np.zeros((0, 2), dtype=np.int64))
    bond_model: BondModel | None = None
    seed: int = 0
    settle_time: float = 0.0   # simulated time spent settling [s]
    base: dict | None = None   # the floor condition the bed is for (tiresnow.rigs.base; None: packed before bases)
    mirror: tuple = ()         # the mirror planes it was packed with ("x", "y"): the box's sides there
    bond_codes: np.ndarray = None

    def __post_init__(self):
        if self.bond_codes is None:
            self.bond_codes = np.zeros(len(self.bond_pairs), dtype=np.int64)
        self.mirror = tuple(self.mirror)

    @property
    def n_particles(self):
        return len(self.radii)

    @property
    def surface_height(self):
        """The undisturbed snow surface [m]: the mean over square columns two grain diameters
        wide of the highest grain top in each (the level a flat body resting on it meets)."""
        top = self.positions[:, 2] + self.radii
        cell = 4.0 * float(np.mean(self.radii))
        ij = np.floor(self.positions[:, :2] / cell).astype(np.int64)
        key = ij[:, 0] * (int(ij[:, 1].max()) + 1) + ij[:, 1]
        highest = np.full(int(key.max()) + 1, -np.inf)
        np.maximum.at(highest, key, top)
        return float(highest[np.isfinite(highest)].mean())

    def packing_fraction(self):
        """Solid fraction of the box 0..size x 0..surface_height [-] (sphere volumes / box volume)."""
        vol = 4.0 / 3.0 * np.pi * (self.radii**3).sum()
        return float(vol / (self.size[0] * self.size[1] * self.surface_height))

    def bulk_density(self):
        """Bulk density rho_bulk = packing fraction * grain density [kg/m^3]."""
        return self.packing_fraction() * self.material.density

    def add_to(self, sim: Simulation, material=0, walls=True, wall_material=None, offset=(0.0, 0.0, 0.0)):
        """Put this bed into ``sim``: spheres, the box walls (floor + 4 sides, a mirror plane where
        the bed has one), intact bonds. Returns the sphere indices. Bonds are re-glued at their
        stored pairs with zero initial load."""
        idx = self.add_spheres(sim, material, offset)
        if walls:
            box_walls(sim, self.size, material if wall_material is None else wall_material, offset, mirror=self.mirror)
        self.add_bonds(sim, idx)
        return idx

    def add_spheres(self, sim: Simulation, material=0, offset=(0.0, 0.0, 0.0)):
        """The bed's grains into ``sim``; returns their indices. The mirror planes come with the
        bonds (:meth:`add_bonds`), so spheres of the same side (a base's anchors) may follow."""
        off = np.asarray(offset, float)
        for p in self.mirror:
            if off["xy".index(p)] != 0.0:
                raise ValueError(f"offset {tuple(offset)}: a bed with a mirror plane at {p} = 0 is placed unshifted "
                                 f"along {p}")
        return sim.add_spheres(self.positions + off, self.radii, material=material)

    def add_bonds(self, sim: Simulation, idx, pairs=None, codes=None):
        """The bed's mirror planes (if any, and not yet in ``sim``) and its bonds onto the grains
        ``idx`` (:meth:`add_spheres`); ``pairs``/``codes``: a subset of the bonds instead."""
        pairs = self.bond_pairs if pairs is None else pairs
        codes = self.bond_codes if codes is None else codes
        if self.mirror and not sim.mirror_codes:
            sim.add_mirror_planes(self.mirror)
        if self.bond_model is None or not len(pairs):
            return
        i = idx[pairs[:, 0]]
        j = idx[pairs[:, 1]]
        img = codes > 0
        if img.any():
            j = j.copy()
            j[img] = [sim.image_index(a, c) for a, c in zip(j[img].tolist(), codes[img].tolist())]
            if (j < 0).any():
                raise ValueError("bed: a bond across a mirror plane has no image in the simulation (the band "
                                 "is narrower than when the bed was packed)")
        sim.add_bonds(self.bond_model, pairs=np.stack([i, j], axis=1))

    def save(self, path, provenance=None):
        """Write the bed to ``path`` (npz with a JSON metadata record); ``provenance``: the
        caller's JSON-able record of where the bed comes from, stored as ``provenance_json``
        (read by :func:`tiresnow.artifacts.read_bed`)."""
        meta = {"size": list(self.size), "height": self.height, "material": asdict(self.material),
                "bond_model": None if self.bond_model is None else asdict(self.bond_model),
                "seed": self.seed, "settle_time": self.settle_time, "base": self.base, "mirror": list(self.mirror)}
        extra = {} if provenance is None else {"provenance_json": np.array(json.dumps(provenance, sort_keys=True))}
        with open(path, "wb") as fh:
            np.savez_compressed(fh, positions=self.positions, radii=self.radii, bond_pairs=self.bond_pairs,
                                bond_codes=self.bond_codes, meta=np.array(json.dumps(meta)), **extra)


def load_bed(path) -> Bed:
    """Read a bed written by :meth:`Bed.save`."""
    with np.load(path, allow_pickle=False) as data:
        meta = json.loads(str(data["meta"]))
        return Bed(positions=data["positions"], radii=data["radii"], size=tuple(meta["size"]),
                   height=meta["height"], material=Material(**meta["material"]),
                   bond_pairs=data["bond_pairs"],
                   bond_codes=data["bond_codes"] if "bond_codes" in data else None,
                   bond_model=None if meta["bond_model"] is None else BondModel(**meta["bond_model"]),
                   seed=meta["seed"], settle_time=meta["settle_time"], base=meta.get("base"),
                   mirror=tuple(meta.get("mirror", ())))


def box_walls(sim, size, material=0, offset=(0.0, 0.0, 0.0), mirror=()):
    """Floor z = 0 and four side walls of a ``size = (lx, ly)`` box, normals pointing inwards; no
    wall at x = 0 or y = 0 where ``mirror`` names that plane (a mirror plane stands there)."""
    ox, oy, oz = offset
    lx, ly = size
    sim.add_plane((ox, oy, oz), (0, 0, 1), material)
    if "x" not in mirror:
        sim.add_plane((ox, oy, oz), (1, 0, 0), material)
    sim.add_plane((ox + lx, oy, oz), (-1, 0, 0), material)
    if "y" not in mirror:
        sim.add_plane((ox, oy, oz), (0, 1, 0), material)
    sim.add_plane((ox, oy + ly, oz), (0, -1, 0), material)


LATTICE_GAP = 1.08  # insertion lattice: spheres of radius 1.08 r_max, close packed (fraction 0.59)


def _hcp_lattice(lx, ly, lz, a):
    """Centres of hexagonally close-packed spheres of radius ``a`` filling the box (0..lx, 0..ly, 0..lz)."""
    nx = int((lx - 2 * a) / (2 * a)) + 1
    ny = int((ly - 2 * a) / (math.sqrt(3) * a)) + 1
    nz = int((lz - 2 * a) / (2 * math.sqrt(6) / 3 * a)) + 1
    i, j, k = (g.reshape(-1) for g in np.meshgrid(np.arange(nx), np.arange(ny), np.arange(nz), indexing="ij"))
    x = a + 2 * a * i + a * ((j + k) % 2)
    y = a + math.sqrt(3) * a * (j + (k % 2) / 3.0)
    z = a + 2 * math.sqrt(6) / 3 * a * k
    keep = (x <= lx - a) & (y <= ly - a)
    return np.stack([x[keep], y[keep], z[keep]], axis=1)


GAS_FRACTION = 0.30  # random insertion: a Poisson-disk gas (2.02 r_max apart) holds ~0.30 of its box


def _poisson_gas(lx, ly, n, radius, rmax, rng):
    """At least ``n`` random sphere centres at least 2.02 r_max apart, 1.01 r_max or more inside the
    box sides and floor (a mirror plane included: a centre that far from it clears its own image):
    :class:`scipy.stats.qmc.PoissonDisk` (Bridson's sampling) fills a box tall enough for them at
    ``GAS_FRACTION`` (a taller one if it falls short), and the lowest ``n`` are kept."""
    from scipy.stats import qmc

    gap = 1.01 * rmax
    solid = n * 4.0 / 3.0 * math.pi * radius**3
    lz = 1.1 * solid / (GAS_FRACTION * (lx - 2 * gap) * (ly - 2 * gap)) + 4 * gap
    while True:
        engine = qmc.PoissonDisk(3, radius=2 * gap, hypersphere="surface", rng=rng,
                                 l_bounds=[gap, gap, gap], u_bounds=[lx - gap, ly - gap, lz])
        pos = engine.fill_space()
        if len(pos) >= n:
            return pos[np.argsort(pos[:, 2], kind="stable")[:n]]
        lz *= 1.2 * n / max(len(pos), 1)


def _cell_order(pos, cell):
    keys = np.floor(pos / cell).astype(np.int64)
    return np.lexsort((keys[:, 0], keys[:, 1], keys[:, 2]))


def _settle(sim, settle_speed, max_time, chunk=0.01, progress=None):
    """Run until the rms speed is below ``settle_speed`` [m/s] (or ``max_time``); returns
    ``(time run [s], final rms speed [m/s])``."""
    t0 = sim.time
    n = sim.n_real
    while sim.time - t0 < max_time:
        sim.run(chunk)
        vrms = math.sqrt(2.0 * kinetic_energy(sim) / sim.masses[: sim.n_real].sum())
        if progress:
            progress(f"settling t={sim.time - t0:.3f} s  v_rms={vrms:.2e} m/s  N={n}")
        if vrms < settle_speed:
            break
    return sim.time - t0, vrms


def _check_rest(vrms, settle_speed, max_settle_time, material):
    """Never hand on a bed that is still moving as if it were settled."""
    if not vrms < settle_speed:
        raise PackingError(f"pack_bed: the bed did not come to rest within max_settle_time={max_settle_time} s "
                         f"(rms speed {vrms:.2g} m/s, settle_speed={settle_speed} m/s); a strong cohesion "
                         f"(here {material.cohesion_energy_density:g} J/m^3) or a skeleton that is still "
                         f"collapsing can keep it moving")


def pack_bed(size, height, radius, material: Material, *, radius_spread=0.1, seed=0,
             bond_model: BondModel | None = None, cohesion_while_forming=True, fill_ratio=1.15,
             settle_speed=2e-3, max_settle_time=1.5, background_damping=10.0, rolling_model="cdt",
             removed_fraction=0.0, n_chunks=None, progress=None, mirror=(), insertion="lattice") -> Bed:
    """Build a settled (optionally bonded) snow bed; see the module docstring.

    Args:
        size: (length_x, width_y) of the box [m].
        height: target bed depth [m].
        radius: mean sphere radius [m]; radii uniform in radius (1 +- radius_spread).
        material: the snow grains.
        seed: random seed of the radii and the lattice jitter.
        bond_model: parallel bonds glued once the bed is settled (None: no bonds).
        cohesion_while_forming: keep the material's SJKR cohesion on while settling (looser beds).
        fill_ratio: solid volume inserted relative to a 0.6-dense bed of the target height (> 1;
            the excess is trimmed).
        settle_speed: rms speed [m/s] below which the bed counts as settled.
        max_settle_time: simulated-time cap of each settling stage [s].
        background_damping: velocity damping rate [1/s] used only while settling (removed for
            the rigs' runs; it speeds up settling and leaves the static state unchanged).
        removed_fraction: fraction of the settled grains removed before bonding, in [0, 0.6)
            (step 5; needs a ``bond_model``).
        mirror: the box's sides at x = 0 / y = 0 that are mirror planes (``"x"``, ``"y"``; module
            docstring) instead of walls.
        insertion: ``"lattice"`` or ``"random"``: where the grains start (module docstring, step 1).
    """
    mirror = tuple(sorted(set(mirror)))
    lx, ly = (float(s) for s in size)
    if not (lx > 0 and ly > 0 and height > 0 and radius > 0):
        raise ValueError("pack_bed: size, height and radius must be > 0 metres")
    if not 0 <= removed_fraction < 0.6:
        raise ValueError(f"removed_fraction must be in [0, 0.6), got {removed_fraction}")
    if removed_fraction > 0 and bond_model is None:
        raise ValueError("removed_fraction > 0 needs a bond_model: unbonded grains would just fall together")
    if not 0 <= radius_spread < 1:
        raise ValueError(f"radius_spread must be in [0, 1), got {radius_spread}")
    if height < 4 * radius or min(lx, ly) < 4 * radius:
        raise ValueError(f"pack_bed: the box {lx}x{ly}x{height} m is under 2 diameters of r={radius} m")
    if insertion not in ("lattice", "random"):
        raise ValueError(f"pack_bed: insertion must be 'lattice' or 'random', got {insertion!r}")
    rng = np.random.default_rng(seed)
    rmax = radius * (1 + radius_spread)
    if insertion == "lattice":
        pos = _hcp_lattice(lx, ly, 4 * fill_ratio * height + 4 * rmax, LATTICE_GAP * rmax)
        pos = pos[np.argsort(pos[:, 2], kind="stable")]
        radii = radius * (1 + radius_spread * rng.uniform(-1, 1, len(pos)))
    else:
        radii = radius * (1 + radius_spread * rng.uniform(-1, 1, int(2 * fill_ratio * 0.6 * lx * ly * height
                                                                      / (4.0 / 3.0 * math.pi * radius**3)) + 16))
    # keep the lowest spheres holding fill_ratio x the solid of a bed of packing fraction 0.6
    solid = np.cumsum(4.0 / 3.0 * np.pi * radii**3)
    n_keep = int(np.searchsorted(solid, fill_ratio * 0.6 * lx * ly * height)) + 1
    if insertion == "lattice":
        if n_keep > len(pos):
            raise ValueError("pack_bed: fill_ratio too large for the insertion lattice")
        pos, radii = pos[:n_keep], radii[:n_keep]
        room = (LATTICE_GAP * rmax - radii)[:, None]
        pos += room * rng.uniform(-1, 1, pos.shape) / math.sqrt(3)
    else:
        radii = radii[:n_keep]
        pos = _poisson_gas(lx, ly, n_keep, radius, rmax, rng)
    order = _cell_order(pos, 2 * rmax)
    pos, radii = pos[order], radii[order]

    form_mat = material if cohesion_while_forming else replace(material, cohesion_energy_density=0.0)
    domain = ((-0.1 * lx, -0.1 * ly, -0.5 * height), (1.1 * lx, 1.1 * ly, 2 * pos[:, 2].max() + 0.1))

    def new_sim(p, r):
        sim = Simulation([form_mat], rolling_model=rolling_model, domain=domain,
                         background_damping=background_damping, n_chunks=n_chunks)
        sim.add_spheres(p, r)
        if mirror:
            sim.add_mirror_planes(mirror)
        box_walls(sim, (lx, ly), mirror=mirror)
        return sim

    sim = new_sim(pos, radii)
    t_settle, _ = _settle(sim, settle_speed, max_settle_time, progress=progress)
    real = slice(0, sim.n_real)
    keep = sim.positions[real, 2] + sim.radii[real] <= height
    if keep.sum() == 0 or (sim.positions[real, 2] + sim.radii[real]).max() < height:
        raise PackingError(f"pack_bed: the settled bed is lower than height={height} m; raise fill_ratio")
    pos, radii = sim.positions[real][keep], sim.radii[real][keep]
    order = _cell_order(pos, 2 * rmax)
    sim = new_sim(pos[order], radii[order])
    t_rest, vrms = _settle(sim, settle_speed, max_settle_time, progress=progress)
    t_settle += t_rest
    _check_rest(vrms, settle_speed, max_settle_time, material)
    pairs = np.zeros((0, 2), dtype=np.int64)
    if removed_fraction > 0:
        keep = rng.random(sim.n_real) >= removed_fraction
        pos, radii = sim.positions[: sim.n_real][keep], sim.radii[: sim.n_real][keep]
        sim = new_sim(pos, radii)
        sim.add_bonds(bond_model)
        bonded = np.zeros(sim.n_real, bool)
        bonded[_real_pairs(sim, sim.bonds_ij)[0].reshape(-1)] = True  # a bond to an image bonds its source too
        if not bonded.all():  # a grain with no neck would fall through the skeleton
            sim = new_sim(pos[bonded], radii[bonded])
            sim.add_bonds(bond_model)
        t_rest, vrms = _settle(sim, settle_speed, max_settle_time, progress=progress)
        t_settle += t_rest
        _check_rest(vrms, settle_speed, max_settle_time, material)
        pairs = sim.bonds_ij[sim.bonds_broken == 0].copy()
    elif bond_model is not None:
        sim.add_bonds(bond_model)
        pairs = sim.bonds_ij.copy()
    pairs, codes = _real_pairs(sim, pairs)
    n = sim.n_real
    return Bed(positions=sim.positions[:n].copy(), radii=sim.radii[:n].copy(), size=(lx, ly), height=float(height),
               material=material, bond_pairs=pairs, bond_model=bond_model, seed=seed, settle_time=t_settle,
               mirror=mirror, bond_codes=codes)


def _real_pairs(sim, pairs):
    """Bond pairs of ``sim`` as (pairs of real grains, reflection code of each second grain): a pair
    with an image becomes (grain, the image's source) and its code (:attr:`Bed.bond_codes`)."""
    pairs = np.asarray(pairs, dtype=np.int64).reshape(-1, 2).copy()
    codes = np.zeros(len(pairs), dtype=np.int64)
    img = pairs[:, 1] >= sim.n_real
    k = pairs[img, 1] - sim.n_real
    pairs[img, 1] = sim._img_src[k]
    codes[img] = sim._img_code[k]
    return pairs, codes
