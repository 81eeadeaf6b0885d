"""Reruns of a chapter that can be trusted and compared: inputs checked before a kernel
starts, what was used recorded beside the results, and the change from the published book.

* :func:`check_inputs` — resolves relative paths against the caller's folder, loads every
  parameter set the chapter names and checks every alternative it asks for, so that a bad
  input is one line before anything runs.
* :func:`run_record` — what a rerun used: every notebook parameter, the values and SHA-256
  of each parameter-set file, the library version and the git commit when there is one.
* :func:`compare` — each claim of a rerun beside the published one (:class:`Comparison`).
"""

from __future__ import annotations

import datetime as _dt
import hashlib
import json
import math
import platform
import subprocess
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from suspension_lib._resources import checkout_root
from suspension_lib.params import ParameterError
from suspension_lib.reproduction.chapters import Chapter, notebook_parameters, source_digest
from suspension_lib.reproduction.scorecard import read_results, verdict

#: File suffixes that mark a parameter value as a path (resolved against the caller's folder).
PATH_SUFFIXES: tuple[str, ...] = (".yaml", ".yml", ".csv")


class ChapterFailed(RuntimeError):
    """A chapter's notebook raised while it ran (a runtime failure: exit status 1).

    Examples
    --------
    >>> isinstance(ChapterFailed("ch4_system failed in cell [4]: ValueError: ..."), RuntimeError)
    True
    """


def _resolve_path(value: str, cwd: Path) -> str:
    path = Path(value).expanduser()
    if path.suffix.lower() in PATH_SUFFIXES or (not path.is_absolute() and (cwd / path).exists()):
        full = path if path.is_absolute() else (cwd / path)
        return str(full.resolve())
    return value


def _load(kind: str, value: str) -> Any:
    if kind == "system":
        from suspension_lib import params

        return params.load(value)
    if kind in ("fork", "shock"):
        from suspension_lib.dampers import ForkDamperParams, ShockParams, load_damper_set

        return load_damper_set(value, ForkDamperParams if kind == "fork" else ShockParams)
    if kind in ("fork-physical", "shock-physical"):
        from suspension_lib.dampers import load_damper_set
        from suspension_lib.dampers.physical import PhysicalForkParams, PhysicalShockParams

        cls = PhysicalForkParams if kind == "fork-physical" else PhysicalShockParams
        return load_damper_set(value, cls)
    if kind == "spectrum":
        from suspension_lib.stochastic import spectra

        return spectra.load(value)
    raise ValueError(f"unknown set kind {kind!r}")


def check_inputs(
    chapter: Chapter, parameters: Mapping[str, Any], cwd: Path | None = None
) -> dict[str, Any]:
    """Resolve paths and load every set and alternative a chapter run will use.

    Parameters
    ----------
    chapter : Chapter
    parameters : mapping
        The notebook parameters given on the command line (already type-checked).
    cwd : Path, optional
        The caller's folder (default: the current one); relative file names are resolved
        against it, since the notebook's kernel runs in the output folder.

    Returns
    -------
    dict
        ``parameters`` with relative paths made absolute.

    Raises
    ------
    ParameterError
        A set that cannot be loaded, or an alternative the set does not have (naming the
        parameter to pass instead).

    Examples
    --------
    >>> from suspension_lib.reproduction import chapters
    >>> try:
    ...     check_inputs(chapters.get("ch4"), {"time_mass_alternative": "zzz"})
    ... except ParameterError as exc:
    ...     print(exc)  # doctest: +ELLIPSIS
    time_mass_alternative: set optt has no alternative 'zzz' for mass_kg (it has: text, optf); ...
    """
    cwd = Path.cwd() if cwd is None else cwd
    out = dict(parameters)
    effective = {**notebook_parameters(chapter), **out}
    loaded: dict[str, Any] = {}
    for name, kind in chapter.sets.items():
        value = effective.get(name)
        values = value if isinstance(value, list) else [value]
        resolved = []
        for item in values:
            if not isinstance(item, str) or not item:
                raise ParameterError(f"{name}: needs a set name or a file (got {item!r})")
            item = _resolve_path(item, cwd)
            try:
                loaded[f"{name}={item}"] = _load(kind, item)
            except ParameterError as exc:
                raise ParameterError(f"{name}: {exc}") from None
            resolved.append(item)
        if name in out:
            out[name] = resolved if isinstance(value, list) else resolved[0]
    for name, (set_param, key) in chapter.alternatives.items():
        labels = effective.get(name)
        labels = labels if isinstance(labels, list) else [labels]
        set_value = out.get(set_param, effective.get(set_param))
        pset = loaded.get(f"{set_param}={set_value}")
        if pset is None:
            continue
        known = [a.label for a in pset.alternatives.get(key, ())]
        for label in labels:
            if label and label not in known:
                raise ParameterError(
                    f"{name}: set {pset.name} has no alternative {label!r} for {key} "
                    f"(it has: {', '.join(known) or 'none'}); pass -p {name} "
                    + ("\"['']\"" if isinstance(effective.get(name), list) else "''")
                    + " to use the set's own value"
                )
    return out


