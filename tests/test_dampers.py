"""Checks of the chapter 3 damper models (fork eqs. 2.1–2.18, shock eqs. 2.19–2.37) and the rig."""

from __future__ import annotations

import argparse
import json
import math

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import quad

from suspension_lib.cli import damper as commands
from suspension_lib.dampers import (
    ForkDamperParams,
    ShockParams,
    fork,
    load_damper_set,
    resolve_damper_path,
    rig,
    shock,
    tables,
)
from suspension_lib.params import PROVENANCE_KINDS, ParameterError

FORK = ForkDamperParams.load()
SHOCK = ShockParams.load()
FAST = 1e-4  # valve time step for tests, s (ΔF changes < 0.01 % against 2.5e-5 s)


# --- fork: laminar annulus flow --------------------------------------------------------------


def _poiseuille_annulus_quad(a: float, b: float, gradient: float, mu: float) -> float:
    """Q = ∫ 2πr u(r) dr of the annular Hagen–Poiseuille profile, integrated numerically.

    u(r) = G/(4μ) [a² − r² − (a² − b²) ln(a/r) / ln(a/b)], G = −dp/dℓ; u(a) = u(b) = 0.
    """
    g = -gradient

    def u(r: float) -> float:
        return g / (4 * mu) * (a**2 - r**2 - (a**2 - b**2) * math.log(a / r) / math.log(a / b))

    return quad(lambda r: 2 * math.pi * r * u(r), b, a, epsabs=0, epsrel=1e-10, limit=200)[0]


@settings(max_examples=60, deadline=None, derandomize=True)
@given(
    b=st.floats(1e-3, 0.05),
    gap_ratio=st.floats(1e-3, 2.0),
    gradient=st.floats(-1e8, -1e2),
    mu=st.floats(1e-3, 1.0),
)
def test_annulus_flow_matches_integrated_velocity_profile(b, gap_ratio, gradient, mu):
    a = b * (1 + gap_ratio)
    expected = _poiseuille_annulus_quad(a, b, gradient, mu)
    assert fork.annulus_flow_rate(a, b, gradient, mu) == pytest.approx(expected, rel=1e-6)
    assert expected > 0  # flow runs down the pressure gradient


def test_annulus_formula_is_the_radius_form():
    # narrow gap → plane slot: Q = (2π r) δ³ G / (12 μ), with r the radius
    b, delta, g, mu = 0.01, 1e-5, 1e6, 0.02
    slot = 2 * math.pi * (b + delta / 2) * delta**3 * g / (12 * mu)
    assert fork.annulus_flow_rate(b + delta, b, -g, mu) == pytest.approx(slot, rel=1e-3)


def test_laminar_coefficient_recovers_the_piston_flow():
    # eq. 2.2 with F = L ż (2.4, 2.5) must give Q_p = ż A_p (2.3); extension uses path 1 only
    zdot = 0.05
    g1 = fork.annulus_conductance(FORK.path1_outer_radius_m, FORK.path1_inner_radius_m)
    g2 = fork.annulus_conductance(FORK.path2_outer_radius_m, FORK.path2_inner_radius_m)
    for direction, g in (("compression", g1 + g2), ("extension", g1)):
        force = fork.laminar_coefficient(FORK, direction) * zdot
        qp = (
            math.pi
            * force
            / (8 * FORK.viscosity_Pa_s * FORK.ring_length_m * FORK.piston_area_m2)
            * g
        )
        assert qp == pytest.approx(zdot * FORK.piston_area_m2, rel=1e-12)
    assert fork.laminar_coefficient(FORK, "compression") < fork.laminar_coefficient(
        FORK, "extension"
    )


def test_turbulent_coefficient_regions():
    # more flow area, lower coefficient: region (i) > (ii); extension (no A2) > compression
    z = (
        0.5 * FORK.orifice_location_1_m,
        0.5 * (FORK.orifice_location_1_m + FORK.orifice_location_2_m),
    )
    t_c = [fork.turbulent_coefficient(FORK, zi, "compression") for zi in z]
    t_e = [fork.turbulent_coefficient(FORK, zi, "extension") for zi in z]
    assert t_c[0] > t_c[1] and t_e[0] > t_e[1]
    assert all(e > c for e, c in zip(t_e, t_c, strict=True))
    expected = (
        FORK.piston_area_m2**3
        * FORK.density_kg_per_m3
        / (2 * FORK.discharge_coefficient**2 * (FORK.path1_area_m2 + FORK.path2_area_m2) ** 2)
    )
    assert t_c[0] == pytest.approx(expected, rel=1e-12)  # eq. 2.10, region (i)


