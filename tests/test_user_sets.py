"""Your own parameter set: ``params new`` / ``params check`` and the derived-value rule."""

from __future__ import annotations

import math

import pytest
import yaml

from suspension_lib import params, units
from suspension_lib.cli.main import main
from suspension_lib.params.user import check_set, new_user_set, write_set


def test_changed_mass_recomputes_the_friction_band_by_the_listing_rule():
    base = params.load("optt")
    new = new_user_set(base, "heavy", {"mass_kg": 35.0})
    s = new.parameter_set.system
    assert s.mass_kg == 35.0
    assert new.parameter_set.provenance["mass_kg"].kind == "user"
    # DELTAV = 0.01·6.28·SQRT(K/M)/50 in ft/s, with M in slug: independent evaluation.
    k_lbf_ft = 12.0 * 11.8
    m_slug = 35.0 / units.SLUG_TO_KG
    band = 0.01 * 6.28 * math.sqrt(k_lbf_ft / m_slug) / 50.0 * units.FT_TO_M
    assert s.friction_band_m_per_s == pytest.approx(band, rel=1e-12)
    assert new.parameter_set.provenance["friction_band_m_per_s"].kind == "derived"
    # Values that do not depend on M are untouched.
    assert s.spring_rate_N_per_m == base.system.spring_rate_N_per_m
    assert s.air_gas_constant_J == base.system.air_gas_constant_J
    assert "mass_kg" not in new.parameter_set.alternatives


def test_keep_derived_keeps_the_base_value_and_says_what_the_rule_gives():
    base = params.load("optt")
    new = new_user_set(base, "heavy", {"mass_kg": 35.0}, keep_derived=True)
    assert new.parameter_set.system.friction_band_m_per_s == base.system.friction_band_m_per_s
    prov = new.parameter_set.provenance["friction_band_m_per_s"]
    assert prov.kind == "assumed" and "DELTAV" in prov.note
    assert any("kept at" in n for n in new.notes)


def test_a_key_without_listing_expression_changes_alone():
    base = params.load("optf")
    new = new_user_set(base, "rig", {"guide_friction_N": 10.0})
    changed = [
        k for k in params.SYSTEM_KEYS
        if getattr(new.parameter_set.system, k) != getattr(base.system, k)
    ]  # fmt: skip
    assert changed == ["guide_friction_N"]


def test_the_written_file_round_trips(tmp_path):
    new = new_user_set(params.load("optt"), "heavy", {"mass_kg": 35.0}, {"air_volume_m3": "table"})
    assert new.parameter_set.provenance["air_volume_m3"].kind == "table"
    path = write_set(new.document, tmp_path / "heavy.yaml")
    again = params.load(path)
    assert again.system == new.parameter_set.system
    assert again.name == "heavy"
    pset, kinds = check_set(path)
    assert kinds["user"] == 1 and sum(kinds.values()) == len(params.SYSTEM_KEYS)
    doc = yaml.safe_load(path.read_text())
    assert doc["derived_from"] == "optt" and doc["listing"]["changed"]


def test_write_refuses_to_overwrite_or_write_into_a_folder(tmp_path):
    new = new_user_set(params.load("optf"), "x", {"mass_kg": 40.0})
    target = tmp_path / "x.yaml"
    target.write_text("keep me")
    with pytest.raises(params.ParameterError, match="exists"):
        write_set(new.document, target)
    assert target.read_text() == "keep me"
    with pytest.raises(params.ParameterError, match="is a folder"):
        write_set(new.document, tmp_path)
    with pytest.raises(params.ParameterError, match="does not exist"):
        write_set(new.document, tmp_path / "missing" / "x.yaml")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["x.yaml"]


def test_cli_new_then_check_then_use(tmp_path, capsys):
    out = tmp_path / "heavy.yaml"
    assert main(["params", "new", "heavy", "--from", "optt", "--set", "mass_kg=35",
                 "--out", str(out)]) == 0  # fmt: skip
    printed = capsys.readouterr().out
    assert "friction_band_m_per_s" in printed and "derived" in printed
    assert main(["params", "check", str(out)]) == 0
    assert "valid parameter set 'heavy'" in capsys.readouterr().out
    assert main(["params", "show", str(out), "--json"]) == 0


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["params", "new", "x", "--from", "optt", "--set", "mass_kg=-1"], "mass_kg"),
        (["params", "new", "x", "--from", "nope"], "unknown parameter set"),
        (["params", "new", "x", "--from", "optt", "--set", "bogus=1"], "bogus"),
        (["params", "new", "x", "--from", "optt", "--alternative", "mass_kg=zzz"], "zzz"),
        (["params", "new", "x", "--from", "optt", "--alternative", "mass_kg"], "KEY=LABEL"),
        (["params", "check", "/dev/null"], "not a regular file"),
    ],
)
def test_cli_bad_input_is_one_line_exit_2(tmp_path, capsys, args, message):
    if args[1] == "new":
        args = [*args, "--out", str(tmp_path / "x.yaml")]
    assert main(args) == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "x.yaml").exists()


def test_binary_folder_and_special_files_are_one_line_errors(tmp_path, capsys):
    binary = tmp_path / "bin.yaml"
    binary.write_bytes(bytes(range(256)))
    for target, message in ((binary, "not a UTF-8 text file"), (tmp_path, "is a folder")):
        assert main(["params", "show", str(target)]) == 2
        err = capsys.readouterr().err
        assert message in err and len(err.strip().splitlines()) == 1


def test_a_hand_edited_listing_value_points_to_params_new(tmp_path, capsys):
    """The issue's case: copying optt.yaml and changing the mass is refused (the listing
    expression still gives the old mass); the message says how to make the set instead."""
    text = params.resolve_set_path("optt").read_text(encoding="utf-8")
    start = text.index("\n  mass_kg:\n")
    at = text.index("value:", start)
    edited = tmp_path / "copy.yaml"
    edited.write_text(text[:at] + "value: 35.0" + text[text.index("\n", at) :], encoding="utf-8")
    assert main(["params", "check", str(edited)]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1
    assert "mass_kg: stored SI value 35 disagrees with the listing expression" in err
    assert "suspension params new NAME --from SET --set mass_kg=VALUE --out FILE" in err
