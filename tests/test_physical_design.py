"""Design problems with the physical model: ride-height constraints, unchanged listing problems,
random starts, and ``--model`` on ``optimize``, ``sweep`` and ``stochastic``."""

from __future__ import annotations

import json

import numpy as np
import pytest

from suspension_lib import params, thesis
from suspension_lib.cli import main as cli
from suspension_lib.design import FACTOR_ORDER, chapter6_problem, objectives
from suspension_lib.design.problem import INVALID_OBJECTIVE, DesignProblem
from suspension_lib.design.search import factor_range_violations, random_start_optima
from suspension_lib.model import physical
from suspension_lib.stochastic.problem import (
    TABLE_7_4_VARIABLES,
    StochasticProblem,
    thesis_ratios,
)

SAG_MARGINS = ("sag_min_margin_percent", "sag_max_margin_percent")

#: The listing problems' objectives at all factors 1.0 and at the thesis's optima (Tables 6.1
#: and 7.4), computed with main's code (5ed438e) before the physical problems were added: the
#: listing path must give them to the bit.
LISTING_PINS: dict[str, tuple[float, float]] = {
    "frequency": (13.091254210079637, 3.8652548743849864),
    "time": (254.2019593264132, 250.68975804381236),
    "stochastic": (12.008415789624895, 1386.4673413576295),
}


def _sets():
    return {
        "frequency": params.load("optf"),
        "time": params.load("optt").with_alternative("mass_kg", "text"),
    }


def _thesis_x(domain: str) -> list[float]:
    t61 = thesis.load_table("6.1").set_index("parameter")
    col = {"frequency": "optimal_frequency", "time": "optimal_time"}[domain]
    return [float(t61.loc[f, col] / t61.loc[f, "existing"]) for f in FACTOR_ORDER]


def test_ride_height_band_is_sourced():
    band = physical.load_ride_height()
    assert (band.sag_min_percent, band.sag_max_percent) == (25.0, 35.0)
    assert all("Thede" in band.sources[k] for k in ("sag_min_percent", "sag_max_percent"))


def test_sag_margins_signs():
    optf, optt = params.load("optf").system, params.load("optt").system
    m = physical.sag_margins_percent(optf)  # 44.5 %: too much sag
    assert m["sag_max_margin_percent"] < 0 < m["sag_min_margin_percent"]
    m = physical.sag_margins_percent(optt)  # 25.3 %: inside the band
    assert m["sag_min_margin_percent"] > 0 and m["sag_max_margin_percent"] > 0


@pytest.mark.parametrize("domain", ["frequency", "time"])
def test_listing_problem_unchanged(domain):
    """The listing problem (the default) has no ride-height margin and the listing's values."""
    base = _sets()[domain].system
    p = chapter6_problem(base, domain)
    assert not set(SAG_MARGINS) & set(p.margins)
    fn = {"frequency": objectives.frequency_objective, "time": objectives.time_objective}[domain]
    x = _thesis_x(domain)
    explicit = fn(p.system(x), base=base) if domain == "frequency" else fn(p.system(x))
    assert p.evaluate(x) == explicit
    assert "sag_percent" not in p.evaluate(x)
    assert chapter6_problem(base, domain, model="listing").evaluate(x) == p.evaluate(x)


@pytest.mark.parametrize("domain", ["frequency", "time", "stochastic"])
def test_listing_objectives_bit_for_bit(domain):
    """Objective values of the listing problems at 1.0 and at the thesis's optima, as on main."""
    at_one, at_thesis = LISTING_PINS[domain]
    if domain == "stochastic":
        p = StochasticProblem(
            params.load("stochastic").system, variables=TABLE_7_4_VARIABLES, weight_D=1.0
        )
        r = thesis_ratios(thesis.load_table("7.4"))
        x = [float(r[v]) for v in TABLE_7_4_VARIABLES]
    else:
        p = chapter6_problem(_sets()[domain].system, domain)
        x = _thesis_x(domain)
    assert p.objective([1.0] * 5) == at_one
    assert p.objective(x) == at_thesis


def test_physical_frequency_problem_constraints():
    base = params.load("optf").system
    p = chapter6_problem(base, "frequency", model="physical")
    assert p.margins == (*SAG_MARGINS, "bottom_out_margin_m")
    parts = p.evaluate([1.0] * 5)
    # the existing design sags 44.5 %: outside the band, infeasible; the lower bound inactive
    assert parts["sag_max_margin_percent"] < 0 < parts["sag_min_margin_percent"]
    assert not p.feasible([1.0] * 5)
    # a stiffer spring brings the sag into the band: both sag margins inactive
    x = [1.0, 1.0, 1.8, 1.0, 1.0]
    parts = p.evaluate(x)
    assert parts["sag_min_margin_percent"] > 0 and parts["sag_max_margin_percent"] > 0
    assert 25.0 < parts["sag_percent"] < 35.0
    assert parts["bottom_out_margin_m"] == pytest.approx(
        objectives.bottom_out_margin_m(p.system(x)), abs=0.0
    )


