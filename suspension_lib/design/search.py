"""Searching a design problem: Hooke-Jeeves with the random search, the DE check, and
helpers to read the optima (factor directions, curve crossings, landscape minima).

:func:`optimize_design` runs the thesis's search (:mod:`suspension_lib.design.hooke_jeeves`:
the pattern search from all factors 1.0, the random search around its optimum);
:func:`differential_evolution_check` is a global cross-check with SciPy on the same
penalized objective.
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

import suspension_lib.design.hooke_jeeves as hooke_jeeves
from suspension_lib.design.problem import DesignProblem
from suspension_lib.params import ParameterError


@dataclass
class DesignOptimum:
    """An optimum of a :class:`DesignProblem`.

    Attributes
    ----------
    method : str
        ``"seek"`` (Hooke-Jeeves + random search), ``"hooke_jeeves"`` or
        ``"differential_evolution"``.
    factors : dict
        Every factor of the problem (1.0 for those not varied).
    objective_initial, objective_final : float
        U at the start (all factors 1.0) and at the optimum.
    nfev : int
        Objective evaluations.
    seconds : float
        Wall time of the search, s.
    parts : dict
        The objective's parts at the optimum (e.g. ``max_travel_m``).
    feasible : bool
        Whether the optimum meets every constraint.
    improved_by_random_search : bool
        For ``seek``: the random search around the Hooke-Jeeves optimum found a better point.
    history : list of float
        Objective of every accepted base point (pattern search) or generation best (DE).
    """

    method: str
    factors: dict[str, float]
    objective_initial: float
    objective_final: float
    nfev: int
    seconds: float
    parts: dict[str, float]
    feasible: bool
    improved_by_random_search: bool = False
    history: list[float] = field(default_factory=list)


def _optimum(
    problem: DesignProblem,
    method: str,
    x: np.ndarray,
    start_value: float,
    t0: float,
    calls0: int,
    **extra: Any,
) -> DesignOptimum:
    """The optimum at ``x`` (evaluations counted from ``calls0``, wall time from ``t0``)."""
    final = problem.objective(x)
    return DesignOptimum(
        method=method,
        factors=problem.factors(x),
        objective_initial=start_value,
        objective_final=final,
        nfev=problem.evaluations - calls0,
        seconds=time.perf_counter() - t0,
        parts=dict(problem.evaluate(x)),
        feasible=problem.feasible(x),
        **extra,
    )


def optimize_design(
    problem: DesignProblem,
    method: str = "seek",
    seed: int = 0,
    rmin: float = 0.5,
    rmax: float = 1.5,
    initial_step_fraction: float = 0.1,
    final_step_fraction: float = 0.01,
    max_nfev: int = 2000,
    penalty_weight: float = 1e6,
    max_total_nfev: int | None = None,
    poll: str = "sequential",
    start: Mapping[str, float] | None = None,
    bounds: tuple[float, float] | None = None,
) -> DesignOptimum:
    """Minimize the problem's objective from all factors 1.0 (the thesis's XSTRT).

    Parameters
    ----------
    problem : DesignProblem
    method : {"seek", "hooke_jeeves"}
        ``seek`` adds the random search of :func:`suspension_lib.design.hooke_jeeves.seek`.
    seed : int
        Seed of the random search (the pattern search itself is deterministic).
    rmin, rmax : float
        OPTF/OPTT's RMIN/RMAX (0.5, 1.5): the estimated range that scales the steps and the
        random box, not hard bounds.
    initial_step_fraction, final_step_fraction : float
        OPTF's F = 0.1 and G = 0.01 read as step fractions of the range.
    max_nfev : int
        Evaluation budget of each pattern search.
    max_total_nfev : int, optional
        Budget of the whole run, random searches included (``seek`` only); ``None`` keeps the
        thesis's per-search budget alone (what the book uses).
    penalty_weight : float
        The exterior penalty's weight r (eq. 6.4).
    poll : {"sequential", "batched"}
        The thesis's first-improvement polling (what the book uses), or the complete poll
        whose 2n points (and the random points) are evaluated together through
        :meth:`DesignProblem.evaluate_many` (one engine call with ``batch_objective_fn``);
        see :mod:`suspension_lib.design.hooke_jeeves`. The paths differ.
    start : mapping, optional
        Factor → starting value for the varied factors (default: all 1.0, the thesis's);
        ``objective_initial`` is then the objective there (:func:`random_start_optima`).
    bounds : (low, high), optional
        Hard bounds of every varied factor, e.g. :data:`PLAUSIBLE_FACTOR_RANGE`: the pattern
        search projects its trial points onto the box and the random search clips its
        points to it (:mod:`suspension_lib.design.hooke_jeeves`, *Hard bounds*); a start
        outside is clipped. ``None`` (default) is the thesis's unbounded search, unchanged.
        :func:`active_bounds` names the factors that end on a bound.

    Returns
    -------
    DesignOptimum

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.design.problem import DesignProblem
    >>> base = params.load("optf").system
    >>> def u(system):  # a stand-in objective, smallest at the k factor 0.8
    ...     return {"objective": (system.spring_rate_N_per_m / base.spring_rate_N_per_m - 0.8) ** 2}
    >>> opt = optimize_design(DesignProblem(base, u, variables=("k",)), max_nfev=200)
    >>> round(opt.factors["k"], 2), opt.feasible
    (0.8, True)
    >>> fast = optimize_design(DesignProblem(base, u, variables=("k",)), max_nfev=200,
    ...                        poll="batched")
    >>> round(fast.factors["k"], 2)
    0.8
    >>> boxed = optimize_design(DesignProblem(base, u, variables=("k",)), max_nfev=200,
    ...                         bounds=(0.9, 5.0))
    >>> round(boxed.factors["k"], 2), active_bounds(boxed.factors, ("k",), (0.9, 5.0))
    (0.9, {'k': 'lower'})
    """
    if poll not in hooke_jeeves.POLLS:
        raise ParameterError(f"poll: must be one of {', '.join(hooke_jeeves.POLLS)} (got {poll!r})")
    n = len(problem.variables)
    x0 = np.ones(n) if start is None else np.array([float(start[v]) for v in problem.variables])
    if bounds is not None:
        low, high = (float(b) for b in bounds)
        if not 0.0 <= low <= high:
            raise ParameterError(f"bounds: need 0 <= low <= high (got {bounds})")
        x0 = np.clip(x0, low, high)
    start_value = problem.objective(x0)
    t0 = time.perf_counter()
    calls0 = problem.evaluations
    span = (rmax - rmin) * np.ones(n)

    def prefetch(points: list[np.ndarray]) -> None:
        # Only designs the pattern search may keep (a factor below its floor is rejected
        # once feasible): no evaluation is spent on them.
        problem.evaluate_many([p for p in points if problem.within_bounds(p)])

    if method == "seek":
        res = hooke_jeeves.seek(
            problem.objective,
            x0,
            rmin=rmin * np.ones(n),
            rmax=rmax * np.ones(n),
            constraints=problem.constraints(),
            initial_step_fraction=initial_step_fraction,
            final_step_fraction=final_step_fraction,
            seed=seed,
            max_nfev=max_nfev,
            penalty_weight=penalty_weight,
            max_total_nfev=max_total_nfev,
            poll=poll,
            prefetch=prefetch,
            bounds=bounds,
        )
    elif method == "hooke_jeeves":
        res = hooke_jeeves.hooke_jeeves(
            problem.objective,
            x0,
            step=initial_step_fraction * span,
            min_step=final_step_fraction * span,
            max_nfev=max_nfev if max_total_nfev is None else min(max_nfev, max_total_nfev),
            constraints=problem.constraints(),
            penalty_weight=penalty_weight,
            poll=poll,
            prefetch=prefetch,
            bounds=bounds,
        )
    else:
        raise ParameterError(f"method: must be seek or hooke_jeeves (got {method!r})")
    return _optimum(
        problem,
        method,
        res.x,
        start_value,
        t0,
        calls0,
        improved_by_random_search=res.improved_by_random_search,
        history=[f for _, f in res.history],
    )


def differential_evolution_check(
    problem: DesignProblem,
    bounds: Mapping[str, tuple[float, float]],
    seed: int = 0,
    maxiter: int = 30,
    popsize: int = 8,
    penalty_weight: float = 1e6,
) -> DesignOptimum:
    """Global cross-check: ``scipy.optimize.differential_evolution`` on the same penalized U.

    Parameters
    ----------
    problem : DesignProblem
    bounds : mapping
        Factor → (low, high) for every varied factor; DE needs a box, the thesis none.
    seed, maxiter, popsize :
        Passed to :func:`scipy.optimize.differential_evolution` (deterministic per seed;
        ``polish=False`` and ``updating="immediate"`` so the evaluation count is the budget).
    penalty_weight : float
        The exterior penalty's weight r (eq. 6.4).

    Returns
    -------
    DesignOptimum

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.design.problem import DesignProblem
    >>> optf = params.load("optf").system
    >>> friction = lambda s: {"objective": abs(s.seal_friction_N / optf.seal_friction_N - 1.2)}
    >>> de = differential_evolution_check(DesignProblem(optf, friction, ("Fseal",)),
    ...                                   {"Fseal": (0.5, 1.5)})
    >>> de.method, round(de.factors["Fseal"], 1)
    ('differential_evolution', 1.2)
    """
    from scipy.optimize import differential_evolution

    box = [tuple(map(float, bounds[v])) for v in problem.variables]
    fun = hooke_jeeves.exterior_penalty(problem.objective, problem.constraints(), penalty_weight)
    history: list[float] = []
    t0 = time.perf_counter()
    calls0 = problem.evaluations
    res = differential_evolution(
        fun,
        box,
        seed=seed,
        maxiter=maxiter,
        popsize=popsize,
        polish=False,
        tol=1e-6,
        updating="immediate",
        callback=lambda intermediate_result: history.append(float(intermediate_result.fun)),
    )
    start_value = problem.objective(np.ones(len(problem.variables)))
    return _optimum(
        problem, "differential_evolution", res.x, start_value, t0, calls0, history=history
    )


def perturbed_starts(
    variables: tuple[str, ...] | list[str], n: int, spread: float, seed: int = 0
) -> list[dict[str, float]]:
    """``n`` starting designs around all factors 1.0, each factor drawn uniformly from
    ``[1 − spread, 1 + spread]`` (seeded): the perturbed starts of §6.3.

    Examples
    --------
    >>> starts = perturbed_starts(("k", "T"), 2, 0.2, seed=0)
    >>> len(starts), all(0.8 <= v <= 1.2 for s in starts for v in s.values())
    (2, True)
    >>> starts == perturbed_starts(("k", "T"), 2, 0.2, seed=0)
    True
    """
    if n < 0 or not 0.0 <= spread < 1.0:
        raise ParameterError(
            f"perturbed_starts: need n >= 0 and 0 <= spread < 1 (got {n}, {spread})"
        )
    rng = np.random.default_rng(seed)
    draws = rng.uniform(1.0 - spread, 1.0 + spread, size=(n, len(variables)))
    return [{v: float(x) for v, x in zip(variables, row, strict=True)} for row in draws]


@dataclass
class RandomStarts:
    """Optima of one problem from seeded random starting points (:func:`random_start_optima`).

    Attributes
    ----------
    seeds : list of int
    starts : list of dict
        The starting factors of each seed.
    optima : list of DesignOptimum
        The optimum from each start (in seed order).
    """

    seeds: list[int]
    starts: list[dict[str, float]]
    optima: list[DesignOptimum]

    @property
    def objectives(self) -> np.ndarray:
        """The final objective of each seed."""
        return np.array([o.objective_final for o in self.optima])

    @property
    def best(self) -> DesignOptimum:
        """The lowest optimum among the feasible ones (among all if none is feasible)."""
        pool = [o for o in self.optima if o.feasible] or self.optima
        return min(pool, key=lambda o: o.objective_final)

    def spread_percent(self) -> float:
        """(max − min) of the final objectives over abs(min), %: robust when ≤ 2 (issue 13)."""
        u = self.objectives
        return float(100.0 * (u.max() - u.min()) / abs(u.min())) if u.min() != 0 else math.inf

    def distinct_minima(
        self, objective_rtol: float = 0.02, factor_rtol: float | None = None
    ) -> list[dict[str, Any]]:
        """The seeds' optima grouped into distinct minima, lowest objective first.

        An optimum joins a group when its objective is within ``objective_rtol`` of the
        group's first (lowest) one (the 2 % of issue 13) and, with ``factor_rtol``, every
        factor within ``factor_rtol`` of its factors. Each group: ``objective`` and
        ``factors`` of its lowest member, ``seeds``, and ``factor_range`` (min, max of each
        factor over its members: a flat valley shows as a wide range at one objective).

        Examples
        --------
        >>> def opt(u, k):
        ...     return DesignOptimum("hooke_jeeves", {"k": k}, 2.0, u, 10, 0.0, {}, True)
        >>> optima = [opt(1.0, 0.5), opt(1.3, 2.0), opt(1.005, 0.7)]
        >>> rs = RandomStarts([0, 1, 2], [{}, {}, {}], optima)
        >>> [(m["objective"], m["seeds"]) for m in rs.distinct_minima()]
        [(1.0, [0, 2]), (1.3, [1])]
        >>> rs.distinct_minima()[0]["factor_range"]
        {'k': (0.5, 0.7)}
        >>> len(rs.distinct_minima(factor_rtol=0.05))
        3
        """
        order = sorted(range(len(self.optima)), key=lambda i: self.optima[i].objective_final)
        groups: list[dict[str, Any]] = []
        for i in order:
            o = self.optima[i]
            for g in groups:
                same_u = math.isclose(o.objective_final, g["objective"], rel_tol=objective_rtol)
                same_x = factor_rtol is None or all(
                    math.isclose(o.factors[f], v, rel_tol=factor_rtol)
                    for f, v in g["factors"].items()
                )
                if same_u and same_x:
                    g["seeds"].append(self.seeds[i])
                    g["factor_range"] = {
                        f: (min(lo, o.factors[f]), max(hi, o.factors[f]))
                        for f, (lo, hi) in g["factor_range"].items()
                    }
                    break
            else:
                groups.append(
                    {
                        "objective": o.objective_final,
                        "factors": dict(o.factors),
                        "seeds": [self.seeds[i]],
                        "factor_range": {f: (v, v) for f, v in o.factors.items()},
                    }
                )
        return groups

    def factor_range(self) -> dict[str, tuple[float, float]]:
        """The smallest and largest value of each factor over the seeds' optima."""
        names = self.optima[0].factors
        return {
            f: (min(o.factors[f] for o in self.optima), max(o.factors[f] for o in self.optima))
            for f in names
        }


def random_start_optima(
    problem: DesignProblem,
    box: Mapping[str, tuple[float, float]],
    seeds: Sequence[int] = (0, 1, 2, 3, 4),
    **options: Any,
) -> RandomStarts:
    """:func:`optimize_design` from a seeded random start per seed: is the optimum robust?

    Each seed draws its starting factors uniformly in ``box`` (``numpy.random.default_rng
    (seed)``) and seeds the random search with the same number.

    Parameters
    ----------
    problem : DesignProblem
    box : mapping
        Factor → (low, high) of the starting points, for every varied factor.
    seeds : sequence of int
    **options
        Passed to :func:`optimize_design` (``method``, ``max_nfev`` ...).

    Returns
    -------
    RandomStarts

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.design.problem import DesignProblem
    >>> base = params.load("optf").system
    >>> def u(system):  # smallest at the k factor 0.8
    ...     c = system.spring_rate_N_per_m / base.spring_rate_N_per_m
    ...     return {"objective": 1 + (c - 0.8) ** 2}
    >>> rs = random_start_optima(DesignProblem(base, u, variables=("k",)), {"k": (0.3, 3.0)},
    ...                          seeds=(0, 1, 2), max_nfev=200)
    >>> [round(o.factors["k"], 1) for o in rs.optima], rs.spread_percent() < 2
    ([0.8, 0.8, 0.8], True)
    """
    starts, optima = [], []
    for seed in seeds:
        rng = np.random.default_rng(seed)
        start = {v: float(rng.uniform(*box[v])) for v in problem.variables}
        starts.append(start)
        optima.append(optimize_design(problem, seed=seed, start=start, **options))
    return RandomStarts(list(seeds), starts, optima)


PLAUSIBLE_FACTOR_RANGE: tuple[float, float] = (0.2, 5.0)
"""The factors a suspension engineer would build from the existing design (issue 13): an
optimum with a factor outside this range removes or multiplies an element beyond a redesign."""


def factor_range_violations(
    factors: Mapping[str, float],
    low: float = PLAUSIBLE_FACTOR_RANGE[0],
    high: float = PLAUSIBLE_FACTOR_RANGE[1],
) -> list[str]:
    """The factors of an optimum outside ``[low, high]`` (:data:`PLAUSIBLE_FACTOR_RANGE`).

    Examples
    --------
    >>> factor_range_violations({"k": 0.1, "T": 1.2, "V0": 7.0})
    ['k × 0.1 (< 0.2)', 'V0 × 7 (> 5)']
    """
    out = []
    for name, value in factors.items():
        if value < low:
            out.append(f"{name} × {value:.3g} (< {low:g})")
        elif value > high:
            out.append(f"{name} × {value:.3g} (> {high:g})")
    return out


def active_bounds(
    factors: Mapping[str, float],
    variables: Sequence[str],
    bounds: tuple[float, float] = PLAUSIBLE_FACTOR_RANGE,
    rtol: float = 1e-9,
) -> dict[str, str]:
    """The varied factors of an optimum that sit on a bound of the box: name → ``"lower"``
    or ``"upper"`` (a bounded search's active bounds, reported by name).

    Examples
    --------
    >>> active_bounds({"k": 1.3, "T": 0.2, "V0": 5.0, "P0": 1.0}, ("k", "T", "V0"))
    {'T': 'lower', 'V0': 'upper'}
    """
    low, high = bounds
    out = {}
    for name in variables:
        value = float(factors[name])
        if math.isclose(value, low, rel_tol=rtol, abs_tol=1e-12):
            out[name] = "lower"
        elif math.isclose(value, high, rel_tol=rtol, abs_tol=1e-12):
            out[name] = "upper"
    return out


def polished_optimum(
    problem: DesignProblem,
    start: DesignOptimum | Mapping[str, float],
    bounds: tuple[float, float] = PLAUSIBLE_FACTOR_RANGE,
    seed: int = 0,
    max_nfev: int = 1000,
    probe_points: int = 30,
    half_width_fraction: float = 0.05,
    shrink: float = 0.5,
    min_half_width_fraction: float = 0.005,
    step_fraction: float = 0.02,
    final_step_fraction: float = 0.001,
    max_rounds: int = 60,
    penalty_weight: float = 1e6,
) -> DesignOptimum:
    """Polish an optimum by iterated local search: random probes in a shrinking
    neighbourhood, the bounded pattern search restarted from every better design found.

    A coordinate pattern search stalls where an active constraint (the travel, the sag band,
    a bound of the box) runs oblique to the factor axes: every single-factor step is either
    infeasible or no better, although designs moving several factors at once are. Each
    round draws ``probe_points`` seeded random designs within ±``h`` (relative, of each
    factor) of the current design, clipped to ``bounds``. A feasible design better than the
    current one (when that is feasible; else a lower penalized objective, eq. 6.4) restarts
    the bounded Hooke-Jeeves search (:func:`suspension_lib.design.hooke_jeeves.hooke_jeeves`,
    steps ``step_fraction`` down to ``final_step_fraction`` of a factor 1.0) from it and
    ``h`` goes back to ``half_width_fraction``; a round without improvement halves ``h``
    (``shrink``). It stops when ``h`` falls below ``min_half_width_fraction``, after
    ``max_rounds`` rounds or when ``max_nfev`` new evaluations are spent.

    Parameters
    ----------
    problem : DesignProblem
    start : DesignOptimum or mapping
        The optimum to polish, or factor → value of the varied factors.
    bounds : (low, high)
        Hard bounds of every varied factor (default :data:`PLAUSIBLE_FACTOR_RANGE`); the
        start is clipped to them.
    seed : int
        Seed of the probes (:func:`numpy.random.default_rng`): same seed, same result.
    max_nfev : int
        Budget of new (uncached) evaluations of the whole polish. Each probe round and
        each pattern search gets what is left; the pattern search does not count the trial
        designs it rejects as infeasible (it counts calls of the penalized objective), so
        the last one can overrun the budget by those. ``nfev`` of the result is the true count.
    probe_points : int
        Random designs per round.
    half_width_fraction, shrink, min_half_width_fraction : float
        Initial relative half-width of the neighbourhood, its factor after a round without
        improvement, and the smallest one tried.
    step_fraction, final_step_fraction : float
        Initial and final step of the restarted pattern search (absolute, in factor units).
    max_rounds : int
        Most probe rounds.
    penalty_weight : float
        The exterior penalty's weight r (eq. 6.4).

    Returns
    -------
    DesignOptimum
        ``method="polish"``; ``objective_initial`` is the objective of the (clipped) start,
        ``history`` the objective of every accepted design (the start first),
        ``improved_by_random_search`` whether any probe improved. Never worse than the
        start: a design is only accepted when better.

    Examples
    --------
    A constraint x_k + x_Fseal ≥ 2 oblique to the axes: the pattern search stalls on it at
    (1, 1); the polish slides along it towards the optimum (k = 5, Fseal = 0.2 is not
    feasible; the best is Fseal = 0.2, k ≥ 1.8, objective 0.2).

    >>> from suspension_lib import params
    >>> from suspension_lib.design.problem import DesignProblem
    >>> base = params.load("optf").system
    >>> def u(system):
    ...     k = system.spring_rate_N_per_m / base.spring_rate_N_per_m
    ...     f = system.seal_friction_N / base.seal_friction_N
    ...     return {"objective": f, "margin": k + f - 2.0}
    >>> p = DesignProblem(base, u, variables=("k", "Fseal"), margins=("margin",))
    >>> hj = optimize_design(p, method="hooke_jeeves", bounds=(0.2, 5.0))
    >>> round(hj.objective_final, 2)
    1.0
    >>> pol = polished_optimum(p, hj, seed=0, max_nfev=300)
    >>> pol.objective_final < 0.5, pol.feasible
    (True, True)
    """
    names = list(problem.variables)
    factors = start.factors if isinstance(start, DesignOptimum) else start
    low, high = (float(b) for b in bounds)
    if not 0.0 <= low <= high:
        raise ParameterError(f"bounds: need 0 <= low <= high (got {bounds})")
    if not (0.0 < shrink < 1.0 and 0.0 < min_half_width_fraction <= half_width_fraction):
        raise ParameterError(
            "polished_optimum: need 0 < shrink < 1 and 0 < min_half_width_fraction <= "
            f"half_width_fraction (got {shrink}, {min_half_width_fraction}, "
            f"{half_width_fraction})"
        )
    x = np.clip(np.array([float(factors[v]) for v in names]), low, high)
    t0 = time.perf_counter()
    calls0 = problem.evaluations
    constraints = problem.constraints()
    penalized = hooke_jeeves.exterior_penalty(problem.objective, constraints, penalty_weight)
    start_value = problem.objective(x)
    feasible = problem.feasible(x)
    best = penalized(x)
    history = [start_value]
    rng = np.random.default_rng(seed)
    h = half_width_fraction
    improved = False

    def left() -> int:
        return max_nfev - (problem.evaluations - calls0)

    def target(point: np.ndarray) -> float:
        # Once feasible, an infeasible design counts as worse (as in the pattern search).
        if feasible and not problem.feasible(point):
            return math.inf
        return penalized(point)

    for _ in range(max_rounds):
        if h < min_half_width_fraction or left() <= 0:
            break
        probe = hooke_jeeves.random_search(
            target,
            x,
            h * np.maximum(x, 1e-3),
            n_shots=1,
            n_tests=probe_points,
            seed=int(rng.integers(2**31)),
            lower=low,
            upper=high,
            max_nfev=left() + 1,
        )
        if not probe.fun < best:
            h *= shrink
            continue
        improved = True
        x, best = np.asarray(probe.x, float), float(probe.fun)
        feasible = feasible or problem.feasible(x)
        history.append(problem.objective(x))
        if left() > 0:
            res = hooke_jeeves.hooke_jeeves(
                problem.objective,
                x,
                step=step_fraction,
                min_step=final_step_fraction,
                max_nfev=left(),
                constraints=constraints,
                penalty_weight=penalty_weight,
                bounds=(low, high),
            )
            if target(res.x) < best:
                x, best = np.asarray(res.x, float), target(res.x)
                history.append(problem.objective(x))
        h = half_width_fraction
    return _optimum(
        problem,
        "polish",
        x,
        start_value,
        t0,
        calls0,
        improved_by_random_search=improved,
        history=history,
    )


def factor_direction(value: float, tolerance: float = 0.005) -> int:
    """−1 (decreased), 0 (unchanged within ``tolerance``) or +1 (increased) of a factor.

    Examples
    --------
    >>> factor_direction(1.003), factor_direction(0.9), factor_direction(1.2)
    (0, -1, 1)
    """
    if abs(value - 1.0) <= tolerance:
        return 0
    return 1 if value > 1.0 else -1


def crossing_velocity(velocities: np.ndarray, a: np.ndarray, b: np.ndarray) -> float:
    """Lowest velocity where the sign of ``a − b`` changes (linear interpolation); NaN if none.

    Examples
    --------
    >>> crossing_velocity([1.0, 2.0, 3.0], [1, 2, 5], [2, 3, 4])
    2.5
    """
    d = np.asarray(a, float) - np.asarray(b, float)
    v = np.asarray(velocities, float)
    for i in range(d.size - 1):
        if d[i] == 0.0:
            return float(v[i])
        if d[i] * d[i + 1] < 0.0:
            return float(v[i] + (v[i + 1] - v[i]) * d[i] / (d[i] - d[i + 1]))
    return float("nan")


def local_minima(values: np.ndarray) -> list[tuple[int, int]]:
    """Strict local minima of a 2-D landscape (each interior or edge point below all of its
    up-to-8 neighbours); indices ``(i, j)``, lowest first.

    Examples
    --------
    >>> local_minima([[3, 2, 3, 3], [2, 1, 2, 3], [3, 2, 3, 0.5]])
    [(2, 3), (1, 1)]
    """
    z = np.asarray(values, float)
    out = []
    for i in range(z.shape[0]):
        for j in range(z.shape[1]):
            window = z[max(i - 1, 0) : i + 2, max(j - 1, 0) : j + 2]
            if np.isfinite(z[i, j]) and np.sum(window <= z[i, j]) == 1:
                out.append((i, j))
    return sorted(out, key=lambda ij: z[ij])


__all__ = [
    "DesignOptimum",
    "RandomStarts",
    "PLAUSIBLE_FACTOR_RANGE",
    "active_bounds",
    "crossing_velocity",
    "differential_evolution_check",
    "factor_range_violations",
    "factor_direction",
    "local_minima",
    "optimize_design",
    "perturbed_starts",
    "polished_optimum",
    "random_start_optima",
]
