"""Reproduction scorecard: results files → verdicts → the scorecard page.

Each chapter notebook writes the quantities it reproduces to ``book/results/<key>.json``
with :func:`write_results`. A :class:`Claim` carries the thesis value, the reproduced value,
its kind and the checklist ids it answers; its tolerance comes from the pinned file
``data/thesis/tolerances.csv`` (:func:`tolerance_rules`), and its verdict is computed here,
never written by hand:

* ``reproduced``: numeric, ``|reproduced − thesis| ≤ abs_tol + rel_tol·|thesis| + precision/2``
  (``precision`` is the step of the thesis value's last printed digit); or a yes/no claim
  whose reproduced answer equals the thesis's.
* ``deviates``: otherwise.
* ``not reproducible``: the thesis value or our value cannot be had from the published data
  (``reason`` says why).
* ``pending``: the chapter is not built yet.

Kinds (:data:`KINDS`): ``prediction`` (a model output against a published number nothing was
fitted to), ``fitted`` (used in a calibration or in choosing a parameter set),
``reconciliation`` (explains how a printed value arose; not a model result), ``direction``
(the sign of a change only) and ``consistency`` (both sides from the thesis's own formulas).
Only non-degenerate predictions count as independent reproductions (:func:`is_independent`).
"""

from __future__ import annotations

import csv
import fnmatch
import html
import json
import math
import os
from collections.abc import Iterable
from dataclasses import asdict, dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

from suspension_lib import thesis as thesis_mod
from suspension_lib._resources import book_dir, data_dir
from suspension_lib.reproduction import chapters as chapters_mod

REPRODUCED = "reproduced"
DEVIATES = "deviates"
NOT_REPRODUCIBLE = "not reproducible"
PENDING = "pending"
VERDICTS: tuple[str, ...] = (REPRODUCED, DEVIATES, NOT_REPRODUCIBLE)

PREDICTION = "prediction"
FITTED = "fitted"
RECONCILIATION = "reconciliation"
DIRECTION = "direction"
CONSISTENCY = "consistency"
KINDS: tuple[str, ...] = (PREDICTION, FITTED, RECONCILIATION, DIRECTION, CONSISTENCY)
"""Values of :attr:`Claim.kind`."""

#: Environment variable that redirects :func:`write_results` (used by the test suite, so that
#: re-executing a published notebook never writes into ``book/``).
RESULTS_DIR_ENV = "SUSPENSION_RESULTS_DIR"

#: Prefix of the ids of the rows :func:`write_results` adds for the checklist's
#: ``checkable = no`` entries.
CHECKLIST_PREFIX = "checklist/"


@dataclass(frozen=True)
class ToleranceRule:
    """One row of ``data/thesis/tolerances.csv``.

    Attributes
    ----------
    pattern : str
        Claim id or :mod:`fnmatch` pattern (``table7.1/*``); the first matching row applies.
    abs_tol, rel_tol : float
        Tolerance of the comparison.
    printed : str
        ``"value"``: the precision is the last printed digit of the thesis value (its shortest
        decimal form); a number: that precision; ``""``: none (computed or yes/no values).
    justification : str
        Why this tolerance (one line).

    Examples
    --------
    >>> from suspension_lib.reproduction.scorecard import tolerance_rule
    >>> rule = tolerance_rule("fig4.6/hydraulic_stop_velocity")
    >>> rule.abs_tol, rule.precision(2.8)
    (0.2, 0.1)
    """

    pattern: str
    abs_tol: float
    rel_tol: float
    printed: str
    justification: str

    def precision(self, thesis: Any) -> float:
        """The step of the thesis value's last printed digit under this rule.

        Examples
        --------
        >>> from suspension_lib.reproduction.scorecard import ToleranceRule
        >>> rule = ToleranceRule("x", 0.0, 0.0, "value", "printed digits")
        >>> rule.precision(2.8), rule.precision(0.0387), rule.precision(2067.0)
        (0.1, 0.0001, 1.0)
        """
        if not self.printed or not _is_number(thesis):
            return 0.0
        if self.printed != "value":
            return float(self.printed)
        return printed_step(float(thesis))