# --- force laws: sign, symmetry, zero velocity ------------------------------------------------

_SYMMETRIC_FORK = FORK.replace(path2_inner_radius_m=FORK.path2_outer_radius_m)  # path 2 closed


@settings(max_examples=80, deadline=None, derandomize=True)
@given(z=st.floats(0.0, 0.2), v=st.floats(1e-4, 3.0))
def test_fork_damping_odd_where_valving_symmetric_and_has_sign_of_velocity(z, v):
    f_pos = fork.damping_force(_SYMMETRIC_FORK, z, v)[()]
    f_neg = fork.damping_force(_SYMMETRIC_FORK, z, -v)[()]
    assert f_neg == pytest.approx(-f_pos, rel=1e-12)
    assert fork.damping_force(FORK, z, v)[()] > 0 > fork.damping_force(FORK, z, -v)[()]


_SYMMETRIC_SHOCK = SHOCK.replace(
    orifice_2_area_m2=0.0, valve3_preload_m=10.0, valve4_preload_m=10.0
)  # check valve shut, relief valves never crack: orifice 1 both ways


@settings(max_examples=60, deadline=None, derandomize=True)
@given(v=st.floats(1e-4, 2.0))
def test_shock_damping_odd_where_valving_symmetric_and_has_sign_of_velocity(v):
    dp_pos = shock.pressure_drop(_SYMMETRIC_SHOCK, v)
    assert shock.pressure_drop(_SYMMETRIC_SHOCK, -v) == pytest.approx(-dp_pos, rel=1e-9)
    f, dp, _, _ = shock.quasi_static_force(SHOCK, 0.01, v)
    f_ext, dp_ext, _, _ = shock.quasi_static_force(SHOCK, 0.01, -v)
    fk = shock.gas_force(SHOCK, 0.01)
    assert dp > 0 > dp_ext and f - fk > 0 > f_ext - fk


@settings(max_examples=30, deadline=None, derandomize=True)
@given(z=st.floats(0.0, 0.12))
def test_zero_velocity_leaves_only_the_air_or_gas_force(z):
    assert fork.force(FORK, z, 0.0)[()] == fork.air_force(FORK, z)[()]
    p0 = FORK.air_gas_constant_J / FORK.air_volume_m3
    assert fork.air_force(FORK, 0.0)[()] == pytest.approx(
        (p0 - FORK.atmospheric_pressure_Pa) * FORK.piston_area_m2
    )
    zs = min(z, 0.025)
    assert shock.quasi_static_force(SHOCK, zs, 0.0)[0] == shock.gas_force(SHOCK, zs)


def test_rig_stroke_ends_carry_only_the_spring_force():
    for result in (
        rig.stroke_fork(FORK, 0.0127, 3.0),
        rig.stroke_shock(SHOCK, 0.0127, 3.0, max_step_s=FAST),
    ):
        np.testing.assert_allclose(result.force[[0, -1]], result.spring_force[[0, -1]], atol=1e-6)
        half = (result.t.size - 1) // 2  # compressed end, ż = 0
        assert result.force[half] == pytest.approx(result.spring_force[half], abs=1e-3)


# --- shock: relief valves and continuity -------------------------------------------------------


