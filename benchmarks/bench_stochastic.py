"""Benchmark of chapter 7's stochastic linearization: the damping laws' plain-float path.

Usage::

    .venv/bin/python benchmarks/bench_stochastic.py [--repeats 5] [--max-nfev 300] [--json PATH]

Times, round-robin, ``--repeats`` runs each after a warm-up, two workloads of chapter 7 on the
``stochastic`` set and the field RECONSTRUCTION spectrum:

- ``linearize``: :func:`~suspension_lib.stochastic.linearization.linearize_all` of every
  nonlinearity case (the six methods; Tables 7.1/7.2);
- ``optimize``: Table 7.4's five-factor DHLFM optimization (Hooke-Jeeves + random search,
  ``--max-nfev`` evaluations per pattern search; chapter 7 runs it with 1500).

Each with the damping laws' plain-float path (``float``, the library since issue #15) and with
the array path for every call (``array``, the baseline: the laws as they were, NumPy scalars
under ``errstate`` per call; the path is switched off by patching ``linearization._plain``).
It prints the medians, their ratio, and whether both paths gave bit-identical results.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from suspension_lib import params
from suspension_lib.stochastic import linearization, spectra
from suspension_lib.stochastic import problem as stochastic_problem

PATHS = ("array", "float")


@contextmanager
def damping_path(name: str):
    """The damping laws' path: ``float`` (the library's) or ``array`` (every call as arrays)."""
    plain = linearization._plain
    if name == "array":
        linearization._plain = lambda a, b: False
    try:
        yield
    finally:
        linearization._plain = plain


def workloads(max_nfev: int) -> dict:
    system = params.load("stochastic").system
    field = spectra.load("field")

    def linearize():
        out = [linearization.linearize_all(system, field, case) for case in linearization.CASES]
        return np.concatenate(
            [np.concatenate([r.ms_acceleration, r.equivalent_damping_N_s_per_m])
             for res in out for r in res.values()]
        )  # fmt: skip

    def optimize():
        o = stochastic_problem.optimize(
            system, stochastic_problem.TABLE_7_4_VARIABLES, field, weight_D=1.0, seed=0,
            max_nfev=max_nfev,
        )  # fmt: skip
        return np.array([*o.factors.values(), o.nfev, *o.optimal_response.ms_acceleration])

    return {"linearize": linearize, "optimize": optimize}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--max-nfev", type=int, default=300)
    parser.add_argument("--json", type=Path, default=None)
    args = parser.parse_args(argv)
    loads = workloads(args.max_nfev)
    times = {(w, p): [] for w in loads for p in PATHS}
    results = {}
    for w, fn in loads.items():
        for p in PATHS:  # warm-up, and the results compared
            with damping_path(p):
                results[(w, p)] = fn()
    for _ in range(args.repeats):
        for w, fn in loads.items():
            for p in PATHS:
                with damping_path(p):
                    t0 = time.perf_counter()
                    fn()
                    times[(w, p)].append(time.perf_counter() - t0)
    report = {"repeats": args.repeats, "max_nfev": args.max_nfev, "workloads": {}}
    for w in loads:
        med = {p: statistics.median(times[(w, p)]) for p in PATHS}
        same = bool(np.array_equal(results[(w, "array")], results[(w, "float")], equal_nan=True))
        report["workloads"][w] = {
            "median_s": med,
            "ratio": med["array"] / med["float"],
            "bit_identical": same,
        }
        print(
            f"{w:<10} array (baseline) {med['array']:.3f} s, float {med['float']:.3f} s: "
            f"{med['array'] / med['float']:.1f}x; results bit-identical: {same}"
        )
    if args.json is not None:
        args.json.write_text(json.dumps(report, indent=2) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
