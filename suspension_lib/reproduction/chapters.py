"""The book's chapters: one source notebook per thesis chapter."""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from suspension_lib._resources import data_dir, notebooks_dir


@dataclass(frozen=True)
class Chapter:
    """One chapter of the book.

    Attributes
    ----------
    key : str
        Short id used by the CLI and the results files (``"ch2"``).
    stem : str
        File name of the notebook without suffix (``"ch2_models"``).
    title : str
        Title shown on the scorecard.
    thesis_chapter : int
        Number of the thesis chapter reproduced.
    data : tuple of str
        Files or folders under ``data/`` whose content the chapter's results depend on
        (part of the staleness check of the published notebook).
    sets : dict of str to str
        Notebook parameters that name a parameter set, and its kind (``"system"``,
        ``"fork"``, ``"shock"``, ``"fork-physical"``, ``"shock-physical"``, ``"spectrum"``):
        ``suspension run`` loads each before it starts a kernel, so a bad name or file is one
        line and nothing runs.
    alternatives : dict of str to (str, str)
        Notebook parameters that name an alternative (``""``: none), with the parameter of
        the set it applies to and the key: ``{"time_mass_alternative": ("time_set",
        "mass_kg")}``. A set that lacks the alternative is refused before the run.

    Examples
    --------
    >>> from suspension_lib.reproduction import chapters
    >>> ch = chapters.get("ch4")
    >>> ch.stem, ch.thesis_chapter, ch.source.name, ch.available
    ('ch4_system', 4, 'ch4_system.ipynb', True)
    """

    key: str
    stem: str
    title: str
    thesis_chapter: int
    data: tuple[str, ...] = ("params", "thesis")
    sets: dict[str, str] = field(default_factory=dict, compare=False)
    alternatives: dict[str, tuple[str, str]] = field(default_factory=dict, compare=False)

    @property
    def source(self) -> Path:
        """The source notebook in ``notebooks/``."""
        return notebooks_dir() / f"{self.stem}.ipynb"

    @property
    def available(self) -> bool:
        """``True`` once the chapter's source notebook exists."""
        return self.source.is_file()


def source_digest(chapter: Chapter) -> str:
    """SHA-256 of what a chapter's published outputs depend on besides the library.

    The chapter's source notebook cells (sources only) and the data files it declares
    (:attr:`Chapter.data`: parameter sets, thesis tables, procedures, spectra, ...).

    Examples
    --------
    >>> from suspension_lib.reproduction import chapters
    >>> digest = chapters.source_digest(chapters.get("ch2"))
    >>> len(digest), digest == chapters.source_digest(chapters.get("ch2"))
    (64, True)
    """
    h = hashlib.sha256()
    nb = json.loads(chapter.source.read_text(encoding="utf-8"))
    for cell in nb["cells"]:
        h.update(cell["cell_type"].encode())
        h.update("".join(cell["source"]).encode())
    files = []
    for entry in chapter.data:
        root = data_dir() / entry
        files += [root] if root.is_file() else [p for p in root.rglob("*") if p.is_file()]
    for path in sorted(files):
        h.update(str(path.relative_to(data_dir())).encode())
        h.update(path.read_bytes())
    return h.hexdigest()


def notebook_parameters(chapter: Chapter) -> dict[str, Any]:
    """The chapter's parameters (the cell tagged ``parameters``): name → default value.

    The cell's top-level assignments, read with :mod:`ast`: a literal default as its value,
    any other as its source text. The same as ``papermill.inspect_notebook`` gives for every
    chapter (``tests/test_runs.py`` checks it), without importing papermill (0.45 s of every
    ``suspension run`` before its input is checked).

    Examples
    --------
    >>> from suspension_lib.reproduction import chapters
    >>> defaults = chapters.notebook_parameters(chapters.get("ch2"))
    >>> defaults["param_sets"], defaults["travel_max_mm"]
    (['optf', 'optt', 'stochastic', 'existing_design'], 330.0)
    """
    import ast

    nb = json.loads(chapter.source.read_text(encoding="utf-8"))
    cells = [c for c in nb["cells"] if "parameters" in c.get("metadata", {}).get("tags", [])]
    out: dict[str, Any] = {}
    if not cells:
        return out
    source = "".join(cells[0]["source"])
    for node in ast.parse(source).body:
        if isinstance(node, ast.Assign) and len(node.targets) == 1:
            target, value = node.targets[0], node.value
        elif isinstance(node, ast.AnnAssign) and node.value is not None:
            target, value = node.target, node.value
        else:
            continue
        if not isinstance(target, ast.Name):
            continue
        try:
            out[target.id] = ast.literal_eval(value)
        except ValueError:
            out[target.id] = ast.get_source_segment(source, value)
    return out


