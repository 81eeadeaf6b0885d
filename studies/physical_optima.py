"""Study: are chapter 8's physical-model optima robust at a large budget? (issue 13, item 3)

The chapter's own robustness check (five seeded random starts, 150 evaluations each) must run
in the book's few minutes; this study repeats it offline with a large budget per start, in the
engineer's design box (every factor in ``design.search.PLAUSIBLE_FACTOR_RANGE`` as hard bounds
of the search), for the chapter's three physical problems: U_f (eq. 6.1, optf), U_t (eq. 6.3,
optt with the text's mass) and the stochastic Table 7.4 problem (D = 1). Each seed draws its
start uniformly in the chapter's start box and runs the thesis's search (Hooke-Jeeves with the
random search around its optimum, ``method="seek"``) with ``--max-nfev`` evaluations in all;
a differential-evolution run in the design box is the global cross-check. Around the end of
each start, a local probe (seeded random designs within ±5 % of each factor) tells a local
minimum (no feasible better point) from a stall of the pattern search.

The result (``studies/results/physical_optima.json``, strict JSON) holds the budgets, the seeds,
each seed's final objective, factors, feasibility and active bounds, the spread of the final
objectives, the distinct minima found, the git commit and the date. Chapter 8 loads it with
``suspension_lib.reproduction.benchmarks.recorded_study``.

Usage::

    nice python studies/physical_optima.py [--max-nfev 1500]
        [--json studies/results/physical_optima.json]
"""

from __future__ import annotations

import argparse
import datetime
import json
import math
import os
import platform
import subprocess
import time
from pathlib import Path

import numpy as np

import suspension_lib.design.hooke_jeeves as hooke_jeeves
from suspension_lib import design, params
from suspension_lib.design import chapter6_problem, search
from suspension_lib.stochastic import problem as stochastic_problem

#: The chapter's start box of the random starts (ch8 parameter ``start_box``).
START_BOX = {
    "T": (0.5, 2.0),
    "Thyd": (0.5, 2.0),
    "k": (0.5, 2.0),
    "Fseal": (0.5, 2.0),
    "V0": (0.9, 2.0),
    "P0": (0.5, 2.0),
}
SEEDS = (0, 1, 2, 3, 4)
#: The local probe around each end: random points, relative half-width of their box.
PROBE_POINTS = 60
PROBE_HALF_WIDTH = 0.05


def problems() -> dict[str, design.DesignProblem]:
    """The chapter's three physical problems (as chapter 8 builds them)."""
    tset = params.load("optt").with_alternative("mass_kg", "text")
    return {
        # U_f with the accelerated steady states, as chapter 8 (accelerate_physical_uf)
        "frequency": chapter6_problem(
            params.load("optf").system, "frequency", model="physical", accelerate=True
        ),
        "time": chapter6_problem(tset.system, "time", model="physical"),
        "stochastic": stochastic_problem.StochasticProblem(
            params.load("stochastic").system,
            variables=stochastic_problem.TABLE_7_4_VARIABLES,
            weight_D=1.0,
            model="physical",
        ),
    }


