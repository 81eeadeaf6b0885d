"""Chapter 7: spectra, the six equivalent linearizations, the SM50 "true" response, errors.

The reference values are closed forms from the literature (linear random vibration,
Jacobsen/Den Hartog equivalent viscous damping, Gaussian statistical linearization) or
independent numerical evaluations of the model's own force laws, not outputs of the code
under test.
"""

from __future__ import annotations

import math
import os
import subprocess
import sys

import numpy as np
import pytest

from suspension_lib import units
from suspension_lib.model import forces as system_mod
from suspension_lib.params import ParameterError, ParameterSet
from suspension_lib.stochastic import errors, linearization, spectra
from suspension_lib.stochastic.linearization import METHODS, NonlinearTerms

C_LIN = 180.0  # N·s/m, a laminar damper


@pytest.fixture(scope="module")
def stochastic():
    return ParameterSet.load("stochastic").system


@pytest.fixture(scope="module")
def linear(stochastic):
    """Friction, quadratic damping and air spring off; a linear damper c on."""
    return stochastic.replace(
        seal_friction_N=0.0,
        quadratic_damping_compression_kg_per_m=0.0,
        quadratic_damping_extension_kg_per_m=0.0,
        air_area_m2=0.0,
        laminar_damping_N_s_per_m=C_LIN,
    )


def exact_linear(m, c, k, f_hz, s):
    """|H_a|² S and |H_r/ω²| √S, written out from eqs. 7.1/7.2 independently."""
    w = 2 * np.pi * f_hz
    den = (k - m * w**2) ** 2 + (c * w) ** 2
    return (k**2 + (c * w) ** 2) / den * s, np.sqrt(m**2 / den * s)


# --- spectra ----------------------------------------------------------------------------


def test_field_reconstruction_shape_and_flag():
    field = spectra.load("field")
    assert field.frequencies_hz.size == 40
    np.testing.assert_allclose(field.frequencies_hz, 0.5 * np.arange(1, 41))
    assert field.frequencies_hz[np.argmax(field.ms_acceleration_m2_per_s4)] == 7.5
    assert field.is_reconstruction and "reconstruction" in field.label
    f, s = field.frequencies_hz, field.ms_acceleration_m2_per_s4
    assert s[(f >= 4) & (f <= 10)].sum() > 0.6 * s.sum()  # emphasis 4-10 Hz
    # the bundled file is the documented function's output (not typed by hand)
    np.testing.assert_allclose(s, spectra.field_reconstruction().ms_acceleration_m2_per_s4, 1e-5)


def test_white_is_flat_and_generated(stochastic):
    flat = spectra.load("white")
    assert not flat.is_reconstruction
    assert np.ptp(flat.ms_acceleration_m2_per_s4) == 0.0
    assert flat.ms_acceleration_m2_per_s4[0] == spectra.WHITE_LEVEL_M2_PER_S4
    np.testing.assert_allclose(flat.frequencies_hz, spectra.white().frequencies_hz)
    # HL on a flat spectrum: f_n (1.11 Hz spring only, 1.25 Hz with air) truncated to 1.0 Hz
    for case in ("coulomb", "all"):
        hl = linearization.linearize(stochastic, flat, "HLFM", case)
        assert hl.linearization_frequency_hz == 1.0


def test_amplitudes_are_the_listings_amp():
    flat = spectra.white(2.0, np.array([1.0, 5.0]))
    np.testing.assert_allclose(
        flat.amplitudes_m(), [2.0 / (2 * np.pi) ** 2, 2.0 / (10 * np.pi) ** 2]
    )


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("freq,ms_acceleration_m2_per_s4\n1,1\n", "frequency_hz: missing column"),
        ("frequency_hz,ms\n1,1\n", "ms_acceleration_m2_per_s4: missing column"),
        ("frequency_hz,ms_acceleration_m2_per_s4\n1,x\n", "ms_acceleration_m2_per_s4: row 1"),
        ("frequency_hz,ms_acceleration_m2_per_s4\n1,-1\n", "ms_acceleration_m2_per_s4: a mean"),
        ("frequency_hz,ms_acceleration_m2_per_s4\n2,1\n1,1\n", "strictly increase"),
        ("frequency_hz,ms_acceleration_m2_per_s4\n0,1\n", "must be > 0 Hz"),
        ("frequency_hz,ms_acceleration_m2_per_s4\n1,nan\n", "must be finite"),
        ("frequency_hz,ms_acceleration_m2_per_s4\n", "at least one line"),
        ("# reconstruction: maybe\nfrequency_hz,ms_acceleration_m2_per_s4\n1,1\n", "true or false"),
    ],
)
def test_bad_spectrum_files_are_rejected(tmp_path, text, message):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(ParameterError, match=message):
        spectra.load(path)