def printed_step(value: float) -> float:
    """Step of the last digit of ``value`` in its shortest decimal form (``2.8`` → 0.1).

    Examples
    --------
    >>> from suspension_lib.reproduction.scorecard import printed_step
    >>> printed_step(2.8), printed_step(118.3), printed_step(84550.0), printed_step(0.00882)
    (0.1, 0.1, 1.0, 1e-05)
    """
    text = f"{abs(value):.15g}"
    if "e" in text:
        mantissa, exp = text.split("e")
        decimals = len(mantissa.split(".")[1]) if "." in mantissa else 0
        return float(f"1e{int(exp) - decimals}")
    decimals = len(text.split(".")[1]) if "." in text else 0
    return float(f"1e{-decimals}")


def tolerances_path() -> Path:
    """The pinned tolerance file, ``data/thesis/tolerances.csv``.

    Examples
    --------
    >>> from suspension_lib.reproduction.scorecard import tolerances_path
    >>> tolerances_path().name
    'tolerances.csv'
    """
    return data_dir() / "thesis" / "tolerances.csv"


@lru_cache(maxsize=1)
def tolerance_rules() -> tuple[ToleranceRule, ...]:
    """The rules of ``data/thesis/tolerances.csv``, in file order (first match wins).

    Examples
    --------
    >>> from suspension_lib.reproduction.scorecard import tolerance_rules
    >>> all(rule.justification for rule in tolerance_rules())
    True
    """
    with tolerances_path().open(encoding="utf-8", newline="") as fh:
        rows = [r for r in csv.DictReader(fh) if r["pattern"] and not r["pattern"].startswith("#")]
    return tuple(
        ToleranceRule(
            r["pattern"].strip(),
            float(r["abs_tol"] or 0.0),
            float(r["rel_tol"] or 0.0),
            (r["printed"] or "").strip(),
            (r["justification"] or "").strip(),
        )
        for r in rows
    )


def tolerance_rule(claim_id: str) -> ToleranceRule | None:
    """The first rule of the tolerance file whose pattern matches ``claim_id``.

    Examples
    --------
    >>> from suspension_lib.reproduction.scorecard import tolerance_rule
    >>> tolerance_rule("table7.1/HLEM/coulomb/acceleration").rel_tol
    0.5
    >>> tolerance_rule("no/such/claim") is None
    True
    """
    for rule in tolerance_rules():
        if fnmatch.fnmatchcase(claim_id, rule.pattern):
            return rule
    return None


@lru_cache(maxsize=1)
def checklist_map() -> tuple[tuple[str, tuple[str, ...]], ...]:
    """``data/thesis/claim_checklist.csv``: claim id pattern → checklist ids it answers.

    Examples
    --------
    >>> from suspension_lib.reproduction.scorecard import checklist_map
    >>> dict(checklist_map())["fig4.6/hydraulic_stop_velocity"]
    ('fig_4_6', 'hydraulic_stop_velocity')
    """
    path = data_dir() / "thesis" / "claim_checklist.csv"
    with path.open(encoding="utf-8", newline="") as fh:
        return tuple(
            (r["pattern"].strip(), tuple(r["checklist"].split()))
            for r in csv.DictReader(fh)
            if r["pattern"]
        )


def checklist_ids(claim_id: str) -> list[str]:
    """Checklist ids (``claims.csv``) a claim answers, from ``claim_checklist.csv``.

    Examples
    --------
    >>> from suspension_lib.reproduction.scorecard import checklist_ids
    >>> checklist_ids("fig7.15/peak_ms_acceleration_reduction")
    ['fig_7_15', 'stochastic_peak_reduction']
    """
    out: list[str] = []
    for pattern, ids in checklist_map():
        if fnmatch.fnmatchcase(claim_id, pattern):
            out += [i for i in ids if i not in out]
    return out


