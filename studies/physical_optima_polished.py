"""Study: do chapter 8's physical-model optima become robust when the searches are polished?
(issue 13)

``studies/physical_optima.py`` found U_f robust but U_t (spread 25.5 %) and the stochastic
problem (16.8 %) not, and a local probe found feasible better designs next to most ends: the
pattern search stalls on active constraints (travel, sag band). This study takes the five
seeds' recorded end points (``studies/results/physical_optima.json``), checks that the
current library reproduces their objectives, and polishes each with
``design.search.polished_optimum`` (random probes in a shrinking neighbourhood, the bounded
pattern search restarted from every better design) with ``--max-nfev`` new evaluations per
end, in the same design box. The problems and the box are those of ``physical_optima.py``
(imported, not copied).

The result (``studies/results/physical_optima_polished.json``, strict JSON) holds the date,
the git commit, the budgets, the seeds, each seed's polished objective, factors, feasibility
and active bounds next to its recorded one, the spreads before and after, and the distinct
minima. It is written after each problem; ``"partial": true`` until every requested problem
has finished.

Usage::

    nice python studies/physical_optima_polished.py [--max-nfev 800]
        [--json studies/results/physical_optima_polished.json] [--only time stochastic]
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import physical_optima  # noqa: E402  (the recorded study's setup, beside this script)

from suspension_lib.design import search  # noqa: E402

RECORDED = Path(__file__).resolve().parent / "results" / "physical_optima.json"
ORDER = ("time", "stochastic", "frequency")


def main(argv: list[str] | None = None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--max-nfev", type=int, default=800, help="new evaluations per end, in all")
    ap.add_argument("--probe-points", type=int, default=30)
    ap.add_argument("--half-width-fraction", type=float, default=0.05)
    ap.add_argument("--only", nargs="*", default=None, help="problems to run (default: all)")
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args(argv)
    recorded = json.loads(RECORDED.read_text())
    bounds = tuple(recorded["bounds"])
    out: dict = {
        "study": "physical_optima_polished",
        "date": datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d %H:%M UTC"),
        "git_commit": physical_optima.git("rev-parse", "HEAD"),
        "git_dirty": bool(
            physical_optima.git("status", "--porcelain", "--", "suspension_lib", "studies")
        ),
        "machine": {
            "python": platform.python_version(),
            "cpu_count": os.cpu_count(),
            "numba_threads": os.environ.get("NUMBA_NUM_THREADS"),
        },
        "recorded_study": {
            "file": "studies/results/physical_optima.json",
            "date": recorded["date"],
            "git_commit": recorded["git_commit"],
            "budget": recorded["budget"],
        },
        "bounds": list(bounds),
        "seeds": recorded["seeds"],
        "budget": {
            "method": "polished_optimum",
            "max_nfev_per_end": args.max_nfev,
            "probe_points": args.probe_points,
            "half_width_fraction": args.half_width_fraction,
            "polish_seed": "100 + seed",
        },
        "robust_spread_percent": recorded["robust_spread_percent"],
        "partial": True,
        "problems": {},
    }
    problems = physical_optima.problems()
    todo = [d for d in ORDER if not args.only or d in args.only]

    def write() -> None:
        if args.json is not None:
            args.json.parent.mkdir(parents=True, exist_ok=True)
            args.json.write_text(json.dumps(out, indent=1, allow_nan=False) + "\n")

    for dom in todo:
        problem = problems[dom]
        variables = tuple(problem.variables)
        t0 = time.perf_counter()
        runs, optima = [], []
        for run in recorded["problems"][dom]["runs"]:
            seed = run["seed"]
            x_end = [run["factors"][f] for f in variables]
            reproduced = problem.objective(x_end)
            pol = search.polished_optimum(
                problem,
                run["factors"],
                bounds=bounds,
                seed=100 + seed,
                max_nfev=args.max_nfev,
                probe_points=args.probe_points,
                half_width_fraction=args.half_width_fraction,
            )
            optima.append(pol)
            record = physical_optima.optimum_record(pol, variables, bounds)
            record.pop("objective_initial")
            runs.append(
                {
                    "seed": seed,
                    "recorded_objective": run["objective"],
                    "recorded_objective_reproduced": physical_optima.finite(reproduced),
                    "recorded_active_bounds": run["active_bounds"],
                    **record,
                    "improvement_percent": physical_optima.finite(
                        100.0 * (reproduced - pol.objective_final) / abs(reproduced)
                    ),
                    "accepted_objectives": [physical_optima.finite(u) for u in pol.history],
                }
            )
            print(
                f"{dom} seed {seed}: {reproduced:.5g} -> {pol.objective_final:.5g} "
                f"({pol.nfev} evaluations, {pol.seconds:.0f} s, feasible {pol.feasible})",
                flush=True,
            )
        starts = search.RandomStarts([r["seed"] for r in runs], [{} for _ in runs], optima)
        spread = starts.spread_percent()
        out["problems"][dom] = {
            "variables": list(variables),
            "runs": runs,
            "spread_percent_recorded": recorded["problems"][dom]["spread_percent"],
            "spread_percent": physical_optima.finite(spread),
            "feasible_runs": sum(o.feasible for o in optima),
            "robust": bool(
                spread <= out["robust_spread_percent"] and all(o.feasible for o in optima)
            ),
            "minima": physical_optima.minima_records(starts, variables),
            "best": {
                "seed": starts.seeds[starts.optima.index(starts.best)],
                "objective": starts.best.objective_final,
                "factors": {f: starts.best.factors[f] for f in variables},
                "active_bounds": search.active_bounds(starts.best.factors, variables, bounds),
                "parts": {
                    k: physical_optima.finite(float(v)) for k, v in starts.best.parts.items()
                },
            },
            "seconds": round(time.perf_counter() - t0, 1),
        }
        out["partial"] = len(out["problems"]) < len(todo)
        print(
            f"{dom}: spread {recorded['problems'][dom]['spread_percent']:.2f} % -> "
            f"{spread:.2f} %, best {starts.best.objective_final:.5g}, "
            f"{time.perf_counter() - t0:.0f} s",
            flush=True,
        )
        write()
    write()
    return out


if __name__ == "__main__":
    main()