def test_user_spectrum_and_unknown_names(tmp_path):
    path = tmp_path / "mine.csv"
    path.write_text("# my track\nfrequency_hz,ms_acceleration_m2_per_s4,extra\n1,0.5,a\n2,0.25,b\n")
    mine = spectra.load(path)
    assert mine.name == "mine" and not mine.is_reconstruction
    np.testing.assert_array_equal(mine.ms_acceleration_m2_per_s4, [0.5, 0.25])
    with pytest.raises(ParameterError, match="unknown spectrum"):
        spectra.load("pink")
    with pytest.raises(ParameterError, match="not found"):
        spectra.load(tmp_path / "missing.csv")


# --- linear system: every method is exact -----------------------------------------------


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("name", ["white", "field"])
def test_every_method_returns_the_linear_system(linear, method, name):
    sp = spectra.load(name)
    res = linearization.linearize(linear, sp, method)
    rtol = 1e-6 if method.startswith("SL") else 1e-9
    np.testing.assert_allclose(res.equivalent_damping_N_s_per_m, C_LIN, rtol=rtol)
    np.testing.assert_allclose(res.equivalent_stiffness_N_per_m, linear.spring_rate_N_per_m, rtol)
    acc, disp = exact_linear(
        linear.mass_kg,
        C_LIN,
        linear.spring_rate_N_per_m,
        sp.frequencies_hz,
        sp.ms_acceleration_m2_per_s4,
    )
    np.testing.assert_allclose(res.ms_acceleration, acc, rtol=10 * rtol)
    np.testing.assert_allclose(res.rms_displacement_m, disp, rtol=10 * rtol)
    assert res.is_reconstruction == (name == "field")


def test_white_noise_variance_of_a_linear_oscillator(linear):
    """Σ_i S_z,i → G0 m²/(4kc) for white base acceleration of one-sided PSD G0 per Hz.

    ∫_0^∞ dω / |k − mω² + icω|² = π/(2kc) (e.g. Crandall & Mark), so with S_i = G0 Δf the
    discrete-line variance of z converges to G0/(2π) · m² π/(2kc).
    """
    g0, df = 0.8, 0.002
    f = df * (np.arange(60000) + 0.5)
    sp = spectra.Spectrum(f, np.full(f.size, g0 * df), "white-fine")
    res = linearization.linearize(linear, sp, "HLEM")
    variance = float(np.sum(res.rms_displacement_m**2))
    m, k = linear.mass_kg, linear.spring_rate_N_per_m
    assert variance == pytest.approx(g0 * m**2 / (4 * k * C_LIN), rel=2e-3)


# --- equivalent coefficients against closed forms and the model's force laws --------------


def test_harmonic_damping_equals_energy_dissipated_per_cycle():
    """π c ω Z² = ∮ F dz for T ż|ż| and F sgn ż (Jacobsen): c = 8TωZ/(3π) and 4F/(πωZ)."""
    w, z, t_q, f_c = 9.0, 0.012, 35.0, 24.0
    t = np.linspace(0.0, 2 * np.pi / w, 200001)
    zd = z * w * np.cos(w * t)
    for tq, fc, closed in (
        (t_q, 0.0, 8 * t_q * w * z / (3 * np.pi)),
        (0.0, f_c, 4 * f_c / (np.pi * w * z)),
    ):
        work = np.trapezoid((tq * zd * np.abs(zd) + fc * np.sign(zd)) * zd, t)
        assert work / (np.pi * w * z**2) == pytest.approx(closed, rel=1e-6)
        assert float(linearization.energy_damping(w, z, tq, fc)) == pytest.approx(closed, rel=1e-12)


def test_force_damping_is_the_force_at_the_rms_velocity():
    w, z, t_q, f_c = 9.0, 0.012, 35.0, 24.0
    v = w * z / math.sqrt(2.0)
    assert float(linearization.force_damping(w, z, t_q, f_c)) == pytest.approx(
        (t_q * v**2 + f_c) / v, rel=1e-12
    )


