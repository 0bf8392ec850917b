"""The run summaries' records (tiresnow/summaries.py): what they refuse, their units, and the docs
generated from them. That each rig writes exactly its record is checked by the rig tests, whose
runs go through :func:`tiresnow.summaries.record` before any file is written."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from tiresnow.artifacts import SUMMARY_KEYS
from tiresnow.summaries import BEGIN, END, PLATE_RUN, RECORDS, markdown, record

ROOT = Path(__file__).resolve().parent.parent
SUFFIX_UNITS = {"_m": "m", "_N": "N", "_Pa": "Pa", "_s": "s", "_kg_m3": "kg/m^3", "_m_s": "m/s", "_Nm": "Nm",
                "_Pa_m": "Pa/m"}


def _plate(**change):
    values = {f.name: {"number": 1.0, "number?": math.nan, "int": 1, "bool": True, "str": "frozen",
                       "list": [0.0, 1.0], "object": {}}[f.type] for f in PLATE_RUN.fields}
    return {**values, **change}


def test_a_record_is_returned_in_its_order_and_nan_passes_where_allowed():
    values = dict(reversed(list(_plate().items())))
    out = record("plate_run", values)
    assert list(out) == list(PLATE_RUN.names)
    assert math.isnan(out["unloading_modulus_Pa_m"])


@pytest.mark.parametrize("change, match", [
    ({"sinkage_mm": 1.0}, r"'sinkage_mm' is not a field"),
    ({"equilibrium": 1}, r"equilibrium = 1 is not of type bool"),
    ({"n_particles": 10.0}, r"n_particles = 10.0 is not of type int"),
    ({"load_N": "1000"}, r"load_N = '1000' is not of type number"),
])
def test_an_unknown_key_or_a_wrong_type_is_refused_naming_it(change, match):
    with pytest.raises(ValueError, match=match):
        record("plate_run", _plate(**change))


def test_a_missing_key_is_refused_naming_it():
    values = _plate()
    del values["column_mass_retained"]
    with pytest.raises(ValueError, match="lacks 'column_mass_retained'"):
        record("plate_run", values)


@pytest.mark.parametrize("kind", sorted(RECORDS))
def test_each_field_has_its_suffix_unit_and_a_doc(kind):
    for f in RECORDS[kind].fields:
        suffix = max((s for s in SUFFIX_UNITS if f.name.endswith(s)), key=len, default=None)
        if suffix and f.type.startswith("number"):
            assert f.unit == SUFFIX_UNITS[suffix], f"{kind}.{f.name}: unit {f.unit!r}, its name says {suffix}"
        assert f.doc and "|" not in f.doc, f"{kind}.{f.name}: a doc of one line, no table bar"


def test_the_reader_checks_the_required_fields():
    assert SUMMARY_KEYS["plate_run"]["sinkage_m"] == "number"
    assert SUMMARY_KEYS["tire_run"]["sinkage_m"] == "number?"  # a run that is not steady may lack it
    assert set(SUMMARY_KEYS) == set(RECORDS)


def test_docs_outputs_holds_the_generated_tables():
    text = (ROOT / "docs" / "outputs.md").read_text()
    block = BEGIN + text.split(BEGIN, 1)[1].split(END, 1)[0] + END
    assert block == markdown(), "docs/outputs.md is stale: run python -m tiresnow.summaries docs/outputs.md"
