"""The recorded benchmark results (``benchmarks/results/``) and study results
(``studies/results/``) that the book quotes."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from suspension_lib._resources import benchmark_results_dir, checkout_root


def recorded(name: str) -> Path | None:
    """Path of a recorded benchmark result file, or ``None`` when it is not there.

    Outside a source checkout (an installed wheel) there are no recorded results.

    Parameters
    ----------
    name : str
        File name in ``benchmarks/results/`` (``"engine.json"``).

    Examples
    --------
    >>> from suspension_lib.reproduction.benchmarks import recorded
    >>> recorded("no-such-benchmark.json") is None
    True
    """
    folder = benchmark_results_dir()
    if folder is None:
        return None
    path = folder / name
    return path if path.is_file() else None


def recorded_study(name: str) -> dict[str, Any] | None:
    """A recorded study result (``studies/results/NAME``, strict JSON) as a dict, or ``None``
    when it is not there (e.g. outside a source checkout).

    The studies are scripts in ``studies/`` run offline with budgets too large for the book
    (``studies/physical_optima.py``); their results record the budgets, the seeds, the git
    commit and the date, which the chapter quoting them shows.

    Parameters
    ----------
    name : str
        File name in ``studies/results/`` (``"physical_optima.json"``).

    Examples
    --------
    >>> from suspension_lib.reproduction.benchmarks import recorded_study
    >>> recorded_study("no-such-study.json") is None
    True
    """
    root = checkout_root()
    if root is None:
        return None
    path = root / "studies" / "results" / name
    return json.loads(path.read_text()) if path.is_file() else None
