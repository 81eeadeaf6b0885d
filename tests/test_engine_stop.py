"""The engine stops a run where the air column is exhausted (issue #11, item 1).

The listing model's gas volume ``V0 − A z`` vanishes at ``z = V0/A``; the engine stops the
integration at that event (to :data:`~suspension_lib.model.forces.AIR_VOLUME_FLOOR`), with
the status ``air_exhausted``, instead of integrating on a floored volume.
"""

import json

import numpy as np
import pytest

from suspension_lib import params
from suspension_lib.model import _engine as engine
from suspension_lib.model import forces, harmonic, transient

OPTT = params.load("optt").system


@pytest.mark.parametrize("stick", ["thesis", "karnopp"])
def test_a_1000_m_per_s_step_stops_at_the_exhaustion(stick):
    r = transient.velocity_step(OPTT, 1000.0, stick=stick)
    v0_over_a = OPTT.air_volume_m3 / OPTT.air_area_m2
    assert r.status == "air_exhausted"
    # stopped at z = V0/A (to the floor of the gas volume, 1e-6 of V0), never past it
    assert r.max_travel_m == pytest.approx(v0_over_a, rel=2 * forces.AIR_VOLUME_FLOOR)
    assert r.max_travel_m <= forces.air_exhaustion_travel(OPTT.as_array()) * (1.0 + 1e-12)
    assert np.all(r.z_m <= r.max_travel_m)
    assert r.z_m[-1] == r.max_travel_m
    assert r.event_time_s == pytest.approx(r.time_s[-1])
    assert 0.0 < r.event_time_s < 1e-3
    assert np.isnan(r.peak_force_N) and np.isnan(r.it_percent)
    assert any(w.startswith("air volume exhausted") for w in r.warnings)
    assert not any(w.startswith("stroke:") for w in r.warnings)


def test_steps_report_their_status_per_velocity():
    r = transient.velocity_steps(OPTT, [2.0, 1000.0])
    assert list(r.status) == ["ok", "air_exhausted"]
    assert np.isfinite(r.peak_force_N[0]) and np.isnan(r.peak_force_N[1])
    assert "in 1 of 2 cases" in next(w for w in r.warnings if w.startswith("air volume"))


def test_a_normal_step_is_unchanged_bit_for_bit():
    """The values of OPTT's 2 m/s step before the stop was added (the same as the doctest)."""
    r = transient.velocity_step(OPTT, 2.0)
    assert r.status == "ok" and r.event_time_s is None
    assert r.peak_force_N == 555.8019537053278
    assert r.max_travel_m == 0.1730772453079279
    assert not any(w.startswith("air volume") for w in r.warnings)


def test_a_steady_state_that_exhausts_the_air_stops_with_a_status():
    # A soft air spring and no damping at resonance: the stroke runs into V0/A.
    soft = OPTT.replace(
        spring_rate_N_per_m=1.0,
        quadratic_damping_compression_kg_per_m=0.0,
        quadratic_damping_extension_kg_per_m=0.0,
        laminar_damping_N_s_per_m=0.0,
        hydraulic_stop_damping_kg_per_m=0.0,
    )
    r = harmonic.steady_state(soft, 0.30, 0.6)
    assert r.status == "air_exhausted", r
    assert np.isnan(r.transmissibility) and not r.converged
    # never past it (but for the bisection's 2^-60 of a step)
    assert r.max_abs_relative_displacement_m <= forces.air_exhaustion_travel(soft.as_array()) * (
        1.0 + 1e-12
    )
    assert r.event_time_s > 0.0
    assert any(w.startswith("air volume exhausted") for w in r.warnings)
    out, _ = harmonic.run_grid(soft, np.array([0.30, 0.001]), np.array([0.6, 0.6]))
    assert list(out[:, engine.OUT_STATUS]) == [engine.STATUS_AIR_EXHAUSTED, engine.STATUS_OK]
    assert np.isnan(out[1, engine.OUT_EVENT_T])


def test_the_cli_reports_the_status_in_strict_json(capsys):
    from suspension_lib.cli.main import main

    code = main(["simulate", "step", "optt", "--velocity-m-s", "1000", "--json"])
    doc = json.loads(capsys.readouterr().out, parse_constant=lambda c: pytest.fail(c))
    assert code == 0
    assert doc["status"] == "air_exhausted" and doc["event_time_s"] > 0.0
    assert doc["peak_force_N"] is None
