"""``suspension optimize``: the chapter 6 design optimization.

::

    suspension optimize frequency|time NAME|FILE [--vars k,V0,Fseal,T,Thyd] [--seed N]
                        [--max-nfev N] [--poll sequential|batched]
                        [--steady-state accelerated|listing] [--set KEY=VALUE ...]
                        [--model listing|physical|physical-2dof] [--json]

``--model physical`` (or ``physical-2dof``) optimizes the physical model with the ride-height
constraints beside the thesis's (:func:`suspension_lib.design.problem.chapter6_problem`); the
result then carries the sag and the bottom-out margin at the optimum.

``--max-nfev`` bounds the whole run (pattern searches and random searches together).
``--poll batched`` evaluates the pattern search's 2n poll points (and the random points) in one
engine call each: much faster, but a different path (see
:mod:`suspension_lib.design.hooke_jeeves`); the default is the thesis's sequential polling.

U_f (``frequency``) of the listing and the one-mass physical model takes its steady states
with the engine's acceleration by default (``--steady-state accelerated``: extrapolation of
the period map, and an early stop, not converged, of a case that cannot settle within the
periods allowed, such as an undamped design; ``accelerate`` in
:mod:`suspension_lib.model.harmonic`): about 10x faster than the thesis's period-by-period
settling, which ``--steady-state listing`` keeps (what chapter 6 of the book uses).
``benchmarks/bench_optimize.py`` compares the two.

The result carries warnings for an infeasible optimum (exit status 1) and for a degenerate one:
a factor below :data:`DEGENERATE_LOW` or above :data:`DEGENERATE_HIGH` (the listing model has no
gravity and no travel stops, so it can "optimize" the suspension away).
"""

from __future__ import annotations

import argparse
import sys
import time
from typing import Any

from suspension_lib.cli.common import (
    EXIT_FAILURE,
    _fail,
    _progress,
    add_model_argument,
    add_set_arguments,
    emit,
    load_set_checked,
)
from suspension_lib.params import ParameterError

DEGENERATE_LOW: float = 1e-3
"""A factor below this removes the part it scales (a spring, a damper, the seal)."""
DEGENERATE_HIGH: float = 1e3
"""A factor above this is a design nobody could build (a thousand-fold air volume)."""


def degenerate_warnings(factors: dict[str, float]) -> list[str]:
    """One warning per factor at a degenerate value (see the module docstring).

    Examples
    --------
    >>> degenerate_warnings({"k": 1e-16, "V0": 2054.0, "T": 0.8})  # doctest: +ELLIPSIS
    ['degenerate optimum: factor k = 1e-16 < 0.001 (the part is removed); ...', ...]
    """
    out = []
    for name, value in factors.items():
        if value < DEGENERATE_LOW:
            out.append(
                f"degenerate optimum: factor {name} = {value:.3g} < {DEGENERATE_LOW:g} (the part "
                "is removed); the listing model has no gravity or travel stops to prevent it"
            )
        elif value > DEGENERATE_HIGH:
            out.append(
                f"degenerate optimum: factor {name} = {value:.4g} > {DEGENERATE_HIGH:g} (not a "
                "buildable design)"
            )
    return out


DEFAULT_VARS: tuple[str, ...] = ("k", "V0", "Fseal", "T", "Thyd")
"""The factors ``--vars`` varies by default (in this order: the pattern search's)."""


