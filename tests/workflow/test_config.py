"""The study config: defaults and schema in step, every key documented, bad configs stop with one
line naming the key path and the allowed range."""

from __future__ import annotations

import copy

import pytest
import yaml

from tiresnow.config import (
    DEFAULT_CONFIG_PATH, ROOT, SCHEMA_PATH, ConfigError, config_hash, defaults, load_config, load_schema, merge,
    validate_config,
)

RAW = yaml.safe_load(DEFAULT_CONFIG_PATH.read_text())
SCHEMA = load_schema()


def _walk(schema, path=""):
    """(path, subschema) of every property, following the local $refs."""
    for name, sub in schema.get("properties", {}).items():
        p = f"{path}.{name}" if path else name
        if "$ref" in sub:
            target = SCHEMA
            for part in sub["$ref"].lstrip("#/").split("/"):
                target = target[part]
            sub = {**target, **{k: v for k, v in sub.items() if k != "$ref"}}
        yield p, sub
        if sub.get("type") == "object":
            yield from _walk(sub, p)


def _leaves(d, path=""):
    for k, v in d.items():
        p = f"{path}.{k}" if path else k
        if isinstance(v, dict):
            yield from _leaves(v, p)
        else:
            yield p, v


def test_defaults_equal_config_yaml():
    assert defaults() == RAW
    assert load_config() == RAW


def test_every_key_is_in_the_schema_and_documented():
    documented = dict(_walk(SCHEMA))
    for path, _ in _leaves(RAW):
        assert path in documented, f"{path} in config.yaml but not in the schema"
    for path, sub in documented.items():
        assert sub.get("description"), f"{path} has no description"
        assert "default" in sub or path.count(".") == 2, f"{path} has no default"
        if sub.get("type") == "object":
            assert sub.get("additionalProperties") is False, f"{path} allows unknown keys"
        if sub.get("type") in ("number", "integer"):
            assert {"minimum", "exclusiveMinimum"} & set(sub) and {"maximum", "exclusiveMaximum"} & set(sub), \
                f"{path} has no range"
    assert SCHEMA.get("additionalProperties") is False


def test_unit_suffixes_on_dimensional_keys():
    # a key that ends in a unit suffix is documented with that unit
    units = {"_m": "[m]", "_N": "[N]", "_Pa": "[Pa]", "_s": "[s]", "_kg": "[kg]", "_kg_m3": "[kg/m^3]",
             "_J_m3": "[J/m^3]", "_m_s": "[m/s]", "_N_s_m": "[N s/m]", "_mb": "[MB]", "_min": "[min]"}
    for path, sub in _walk(SCHEMA):
        name = path.rsplit(".", 1)[-1]
        suffix = max((s for s in units if name.endswith(s)), key=len, default=None)
        if suffix and sub.get("type") in ("number", "integer", "array"):
            assert units[suffix] in sub["description"], f"{path}: description lacks the unit {units[suffix]}"


@pytest.mark.parametrize("name", ["paper.yaml", "test/smoke.yaml"])
def test_study_configs_validate(name):
    cfg = load_config(DEFAULT_CONFIG_PATH, ROOT / "config" / name)
    assert cfg["run"] != RAW["run"]


def test_smoke_config_passes_the_rig_fidelity_floors():
    from tiresnow.config import check_fidelity

    check_fidelity(load_config(DEFAULT_CONFIG_PATH, ROOT / "config" / "test" / "smoke.yaml"))
    with pytest.raises(ConfigError, match="snow.particle_radius_m.*fidelity floor"):
        check_fidelity(load_config(overrides={"snow": {"particle_radius_m": 0.03}}))


@pytest.mark.parametrize("override, key", [
    ({"snow": {"cohesion_energy_density_J_m3": 1e6}}, "snow.cohesion_energy_density_J_m3"),
    ({"contact": {"snow_steel": {"cohesion_energy_density_J_m3": 1e6}}},
     "contact.snow_steel.cohesion_energy_density_J_m3")])
def test_a_cohesion_beyond_the_contact_model_is_refused_naming_its_key(override, key):
    from tiresnow.config import check_fidelity

    with pytest.raises(ConfigError, match=rf"^{key}: .*keep it <= .* J/m\^3") as info:
        check_fidelity(load_config(overrides=override))
    assert info.value.path == key


