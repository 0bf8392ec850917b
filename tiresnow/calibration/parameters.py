"""Which snow micro-parameters a calibration moves, their bounds, and the configs they make.

``calibration.parameters`` is a short list of ``{key, low, high, scale}``: ``key`` a dotted config
path to a number under ``snow.`` (e.g. ``snow.bonds.young_modulus_Pa``), searched in
``[low, high]`` on a ``log`` or ``linear`` scale; every other key stays as configured. ``tied``
(optional) lists more keys that move with it, set to the same value (e.g. a bond's shear strength
with its tensile strength): one search dimension, several config keys (:func:`expand`).

:func:`check_calibration` refuses, in one line naming the key, a path that is not a number in the
config, bounds out of order, a bound the key's own schema range (or a cross-key rule) refuses, and
targets the search cannot fit (fewer points than parameters plus one, one plate size only, a plate
wider than the calibration bed).
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass

__all__ = ["Parameter", "parameters_from_config", "get_key", "with_values", "expand", "check_calibration",
           "REBOND_KEYS", "rebond_only"]

# keys that change only the bonds glued onto a settled bed (or the necks sintered during a run):
# the settled grains (tiresnow/dem/packing.py steps 1-3) do not depend on them, so one packed bed
# can be re-bonded for every evaluation (snow.removed_fraction = 0 only: with it the skeleton
# settles again on its bonds)
REBOND_KEYS = frozenset({
    "snow.bonds.young_modulus_Pa", "snow.bonds.stiffness_ratio", "snow.bonds.radius_ratio",
    "snow.bonds.tensile_strength_Pa", "snow.bonds.shear_strength_Pa", "snow.bonds.compressive_strength_Pa",
    "snow.bonds.damping", "snow.pressure_sintering.pressure_Pa", "snow.pressure_sintering.young_modulus_Pa",
    "snow.pressure_sintering.radius_ratio", "snow.pressure_sintering.interval_s",
})


@dataclass(frozen=True)
class Parameter:
    key: str
    low: float
    high: float
    scale: str = "log"
    tied: tuple = ()  # keys set to the same value as ``key``

    def __post_init__(self):
        object.__setattr__(self, "tied", tuple(self.tied))

    @property
    def keys(self) -> tuple:
        """Every config key this parameter sets: ``key``, then the tied ones."""
        return (self.key, *self.tied)

    @property
    def log(self) -> bool:
        return self.scale == "log"

    def to_unit(self, value) -> float:
        """``value`` mapped onto [0, 1] (log or linear in the bounds)."""
        if self.log:
            return (math.log(value) - math.log(self.low)) / (math.log(self.high) - math.log(self.low))
        return (value - self.low) / (self.high - self.low)

    def from_unit(self, u) -> float:
        if self.log:
            return math.exp(math.log(self.low) + u * (math.log(self.high) - math.log(self.low)))
        return self.low + u * (self.high - self.low)

    def transform(self, value) -> float:
        """The coordinate the local fit is linear in: ln(value) on a log scale, else value."""
        return math.log(value) if self.log else float(value)

    def to_dict(self) -> dict:
        out = {"key": self.key, "low": self.low, "high": self.high, "scale": self.scale}
        return out | ({"tied": list(self.tied)} if self.tied else {})


def parameters_from_config(cal) -> list[Parameter]:
    return [Parameter(p["key"], float(p["low"]), float(p["high"]), p.get("scale", "log"), tuple(p.get("tied", ())))
            for p in cal["parameters"]]


def expand(params, values: dict) -> dict:
    """``values`` (one per parameter, by its ``key``) with every tied key set to its parameter's
    value; ``params``: :class:`Parameter` objects or their dicts."""
    out = dict(values)
    for p in params:
        p = p if isinstance(p, Parameter) else Parameter(**p)
        if p.key in values:
            out.update({k: values[p.key] for k in p.tied})
    return out


def get_key(cfg, key):
    node = cfg
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            raise KeyError(key)
        node = node[part]
    return node


def with_values(cfg, values: dict) -> dict:
    """A copy of ``cfg`` with each dotted key of ``values`` set."""
    out = copy.deepcopy(cfg)
    for key, value in values.items():
        node = out
        parts = key.split(".")
        for part in parts[:-1]:
            node = node[part]
        node[parts[-1]] = float(value)
    return out


def _key_schema(schema, key):
    """The schema of a dotted key (following local $refs), or None."""
    node = schema
    for part in key.split("."):
        node = node.get("properties", {}).get(part)
        if node is None:
            return None
        if "$ref" in node:
            target = schema
            for ref in node["$ref"].lstrip("#/").split("/"):
                target = target[ref]
            node = {**target, **{k: v for k, v in node.items() if k != "$ref"}}
    return node


def rebond_only(params) -> bool:
    """Whether every parameter only re-bonds a settled bed (see ``REBOND_KEYS``)."""
    return all(k in REBOND_KEYS for p in params for k in p.keys)


def check_calibration(cfg, check_study, schema=None) -> None:
    """The cross-key checks of ``cfg['calibration']``; ``check_study(cfg)`` is the rest of the
    config's cross-key checks (run on the config at each bound), ``schema`` the config schema
    (read when not given). Raises ``ConfigError``."""
    from jsonschema import Draft202012Validator

    from tiresnow.config import ConfigError, error_order, load_schema, range_text

    cal = cfg["calibration"]
    params = parameters_from_config(cal)
    if not params:
        raise ConfigError("calibration.parameters: at least one parameter must move", "calibration.parameters")
    seen = set()
    schema = load_schema() if schema is None else schema
    for i, p in enumerate(params):
        for j, key in enumerate(p.keys):
            where = f"calibration.parameters[{i}]"
            field = f"{where}.tied[{j - 1}]" if j else f"{where}.key"
            if key in seen:
                raise ConfigError(f"{field} = {key!r} is listed twice", field)
            seen.add(key)
            if not key.startswith("snow."):
                raise ConfigError(f"{field} = {key!r}: only snow micro-parameters (keys under snow.) move", field)
            try:
                value = get_key(cfg, key)
            except KeyError:
                raise ConfigError(f"{field} = {key!r} is not a key of the config", field) from None
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ConfigError(f"{field} = {key!r} is not a number (got {value!r})", field)
            if key == "snow.particle_radius_m":
                raise ConfigError(f"{field}: snow.particle_radius_m is the resolution, not a property of the snow",
                                  field)
        where = f"calibration.parameters[{i}]"
        if not p.low < p.high:
            raise ConfigError(f"{where}: low = {p.low:g} must be below high = {p.high:g}", f"{where}.low")
        if p.log and p.low <= 0:
            raise ConfigError(f"{where}.low = {p.low:g}: a log scale needs low > 0 (or scale: linear)", f"{where}.low")
        for side, bound in (("low", p.low), ("high", p.high)):
            trial = with_values({k: v for k, v in cfg.items() if k != "calibration"}, {k: bound for k in p.keys})
            try:
                for key in p.keys:
                    sub = _key_schema(schema, key)
                    errors = sorted(Draft202012Validator(sub).iter_errors(float(bound)), key=error_order) if sub else []
                    if errors:
                        raise ConfigError(f"{key} = {bound:g} is out of range; allowed: {range_text(sub)}", key)
                check_study(trial)
            except ConfigError as err:
                what = " / ".join(p.keys)
                raise ConfigError(f"{where}.{side} = {bound:g} is not a valid {what}: {err}", f"{where}.{side}") from None
    from .targets import target_from_config

    if cal["target"]["source"] == "points":
        for i, pt in enumerate(cal["target"]["points"]):
            if ("load_N" in pt) == ("pressure_Pa" in pt):
                raise ConfigError(f"calibration.target.points[{i}]: give exactly one of load_N or pressure_Pa",
                                  f"calibration.target.points[{i}]")
    target = target_from_config(cal)
    if len(target.radii) < 2:
        raise ConfigError("calibration.target: at least two plate sizes are needed (one size cannot tell k_c "
                          "from k_phi)", "calibration.target")
    if len(target.loads) < 2:
        raise ConfigError("calibration.target: at least two loads are needed", "calibration.target")
    extra = 1 if cal["density_weight"] > 0 else 0
    if len(target) + extra <= len(params):
        raise ConfigError(f"calibration.target: {len(target)} points cannot fix {len(params)} parameters "
                          f"(at least {len(params) + 1 - extra} needed)", "calibration.target")
    span = min(cal["bed_length_m"], cal["bed_width_m"])
    if 2.0 * max(target.radii) >= span:
        raise ConfigError(f"calibration.bed_length_m / bed_width_m = {span:g} m must exceed the largest plate "
                          f"diameter {2 * max(target.radii):g} m", "calibration.bed_length_m")
    s = cal["search"]
    if s["batch"] > s["evaluations"]:
        raise ConfigError(f"calibration.search.batch = {s['batch']} must not exceed calibration.search.evaluations = "
                          f"{s['evaluations']}", "calibration.search.batch")
    if s["initial"] > s["evaluations"]:
        raise ConfigError(f"calibration.search.initial = {s['initial']} must not exceed calibration.search.evaluations"
                          f" = {s['evaluations']}", "calibration.search.initial")