def cmd_optimize(args: argparse.Namespace) -> int:
    from suspension_lib.design.factors import FACTOR_ORDER, check_variables
    from suspension_lib.design.problem import ACCELERATED_MODELS, chapter6_problem
    from suspension_lib.design.search import optimize_design

    pset, warnings = load_set_checked(args.name, args.set)
    names = [v.strip() for v in args.vars.split(",") if v.strip()]
    duplicates = sorted({v for v in names if names.count(v) > 1})
    if duplicates:
        _fail(f"--vars: {duplicates[0]} given twice")
    try:
        variables = check_variables(names, FACTOR_ORDER)
    except ParameterError as exc:
        _fail(f"--{exc}")
    if args.max_nfev < 1:
        _fail(f"--max-nfev: must be >= 1 (got {args.max_nfev})")
    if args.seed < 0:
        _fail(f"--seed: must be >= 0 (got {args.seed})")
    if args.model != "listing" and args.poll == "batched":
        _fail("--poll batched: the physical models have no batched objective (use sequential)")
    applies = args.model in ACCELERATED_MODELS and args.domain == "frequency"
    if args.steady_state == "accelerated" and not applies:
        _fail(
            "--steady-state accelerated: only for U_f (frequency) of the listing and the "
            "physical model"
        )
    steady = (args.steady_state or "accelerated") if applies else None
    try:
        problem = chapter6_problem(
            pset.system,
            args.domain,
            variables=variables,
            model=args.model,
            accelerate=steady == "accelerated",
        )
    except (ParameterError, ValueError) as exc:
        _fail(str(exc))
    bar = None
    if _progress() and not args.json:
        from tqdm import tqdm

        bar = tqdm(
            total=args.max_nfev, desc=f"optimize {args.domain}", unit="eval", file=sys.stderr
        )
        problem.on_evaluate = lambda n: bar.update(n - bar.n)
    start = time.perf_counter()
    try:
        opt = optimize_design(
            problem,
            seed=args.seed,
            max_nfev=args.max_nfev,
            max_total_nfev=args.max_nfev,
            poll=args.poll,
        )
    finally:
        if bar is not None:
            bar.close()
    factors = {k: opt.factors[k] for k in variables}
    warnings += degenerate_warnings(factors)
    if opt.nfev + 1 >= args.max_nfev:  # the starting design is one evaluation of the budget
        warnings.append(
            f"budget: the search used all of --max-nfev {args.max_nfev} evaluations and may "
            "have stopped before it converged (raise --max-nfev)"
        )
    if not opt.feasible:
        warnings.append(
            "infeasible: the optimum breaks a constraint of the listing (CONST)"
            + ("" if args.model == "listing" else " or of the ride height (sag band, bottom-out)")
        )
    out = {
        "domain": args.domain,
        "parameter_set": pset.name,
        "factors": factors,
        "objective_initial": opt.objective_initial,
        "objective_final": opt.objective_final,
        "nfev": opt.nfev,
        "seconds": time.perf_counter() - start,
        "max_travel_m": float(opt.parts.get("max_travel_m", float("nan")))
        if "max_travel_m" in opt.parts
        else None,
        "feasible": opt.feasible,
        "degenerate": any(w.startswith("degenerate") for w in warnings),
        "improved_by_random_search": opt.improved_by_random_search,
        "poll": args.poll,
        "steady_state": steady,
        "model": args.model,
    }
    if args.model != "listing":
        for key in ("sag_m", "sag_percent", "bottom_out_margin_m"):
            out[key] = float(opt.parts[key]) if key in opt.parts else None
    emit(out, args.json, warnings)
    return 0 if opt.feasible else EXIT_FAILURE


def add_parser(sub: Any) -> None:
    """Register ``optimize``."""
    p_opt = sub.add_parser("optimize", help="optimize the design factors (chapter 6)")
    p_opt.add_argument("domain", choices=("frequency", "time"))
    add_set_arguments(p_opt)
    p_opt.add_argument(
        "--vars", default=",".join(DEFAULT_VARS), help="factors to vary (comma list)"
    )
    p_opt.add_argument("--seed", type=int, default=0, help="seed of the random search (>= 0)")
    p_opt.add_argument(
        "--max-nfev", type=int, default=1500, help="evaluation budget of the whole run"
    )
    p_opt.add_argument(
        "--poll",
        choices=("sequential", "batched"),
        default="sequential",
        help="pattern-search polling: the thesis's sequential one, or all poll points at once",
    )
    p_opt.add_argument(
        "--steady-state",
        choices=("accelerated", "listing"),
        default=None,
        help="U_f's steady states: accelerated (default for U_f of the listing and the "
        "physical model) or the thesis's period-by-period settling (listing, what chapter 6 "
        "uses)",
    )
    add_model_argument(p_opt)
    p_opt.set_defaults(func=cmd_optimize)
