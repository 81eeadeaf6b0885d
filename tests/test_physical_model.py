"""Verification of the physical model (issue 13, item 1) against solutions written here
independently of the library, and its guarantees (the stroke never passes the travel).

Each test names the solution it checks against; tolerances are scaled to the solver's
(RK4 with 100-200 steps a period: relative errors ~1e-6; steady state to 1e-9-1e-10).
"""

from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest

from suspension_lib.cli.main import main as cli_main
from suspension_lib.model import harmonic, physical, transient
from suspension_lib.params import ParameterSet, SystemParams
from suspension_lib.performance import listing

G = 9.80665


@pytest.fixture(scope="module")
def optf() -> SystemParams:
    return ParameterSet.load("optf").system


@pytest.fixture(scope="module")
def phys() -> physical.PhysicalParams:
    return physical.load_physical()


def _linear(p: SystemParams, **changes: float) -> SystemParams:
    """Friction, quadratic damping, hydraulic stop and air spring off (a linear fork)."""
    off = {
        "seal_friction_N": 0.0,
        "quadratic_damping_compression_kg_per_m": 0.0,
        "quadratic_damping_extension_kg_per_m": 0.0,
        "hydraulic_stop_damping_kg_per_m": 0.0,
        "air_area_m2": 0.0,
        "laminar_damping_N_s_per_m": 0.0,
    }
    off.update(changes)
    return p.replace(**off)


# --- static sag against the closed-form equilibrium ------------------------------------------


def closed_form_sag(s: SystemParams) -> float:
    """Root of ``m g = k z + A (MRT/(V0 − A z) − p_at)`` in [0, V0/A), by the quadratic formula.

    Multiplying by ``V0 − A z`` with ``W = m g + A p_at``: ``k A z² − (W A + k V0) z +
    W V0 − A MRT = 0``; the root below V0/A is the smaller one (0 if the preload carries m g).
    """
    m, k, a, v0, mrt, pat = (
        s.mass_kg,
        s.spring_rate_N_per_m,
        s.air_area_m2,
        s.air_volume_m3,
        s.air_gas_constant_J,
        s.atmospheric_pressure_Pa,
    )
    w = m * G + a * pat
    if w * v0 - a * mrt <= 0.0:
        return 0.0
    if k == 0.0:
        return (w * v0 - a * mrt) / (w * a)
    b = w * a + k * v0
    c = w * v0 - a * mrt
    disc = b * b - 4 * k * a * c
    return 2 * c / (b + math.sqrt(disc))  # the smaller root, without cancellation


@pytest.mark.parametrize("name", ["optf", "optt", "stochastic", "existing_design"])
@pytest.mark.parametrize("mass", [None, 28.8, 1.0])
def test_static_sag_matches_closed_form(name, mass):
    s = ParameterSet.load(name).system
    if mass is not None:
        s = s.replace(mass_kg=mass)
    exact = closed_form_sag(s)
    if exact > s.max_travel_m:
        pytest.skip("equilibrium on the bottom-out stop")
    z = physical.static_sag_m(s)
    assert abs(z - exact) <= 1e-12 + 1e-10 * exact
    preload = s.air_area_m2 * (s.air_gas_constant_J / s.air_volume_m3 - s.atmospheric_pressure_Pa)
    assert (z == 0.0) == (preload >= s.mass_kg * G)  # topped out when the preload carries m g
    if name == "optf" and mass == 1.0:
        assert z == 0.0


def test_every_result_reports_the_sag(optf):
    r = harmonic.steady_state(optf, 0.0127, 3.0, model="physical")
    assert r.sag_m == pytest.approx(closed_form_sag(optf), rel=1e-10)
    assert r.sag_percent == pytest.approx(100 * r.sag_m / optf.max_travel_m)
    assert r.min_travel_m <= r.sag_m <= r.max_travel_reached_m
    st = transient.velocity_step(optf, 2.0, model="physical-2dof")
    assert st.sag_m == r.sag_m and st.sag_percent == r.sag_percent


# --- the linear limit against the exact transmissibility ------------------------------------


