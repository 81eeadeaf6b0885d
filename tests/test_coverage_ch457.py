"""Coverage of chapters 4, 5 and 7 (issue 12): the library pieces the new scorecard rows use,
and the checklist bookkeeping (every checkable claim of these chapters is answered or a gap)."""

from __future__ import annotations

import csv
import fnmatch
import math

import numpy as np
import pytest

from suspension_lib import params, thesis
from suspension_lib._resources import data_dir
from suspension_lib.performance import indices
from suspension_lib.reproduction import scorecard
from suspension_lib.stochastic import errors, linearization, sm50, spectra

CHAPTERS = (4, 5, 7)
# The numeric rows these chapters added, with the rule that must pin their tolerance.
NUMERIC_IDS = (
    "sec4.2.2/step_velocity_from_jump",
    "sec5.2/tr_high_range_multiple",
    "fig7.10/dhlem_change_frequency",
    "fig7.12/dhlfm_change_frequency",
    "fig7.10/hl_dhl_identical_frequency",
    "fig7.12/hl_dhl_congruent_frequency",
    "sec7.6.2/weight_D_two",
    "sec7.6.2/weight_D_five",
)


@pytest.fixture(scope="module")
def stochastic_system():
    return params.load("stochastic").system


@pytest.fixture(scope="module")
def field():
    return spectra.load("field")


def test_every_checkable_claim_of_ch4_ch5_ch7_is_mapped_not_a_gap():
    df = thesis.claims()
    with (data_dir() / "thesis" / "coverage_gaps.csv").open(encoding="utf-8") as fh:
        gaps = {r["id"]: r for r in csv.DictReader(fh)}
    assert not [g for g, r in gaps.items() if int(r["chapter"]) in CHAPTERS], "open gaps left"
    answered = {i for _, ids in scorecard.checklist_map() for i in ids}
    rows = df[df["checkable"] & df["chapter"].isin(CHAPTERS)]
    missing = sorted(set(rows["id"]) - answered)
    assert not missing, f"checkable rows no claim pattern answers: {missing}"


@pytest.mark.parametrize("claim_id", NUMERIC_IDS)
def test_new_numeric_rows_have_a_pinned_rule(claim_id):
    rule = scorecard.tolerance_rule(claim_id)
    assert rule is not None and rule.pattern != "checklist/*", claim_id
    assert rule.justification
    assert scorecard.checklist_ids(claim_id), claim_id


def test_frequency_ranges_match_their_quotes():
    for name in ("low", "high", "coulomb_dominant"):
        lo, hi = thesis.frequency_range(name)
        assert 0.0 <= lo < hi <= 20.0
    with (data_dir() / "thesis" / "frequency_ranges.csv").open(encoding="utf-8") as fh:
        for r in csv.DictReader(fh):
            assert f"{r['low_hz']} to {r['high_hz']} Hz" in r["quote"], r["range"]
    with pytest.raises(KeyError):
        thesis.frequency_range("none")


def test_landing_velocity_is_free_fall():
    assert indices.landing_velocity_m_per_s(0.0) == 0.0
    assert math.isclose(indices.landing_velocity_m_per_s(2.0), math.sqrt(2 * 9.80665 * 2.0))
    with pytest.raises(ValueError):
        indices.landing_velocity_m_per_s(-1.0)


def test_first_stroke_area_is_the_kinetic_energy():
    system = params.load("optt").with_alternative("mass_kg", "text").system
    r = indices.first_stroke(system, [1.0, 3.0, 6.0])
    assert r.energy_mismatch.max() < 1e-3
    zc = system.hydraulic_stop_travel_m
    # below the stop the peak is at the stroke end; beyond it, at the stop
    assert r.peak_force_travel_m[0] == pytest.approx(r.max_travel_m[0], rel=1e-3)
    assert zc <= r.peak_force_travel_m[2] < r.max_travel_m[2]


def test_laboratory_dhlfm_limits(stochastic_system, field):
    free = linearization.laboratory_dhlfm(stochastic_system, field, guide_friction_N=0.0)
    ref = linearization.linearize(stochastic_system, field, "DHLFM")
    np.testing.assert_allclose(free.ms_acceleration, ref.ms_acceleration, rtol=1e-9, atol=0)
    np.testing.assert_allclose(free.rms_displacement_m, ref.rms_displacement_m, rtol=1e-9)
    lab = linearization.laboratory_dhlfm(
        stochastic_system, field, guide_friction_N=stochastic_system.seal_friction_N
    )
    assert np.all(np.isfinite(lab.ms_acceleration))
    assert lab.ms_acceleration.sum() < free.ms_acceleration.sum()
    with pytest.raises(Exception, match="guide_friction_N"):
        linearization.laboratory_dhlfm(stochastic_system, field, guide_friction_N=-1.0)


