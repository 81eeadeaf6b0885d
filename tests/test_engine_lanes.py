"""The lanes of ``harmonic_grid`` and ``step_grid`` (several cases advanced together, issue
#15) give every case the result ``harmonic_case`` or ``step_case`` gives it alone, to the bit,
in every branch of the engine; those of ``physical_harmonic_grid``, which has no one-case
function, the result the case gets run by itself."""

from __future__ import annotations

import numpy as np
import pytest

from suspension_lib import params
from suspension_lib.model import _engine as engine
from suspension_lib.model.forces import I_K, I_SEAL, I_TC, I_TE, I_THYD, I_V0, I_ZC

#: Numerical options (steps per period, tolerance, min, max periods, consecutive).
NUMERICS = (40, 1e-3, 3, 60, 2)


def _designs(row, n_designs, rng, v0_factor, zc_factor=1.0, spring_kept=False):
    """``n_designs`` parameter rows around ``row``: the spring, damping and frictions each
    scaled by 0, 0.3, 1 or 2 at random (the spring, when kept, by 0.5-2), V0 by
    ``v0_factor(d)``, every third design's Z_c by ``zc_factor``."""
    table = np.tile(row, (n_designs, 1))
    for d, p in enumerate(table):
        for i in (I_K, I_SEAL, I_TC, I_TE, I_THYD):
            if spring_kept and i == I_K:
                p[i] *= rng.uniform(0.5, 2.0)
            else:
                p[i] *= rng.choice([0.0, 0.3, 1.0, 2.0])
        p[I_V0] *= v0_factor(d)
        if d % 3 == 0:
            p[I_ZC] *= zc_factor
    return table


def _cases(n_designs: int = 12, seed: int = 3):
    """Designs around optf (some without damping, spring or friction; some with the stop
    within reach) over a grid of amplitudes and frequencies: stuck, slipping, converged,
    capped, stop crossings and exhausted air columns."""
    rng = np.random.default_rng(seed)
    row = params.load("optf").system.as_table(1)[0]
    amps, freqs = np.meshgrid([0.005, 0.03, 0.06], [0.7, 1.5, 3.0, 8.0])
    designs = _designs(row, n_designs, rng, lambda d: rng.uniform(0.9, 2.5), zc_factor=0.2)
    table = np.repeat(designs, amps.size, axis=0)
    return table, np.tile(amps.ravel(), n_designs), np.tile(freqs.ravel(), n_designs)


def _same_for_any_threads(grid, args, out):
    """The threads (each a stride of the cases) do not change a case's result."""
    for threads in (1, 2, out.shape[0] + 5):
        np.testing.assert_array_equal(grid(*args, threads), out)


@pytest.mark.parametrize("mode", [engine.MODE_THESIS, engine.MODE_KARNOPP])
@pytest.mark.parametrize("accelerate", [False, True])
def test_lanes_give_each_case_its_own_result_to_the_bit(mode, accelerate):
    table, amps, freqs = _cases()
    steps, tol, lo, hi, consecutive = NUMERICS
    alone = np.array(
        [
            engine.harmonic_case(
                table[c],
                amps[c],
                freqs[c],
                mode,
                steps,
                tol,
                lo,
                hi,
                consecutive,
                False,
                np.empty((5, 1)),
                accelerate,
            )  # fmt: skip
            for c in range(amps.size)
        ],
        dtype=float,
    )
    out = engine.harmonic_grid(
        table, amps, freqs, mode, steps, tol, lo, hi, consecutive, accelerate, 3
    )
    # The cases cover the branches: held for the whole run (thesis) or stuck (karnopp), capped
    # at max_periods, converged, and the stop's edge crossed.
    assert out[:, engine.OUT_CONVERGED].min() == 0.0 < out[:, engine.OUT_CONVERGED].max()
    assert out[:, engine.OUT_STUCK].max() == 1.0
    assert (out[:, engine.OUT_MAX_Z] >= table[:, I_ZC]).any()
    np.testing.assert_array_equal(out, alone)
    _same_for_any_threads(
        engine.harmonic_grid,
        (table, amps, freqs, mode, steps, tol, lo, hi, consecutive, accelerate),
        out,
    )


