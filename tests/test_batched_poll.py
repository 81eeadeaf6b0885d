"""Batched (complete) polling of the pattern search and batched evaluation of U_f (issue 15)."""

from __future__ import annotations

import numpy as np
import pytest

from suspension_lib import params
from suspension_lib.design import hooke_jeeves as hj
from suspension_lib.design import objectives
from suspension_lib.design.problem import DesignProblem, chapter6_problem
from suspension_lib.design.search import optimize_design
from suspension_lib.performance import indices


def _convex(x):
    return float((x[0] - 1.3) ** 2 + 2.0 * (x[1] + 0.7) ** 2 + 0.5 * (x[2] - 0.2) ** 2)


class _Batch:
    """An objective counting its single calls and its batches."""

    def __init__(self):
        self.single = 0
        self.batches: list[int] = []
        self.cache: dict[bytes, float] = {}

    def __call__(self, x):
        key = np.round(np.asarray(x, float), 12).tobytes()
        if key not in self.cache:
            self.single += 1
            self.cache[key] = _convex(x)
        return self.cache[key]

    def prefetch(self, points):
        self.batches.append(len(points))
        for p in points:
            self.cache[np.round(np.asarray(p, float), 12).tobytes()] = _convex(p)


def test_batched_and_sequential_find_the_same_optimum_of_a_convex_function():
    kw = dict(step=0.4, min_step=1e-6, max_nfev=20000)
    seq = hj.hooke_jeeves(_convex, [0.0, 0.0, 0.0], **kw)
    fun = _Batch()
    bat = hj.hooke_jeeves(fun, [0.0, 0.0, 0.0], poll="batched", prefetch=fun.prefetch, **kw)
    assert seq.success and bat.success
    np.testing.assert_allclose(seq.x, [1.3, -0.7, 0.2], atol=1e-5)
    np.testing.assert_allclose(bat.x, seq.x, atol=1e-5)
    assert bat.fun < 1e-9
    # Every value came from a batch, in batches of up to 2n + 1 points.
    assert fun.single == 0
    assert max(fun.batches) <= 7
    # The complete poll is a different path: history monotone, not the sequential one.
    values = [f for _, f in bat.history]
    assert all(b < a for a, b in zip(values, values[1:], strict=False))


def test_batched_without_prefetch_is_the_same_search():
    kw = dict(step=0.4, min_step=1e-5, poll="batched")
    fun = _Batch()
    a = hj.hooke_jeeves(_convex, [0.0, 0.0, 0.0], **kw)
    b = hj.hooke_jeeves(fun, [0.0, 0.0, 0.0], prefetch=fun.prefetch, **kw)
    np.testing.assert_array_equal(a.x, b.x)
    assert a.nfev == b.nfev and a.fun == b.fun


@pytest.mark.parametrize("max_nfev", [1, 2, 7, 13, 50])
def test_batched_budget_is_an_upper_bound(max_nfev):
    fun = _Batch()
    res = hj.hooke_jeeves(
        fun,
        [0.0, 0.0, 0.0],
        step=0.4,
        min_step=1e-9,
        max_nfev=max_nfev,
        poll="batched",
        prefetch=fun.prefetch,
    )
    assert res.nfev <= max_nfev
    assert len(fun.cache) <= max_nfev  # the prefetch never runs past the budget either
    assert res.message == "evaluation budget exhausted"


@pytest.mark.parametrize("poll", hj.POLLS)
@pytest.mark.parametrize("total", [5, 23, 60])
def test_seek_total_budget_is_an_upper_bound(poll, total):
    fun = _Batch()
    res = hj.seek(
        fun,
        [0.0, 0.0, 0.0],
        rmin=-1,
        rmax=1,
        max_nfev=1000,
        max_total_nfev=total,
        poll=poll,
        prefetch=fun.prefetch,
    )
    # The sequential poll checks the budget after each variable (one evaluation over at most).
    assert res.nfev <= total + (1 if poll == "sequential" else 0)
    if poll == "batched":
        assert len(fun.cache) <= total


def test_batched_seek_is_deterministic_and_random_search_prefetch_changes_nothing():
    def bimodal(x):
        return float(min((x[0] + 1.0) ** 2 + 0.3, (x[0] - 2.0) ** 2) + 0.1 * x[1] ** 2)

    runs = [
        hj.seek(bimodal, [-1.2, 0.5], rmin=[-2, -1], rmax=[4, 1], seed=7, poll="batched")
        for _ in range(2)
    ]
    np.testing.assert_array_equal(runs[0].x, runs[1].x)
    assert runs[0].nfev == runs[1].nfev and runs[0].history[-1][1] == runs[1].history[-1][1]
    np.testing.assert_allclose(runs[0].x, [2.0, 0.0], atol=0.05)
    seen = []
    a = hj.random_search(bimodal, [0.0, 0.0], 1.0, seed=3, max_nfev=17)
    b = hj.random_search(bimodal, [0.0, 0.0], 1.0, seed=3, max_nfev=17, prefetch=seen.extend)
    np.testing.assert_array_equal(a.x, b.x)
    assert a.nfev == b.nfev == len(seen) == 17


def test_bad_poll():
    with pytest.raises(ValueError, match="poll"):
        hj.hooke_jeeves(_convex, [0.0, 0.0, 0.0], poll="parallel")