@pytest.mark.parametrize("law", [linearization.energy_damping, linearization.force_damping])
def test_damping_laws_float_path_is_bit_identical_to_the_array_path(law):
    """The iterations' plain-float path gives the array path's bits, and 0 amplitude its inf."""
    rng = np.random.default_rng(3)
    w = rng.uniform(0.5, 130.0, 500)
    z = 10.0 ** rng.uniform(-9.0, -0.5, 500)
    coeffs = (rng.uniform(0.0, 900.0, 500), rng.uniform(0.0, 60.0, 500), rng.uniform(0, 9, 500))
    for j in range(w.size):
        q, f, lam = (float(c[j]) for c in coeffs)
        fast = law(float(w[j]), float(z[j]), q, f, lam)
        assert type(fast) is float
        assert fast == float(law(w[j : j + 1], z[j : j + 1], q, f, lam)[0])
    assert law(9.0, 0.0, 35.0, 24.0) == math.inf
    with np.errstate(invalid="ignore"):
        assert math.isnan(law(9.0, 0.0, 35.0, 0.0))  # 0/0, as NumPy gives it


@pytest.mark.parametrize("energy", [True, False])
def test_compiled_damping_fixed_point_is_bit_identical_to_python(energy, monkeypatch):
    """The compiled loop against the same function run by Python, with Python's own ``x ** y``
    and the laws as Python functions (the loop the iterations ran before it was compiled):
    the same outcome, iteration and bits of c and z at 400 random lines run to their end,
    caps included, and at 4000 single iterations (where one differing bit of ``(k - mω²)²``
    would show: C's ``pow(x, 2)`` differs from ``x * x`` in about 1 double of 1200)."""
    compiled = linearization._fixed_point()
    rng = np.random.default_rng(11)
    outcomes = set()
    cases = []
    for case in range(4400):
        omega = float(rng.uniform(0.5, 130.0))
        k = float(rng.uniform(500.0, 8000.0))
        m = float(rng.uniform(5.0, 60.0))
        amp = float(10.0 ** rng.uniform(-5.0, -1.0))
        laws = tuple(float(x) for x in (rng.uniform(0, 900), rng.uniform(0, 60), rng.uniform(0, 9)))
        c_cap = float(10.0 ** rng.uniform(3.0, 8.0))
        d_cap = float(10.0 ** rng.uniform(8.0, 14.0))
        floor = float(10.0 ** rng.uniform(-9.0, -4.0))
        args = (energy, omega, 14.6, k, m * omega * omega, m * omega * omega * amp, laws,
                float(10.0 ** rng.uniform(-12, -2)), floor, c_cap, bool(rng.integers(2)), d_cap,
                int(rng.integers(1, 50)), int(rng.integers(50, 3000)), 2.0)  # fmt: skip
        if case >= 400:
            args = (*args[:12], 7, 7, 2.0)  # one iteration
        cases.append((args, compiled(*args)))
    monkeypatch.setattr(linearization, "_force_law_compiled", linearization._force_law)
    monkeypatch.setattr(linearization, "_energy_law_compiled", linearization._energy_law)
    for args, got in cases:
        expected = linearization._damping_fixed_point(*args)
        assert got[0] == expected[0] and got[3] == expected[3], args
        assert np.float64(got[1]).tobytes() == np.float64(expected[1]).tobytes(), args
        assert np.float64(got[2]).tobytes() == np.float64(expected[2]).tobytes(), args
        outcomes.add(got[0])
    assert len(outcomes) >= 3, outcomes  # the random lines reach caps as well as convergence


