"""Same-run timing of workloads on several paths (a baseline and the library's), round-robin.

Used by the benchmarks that compare a path of the library with the one it replaced: every
(workload, path) runs once as a warm-up (its result kept, for the bit-identity check), then
``repeats`` rounds time each in turn, so that the machine's drift falls on all paths alike.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable, Mapping, Sequence
from typing import Any


def round_robin(
    loads: Mapping[str, Callable[[], Any]],
    paths: Sequence[str],
    path_context: Callable[[str], Any],
    repeats: int,
) -> tuple[dict[tuple[str, str], Any], dict[str, dict[str, float]]]:
    """Results of the warm-up runs by (workload, path), and the median seconds by workload and
    path; ``path_context(path)`` is a context manager that switches the library to a path."""
    results = {}
    times: dict[tuple[str, str], list[float]] = {(w, p): [] for w in loads for p in paths}
    for w, fn in loads.items():
        for p in paths:
            with path_context(p):
                results[(w, p)] = fn()
    for _ in range(repeats):
        for w, fn in loads.items():
            for p in paths:
                with path_context(p):
                    t0 = time.perf_counter()
                    fn()
                    times[(w, p)].append(time.perf_counter() - t0)
    medians = {w: {p: statistics.median(times[(w, p)]) for p in paths} for w in loads}
    return results, medians