@dataclass
class Claim:
    """One reproduced quantity or statement of the thesis.

    Attributes
    ----------
    id : str
        Stable key of the thesis cell or claim, e.g. ``"table6.1/k/optimal_time"``.
    description : str
        What is compared, in words.
    thesis : float, bool or None
        The thesis value (loaded from ``data/thesis`` or the thesis statement); ``None`` when
        the thesis does not give one.
    reproduced : float, bool or None
        Our value; ``None`` when it cannot be computed from the published data.
    unit : str
        Unit of both values.
    abs_tol, rel_tol, precision : float or None
        Tolerance of a numeric comparison and the step of the thesis value's last printed
        digit (half of it is added). ``None`` (the default): taken from the pinned file
        (:func:`tolerance_rule`); the notebooks pass none.
    parameter_set : str
        Name of the parameter set the reproduced value uses.
    kind : str
        One of :data:`KINDS`.
    degenerate : bool
        Our compared optimum sits at a bound or at a trivial design.
    degenerate_reason : str
        Why it is degenerate.
    checklist : list of str or None
        Ids of ``claims.csv`` this row answers; ``None``: from ``claim_checklist.csv``.
    reason : str
        How it was measured, or why it is not reproducible.
    source : str
        Where the thesis states it (table, figure, section).
    beyond_thesis : bool
        The row goes beyond the thesis: it compares a model the thesis does not have with an
        experiment (``thesis`` then holds the measured value), or it reports a new result with
        no thesis value. Counted apart from the thesis's predictions, never as a reproduction.

    Examples
    --------
    >>> from suspension_lib.reproduction.scorecard import Claim
    >>> c = Claim("fig4.6/hydraulic_stop_velocity", "Velocity reaching the stop", thesis=2.8,
    ...           reproduced=2.9, unit="m/s", kind="fitted")
    >>> c.verdict, round(c.deviation, 3), c.abs_tol, c.precision, c.checklist
    ('reproduced', 0.1, 0.2, 0.1, ['fig_4_6', 'hydraulic_stop_velocity'])
    >>> Claim("ch4/x", "Not published", thesis=None, reproduced=1.0).verdict
    'not reproducible'
    """

    id: str
    description: str
    thesis: float | bool | None
    reproduced: float | bool | None
    unit: str = ""
    abs_tol: float | None = None
    rel_tol: float | None = None
    parameter_set: str = ""
    kind: str = PREDICTION
    degenerate: bool = False
    degenerate_reason: str = ""
    checklist: list[str] | None = None
    reason: str = ""
    source: str = ""
    precision: float | None = None
    beyond_thesis: bool = False
    verdict: str = field(default="", compare=False)

    def __post_init__(self) -> None:
        for name in ("thesis", "reproduced"):
            value = getattr(self, name)
            if value is not None and not isinstance(value, bool):
                value = float(value)
                setattr(self, name, value if math.isfinite(value) else None)
        if self.kind not in KINDS:
            raise ValueError(f"claim {self.id}: kind {self.kind!r} not in {KINDS}")
        if None in (self.abs_tol, self.rel_tol, self.precision):
            rule = tolerance_rule(self.id)
            if self.abs_tol is None:
                self.abs_tol = rule.abs_tol if rule else 0.0
            if self.rel_tol is None:
                self.rel_tol = rule.rel_tol if rule else 0.0
            if self.precision is None:
                self.precision = rule.precision(self.thesis) if rule else 0.0
        if self.checklist is None:
            self.checklist = checklist_ids(self.id)
        self.verdict = verdict(self)

    @property
    def fitted(self) -> bool:
        """``True`` for a fitted row (the old field, kept for readers)."""
        return self.kind == FITTED

    @property
    def deviation(self) -> float | None:
        """``reproduced − thesis`` for numeric claims, else ``None``."""
        if _is_number(self.thesis) and _is_number(self.reproduced):
            return float(self.reproduced) - float(self.thesis)  # type: ignore[arg-type]
        return None

    @property
    def relative_deviation(self) -> float | None:
        """Deviation over ``|thesis|`` (``None`` if not numeric or the thesis value is 0)."""
        dev = self.deviation
        if dev is None or not self.thesis:
            return None
        return dev / abs(float(self.thesis))  # type: ignore[arg-type]


def _is_number(value: Any) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


def is_independent(claim: Claim) -> bool:
    """Whether a claim counts as an independent check: a non-degenerate prediction.

    Examples
    --------
    >>> from suspension_lib.reproduction.scorecard import Claim, is_independent
    >>> is_independent(Claim("a", "a", 1.0, 1.0, kind="prediction"))
    True
    >>> is_independent(Claim("a", "a", 1.0, 1.0, kind="fitted"))
    False
    >>> is_independent(Claim("a", "a", 1.0, 1.0, beyond_thesis=True))
    False
    """
    return claim.kind == PREDICTION and not claim.degenerate and not claim.beyond_thesis


