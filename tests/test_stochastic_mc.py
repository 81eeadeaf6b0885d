"""Chapter 7 beyond the thesis: the Monte Carlo check and the stochastic objective.

References are closed forms of linear random vibration (|H|²·S per line, eqs. 7.1/7.2,
written out here independently), not outputs of the code under test.
"""

from __future__ import annotations

import numpy as np
import pytest

from suspension_lib.params import ParameterError, ParameterSet
from suspension_lib.stochastic import montecarlo, spectra
from suspension_lib.stochastic import problem as optimize

C_LIN = 180.0  # N·s/m


@pytest.fixture(scope="module")
def linear():
    """The stochastic set with friction, quadratic damping and air spring off, laminar on."""
    return ParameterSet.load("stochastic").system.replace(
        seal_friction_N=0.0,
        quadratic_damping_compression_kg_per_m=0.0,
        quadratic_damping_extension_kg_per_m=0.0,
        air_area_m2=0.0,
        laminar_damping_N_s_per_m=C_LIN,
    )


def exact(m, c, k, f_hz, s):
    w = 2 * np.pi * f_hz
    den = (k - m * w**2) ** 2 + (c * w) ** 2
    return (k**2 + (c * w) ** 2) / den * s, m**2 / den * s


def small_spectrum():
    return spectra.field_reconstruction().scaled(1.0, "field")


def test_linear_exact_lines_give_h2_s(linear):
    """Exact line frequencies, random phases: every seed gives |H_a|²·S_i exactly."""
    spec = small_spectrum()
    r = montecarlo.monte_carlo(linear, spec, "all", n_seeds=2, duration_s=20.0, transient_s=6.0)
    acc, ms_z = exact(
        linear.mass_kg,
        C_LIN,
        linear.spring_rate_N_per_m,
        spec.frequencies_hz,
        spec.ms_acceleration_m2_per_s4,
    )
    np.testing.assert_allclose(r.ms_acceleration, acc, rtol=1e-4)
    np.testing.assert_allclose(r.rms_displacement_m, np.sqrt(ms_z), rtol=1e-4)
    np.testing.assert_allclose(r.input_ms_samples[0], spec.ms_acceleration_m2_per_s4, rtol=1e-9)


def test_linear_random_input_within_confidence_interval(linear):
    """Jittered sub-lines (a non-periodic random input): the MC mean of the total ms
    acceleration and the line spectrum agree with the exact expectation within the CI."""
    spec = small_spectrum()
    r = montecarlo.monte_carlo(
        linear,
        spec,
        "all",
        n_seeds=8,
        duration_s=20.0,
        transient_s=4.0,
        subdivisions=4,
        jitter=True,
        seed=3,
    )
    # the expectation: band-averaged |H|² (exact integral over each uniform sub-band)
    lo, hi = montecarlo.band_edges_hz(spec.frequencies_hz)
    f = np.linspace(lo, hi, 2001)  # (points, lines)
    ha, hz = exact(linear.mass_kg, C_LIN, linear.spring_rate_N_per_m, f, 1.0)
    exp_acc = np.trapezoid(ha, f, axis=0) / (hi - lo) * spec.ms_acceleration_m2_per_s4
    mean, half = r.total_ms_acceleration
    assert abs(mean - exp_acc.sum()) <= half
    inside = np.abs(r.ms_acceleration - exp_acc) <= r.ms_acceleration_ci
    assert inside.mean() >= 0.8  # 95 % intervals: a few lines may fall outside
    lib_acc, _ = montecarlo.expected_linear_response(
        linear.mass_kg, C_LIN, linear.spring_rate_N_per_m, spec, 4, True
    )
    np.testing.assert_allclose(lib_acc, exp_acc, rtol=1e-5)


def test_same_seed_same_result():
    p = ParameterSet.load("stochastic").system
    spec = small_spectrum()
    a = montecarlo.monte_carlo(p, spec, "all", n_seeds=2, duration_s=4.0, transient_s=1.0, seed=7)
    b = montecarlo.monte_carlo(p, spec, "all", n_seeds=2, duration_s=4.0, transient_s=1.0, seed=7)
    c = montecarlo.monte_carlo(p, spec, "all", n_seeds=2, duration_s=4.0, transient_s=1.0, seed=8)
    np.testing.assert_array_equal(a.ms_acceleration_samples, b.ms_acceleration_samples)
    assert not np.array_equal(a.ms_acceleration_samples, c.ms_acceleration_samples)


def test_bad_monte_carlo_input():
    p = ParameterSet.load("stochastic").system
    with pytest.raises(ParameterError, match="n_seeds"):
        montecarlo.monte_carlo(p, small_spectrum(), n_seeds=0)
    with pytest.raises(ParameterError, match="duration_s"):
        montecarlo.monte_carlo(p, small_spectrum(), n_seeds=1, duration_s=-1.0)


