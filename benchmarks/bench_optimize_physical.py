"""Benchmark of the physical model's frequency-domain search: accelerated steady states.

Usage::

    .venv/bin/python benchmarks/bench_optimize_physical.py [--repeats 3] [--max-nfev 1500]
                                                           [--json PATH]

Times ``suspension optimize frequency optf --model physical`` as the command runs it (its
default ``--vars``, Hooke-Jeeves + random search from all factors 1.0, seed 0, a total budget
of ``--max-nfev`` evaluations, sequential polling), round-robin, ``--repeats`` runs each after a
warm-up, with the thesis's period-by-period settling (``listing``, the baseline) and with the
accelerated steady states (``accelerated``, the command's default since issue #15, and chapter
8's since its parameter ``accelerate_physical_uf``). It prints the medians, their ratio, both
optima (the accelerated one also re-evaluated with the baseline's settling, so that both are
judged by the same numerics) and the periods per steady-state case of the first run of each
(as ``bench_optimize.py``).
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_optimize import RELATIVE_TOLERANCE, describe, distribution  # noqa: E402

from suspension_lib import params  # noqa: E402
from suspension_lib.cli.optimize import DEFAULT_VARS  # noqa: E402
from suspension_lib.design.problem import chapter6_problem  # noqa: E402
from suspension_lib.design.search import optimize_design  # noqa: E402
from suspension_lib.model import _engine as engine  # noqa: E402
from suspension_lib.model import harmonic  # noqa: E402
from suspension_lib.performance import indices  # noqa: E402

CONFIGS = {"listing": False, "accelerated": True}
"""Name → accelerate."""


class PhysicalPeriodRecorder:
    """Wraps :func:`harmonic.physical_run_grid`, as U_f calls it (``indices``), to collect the
    periods of every case."""

    def __init__(self) -> None:
        self.periods: list[np.ndarray] = []
        self._run = indices.physical_run_grid

    def __enter__(self) -> PhysicalPeriodRecorder:
        def recording(*args, **kwargs):
            out, seconds, sag = self._run(*args, **kwargs)
            self.periods.append(out[:, engine.POUT_PERIODS].copy())
            return out, seconds, sag

        indices.physical_run_grid = recording
        return self

    def __exit__(self, *exc: object) -> None:
        indices.physical_run_grid = self._run


def problem_of(base, accelerate: bool):
    return chapter6_problem(
        base, "frequency", variables=DEFAULT_VARS, model="physical", accelerate=accelerate
    )


def search(base, accelerate: bool, max_nfev: int):
    return optimize_design(
        problem_of(base, accelerate), seed=0, max_nfev=max_nfev, max_total_nfev=max_nfev
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--max-nfev", type=int, default=1500, help="the command's default budget")
    ap.add_argument("--json", type=Path)
    args = ap.parse_args()
    base = params.load("optf").system
    max_periods = int(harmonic.DEFAULT_NUMERICS["max_periods"])
    for acc in CONFIGS.values():  # warm-up: compile
        search(base, acc, 10)
    runs: dict[str, list[float]] = {c: [] for c in CONFIGS}
    optima, periods = {}, {}
    for r in range(args.repeats):
        for name, acc in CONFIGS.items():
            if r == 0:
                with PhysicalPeriodRecorder() as rec:
                    opt = search(base, acc, args.max_nfev)
                periods[name] = np.concatenate(rec.periods)
            else:
                opt = search(base, acc, args.max_nfev)
            runs[name].append(opt.seconds)
            optima[name] = opt
    medians = {c: statistics.median(runs[c]) for c in CONFIGS}
    baseline = problem_of(base, False)
    u_base = optima["listing"].objective_final
    rows = {"max_nfev": args.max_nfev, "repeats": args.repeats}
    print(f"physical model, U_f over {', '.join(DEFAULT_VARS)}: {args.max_nfev} evaluations at "
          f"most, medians of {args.repeats} runs")  # fmt: skip
    for name, opt in optima.items():
        u_listing = float(baseline.objective(np.array([opt.factors[v] for v in DEFAULT_VARS])))
        same = bool(u_listing <= u_base * (1.0 + RELATIVE_TOLERANCE))
        rows[name] = {
            "seconds_median": medians[name],
            "ratio_listing_over_this": medians["listing"] / medians[name],
            "runs_s": runs[name],
            "evaluations": opt.nfev,
            "objective_final": opt.objective_final,
            "objective_final_listing_numerics": u_listing,
            "same_or_better_listing_numerics": same,
            "factors": opt.factors,
            "periods": distribution(periods[name], max_periods),
        }
        print(
            f"  {name}: {medians[name]:.2f} s ({medians['listing'] / medians[name]:.2f}x), "
            f"U_f {opt.objective_final:.6g} (listing settling {u_listing:.6g}; "
            f"{'same or better' if same else 'WORSE'} than the baseline within "
            f"{RELATIVE_TOLERANCE:g}), {opt.nfev} evaluations"
        )
    for name in CONFIGS:
        print(describe(f"periods, {name}", rows[name]["periods"], max_periods))
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1) + "\n")


if __name__ == "__main__":
    main()
