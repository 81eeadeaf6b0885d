"""design.search.polished_optimum: the iterated local search that polishes an optimum (#13)."""

from __future__ import annotations

import numpy as np
import pytest

from suspension_lib import params
from suspension_lib.design.problem import DesignProblem
from suspension_lib.design.search import (
    DesignOptimum,
    optimize_design,
    polished_optimum,
)
from suspension_lib.params import ParameterError

BASE = params.load("optf").system
BOX = (0.2, 5.0)


def _factors(system) -> tuple[float, float]:
    k = system.spring_rate_N_per_m / BASE.spring_rate_N_per_m
    f = system.seal_friction_N / BASE.seal_friction_N
    return k, f


def corner_problem() -> DesignProblem:
    """Minimize the Fseal factor subject to k + Fseal >= 2: oblique to the axes, the
    coordinate search stalls on the constraint; the optimum is Fseal = 0.2 (k >= 1.8)."""

    def u(system):
        k, f = _factors(system)
        return {"objective": f, "margin": k + f - 2.0}

    return DesignProblem(BASE, u, variables=("k", "Fseal"), margins=("margin",))


def bowl_problem() -> DesignProblem:
    """A smooth bowl with its minimum outside the box (k = 7): the box must hold."""

    def u(system):
        k, f = _factors(system)
        return {"objective": (k - 7.0) ** 2 + (f - 0.6) ** 2}

    return DesignProblem(BASE, u, variables=("k", "Fseal"))


def test_escapes_a_constraint_corner_where_hooke_jeeves_stalls():
    p = corner_problem()
    hj = optimize_design(p, method="hooke_jeeves", bounds=BOX)
    assert hj.feasible and hj.objective_final == pytest.approx(1.0)  # stalled at (1, 1)
    pol = polished_optimum(p, hj, seed=0, max_nfev=400)
    assert pol.feasible
    assert pol.objective_final < 0.5 * hj.objective_final
    assert pol.objective_final == pytest.approx(0.2, abs=0.02)
    assert pol.improved_by_random_search
    assert pol.method == "polish"
    assert pol.history[0] == pytest.approx(hj.objective_final)
    assert all(b <= a for a, b in zip(pol.history, pol.history[1:], strict=False))


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_never_worse_than_its_start(seed):
    for make in (corner_problem, bowl_problem):
        p = make()
        rng = np.random.default_rng(seed)
        start = {"k": float(rng.uniform(1.0, 3.0)), "Fseal": float(rng.uniform(1.0, 3.0))}
        u0 = p.objective([start["k"], start["Fseal"]])
        feasible0 = p.feasible([start["k"], start["Fseal"]])
        pol = polished_optimum(p, start, seed=seed, max_nfev=150)
        assert pol.objective_initial == pytest.approx(u0)
        if feasible0:
            assert pol.feasible
            assert pol.objective_final <= u0


def test_an_optimum_is_kept_when_nothing_is_better():
    p = bowl_problem()
    start = {"k": 5.0, "Fseal": 0.6}  # the box optimum
    pol = polished_optimum(p, start, seed=0, max_nfev=200)
    assert pol.factors["k"] == 5.0 and pol.factors["Fseal"] == 0.6
    assert not pol.improved_by_random_search
    assert pol.history == [pol.objective_final]


def test_stays_in_the_box():
    p = bowl_problem()
    seen: list[np.ndarray] = []
    p.on_evaluate = lambda n: None
    evaluate = p.evaluate

    def spy(x):
        seen.append(np.asarray(x, float).copy())
        return evaluate(x)

    p.evaluate = spy  # type: ignore[method-assign]
    pol = polished_optimum(p, {"k": 4.8, "Fseal": 0.25}, bounds=BOX, seed=0, max_nfev=200)
    assert BOX[0] <= pol.factors["k"] <= BOX[1]
    assert BOX[0] <= pol.factors["Fseal"] <= BOX[1]
    assert pol.factors["k"] == pytest.approx(5.0)  # pressed against the upper bound
    assert seen and all(np.all(x >= BOX[0]) and np.all(x <= BOX[1]) for x in seen)


def test_a_start_outside_the_box_is_clipped():
    pol = polished_optimum(bowl_problem(), {"k": 9.0, "Fseal": 0.1}, seed=0, max_nfev=50)
    assert BOX[0] <= pol.factors["Fseal"] <= BOX[1] and pol.factors["k"] <= BOX[1]


def test_deterministic_with_a_seed():
    def run(seed: int) -> DesignOptimum:
        p = corner_problem()
        return polished_optimum(p, {"k": 1.0, "Fseal": 1.0}, seed=seed, max_nfev=120)

    a, b = run(3), run(3)
    assert a.factors == b.factors and a.history == b.history and a.nfev == b.nfev


def test_budget_bounds_the_polish():
    small = polished_optimum(corner_problem(), {"k": 1.0, "Fseal": 1.0}, seed=0, max_nfev=60)
    large = polished_optimum(corner_problem(), {"k": 1.0, "Fseal": 1.0}, seed=0, max_nfev=400)
    # only the last pattern search can overrun (by its uncounted infeasible trials)
    assert 60 <= small.nfev <= 2 * 60
    assert large.nfev > small.nfev and large.objective_final <= small.objective_final


@pytest.mark.parametrize(
    "options",
    [{"bounds": (1.0, 0.5)}, {"shrink": 1.0}, {"min_half_width_fraction": 0.1}],
)
def test_bad_options_raise(options):
    with pytest.raises(ParameterError):
        polished_optimum(bowl_problem(), {"k": 1.0, "Fseal": 1.0}, **options)
