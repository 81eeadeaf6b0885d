"""The opt-in acceleration of the steady state (``accelerate=True``, issue #15).

Off by default, the engine settles period by period as the thesis does (the book's runs:
bit-identical, checked by ``tests/support/engine_snapshot.py``). On, it jumps to the fixed
point of the period map extrapolated from four period starts and then applies the same
steady-state rule. Stated tolerances, measured on the 16 × 40 surfaces (listing amplitudes
× 0.5 … 20 Hz) of optf, optt and stochastic against a tight reference (tolerance 1e-9):
the default is within 1.7e-2 relative of it (median 8e-4 … 2e-3), the accelerated run
within 7e-3 (median ≤ 3e-5); so the two agree within ``RTOL_VS_DEFAULT``.
"""

import math

import numpy as np
import pytest

from suspension_lib.model import harmonic
from suspension_lib.params import ParameterSet
from suspension_lib.performance import indices

RTOL_VS_DEFAULT = 2e-2
"""Accelerated against default TR, relative: the default's own settling error (≤ 1.7e-2)."""
RTOL_VS_TIGHT = 1e-2
"""Accelerated against a tight reference (tolerance 1e-9), relative (measured ≤ 7e-3)."""


@pytest.fixture(scope="module")
def optf():
    return ParameterSet.load("optf").system


@pytest.mark.parametrize("beta", [0.3, 1.0, 2.0])
def test_linear_limit_is_exact_in_a_few_periods(optf, beta):
    """A linear system's period map is affine: one extrapolation lands on the steady state.

    ζ = 0.01 (the default needs 114-722 periods at tolerance 1e-10); the exact base-excitation
    transmissibility as in tests/test_verification.py.
    """
    m, k = optf.mass_kg, optf.spring_rate_N_per_m
    c = 2 * 0.01 * math.sqrt(k * m)
    p = optf.replace(
        seal_friction_N=0.0,
        guide_friction_N=0.0,
        quadratic_damping_compression_kg_per_m=0.0,
        quadratic_damping_extension_kg_per_m=0.0,
        hydraulic_stop_damping_kg_per_m=0.0,
        air_area_m2=0.0,
        laminar_damping_N_s_per_m=c,
    )
    w = beta * math.sqrt(k / m)
    exact = math.sqrt((k**2 + (c * w) ** 2) / ((k - m * w**2) ** 2 + (c * w) ** 2))
    kw = dict(tolerance=1e-10, max_periods=3000)
    fast = harmonic.steady_state(p, 0.0127, w / (2 * math.pi), accelerate=True, **kw)
    slow = harmonic.steady_state(p, 0.0127, w / (2 * math.pi), **kw)
    assert fast.converged and fast.periods <= 10 < 100 < slow.periods
    assert abs(fast.transmissibility - exact) <= 1e-6 * exact
    assert fast.transmissibility == pytest.approx(slow.transmissibility, rel=1e-7)


@pytest.mark.parametrize("stick", ["thesis", "karnopp"])
def test_the_16x40_surface_agrees_with_the_default(optf, stick):
    amps = indices.listing_amplitudes()[1]
    freqs = np.linspace(0.5, 20.0, 40)
    slow = harmonic.surface(optf, amps, freqs, stick=stick)
    fast = harmonic.surface(optf, amps, freqs, stick=stick, accelerate=True)
    assert fast.converged.all() and slow.converged.all()
    np.testing.assert_allclose(fast.transmissibility, slow.transmissibility, rtol=RTOL_VS_DEFAULT)
    assert (fast.stuck == slow.stuck).all()
    assert fast.periods.sum() < 0.5 * slow.periods.sum()


@pytest.mark.parametrize("name", ["optt", "stochastic"])
def test_chapter_sets_agree_and_are_closer_to_a_tight_reference(name):
    s = ParameterSet.load(name).system
    amps = indices.listing_amplitudes()[1][::3]
    freqs = np.linspace(0.5, 20.0, 12)
    slow = harmonic.surface(s, amps, freqs)
    fast = harmonic.surface(s, amps, freqs, accelerate=True)
    tight = harmonic.surface(s, amps, freqs, tolerance=1e-9, max_periods=20000)
    np.testing.assert_allclose(fast.transmissibility, slow.transmissibility, rtol=RTOL_VS_DEFAULT)
    np.testing.assert_allclose(fast.transmissibility, tight.transmissibility, rtol=RTOL_VS_TIGHT)
    err_fast = np.abs(fast.transmissibility / tight.transmissibility - 1.0)
    err_slow = np.abs(slow.transmissibility / tight.transmissibility - 1.0)
    assert np.median(err_fast) < np.median(err_slow)


def test_off_by_default_and_bit_identical(optf):
    a = harmonic.surface(optf, [0.0127], [1.5, 3.0])
    b = harmonic.surface(optf, [0.0127], [1.5, 3.0], accelerate=False)
    assert np.array_equal(a.transmissibility, b.transmissibility)
    assert harmonic.DEFAULT_NUMERICS["accelerate"] is False


