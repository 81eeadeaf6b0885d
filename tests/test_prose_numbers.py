"""Chapter prose that states a number takes it from the computation (issue #11, item 6).

A heuristic scan of the Markdown cells of every source notebook (ch2-ch8 that exist): decimal
numbers, percentages and "N of M" counts typed into prose are flagged unless they are in the
allow-list below (thesis or input values, each with its reason). References (Fig. 4.1, Table 7.2,
eq. 2.49, §7.6.2, "(2.31, 2.35)") are not numbers the computation could give and are skipped.
Numbers the computation gives belong in a displayed Markdown (``display(Markdown(f"..."))``) or a
glue, which this test does not see.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

NOTEBOOKS = Path(__file__).resolve().parents[1] / "suspension_lib" / "notebooks"
CHAPTERS = [p for n in range(2, 9) for p in sorted(NOTEBOOKS.glob(f"ch{n}_*.ipynb"))]

# (chapter, number as typed): reason. Thesis, listing and input values only.
ALLOWED = {
    ("ch3", "25.4"): "Appendix I: the shock's stroke (thesis value).",
    ("ch3", "0.5"): "Appendix I, Table I.1 scaling z/0.5 in (thesis value).",
    ("ch3", "15.7"): "Appendix I, Table I.1 scaling (thesis value).",
    ("ch3", "0.3185"): "Appendix I, pot 45 setting (thesis value).",
    ("ch3", "38.1"): "Table 3.1 amplitude of rows 3 and 6 (thesis input).",
    ("ch5", "0.1"): "OPTF listing constant: the air-spring secant over 0.1 ft.",
    ("ch5", "6.35"): "OPTF listing amplitudes, first value (thesis input).",
    ("ch5", "25.4"): "OPTF listing amplitudes, last value (thesis input).",
    ("ch5", "1.09"): "OPTT listing constant: the travel limit z_max in ft.",
    ("ch5", "100 %"): "Definition of I_t (eq. 5.9): the ideal constant-force stroke.",
    ("ch6", "1.0"): "Start of every design factor (OPTF/OPTT listings).",
    ("ch6", "0.1"): "Hooke-Jeeves initial step of the listings.",
    ("ch6", "0.01"): "Hooke-Jeeves final step of the listings.",
    ("ch7", "7.5"): "The text's peak of the field spectrum, §7.5.1 (thesis value).",
    ("ch7", "0.5"): "Line spacing of the thesis's 40-line spectra (listing input).",
    ("ch7", "0.3048"): "Definition of the foot (unit conversion).",
    ("ch7", "1.0"): "Start of every design factor (listing).",
    ("ch7", "95 %"): "Confidence level of the Monte Carlo intervals (a chosen convention).",
    ("ch8", "12.5"): "The thesis's change frequency of Figs. 7.10-7.13 (thesis value).",
    ("ch8", "0.5"): "Low end of the listing's frequency range 0.5-20 Hz (listing input).",
    ("ch8", "1.0"): "Start of every design factor (listing).",
    ("ch8", "2 %"): "Issue 13's robustness criterion for the five seeds (a chosen convention).",
}

# Cross-references: "Fig. 4.1", "Figs. 7.10–7.13", "Tables 6.1, 7.4", "eqs. 2.42–2.50, 4.3",
# "§7.6.2", "equations 4.2 and 4.3", "Table I.1", and bare equation numbers in parentheses.
_NUM = r"(?:[IVX]+\.)?\d+(?:\.\d+)*(?:\([a-z]\))?"
_LIST = rf"{_NUM}(?:\s*(?:[–-]|,|/|and)\s*{_NUM})*"
REFERENCE = re.compile(
    rf"(?:§\s*|\b(?:Figs?|Tables?|eqs?|Eqs?|equations?|Appendix|Appendices)\.?\s+){_LIST}"
    rf"|\(\s*\d+\.\d+(?:\s*(?:[–-]|,)\s*\d+\.\d+)*\s*\)"
    rf"|(?<=, )\d+\.\d+(?=\))"
)
# Decimal numbers, percentages, and "N of M" / "N of the M" counts.
NUMBER = re.compile(
    r"\b\d+\s+of\s+(?:the\s+)?\d+\b"
    r"|(?<![\w.])\d+(?:\.\d+)?\s*%"
    r"|(?<![\w.])\d+\.\d+(?:[eE][-+−]?\d+)?(?!\.?\d)"
)


def prose_numbers(source: str) -> list[str]:
    """Numbers a Markdown cell types in, references and code spans removed."""
    text = re.sub(r"```.*?```|`[^`]*`", " ", source, flags=re.S)
    text = REFERENCE.sub(" ", text)
    return [" ".join(m.group().split()) for m in NUMBER.finditer(text)]


def test_reference_and_number_patterns():
    assert prose_numbers("Figs. 7.10–7.13 and eqs. 2.42–2.50, 4.3 (2.31, 2.35), §7.6.2") == []
    assert prose_numbers("Table I.1 and equations 4.2 and 4.3, (always open, 2.27)") == []
    assert prose_numbers("agrees within 1 %, TR 2.05, 18 of 24 cells") == [
        "1 %",
        "2.05",
        "18 of 24",
    ]
    assert prose_numbers("`x = 1.5` in code") == []


@pytest.mark.parametrize("path", CHAPTERS, ids=[p.stem for p in CHAPTERS])
def test_prose_states_no_typed_computed_number(path):
    chapter = path.stem.split("_")[0]
    cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
    found = [
        (i, n)
        for i, cell in enumerate(cells)
        if cell["cell_type"] == "markdown"
        for n in prose_numbers("".join(cell["source"]))
        if (chapter, n) not in ALLOWED
    ]
    assert not found, (
        f"{path.name}: numbers typed into Markdown cells (cell index, number): {found}. Generate "
        "them from the computation (display(Markdown(f'...'))) or, for a thesis or input value, "
        "add them to ALLOWED with the reason."
    )


def test_allow_list_entries_are_used():
    """No stale allow-list entry: each is still typed somewhere in its chapter's prose."""
    typed = set()
    for path in CHAPTERS:
        chapter = path.stem.split("_")[0]
        for cell in json.loads(path.read_text(encoding="utf-8"))["cells"]:
            if cell["cell_type"] == "markdown":
                typed.update((chapter, n) for n in prose_numbers("".join(cell["source"])))
    assert set(ALLOWED) <= typed, sorted(set(ALLOWED) - typed)
