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


def optimize_summary(result: dict[str, Any]) -> list[str]:
    """Lines that state a recorded ``benchmarks/bench_optimize.py`` result (``optimize.json``):
    each configuration's median, its ratio to the baseline and its optimum, then the goal.

    Parameters
    ----------
    result : dict
        The benchmark's JSON.

    Examples
    --------
    >>> b = {"max_nfev": 10, "repeats": 1, "target_s": 5.0, "target_met": True,
    ...      "baseline": "a", "default": "b",
    ...      "a": {"seconds_median": 20.0, "ratio_baseline_over_this": 1.0, "objective_final": 2.0,
    ...            "objective_final_listing_numerics": 2.0},
    ...      "b": {"seconds_median": 2.0, "ratio_baseline_over_this": 10.0, "objective_final": 1.9,
    ...            "objective_final_listing_numerics": 1.9}}
    >>> for line in optimize_summary(b):
    ...     print(line)
    optimization (10 evaluations at most, medians of 1 runs):
      a (baseline): 20.0 s, U_f 2 (listing settling 2)
      b (default): 2.0 s, 10.0x faster, U_f 1.9 (listing settling 1.9)
      goal: the default in <= 5 s with the baseline's optimum or better: met
    """
    lines = [
        f"optimization ({result['max_nfev']} evaluations at most, medians of "
        f"{result['repeats']} runs):"
    ]
    configs = [k for k, v in result.items() if isinstance(v, dict) and "seconds_median" in v]
    for name in configs:
        c = result[name]
        role = {result["baseline"]: " (baseline)", result["default"]: " (default)"}.get(name, "")
        ratio = f", {c['ratio_baseline_over_this']:.1f}x faster"
        if name == result["baseline"]:
            ratio = ""
        lines.append(
            f"  {name}{role}: {c['seconds_median']:.1f} s{ratio}, U_f {c['objective_final']:.4g} "
            f"(listing settling {c['objective_final_listing_numerics']:.4g})"
        )
    lines.append(
        f"  goal: the default in <= {result['target_s']:.0f} s with the baseline's optimum or "
        f"better: {'met' if result['target_met'] else 'missed'}"
    )
    return lines