def test_laboratory_dhlfm_linear_limit_is_exact(stochastic_system, field):
    """No seal, quadratic or air terms: the guide friction's equivalent damper to ground gives
    |X/Y|² = (k² + (cω)²)/((k − mω²)² + ((c + c_g)ω)²) with c_g = F_g/(ωX/√2)."""
    linear = stochastic_system.replace(
        seal_friction_N=0.0,
        quadratic_damping_compression_kg_per_m=0.0,
        quadratic_damping_extension_kg_per_m=0.0,
        air_area_m2=0.0,
        laminar_damping_N_s_per_m=200.0,
    )
    guide = 5.0
    lab = linearization.laboratory_dhlfm(linear, field, guide_friction_N=guide)
    m, k, c = linear.mass_kg, linear.spring_rate_N_per_m, 200.0
    w, amp = field.omega_rad_per_s, field.amplitudes_m()
    x = np.sqrt(lab.ms_acceleration / field.ms_acceleration_m2_per_s4) * amp
    with np.errstate(divide="ignore"):  # a line the guide holds (X = 0): c_g infinite
        cg = guide / (w * x / math.sqrt(2.0))
    ha2 = (k**2 + (c * w) ** 2) / ((k - m * w**2) ** 2 + ((c + cg) * w) ** 2)
    np.testing.assert_allclose(
        lab.ms_acceleration, ha2 * field.ms_acceleration_m2_per_s4, rtol=1e-9
    )


def test_laboratory_dhlfm_meets_its_equations_where_the_guide_matches_the_seal(
    stochastic_system, field
):
    """The book's laboratory model (F_g = F_seal): every line converges, and each line's
    result satisfies the equivalent linear system it claims, written out here: ``|X/Y|² =
    (k² + (cω)²)/((k − mω²)² + ((c + c_g)ω)²)`` with ``c_g = F_g/(ωX/√2)``, ``c`` the force
    law ``L + T v + F_seal/v`` at ``v = ωZ/√2`` and ``k`` the force stiffness at Z. (The
    relaxation alone left 23 of the 40 lines drifting after 20000 steps, up to 3.7× off.)"""
    s = stochastic_system
    guide = s.seal_friction_N
    lab = linearization.laboratory_dhlfm(s, field, guide_friction_N=guide)
    assert set(lab.exit_reason) == {"converged"}
    terms = linearization.NonlinearTerms.from_params(s)
    w, amp, sa = field.omega_rad_per_s, field.amplitudes_m(), field.ms_acceleration_m2_per_s4
    m, c, k = s.mass_kg, lab.equivalent_damping_N_s_per_m, lab.equivalent_stiffness_N_per_m
    x = np.sqrt(lab.ms_acceleration / sa) * amp
    z = lab.rms_displacement_m / linearization.RMS_FACTOR
    cg = guide / (w * x / math.sqrt(2.0))
    ha2 = (k**2 + (c * w) ** 2) / ((k - m * w**2) ** 2 + ((c + cg) * w) ** 2)
    np.testing.assert_allclose(lab.ms_acceleration, ha2 * sa, rtol=1e-9)
    hz2 = ((m * w**2) ** 2 + (cg * w) ** 2) / ((k - m * w**2) ** 2 + ((c + cg) * w) ** 2)
    np.testing.assert_allclose(z, np.sqrt(hz2) * amp, rtol=1e-9)
    v = w * z / math.sqrt(2.0)
    law = terms.laminar_N_s_per_m + terms.quadratic_kg_per_m * v + terms.coulomb_N / v
    np.testing.assert_allclose(c, law, rtol=1e-9)
    np.testing.assert_allclose(k, linearization.force_stiffness(z, terms), rtol=1e-9)


def test_energy_residual_and_damping_parts(stochastic_system, field):
    dhlem = linearization.linearize(stochastic_system, field, "DHLEM")
    assert np.nanmax(linearization.energy_residual(dhlem, stochastic_system)) < 1e-9
    hlem = linearization.linearize(stochastic_system, field, "HLEM")
    assert np.nanmax(linearization.energy_residual(hlem, stochastic_system)) > 1e-3
    parts = linearization.damping_parts(
        linearization.linearize(stochastic_system, field, "DHLFM"), stochastic_system
    )
    moving = np.isfinite(parts["coulomb_N_s_per_m"])
    assert moving.any()
    assert np.all(parts["coulomb_N_s_per_m"][moving] > 0)


def test_band_errors_over_all_lines_are_the_table_measures(stochastic_system, field):
    truth = sm50.true_response(stochastic_system, field, "coulomb")
    runs = linearization.linearize_all(stochastic_system, field, "coulomb", methods=("DHLFM",))
    tab = errors.band_errors(truth, runs, 0.0, 20.0)
    em = errors.error_measures(truth, runs["DHLFM"])
    assert tab.loc["DHLFM", "acceleration"] == pytest.approx(em.ms_acceleration_m2_per_s4)
    assert tab.loc["DHLFM", "displacement"] == pytest.approx(em.displacement_m)


def test_spectrum_step_finds_the_largest_drop_above():
    f = np.arange(1, 41) * 0.5
    a = np.where(f <= 12.5, 1.0, 1e-3)
    a[3] = 1e-6  # a drop below the search limit is ignored
    assert errors.spectrum_step_hz(f, a, 8.0) == 12.5
    assert fnmatch.fnmatchcase("fig7.10/dhlem_change_frequency", "fig7.1[02]/*_frequency")