def test_relief_valves_cap_the_pressure_drop():
    v4 = SHOCK.valve(4)
    no_relief = SHOCK.replace(valve3_preload_m=10.0, valve4_preload_m=10.0)
    # capacity of orifices 1, 2 and the fully open valve 4 at its full-open pressure
    p_full = v4["full_open_pressure"]
    cap = shock.orifice_flows(SHOCK, p_full, 0.0, v4["max_lift"])["Q"] / SHOCK.annulus_area_m2
    for v in np.linspace(0.05, 0.95 * cap, 12):
        _, dp, _, u4 = shock.quasi_static_force(SHOCK, 0.01, v)
        dp_closed = shock.pressure_drop(no_relief, v)
        if dp_closed > v4["cracking_pressure"]:
            assert v4["cracking_pressure"] <= dp <= p_full + 1e-6
            assert 0 < u4 <= v4["max_lift"]
            assert dp < dp_closed
    # with valve dynamics: Δp stays near the relief setting (overshoot < 10 %) at 5 Hz
    result = rig.stroke_shock(SHOCK, 0.0127, 5.0, max_step_s=FAST)
    dp_no_relief = shock.pressure_drop(no_relief, result.peak_velocity_m_per_s)
    assert result.extra["dp"].max() < 1.1 * p_full < dp_no_relief


@settings(max_examples=60, deadline=None, derandomize=True)
@given(
    v=st.floats(-1.0, 1.0),
    u3=st.floats(0.0, 2e-3),
    u4=st.floats(0.0, 2e-3),
)
def test_flow_balance_conserves_volume(v, u3, u4):
    def total(dp: float) -> float:
        flows = shock.orifice_flows(SHOCK, dp, u3, u4)
        return flows["Q1"] + flows["Q2"] + flows["Q3"] + flows["Q4"] + flows["Q_leak"]

    dp = shock.pressure_drop(SHOCK, v, u3, u4)
    # Conserved to the root's tolerance: the flow change over the Δp tolerance of the solve
    # (near v = 0 the drop is nano-pascals and the absolute tolerance dominates).
    step = shock.BALANCE_XTOL_PA + shock.BALANCE_RTOL * abs(dp)
    slack = abs(total(dp + step) - total(dp - step))
    assert total(dp) == pytest.approx(v * SHOCK.annulus_area_m2, rel=1e-8, abs=1e-15 + slack)


def test_simulation_conserves_volume_at_every_step():
    result = rig.stroke_shock(SHOCK, 0.0127, 4.0, max_step_s=FAST)
    x = result.extra
    total = x["Q1"] + x["Q2"] + x["Q3"] + x["Q4"] + x["Q_leak"]
    np.testing.assert_allclose(total, x["Q_piston"], rtol=1e-8, atol=1e-14)
    assert np.all(x["u3"] >= 0) and np.all(x["u4"] <= SHOCK.valve(4)["max_lift"])
    assert x["u4"].max() > 0  # valve 4 opens in this run
    assert np.all(x["u4"][result.zdot < 0] == 0)  # and is shut while extending


@pytest.mark.parametrize(("frequency_hz", "start"), [(0.5, (0.0, 0.0, 0.0, 0.0)),
                                                 (5.0, (0.0, 0.0, 0.0, 0.0)),
                                                 (12.0, (2e-4, 0.05, 1e-4, -0.02))])  # fmt: skip
def test_compiled_time_loop_is_the_python_loop_with_scipys_brentq(frequency_hz, start, monkeypatch):
    """The compiled loop of simulate() (its Brent written out from SciPy's C code) against the
    same loop run by Python with scipy.optimize.brentq on the Python functions: every row, to
    the bit, over strokes that open and shut both valves (and from a moving valve)."""
    from scipy import optimize

    omega = 2 * math.pi * frequency_hz
    t = np.linspace(0.0, 1.0 / frequency_hz, 401)
    zdot = 0.0127 * omega * np.cos(omega * t)
    valves = (shock._valve_dynamics(SHOCK.valve(3)), shock._valve_dynamics(SHOCK.valve(4)))
    args = (shock._constants(SHOCK), *valves, SHOCK.annulus_area_m2, t, zdot, start,
            shock.BALANCE_XTOL_PA, shock.BALANCE_RTOL, 2.0)  # fmt: skip
    compiled, outcome, _ = shock._simulate_kernel()(*args)
    assert outcome == shock._BALANCE_OK
    assert (compiled[2].max() > 0.0) == (frequency_hz > 1.0)  # valve 4 opens but at 0.5 Hz

    def scipy_root(c, v3, v4, lifts, dt, q, xtol, rtol, maxiter, two):
        if q == 0.0:
            return 0.0, shock._BALANCE_OK
        lo, hi = shock._bracket_at(c, q, two)
        f = lambda x: shock._balance(x, c, v3, v4, lifts, dt, q)  # noqa: E731
        return optimize.brentq(f, lo, hi, xtol=xtol, rtol=rtol, maxiter=maxiter), 0

    for name, python in (("_flows_jit", shock._flows_at), ("_total_jit", shock._total),
                         ("_valve_step_jit", shock._valve_step), ("_root_jit", scipy_root),
                         ("_bracket_jit", shock._bracket_at)):  # fmt: skip
        monkeypatch.setattr(shock, name, python)
    expected, outcome, _ = shock._simulate_loop(*args)
    assert outcome == shock._BALANCE_OK
    assert compiled.tobytes() == expected.tobytes()