def verdict(claim: Claim) -> str:
    """Compute the verdict of a claim from its values and tolerance.

    The tolerance is ``abs_tol + rel_tol·|thesis| + precision/2``: half the last printed digit
    of the thesis value is added, so a rounded thesis value is compared at its printed
    precision.

    Examples
    --------
    >>> from suspension_lib.reproduction.scorecard import Claim, verdict
    >>> verdict(Claim("a", "printed 2.8, ±0.2", thesis=2.8, reproduced=3.04, abs_tol=0.2,
    ...               rel_tol=0.0, precision=0.1))
    'reproduced'
    >>> verdict(Claim("b", "yes/no claim", thesis=True, reproduced=False))
    'deviates'
    """
    if claim.thesis is None or claim.reproduced is None:
        return NOT_REPRODUCIBLE
    if isinstance(claim.thesis, bool) or isinstance(claim.reproduced, bool):
        return REPRODUCED if bool(claim.thesis) == bool(claim.reproduced) else DEVIATES
    thesis, ours = float(claim.thesis), float(claim.reproduced)
    tol = (claim.abs_tol or 0.0) + (claim.rel_tol or 0.0) * abs(thesis)
    tol += 0.5 * (claim.precision or 0.0)
    return REPRODUCED if abs(ours - thesis) <= tol else DEVIATES


def results_dir() -> Path:
    """Folder of the published results files, ``book/results``.

    Examples
    --------
    >>> from suspension_lib.reproduction.scorecard import results_dir
    >>> results_dir().parts[-2:]
    ('book', 'results')
    """
    return book_dir() / "results"


def unreproducible_claims(chapter: str) -> list[Claim]:
    """A "not reproducible" row for each ``checkable = no`` checklist entry of a chapter.

    Examples
    --------
    >>> from suspension_lib.reproduction.scorecard import unreproducible_claims
    >>> rows = unreproducible_claims("ch3")
    >>> rows[0].id, rows[0].verdict
    ('checklist/fig_3_9', 'not reproducible')
    >>> unreproducible_claims("ch2")
    []
    """
    if not chapter.startswith("ch") or not chapter[2:].isdigit():
        return []
    df = thesis_mod.claims()
    rows = df[(df["chapter"] == int(chapter[2:])) & ~df["checkable"]]
    return [
        Claim(
            id=f"{CHECKLIST_PREFIX}{r.id}",
            description=r.quote,
            thesis=None,
            reproduced=None,
            unit=r.unit,
            kind=PREDICTION,
            checklist=[r.id],
            reason=r.why_not,
            source=r.source,
        )
        for r in rows.itertuples()
    ]


def write_results(
    path: str | Path | None, chapter: str, claims: Iterable[Claim], **meta: Any
) -> Path | None:
    """Write a chapter's claims to its results file (JSON).

    The chapter's ``checkable = no`` checklist entries are appended as "not reproducible"
    rows (:func:`unreproducible_claims`).

    Parameters
    ----------
    path : str, Path or None
        Target file. ``None`` writes nothing (a notebook opened by hand). When the
        environment variable :data:`RESULTS_DIR_ENV` is set, the file goes into that folder
        instead, under the same name.
    chapter : str
        Chapter key (``"ch2"``).
    claims : iterable of Claim
    **meta
        Extra JSON-serialisable fields (parameter sets used, notes).

    Returns
    -------
    Path or None
        Where the file was written.

    Examples
    --------
    >>> from suspension_lib.reproduction.scorecard import Claim, read_results, write_results
    >>> claims = [Claim("ch9/x", "x", thesis=1.0, reproduced=1.0)]
    >>> path = write_results("ch9.json", "ch9", claims, parameter_sets=["optf"])
    >>> document, claims = read_results(path)
    >>> document["chapter"], document["parameter_sets"], claims[0].verdict
    ('ch9', ['optf'], 'reproduced')
    >>> write_results(None, "ch9", []) is None
    True
    """
    if path is None:
        return None
    path = Path(path)
    override = os.environ.get(RESULTS_DIR_ENV)
    if override:
        path = Path(override) / path.name
    claims = list(claims)
    claims += [c for c in unreproducible_claims(chapter) if c.id not in {x.id for x in claims}]
    ids = [c.id for c in claims]
    dupes = sorted({i for i in ids if ids.count(i) > 1})
    if dupes:
        raise ValueError(f"duplicate claim ids: {', '.join(dupes)}")
    document = {"chapter": chapter, **meta, "claims": [asdict(c) for c in claims]}
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(document, indent=1, sort_keys=False) + "\n", encoding="utf-8")
    return path


