"""Direct-search optimization in the spirit of OPTISEP's SEEK1 (thesis §6.1-6.3, ref. 116).

The thesis minimizes its objectives (U_f, eq. 6.1; U_t, eq. 6.3) over multiplicative design
factors with an exterior penalty (eq. 6.4), a Hooke-Jeeves pattern search, and a random
search around the optimum to test whether it is global. The OPTISEP internals are not in
the thesis, so the step rules below are this project's, documented here:

Hooke-Jeeves (Hooke & Jeeves 1961)
    *Exploratory move*: for each variable in turn, try ``x_i + s_i``; keep it if the objective
    drops, else try ``x_i - s_i``; keep it if it drops. *Pattern move*: after an exploration
    from base ``b0`` found a better base ``b1``, jump to ``b1 + (b1 - b0)`` and explore there;
    if that beats ``b1`` it becomes the new base and the pattern repeats (and so accelerates,
    as the jump keeps the accumulated direction); otherwise fall back to ``b1``. When an
    exploration around the base finds nothing better, every step is multiplied by
    ``reduction``; the search ends when all steps are below ``min_step`` or the evaluation
    budget is spent. OPTISEP's F = 0.1 and G = 0.01 (OPTF DATA) read naturally as the initial
    and final step as fractions of the range RMAX - RMIN; :func:`seek` uses them that way.

    This *sequential, first-improvement* polling (``poll="sequential"``, the default, what
    the book uses) is the classic one, this project's reading of SEEK1. ``poll="batched"``
    is a *complete poll*: all 2n points ``x_i ± s_i`` around the base are evaluated
    together (one call of ``prefetch``, e.g. one batched engine call; the pattern-move
    point with them) and the best improving one is taken (on a tie the first in the order
    ``x_1 + s_1, x_1 - s_1, x_2 + s_2, …``). It moves one variable per exploration, so its
    path differs from the sequential one.

Exterior penalty (eq. 6.4)
    ``U_m(x) = U(x) + r Σ_i H_i g_i(x)²`` with ``H_i = 1`` when the constraint ``g_i(x) ≥ 0``
    is violated, else 0. The printed eq. 6.4 has ``H g_i`` with no square, which would
    *lower* U_m for a violation (``g_i < 0``); the square makes the penalty grow with the
    violation. The printed weight, 10^{2.0} or 10^{20}, is ambiguous; ``r`` is a parameter.
    With ``keep_feasible`` the search never leaves the feasible region once inside it
    (a violating trial point counts as worse), so a feasible start stays feasible.

Hard bounds (optional, off by default)
    With ``bounds=(lower, upper)`` every trial point of the pattern search (exploratory
    and pattern moves) is *projected* onto the box (each coordinate clipped to
    ``[lower_i, upper_i]``), and the random points are clipped the same way, so no
    evaluated point ever leaves the box; a projected trial that coincides with the base is
    not an improvement, so a variable pressed against a bound stays there. The start is
    clipped too. Without ``bounds`` the search is exactly the unbounded one (the thesis
    reproduction): the projection is not applied at all.

Random search
    Around the optimum, ``n_shots`` rounds of ``n_tests`` points drawn uniformly (seeded)
    in a box of half-width ``half_width``; a point better than the optimum restarts the
    pattern search from it. If none is better, the optimum is reported as a probable global
    optimum of that box.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

Objective = Callable[[np.ndarray], float]
Constraint = Callable[[np.ndarray], float]
Bounds = tuple[float | Sequence[float], float | Sequence[float]]
"""``(lower, upper)`` of a box, a scalar or one value per variable."""

Prefetch = Callable[[list[np.ndarray]], None]
"""``fn(points)``: evaluate these points together ahead of the single calls of the objective
(which then read them from a cache); a pure speed-up, it must not change any value."""

POLLS: tuple[str, ...] = ("sequential", "batched")
"""Polling of the exploratory moves: the thesis's sequential first-improvement one, or the
complete poll of all 2n points at once."""


def _check_poll(poll: str) -> None:
    if poll not in POLLS:
        raise ValueError(f"poll: must be one of {', '.join(POLLS)} (got {poll!r})")


def box_projection(bounds: Bounds | None, n: int) -> Callable[[np.ndarray], np.ndarray] | None:
    """The projection onto the box ``bounds = (lower, upper)`` of ``n`` variables, or
    ``None`` without bounds (module docstring, *Hard bounds*).

    Examples
    --------
    >>> project = box_projection((0.2, 5.0), 2)
    >>> project(np.array([0.1, 7.0])).tolist()
    [0.2, 5.0]
    >>> box_projection(None, 2) is None
    True
    """
    if bounds is None:
        return None
    lo = np.broadcast_to(np.asarray(bounds[0], dtype=float), (n,)).copy()
    hi = np.broadcast_to(np.asarray(bounds[1], dtype=float), (n,)).copy()
    if not np.all(lo <= hi):
        raise ValueError(f"bounds: need lower <= upper (got {lo.tolist()}, {hi.tolist()})")

    def project(x: np.ndarray) -> np.ndarray:
        return np.clip(x, lo, hi)

    return project


@dataclass
class OptimizeResult:
    """Result of :func:`hooke_jeeves`, :func:`random_search` or :func:`seek`.

    Attributes
    ----------
    x : ndarray
        The best point found.
    fun : float
        The (penalized) objective there.
    nfev : int
        Number of distinct objective evaluations.
    nit : int
        Number of base-point improvements (HJ) or of random points (random search).
    success : bool
        ``True`` when the step tolerance was reached within the budget.
    message : str
    history : list of (ndarray, float)
        Every accepted base point and its objective, in order.
    improved_by_random_search : bool
        For :func:`seek`: whether the random search found a better point.
    """

    x: np.ndarray
    fun: float
    nfev: int
    nit: int
    success: bool
    message: str
    history: list[tuple[np.ndarray, float]] = field(default_factory=list)
    improved_by_random_search: bool = False

    def plot(self, ax: Any = None) -> Any:
        """Objective against accepted base point."""
        from suspension_lib import plotting

        if ax is None:
            _, ax = plotting.figure()
        ax.plot([f for _, f in self.history], marker=".")
        return plotting.label(ax, "accepted base point", "objective")


class _Counted:
    """Wrap an objective: cache by point, count distinct evaluations."""

    def __init__(self, fun: Objective, max_nfev: int) -> None:
        self.fun = fun
        self.max_nfev = max_nfev
        self.cache: dict[bytes, float] = {}

    @property
    def nfev(self) -> int:
        return len(self.cache)

    @property
    def exhausted(self) -> bool:
        return self.nfev >= self.max_nfev

    @staticmethod
    def key(x: np.ndarray) -> bytes:
        return np.round(x, 12).tobytes()

    def cached(self, x: np.ndarray) -> bool:
        return self.key(x) in self.cache

    def __call__(self, x: np.ndarray) -> float:
        key = self.key(x)
        if key not in self.cache:
            value = float(self.fun(x))
            self.cache[key] = value if np.isfinite(value) else np.inf
        return self.cache[key]


def exterior_penalty(fun: Objective, constraints: Sequence[Constraint], weight: float) -> Objective:
    """The penalized objective of eq. 6.4, ``U + r Σ H_i g_i²`` (constraints ``g_i ≥ 0``).

    Parameters
    ----------
    fun : callable
        The objective U(x).
    constraints : sequence of callables
        Each ``g_i(x)``, satisfied when ``≥ 0``.
    weight : float
        The penalty weight r (> 0).

    Examples
    --------
    >>> u = exterior_penalty(lambda x: x[0] ** 2, [lambda x: x[0] - 1.0], weight=10.0)
    >>> u([2.0]), u([0.0])
    (4.0, 10.0)
    """
    if not weight > 0:
        raise ValueError(f"weight: must be > 0 (got {weight})")

    def penalized(x: np.ndarray) -> float:
        violation = sum(min(0.0, float(g(x))) ** 2 for g in constraints)
        return float(fun(x)) + weight * violation

    return penalized


def is_feasible(x: np.ndarray, constraints: Sequence[Constraint]) -> bool:
    """``True`` when every ``g_i(x) ≥ 0``.

    Examples
    --------
    >>> is_feasible([2.0], [lambda x: x[0] - 1.0]), is_feasible([0.0], [lambda x: x[0] - 1.0])
    (True, False)
    """
    return all(float(g(x)) >= 0.0 for g in constraints)


def hooke_jeeves(
    fun: Objective,
    x0: Sequence[float],
    step: float | Sequence[float] = 0.1,
    min_step: float | Sequence[float] = 1e-3,
    reduction: float = 0.5,
    max_nfev: int = 5000,
    constraints: Sequence[Constraint] = (),
    penalty_weight: float = 1e6,
    keep_feasible: bool = True,
    poll: str = "sequential",
    prefetch: Prefetch | None = None,
    bounds: Bounds | None = None,
) -> OptimizeResult:
    """Minimize ``fun`` by Hooke-Jeeves pattern search (see the module docstring).

    Parameters
    ----------
    fun : callable
        Objective of an ndarray; ``inf`` or ``nan`` count as worse than anything finite.
    x0 : sequence of float
        Starting point.
    step, min_step : float or sequence of float
        Initial and final step per variable (same units as x).
    reduction : float
        Factor in (0, 1) applied to the steps after a failed exploration.
    max_nfev : int
        Budget of distinct evaluations.
    constraints : sequence of callables
        Inequality constraints ``g_i(x) ≥ 0``, handled by the exterior penalty (eq. 6.4).
    penalty_weight : float
        The weight r of the penalty.
    keep_feasible : bool
        Once at a feasible point, reject violating trial points.
    poll : {"sequential", "batched"}
        The thesis's first-improvement polling, or the complete poll (module docstring).
    prefetch : callable, optional
        With ``poll="batched"``: ``fn(points)`` evaluates the new points of a poll together
        (at most the evaluations left in the budget), before ``fun`` is called on each.
    bounds : (lower, upper), optional
        Hard bounds: every trial point is projected onto this box (module docstring);
        ``None`` (default) is the unbounded search.

    Returns
    -------
    OptimizeResult
        ``fun`` is the penalized objective at ``x``. Deterministic: no random numbers.
        ``nfev`` never exceeds ``max_nfev`` with ``poll="batched"`` (the sequential poll
        checks the budget after each variable, so it can end one evaluation over it).

    Examples
    --------
    >>> r = hooke_jeeves(lambda x: (x[0] - 1.0) ** 2 + (x[1] + 2.0) ** 2, [0.0, 0.0],
    ...                  step=0.5, min_step=1e-4)
    >>> [round(float(v), 3) for v in r.x], r.success
    ([1.0, -2.0], True)
    >>> b = hooke_jeeves(lambda x: (x[0] - 1.0) ** 2 + (x[1] + 2.0) ** 2, [0.0, 0.0],
    ...                  step=0.5, min_step=1e-4, poll="batched")
    >>> [round(float(v), 3) for v in b.x], b.success
    ([1.0, -2.0], True)
    >>> c = hooke_jeeves(lambda x: (x[0] - 1.0) ** 2 + (x[1] + 2.0) ** 2, [0.5, 0.5],
    ...                  step=0.5, min_step=1e-4, bounds=(0.2, 5.0))
    >>> [round(float(v), 3) for v in c.x]  # x_2 held at its lower bound
    [1.0, 0.2]
    """
    _check_poll(poll)
    x = np.asarray(x0, dtype=float).copy()
    n = x.size
    project = box_projection(bounds, n)
    if project is None:

        def clip(point: np.ndarray) -> np.ndarray:
            return point

    else:
        clip = project
        x = clip(x)
    steps = np.broadcast_to(np.asarray(step, dtype=float), (n,)).copy()
    tol = np.broadcast_to(np.asarray(min_step, dtype=float), (n,)).copy()
    if not 0.0 < reduction < 1.0:
        raise ValueError(f"reduction: must lie in (0, 1) (got {reduction})")
    if np.any(steps <= 0) or np.any(tol <= 0):
        raise ValueError("step, min_step: must be > 0")
    target = exterior_penalty(fun, constraints, penalty_weight) if constraints else fun
    f = _Counted(target, max_nfev)

    def value(point: np.ndarray, base_feasible: bool) -> float:
        if keep_feasible and base_feasible and constraints and not is_feasible(point, constraints):
            return np.inf
        return f(point)

    def explore_sequential(
        base: np.ndarray, f_base: float, feasible: bool
    ) -> tuple[np.ndarray, float]:
        point, best = base.copy(), f_base
        for i in range(n):
            for sign in (1.0, -1.0):
                trial = point.copy()
                trial[i] += sign * steps[i]
                trial = clip(trial)
                ft = value(trial, feasible)
                if ft < best:
                    point, best = trial, ft
                    break
            if f.exhausted:
                break
        return point, best

    def poll_points(base: np.ndarray) -> list[np.ndarray]:
        points = []
        for i in range(n):
            for sign in (1.0, -1.0):
                trial = base.copy()
                trial[i] += sign * steps[i]
                points.append(clip(trial))
        return points

    def fetch(points: list[np.ndarray]) -> None:
        if prefetch is None:
            return
        new, seen = [], set()
        for p in points:
            k = f.key(p)
            if k not in f.cache and k not in seen:
                seen.add(k)
                new.append(p)
        new = new[: max(f.max_nfev - f.nfev, 0)]
        if new:
            prefetch(new)

    def explore_batched(
        base: np.ndarray, f_base: float, feasible: bool
    ) -> tuple[np.ndarray, float]:
        trials = poll_points(base)
        fetch(trials)
        point, best = base.copy(), f_base
        for trial in trials:
            if f.exhausted and not f.cached(trial):
                break
            ft = value(trial, feasible)
            if ft < best:
                point, best = trial, ft
        return point, best

    explore = explore_sequential if poll == "sequential" else explore_batched

    base = x
    if poll == "batched":  # the start and its first poll in one call
        fetch([base, *poll_points(base)])
    f_base = f(base)
    feasible = not constraints or is_feasible(base, constraints)
    history = [(base.copy(), f_base)]
    nit = 0
    while np.any(steps >= tol) and not f.exhausted:
        new, f_new = explore(base, f_base, feasible)
        if f_new < f_base:
            # Pattern moves: keep jumping along the improving direction while it pays.
            while not f.exhausted:
                previous, base, f_base = base, new, f_new
                feasible = feasible or not constraints or is_feasible(base, constraints)
                nit += 1
                history.append((base.copy(), f_base))
                jump = clip(base + (base - previous))
                if poll == "batched":  # the jump and its poll in one call
                    fetch([jump, *poll_points(jump)])
                new, f_new = explore(jump, value(jump, feasible), feasible)
                if not f_new < f_base:
                    break
        else:
            steps *= reduction
    success = bool(np.all(steps < tol))
    return OptimizeResult(
        x=base,
        fun=f_base,
        nfev=f.nfev,
        nit=nit,
        success=success,
        message="step tolerance reached" if success else "evaluation budget exhausted",
        history=history,
    )


def random_search(
    fun: Objective,
    center: Sequence[float],
    half_width: float | Sequence[float],
    n_shots: int = 3,
    n_tests: int = 10,
    seed: int = 0,
    lower: float | Sequence[float] | None = None,
    max_nfev: int | None = None,
    prefetch: Prefetch | None = None,
    upper: float | Sequence[float] | None = None,
) -> OptimizeResult:
    """Evaluate seeded uniform random points in a box around ``center``.

    Parameters
    ----------
    fun : callable
        Objective (penalized if constrained).
    center : sequence of float
        Centre of the box (the optimum to test).
    half_width : float or sequence of float
        Half-width of the box per variable.
    n_shots, n_tests : int
        Rounds and points per round (OPTF's NSHOT = 3, NTEST = 10 are the natural choice).
    seed : int
        Seed of :func:`numpy.random.default_rng`; same seed, same points.
    lower : float or sequence, optional
        Lower clip of the sampled points (e.g. 0 for non-negative factors).
    upper : float or sequence, optional
        Upper clip of the sampled points (with ``lower``: the hard bounds of :func:`seek`).
    max_nfev : int, optional
        Most evaluations, the centre included (the points are drawn as without it, so a
        smaller budget takes a prefix of the same sequence).
    prefetch : callable, optional
        ``fn(points)``: evaluate all the random points together first (they do not depend
        on the values); the result is the same with or without it.

    Returns
    -------
    OptimizeResult
        The best point among the centre and the random points.

    Examples
    --------
    >>> r = random_search(lambda x: abs(x[0] - 0.3), [0.0], 1.0, seed=1)
    >>> r.nfev, r.fun < 0.3
    (31, True)
    """
    rng = np.random.default_rng(seed)
    c = np.asarray(center, dtype=float)
    w = np.broadcast_to(np.asarray(half_width, dtype=float), c.shape)
    points = []
    for _ in range(n_shots):
        for _ in range(n_tests):
            if max_nfev is not None and 1 + len(points) >= max_nfev:
                break
            x = c + w * rng.uniform(-1.0, 1.0, size=c.shape)
            if lower is not None:
                x = np.maximum(x, lower)
            if upper is not None:
                x = np.minimum(x, upper)
            points.append(x)
    if prefetch is not None:
        prefetch([c, *points])
    best_x, best_f = c.copy(), float(fun(c))
    history = [(best_x.copy(), best_f)]
    count = 1
    for x in points:
        fx = float(fun(x))
        count += 1
        if fx < best_f:
            best_x, best_f = x, fx
            history.append((best_x.copy(), best_f))
    return OptimizeResult(best_x, best_f, count, count - 1, True, "random search done", history)


def seek(
    fun: Objective,
    x0: Sequence[float],
    rmin: float | Sequence[float],
    rmax: float | Sequence[float],
    constraints: Sequence[Constraint] = (),
    initial_step_fraction: float = 0.1,
    final_step_fraction: float = 0.01,
    n_shots: int = 3,
    n_tests: int = 10,
    seed: int = 0,
    max_nfev: int = 5000,
    penalty_weight: float = 1e6,
    max_restarts: int = 3,
    max_total_nfev: int | None = None,
    poll: str = "sequential",
    prefetch: Prefetch | None = None,
    bounds: Bounds | None = None,
) -> OptimizeResult:
    """Hooke-Jeeves, then a random search around the optimum, restarting when it finds better.

    ``max_nfev`` bounds each pattern search (as the listings' budget per search);
    ``max_total_nfev``, when given, bounds the whole run, random searches included: each
    phase gets what is left, and the run stops when nothing is.

    The steps are fractions of the estimated range ``rmax - rmin`` (OPTF's F and G); the
    random box has the half-width of that range. As in :func:`hooke_jeeves`, a feasible
    optimum is only replaced by a feasible random point. RMIN/RMAX are not hard bounds (the
    thesis's optima lie far outside [0.5, 1.5]): they only scale the search. ``bounds`` are
    hard bounds (module docstring): both searches stay inside that box; ``None`` (default)
    is the unbounded search of the thesis reproduction.

    Examples
    --------
    >>> r = seek(lambda x: (x[0] - 1.2) ** 2, [1.0], 0.5, 1.5, constraints=[lambda x: x[0]])
    >>> round(float(r.x[0]), 2), r.improved_by_random_search
    (1.2, False)
    >>> b = seek(lambda x: (x[0] - 1.2) ** 2, [1.0], 0.5, 1.5, constraints=[lambda x: x[0]],
    ...          poll="batched")
    >>> round(float(b.x[0]), 2)
    1.2
    >>> c = seek(lambda x: (x[0] - 1.2) ** 2, [1.0], 0.5, 1.5, bounds=(0.2, 1.1))
    >>> round(float(c.x[0]), 2)
    1.1
    """
    _check_poll(poll)
    batched = prefetch if poll == "batched" else None
    if bounds is not None:
        box_projection(bounds, np.size(x0))  # validate
    clip_lo, clip_hi = (None, None) if bounds is None else bounds
    lo = np.asarray(rmin, dtype=float)
    hi = np.asarray(rmax, dtype=float)
    span = np.broadcast_to(hi - lo, np.shape(x0))
    target = exterior_penalty(fun, constraints, penalty_weight) if constraints else fun
    total = 0

    def budget() -> int:
        left = max_nfev if max_total_nfev is None else min(max_nfev, max_total_nfev - total)
        return max(left, 0)

    result = hooke_jeeves(
        fun,
        x0,
        step=initial_step_fraction * span,
        min_step=final_step_fraction * span,
        max_nfev=max(budget(), 1),
        constraints=constraints,
        penalty_weight=penalty_weight,
        poll=poll,
        prefetch=batched,
        bounds=bounds,
    )
    total += result.nfev
    improved = False

    def probe_target(x: np.ndarray) -> float:
        # Like the pattern search: once feasible, a violating random point counts as worse.
        if constraints and is_feasible(result.x, constraints) and not is_feasible(x, constraints):
            return np.inf
        return target(x)

    for restart in range(max_restarts + 1):
        if max_total_nfev is not None and total >= max_total_nfev:
            break
        probe = random_search(
            probe_target,
            result.x,
            0.5 * span,
            n_shots=n_shots,
            n_tests=n_tests,
            seed=seed + restart,
            max_nfev=None if max_total_nfev is None else max_total_nfev - total,
            prefetch=batched,
            lower=clip_lo,
            upper=clip_hi,
        )
        total += probe.nfev
        if not probe.fun < result.fun or restart == max_restarts:
            break
        improved = True
        if budget() < 1:
            result = probe if probe.fun < result.fun else result
            break
        again = hooke_jeeves(
            fun,
            probe.x,
            step=initial_step_fraction * span,
            min_step=final_step_fraction * span,
            max_nfev=budget(),
            constraints=constraints,
            penalty_weight=penalty_weight,
            poll=poll,
            prefetch=batched,
            bounds=bounds,
        )
        total += again.nfev
        if again.fun < result.fun:
            again.history = result.history + again.history
            result = again
    result.nfev = total
    result.improved_by_random_search = improved
    return result