BAD = [
    ({"snow": {"particle_radius_m": -0.001}}, "snow.particle_radius_m", "0.0005 < value <= 0.05"),
    ({"snow": {"poisson_ratio": 0.5}}, "snow.poisson_ratio", "0 <= value < 0.5"),
    ({"snow": {"particle_radiu_m": 0.01}}, "snow.particle_radiu_m", "did you mean 'particle_radius_m'"),
    ({"snow": {"bonds": {"damping": 2}}}, "snow.bonds.damping", "0 <= value <= 1"),
    ({"snow": {"young_modulus_Pa": "1.0e7"}}, "snow.young_modulus_Pa", "1.0e+7"),
    ({"tire_test": {"slips": [0.05, 1.5]}}, "tire_test.slips[1]", "0 <= value <= 1"),
    ({"tire_test": {"slips": [0.05]}}, "tire_test.slips", "at least 2"),
    ({"tire_test": {"loads_N": [3000, 3000]}}, "tire_test.loads_N", "repeated"),
    ({"tire_test": {"repeats": 0}}, "tire_test.repeats", "1 <= value <= 1000"),
    ({"tire_test": {"repeats": 2.5}}, "tire_test.repeats", "integer"),
    ({"tire_test": {"size_code": "205-55-16"}}, "tire_test.size_code", "205/55R16"),
    ({"tire_test": {"bed_width_m": 0.15}}, "tire_test.bed_width_m", "tire width"),
    ({"plate_test": {"radii_m": [0.1, 0.6]}}, "plate_test.radii_m", "narrower than the plate bed"),
    ({"models": {"epsilon": 0.5}}, "models.epsilon", "'paper' or 'consistent' or a number with 1 <= value <= 10"),
    ({"models": {"rebound_ratio_source": "measured"}}, "models.rebound_ratio_source", "'dem'"),
    ({"recording": {"color_by": "red"}}, "recording.color_by", "displacement_z, speed"),
    ({"contact": {"snow_rubber": {"friction": -1}}}, "contact.snow_rubber.friction", "0 <= value <= 2"),
    ({"snow": {"yield_pressure_Pa": 1e5, "sinter_strength_Pa": 2e5}}, "snow.sinter_strength_Pa",
     "below snow.yield_pressure_Pa = 100000"),
    ({"snow": {"sinter_strength_Pa": 1e4}}, "snow.sinter_strength_Pa", "below snow.yield_pressure_Pa = 0"),
    ({"snow": {"removed_fraction": 0.3, "bonds": {"enabled": False}}}, "snow.removed_fraction",
     "needs snow.bonds.enabled"),
    ({"snow": {"removed_fraction": 0.7}}, "snow.removed_fraction", "0 <= value < 0.6"),
    ({"run": "my run"}, "run", "pattern"),
    ({"extra": 1}, "extra", "unknown key"),
]


@pytest.mark.parametrize("override, path, allowed", BAD, ids=[b[1] for b in BAD])
def test_bad_config_one_line_with_key_path(override, path, allowed):
    with pytest.raises(ConfigError) as info:
        load_config(overrides=override)
    msg = str(info.value)
    assert "\n" not in msg
    assert msg.startswith(path), msg
    assert allowed in msg, msg
    assert info.value.path == path


def test_several_problems_are_counted():
    with pytest.raises(ConfigError, match=r"\(and 1 more problem\)"):
        load_config(overrides={"snow": {"friction": -1, "restitution": 2}})


def test_bad_yaml_file(tmp_path):
    f = tmp_path / "bad.yaml"
    f.write_text("snow: [unclosed\n")
    with pytest.raises(ConfigError, match="not valid YAML"):
        load_config(DEFAULT_CONFIG_PATH, f)
    with pytest.raises(ConfigError, match="does not exist"):
        load_config(tmp_path / "missing.yaml")


def test_partial_config_gets_defaults(tmp_path):
    f = tmp_path / "mini.yaml"
    f.write_text("run: mini\ntire_test:\n  repeats: 2\n")
    cfg = load_config(f)
    assert cfg["run"] == "mini" and cfg["tire_test"]["repeats"] == 2
    assert cfg["tire_test"]["slips"] == RAW["tire_test"]["slips"]
    assert cfg["snow"]["bonds"] == RAW["snow"]["bonds"]


def test_merge_is_deep_and_does_not_mutate():
    base = {"a": {"b": 1, "c": [1, 2]}, "d": 1}
    out = merge(base, {"a": {"c": [3]}, "e": 2})
    assert out == {"a": {"b": 1, "c": [3]}, "d": 1, "e": 2}
    assert base == {"a": {"b": 1, "c": [1, 2]}, "d": 1}


def test_validate_does_not_mutate_its_input():
    cfg = {"run": "x"}
    validate_config(cfg)
    assert cfg == {"run": "x"}


def test_config_hash_is_canonical():
    a = copy.deepcopy(RAW)
    b = dict(reversed(list(copy.deepcopy(RAW).items())))
    assert config_hash(a) == config_hash(b)
    b["snow"]["friction"] = 0.51
    assert config_hash(a) != config_hash(b)


def test_snakemake_validate_agrees():
    from snakemake.exceptions import WorkflowError
    from snakemake.utils import validate

    cfg = {"run": "x"}
    validate(cfg, str(SCHEMA_PATH))
    assert cfg["snow"]["particle_radius_m"] == RAW["snow"]["particle_radius_m"]
    with pytest.raises(WorkflowError):
        validate({"snow": {"particle_radius_m": -1}}, str(SCHEMA_PATH))