def test_one_cycle_is_the_steady_cycle():
    one = rig.stroke_shock(SHOCK, 0.0127, 5.0, max_step_s=FAST)
    two = rig.stroke_shock(SHOCK, 0.0127, 5.0, max_step_s=FAST, cycles=2)
    assert two.delta_force_N == pytest.approx(one.delta_force_N, rel=1e-9)


# --- ΔF -----------------------------------------------------------------------------------------


@settings(max_examples=25, deadline=None, derandomize=True)
@given(f1=st.floats(0.5, 6.0), df=st.floats(0.05, 3.0))
def test_shock_delta_force_grows_with_frequency(f1, df):
    d1 = rig.stroke_shock(SHOCK, 0.0127, f1, max_step_s=2e-4).delta_force_N
    d2 = rig.stroke_shock(SHOCK, 0.0127, f1 + df, max_step_s=2e-4).delta_force_N
    assert d2 > d1 > 0


@settings(max_examples=60, deadline=None, derandomize=True)
@given(f1=st.floats(0.05, 20.0), ratio=st.floats(1.01, 3.0), stroke_mm=st.floats(5.0, 50.0))
def test_fork_delta_force_grows_with_frequency_within_a_flow_regime(f1, ratio, stroke_mm):
    z = stroke_mm * 1e-3 / 2
    v1, v2 = 2 * math.pi * f1 * z, 2 * math.pi * f1 * ratio * z
    regimes = [(fork.flow_regime(FORK, v), fork.flow_regime(FORK, -v)) for v in (v1, v2)]
    d1 = rig.stroke_fork(FORK, z, f1, points_per_cycle=400).delta_force_N
    d2 = rig.stroke_fork(FORK, z, f1 * ratio, points_per_cycle=400).delta_force_N
    if regimes[0] == regimes[1]:
        assert d2 > d1 > 0
    assert d1 > 0 and d2 > 0


def test_delta_force_is_mid_stroke_peak_to_peak():
    result = rig.stroke_fork(FORK, 0.0127, 5.0)
    q = (result.t.size - 1) // 4
    assert result.zdot[q] == pytest.approx(result.peak_velocity_m_per_s)
    assert result.z[q] == pytest.approx(FORK.rig_mean_position_m)
    expected = (
        fork.damping_force(FORK, FORK.rig_mean_position_m, result.peak_velocity_m_per_s)[()]
        - (fork.damping_force(FORK, FORK.rig_mean_position_m, -result.peak_velocity_m_per_s)[()])
    )
    assert result.delta_force_N == pytest.approx(expected, rel=1e-9)
    assert result.peak_compression_N >= result.mid_stroke_compression_N
    assert result.peak_extension_N <= result.mid_stroke_extension_N


def test_tables_reproduce_thesis_simulation_column():
    t31 = tables.table_3_1()
    assert list(t31.columns) == list(tables.COLUMNS)
    assert t31.fitted.sum() == 5 and (~t31.fitted).sum() == 2
    # rows 1 and 3 cannot both be within 5 % (see calibrate.py); the rest can
    assert (t31.error_vs_sim_percent.abs() < 15).all()
    assert (t31.error_vs_sim_percent.abs().drop(index=[0, 2]) < 7.5).all()
    t32 = tables.table_3_2(max_step_s=FAST)
    assert t32.fitted.sum() == 3
    assert (t32.error_vs_sim_percent.abs() < 10).all()
    np.testing.assert_allclose(
        t32.error_vs_exp_percent, 100 * (t32.model_N / t32.thesis_exp_N - 1), rtol=1e-12
    )