def test_lanes_stop_at_the_air_exhaustion_as_one_case_does():
    table, amps, freqs = _cases(n_designs=3)
    table[:, I_V0] *= 0.12  # the air column used up within the larger amplitudes' travel
    table[:, I_K] = 0.0
    steps, tol, lo, hi, consecutive = NUMERICS
    out = engine.harmonic_grid(
        table, amps, freqs, engine.MODE_THESIS, steps, tol, lo, hi, consecutive, False, 2
    )
    status = out[:, engine.OUT_STATUS]
    assert (status == engine.STATUS_AIR_EXHAUSTED).any() and (status == engine.STATUS_OK).any()
    for c in range(amps.size):
        alone = engine.harmonic_case(
            table[c], amps[c], freqs[c], engine.MODE_THESIS, steps, tol, lo, hi, consecutive,
            False, np.empty((5, 1)), False,
        )  # fmt: skip
        np.testing.assert_array_equal(out[c], np.array(alone, dtype=float))


def test_an_empty_grid_gives_no_rows():
    out = engine.harmonic_grid(
        np.zeros((0, 15)), np.zeros(0), np.zeros(0), 0, 10, 1e-3, 3, 10, 2, False, 2
    )
    assert out.shape == (0, engine.N_OUT)


# --- the lanes of step_grid --------------------------------------------------------------------

#: Step (s) of the step responses.
STEP_H = 2e-4


def _step_cases(n_designs: int = 10, seed: int = 5):
    """Designs around optt (some without damping, spring or friction; some with the stop
    within reach, some with a small air column) from several initial states: strokes that
    end, that reach the stop, that exhaust the air, that start at rest or extending."""
    rng = np.random.default_rng(seed)
    row = params.load("optt").system.as_table(1)[0]
    z0, zd0 = np.meshgrid([0.0, 0.05, 0.15], [-1.0, 0.0, 0.3, 2.0, 6.0])
    designs = _designs(
        row, n_designs, rng, lambda d: rng.uniform(0.3, 2.5) if d % 4 else 0.15, zc_factor=0.3
    )
    table = np.repeat(designs, z0.size, axis=0)
    return table, np.tile(z0.ravel(), n_designs), np.tile(zd0.ravel(), n_designs)


def _steps_alone(table, z0s, zd0s, vb, t_max, mode, stop):
    return np.array(
        [
            engine.step_case(
                table[c], mode, z0s[c], zd0s[c], vb, STEP_H, t_max, stop, False, np.empty((4, 1))
            )
            for c in range(z0s.size)
        ],
        dtype=float,
    )


@pytest.mark.parametrize("mode", [engine.MODE_THESIS, engine.MODE_KARNOPP])
@pytest.mark.parametrize(("vb", "t_max", "stop"), [(0.0, 0.5, True), (0.4, 0.08, False)])
def test_step_lanes_give_each_case_its_own_result_to_the_bit(mode, vb, t_max, stop):
    table, z0s, zd0s = _step_cases()
    alone = _steps_alone(table, z0s, zd0s, vb, t_max, mode, stop)
    recs = np.zeros((z0s.size, 4, 1))
    out = engine.step_grid(table, z0s, zd0s, vb, STEP_H, t_max, mode, stop, False, recs, 3)
    status = out[:, engine.STEP_STATUS]
    # The cases cover the branches: strokes that end and that do not (at rest, extending,
    # or cut at t_max), the stop's edge reached, the air exhausted.
    assert out[:, engine.STEP_ENDED].min() == 0.0 < out[:, engine.STEP_ENDED].max()
    assert (out[:, engine.STEP_MAX_TRAVEL] >= table[:, I_ZC]).any()
    assert (status == engine.STATUS_AIR_EXHAUSTED).any() and (status == engine.STATUS_OK).any()
    np.testing.assert_array_equal(out, alone)
    _same_for_any_threads(
        engine.step_grid, (table, z0s, zd0s, vb, STEP_H, t_max, mode, stop, False, recs), out
    )