def exact_tr_one(m: float, k: float, c: float, w: float) -> float:
    """|X/Y| of ``m ẍ + c(ẋ − ẏ) + k(x − y) = 0`` (textbook base excitation)."""
    return math.sqrt((k**2 + (c * w) ** 2) / ((k - m * w**2) ** 2 + (c * w) ** 2))


def exact_tr_two(m, k, c, mu, kt, ct, w) -> float:
    """|X_s/Y| of the two-mass (quarter-car) system, from its complex 2 × 2 linear system."""
    zf = k + 1j * w * c
    zt = kt + 1j * w * ct
    a = np.array([[-m * w**2 + zf, -zf], [-zf, -mu * w**2 + zf + zt]])
    x = np.linalg.solve(a, np.array([0.0, zt]))
    return float(abs(x[0]))


@pytest.mark.parametrize("beta", [0.5, 1.0, 2.0, 5.0])
def test_linear_limit_one_mass(optf, beta):
    """Friction, damping nonlinearity and stops off, 1 mm: the exact transmissibility."""
    m, k = optf.mass_kg, optf.spring_rate_N_per_m
    c = 2 * 0.2 * math.sqrt(k * m)
    p = _linear(optf, laminar_damping_N_s_per_m=c)
    w = beta * math.sqrt(k / m)
    r = harmonic.steady_state(
        p, 0.001, w / (2 * math.pi), model="physical", tolerance=1e-10, max_periods=3000
    )
    exact = exact_tr_one(m, k, c, w)
    assert r.converged and not r.warnings
    assert abs(r.transmissibility - exact) <= 1e-6 + 2e-4 * exact
    assert r.sag_m == pytest.approx(m * G / k, rel=1e-12)


@pytest.mark.parametrize("f", [1.0, 3.0, 8.0, 12.9, 20.0])
def test_linear_limit_two_masses(optf, phys, f):
    """The same fork on the unsprung mass and tyre: the exact two-mass transmissibility."""
    m, k = optf.mass_kg, optf.spring_rate_N_per_m
    c = 2 * 0.2 * math.sqrt(k * m)
    p = _linear(optf, laminar_damping_N_s_per_m=c)
    w = 2 * math.pi * f
    r = harmonic.steady_state(
        p, 0.001, f, model="physical-2dof", physical=phys, tolerance=1e-10, max_periods=3000
    )
    exact = exact_tr_two(
        m, k, c, phys.unsprung_mass_kg, phys.tyre_stiffness_N_per_m, phys.tyre_damping_N_s_per_m, w
    )
    assert r.converged and not r.warnings
    assert abs(r.transmissibility - exact) <= 1e-6 + 5e-4 * exact


# --- Den Hartog's Coulomb solution ------------------------------------------------------------


def den_hartog_amplitude(p0: float, k: float, friction: float, beta: float) -> float:
    """Den Hartog (1931), Trans. ASME APM-53-9: steady amplitude of ``m z̈ + F sgn ż + k z =
    P0 cos ωt`` in continuous motion (derivation in tests/test_verification.py). Gravity on a
    linear spring only moves the equilibrium, about which the same solution holds."""
    a = math.pi / beta
    v = 1.0 / (1.0 - beta**2)
    u = math.sin(a) / (beta * (1.0 + math.cos(a)))
    return p0 / k * math.sqrt(v**2 - (friction * u / p0) ** 2)


@pytest.mark.parametrize(("beta", "ratio"), [(0.75, 0.3), (2.0, 0.5)])
def test_coulomb_friction_matches_den_hartog(optf, beta, ratio):
    m, k = optf.mass_kg, optf.spring_rate_N_per_m
    amp = 0.02
    w = beta * math.sqrt(k / m)
    p0 = m * amp * w**2
    p = _linear(optf, seal_friction_N=ratio * p0)
    r = harmonic.steady_state(
        p,
        amp,
        w / (2 * math.pi),
        model="physical",
        tolerance=1e-9,
        max_periods=3000,
        steps_per_period=200,
    )
    exact = den_hartog_amplitude(p0, k, ratio * p0, beta)
    assert r.converged and not r.stuck
    assert abs(r.relative_amplitude_m - exact) <= 1e-9 + 1e-5 * exact