def test_physical_time_problem_constraints():
    base = _sets()["time"].system  # 28.8 kg: 20.7 % sag, below the band
    p = chapter6_problem(base, "time", model="physical")
    assert p.margins == ("travel_margin_m", *SAG_MARGINS)
    parts = p.evaluate([1.0] * 5)
    assert parts["sag_min_margin_percent"] < 0 < parts["sag_max_margin_percent"]
    assert parts["travel_margin_m"] == parts["bottom_out_margin_m"]
    assert not p.feasible([1.0] * 5)
    softer = [1.0, 1.0, 0.7, 1.0, 1.0]
    assert p.evaluate(softer)["sag_min_margin_percent"] > 0


def test_physical_problem_refuses_guide_friction():
    rig = params.load("optf").system.replace(guide_friction_N=10.0)
    with pytest.raises(ValueError, match="guide_friction_N"):
        chapter6_problem(rig, "frequency", model="physical")
    with pytest.raises(ValueError, match="model"):
        chapter6_problem(rig, "frequency", model="nonsense")


def test_physical_stochastic_problem():
    base = params.load("stochastic").system
    p = StochasticProblem(base, variables=TABLE_7_4_VARIABLES, weight_D=1.0, model="physical")
    assert p.margins == ("stroke_margin_m", *SAG_MARGINS)
    parts = p.evaluate([1.0] * 5)
    assert 25.0 < parts["sag_percent"] < 35.0 and p.feasible([1.0] * 5)
    sag = physical.static_sag_m(base)
    assert parts["stroke_margin_m"] == pytest.approx(
        min(sag, base.max_travel_m - sag) - 3 * parts["rms_displacement_m"]
    )
    # a much softer spring: more sag than the band allows
    soft = [0.3, 1.0, 1.0, 1.0, 1.0]  # k, V0, Fseal, T, P0
    assert p.evaluate(soft)["sag_max_margin_percent"] < 0 and not p.feasible(soft)
    # no spring and little air: the sag passes the travel, a design the model cannot use
    assert p.objective([0.0, 1.0, 1.0, 1.0, 0.05]) == INVALID_OBJECTIVE


def test_about_equilibrium_is_the_increment():
    """About the sag, the listing-form air force is the charged air spring's increment."""
    from suspension_lib.model.forces import air_spring_force_N

    s = params.load("stochastic").system
    e = physical.about_equilibrium(s)
    zs = physical.static_sag_m(s)
    mrt, a, v0 = s.air_gas_constant_J, s.air_area_m2, s.air_volume_m3
    for u in (-0.02, 0.01, 0.05):
        charged = a * mrt * (1 / (v0 - a * (zs + u)) - 1 / (v0 - a * zs))
        assert air_spring_force_N(e, u) == pytest.approx(charged, rel=1e-12)


def test_random_starts_and_factor_range():
    base = params.load("optf").system

    def u(system):
        c = system.spring_rate_N_per_m / base.spring_rate_N_per_m
        return {"objective": 1.0 + (c - 1.7) ** 2}

    rs = random_start_optima(
        DesignProblem(base, u, variables=("k",)), {"k": (0.3, 3.0)}, seeds=(0, 1), max_nfev=200
    )
    assert len(rs.optima) == 2 and rs.starts[0] != rs.starts[1]
    assert rs.spread_percent() < 2.0 and rs.best.factors["k"] == pytest.approx(1.7, abs=0.02)
    assert factor_range_violations({"k": 0.19, "T": 5.0, "V0": 5.01}) == [
        "k × 0.19 (< 0.2)",
        "V0 × 5.01 (> 5)",
    ]


def run_json(capsys, *args: str, status: int = 0) -> dict:
    assert cli.main(list(args)) == status
    return json.loads(capsys.readouterr().out)


def test_cli_optimize_model(capsys):
    code = cli.main(
        [
            "optimize",
            "time",
            "optt",
            "--vars",
            "k",
            "--max-nfev",
            "4",
            "--model",
            "physical",
            "--json",
        ]
    )
    out = json.loads(capsys.readouterr().out)
    assert code in (0, 1)  # 1: an infeasible optimum, possible with so small a budget
    assert out["model"] == "physical" and 0 < out["sag_percent"] < 100
    assert {"sag_m", "bottom_out_margin_m"} <= set(out)
    code = cli.main(["optimize", "time", "optt", "--vars", "k", "--max-nfev", "2", "--json"])
    listing = json.loads(capsys.readouterr().out)
    assert listing["model"] == "listing" and "sag_percent" not in listing


def test_cli_optimize_model_refuses_batched(capsys):
    code = cli.main(["optimize", "frequency", "optf", "--model", "physical", "--poll", "batched"])
    assert code == 2 and "batched" in capsys.readouterr().err


def test_cli_sweep_model(capsys, tmp_path):
    out = tmp_path / "s.csv"
    code = cli.main(
        [
            "sweep",
            "optt",
            "--objective",
            "time",
            "--vary",
            "k=0.9:1.1:2",
            "--workers",
            "0",
            "--out",
            str(out),
            "--model",
            "physical",
        ]
    )
    assert code == 0
    import pandas as pd

    frame = pd.read_csv(out, comment="#")
    assert "sag_percent" in frame.columns and (frame["status"] == "ok").all()
    expected = objectives.time_objective(
        params.load("optt").system.replace(
            spring_rate_N_per_m=0.9 * params.load("optt").system.spring_rate_N_per_m
        ),
        model="physical",
    )
    assert frame["objective"].iloc[0] == pytest.approx(expected["objective"], rel=1e-12)


