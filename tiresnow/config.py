"""The study configuration: load, deep-merge, validate against ``config/schema.yaml``, fill defaults.

A config is a plain nested dict (YAML), SI throughout, every key's unit in its name. Validation is
JSON schema (draft 2020-12, the schema written in YAML) plus a few cross-key checks a schema cannot
express (:func:`check_consistency`). Any problem raises :class:`ConfigError` with a one-line message
that names the key path and, for a value out of range, the allowed range::

    >>> load_config("config/config.yaml", overrides={"snow": {"particle_radius_m": -1}})
    ConfigError: snow.particle_radius_m = -1 is out of range; allowed: 0.0005 < value <= 0.05

:func:`check_fidelity` adds the rigs' resolution floors (grains per plate, bed depth, contact
length), so that a too-coarse study also stops before any job.

Library code: no Snakemake import (the workflow calls :func:`validate_config` on Snakemake's
``config`` before any job, and also runs Snakemake's own ``validate()`` on the same schema).
"""

from __future__ import annotations

import copy
import difflib
import hashlib
import json
from collections.abc import Mapping
from pathlib import Path

import jsonschema
import yaml
from jsonschema import Draft202012Validator, validators

ROOT = Path(__file__).resolve().parent.parent
SCHEMA_PATH = ROOT / "config" / "schema.yaml"
DEFAULT_CONFIG_PATH = ROOT / "config" / "config.yaml"

__all__ = [
    "ConfigError", "load_config", "validate_config", "merge", "load_schema", "defaults",
    "config_hash", "check_consistency", "check_fidelity", "SCHEMA_PATH", "DEFAULT_CONFIG_PATH",
]


class ConfigError(ValueError):
    """A configuration problem; ``str(err)`` is one line naming the key path. ``path`` is that
    key path (a dotted string, list indices in brackets)."""

    def __init__(self, message: str, path: str = ""):
        super().__init__(message)
        self.path = path


def load_schema(path=SCHEMA_PATH) -> dict:
    with open(path) as fh:
        return yaml.safe_load(fh)