def _undamped(optf):
    """optf with every damping and friction term removed: a forced conservative oscillator,
    whose period map preserves area (det J = 1), so no steady state attracts it."""
    return optf.replace(
        seal_friction_N=0.0,
        guide_friction_N=0.0,
        quadratic_damping_compression_kg_per_m=0.0,
        quadratic_damping_extension_kg_per_m=0.0,
        hydraulic_stop_damping_kg_per_m=0.0,
        laminar_damping_N_s_per_m=0.0,
    )


def test_an_undamped_design_stops_early_not_converged(optf):
    """The default integrates it to max_periods in vain; the accelerated run predicts that it
    cannot settle and stops after GIVE_UP_ESTIMATES estimates, also not converged."""
    from suspension_lib.model import _engine

    p = _undamped(optf)
    slow = harmonic.steady_state(p, 0.0127, 3.0)
    fast = harmonic.steady_state(p, 0.0127, 3.0, accelerate=True)
    assert not slow.converged and slow.periods == harmonic.DEFAULT_NUMERICS["max_periods"]
    assert not fast.converged
    assert fast.periods <= 3 + _engine.GIVE_UP_ESTIMATES + 1 < slow.periods
    assert fast.warnings and any("converge" in w for w in fast.warnings)


def test_a_slowly_settling_damped_design_is_not_given_up(optf):
    """ζ = 0.002 (the default needs hundreds of periods): the map contracts, so the estimates
    extrapolate it instead of giving it up, to the exact transmissibility."""
    m, k = optf.mass_kg, optf.spring_rate_N_per_m
    c = 2 * 0.002 * math.sqrt(k * m)
    p = _undamped(optf).replace(air_area_m2=0.0, laminar_damping_N_s_per_m=c)
    w = 1.3 * math.sqrt(k / m)
    exact = math.sqrt((k**2 + (c * w) ** 2) / ((k - m * w**2) ** 2 + (c * w) ** 2))
    fast = harmonic.steady_state(p, 0.0127, w / (2 * math.pi), accelerate=True)
    assert fast.converged and fast.periods <= 12
    assert fast.transmissibility == pytest.approx(exact, rel=1e-4)


def test_the_optimizer_problem_takes_the_acceleration_and_refuses_it_elsewhere(optf):
    from suspension_lib.design.problem import chapter6_problem
    from suspension_lib.params import ParameterError

    x = np.ones(5)
    listing = chapter6_problem(optf, "frequency").objective(x)
    fast = chapter6_problem(optf, "frequency", accelerate=True)
    assert fast.objective(x) == pytest.approx(listing, rel=1e-3)
    assert fast.evaluate_many([x * 1.1])[0]["objective"] == pytest.approx(
        chapter6_problem(optf, "frequency").objective(x * 1.1), rel=1e-3
    )
    with pytest.raises(ParameterError, match="one-mass physical model"):
        chapter6_problem(optf, "time", accelerate=True)
    with pytest.raises(ParameterError, match="one-mass physical model"):
        chapter6_problem(optf, "frequency", model="physical-2dof", accelerate=True)
    physical = chapter6_problem(optf, "frequency", model="physical")
    fast = chapter6_problem(optf, "frequency", model="physical", accelerate=True)
    assert fast.objective(x) == pytest.approx(physical.objective(x), rel=1e-3)


def test_physical_model_accelerated_surface_agrees_with_a_tight_reference(optf):
    """The one-mass physical model (gravity, sag, stops): the accelerated surface against a
    tight reference (tolerance 1e-9, 20000 periods) within RTOL_VS_TIGHT, and against the
    default settling within RTOL_VS_DEFAULT, in fewer periods."""
    amps = indices.listing_amplitudes()[1][::5]
    freqs = np.geomspace(0.5, 20.0, 9)
    fast = harmonic.surface(optf, amps, freqs, model="physical", accelerate=True)
    slow = harmonic.surface(optf, amps, freqs, model="physical")
    tight = harmonic.surface(optf, amps, freqs, model="physical", tolerance=1e-9, max_periods=20000)
    assert fast.converged.all() and tight.converged.all()
    assert np.allclose(fast.transmissibility, tight.transmissibility, rtol=RTOL_VS_TIGHT)
    assert np.allclose(fast.transmissibility, slow.transmissibility, rtol=RTOL_VS_DEFAULT)
    assert fast.periods.mean() < 0.6 * slow.periods.mean()


def test_physical_model_undamped_design_stops_early_and_two_masses_are_refused(optf):
    from suspension_lib.model import _engine

    p = _undamped(optf)
    slow = harmonic.steady_state(p, 0.0127, 3.0, model="physical")
    fast = harmonic.steady_state(p, 0.0127, 3.0, model="physical", accelerate=True)
    assert not slow.converged and not fast.converged
    # Measured: 14 periods (the listing's case: 12), against max_periods = 400.
    assert fast.periods <= 2 * _engine.GIVE_UP_ESTIMATES < slow.periods == 400
    with pytest.raises(ValueError, match="not physical-2dof"):
        harmonic.steady_state(optf, 0.0127, 3.0, model="physical-2dof", accelerate=True)