# --- energy balance, the stops included --------------------------------------------------------


def test_energy_balance_with_the_stops(optt, phys):
    """A landing at 8 m/s that bottoms out, then rebounds (and tops out) for 0.4 s.

    Base at rest, one mass: ``m ẍ = m g − F`` with the fork force ``F = F_el(z) + F_diss``,
    ``F_el = k z + A (MRT/(V0 − A z) − p_at) + k_s δ`` (the stops' elastic part written here
    independently). Then ``½ m ż² + Π(z) − m g z`` falls by ``∫ F_diss ż dt``, with
    ``F_diss = F − F_el`` from the recorded force (damping, friction, stop damping).
    """
    s = optt
    ks = phys.stop_stiffness_N_per_m
    r = transient.velocity_step(s, 8.0, model="physical", duration_s=0.4, step_s=2e-5)
    z, zd, f = r.z_m, r.zdot_m_per_s, r.force_N
    assert z.max() > s.max_travel_m  # the bottom-out stop was used

    def elastic(zz):
        out = s.spring_rate_N_per_m * zz + s.air_area_m2 * (
            s.air_gas_constant_J / (s.air_volume_m3 - s.air_area_m2 * zz)
            - s.atmospheric_pressure_Pa
        )
        out = out + np.where(zz > s.max_travel_m, ks * (zz - s.max_travel_m), 0.0)
        return out + np.where(zz < 0.0, ks * zz, 0.0)

    def potential(zz):
        a, v0, mrt = s.air_area_m2, s.air_volume_m3, s.air_gas_constant_J
        pi = 0.5 * s.spring_rate_N_per_m * zz**2 - mrt * np.log((v0 - a * zz) / v0)
        pi = pi - a * s.atmospheric_pressure_Pa * zz
        pi = pi + np.where(zz > s.max_travel_m, 0.5 * ks * (zz - s.max_travel_m) ** 2, 0.0)
        return pi + np.where(zz < 0.0, 0.5 * ks * zz**2, 0.0)

    m = s.mass_kg
    energy = 0.5 * m * zd**2 + potential(z) - m * G * z
    p_diss = (f - elastic(z)) * zd
    dissipated = np.concatenate(
        [[0.0], np.cumsum(0.5 * (p_diss[1:] + p_diss[:-1]) * np.diff(r.time_s))]
    )
    assert dissipated[-1] > 0.9 * energy[0] - energy[-1] > 0.0
    balance = energy[0] - energy - dissipated
    assert np.max(np.abs(balance)) <= 2e-3 * (0.5 * m * 8.0**2)


@pytest.fixture(scope="module")
def optt() -> SystemParams:
    return ParameterSet.load("optt").system


# --- the stroke never passes the travel ---------------------------------------------------------


@pytest.mark.parametrize("model", ["physical", "physical-2dof"])
def test_steps_never_pass_the_travel(optt, phys, model):
    """The 26 OPTT velocity steps (up to 6 m/s) and 10 m/s: at most the stop's penetration
    bound ``v (m/k_s)^(1/2)`` (all the kinetic energy into the undamped stop) past the travel."""
    v = np.append(listing.listing_velocities(), 10.0)
    r = transient.velocity_steps(optt, v, model=model)
    assert r.stroke_ended.all()
    bound = v * math.sqrt(optt.mass_kg / phys.stop_stiffness_N_per_m)
    assert np.all(r.max_travel_m <= optt.max_travel_m + bound)
    assert np.all(np.diff(r.max_travel_m) > -1e-4)  # more travel at higher velocity
    assert any("bottom-out" in w for w in r.warnings)