def test_compiled_harmonic_loop_is_bit_identical_to_python(stochastic, monkeypatch):
    """The compiled loop of the harmonic iterations (the fixed points and the stiffness
    updates between them) against the same loop run by Python with NumPy's
    ``energy_stiffness`` and ``force_stiffness`` (the loop before it was compiled): the same
    outcome, iteration and bits of c and k at 800 random lines of all four harmonic methods,
    with and without the air, under both tolerances, every outcome but the denominator cap
    reached."""
    import dataclasses

    base = NonlinearTerms.from_params(stochastic)
    rng = np.random.default_rng(5)
    lines = []
    for trial in range(200):
        terms = dataclasses.replace(
            base,
            mass_kg=base.mass_kg * rng.uniform(0.3, 3.0),
            spring_rate_N_per_m=base.spring_rate_N_per_m * rng.uniform(0.0, 3.0),
            air_area_m2=base.air_area_m2 * rng.choice([0.0, 1.0]) * rng.uniform(0.3, 3.0),
            air_volume_m3=base.air_volume_m3 * rng.uniform(0.3, 3.0),
            gas_constant_J=base.gas_constant_J * rng.uniform(0.3, 3.0),
            quadratic_kg_per_m=base.quadratic_kg_per_m * rng.choice([0.0, 0.3, 1.0, 3.0]),
            coulomb_N=base.coulomb_N * rng.choice([0.0, 0.3, 1.0, 3.0]),
            laminar_N_s_per_m=base.laminar_N_s_per_m * rng.choice([0.0, 0.3, 1.0, 3.0]),
        )
        tol = linearization.DEFAULT_TOLERANCES if trial % 2 else linearization.LISTING_TOLERANCES
        if trial % 7 == 0:
            tol = dataclasses.replace(tol, max_iterations=int(rng.integers(1, 30)))
        for method in ("HLEM", "DHLEM", "HLFM", "DHLFM"):
            omega, amp = float(rng.uniform(0.5, 130.0)), float(10.0 ** rng.uniform(-5.0, -0.5))
            got = linearization._harmonic_iteration(method, terms, omega, amp, tol)
            lines.append((method, terms, omega, amp, tol, got))
    compiled_harmonic = linearization._harmonic_kernel
    monkeypatch.setattr(linearization, "_harmonic_kernel", linearization._harmonic_loop)
    reasons = set()
    for method, terms, omega, amp, tol, got in lines:
        energy = method in ("HLEM", "DHLEM")
        law = linearization.energy_stiffness if energy else linearization.force_stiffness

        def numpy_stiffness(_energy, z, *_air, t=terms, f=law):
            return float(f(z, t))

        monkeypatch.setattr(linearization, "_stiffness_compiled", numpy_stiffness)
        expected = linearization._harmonic_iteration(method, terms, omega, amp, tol)
        assert got[2:] == expected[2:], (method, got, expected)
        assert np.float64(got[:2]).tobytes() == np.float64(expected[:2]).tobytes(), (got, expected)
        reasons.add(got[3])
    assert compiled_harmonic is not linearization._harmonic_loop
    assert reasons == {"converged", "max iterations", "amplitude floor", "end stop", "damping cap"}


def test_air_stiffness_formulas_against_the_engine_force_law(stochastic):
    """Energy: ∫ F_air over a compression + an extension quarter = k_air Z²; force: secants."""
    terms = NonlinearTerms.from_params(stochastic)
    for amp in (0.01, 0.1, 0.3):
        zz = np.linspace(0.0, amp, 20001)
        air_c = system_mod.forces(stochastic, zz, 0.0).air_N
        air_e = system_mod.forces(stochastic, -zz, 0.0).air_N
        work = np.trapezoid(air_c, zz) + np.trapezoid(-air_e, zz)
        k_energy = stochastic.spring_rate_N_per_m + work / amp**2
        assert float(linearization.energy_stiffness(amp, terms)) == pytest.approx(k_energy, 1e-6)
        zr = amp / math.sqrt(2.0)
        fp, fm = system_mod.forces(stochastic, np.array([zr, -zr]), 0.0).air_N
        k_force = stochastic.spring_rate_N_per_m + 0.5 * (fp - fm) / zr
        assert float(linearization.force_stiffness(amp, terms)) == pytest.approx(k_force, 1e-9)
    tangent = stochastic.spring_rate_N_per_m + (
        stochastic.air_gas_constant_J * stochastic.air_area_m2**2 / stochastic.air_volume_m3**2
    )
    assert float(linearization.energy_stiffness(1e-7, terms)) == pytest.approx(tangent, 1e-9)


def test_dhlem_coulomb_amplitude_is_den_hartogs(stochastic):
    """Pure Coulomb, equivalent linearization: Z² = ((mω²Y)² − (4F/π)²)/(k − mω²)²."""
    sp = spectra.white(1.5, np.array([3.0, 6.0, 12.0]))
    res = linearization.linearize(stochastic, sp, "DHLEM", "coulomb")
    m, k, f_c = stochastic.mass_kg, stochastic.spring_rate_N_per_m, stochastic.seal_friction_N
    w, y = sp.omega_rad_per_s, sp.amplitudes_m()
    z = np.sqrt(((m * w**2 * y) ** 2 - (4 * f_c / np.pi) ** 2) / (k - m * w**2) ** 2)
    np.testing.assert_allclose(res.rms_displacement_m, z / math.sqrt(2.0), rtol=1e-9)
    np.testing.assert_allclose(res.equivalent_damping_N_s_per_m, 4 * f_c / (np.pi * w * z), 1e-9)