def read_results(path: str | Path) -> tuple[dict[str, Any], list[Claim]]:
    """Read a results file; verdicts are recomputed from the values, not trusted.

    A file of the old format (a boolean ``fitted`` field, no ``kind``) is read with
    ``kind = "fitted"`` for its fitted rows.

    Examples
    --------
    >>> import json
    >>> from pathlib import Path
    >>> from suspension_lib.reproduction.scorecard import read_results
    >>> doc = {"chapter": "ch9", "claims": [{"id": "x", "description": "x", "thesis": 1.0,
    ...        "reproduced": 2.0, "verdict": "reproduced", "fitted": True}]}
    >>> _ = Path("ch9.json").write_text(json.dumps(doc))
    >>> claim = read_results("ch9.json")[1][0]
    >>> claim.verdict, claim.kind
    ('deviates', 'fitted')
    """
    document = json.loads(Path(path).read_text(encoding="utf-8"))
    claims = []
    for raw in document.get("claims", []):
        raw = {k: v for k, v in raw.items() if k != "verdict"}
        fitted = raw.pop("fitted", None)
        if "kind" not in raw:
            raw["kind"] = FITTED if fitted else PREDICTION
        claims.append(Claim(**raw))
    return document, claims


# --- The page ----------------------------------------------------------------------------

_COLOURS = {REPRODUCED: "#2e7d32", DEVIATES: "#c62828", NOT_REPRODUCIBLE: "#757575"}


def _fmt(value: float | bool | None, unit: str = "") -> str:
    if value is None:
        return "—"
    if isinstance(value, bool):
        return "yes" if value else "no"
    text = f"{value:.4g}"
    return f"{text} {unit}".strip()


def _tolerance(claim: Claim) -> str:
    if not _is_number(claim.thesis):
        return "—"
    parts = []
    if claim.abs_tol:
        parts.append(f"±{claim.abs_tol:.3g} {claim.unit}".strip())
    if claim.rel_tol:
        parts.append(f"±{100 * claim.rel_tol:.3g} %")
    if claim.precision:
        parts.append(f"±{0.5 * claim.precision:.2g} (printed)")
    return " + ".join(parts) or "exact"


def _deviation(claim: Claim) -> str:
    dev = claim.deviation
    if dev is None:
        return "—"
    rel = claim.relative_deviation
    return f"{dev:+.3g}" + (f" ({100 * rel:+.1f} %)" if rel is not None else "")


def _kind_label(claim: Claim) -> str:
    return (
        claim.kind
        + (", degenerate" if claim.degenerate else "")
        + (", beyond the thesis" if claim.beyond_thesis else "")
    )


def counts(claims: Iterable[Claim]) -> dict[str, dict[str, int]]:
    """Counts of verdicts per group and per kind.

    Groups: ``"independent"`` (:func:`is_independent`), ``"beyond"`` (rows beyond the thesis),
    ``"other"`` (the rest); then one entry per kind and ``"degenerate"``.

    Examples
    --------
    >>> from suspension_lib.reproduction.scorecard import Claim, counts
    >>> c = counts([Claim("a", "a", 1.0, 1.0), Claim("b", "b", 1.0, 2.0, kind="fitted"),
    ...             Claim("c", "c", 1.0, 1.0, beyond_thesis=True)])
    >>> c["independent"]["reproduced"], c["other"]["deviates"], c["fitted"]["deviates"]
    (1, 1, 1)
    >>> c["beyond"]["reproduced"]
    1
    """
    out: dict[str, dict[str, int]] = {
        key: dict.fromkeys(VERDICTS, 0)
        for key in ("independent", "beyond", "other", *KINDS, "degenerate")
    }
    for c in claims:
        group = "independent" if is_independent(c) else "beyond" if c.beyond_thesis else "other"
        out[group][c.verdict] += 1
        out[c.kind][c.verdict] += 1
        if c.degenerate:
            out["degenerate"][c.verdict] += 1
    return out