def finite(value: object) -> object:
    """Strict JSON: non-finite floats become ``None``."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def local_probe(
    problem: design.DesignProblem, opt: design.DesignOptimum, bounds, seed: int
) -> dict:
    """Is the end of a search a local minimum or a stall? ``PROBE_POINTS`` seeded random
    designs within ±``PROBE_HALF_WIDTH`` (relative) of each factor of the end, in the design
    box: how many are feasible and better than the end, and the best of those."""
    names = list(problem.variables)
    x = np.array([opt.factors[f] for f in names])
    u_end = problem.objective(x)
    better: list[float] = []

    def feasible_objective(point: np.ndarray) -> float:
        if not problem.feasible(point):
            return np.inf
        u = problem.objective(point)
        if u < u_end and not np.array_equal(point, x):
            better.append(u)
        return u

    probe = hooke_jeeves.random_search(
        feasible_objective,
        x,
        PROBE_HALF_WIDTH * x,
        n_shots=1,
        n_tests=PROBE_POINTS,
        seed=seed,
        lower=bounds[0],
        upper=bounds[1],
    )
    return {
        "points": PROBE_POINTS,
        "half_width_fraction": PROBE_HALF_WIDTH,
        "better_points": len(better),
        "best_objective": finite(float(probe.fun)),
        "improvement_percent": finite(float(100.0 * (u_end - probe.fun) / abs(u_end))),
    }


def optimum_record(opt: design.DesignOptimum, variables: tuple[str, ...], bounds) -> dict:
    return {
        "objective_initial": finite(opt.objective_initial),
        "objective": finite(opt.objective_final),
        "factors": {f: opt.factors[f] for f in variables},
        "feasible": opt.feasible,
        "active_bounds": search.active_bounds(opt.factors, variables, bounds),
        "nfev": opt.nfev,
        "seconds": round(opt.seconds, 2),
        "parts": {k: finite(float(v)) for k, v in opt.parts.items()},
    }


def git(*args: str) -> str:
    root = Path(__file__).resolve().parents[1]
    return subprocess.run(["git", *args], cwd=root, capture_output=True, text=True).stdout.strip()


def minima_records(starts, variables) -> list[dict]:
    """The distinct minima of a set of random-start optima, as JSON records."""
    return [
        {
            "objective": m["objective"],
            "factors": {f: m["factors"][f] for f in variables},
            "seeds": m["seeds"],
            "factor_range": {f: list(m["factor_range"][f]) for f in variables},
        }
        for m in starts.distinct_minima()
    ]


def main(argv: list[str] | None = None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--max-nfev", type=int, default=1500, help="evaluations per start, in all")
    ap.add_argument(
        "--final-step-fraction",
        type=float,
        default=0.01,
        help="final step of the pattern search as a fraction of the range (OPTF's G = 0.01)",
    )
    ap.add_argument("--de-maxiter", type=int, default=30)
    ap.add_argument("--de-popsize", type=int, default=8)
    ap.add_argument("--only", nargs="*", default=None, help="problems to run (default: all)")
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args(argv)
    bounds = search.PLAUSIBLE_FACTOR_RANGE
    out: dict = {
        "study": "physical_optima",
        "date": datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d %H:%M UTC"),
        "git_commit": git("rev-parse", "HEAD"),
        "git_dirty": bool(git("status", "--porcelain", "--", "suspension_lib", "studies")),
        "machine": {
            "python": platform.python_version(),
            "cpu_count": os.cpu_count(),
            "numba_threads": os.environ.get("NUMBA_NUM_THREADS"),
        },
        "bounds": list(bounds),
        "start_box": {f: list(b) for f, b in START_BOX.items()},
        "seeds": list(SEEDS),
        "budget": {
            "method": "seek",
            "max_nfev_per_start": args.max_nfev,
            "final_step_fraction": args.final_step_fraction,
            "de_maxiter": args.de_maxiter,
            "de_popsize": args.de_popsize,
        },
        "robust_spread_percent": 2.0,
        "problems": {},
    }
    for dom, problem in problems().items():
        if args.only and dom not in args.only:
            continue
        variables = tuple(problem.variables)
        t0 = time.perf_counter()
        starts = search.random_start_optima(
            problem,
            {f: START_BOX[f] for f in variables},
            seeds=SEEDS,
            method="seek",
            max_nfev=args.max_nfev,
            max_total_nfev=args.max_nfev,
            bounds=bounds,
            final_step_fraction=args.final_step_fraction,
        )
        de = design.differential_evolution_check(
            problem,
            {
                f: (
                    max(bounds[0], problem.v0_factor_min)
                    if f == "V0" and problem.v0_floor
                    else bounds[0],
                    bounds[1],
                )
                for f in variables
            },
            seed=0,
            maxiter=args.de_maxiter,
            popsize=args.de_popsize,
        )
        feasible = [o for o in starts.optima if o.feasible]
        spread = starts.spread_percent()
        out["problems"][dom] = {
            "variables": list(variables),
            "runs": [
                {
                    "seed": s,
                    "start": st,
                    **optimum_record(o, variables, bounds),
                    "local_probe": local_probe(problem, o, bounds, seed=100 + s),
                }
                for s, st, o in zip(starts.seeds, starts.starts, starts.optima, strict=True)
            ],
            "spread_percent": finite(spread),
            "feasible_runs": len(feasible),
            "robust": bool(spread <= out["robust_spread_percent"] and len(feasible) == len(SEEDS)),
            "minima": minima_records(starts, variables),
            "differential_evolution": optimum_record(de, variables, bounds),
            "seconds": round(time.perf_counter() - t0, 1),
        }
        print(
            f"{dom}: "
            + ", ".join(f"{u:.4g}" for u in starts.objectives)
            + f" (spread {spread:.2f} %), DE {de.objective_final:.4g} feasible {de.feasible}, "
            f"{time.perf_counter() - t0:.0f} s",
            flush=True,
        )
    if args.json is not None:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(out, indent=1, allow_nan=False) + "\n")
    return out


if __name__ == "__main__":
    main()