def test_recorded_steps_are_the_cases_alone_and_the_lanes_rows():
    table, z0s, zd0s = _step_cases(n_designs=2)
    t_max = 0.05
    m = int(np.ceil(t_max / STEP_H)) + 2
    recs = np.zeros((z0s.size, 4, m))
    out = engine.step_grid(
        table, z0s, zd0s, 0.0, STEP_H, t_max, engine.MODE_THESIS, False, True, recs, 2
    )
    lanes = engine.step_grid(
        table,
        z0s,
        zd0s,
        0.0,
        STEP_H,
        t_max,
        engine.MODE_THESIS,
        False,
        False,
        np.zeros((z0s.size, 4, 1)),
        2,
    )
    np.testing.assert_array_equal(out, lanes)
    for c in range(z0s.size):
        rec = np.zeros((4, m))
        alone = engine.step_case(
            table[c], engine.MODE_THESIS, z0s[c], zd0s[c], 0.0, STEP_H, t_max, False, True, rec
        )
        np.testing.assert_array_equal(out[c], np.array(alone, dtype=float))
        np.testing.assert_array_equal(recs[c], rec)


def test_an_empty_step_grid_gives_no_rows():
    empty = np.zeros(0)
    out = engine.step_grid(
        np.zeros((0, 15)), empty, empty, 0.0, STEP_H, 0.1, 0, True, False, np.zeros((0, 4, 1)), 2
    )
    assert out.shape == (0, engine.N_STEP_OUT)


# --- the lanes of physical_step_grid -----------------------------------------------------------


def _physical_step_cases(two: bool, n_designs: int = 8, seed: int = 7):
    """Designs around optt on the physical model (one mass or two), from the static
    equilibrium and off it, at rest and at velocities up to 8 m/s: strokes that end, that hit
    the travel stops (the contact's sub-steps), that stick, that lift the wheel."""
    from suspension_lib.model import physical

    rng = np.random.default_rng(seed)
    system = params.load("optt").system
    phys = physical.load_physical()
    q = physical.physical_vector(phys, two_dof=two)
    sag = physical.static_sag_m(system, phys)
    u_s = physical.static_tyre_deflection_m(system, phys) if two else 0.0
    row = system.as_table(1)[0]
    z0, zd0 = np.meshgrid([sag, 0.5 * sag, sag + 0.05], [-1.5, 0.0, 0.5, 3.0, 8.0])
    designs = _designs(row, n_designs, rng, lambda d: rng.uniform(0.9, 2.5), zc_factor=0.3)
    table = np.repeat(designs, z0.size, axis=0)
    z0s, zd0s = np.tile(z0.ravel(), n_designs), np.tile(zd0.ravel(), n_designs)
    return table, q, z0s, zd0s, np.full(z0s.size, u_s), np.zeros(z0s.size)


@pytest.mark.parametrize("two", [False, True])
@pytest.mark.parametrize(("t_max", "stop"), [(0.5, True), (0.06, False)])
def test_physical_step_lanes_give_each_case_its_own_result_to_the_bit(two, t_max, stop):
    table, q, z0s, zd0s, u0s, ud0s = _physical_step_cases(two)
    h = STEP_H
    alone = np.array(
        [
            engine.physical_step_case(
                table[c],
                q,
                z0s[c],
                zd0s[c],
                u0s[c],
                ud0s[c],
                h,
                t_max,
                stop,
                False,
                np.empty((6, 1)),
            )  # fmt: skip
            for c in range(z0s.size)
        ],
        dtype=float,
    )
    recs = np.zeros((z0s.size, 6, 1))
    out = engine.physical_step_grid(table, q, z0s, zd0s, u0s, ud0s, h, t_max, stop, False, recs, 3)
    # The cases cover the branches: strokes that end and that do not, travel stops touched
    # (far more evaluations than four a step), the wheel off the ground (two masses).
    ended = out[:, engine.STEP_ENDED]
    assert ended.min() == 0.0 < ended.max()
    assert (out[:, engine.STEP_MAX_TRAVEL] > table[:, engine.I_ZMAX]).any()
    if two:
        assert (out[:, engine.PSTEP_AIRBORNE] > 0.0).any()
    np.testing.assert_array_equal(out[:, :6], alone[:, :6])
    np.testing.assert_array_equal(out[:, engine.PSTEP_AIRBORNE :], alone[:, 6:])
    _same_for_any_threads(
        engine.physical_step_grid,
        (table, q, z0s, zd0s, u0s, ud0s, h, t_max, stop, False, recs),
        out,
    )