def test_large_harmonic_input_stays_within_the_travel(optf, phys):
    """25.4 mm at the resonance of a soft fork: the stops hold (top-out and bottom-out)."""
    p = optf.replace(spring_rate_N_per_m=500.0, air_area_m2=0.0, mass_kg=10.0)  # sag 196 mm
    res = harmonic.surface(p, [0.0254], [0.8, 1.1, 1.5], model="physical")
    bound = 3.0 * math.sqrt(p.mass_kg / phys.stop_stiffness_N_per_m)
    assert np.all(res.max_travel_reached_m <= p.max_travel_m + bound)
    assert np.all(res.min_travel_m >= -bound)


def test_listing_model_is_the_default(optf):
    a = harmonic.steady_state(optf, 0.0127, 1.5)
    b = harmonic.steady_state(optf, 0.0127, 1.5, model="listing")
    assert a == b and a.sag_m is None and a.transmissibility == pytest.approx(1.551, abs=5e-4)


def test_cli_simulate_model_physical(capsys):
    rc = cli_main(
        [
            "simulate",
            "steady-state",
            "optf",
            "--model",
            "physical",
            "--amplitude-mm",
            "25.4",
            "--frequency-hz",
            "1.2",
            "--json",
        ]
    )
    out = json.loads(capsys.readouterr().out)
    assert rc == 0 and out["model"] == "physical"
    assert out["sag_m"] == pytest.approx(0.1479, abs=1e-4)
    assert 0.0 <= out["min_travel_m"] <= out["max_travel_reached_m"] <= out["max_travel_m"]
    rc = cli_main(
        ["simulate", "step", "optt", "--model", "physical-2dof", "--velocity-m-s", "10", "--json"]
    )
    out = json.loads(capsys.readouterr().out)
    assert rc == 0 and out["sag_percent"] == pytest.approx(25.3, abs=0.1)
    assert any("bottom-out" in w for w in out["warnings"])


def test_physical_module_examples_run():
    """The Examples sections of model/physical.py run as doctests."""
    import doctest

    result = doctest.testmod(physical, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    assert result.attempted > 0 and result.failed == 0


def test_physical_parameters_are_parsed_once_per_version_of_the_file(tmp_path, monkeypatch):
    """load_physical() reads each YAML file once (the objectives call it per evaluation), and
    an edited file is read again."""
    import shutil

    from suspension_lib._resources import DATA_DIR_ENV, data_dir

    shutil.copytree(data_dir() / "physical", tmp_path / "physical")
    physical.load_physical()  # the bundled files' paths are known before the override
    monkeypatch.setenv(DATA_DIR_ENV, str(tmp_path))
    parsed = []
    real = physical.load_yaml
    monkeypatch.setattr(physical, "load_yaml", lambda text: parsed.append(1) or real(text))
    physical._read_parameters.cache_clear()
    first = physical.load_physical()
    assert first == physical.load_physical() and len(parsed) == len(physical.PHYSICAL_FILES)
    stops = tmp_path / "physical" / "stops.yaml"
    text = stops.read_text(encoding="utf-8")
    assert "value: 1.0e8" in text
    stops.write_text(text.replace("value: 1.0e8", "value: 200000000.0", 1), encoding="utf-8")
    assert physical.load_physical().stop_stiffness_N_per_m == 2.0e8
    assert len(parsed) == len(physical.PHYSICAL_FILES) + 1
    physical._read_parameters.cache_clear()


def test_sags_are_solved_once_per_design_and_are_the_fresh_solves():
    optf = ParameterSet.load("optf").system
    heavy = dataclasses.replace(optf, mass_kg=optf.mass_kg * 1.2)
    physical._SAGS.clear()
    first = [physical.static_sag_m(s) for s in (optf, heavy)]
    assert len(physical._SAGS) == 2 and first[1] > first[0]
    assert [physical.static_sag_m(s) for s in (optf, heavy)] == first
    assert len(physical._SAGS) == 2
    phys = physical.load_physical()
    for s, sag in zip((optf, heavy), first, strict=True):
        weight = s.mass_kg * phys.gravity_m_per_s2
        fresh = physical._solve_sag(s.as_array(), physical.physical_vector(phys), weight,
                                    s.max_travel_m)  # fmt: skip
        assert fresh == sag
