"""Benchmark of the chapter 6 optimization: the 5-variable frequency-domain search.

Usage::

    .venv/bin/python benchmarks/bench_optimize.py [--repeats 3] [--max-nfev 1500] [--json PATH]

Times :func:`suspension_lib.design.search.optimize_design` as ``suspension optimize
frequency optf`` runs it (its default ``--vars`` in their order, Hooke-Jeeves + random search
from all factors 1.0, seed 0, a total budget of ``--max-nfev`` evaluations) in four
configurations, round-robin, ``--repeats`` runs each after a warm-up (compilation):

* ``listing/sequential``: the thesis's period-by-period settling and sequential polling, the
  command's default before issue #15 and what chapter 6 of the book uses: the baseline;
* ``accelerated/sequential``: the command's default now (``--steady-state accelerated``);
* ``accelerated/batched`` and ``listing/batched``: the complete poll (``--poll batched``).

It prints the medians, each one's ratio to the baseline, and each optimum against the
issue's goal (≤ 5 s median, objective within 1e-3 relative of the baseline's or better),
the optimum's U_f also re-evaluated with the listing's settling (so that both are judged by
the same numerics). It prints the distribution of the periods the engine integrated per
steady-state case for the optimizer's visits (every case of every U_f evaluation of the first
run of each configuration) and for the 16 × 40 surface of ``optf`` (the listing's
amplitudes × 0.5 … 20 Hz), and one evaluation of U_f with the compiled engine and with the
plain ``solve_ivp`` (LSODA) reference implementation of ``benchmarks/bench_engine.py``.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_engine import reference_tr  # noqa: E402  (the shared solve_ivp reference)

from suspension_lib import params  # noqa: E402
from suspension_lib.cli.optimize import DEFAULT_VARS  # noqa: E402
from suspension_lib.design.problem import chapter6_problem  # noqa: E402
from suspension_lib.design.search import optimize_design  # noqa: E402
from suspension_lib.model import _engine as engine  # noqa: E402
from suspension_lib.model import harmonic  # noqa: E402
from suspension_lib.performance import indices  # noqa: E402
from suspension_lib.performance.listing import listing_frequencies_hz  # noqa: E402

TARGET_S = 5.0
"""The issue's goal for the default 5-variable frequency-domain search, s (median)."""
RELATIVE_TOLERANCE = 1e-3
"""The optimum must match the baseline's within this, relative, or be better."""
BASELINE = "listing/sequential"
DEFAULT = "accelerated/sequential"
CONFIGS: dict[str, tuple[bool, str]] = {
    BASELINE: (False, "sequential"),
    DEFAULT: (True, "sequential"),
    "accelerated/batched": (True, "batched"),
    "listing/batched": (False, "batched"),
}
"""Name → (accelerate, poll)."""


class PeriodRecorder:
    """Wraps :func:`indices.run_grid` to collect the periods of every case it integrates."""

    def __init__(self) -> None:
        self.periods: list[np.ndarray] = []
        self.engine_s = 0.0
        self.calls = 0
        self._run_grid = indices.run_grid

    def __enter__(self) -> PeriodRecorder:
        def recording(*args, **kwargs):
            out, seconds = self._run_grid(*args, **kwargs)
            self.periods.append(out[:, engine.OUT_PERIODS].copy())
            self.engine_s += seconds
            self.calls += 1
            return out, seconds

        indices.run_grid = recording
        return self

    def __exit__(self, *exc: object) -> None:
        indices.run_grid = self._run_grid

    def all(self) -> np.ndarray:
        return np.concatenate(self.periods) if self.periods else np.zeros(0)


def distribution(periods: np.ndarray, max_periods: int) -> dict[str, float]:
    """Percentiles of the periods per case, the share at ``max_periods`` (not converged) and
    the share of all integrated periods those cases took."""
    p = np.asarray(periods, float)
    at_max = p >= max_periods
    return {
        "cases": int(p.size),
        "p10": float(np.percentile(p, 10)),
        "median": float(np.median(p)),
        "p90": float(np.percentile(p, 90)),
        "p99": float(np.percentile(p, 99)),
        "max": float(p.max()),
        "mean": float(p.mean()),
        "share_cases_at_max_periods": float(at_max.mean()),
        "share_periods_in_cases_at_max": float(p[at_max].sum() / p.sum()) if p.sum() else 0.0,
    }


def describe(name: str, d: dict[str, float], max_periods: int) -> str:
    return (
        f"  {name}: {d['cases']} cases, periods p10 {d['p10']:.0f}, median {d['median']:.0f}, "
        f"p90 {d['p90']:.0f}, p99 {d['p99']:.0f}, max {d['max']:.0f}, mean {d['mean']:.1f}; "
        f"{100 * d['share_cases_at_max_periods']:.1f}% of the cases reach max_periods = "
        f"{max_periods} and take {100 * d['share_periods_in_cases_at_max']:.1f}% of the periods"
    )


def uf_solve_ivp(system, base) -> float:
    """U_f of one design with the solve_ivp reference (same procedure as indices: f1 and 8·f1
    from the unscaled ``base``)."""
    spec = indices.load_listing_procedure()["frequency_domain"]
    _, amps = indices.listing_amplitudes()
    f = listing_frequencies_hz(base)
    tr1 = np.array([reference_tr(system, a, f.fundamental_hz) for a in amps])
    tr2 = np.array([reference_tr(system, a, f.high_hz) for a in amps])
    index = tr1 + spec["weight_D"]["value"] * spec["weight_factor"]["value"] * tr2
    step = spec["objective_trapezoid_step"]["value"]
    return float(np.sum((index[:-1] + index[1:]) * step / 2.0))