# --- parameter files ------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "name,cls", [("betor_fork", ForkDamperParams), ("works_shock", ShockParams)]
)
def test_parameter_files_have_units_and_provenance(name, cls):
    pset = load_damper_set(name, cls)
    doc = yaml.safe_load(resolve_damper_path(name).read_text(encoding="utf-8"))
    assert set(doc["parameters"]) == set(cls.keys())
    for row in pset.rows():
        assert row["provenance"] in PROVENANCE_KINDS and row["source"]
        assert doc["parameters"][row["key"]]["unit"] == cls.units()[row["key"]]
        if row["provenance"] == "calibrated":
            assert "rows" in row["source"] and "held out" in row["source"]
    assert any(r["provenance"] == "calibrated" for r in pset.rows())


def test_bad_parameters_name_the_key():
    with pytest.raises(ParameterError, match="^rod_diameter_m:"):
        FORK.replace(rod_diameter_m=1.0)
    with pytest.raises(ParameterError, match="^valve3_mass_kg:"):
        SHOCK.replace(valve3_mass_kg=-1.0)
    with pytest.raises(ParameterError, match="^nonsense:"):
        ShockParams.from_mapping({**SHOCK.as_dict(), "nonsense": 1.0})


# --- CLI ----------------------------------------------------------------------------------------


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="suspension")
    sub = parser.add_subparsers(dest="command", required=True)
    commands.add_parser(sub)
    return parser


def test_cli_prints_json_keys_and_writes_curve(tmp_path, capsys):
    csv = tmp_path / "fd.csv"
    args = _parser().parse_args(
        [
            "damper",
            "fork",
            "--amplitude-mm",
            "25.4",
            "--frequency-hz",
            "3",
            "--json",
            "--curve-csv",
            str(csv),
        ]
    )
    assert args.func(args) == 0
    doc = json.loads(capsys.readouterr().out)
    for key in ("delta_force_N", "peak_compression_N", "peak_extension_N"):
        assert isinstance(doc[key], float)
    assert doc["delta_force_N"] == pytest.approx(tables.table_3_1().model_N[3])
    lines = csv.read_text().splitlines()
    assert lines[0] == "t_s,z_m,zdot_m_per_s,force_N,spring_force_N" and len(lines) > 100


def test_cli_shock_text_and_set(capsys):
    args = _parser().parse_args(
        [
            "damper",
            "shock",
            "--amplitude-mm",
            "25.4",
            "--frequency-hz",
            "5",
            "--set",
            "orifice_1_area_m2=1e-5",
        ]
    )
    assert args.func(args) == 0
    out = capsys.readouterr().out
    assert "delta_force_N" in out and "works_shock+user" in out


@pytest.mark.parametrize(
    "extra,match",
    [
        (["--amplitude-mm", "-1", "--frequency-hz", "1"], "^amplitude_mm:"),
        (["--amplitude-mm", "x", "--frequency-hz", "1"], "^amplitude_mm:"),
        (["--amplitude-mm", "10", "--frequency-hz", "0"], "^frequency_hz:"),
        (["--amplitude-mm", "500", "--frequency-hz", "1"], "^amplitude_mm:"),
        (["--amplitude-mm", "10", "--frequency-hz", "1", "--set", "bogus=1"], "^bogus:"),
        (["--amplitude-mm", "10", "--frequency-hz", "1", "--params", "nope"], "^nope:"),
    ],
)
def test_cli_bad_input_raises_parameter_error(extra, match):
    args = _parser().parse_args(["damper", "fork", *extra])
    with pytest.raises(ParameterError, match=match):
        args.func(args)


def test_main_cli_when_wired(capsys):
    from suspension_lib.cli import main as cli

    try:
        cli.build_parser().parse_args(
            ["damper", "fork", "--amplitude-mm", "1", "--frequency-hz", "1"]
        )
    except cli.UsageError:
        pytest.skip("suspension_lib.cli.main does not register the damper command yet")
    code = cli.main(["damper", "shock", "--amplitude-mm", "25.4", "--frequency-hz", "2", "--json"])
    assert code == 0
    assert "delta_force_N" in json.loads(capsys.readouterr().out)
    assert cli.main(["damper", "fork", "--amplitude-mm", "-3", "--frequency-hz", "2"]) == 2