def chapter_box(claims: Iterable[Claim]) -> str:
    """HTML box "What reproduces and what does not" for the top of a chapter page.

    Examples
    --------
    >>> from suspension_lib.reproduction.scorecard import Claim, chapter_box
    >>> box = chapter_box([Claim("a", "Peak at 2.8 m/s", 2.8, 2.8), Claim("b", "b", True, False)])
    >>> "1 reproduced" in box and "Peak at 2.8 m/s" in box
    True
    """
    claims = list(claims)
    n = counts(claims)
    ind, other = n["independent"], n["other"]

    def items(selected: list[Claim]) -> str:
        return "".join(
            f"<li>{html.escape(c.description)} <span class='sc-id'>({html.escape(c.id)})</span>"
            "</li>"
            for c in selected
        )

    good = [c for c in claims if is_independent(c) and c.verdict == REPRODUCED]
    bad = [c for c in claims if is_independent(c) and c.verdict == DEVIATES]
    return (
        "<div class='sc-box'><p class='sc-box-title'>What reproduces and what does not</p>"
        f"<p>Independent predictions: <b class='sc-reproduced'>{ind[REPRODUCED]} reproduced</b>, "
        f"<b class='sc-deviates'>{ind[DEVIATES]} deviate</b>, "
        f"<b class='sc-not-reproducible'>{ind[NOT_REPRODUCIBLE]} not reproducible</b>. "
        f"Other rows (fitted, reconciliation, direction, consistency, degenerate; never "
        f"counted as reproductions): {other[REPRODUCED]} agree, {other[DEVIATES]} disagree, "
        f"{other[NOT_REPRODUCIBLE]} not reproducible."
        + (
            f" Beyond the thesis (models or results the thesis does not have): "
            f"{n['beyond'][REPRODUCED]} agree, {n['beyond'][DEVIATES]} disagree, "
            f"{n['beyond'][NOT_REPRODUCIBLE]} without a reference value."
            if sum(n["beyond"].values())
            else ""
        )
        + "</p>"
        + (
            f"<details><summary>Reproduced ({len(good)})</summary><ul>{items(good)}</ul></details>"
            if good
            else ""
        )
        + (
            f"<details><summary>Deviating ({len(bad)})</summary><ul>{items(bad)}</ul></details>"
            if bad
            else ""
        )
        + "<p>Every row is on the <a href='../scorecard.html'>scorecard</a>.</p></div>"
    )


def glue_chapter_box(chapter: str, claims: Iterable[Claim], name: str = "chapter_box") -> str:
    """Glue a chapter's :func:`chapter_box` (with its "not reproducible" checklist rows).

    The chapter notebook calls it at the end of its run; a ``{glue}`` directive near the top of
    the notebook shows the box on the book's page (myst-nb resolves it from the whole notebook).
    Outside a notebook kernel nothing is displayed.

    Returns
    -------
    str
        The HTML of the box.

    Examples
    --------
    >>> from suspension_lib.reproduction.scorecard import Claim, glue_chapter_box
    >>> "What reproduces" in glue_chapter_box("ch9", [Claim("a", "a", 1.0, 1.0)])
    True
    """
    claims = list(claims)
    ids = {c.id for c in claims}
    claims += [c for c in unreproducible_claims(chapter) if c.id not in ids]
    box = chapter_box(claims)
    try:
        from IPython import get_ipython
        from IPython.display import HTML
    except ImportError:  # pragma: no cover - IPython ships with the notebook dependencies
        return box
    if get_ipython() is not None:
        from myst_nb import glue

        glue(name, HTML(box), display=False)
    return box


def _chart(rows: list[tuple[str, dict[str, int]]]) -> str:
    """Inline SVG: one stacked bar of independent-prediction verdicts per chapter."""
    width, bar_x, bar_w, row_h = 560, 70, 380, 22
    total_max = max([sum(c.values()) for _, c in rows] + [1])
    parts = [
        f"<svg class='sc-chart' xmlns='http://www.w3.org/2000/svg' width='{width}' "
        f"height='{row_h * (len(rows) + 1) + 10}' role='img' "
        "aria-label='Independent predictions by verdict and chapter'>"
    ]
    for i, (key, c) in enumerate(rows):
        y = 5 + i * row_h
        parts.append(f"<text x='0' y='{y + 14}' font-size='12'>{html.escape(key)}</text>")
        x = float(bar_x)
        for v in VERDICTS:
            w = bar_w * c[v] / total_max
            if w:
                parts.append(
                    f"<rect x='{x:.1f}' y='{y}' width='{w:.1f}' height='16' "
                    f"fill='{_COLOURS[v]}'><title>{key}: {c[v]} {v}</title></rect>"
                )
            x += w
        label = " / ".join(str(c[v]) for v in VERDICTS)
        parts.append(f"<text x='{x + 6:.1f}' y='{y + 14}' font-size='12'>{label}</text>")
    y = 5 + len(rows) * row_h + 12
    x = bar_x
    for v in VERDICTS:
        parts.append(f"<rect x='{x}' y='{y - 10}' width='10' height='10' fill='{_COLOURS[v]}'/>")
        parts.append(f"<text x='{x + 14}' y='{y}' font-size='12'>{v}</text>")
        x += 130
    parts.append("</svg>")
    return "".join(parts)


def _raw(block: str) -> list[str]:
    return ["```{raw} html", block, "```", ""]


