"""Checks of the transcribed thesis tables against each other and against the thesis text."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
import yaml

from suspension_lib import thesis

ROWS = {"3.1": 7, "3.2": 5, "6.1": 5, "6.2": 3, "6.3": 4, "7.1": 48, "7.2": 48, "7.3": 2, "7.4": 5}
METHODS = ["SLEM", "HLEM", "DHLEM", "SLFM", "HLFM", "DHLFM"]
CASES = ["coulomb", "quadratic", "coulomb_quadratic", "all"]


@pytest.mark.parametrize("table_id", thesis.TABLES)
def test_table_loads_with_expected_rows(table_id):
    df = thesis.load_table(table_id)
    assert len(df) == ROWS[table_id]
    assert not df.empty and df.columns.is_unique


def test_unknown_id_lists_valid_ids():
    with pytest.raises(KeyError, match="3.1.*7.4"):
        thesis.load_table("9.9")
    with pytest.raises(KeyError):
        thesis.corrections("2.1")


def test_data_dir_env_override(tmp_path, monkeypatch):
    (tmp_path / "thesis").mkdir()
    (tmp_path / "thesis" / "table_3_1.csv").write_text("amplitude_mm\n1.0\n")
    monkeypatch.setenv("SUSPENSION_DATA_DIR", str(tmp_path))
    assert thesis.load_table("3.1")["amplitude_mm"].tolist() == [1.0]


def test_table_3_1_printed_errors_match_forces():
    df = thesis.load_table("3.1")
    recomputed = (df.delta_force_sim_N - df.delta_force_exp_N).abs() / df.delta_force_exp_N * 100
    # "% 6.0" (38.1 mm, 1 Hz) is read by the reversal rule as 0.6, against 0.96 from the forces:
    # an uncertain correction, recorded in ocr_corrections.csv.
    keep = ~((df.amplitude_mm == 38.1) & (df.frequency_hz == 1.0))
    np.testing.assert_allclose(df.error_percent_printed[keep], recomputed[keep], atol=0.1)


def test_table_6_3_abs_errors_and_means():
    df = thesis.load_table("6.3")
    np.testing.assert_allclose(df.abs_err_p, (df.tr_p_exp - df.tr_p_num).abs(), atol=0.0015)
    np.testing.assert_allclose(df.abs_err_h, (df.tr_h_exp - df.tr_h_num).abs(), atol=0.0015)
    assert df.abs_err_p.mean() == pytest.approx(0.102, abs=0.001)
    assert df.abs_err_h.mean() == pytest.approx(0.062, abs=0.001)


@pytest.mark.parametrize("other", ["6.2", "7.3", "7.4"])
def test_existing_design_is_the_same_everywhere(other):
    base = thesis.load_table("6.1").set_index("parameter")
    df = thesis.load_table(other).set_index("parameter")
    common = df.index.intersection(base.index)
    assert len(common) >= 2
    np.testing.assert_allclose(df.loc[common, "existing"], base.loc[common, "existing"], rtol=1e-12)
    assert (df.loc[common, "unit"] == base.loc[common, "unit"]).all()


@pytest.mark.parametrize("table_id", ["7.1", "7.2"])
def test_linearization_tables_are_complete_grids(table_id):
    df = thesis.load_table(table_id)
    assert sorted(df.method.unique()) == sorted(METHODS)
    assert sorted(df.case.unique()) == sorted(CASES)
    assert not df.duplicated(["method", "case", "quantity"]).any()
    missing = df[df.value.isna()]
    expected = [("DHLFM", "coulomb_quadratic", "acceleration")] if table_id == "7.1" else []
    assert list(missing[["method", "case", "quantity"]].itertuples(index=False, name=None)) == (
        expected
    )


def test_table_7_2_dhlfm_lowest_in_every_column():
    df = thesis.load_table("7.2")
    for (case, quantity), group in df.groupby(["case", "quantity"]):
        values = group.set_index("method").value
        others = values.drop("DHLFM")
        assert (values["DHLFM"] < others).all(), (case, quantity)


def _matches(series: pd.Series, text: str) -> pd.Series:
    if pd.api.types.is_numeric_dtype(series):
        return pd.Series(np.isclose(series, float(text)), index=series.index)
    return series.astype(str) == text


def test_every_correction_refers_to_an_existing_cell():
    fixes = thesis.corrections()
    assert set(fixes.table) <= set(thesis.TABLES)
    assert set(fixes.confidence) <= {"high", "medium", "uncertain"}
    for fix in fixes.itertuples():
        df = thesis.load_table(fix.table)
        assert fix.column in df.columns, fix
        mask = pd.Series(True, index=df.index)
        for pair in fix.row_key.split(";"):
            key, value = pair.split("=")
            mask &= _matches(df[key], value)
        assert mask.sum() >= 1, fix
        cells = df.loc[mask, fix.column]
        if fix.value_used == "":
            assert cells.isna().all(), fix
        else:
            assert _matches(cells, fix.value_used).all(), fix


def test_uncertain_corrections_give_an_alternative():
    fixes = thesis.corrections()
    uncertain = fixes[fixes.confidence == "uncertain"]
    assert len(uncertain) >= 4
    assert (uncertain.alternative != "").all()
    assert len(thesis.corrections("7.4")) == (fixes.table == "7.4").sum()


def test_table_provenance_values_equal_the_thesis_table():
    # A parameter value with provenance "table" (the existing design of Table 6.1) is an input
    # the set's YAML takes from data/thesis/table_6_1.csv by reference; loaded, it must equal
    # the table.
    from suspension_lib import params
    from suspension_lib.design.factors import DESIGN_FACTORS

    existing = thesis.load_table("6.1").set_index("parameter")["existing"]
    factor_of = {key: f for f, keys in DESIGN_FACTORS.items() for key in keys}
    checked = 0
    for name in params.list_sets():
        pset = params.load(name)
        entries = [(key, getattr(pset.system, key), prov) for key, prov in pset.provenance.items()]
        entries += [
            (key, a.value, a.provenance) for key, alts in pset.alternatives.items() for a in alts
        ]
        for key, value, prov in entries:
            if prov.kind != "table" or "Table 6.1" not in prov.source:
                continue
            assert key in factor_of, (name, key, prov.source)
            assert value == pytest.approx(existing[factor_of[key]], rel=1e-12), (name, key)
            checked += 1
    assert checked >= 9  # existing_design's five, and the table alternatives of optf and optt


def test_bundled_sets_take_table_values_by_reference_not_as_typed_numbers():
    # Every "Table 6.1" value of a bundled set names its cell ({table, row, column}) instead of
    # repeating the number, parameters and alternatives alike.
    from suspension_lib import params
    from suspension_lib._resources import load_yaml

    referenced = 0
    for name in params.list_sets():
        document = load_yaml(params.params_dir().joinpath(f"{name}.yaml").read_text("utf-8"))
        entries = list(document["parameters"].items())
        entries += [
            (k, a) for k, alts in (document.get("alternatives") or {}).items() for a in alts
        ]
        for key, entry in entries:
            if "Table 6.1" not in str(entry.get("source", "")):
                continue
            value = entry["value"]
            assert isinstance(value, dict), (name, key, value)
            assert value["table"] == "6.1" and value["column"] == "existing", (name, key)
            referenced += 1
    assert referenced >= 10  # existing_design's six, and two alternatives each of optf and optt


def test_a_table_reference_to_a_missing_cell_is_a_one_line_error():
    from suspension_lib import params

    doc = yaml.safe_load(params.params_dir().joinpath("existing_design.yaml").read_text("utf-8"))
    doc["parameters"]["air_volume_m3"]["value"] = {
        "table": "6.1",
        "row": "V9",
        "column": "existing",
    }
    with pytest.raises(params.ParameterError) as err:
        params.ParameterSet.from_document(doc)
    assert str(err.value) == "air_volume_m3: table 6.1 has no row 'V9'; rows: k, V0, Fseal, T, Thyd"
    doc["parameters"]["air_volume_m3"]["value"] = {"table": "6.1", "row": "V0"}
    with pytest.raises(params.ParameterError, match="is {table, row, column}"):
        params.ParameterSet.from_document(doc)
