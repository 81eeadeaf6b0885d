"""The scorecard's rules: kinds, pinned tolerances, checklist coverage, the summary."""

from __future__ import annotations

import csv
import fnmatch
import json

import pytest

from suspension_lib import thesis
from suspension_lib._resources import data_dir
from suspension_lib.reproduction import chapters, scorecard
from suspension_lib.reproduction.scorecard import Claim

AVAILABLE = chapters.available()
GAPS = data_dir() / "thesis" / "coverage_gaps.csv"


def _published_claims() -> list[Claim]:
    out: list[Claim] = []
    for chapter in AVAILABLE:
        path = scorecard.results_dir() / f"{chapter.key}.json"
        if path.is_file():
            out += scorecard.read_results(path)[1]
    return out


def _gaps() -> dict[str, str]:
    with GAPS.open(encoding="utf-8", newline="") as fh:
        return {r["id"]: r["reason"] for r in csv.DictReader(fh)}


def test_every_tolerance_rule_is_justified_and_valid():
    rules = scorecard.tolerance_rules()
    assert rules
    patterns = [r.pattern for r in rules]
    assert len(patterns) == len(set(patterns)), "duplicate patterns"
    for rule in rules:
        assert rule.justification.strip(), f"{rule.pattern}: no justification"
        assert rule.abs_tol >= 0 and rule.rel_tol >= 0, rule
        assert rule.printed in ("", "value") or float(rule.printed) > 0, rule


@pytest.mark.parametrize("chapter", AVAILABLE, ids=lambda c: c.key)
def test_results_tolerances_are_the_pinned_ones(chapter):
    """A results file's tolerance must be the one of data/thesis/tolerances.csv."""
    raw = json.loads((scorecard.results_dir() / f"{chapter.key}.json").read_text())
    for stored in raw["claims"]:
        if not isinstance(stored["thesis"], int | float) or isinstance(stored["thesis"], bool):
            continue
        rule = scorecard.tolerance_rule(stored["id"])
        assert rule is not None, f"{stored['id']}: no rule in tolerances.csv"
        assert stored["abs_tol"] == rule.abs_tol, stored["id"]
        assert stored["rel_tol"] == rule.rel_tol, stored["id"]
        assert stored.get("precision") == rule.precision(stored["thesis"]), stored["id"]


@pytest.mark.parametrize("chapter", AVAILABLE, ids=lambda c: c.key)
def test_results_claims_have_a_kind_and_checklist_ids(chapter):
    raw = json.loads((scorecard.results_dir() / f"{chapter.key}.json").read_text())
    known = set(thesis.claims()["id"])
    for stored in raw["claims"]:
        assert stored.get("kind") in scorecard.KINDS, stored["id"]
        assert "fitted" not in stored, f"{stored['id']}: old field 'fitted'"
        if stored.get("degenerate"):
            assert stored.get("degenerate_reason"), stored["id"]
        assert set(stored.get("checklist") or []) <= known, stored["id"]


def test_checklist_map_names_known_checklist_ids():
    known = set(thesis.claims()["id"])
    for pattern, ids in scorecard.checklist_map():
        assert ids, pattern
        assert set(ids) <= known, (pattern, set(ids) - known)


def test_every_checkable_checklist_row_has_a_claim_or_an_open_gap():
    """Coverage: a checkable claims.csv row is answered by a claim, or listed as a gap."""
    df = thesis.claims()
    built = {int(c.key[2:]) for c in AVAILABLE if c.key[2:].isdigit()}
    answered = {i for c in _published_claims() for i in c.checklist or []}
    gaps = _gaps()
    assert all(reason.strip() for reason in gaps.values()), "a gap without a reason"
    for row in df[df["checkable"] & df["chapter"].isin(built)].itertuples():
        assert row.id in answered or row.id in gaps, f"{row.id}: no claim and not an open gap"
    closed = sorted(set(gaps) & answered)
    assert not closed, f"gaps that have a claim now (remove them from the file): {closed}"
    assert set(gaps) <= set(df.loc[df["checkable"], "id"]), "gaps that are not checkable rows"


@pytest.mark.parametrize("chapter", AVAILABLE, ids=lambda c: c.key)
def test_uncheckable_checklist_rows_are_not_reproducible_rows(chapter):
    _, claims = scorecard.read_results(scorecard.results_dir() / f"{chapter.key}.json")
    ids = {c.id: c for c in claims}
    for expected in scorecard.unreproducible_claims(chapter.key):
        assert expected.id in ids, expected.id
        assert ids[expected.id].verdict == scorecard.NOT_REPRODUCIBLE
        assert ids[expected.id].reason, expected.id


