"""Reading a rerun recording back: find a run's ``.rrd`` and summarise what it holds (entities,
frames, points per frame, blueprint, size), without a viewer."""

from __future__ import annotations

from pathlib import Path

import pyarrow.compute as pc
from rerun.chunk import RrdReader

from tiresnow.rigs.recording import TIMELINE

__all__ = ["find_rrd", "summarize_rrd"]


def summarize_rrd(path: str | Path) -> dict:
    """Read an ``.rrd`` back and summarise it.

    Returns
    -------
    dict
        ``application_id`` (str); ``entities`` (sorted list of entity paths as
        rerun spells them, e.g. ``"/particles"``, rerun-internal ``/__...``
        entities left out); ``frames`` ({entity: number of distinct
        ``sim_time`` values}, 0 for static-only entities); ``max_points``
        ({entity: largest number of ``Points3D`` positions in one row}, only
        for entities with points); ``has_blueprint`` (bool); ``size_bytes``.
    """
    path = Path(path)
    reader = RrdReader(path)
    recordings = reader.recordings()
    if not recordings:
        raise ValueError(f"{path} holds no recording")
    times: dict[str, set[int]] = {}
    max_points: dict[str, int] = {}
    for chunk in reader.stream(store=recordings[0]):
        entity = chunk.entity_path
        if entity.startswith("/__"):
            continue
        seen = times.setdefault(entity, set())
        if chunk.is_static or TIMELINE not in chunk.timeline_names:
            continue
        batch = chunk.to_record_batch()
        seen.update(batch.column(TIMELINE).cast("int64").to_pylist())
        if "Points3D:positions" in batch.schema.names:
            lengths = pc.list_value_length(batch.column("Points3D:positions"))
            m = pc.max(lengths).as_py() or 0
            max_points[entity] = max(max_points.get(entity, 0), m)
    return {
        "application_id": recordings[0].application_id,
        "entities": sorted(times),
        "frames": {e: len(s) for e, s in sorted(times.items())},
        "max_points": max_points,
        "has_blueprint": bool(reader.blueprints()),
        "size_bytes": path.stat().st_size,
    }


def find_rrd(path_or_run_dir: str | Path) -> Path:
    """The ``.rrd`` file itself, or the single ``.rrd`` in a run directory.

    Looks directly in the directory first, then in its subdirectories; raises
    ``FileNotFoundError`` if there is none and ``ValueError`` if the first level
    that has any holds several.
    """
    p = Path(path_or_run_dir)
    if p.is_file():
        return p
    if not p.is_dir():
        raise FileNotFoundError(f"{p} is neither an .rrd file nor a run directory")
    for found in (sorted(p.glob("*.rrd")), sorted(p.rglob("*.rrd"))):
        if len(found) == 1:
            return found[0]
        if len(found) > 1:
            listing = ", ".join(str(f) for f in found)
            raise ValueError(f"several .rrd files under {p}: {listing}; pass one explicitly")
    raise FileNotFoundError(f"no .rrd file under {p}")