def _claim_table(claims: list[Claim]) -> str:
    head = "".join(
        f"<th class='sc-{k}' title='{title}'>{t}</th>"
        for k, t, title in (
            ("claim", "Claim", "claim, its id and notes"),
            ("num", "Thesis", "the thesis value"),
            ("num", "Ours", "our value"),
            ("num", "Dev.", "deviation: ours − thesis (relative)"),
            ("tol", "Tol.", "tolerance (data/thesis/tolerances.csv)"),
            ("kind", "Kind", "row kind"),
            ("verdict", "Verdict", "computed verdict"),
        )
    )
    body = []
    for c in claims:
        notes = " ".join(
            x
            for x in (
                c.reason,
                f"Degenerate: {c.degenerate_reason}" if c.degenerate else "",
                f"Set: {c.parameter_set}." if c.parameter_set else "",
                f"Checklist: {', '.join(c.checklist or [])}." if c.checklist else "",
            )
            if x
        )
        src = f" ({c.source})" if c.source else ""
        cls = c.verdict.replace(" ", "-")
        body.append(
            "<tr>"
            f"<td class='sc-claim'>{html.escape(c.description + src)}"
            f"<div class='sc-note'><code>{html.escape(c.id)}</code> {html.escape(notes)}</div></td>"
            f"<td class='sc-num'>{html.escape(_fmt(c.thesis, c.unit))}</td>"
            f"<td class='sc-num'>{html.escape(_fmt(c.reproduced, c.unit))}</td>"
            f"<td class='sc-num'>{html.escape(_deviation(c))}</td>"
            f"<td class='sc-tol'>{html.escape(_tolerance(c))}</td>"
            f"<td class='sc-kind'>{html.escape(_kind_label(c))}</td>"
            f"<td class='sc-verdict'><span class='sc-{cls}'>{c.verdict}</span></td>"
            "</tr>"
        )
    return (
        "<table class='sc-table'><thead><tr>"
        + head
        + "</tr></thead><tbody>"
        + "".join(body)
        + "</tbody></table>"
    )


def render_markdown(results: str | Path | None = None) -> str:
    """The scorecard page (MyST Markdown) computed from the results files.

    Parameters
    ----------
    results : path, optional
        Folder of the results files; :func:`results_dir` by default.

    Examples
    --------
    >>> from suspension_lib.reproduction.scorecard import render_markdown
    >>> page = render_markdown("no-results-here")
    >>> page.splitlines()[0]
    '# Reproduction scorecard'
    >>> sum("| pending |" in line for line in page.splitlines())
    7
    """
    folder = Path(results) if results is not None else results_dir()
    summary = [
        "| Chapter | Reproduced | Deviates | Not reproducible "
        "| Other: agree / disagree / n. r. | Beyond the thesis: agree / disagree / n. r. |",
        "|---|---|---|---|---|---|",
    ]
    chart_rows: list[tuple[str, dict[str, int]]] = []
    kinds_total = {key: dict.fromkeys(VERDICTS, 0) for key in (*KINDS, "degenerate", "beyond")}
    sections: list[str] = []
    for chapter in chapters_mod.CHAPTERS:
        path = folder / f"{chapter.key}.json"
        title = f"{chapter.key}: {chapter.title}"
        if not path.is_file():
            summary.append(f"| {title} | {PENDING} | — | — | — | — |")
            continue
        document, claims = read_results(path)
        n = counts(claims)
        ind, other, beyond = n["independent"], n["other"], n["beyond"]
        for key in kinds_total:
            for v in VERDICTS:
                kinds_total[key][v] += n[key][v]
        chart_rows.append((chapter.key, ind))
        summary.append(
            f"| {title} | {ind[REPRODUCED]} | {ind[DEVIATES]} | {ind[NOT_REPRODUCIBLE]} "
            f"| {other[REPRODUCED]} / {other[DEVIATES]} / {other[NOT_REPRODUCIBLE]} "
            f"| {beyond[REPRODUCED]} / {beyond[DEVIATES]} / {beyond[NOT_REPRODUCIBLE]} |"
        )
        sections += ["", f"## {title}", ""]
        sets = document.get("parameter_sets")
        if sets:
            sections += [f"Parameter sets: {', '.join(f'`{s}`' for s in sets)}.", ""]
        sections += _raw(_claim_table(claims))
    kinds = (
        [
            "| Kind | Reproduced | Deviates | Not reproducible |",
            "|---|---|---|---|",
        ]
        + [
            f"| {key} | {c[REPRODUCED]} | {c[DEVIATES]} | {c[NOT_REPRODUCIBLE]} |"
            for key, c in kinds_total.items()
            if key != "beyond"
        ]
        + [
            "| beyond the thesis | {} | {} | {} |".format(
                *(kinds_total["beyond"][v] for v in VERDICTS)
            )
        ]
    )
    lines = [
        "# Reproduction scorecard",
        "",
        "Every quantity this project reproduces, beside the value the thesis publishes. The",
        "verdict is computed from the two values and the tolerance pinned in",
        "`data/thesis/tolerances.csv` (`suspension_lib.reproduction.scorecard.verdict`); nothing",
        "here is written by hand. Only **independent predictions** (a model output against a",
        "published number nothing was fitted to, at a non-degenerate design) count as",
        "reproductions. *Fitted* rows were used in a calibration or in choosing a parameter",
        "set; *reconciliation* rows explain how a printed value arose; *direction* rows compare",
        "only the sign of a change; *consistency* rows compare the thesis with its own formula;",
        "*degenerate* rows compare an optimum at a bound or at a trivial design.",
        "",
        "## Summary",
        "",
        "*Reproduced*, *Deviates* and *Not reproducible* count the independent predictions of",
        "each chapter; the other rows (fitted, reconciliation, direction, consistency or",
        "degenerate) are counted apart (*Other*; n. r.: not reproducible) and never as",
        "reproductions. *Beyond the thesis* counts the rows of models or results the thesis",
        "does not have (compared with an experiment, or with no reference value).",
        "",
        *summary,
        "",
        *(_raw(_chart(chart_rows)) if chart_rows else []),
        "Rows by kind (a degenerate row is also counted under its kind):",
        "",
        *kinds,
    ]
    return "\n".join(lines + sections) + "\n"


