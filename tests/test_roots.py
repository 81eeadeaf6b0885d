"""``suspension_lib._roots.brentq`` is SciPy's brentq to the bit, with SciPy's errors."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import optimize

from suspension_lib import _roots
from suspension_lib.dampers import physical, shock


@pytest.mark.parametrize(
    ("f", "a", "b", "xtol", "rtol"),
    [
        (lambda x: x * x - 2.0, 0.0, 2.0, 2e-12, 8.881784197001252e-16),
        (lambda x: math.exp(x) - 3.0, -1.0, 4.0, 1e-9, 1e-12),
        (lambda x: math.copysign(abs(x - 0.3) ** 0.25, x - 0.3), -1.0, 1.0, 1e-16, 1e-13),
        (lambda x: x**3 - x - 1e-7, 0.5, 3.0, 1e-13, 4 * np.finfo(float).eps),
    ],
)
def test_the_root_is_scipys_to_the_bit(f, a, b, xtol, rtol):
    ours = _roots.brentq(f, a, b, xtol=xtol, rtol=rtol, maxiter=200)
    theirs = optimize.brentq(f, a, b, xtol=xtol, rtol=rtol, maxiter=200)
    assert type(ours) is float and ours == theirs


def test_damper_solves_are_unchanged_against_scipys_brentq(monkeypatch):
    """The shock's flow balance and the physical fork's nested balances, at points across
    both directions, with the module's root finder swapped back to SciPy's."""
    sp, fp = shock.ShockParams.load(), physical.PhysicalForkParams.load()
    points = [(-0.8, 0.0, 0.0), (-0.05, 1e-4, 0.0), (0.02, 0.0, 3e-4), (0.6, 5e-4, 1e-3)]
    zs = [fp.rig_mean_position_m - 0.03, fp.rig_mean_position_m + 0.02]

    def solved() -> list[float]:
        out = [shock.pressure_drop(sp, v, u3, u4) for v, u3, u4 in points]
        out += [physical.fork_pressure_drop(fp, z, v) for z in zs for v in (-2.0, -0.1, 0.3, 2.5)]
        return out

    ours = solved()

    def scipys(f, a, b, **kw):
        return float(optimize.brentq(f, a, b, **kw))

    monkeypatch.setattr(shock, "brentq", scipys)
    monkeypatch.setattr(physical, "brentq", scipys)
    assert ours == solved()


def test_nan_same_sign_bad_tolerance_and_no_convergence_raise_as_scipy():
    with pytest.raises(ValueError, match="is NaN; solver cannot continue"):
        _roots.brentq(lambda x: math.nan if x > 0.5 else -1.0, 0.0, 1.0)
    with pytest.raises(ValueError, match="different signs"):
        _roots.brentq(lambda x: x * x + 1.0, -1.0, 1.0)
    with pytest.raises(ValueError, match="xtol too small"):
        _roots.brentq(lambda x: x, -1.0, 1.0, xtol=0.0)
    with pytest.raises(ValueError, match="rtol too small"):
        _roots.brentq(lambda x: x, -1.0, 1.0, rtol=1e-17)
    with pytest.raises(RuntimeError, match="Failed to converge"):
        _roots.brentq(lambda x: math.copysign(abs(x - 0.3) ** 0.25, x - 0.3), -1.0, 1.0, maxiter=3)