def _sha256(path: str | Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _git_commit() -> dict[str, Any] | None:
    root = checkout_root()
    if root is None or not (root / ".git").exists():
        return None
    try:
        head = subprocess.run(
            ["git", "-C", str(root), "rev-parse", "HEAD"],
            capture_output=True,
            text=True,
            check=True,
            timeout=10,
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no"],
            capture_output=True,
            text=True,
            check=True,
            timeout=10,
        ).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return None
    return {"commit": head, "modified": bool(dirty)}


def _version() -> str:
    try:
        from importlib.metadata import version

        return version("suspension_lib")
    except Exception:  # noqa: BLE001 - not installed as a distribution
        import suspension_lib

        return suspension_lib.__version__


def run_record(chapter: Chapter, parameters: Mapping[str, Any]) -> dict[str, Any]:
    """What a chapter run used, for its results file (JSON-ready).

    Parameters
    ----------
    chapter : Chapter
    parameters : mapping
        The parameters given to the run (after :func:`check_inputs`).

    Returns
    -------
    dict
        ``parameters`` (every notebook parameter, defaults included), ``parameter_sets``
        (per set parameter: name, file, SHA-256 and every value with its unit),
        ``library_version``, ``git`` (commit and whether the tree was modified, or ``None``),
        ``source_sha256`` of the chapter, ``python`` and ``executed_at`` (UTC).

    Examples
    --------
    >>> from suspension_lib.reproduction import chapters
    >>> rec = run_record(chapters.get("ch7"), {})
    >>> rec["parameter_sets"]["param_set"]["stochastic"]["values"]["mass_kg"]["unit"]
    'kg'
    """
    effective = {**notebook_parameters(chapter), **dict(parameters)}
    effective.pop("results_path", None)
    sets: dict[str, Any] = {}
    for name, kind in chapter.sets.items():
        value = effective.get(name)
        entries: dict[str, Any] = {}
        for item in value if isinstance(value, list) else [value]:
            obj = _load(kind, item)
            path = getattr(obj, "source_path", None)
            if hasattr(obj, "rows"):  # system and damper sets: every value with its unit
                values = {r["key"]: {"value": r["value"], "unit": r["unit"]} for r in obj.rows()}
            else:
                values = {}
            entries[str(item)] = {
                "name": getattr(obj, "name", str(item)),
                "file": path,
                "sha256": _sha256(path) if path else None,
                "values": values,
            }
        sets[name] = entries
    return {
        "parameters": effective,
        "parameter_sets": sets,
        "library_version": _version(),
        "git": _git_commit(),
        "source_sha256": source_digest(chapter),
        "python": platform.python_version(),
        "executed_at": _dt.datetime.now(_dt.UTC).isoformat(timespec="seconds"),
    }


@dataclass(frozen=True)
class ComparisonRow:
    """One claim of a rerun beside the published claim with the same id.

    Examples
    --------
    >>> row = ComparisonRow("x", "a value", "m/s", 2.8, 3.0, "reproduced", "reproduced")
    >>> round(row.change, 3), row.status
    (0.2, 'changed')
    """

    id: str
    description: str
    unit: str
    published: float | bool | None
    rerun: float | bool | None
    published_verdict: str
    rerun_verdict: str

    @property
    def change(self) -> float | None:
        """``rerun − published`` for numbers, else ``None``."""
        a, b = self.published, self.rerun
        if isinstance(a, bool) or isinstance(b, bool) or a is None or b is None:
            return None
        return float(b) - float(a)

    @property
    def status(self) -> str:
        """``same``, ``changed``, ``added`` (only in the rerun) or ``removed``."""
        if self.published_verdict == "" and self.published is None:
            return "added"
        if self.rerun_verdict == "" and self.rerun is None:
            return "removed"
        same = self.published == self.rerun or (
            self.change is not None and math.isclose(self.change, 0.0, abs_tol=0.0)
        )
        return "same" if same and self.published_verdict == self.rerun_verdict else "changed"


@dataclass(frozen=True)
class Comparison:
    """A rerun's claims against the published ones (:func:`compare`).

    Examples
    --------
    >>> rows = (ComparisonRow("x", "", "", 1.0, 1.0, "reproduced", "reproduced"),)
    >>> Comparison("ch5", rows).counts()
    {'same': 1, 'changed': 0, 'added': 0, 'removed': 0}
    """

    chapter: str
    rows: tuple[ComparisonRow, ...]

    def counts(self) -> dict[str, int]:
        """How many rows are ``same``, ``changed``, ``added``, ``removed``."""
        out = dict.fromkeys(("same", "changed", "added", "removed"), 0)
        for row in self.rows:
            out[row.status] += 1
        return out

    def to_json_dict(self) -> dict[str, Any]:
        """JSON-ready rows (strict JSON: no NaN or Infinity)."""
        return {
            "chapter": self.chapter,
            "counts": self.counts(),
            "rows": [
                {
                    "id": r.id,
                    "unit": r.unit,
                    "published": r.published,
                    "rerun": r.rerun,
                    "change": r.change,
                    "published_verdict": r.published_verdict,
                    "rerun_verdict": r.rerun_verdict,
                    "status": r.status,
                }
                for r in self.rows
            ],
        }

    def to_text(self, only_changes: bool = False) -> str:
        """A plain table: id, published, rerun, change, verdicts."""

        def fmt(v: Any) -> str:
            if v is None:
                return "—"
            if isinstance(v, bool):
                return "yes" if v else "no"
            return f"{v:.6g}"

        lines = [f"{self.chapter}: " + ", ".join(f"{n} {k}" for k, n in self.counts().items())]
        width = max([len(r.id) for r in self.rows] + [5])
        lines.append(
            f"{'claim':<{width}}  {'published':>12}  {'rerun':>12}  {'change':>10}  verdict"
        )
        for r in self.rows:
            if only_changes and r.status == "same":
                continue
            change = "" if r.change is None else f"{r.change:+.3g}"
            verdict = r.rerun_verdict or "—"
            if r.published_verdict != r.rerun_verdict:
                verdict = f"{r.published_verdict or '—'} → {verdict}"
            lines.append(
                f"{r.id:<{width}}  {fmt(r.published):>12}  {fmt(r.rerun):>12}  {change:>10}  "
                f"{verdict}"
            )
        return "\n".join(lines)


def compare(rerun: str | Path, published: str | Path | None = None) -> Comparison:
    """Compare a rerun's results file with the published one of the same chapter.

    Parameters
    ----------
    rerun : str or Path
        A run folder (with ``results.json``) or a results file.
    published : str or Path, optional
        The published results file; default ``book/results/<chapter>.json`` of the checkout.

    Raises
    ------
    ParameterError
        When a file is missing or not a results file, or there is no published book to
        compare with (an installed wheel: pass ``published``).

    Examples
    --------
    >>> from suspension_lib._resources import book_dir
    >>> c = compare(book_dir() / "results" / "ch2.json")
    >>> c.counts()["changed"], c.counts()["same"] == len(c.rows)
    (0, True)
    """
    path = Path(rerun)
    if path.is_dir():
        path = path / "results.json"
    if not path.is_file():
        raise ParameterError(f"{rerun}: no results.json there (run `suspension run` first)")
    try:
        doc, claims = read_results(path)
    except (ValueError, TypeError, KeyError) as exc:
        raise ParameterError(f"{path}: not a results file ({exc})") from None
    chapter = str(doc.get("chapter", ""))
    if published is None:
        root = checkout_root()
        if root is None:
            raise ParameterError(
                "no published book here (an installed package); pass the published results "
                "file with --against"
            )
        published = root / "book" / "results" / f"{chapter}.json"
    if not Path(published).is_file():
        raise ParameterError(f"{published}: published results file not found")
    pub_doc, pub_claims = read_results(published)
    if pub_doc.get("chapter") != chapter:
        raise ParameterError(
            f"{published}: results of {pub_doc.get('chapter')}, the rerun is of {chapter}"
        )
    by_id = {c.id: c for c in pub_claims}
    rows = []
    seen = set()
    for c in claims:
        p = by_id.get(c.id)
        seen.add(c.id)
        rows.append(
            ComparisonRow(
                c.id,
                c.description,
                c.unit,
                None if p is None else p.reproduced,
                c.reproduced,
                "" if p is None else verdict(p),
                verdict(c),
            )
        )
    for p in pub_claims:
        if p.id not in seen:
            rows.append(
                ComparisonRow(p.id, p.description, p.unit, p.reproduced, None, verdict(p), "")
            )
    return Comparison(chapter, tuple(rows))


def dumps_strict(document: Any) -> str:
    """JSON text with no NaN or Infinity (``ValueError`` if there is one).

    Examples
    --------
    >>> print(dumps_strict({"a": 1.5}))
    {
     "a": 1.5
    }
    >>> dumps_strict({"a": float("inf")})
    Traceback (most recent call last):
        ...
    ValueError: Out of range float values are not JSON compliant: inf
    """
    return json.dumps(document, indent=1, allow_nan=False)