def test_batched_indices_are_the_single_ones_to_the_bit():
    optf = params.load("optf").system
    designs = [
        optf,
        optf.replace(spring_rate_N_per_m=0.5 * optf.spring_rate_N_per_m),
        optf.replace(seal_friction_N=0.3 * optf.seal_friction_N),
    ]
    batch = indices.frequency_indices(designs, params_unscaled=optf)
    for design, r in zip(designs, batch, strict=True):
        one = indices.frequency_index(design, params_unscaled=optf)
        assert r.objective == one.objective
        np.testing.assert_array_equal(r.index, one.index)
        np.testing.assert_array_equal(r.periods, one.periods)
        assert r.max_abs_relative_displacement_m == one.max_abs_relative_displacement_m
    assert indices.frequency_indices([]) == []
    own = indices.frequency_indices(designs[1:2])[0]  # f1 from the design itself
    assert own.fundamental_hz == indices.frequency_index(designs[1]).fundamental_hz
    parts = objectives.frequency_objectives(designs, base=optf)
    assert parts[2] == objectives.frequency_objective(designs[2], base=optf)


def test_evaluate_many_counts_caches_and_reports_progress():
    seen = []
    problem = chapter6_problem(params.load("optf").system, "frequency", on_evaluate=seen.append)
    xs = [np.ones(5), np.array([1.1, 1, 1, 1, 1]), np.ones(5), np.array([-1.0, 1, 1, 1, 1])]
    out = problem.evaluate_many(xs)
    assert problem.evaluations == 2 and seen == [1, 2]
    assert out[0] is out[2] and out[3]["objective"] == 1e9
    assert problem.objective(np.array([1.1, 1, 1, 1, 1])) == out[1]["objective"]
    single = chapter6_problem(params.load("optf").system, "frequency")
    assert single.evaluate(np.array([1.1, 1, 1, 1, 1])) == out[1]
    assert problem.within_bounds(np.ones(5))
    assert not problem.within_bounds(np.array([1.0, 1, 1, 1, 0.5]))  # V0 below its floor
    assert not problem.within_bounds(np.array([-0.1, 1, 1, 1, 1]))  # T below 0


def test_batched_design_search_respects_the_budget_and_reports_progress():
    seen = []
    base = params.load("optf").system
    problem = chapter6_problem(base, "frequency", variables=("k", "T"), on_evaluate=seen.append)
    opt = optimize_design(problem, max_nfev=25, max_total_nfev=25, poll="batched")
    assert opt.nfev <= 25
    assert seen == list(range(1, len(seen) + 1)) and len(seen) <= 1 + 25  # the start is extra
    again = optimize_design(
        chapter6_problem(base, "frequency", variables=("k", "T")),
        max_nfev=25,
        max_total_nfev=25,
        poll="batched",
    )
    assert again.factors == opt.factors and again.objective_final == opt.objective_final
    assert opt.objective_final < opt.objective_initial


def test_injected_problem_without_batch_objective_works_batched():
    base = params.load("optf").system

    def u(system):
        return {"objective": (system.spring_rate_N_per_m / base.spring_rate_N_per_m - 0.8) ** 2}

    opt = optimize_design(DesignProblem(base, u, variables=("k",)), max_nfev=200, poll="batched")
    assert round(opt.factors["k"], 2) == 0.8


def test_optimize_cli_batched_poll(capsys):
    import json

    from suspension_lib.cli import main as cli

    args = ["optimize", "frequency", "optf", "--vars", "k,T", "--max-nfev", "30", "--json"]
    assert cli.main([*args, "--poll", "batched"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["poll"] == "batched" and out["nfev"] <= 30
    assert out["objective_final"] <= out["objective_initial"]
    assert cli.main([*args, "--poll", "complete"]) == 2
    assert "--poll" in capsys.readouterr().err


def test_optimize_cli_steady_state_option(capsys):
    """U_f of the listing model takes the accelerated steady states by default; --steady-state
    listing is the thesis's settling (the book's ch6 problem, to the bit); the option is
    refused where it does not apply."""
    import json

    from suspension_lib.cli import main as cli

    args = ["optimize", "frequency", "optf", "--vars", "k", "--max-nfev", "6", "--json"]
    assert cli.main(args) == 0
    fast = json.loads(capsys.readouterr().out)
    assert cli.main([*args, "--steady-state", "listing"]) == 0
    listing = json.loads(capsys.readouterr().out)
    assert fast["steady_state"] == "accelerated" and listing["steady_state"] == "listing"
    book = chapter6_problem(params.load("optf").system, "frequency", variables=("k",))
    assert listing["objective_initial"] == book.objective(np.ones(1))
    assert fast["objective_initial"] == pytest.approx(listing["objective_initial"], rel=1e-3)
    assert cli.main(["optimize", "time", "optf", "--steady-state", "accelerated"]) == 2
    assert "only for U_f (frequency) of the listing and the physical" in capsys.readouterr().err
    two = ["optimize", "frequency", "optf", "--model", "physical-2dof"]
    assert cli.main([*two, "--steady-state", "accelerated", "--max-nfev", "2"]) == 2
    assert "--steady-state accelerated: only for" in capsys.readouterr().err
