"""Checkpoints: the whole engine state of a :class:`~tiresnow.dem.Simulation` in one ``.npz`` file,
so that a run can be continued elsewhere exactly (to the bit, for the same ``n_chunks``).

A checkpoint holds every array the compiled step reads or carries from one step to the next:
particle state and loads, Verlet lists with their contact histories and build positions, bonds
(with their shear and moment state), body poses and velocities, the wall/body loads, and the
counters (step, rebuilds, bonds broken or sintered; the time is step × dt), plus the step at which
each updater and observer is next due. It does not hold what the caller rebuilds from its own
inputs: materials, planes, body specifications (shape, tables), observers themselves. :func:`restore` therefore loads into a
simulation set up the same way, and refuses, in one line, a file of another format version, of
another set-up (particle, plane, body, observer counts, time step) or whose ``meta`` (the
caller's own identification, e.g. a config hash) differs.

Format: ``numpy.savez`` with ``format_version`` (int) and ``meta_json`` (str) beside the arrays.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

FORMAT_VERSION = 5  # 2: the sleeping grains' state (asleep, quiet); 3: quiet int32, the pair-step counters;
#                    4: no stored time (it is step_count * dt); 5: the mirror images (tiresnow.dem.mirror)

_PARTICLE = ("positions", "velocities", "angular_velocities", "forces", "torques", "external_forces", "radii",
             "masses", "materials_index", "fixed", "_pos_build", "asleep", "quiet")
_BONDS = ("bonds_ij", "bonds_par", "bonds_state", "bonds_broken")
_LISTS = ("start", "nbr", "hist", "rhist", "wstart", "wid", "whist", "wrhist")  # Lists' first 8 (the rest: map_bonds)
_IMAGES = ("_img_src", "_img_code", "_img_sign", "_img_wsign")  # the particle arrays hold the images themselves
_BODY = ("pos", "rot", "axis", "vel", "omega", "pos_build", "axis_build")
_SCALARS = ("step_count", "n_rebuilds", "bonds_broken_total", "bonds_sintered_total", "asleep_sphere_steps",
            "pair_steps", "asleep_pair_steps")


class CheckpointError(ValueError):
    """A checkpoint that does not belong to the simulation it is loaded into."""


def save(path, sim, meta=None, extra=None):
    """Write ``sim``'s state to ``path`` (.npz). ``meta``: a JSON-able dict that :func:`restore`
    must be given again; ``extra``: more named arrays to store (read back by :func:`restore`)."""
    sim._ensure_lists()
    if not sim._forces_valid:
        sim._compute_forces_now()
    data = {f"p_{k}": getattr(sim, k) for k in _PARTICLE}
    data.update({f"bd_{k}": getattr(sim, k) for k in _BONDS})
    data.update({f"i_{k}": getattr(sim, k) for k in _IMAGES})
    data.update({f"l_{k}": a for k, a in zip(_LISTS, sim._lists)})
    data.update({f"b_{k}": sim._b[k] for k in _BODY})
    data.update({f"s_{k}": np.asarray(getattr(sim, k)) for k in _SCALARS})
    data["wall_loads"] = sim.wall_loads
    data["dt"] = np.asarray(sim.dt)
    data["domain"] = np.stack(sim.domain) if sim.domain is not None else np.full((2, 3), np.nan)
    data["observers"] = np.asarray([[o[1], o[2]] for o in sim._schedule()], dtype=np.int64).reshape(-1, 2)
    data["counts"] = np.asarray([sim.n_real, len(sim._p_mat), len(sim.bodies)], dtype=np.int64)
    for k, v in (extra or {}).items():
        data[f"x_{k}"] = np.asarray(v)
    path = Path(path)
    with open(path, "wb") as fh:
        np.savez(fh, format_version=np.asarray(FORMAT_VERSION), meta_json=np.asarray(json.dumps(meta or {},
                 sort_keys=True)), **data)


def check(path, meta=None):
    """Raise :class:`CheckpointError` (one line) unless ``path`` is a checkpoint of this format
    version written with this ``meta``; a cheap test before anything is built or written."""
    path = Path(path)
    with _open(path) as z:
        _check_header(path, z, meta)


def _open(path):
    """The opened .npz of a checkpoint, or :class:`CheckpointError` (one line) if it cannot be read."""
    try:
        return np.load(path, allow_pickle=False)
    except (OSError, ValueError) as err:
        raise CheckpointError(f"checkpoint {path}: not a readable .npz ({err})") from None


def _check_header(path, z, meta):
    version = int(z["format_version"]) if "format_version" in z else None
    if version != FORMAT_VERSION:
        raise CheckpointError(f"checkpoint {path}: format version {version}, this tiresnow reads "
                              f"{FORMAT_VERSION}; rerun the step that wrote it")
    want = json.dumps(meta or {}, sort_keys=True)
    have = str(z["meta_json"])
    if have != want:
        raise CheckpointError(f"checkpoint {path}: written for {have}, this run is {want}; "
                              "rerun the step that wrote it")


def restore(path, sim, meta=None):
    """Load the state in ``path`` into ``sim`` (set up as when it was saved); returns the ``extra``
    arrays as a dict. Raises :class:`CheckpointError` (one line) on any mismatch, before changing ``sim``."""
    path = Path(path)
    with _open(path) as z:
        _check_header(path, z, meta)
        counts = [sim.n_real, len(sim._p_mat), len(sim.bodies)]  # the images come with the state
        if z["counts"].tolist() != counts:
            raise CheckpointError(f"checkpoint {path}: (particles, planes, bodies) = {z['counts'].tolist()}, "
                                  f"the simulation has {counts}")
        if bool(len(z["i__img_src"])) != bool(sim.mirror_codes):
            raise CheckpointError(f"checkpoint {path}: written {'with' if len(z['i__img_src']) else 'without'} "
                                  f"mirror planes, the simulation has {'them' if sim.mirror_codes else 'none'}")
        every = [o[1] for o in sim._schedule()]
        if z["observers"][:, 0].tolist() != every:
            raise CheckpointError(f"checkpoint {path}: observer intervals {z['observers'][:, 0].tolist()} steps, "
                                  f"the simulation has {every}")
        if float(z["dt"]) != sim.dt:
            raise CheckpointError(f"checkpoint {path}: dt = {float(z['dt']):.6e} s, the simulation's is {sim.dt:.6e} s")
        for k in _PARTICLE + _BONDS:
            setattr(sim, k, z[f"p_{k}" if k in _PARTICLE else f"bd_{k}"].copy())
        for k in _IMAGES:
            setattr(sim, k, z[f"i_{k}"].copy())
        n_real = sim.n_real
        sim._img_index = {(int(i), int(c)): n_real + k for k, (i, c) in enumerate(zip(sim._img_src, sim._img_code))}
        sim._set_lists(*(z[f"l_{k}"].copy() for k in _LISTS))
        for k in _BODY:
            sim._b[k] = z[f"b_{k}"].copy()
        for k in _SCALARS:
            v = z[f"s_{k}"]
            setattr(sim, k, int(v))
        sim._buffers()
        sim.wall_loads[:] = z["wall_loads"]
        dom = z["domain"]
        sim.domain = None if np.isnan(dom).all() else (dom[0].copy(), dom[1].copy())
        for o, (_, nxt) in zip(sim._schedule(), z["observers"]):
            o[2] = int(nxt)
        sim._needs_rebuild = False
        sim._forces_valid = True
        return {k[2:]: z[k].copy() for k in z.files if k.startswith("x_")}