def merge(base: Mapping, override: Mapping) -> dict:
    """Deep merge: a copy of ``base`` with ``override`` applied; nested mappings merge key by key,
    anything else (numbers, strings, lists) is replaced."""
    out = copy.deepcopy(dict(base))
    for key, value in override.items():
        if isinstance(value, Mapping) and isinstance(out.get(key), Mapping):
            out[key] = merge(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def _read_yaml(path) -> dict:
    path = Path(path)
    try:
        with open(path) as fh:
            data = yaml.safe_load(fh)
    except FileNotFoundError:
        raise ConfigError(f"config file {path} does not exist") from None
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f" line {mark.line + 1}" if mark is not None else ""
        raise ConfigError(f"config file {path}{where} is not valid YAML: {getattr(err, 'problem', err)}") from None
    if data is None:
        return {}
    if not isinstance(data, Mapping):
        raise ConfigError(f"config file {path} must hold a mapping of keys, got {type(data).__name__}")
    return dict(data)


def _with_defaults(validator_class):
    """A validator that fills each missing property with a copy of its schema default before
    checking it (nested objects with ``default: {}`` are created, then filled in turn)."""
    check_properties = validator_class.VALIDATORS["properties"]

    def properties(validator, props, instance, schema):
        if isinstance(instance, dict):
            for name, sub in props.items():
                if "default" in sub and name not in instance:
                    instance[name] = copy.deepcopy(sub["default"])
        yield from check_properties(validator, props, instance, schema)

    return validators.extend(validator_class, {"properties": properties})


_FillingValidator = _with_defaults(Draft202012Validator)


def _key_path(parts) -> str:
    out = ""
    for p in parts:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out or "<top level>"


def _fmt(x) -> str:
    return f"{x:g}" if isinstance(x, float) else repr(x) if isinstance(x, str) else str(x)


def _range(schema: Mapping) -> str:
    lo = hi = ""
    if "minimum" in schema:
        lo = f"{_fmt(schema['minimum'])} <= "
    elif "exclusiveMinimum" in schema:
        lo = f"{_fmt(schema['exclusiveMinimum'])} < "
    if "maximum" in schema:
        hi = f" <= {_fmt(schema['maximum'])}"
    elif "exclusiveMaximum" in schema:
        hi = f" < {_fmt(schema['exclusiveMaximum'])}"
    return f"{lo}value{hi}"


def _describe(err: jsonschema.ValidationError) -> ConfigError:
    """One line for one schema error: key path, value, what is allowed."""
    path = _key_path(err.absolute_path)
    v, kind, sch = err.instance, err.validator, err.schema
    value = json.dumps(v) if not isinstance(v, (dict, list)) else type(v).__name__
    if kind == "additionalProperties":
        allowed = sorted(sch.get("properties", {}))
        extra = sorted(set(v) - set(allowed))
        key = extra[0]
        near = difflib.get_close_matches(key, allowed, n=1)
        hint = f" (did you mean {near[0]!r}?)" if near else ""
        where = _key_path([*err.absolute_path, key])
        return ConfigError(f"{where}: unknown key{hint}; allowed keys here: {', '.join(allowed)}", where)
    if kind in ("minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum"):
        return ConfigError(f"{path} = {value} is out of range; allowed: {_range(sch)}", path)
    if kind == "type":
        want = sch["type"]
        rng = f" with {_range(sch)}" if any(k in sch for k in ("minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum")) else ""
        hint = ""
        if isinstance(v, str) and want in ("number", "integer"):
            try:
                float(v)
                hint = " (a number given as text: in YAML write 1.0e+7, not 1.0e7; nested --config values arrive as text, use a --configfile)"
            except ValueError:
                pass
        return ConfigError(f"{path} = {value} has the wrong type; expected {want}{rng}{hint}", path)
    if kind == "enum":
        return ConfigError(f"{path} = {value} is not allowed; allowed: {', '.join(map(str, sch['enum']))}", path)
    if kind == "oneOf":
        opts = []
        for alt in sch["oneOf"]:
            opts.append(repr(alt["const"]) if "const" in alt else f"a {alt.get('type')} with {_range(alt)}")
        return ConfigError(f"{path} = {value} is not allowed; allowed: {' or '.join(opts)}", path)
    if kind == "required":
        return ConfigError(f"{path}: {err.message}", path)
    if kind in ("minItems", "maxItems"):
        n = sch.get(kind)
        return ConfigError(f"{path} has {len(v)} item(s); {'at least' if kind == 'minItems' else 'at most'} {n} needed", path)
    if kind == "uniqueItems":
        return ConfigError(f"{path} has repeated values; each value must appear once", path)
    if kind == "pattern":
        return ConfigError(f"{path} = {value} must match the pattern {sch['pattern']}", path)
    return ConfigError(f"{path}: {err.message}", path)


def _error_order(err):
    return (len(list(err.absolute_path)), list(map(str, err.absolute_path)))


def check_consistency(cfg: Mapping, schema: Mapping | None = None) -> None:
    """Cross-key checks a schema cannot state; raises :class:`ConfigError` naming the key. The
    ``calibration`` section's (:func:`tiresnow.calibration.check_calibration`) run each moving
    parameter's bounds through the schema and the study's checks."""
    _check_study(cfg)
    if "calibration" in cfg:
        from tiresnow.calibration.parameters import check_calibration

        check_calibration(cfg, _check_study, schema)


def _check_study(cfg: Mapping) -> None:
    from tiresnow.terramechanics import parse_tire_size

    pt = cfg["plate_test"]
    span = min(pt["bed_length_m"], pt["bed_width_m"])
    if 2.0 * max(pt["radii_m"]) >= span:
        raise ConfigError(
            f"plate_test.radii_m: the largest plate (diameter {2 * max(pt['radii_m']):g} m) must be narrower than "
            f"the plate bed (min(bed_length_m, bed_width_m) = {span:g} m)", "plate_test.radii_m")
    sn = cfg["snow"]
    if sn["sinter_strength_Pa"] > 0 and not sn["sinter_strength_Pa"] < sn["yield_pressure_Pa"]:
        raise ConfigError(
            f"snow.sinter_strength_Pa = {sn['sinter_strength_Pa']:g} must be 0 or below snow.yield_pressure_Pa = "
            f"{sn['yield_pressure_Pa']:g} (a neck stronger than the grain would crush its own contact)",
            "snow.sinter_strength_Pa")
    if sn["removed_fraction"] > 0 and not sn["bonds"]["enabled"]:
        raise ConfigError("snow.removed_fraction > 0 needs snow.bonds.enabled: true (an unbonded skeleton "
                          "falls together)", "snow.removed_fraction")
    if cfg["models"]["bekker_bed"] == "tiredepth" and not pt["tire_depth_series"]:
        raise ConfigError("models.bekker_bed = tiredepth needs plate_test.tire_depth_series: true (or set "
                          "models.bekker_bed: standard)", "models.bekker_bed")
    tt = cfg["tire_test"]
    try:
        tire = parse_tire_size(tt["size_code"])
    except ValueError as err:
        raise ConfigError(f"tire_test.size_code: {err}", "tire_test.size_code") from None
    if tire.width >= tt["bed_width_m"]:
        raise ConfigError(
            f"tire_test.bed_width_m = {tt['bed_width_m']:g} must exceed the tire width {tire.width:g} m "
            f"of {tt['size_code']!r}", "tire_test.bed_width_m")


def validate_config(cfg: Mapping, schema: Mapping | None = None) -> dict:
    """Validate ``cfg``, returning a copy with every missing key filled from the schema defaults.
    Raises :class:`ConfigError` (one line, the first problem by key path, and how many more)."""
    schema = load_schema() if schema is None else schema
    if not isinstance(cfg, Mapping):
        raise ConfigError(f"<top level>: a config must be a mapping, got {type(cfg).__name__}")
    out = copy.deepcopy(dict(cfg))
    errors = sorted(_FillingValidator(schema).iter_errors(out), key=_error_order)
    if errors:
        first = _describe(errors[0])
        more = f" (and {len(errors) - 1} more problem{'s' if len(errors) > 2 else ''})" if len(errors) > 1 else ""
        raise ConfigError(f"{first}{more}", first.path)
    check_consistency(out, schema)
    return out


def load_config(*paths, overrides: Mapping | None = None, schema_path=SCHEMA_PATH) -> dict:
    """Read YAML config files (default: ``config/config.yaml``), deep-merge them in order, apply
    ``overrides`` (a nested dict) last, validate and fill defaults. Returns a plain nested dict."""
    paths = paths or (DEFAULT_CONFIG_PATH,)
    cfg: dict = {}
    for p in paths:
        cfg = merge(cfg, _read_yaml(p))
    if overrides:
        cfg = merge(cfg, overrides)
    return validate_config(cfg, load_schema(schema_path))


def defaults(schema: Mapping | None = None) -> dict:
    """The configuration made only of schema defaults."""
    return validate_config({}, schema)


def check_fidelity(cfg: Mapping) -> None:
    """The rigs' fidelity floors and contact-model validity (:func:`tiresnow.rigs.check_fidelity`)
    as a :class:`ConfigError` on ``snow.particle_radius_m`` (or on the cohesion key at fault).
    Imports the rigs (and the DEM engine) lazily."""
    from tiresnow.rigs import check_fidelity as rig_check

    try:
        rig_check(cfg)
    except ValueError as err:
        head = str(err).split(":", 1)[0]
        raise ConfigError(str(err), head if head.endswith("_J_m3") else "snow.particle_radius_m") from None
    if "calibration" in cfg:  # the calibration plates and bed (tiresnow/calibration/evaluate.py)
        from tiresnow.calibration.evaluate import calibration_rig_config

        try:
            rig_check(calibration_rig_config(cfg), ("plate",))
        except ValueError as err:
            msg = str(err).replace("plate_test.radii_m", "calibration plate radii").replace(
                "plate_test.bed_depth_m", "calibration.target.depth_m")
            raise ConfigError(f"calibration: {msg}", "calibration.target") from None
    if cfg.get("shear_test", {}).get("enabled"):  # the shear box's own floors (tiresnow/rigs/shear.py)
        from tiresnow.rigs.shear import check_shear_fidelity

        try:
            check_shear_fidelity(cfg)
        except ValueError as err:
            raise ConfigError(str(err), str(err).split(" ", 1)[0]) from None


def config_hash(cfg: Mapping) -> str:
    """SHA-256 (hex) of the config's canonical JSON (sorted keys): identifies a study's settings."""
    text = json.dumps(cfg, sort_keys=True, separators=(",", ":"), default=float)
    return hashlib.sha256(text.encode()).hexdigest()