def test_stochastic_objective_of_linear_system_is_closed_form_sum(linear):
    spec = spectra.load("field")
    acc, ms_z = exact(
        linear.mass_kg,
        C_LIN,
        linear.spring_rate_N_per_m,
        spec.frequencies_hz,
        spec.ms_acceleration_m2_per_s4,
    )
    for weight in (0.0, 1.0, 1e4):
        out = optimize.stochastic_objective(linear, spec, weight_D=weight)
        assert out["objective"] == pytest.approx(acc.sum() + weight * ms_z.sum(), rel=1e-9)
    assert out["peak_ms_acceleration"] == pytest.approx(acc.max(), rel=1e-9)


def test_stochastic_problem_factors(linear):
    p = ParameterSet.load("stochastic").system
    prob = optimize.StochasticProblem(p, variables=optimize.TABLE_7_4_VARIABLES, weight_D=1.0)
    s = prob.system([1.0, 0.5, 1.0, 1.0, 2.0])
    assert s.air_volume_m3 == pytest.approx(0.5 * p.air_volume_m3)
    # P0 = MRT/V0 doubles independently of V0
    assert s.air_gas_constant_J / s.air_volume_m3 == pytest.approx(
        2.0 * p.air_gas_constant_J / p.air_volume_m3
    )
    two = optimize.StochasticProblem(p, variables=optimize.TABLE_7_3_VARIABLES)
    assert two.system([1.0, 0.5]).air_gas_constant_J == p.air_gas_constant_J  # MRT fixed
    assert prob.objective([1.0] * 5) == pytest.approx(
        optimize.stochastic_objective(p, "field", 1.0)["objective"]
    )
    with pytest.raises(ParameterError, match="not a design factor"):
        optimize.StochasticProblem(p, variables=("X",))


def test_cases_share_the_input_records_and_the_shared_values_are_recomputable(monkeypatch):
    """The input line mean squares are cached by realization (_INPUT_MS): a second case gets
    the first's, and they equal a fresh synthesis and periodogram of the same records."""
    system = ParameterSet.load("stochastic").system
    field = spectra.load("field")
    monkeypatch.setattr(montecarlo, "_INPUT_MS", {})
    run = dict(n_seeds=2, duration_s=3.0, transient_s=0.5, seed=5)
    a = montecarlo.monte_carlo(system, field, "all", **run)
    assert len(montecarlo._INPUT_MS) == 2
    b = montecarlo.monte_carlo(system, field, "coulomb", **run)
    assert len(montecarlo._INPUT_MS) == 2
    assert np.array_equal(a.input_ms_samples, b.input_ms_samples)
    assert not np.array_equal(a.ms_acceleration_samples, b.ms_acceleration_samples)
    for r, child in enumerate(np.random.SeedSequence(5).spawn(2)):
        base = montecarlo.random_base(field, np.random.default_rng(child))
        n = round(3.0 / montecarlo.DEFAULT_STEP_S)
        t = 0.5 + montecarlo.DEFAULT_STEP_S * np.arange(n)
        fresh, _ = montecarlo.line_mean_squares(
            base.acceleration(t), montecarlo.DEFAULT_STEP_S, field.frequencies_hz
        )
        assert np.array_equal(a.input_ms_samples[r], fresh)


def test_base_motion_table_is_the_sum_of_cosines_and_is_shared_by_the_cases(monkeypatch):
    """The integrator's base motion (_base_table) is the sum of cosines of the realization
    in Python floats, term by term, to the bit; a second case on the same realization reads
    the same table (_BASE_TABLES), and its response is the one of a fresh table."""
    import math

    field = spectra.load("field")
    base = montecarlo.random_base(field, np.random.default_rng(7), subdivisions=2, jitter=True)
    amp, omega, phase = base.acceleration_amplitudes_m_per_s2, base.omega_rad_per_s, base.phases_rad
    h, n = 5e-4, 60

    def summed(t: float) -> tuple[float, float]:
        ydd = yd = 0.0
        for a, w, ph in zip(amp.tolist(), omega.tolist(), phase.tolist(), strict=True):
            ydd += a * math.cos(w * t + ph)
            yd += a / w * math.sin(w * t + ph)
        return ydd, yd

    ydd0, yd0, tab = montecarlo._base_table(amp, omega, phase, h, n)
    assert (ydd0, yd0) == summed(0.0)
    for k in (0, 1, 17, n - 1):
        assert (tab[k, 0], tab[k, 1]) == summed(k * h + 0.5 * h)
        assert (tab[k, 2], tab[k, 3]) == summed(k * h + h)
    monkeypatch.setattr(montecarlo, "_BASE_TABLES", {})
    system = ParameterSet.load("stochastic").system
    first = montecarlo.simulate(system, base, 0.5, 0.1)
    table = next(iter(montecarlo._BASE_TABLES.values()))[2]
    other = montecarlo.simulate(system.replace(mass_kg=30.0), base, 0.5, 0.1)
    assert len(montecarlo._BASE_TABLES) == 1 and not np.array_equal(first[0], other[0])
    monkeypatch.setattr(montecarlo, "_BASE_TABLES", {})
    again = montecarlo.simulate(system.replace(mass_kg=30.0), base, 0.5, 0.1)
    assert next(iter(montecarlo._BASE_TABLES.values()))[2] is not table
    assert all(np.array_equal(x, y) for x, y in zip(other, again, strict=True))