def test_dhlfm_quadratic_is_a_fixed_point(stochastic):
    sp = spectra.load("field")
    res = linearization.linearize(stochastic, sp, "DHLFM", "quadratic")
    m, k, t_q = stochastic.mass_kg, stochastic.spring_rate_N_per_m, 35.93892
    w, c = sp.omega_rad_per_s, res.equivalent_damping_N_s_per_m
    z = m * w**2 * sp.amplitudes_m() / np.sqrt((k - m * w**2) ** 2 + (c * w) ** 2)
    np.testing.assert_allclose(c, t_q * w * z / math.sqrt(2.0), rtol=1e-9)


def test_hl_linearizes_at_the_peak_and_dhl_agrees_there(stochastic):
    sp = spectra.load("field")
    hl = linearization.linearize(stochastic, sp, "HLEM", "all")
    dhl = linearization.linearize(stochastic, sp, "DHLEM", "all")
    assert hl.linearization_frequency_hz == 7.5
    j = 14  # §7.5.3: "the DHL and HL results are identical at 7.5 Hz"
    assert hl.ms_acceleration[j] == pytest.approx(dhl.ms_acceleration[j], rel=1e-9)
    assert hl.rms_displacement_m[j] == pytest.approx(dhl.rms_displacement_m[j], rel=1e-9)


def test_listing_stale_amplitude_reproduces_hl50_disp(stochastic):
    sp = spectra.load("field")
    fixed = linearization.linearize(stochastic, sp, "HLFM", "coulomb")
    stale = linearization.linearize(stochastic, sp, "HLFM", "coulomb", listing_stale_amplitude=True)
    amp = sp.amplitudes_m()
    np.testing.assert_allclose(stale.rms_displacement_m, fixed.rms_displacement_m * amp[14] / amp)


@pytest.mark.parametrize(
    ("force", "closed"),
    [
        (lambda v: 35.0 * v * np.abs(v), lambda s: 35.0 * math.sqrt(8 / math.pi) * s),
        (lambda v: 24.0 * np.sign(v), lambda s: 24.0 * math.sqrt(2 / math.pi) / s),
        (lambda v: 7.0 * v**3, lambda s: 3 * 7.0 * s**2),
    ],
)
def test_gaussian_statistical_linearization(force, closed):
    for sigma in (0.05, 0.3, 1.2):
        assert linearization.gaussian_equivalent_damping(force, sigma) == pytest.approx(
            closed(sigma), rel=1e-8
        )


def test_cases_switch_the_nonlinearities(stochastic):
    coul = linearization.apply_case(stochastic, "coulomb")
    assert coul.quadratic_damping_compression_kg_per_m == 0 and coul.air_area_m2 == 0
    assert coul.seal_friction_N == stochastic.seal_friction_N
    quad = linearization.apply_case(stochastic, "quadratic")
    assert quad.seal_friction_N == 0 and quad.air_area_m2 == 0
    assert linearization.apply_case(stochastic, "all") == stochastic
    with pytest.raises(ParameterError, match="case"):
        linearization.apply_case(stochastic, "cubic")
    with pytest.raises(ParameterError, match="method"):
        linearization.linearize(stochastic, spectra.load("white"), "XYZ")


# --- the true response (engine) and the error measures ----------------------------------


def test_true_response_of_a_linear_system_is_eq_7_1(linear):
    from suspension_lib.stochastic import sm50 as truth

    sp = spectra.white(1.0, np.array([0.8, 1.5, 4.0, 9.0]))
    true = truth.true_response(linear, sp, case="all")
    acc, disp = exact_linear(
        linear.mass_kg,
        C_LIN,
        linear.spring_rate_N_per_m,
        sp.frequencies_hz,
        sp.ms_acceleration_m2_per_s4,
    )
    assert true.converged.all()
    np.testing.assert_allclose(true.ms_acceleration, acc, rtol=5e-3)
    np.testing.assert_allclose(true.rms_displacement_m, disp, rtol=5e-3)


