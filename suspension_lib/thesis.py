"""The thesis's numbered result tables, as published (after OCR correction).

The CSV files live in ``data/thesis/`` (see ``data/thesis/README.md``); every OCR correction is
recorded in ``data/thesis/ocr_corrections.csv``.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

from suspension_lib._resources import data_dir

if TYPE_CHECKING:
    import pandas as pd

TABLES: tuple[str, ...] = ("3.1", "3.2", "6.1", "6.2", "6.3", "7.1", "7.2", "7.3", "7.4")
"""Ids of the tables available through :func:`load_table`."""


def _thesis_dir() -> Path:
    return data_dir() / "thesis"


def _read_csv(path: Path, **options: Any) -> pd.DataFrame:
    """``pandas.read_csv``, pandas imported here (0.3 s: not at the start of every command)."""
    import pandas as pd

    return pd.read_csv(path, **options)


def _check_id(table_id: str) -> None:
    if table_id not in TABLES:
        raise KeyError(f"unknown thesis table {table_id!r}; valid ids: {', '.join(TABLES)}")


def load_table(table_id: str) -> pd.DataFrame:
    """Load one thesis table.

    Parameters
    ----------
    table_id : str
        Table number as printed in the thesis, e.g. ``"6.1"``; one of :data:`TABLES`.

    Returns
    -------
    pandas.DataFrame
        The table, values in the units the thesis prints (given in the column names or in a
        ``unit`` column). A value missing from the thesis text is ``NaN``.

    Raises
    ------
    KeyError
        If ``table_id`` is not one of :data:`TABLES`.

    Examples
    --------
    >>> from suspension_lib import thesis
    >>> t = thesis.load_table("3.1")
    >>> list(t.columns)[:3], len(t)
    (['amplitude_mm', 'frequency_hz', 'delta_force_sim_N'], 7)
    >>> thesis.load_table("9.9")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    KeyError: "unknown thesis table '9.9'; valid ids: 3.1, 3.2, 6.1, 6.2, 6.3, 7.1, 7.2, ...
    """
    _check_id(table_id)
    return _read_csv(_thesis_dir() / f"table_{table_id.replace('.', '_')}.csv")


def table_value(table_id: str, row: str, column: str) -> float:
    """One number of a thesis table: the ``column`` of the row whose first column is ``row``.

    Read with the standard ``csv`` module, not pandas: parameter sets take their published
    inputs from here (the existing design of Table 6.1), and loading a set is on the path of
    every command's start (pandas alone takes 0.3 s to import).

    Parameters
    ----------
    table_id : str
        Table number as printed, one of :data:`TABLES`.
    row : str
        The row's key, the value of the table's first column (``"T"`` in Table 6.1).
    column : str
        The column's name (``"existing"``).

    Returns
    -------
    float
        The value, in the unit the table prints it in (its ``unit`` column).

    Raises
    ------
    KeyError
        If the table, the row or the column is unknown, or the cell is empty.

    Examples
    --------
    >>> from suspension_lib import thesis
    >>> value = thesis.table_value("6.1", "k", "existing")
    >>> value == float(thesis.load_table("6.1").set_index("parameter").loc["k", "existing"])
    True
    >>> thesis.table_value("6.1", "mass", "existing")
    Traceback (most recent call last):
        ...
    KeyError: "table 6.1 has no row 'mass'; rows: k, V0, Fseal, T, Thyd"
    """
    import csv

    _check_id(table_id)
    path = _thesis_dir() / f"table_{table_id.replace('.', '_')}.csv"
    with path.open(encoding="utf-8", newline="") as handle:
        reader = csv.reader(handle)
        header = next(reader)
        rows = {r[0]: r for r in reader if r}
    if row not in rows:
        raise KeyError(f"table {table_id} has no row {row!r}; rows: {', '.join(rows)}")
    if column not in header[1:]:
        raise KeyError(f"table {table_id} has no column {column!r}; columns: {', '.join(header)}")
    cell = rows[row][header.index(column)].strip()
    if not cell:
        raise KeyError(f"table {table_id}, row {row!r}, column {column!r} is empty")
    return float(cell)


def corrections(table_id: str | None = None) -> pd.DataFrame:
    """The OCR corrections applied to the thesis tables.

    Parameters
    ----------
    table_id : str or None, optional
        Only the corrections of this table (one of :data:`TABLES`); all of them if ``None``.

    Returns
    -------
    pandas.DataFrame
        Columns ``table``, ``row_key`` (``column=value`` pairs joined by ``;``), ``column``,
        ``printed`` (the OCR string), ``value_used``, ``reason``, ``confidence`` (``high``,
        ``medium`` or ``uncertain``) and ``alternative``. All entries are strings.

    Raises
    ------
    KeyError
        If ``table_id`` is given and is not one of :data:`TABLES`.

    Examples
    --------
    >>> from suspension_lib import thesis
    >>> c = thesis.corrections()
    >>> list(c.columns)[:4]
    ['table', 'row_key', 'column', 'printed']
    >>> set(c["confidence"]) <= {"high", "medium", "uncertain"}
    True
    """
    df = _read_csv(_thesis_dir() / "ocr_corrections.csv", dtype=str, keep_default_na=False)
    if table_id is None:
        return df
    _check_id(table_id)
    return df[df["table"] == table_id].reset_index(drop=True)


def claim_value(claim_id: str) -> float:
    """A number the thesis states in its text (``data/thesis/claims.csv``).

    Parameters
    ----------
    claim_id : str
        Row id, e.g. ``"hydraulic_stop_velocity"``.

    Raises
    ------
    KeyError
        If the id is unknown; the message lists the known ids.

    Examples
    --------
    >>> from suspension_lib import thesis
    >>> thesis.claim_value("hydraulic_stop_velocity")
    2.8
    """
    df = _read_csv(_thesis_dir() / "claims.csv")
    rows = df[df["id"] == claim_id]
    if rows.empty:
        raise KeyError(f"unknown thesis claim {claim_id!r}; known: {', '.join(df['id'])}")
    return float(rows["value"].iloc[0])


CLAIM_KINDS: tuple[str, ...] = (
    "table",
    "figure",
    "number",
    "direction",
    "comparison",
    "error_statement",
    "agreement",
    "method",
)
"""Values of the ``kind_hint`` column of :func:`claims` (see ``data/thesis/CLAIMS.md``)."""


def claims() -> pd.DataFrame:
    """The checklist of the thesis's tables, simulated figures and stated claims (chapters 3-7).

    One row per numbered table, per figure with a simulated (or, for the experiment-only
    figures the text compares with a simulation, a measured) part, and per statement a model
    could check. The columns are described in ``data/thesis/CLAIMS.md``.

    Returns
    -------
    pandas.DataFrame
        Columns ``id``, ``value`` (float, ``NaN`` for a claim without a number), ``unit``,
        ``source``, ``quote``, ``section`` (e.g. ``"4.2.2"``), ``ocr_line`` (int, line of the
        quoted sentence in the thesis OCR), ``chapter`` (int, 3-7), ``kind_hint`` (one of
        :data:`CLAIM_KINDS`), ``figure_or_table`` (e.g. ``"Fig. 5.2"``), ``checkable`` (bool)
        and ``why_not`` (why a claim is not checkable). Empty text cells are ``""``.

    Examples
    --------
    >>> from suspension_lib import thesis
    >>> df = thesis.claims()
    >>> row = df.set_index("id").loc["hydraulic_stop_velocity"]
    >>> print(row["section"], row["ocr_line"], row["value"], row["unit"], row["checkable"])
    5.3 1534 2.8 m/s True
    >>> df[["ocr_line", "chapter", "checkable"]].dtypes.tolist()
    [dtype('int64'), dtype('int64'), dtype('bool')]
    >>> sorted(df.loc[~df["checkable"], "kind_hint"].unique())[:2]
    ['agreement', 'comparison']
    """
    df = _read_claims_csv()
    text = [c for c in df.columns if c not in ("value", "ocr_line", "chapter")]
    df[text] = df[text].fillna("").astype(str)
    df["value"] = df["value"].astype("float64")
    df["ocr_line"] = df["ocr_line"].astype("int64")
    df["chapter"] = df["chapter"].astype("int64")
    bad = sorted(set(df["checkable"]) - {"yes", "no"})
    if bad:
        raise ValueError(f"claims.csv: checkable must be yes or no, found {bad}")
    df["checkable"] = df["checkable"] == "yes"
    return df


def _read_claims_csv() -> pd.DataFrame:
    """``claims.csv`` as pandas reads it; :func:`claims` gives the columns their types."""
    return _read_csv(_thesis_dir() / "claims.csv")


def best_methods(spectrum: str, column: str = "best") -> dict[str, str]:
    """The linearization method §7.5.3 names best for each nonlinearity case (Tables 7.1, 7.2).

    Read from ``data/thesis/best_methods.csv``, one row per spectrum and case, with its OCR
    line and quotation.

    Parameters
    ----------
    spectrum : {"white", "field"}
        The input spectrum: white noise (Table 7.1) or the field measurement (Table 7.2).
    column : {"best", "close"}
        ``"best"``: the method the text says has the least error; ``"close"``: the method it
        calls "very close" (only for the field spectrum; the white-noise text names none).

    Returns
    -------
    dict
        Case (``coulomb``, ``quadratic``, ``coulomb_quadratic``, ``all``) → method name, in
        the tables' column order; cases without a named method are left out.

    Raises
    ------
    KeyError
        If ``spectrum`` or ``column`` is unknown.

    Examples
    --------
    >>> from suspension_lib import thesis
    >>> thesis.best_methods("white")
    {'coulomb': 'DHLFM', 'quadratic': 'DHLEM', 'coulomb_quadratic': 'DHLEM', 'all': 'DHLFM'}
    >>> set(thesis.best_methods("field", "close").values())
    {'DHLEM'}
    """
    df = _read_csv(_thesis_dir() / "best_methods.csv", dtype=str, keep_default_na=False)
    if column not in ("best", "close"):
        raise KeyError(f"unknown column {column!r}; valid: best, close")
    rows = df[df["spectrum"] == spectrum]
    if rows.empty:
        known = ", ".join(dict.fromkeys(df["spectrum"]))
        raise KeyError(f"unknown spectrum {spectrum!r}; known: {known}")
    return {c: m for c, m in zip(rows["case"], rows[column], strict=True) if m}


def frequency_range(name: str) -> tuple[float, float]:
    """A frequency range the text of chapter 7 reads its figures by, ``(low_hz, high_hz)``.

    Read from ``data/thesis/frequency_ranges.csv`` (with the quotation and OCR line):
    ``low`` and ``high`` (Figs. 7.10-7.13, "0 to 4 Hz", "4 to 20 Hz") and
    ``coulomb_dominant`` (Fig. 7.14, "3 to 10 Hz").

    Raises
    ------
    KeyError
        If ``name`` is unknown.

    Examples
    --------
    >>> from suspension_lib import thesis
    >>> thesis.frequency_range("low"), thesis.frequency_range("coulomb_dominant")
    ((0.0, 4.0), (3.0, 10.0))
    """
    df = _read_csv(_thesis_dir() / "frequency_ranges.csv", dtype=str, keep_default_na=False)
    rows = df[df["range"] == name]
    if rows.empty:
        raise KeyError(f"unknown range {name!r}; known: {', '.join(df['range'])}")
    return float(rows["low_hz"].iloc[0]), float(rows["high_hz"].iloc[0])