_TIME_MASS = {"time_mass_alternative": ("time_set", "mass_kg")}

CHAPTERS: tuple[Chapter, ...] = (
    Chapter(
        "ch2",
        "ch2_models",
        "Models and parameters",
        2,
        ("params", "thesis", "reconciliation.yaml"),
        sets={"param_sets": "system"},
    ),
    Chapter(
        "ch3",
        "ch3_dampers",
        "Damper models",
        3,
        ("dampers", "thesis"),
        sets={
            "fork_set": "fork",
            "shock_set": "shock",
            "fork_physical_set": "fork-physical",
            "shock_physical_set": "shock-physical",
        },
    ),
    Chapter(
        "ch4",
        "ch4_system",
        "System model and validation",
        4,
        ("params", "procedures", "thesis"),
        sets={"frequency_set": "system", "time_set": "system"},
        alternatives=_TIME_MASS,
    ),
    Chapter(
        "ch5",
        "ch5_indices",
        "Performance indices",
        5,
        ("params", "procedures", "thesis"),
        sets={"frequency_set": "system", "time_set": "system"},
        alternatives={
            "frequency_mrt_alternative": ("frequency_set", "air_gas_constant_J"),
            "time_mass_alternatives": ("time_set", "mass_kg"),
        },
    ),
    Chapter(
        "ch6",
        "ch6_optimization",
        "Optimization",
        6,
        ("params", "procedures", "thesis"),
        sets={"frequency_set": "system", "time_set": "system"},
        alternatives=_TIME_MASS,
    ),
    Chapter(
        "ch7",
        "ch7_stochastic",
        "Stochastic linearization",
        7,
        ("params", "spectra", "thesis"),
        sets={"param_set": "system"},
    ),
    Chapter(
        "ch8",
        "ch8_physical",
        "Beyond the listing: a physical model",
        8,
        ("params", "physical", "procedures", "spectra", "thesis"),
        sets={"frequency_set": "system", "time_set": "system", "stochastic_set": "system"},
        alternatives=_TIME_MASS,
    ),
)
"""Every chapter of the book, built or pending, in reading order."""


def get(name: str) -> Chapter:
    """Find a chapter by key (``ch2``), stem (``ch2_models``) or thesis number (``2``).

    Raises
    ------
    KeyError
        With the list of valid chapter keys.

    Examples
    --------
    >>> from suspension_lib.reproduction import chapters
    >>> chapters.get("5").key, chapters.get("ch6_optimization").key
    ('ch5', 'ch6')
    >>> chapters.get("ch9")
    Traceback (most recent call last):
        ...
    KeyError: 'ch9: unknown chapter; chapters: ch2, ch3, ch4, ch5, ch6, ch7, ch8'
    """
    for chapter in CHAPTERS:
        if name in (chapter.key, chapter.stem, str(chapter.thesis_chapter)):
            return chapter
    raise KeyError(
        f"{name}: unknown chapter; chapters: "
        + ", ".join(f"{c.key}{'' if c.available else ' (pending)'}" for c in CHAPTERS)
    )


def available() -> list[Chapter]:
    """The chapters whose source notebook exists.

    Examples
    --------
    >>> from suspension_lib.reproduction import chapters
    >>> [c.key for c in chapters.available()]
    ['ch2', 'ch3', 'ch4', 'ch5', 'ch6', 'ch7', 'ch8']
    """
    return [c for c in CHAPTERS if c.available]