def test_true_response_stuck_line_moves_with_the_base(stochastic):
    from suspension_lib.stochastic import sm50 as truth

    f_over_m = stochastic.seal_friction_N / stochastic.mass_kg
    s_stuck = 0.4 * f_over_m**2  # √(2S) < F/m: no breakaway (SM50 label 50)
    sp = spectra.Spectrum(np.array([15.0]), np.array([s_stuck]), "one")
    true = truth.true_response(stochastic, sp, case="coulomb")
    assert true.stuck[0]
    assert true.ms_acceleration[0] == pytest.approx(s_stuck, rel=1e-9)
    assert true.rms_displacement_m[0] == 0.0


def test_error_measures_units(linear):
    from suspension_lib.stochastic import sm50 as truth

    sp = spectra.white(1.0, np.array([2.0, 6.0]))
    true = truth.true_response(linear, sp)
    res = linearization.linearize(linear, sp, "DHLFM")
    e = errors.error_measures(true, res)
    expected = np.mean(np.abs(true.ms_acceleration - res.ms_acceleration))
    assert e.ms_acceleration_m2_per_s4 == pytest.approx(expected)
    assert e.ms_acceleration_ft2_per_s4 == pytest.approx(expected / units.FT_TO_M**2)
    assert e.displacement_ft == pytest.approx(e.displacement_m / 0.3048)
    assert e.ms_acceleration_m2_per_s4 < 1e-2 * np.mean(true.ms_acceleration)


def test_plots_label_the_reconstruction(stochastic):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from suspension_lib.stochastic import sm50 as truth

    sp = spectra.load("field")
    ax = sp.plot()
    assert "reconstruction" in ax.get_title()
    res = linearization.linearize(stochastic, sp, "DHLFM", "coulomb")
    sub = spectra.Spectrum(sp.frequencies_hz[:3], sp.ms_acceleration_m2_per_s4[:3], "field", True)
    axes = res.plot()
    assert "reconstruction" in axes[0].get_title()
    true = truth.true_response(stochastic, sub, "coulomb")
    assert "reconstruction" in true.label
    true.plot()
    plt.close("all")


def test_sm50_duration_runs_five_seconds_plus_the_windows(linear):
    from suspension_lib.stochastic import sm50 as truth

    sp = spectra.white(1.0, np.array([2.0, 7.5]))
    true = truth.true_response(linear, sp, sm50_duration=True)
    np.testing.assert_array_equal(true.periods, [10 + 5, 38 + 5])
    acc, _ = exact_linear(linear.mass_kg, C_LIN, linear.spring_rate_N_per_m, sp.frequencies_hz, 1.0)
    np.testing.assert_allclose(true.ms_acceleration, acc, rtol=2e-2)  # transient decayed


#: Prints the bits of SLEM's and SLFM's coefficients and spectra for three cases, field spectrum.
_SL_BITS = """
from suspension_lib.params import ParameterSet
from suspension_lib.stochastic import linearization, spectra
system, spectrum = ParameterSet.load("stochastic").system, spectra.load("field")
for method in ("SLEM", "SLFM"):
    for case in ("quadratic", "coulomb", "all"):
        r = linearization.linearize(system, spectrum, method, case=case)
        for a in (r.equivalent_damping_N_s_per_m, r.equivalent_stiffness_N_per_m,
                  r.ms_acceleration, r.rms_displacement_m):
            print(a.tobytes().hex())
"""


def test_sl_methods_give_the_same_bits_with_and_without_numpys_avx512():
    """SLEM and SLFM take the C library's log1p, log10 and pow (``linearization._libm``), not
    NumPy's loops, which use AVX-512 code on a processor that has it (one unit in the last
    place off the C library in a few per cent of the arguments) and the C library without:
    the same bits in a process whose NumPy is kept from its AVX-512 code
    (``NPY_DISABLE_CPU_FEATURES``, NumPy 2.4's names of the x86-64 AVX-512 groups) as in
    one that uses what the processor has. On a processor without AVX-512 both runs are
    NumPy's ordinary code and the test checks nothing beyond determinism."""
    runs = []
    for disable in ("", "X86_V4 AVX512_ICL AVX512_SPR"):
        env = {k: v for k, v in os.environ.items() if k != "NPY_DISABLE_CPU_FEATURES"}
        if disable:
            env["NPY_DISABLE_CPU_FEATURES"] = disable
        done = subprocess.run(
            [sys.executable, "-W", "ignore", "-c", _SL_BITS],
            env=env, capture_output=True, text=True, timeout=120,
        )  # fmt: skip
        assert done.returncode == 0, done.stderr
        runs.append(done.stdout.split())
    assert len(runs[0]) == 24 and runs[0] == runs[1]
