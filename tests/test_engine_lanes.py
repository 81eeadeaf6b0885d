"""The lanes of ``harmonic_grid`` (several cases advanced together, issue #15) give every case
the result ``harmonic_case`` gives it alone, to the bit, in every branch of the engine."""

from __future__ import annotations

import numpy as np
import pytest

from suspension_lib import params
from suspension_lib.model import _engine as engine
from suspension_lib.model.forces import I_K, I_SEAL, I_TC, I_TE, I_THYD, I_V0, I_ZC

#: Numerical options (steps per period, tolerance, min, max periods, consecutive).
NUMERICS = (40, 1e-3, 3, 60, 2)


def _cases(n_designs: int = 12, seed: int = 3):
    """Designs around optf (some without damping, spring or friction; some with the stop
    within reach) over a grid of amplitudes and frequencies: stuck, slipping, converged,
    capped, stop crossings and exhausted air columns."""
    rng = np.random.default_rng(seed)
    row = params.load("optf").system.as_table(1)[0]
    amps, freqs = np.meshgrid([0.005, 0.03, 0.06], [0.7, 1.5, 3.0, 8.0])
    rows = []
    for d in range(n_designs):
        p = row.copy()
        for i in (I_K, I_SEAL, I_TC, I_TE, I_THYD):
            p[i] *= rng.choice([0.0, 0.3, 1.0, 2.0])
        p[I_V0] *= rng.uniform(0.9, 2.5)
        if d % 3 == 0:
            p[I_ZC] *= 0.2
        rows.append(np.tile(p, (amps.size, 1)))
    reps = len(rows)
    return np.vstack(rows), np.tile(amps.ravel(), reps), np.tile(freqs.ravel(), reps)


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
    # The threads (each a stride of the cases) do not change a case's result.
    for threads in (1, 2, amps.size + 5):
        again = engine.harmonic_grid(
            table, amps, freqs, mode, steps, tol, lo, hi, consecutive, accelerate, threads
        )
        np.testing.assert_array_equal(again, out)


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