def test_cli_stochastic_model(capsys):
    out = run_json(
        capsys,
        "stochastic",
        "stochastic",
        "--spectrum",
        "field",
        "--method",
        "DHLFM",
        "--model",
        "physical",
        "--json",
    )
    assert out["model"] == "physical"
    assert out["sag_percent"] == pytest.approx(
        physical.sag_percent(params.load("stochastic").system)
    )
    listing = run_json(
        capsys, "stochastic", "stochastic", "--spectrum", "field", "--method", "DHLFM", "--json"
    )
    assert listing["model"] == "listing" and "sag_m" not in listing
    assert listing["errors"] != out["errors"]
    assert np.all(np.isfinite(out["methods"]["DHLFM"]["ms_acceleration"]))


def test_cli_stochastic_refuses_two_masses(capsys):
    code = cli.main(["stochastic", "stochastic", "--spectrum", "field", "--model", "physical-2dof"])
    assert code == 2
    assert "one mass" in capsys.readouterr().err


#: optimize_design(method="seek", seed=1, max_nfev=40, max_total_nfev=60) of the listing
#: problems, computed with main's code (efc0f70) before the hard bounds were added: the
#: default (no bounds) must give them to the bit.
LISTING_SEARCH_PINS: dict[str, tuple[float, dict[str, float]]] = {
    "frequency": (
        3.4677110887094913,
        {
            "T": 0.05052483042117761,
            "Thyd": 0.9822123881993365,
            "k": 0.7947158621961736,
            "Fseal": 0.3227169069454374,
            "V0": 1.6895020620840486,
        },
    ),
    "time": (
        215.13025122101385,
        {
            "T": 1.3000000000000003,
            "Thyd": 0.7000000000000001,
            "k": 0.8,
            "Fseal": 1.0750000000000002,
            "V0": 1.2000000000000002,
        },
    ),
}


@pytest.mark.parametrize("domain", ["frequency", "time"])
def test_listing_searches_unchanged_by_the_bounds_option(domain):
    from suspension_lib.design import optimize_design

    objective, factors = LISTING_SEARCH_PINS[domain]
    for extra in ({}, {"bounds": None}):
        p = chapter6_problem(_sets()[domain].system, domain)
        o = optimize_design(p, method="seek", seed=1, max_nfev=40, max_total_nfev=60, **extra)
        assert o.objective_final == objective
        assert o.factors == factors


def _evaluated_points(problem):
    return [np.frombuffer(key, dtype=float) for key in problem._cache]


@pytest.mark.parametrize("method", ["seek", "hooke_jeeves"])
def test_bounded_physical_search_never_leaves_the_box(method):
    from suspension_lib.design.search import PLAUSIBLE_FACTOR_RANGE, active_bounds

    low, high = PLAUSIBLE_FACTOR_RANGE
    p = chapter6_problem(_sets()["time"].system, "time", model="physical")
    box = {f: (0.25, 4.9) for f in p.variables}
    rs = random_start_optima(
        p,
        box,
        seeds=(0, 1),
        method=method,
        max_nfev=40,
        max_total_nfev=60,
        bounds=PLAUSIBLE_FACTOR_RANGE,
    )
    points = _evaluated_points(p)
    assert len(points) > 40
    assert all(np.all(x >= low) and np.all(x <= high) for x in points)
    for o in rs.optima:
        assert not factor_range_violations(o.factors)
        hit = active_bounds(o.factors, p.variables)
        assert all(o.factors[f] in (low, high) for f in hit)


def test_bounded_search_presses_on_the_bound_and_stays_inside():
    from suspension_lib.design import optimize_design

    base = params.load("optf").system
    seen = []

    def wants_no_damper(system):  # smallest at T = 0, k = 10: both outside [0.2, 5]
        t = (
            system.quadratic_damping_compression_kg_per_m
            / base.quadratic_damping_compression_kg_per_m
        )
        k = system.spring_rate_N_per_m / base.spring_rate_N_per_m
        seen.append((t, k))
        return {"objective": t**2 + (k - 10.0) ** 2}

    p = DesignProblem(base, wants_no_damper, variables=("T", "k"))
    free = optimize_design(p, max_nfev=300)
    assert free.factors["T"] < 0.2 or free.factors["k"] > 5.0
    seen.clear()
    p = DesignProblem(base, wants_no_damper, variables=("T", "k"))
    boxed = optimize_design(p, max_nfev=300, bounds=(0.2, 5.0))
    assert boxed.factors["T"] == 0.2 and boxed.factors["k"] == 5.0
    assert all(0.2 - 1e-12 <= t <= 5.0 + 1e-12 and 0.2 - 1e-12 <= k <= 5.0 + 1e-12 for t, k in seen)
