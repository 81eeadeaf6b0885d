"""Loading, validation and provenance of the parameter sets."""

from __future__ import annotations

import math

import pytest
import yaml

from suspension_lib import params, units
from suspension_lib.params import SYSTEM_KEYS, ParameterError, SystemParams

REQUIRED_SETS = {"optf", "optt", "stochastic", "existing_design"}


def test_bundled_sets_present_and_valid():
    assert REQUIRED_SETS <= set(params.list_sets())
    for name in params.list_sets():
        pset = params.load(name)
        assert set(pset.provenance) == set(SYSTEM_KEYS)
        for key, prov in pset.provenance.items():
            assert prov.kind in params.PROVENANCE_KINDS
            assert prov.source, f"{name}.{key} has no source"


def test_listing_values_are_the_converted_expressions(optf):
    # Independent re-computation of a few values from the listing text, by hand.
    assert math.isclose(optf.system.mass_kg, 93.5 / 32.2 * 14.5939029, rel_tol=1e-6)
    assert math.isclose(optf.system.spring_rate_N_per_m, 141.6 * 14.5939029, rel_tol=1e-6)
    assert math.isclose(optf.system.seal_friction_N, 5.5 * 4.44822162, rel_tol=1e-6)
    assert math.isclose(optf.system.air_volume_m3, 0.01525 * 0.3048**3, rel_tol=1e-6)
    # OPTF compression coefficient B/(AS+AR)^2 + BOR, reading notes section 3.2: 59.124 kg/m.
    assert math.isclose(optf.system.quadratic_damping_compression_kg_per_m, 59.124, rel_tol=1e-4)


def test_slug_factor_is_consistent():
    assert math.isclose(units.SLUG_TO_KG, 14.5939029, rel_tol=1e-8)
    assert math.isclose(units.PSF_TO_PA, 47.880259, rel_tol=1e-7)


def test_wrong_si_value_against_listing_is_refused(tmp_path):
    doc = yaml.safe_load(params.resolve_set_path("optf").read_text())
    doc["parameters"]["mass_kg"]["value"] = 42.0  # listing says 42.3767
    with pytest.raises(ParameterError, match="mass_kg: stored SI value"):
        params.ParameterSet.from_document(doc)


def _valid() -> dict[str, float]:
    return params.load("optt").system.as_dict()


@pytest.mark.parametrize(
    ("key", "value", "message"),
    [
        ("mass_kg", 0.0, r"mass_kg: must be > 0"),
        ("mass_kg", -3.0, r"mass_kg: must be > 0"),
        ("air_volume_m3", 0.0, r"air_volume_m3: must be > 0"),
        ("spring_rate_N_per_m", -1.0, r"spring_rate_N_per_m: must be >= 0"),
        ("mass_kg", float("nan"), r"mass_kg: must be finite"),
        ("mass_kg", float("inf"), r"mass_kg: must be finite"),
        ("mass_kg", "heavy", r"mass_kg: must be a number"),
        ("mass_kg", True, r"mass_kg: must be a number"),
        ("air_volume_m3", 1e-4, r"air_volume_m3: must exceed air_area_m2 × max_travel_m"),
    ],
)
def test_validation_names_key_and_rule(key, value, message):
    values = _valid()
    values[key] = value
    with pytest.raises(ParameterError, match=message):
        SystemParams.from_mapping(values)


def test_unknown_and_missing_keys():
    values = _valid()
    with pytest.raises(ParameterError, match="^massa: unknown parameter key"):
        SystemParams.from_mapping({**values, "massa": 1.0})
    del values["air_area_m2"]
    with pytest.raises(ParameterError, match="^air_area_m2: missing parameter key"):
        SystemParams.from_mapping(values)


def test_air_off_allows_any_volume():
    values = _valid()
    values.update(air_area_m2=0.0, air_volume_m3=1e-9)
    assert SystemParams.from_mapping(values).air_area_m2 == 0.0


def test_alternatives_and_overrides(optf):
    text = params.load("optt").with_alternative("mass_kg", "text")
    assert math.isclose(text.system.mass_kg, 63.5 / 32.2 * units.SLUG_TO_KG, rel_tol=1e-6)
    assert text.provenance["mass_kg"].us_expression == "63.5/32.2"
    with pytest.raises(ParameterError, match="mass_kg: no alternative 'heavy'"):
        optf.with_alternative("mass_kg", "heavy")
    changed = optf.with_values({"seal_friction_N": 10.0})
    assert changed.system.seal_friction_N == 10.0
    assert changed.provenance["seal_friction_N"].kind == "user"
    assert optf.system.seal_friction_N != 10.0  # the original is untouched


def test_parse_assignments():
    assert params.parse_assignments(["mass_kg=28.8"]) == {"mass_kg": 28.8}
    for bad, msg in [
        ("mass_kg", "needs KEY=VALUE"),
        ("=3", "needs KEY=VALUE"),
        ("weight=3", "weight: unknown parameter key"),
        ("mass_kg=abc", "mass_kg: must be a number"),
        ("mass_kg=nan", "mass_kg: must be finite"),
    ]:
        with pytest.raises(ParameterError, match=msg):
            params.parse_assignments([bad])


def test_unknown_set_and_bad_file(tmp_path):
    with pytest.raises(ParameterError, match="nope: unknown parameter set; bundled sets: "):
        params.load("nope")
    bad = tmp_path / "bad.yaml"
    bad.write_text("parameters: [1, 2\n")
    with pytest.raises(ParameterError, match="bad.yaml: not valid YAML"):
        params.load(bad)
    with pytest.raises(ParameterError, match="parameter file not found"):
        params.load(tmp_path / "missing.yaml")


def test_user_file_round_trip(tmp_path):
    doc = yaml.safe_load(params.resolve_set_path("optt").read_text())
    doc["name"] = "mine"
    doc["parameters"]["mass_kg"] = {
        "value": 30.0,
        "unit": "kg",
        "provenance": "assumed",
        "source": "me",
    }
    path = tmp_path / "mine.yaml"
    path.write_text(yaml.safe_dump(doc, allow_unicode=True))
    mine = params.load(path)
    assert mine.name == "mine" and mine.system.mass_kg == 30.0


def test_listing_expression_evaluator():
    ev = params.evaluate_listing_expression
    assert ev(".7854*((1.496/12.)**2.-(1.260/12.)**2.)", {}) == pytest.approx(3.54748e-3, rel=1e-5)
    assert ev("6.28*SQRT(K/M)/50.", {"K": 141.6, "M": 2.9}) == pytest.approx(0.877, rel=1e-3)
    with pytest.raises(ParameterError, match="unknown name X"):
        ev("X+1", {})
    with pytest.raises(ParameterError, match="unsupported syntax"):
        ev("__import__('os')", {})