def test_claim_takes_its_tolerance_from_the_file():
    c = Claim("table7.1/HLEM/coulomb/acceleration", "x", 5.22, 7.8)
    assert (c.abs_tol, c.rel_tol, c.precision) == (0.0, 0.5, 0.01)
    assert c.verdict == scorecard.REPRODUCED  # 2.58 <= 2.61 + 0.005
    assert Claim("table7.1/HLEM/coulomb/acceleration", "x", 5.22, 7.9).verdict == "deviates"


def test_no_edge_epsilon_the_printed_digit_decides():
    # 3.0 against 2.8 ± 0.2 fails by rounding without the printed precision ...
    assert Claim("x", "x", 2.8, 3.0, abs_tol=0.2, rel_tol=0.0, precision=0.0).verdict == "deviates"
    # ... and passes with half the printed digit (2.8 is printed to 0.1).
    assert Claim("x", "x", 2.8, 3.0, abs_tol=0.2, rel_tol=0.0, precision=0.1).verdict == (
        "reproduced"
    )


def test_unknown_kind_is_refused():
    with pytest.raises(ValueError, match="kind"):
        Claim("x", "x", 1.0, 1.0, kind="guess")


def test_old_results_file_is_read(tmp_path):
    doc = {
        "chapter": "ch3",
        "claims": [
            {"id": "a", "description": "a", "thesis": 1.0, "reproduced": 1.0, "unit": "",
             "abs_tol": 0.0, "rel_tol": 0.1, "parameter_set": "", "fitted": True,
             "reason": "", "source": "", "verdict": "reproduced"},
            {"id": "b", "description": "b", "thesis": True, "reproduced": True, "fitted": False},
        ],
    }  # fmt: skip
    (tmp_path / "ch3.json").write_text(json.dumps(doc))
    _, claims = scorecard.read_results(tmp_path / "ch3.json")
    assert [c.kind for c in claims] == ["fitted", "prediction"]
    assert claims[0].rel_tol == 0.1  # the stored tolerance is kept (the test above guards it)


def test_summary_counts_only_independent_predictions(tmp_path):
    claims = [
        Claim("p1", "p1", 1.0, 1.0, abs_tol=0.1),
        Claim("p2", "p2", 1.0, 2.0, abs_tol=0.1),
        Claim("f1", "f1", 1.0, 1.0, abs_tol=0.1, kind="fitted"),
        Claim("r1", "r1", 1.0, 1.0, abs_tol=0.1, kind="reconciliation"),
        Claim("d1", "d1", True, True, kind="direction"),
        Claim("g1", "g1", 1.0, 1.0, abs_tol=0.1, degenerate=True, degenerate_reason="k × 0"),
    ]
    written = scorecard.write_results(tmp_path / "ch2.json", "ch2", claims)
    page = scorecard.render_markdown(written.parent)
    row = next(line for line in page.splitlines() if line.startswith("| ch2"))
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[1:6] == ["1", "1", "0", "4 / 0 / 0", "0 / 0 / 0"]  # independent apart
    assert "<svg" in page and "sc-verdict" in page
    n = scorecard.counts(claims)
    assert n["independent"][scorecard.REPRODUCED] == 1
    assert n["degenerate"][scorecard.REPRODUCED] == 1


def test_degenerate_optimum_rule():
    assert scorecard.degenerate_optimum({"V0": 2054.0})[0]
    assert scorecard.degenerate_optimum({"T": 1e-4})[0]
    assert scorecard.degenerate_optimum({"T": 1.0}, objective=1e-6, initial=10.0)[0]
    assert scorecard.degenerate_optimum({"T": 3.0}, bounds={"T": (0.0, 3.0)})[0]
    assert not scorecard.degenerate_optimum({"T": 0.5, "k": 911.0})[0]


def test_chapter_box_lists_reproduced_and_deviating_predictions():
    box = scorecard.chapter_box(
        [Claim("a", "Peak", 2.8, 2.8, abs_tol=0.1), Claim("b", "Stop", 2.8, 4.0, abs_tol=0.1)]
    )
    assert "What reproduces and what does not" in box
    assert "1 reproduced" in box and "1 deviate" in box and "Stop" in box


def test_checklist_pattern_ids_are_fnmatch_patterns():
    # a pattern must match at least one published claim (no dead rule).
    ids = [c.id for c in _published_claims()]
    if not ids:
        pytest.skip("no results files")
    dead = [p for p, _ in scorecard.checklist_map() if not fnmatch.filter(ids, p)]
    dead += [r.pattern for r in scorecard.tolerance_rules() if not fnmatch.filter(ids, r.pattern)]
    assert not dead, f"rules matching no published claim: {dead}"