def degenerate_optimum(
    factors: dict[str, float],
    objective: float | None = None,
    initial: float | None = None,
    bounds: dict[str, tuple[float, float]] | None = None,
) -> tuple[bool, str]:
    """Whether an optimum is degenerate, and why.

    Degenerate: a factor below 1e-3 or above 1e3 (the element is removed or made rigid), a
    factor at a bound of the search, or an objective ≈ 0 (below 1e-3 of the initial one).

    Examples
    --------
    >>> from suspension_lib.reproduction.scorecard import degenerate_optimum
    >>> degenerate_optimum({"k": 0.0, "T": 1.2})
    (True, 'k × 0 (< 1e-3)')
    >>> degenerate_optimum({"k": 0.5}, objective=1.0, initial=2.0)
    (False, '')
    """
    why = []
    for name, value in factors.items():
        if value < 1e-3:
            why.append(f"{name} × {value:.3g} (< 1e-3)")
        elif value > 1e3:
            why.append(f"{name} × {value:.4g} (> 1e3)")
        elif bounds and name in bounds and value in tuple(bounds[name]):
            why.append(f"{name} × {value:.3g} at a bound of the search")
    if objective is not None and initial and abs(objective) < 1e-3 * abs(initial):
        why.append(f"objective {objective:.3g} ≈ 0 (initial {initial:.3g})")
    return bool(why), "; ".join(why)


def claims_frame(claims: Iterable[Claim]) -> Any:
    """A chapter's scorecard rows as a table (pandas ``DataFrame``) for the notebook's output.

    Columns: ``id``, ``kind`` (with degenerate / beyond the thesis), ``thesis``, ``ours``
    (4 significant digits with the unit, yes/no, or —), ``tolerance`` and ``verdict``.

    Examples
    --------
    >>> from suspension_lib.reproduction.scorecard import Claim, claims_frame
    >>> df = claims_frame([Claim("fig4.6/hydraulic_stop_velocity", "stop", 2.8, 2.9, "m/s")])
    >>> df.iloc[0][["kind", "thesis", "ours", "verdict"]].tolist()
    ['prediction', '2.8 m/s', '2.9 m/s', 'reproduced']
    >>> df.loc[0, "tolerance"]
    '±0.2 m/s + ±0.05 (printed)'
    """
    import pandas as pd

    return pd.DataFrame(
        [
            {
                "id": c.id,
                "kind": _kind_label(c),
                "thesis": _fmt(c.thesis, c.unit),
                "ours": _fmt(c.reproduced, c.unit),
                "tolerance": _tolerance(c),
                "verdict": c.verdict,
            }
            for c in claims
        ]
    )