def test_recorded_physical_steps_are_the_cases_alone_and_the_lanes_rows():
    table, q, z0s, zd0s, u0s, ud0s = _physical_step_cases(True, n_designs=1)
    t_max = 0.04
    m = int(np.ceil(t_max / STEP_H)) + 2
    recs = np.zeros((z0s.size, 6, m))
    out = engine.physical_step_grid(
        table, q, z0s, zd0s, u0s, ud0s, STEP_H, t_max, False, True, recs, 2
    )
    lanes = engine.physical_step_grid(
        table, q, z0s, zd0s, u0s, ud0s, STEP_H, t_max, False, False, np.zeros((z0s.size, 6, 1)), 2
    )
    np.testing.assert_array_equal(out, lanes)
    for c in range(z0s.size):
        rec = np.zeros((6, m))
        engine.physical_step_case(
            table[c], q, z0s[c], zd0s[c], u0s[c], ud0s[c], STEP_H, t_max, False, True, rec
        )
        np.testing.assert_array_equal(recs[c], rec)


# --- the lanes of physical_harmonic_grid -------------------------------------------------------


@pytest.mark.parametrize(("two", "accelerate"), [(False, False), (False, True), (True, False)])
def test_physical_harmonic_lanes_give_each_case_its_own_result_to_the_bit(two, accelerate):
    from suspension_lib.model import physical

    rng = np.random.default_rng(11)
    system = params.load("optf").system
    phys = physical.load_physical()
    q = physical.physical_vector(phys, two_dof=two)
    row = system.as_table(1)[0]
    amps, freqs = np.meshgrid([0.005, 0.03, 0.08], [0.7, 1.5, 3.0, 8.0, 16.0])
    designs = _designs(row, 6, rng, lambda d: rng.uniform(0.9, 2.5), spring_kept=True)
    table = np.repeat(designs, amps.size, axis=0)
    amps, freqs = np.tile(amps.ravel(), 6), np.tile(freqs.ravel(), 6)
    n = amps.size
    z_s = np.full(n, physical.static_sag_m(system, phys))
    u_s = np.full(n, physical.static_tyre_deflection_m(system, phys) if two else 0.0)
    steps, tol, lo, hi, consecutive = NUMERICS
    out = engine.physical_harmonic_grid(
        table, q, z_s, u_s, amps, freqs, steps, tol, lo, hi, consecutive, accelerate, 3
    )
    # The cases cover the branches: converged and capped, stuck, the travel stops touched,
    # the wheel off the ground (two masses).
    assert out[:, engine.POUT_CONVERGED].min() == 0.0 < out[:, engine.POUT_CONVERGED].max()
    assert out[:, engine.POUT_STUCK].max() == 1.0
    assert (out[:, engine.POUT_ZMAX] > table[:, engine.I_ZMAX]).any()
    if two:
        assert (out[:, engine.POUT_AIRBORNE] > 0.0).any()
    # The physical harmonic runs have no one-case function: a case run by itself (a grid of
    # one case), or alone in its lanes (threads >= n, in _same_for_any_threads), is the
    # reference.
    for c in range(n):
        one = slice(c, c + 1)
        alone = engine.physical_harmonic_grid(
            table[one], q, z_s[one], u_s[one], amps[one], freqs[one], steps, tol, lo, hi,
            consecutive, accelerate, 1,
        )  # fmt: skip
        np.testing.assert_array_equal(alone[0], out[c])
    args = (table, q, z_s, u_s, amps, freqs, steps, tol, lo, hi, consecutive, accelerate)
    _same_for_any_threads(engine.physical_harmonic_grid, args, out)
