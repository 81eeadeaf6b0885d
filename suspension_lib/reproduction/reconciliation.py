"""The reconciliation of the thesis's stated values with its program listings (chapter 2).

The rows live in ``data/reconciliation.yaml``. Each names where the thesis value comes from
(a thesis table cell, a parameter of a bundled set, or an expression over a set's listing
constants) and the listing values to compare with; this module computes the values and the
ratio thesis / listing. The verdict and explanation are the reading notes' words.
"""

from __future__ import annotations

from collections.abc import Mapping
from functools import cache
from typing import Any

import pandas as pd

from suspension_lib import params, thesis, units
from suspension_lib._resources import data_dir, load_yaml
from suspension_lib.reproduction.scorecard import Claim


@cache
def _set(name: str) -> params.ParameterSet:
    return params.load(name)


def _value(ref: Mapping[str, Any]) -> tuple[float, str]:
    """SI value and a short source label for one reference."""
    if "table" in ref:
        table = thesis.load_table(ref["table"])
        row = table[table["parameter"] == ref["parameter"]].iloc[0]
        value = float(row[ref["column"]]) * float(ref.get("scale", 1.0))
        return value, f"Table {ref['table']}"
    pset = _set(ref["set"])
    if "key" in ref:
        return float(getattr(pset.system, ref["key"])), pset.name
    if ref["us_unit"] == "none":  # the bare listing number, deliberately unconverted
        value = pset.listing_value(ref["expression"], "ft") / units.FT_TO_M
    else:
        value = pset.listing_value(ref["expression"], ref["us_unit"])
    return value, f"{pset.name}: {ref['expression']}"


def _rows() -> list[dict[str, Any]]:
    doc = load_yaml((data_dir() / "reconciliation.yaml").read_text(encoding="utf-8"))
    return doc["rows"]


def reconciliation_table() -> pd.DataFrame:
    """The reconciliation as a table.

    Returns
    -------
    pandas.DataFrame
        Columns ``quantity``, ``unit``, ``thesis`` (SI value or NaN), ``thesis_source``, one
        column per listing set (``optf``, ``optt``, ``stochastic``; NaN where not compared),
        ``ratio`` (thesis / the first listing value), ``verdict`` and ``explanation``.

    Examples
    --------
    >>> from suspension_lib.reproduction.reconciliation import reconciliation_table
    >>> t = reconciliation_table()
    >>> list(t.columns)[:4]
    ['quantity', 'unit', 'thesis', 'thesis_source']
    >>> len(t) > 0, bool(t["verdict"].notna().all())
    (True, True)
    """
    rows = []
    for entry in _rows():
        row: dict[str, Any] = {"quantity": entry["quantity"], "unit": entry["unit"]}
        if "thesis" in entry:
            row["thesis"], row["thesis_source"] = _value(entry["thesis"])
        else:
            row["thesis"], row["thesis_source"] = float("nan"), "not stated"
        first = None
        for ref in entry["listings"]:
            value, _ = _value(ref)
            row[ref["set"]] = value
            first = value if first is None else first
        row["ratio"] = row["thesis"] / first if first else float("nan")
        row["verdict"] = entry["verdict"]
        row["explanation"] = " ".join(str(entry["explanation"]).split())
        rows.append(row)
    columns = ["quantity", "unit", "thesis", "thesis_source", "optf", "optt", "stochastic"]
    frame = pd.DataFrame(rows)
    return frame[columns + ["ratio", "verdict", "explanation"]]


def scorecard_claims(rel_tol: float = 1e-3) -> list[Claim]:
    """Chapter 2's scorecard: each stated value against the listing, and each slip hypothesis.

    For every row with a thesis value: does the first listing value reproduce it (within
    ``rel_tol``)? For rows with a ``hypothesis`` (a unit slip that would explain the printed
    number): does the hypothesis reproduce it?

    Examples
    --------
    >>> from suspension_lib.reproduction.reconciliation import scorecard_claims
    >>> claims = scorecard_claims()
    >>> claims[0].id.startswith("reconciliation/")
    True
    >>> claims[0].verdict in ("reproduced", "deviates")
    True
    """
    claims = []
    for entry in _rows():
        if "thesis" not in entry:
            continue
        thesis_value, source = _value(entry["thesis"])
        first = entry["listings"][0]
        listing_value, label = _value(first)
        slug = entry["id"]
        claims.append(
            Claim(
                id=f"reconciliation/{slug}/listing",
                description=f"{entry['quantity']}: listing value ({label})",
                thesis=thesis_value,
                reproduced=listing_value,
                unit=entry["unit"],
                rel_tol=rel_tol,
                parameter_set=first["set"],
                source=source,
                reason=f"{entry['verdict']}.",
            )
        )
        hyp = entry.get("hypothesis")
        if hyp:
            value, _ = _value(hyp["value"])
            if "divide_by" in hyp:
                value /= _value(hyp["divide_by"])[0]
            claims.append(
                Claim(
                    id=f"reconciliation/{slug}/hypothesis",
                    description=f"{entry['quantity']}: {hyp['description']}",
                    thesis=thesis_value,
                    reproduced=value,
                    unit=entry["unit"],
                    rel_tol=rel_tol,
                    parameter_set=hyp["value"]["set"],
                    source=source,
                    reason="Explains the printed value; not a model result.",
                )
            )
    return claims