def problem_of(base, accelerate: bool):
    """The command's problem: U_f of the listing model over its default ``--vars``."""
    return chapter6_problem(base, "frequency", variables=DEFAULT_VARS, accelerate=accelerate)


def search(base, config: str, max_nfev: int):
    """The command's search: seed 0, ``max_nfev`` for each pattern search and the whole run."""
    accelerate, poll = CONFIGS[config]
    return optimize_design(
        problem_of(base, accelerate),
        seed=0,
        max_nfev=max_nfev,
        max_total_nfev=max_nfev,
        poll=poll,
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--max-nfev", type=int, default=1500, help="the command's default budget")
    ap.add_argument("--json", type=Path)
    args = ap.parse_args()
    base = params.load("optf").system
    max_periods = int(harmonic.DEFAULT_NUMERICS["max_periods"])
    for config in CONFIGS:  # warm-up: compile
        search(base, config, 20)

    runs: dict[str, list[float]] = {c: [] for c in CONFIGS}
    optima = {}
    visits = {}
    for r in range(args.repeats):
        for config in CONFIGS:
            if r == 0:
                with PeriodRecorder() as rec:
                    opt = search(base, config, args.max_nfev)
                visits[config] = rec
            else:
                opt = search(base, config, args.max_nfev)
            runs[config].append(opt.seconds)
            optima[config] = opt
    medians = {c: statistics.median(runs[c]) for c in CONFIGS}
    listing_problem = problem_of(base, False)

    def listing_uf(opt) -> float:
        return listing_problem.objective(np.array([opt.factors[v] for v in DEFAULT_VARS]))

    u_base = optima[BASELINE].objective_final
    judged = {}
    for config, opt in optima.items():
        u_listing = listing_uf(opt)
        judged[config] = {
            "same_or_better": bool(opt.objective_final <= u_base * (1.0 + RELATIVE_TOLERANCE)),
            "same_or_better_listing_numerics": bool(
                u_listing <= u_base * (1.0 + RELATIVE_TOLERANCE)
            ),
            "objective_final_listing_numerics": u_listing,
        }
    met = medians[DEFAULT] <= TARGET_S and judged[DEFAULT]["same_or_better_listing_numerics"]

    surface_periods = {
        name: harmonic.surface(
            base, indices.listing_amplitudes()[1], np.linspace(0.5, 20.0, 40), accelerate=acc
        ).periods.ravel()
        for name, acc in (("listing", False), ("accelerated", True))
    }
    dists = {f"optimizer {c}": distribution(visits[c].all(), max_periods) for c in CONFIGS}
    for name, periods in surface_periods.items():
        dists[f"surface_16x40 {name}"] = distribution(periods, max_periods)

    problem = listing_problem
    engine_times = []
    for i in range(5):
        x = np.ones(5) * (1.0 + 0.01 * (i + 1))  # distinct points: no cache hits
        t0 = time.perf_counter()
        problem.objective(x)
        engine_times.append(time.perf_counter() - t0)
    t_eval = statistics.median(engine_times)
    t0 = time.perf_counter()
    u_ref = uf_solve_ivp(problem.system(np.ones(5) * 1.05), base)
    t_ref = time.perf_counter() - t0
    u_engine = problem.objective(np.ones(5) * 1.05)

    rows = {
        "max_nfev": args.max_nfev,
        "repeats": args.repeats,
        "target_s": TARGET_S,
        "target_met": met,
        "baseline": BASELINE,
        "default": DEFAULT,
        **{
            config: {
                "seconds_median": medians[config],
                "ratio_baseline_over_this": medians[BASELINE] / medians[config],
                "runs_s": runs[config],
                "evaluations": optima[config].nfev,
                "engine_calls": visits[config].calls,
                "engine_s_first_run": visits[config].engine_s,
                "objective_initial": optima[config].objective_initial,
                "objective_final": optima[config].objective_final,
                **judged[config],
                "factors": optima[config].factors,
            }
            for config in CONFIGS
        },
        "periods": dists,
        "uf_engine_s": t_eval,
        "uf_solve_ivp_s": t_ref,
        "uf_ratio": t_ref / t_eval,
        "uf_engine": u_engine,
        "uf_solve_ivp": u_ref,
    }
    print(
        f"5-variable frequency-domain search (suspension optimize frequency optf, "
        f"{args.max_nfev} evaluations at most), medians of {args.repeats} runs:"
    )
    for config in CONFIGS:
        o = optima[config]
        times = ", ".join(f"{t:.2f}" for t in runs[config])
        verdict = "same or better" if judged[config]["same_or_better_listing_numerics"] else "WORSE"
        print(
            f"  {config:>22}: {medians[config]:6.2f} s ({medians[BASELINE] / medians[config]:5.2f}x"
            f"; runs {times}), {o.nfev} evaluations in {visits[config].calls} engine calls, "
            f"U_f {o.objective_initial:.4f} -> {o.objective_final:.6g} (listing settling "
            f"{judged[config]['objective_final_listing_numerics']:.6g}: {verdict})"
        )
    goal = "met" if met else "missed"
    print(
        f"  goal: {DEFAULT} in <= {TARGET_S:.0f} s with the baseline's optimum within "
        f"{RELATIVE_TOLERANCE:g} relative or better: {goal}"
    )
    print("periods per steady-state case:")
    for name, d in dists.items():
        print(describe(name, d, max_periods))
    print(
        f"one U_f evaluation: engine {t_eval * 1e3:.1f} ms, solve_ivp {t_ref:.2f} s, "
        f"ratio {t_ref / t_eval:.0f}x; U_f {u_engine:.4f} vs {u_ref:.4f}"
    )
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1) + "\n")


if __name__ == "__main__":
    main()
