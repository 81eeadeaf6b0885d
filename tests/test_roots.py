"""``suspension_lib._roots.brentq`` (SciPy's compiled routine) and ``brentq_python`` (the
same routine written out in Python) are SciPy's brentq to the bit, with SciPy's errors."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import optimize

from suspension_lib import _roots
from suspension_lib.dampers import physical, shock

SOLVERS = [_roots.brentq, _roots.brentq_python]


@pytest.mark.parametrize(
    ("f", "a", "b", "xtol", "rtol"),
    [
        (lambda x: x * x - 2.0, 0.0, 2.0, 2e-12, 8.881784197001252e-16),
        (lambda x: math.exp(x) - 3.0, -1.0, 4.0, 1e-9, 1e-12),
        (lambda x: math.copysign(abs(x - 0.3) ** 0.25, x - 0.3), -1.0, 1.0, 1e-16, 1e-13),
        (lambda x: x**3 - x - 1e-7, 0.5, 3.0, 1e-13, 4 * np.finfo(float).eps),
    ],
)
@pytest.mark.parametrize("solver", SOLVERS)
def test_the_root_is_scipys_to_the_bit(solver, f, a, b, xtol, rtol):
    ours = solver(f, a, b, xtol=xtol, rtol=rtol, maxiter=200)
    theirs = optimize.brentq(f, a, b, xtol=xtol, rtol=rtol, maxiter=200)
    assert type(ours) is float and ours == theirs


def test_the_python_routine_takes_scipys_iterates():
    """300 random cubics and exponentials, each bracket and tolerance drawn at random: the
    same points evaluated in the same order as SciPy's brentq, so the same root."""
    rng = np.random.default_rng(15)
    for _ in range(300):
        c = rng.normal(size=4)
        k = rng.uniform(0.1, 3.0)
        root = rng.uniform(-1.0, 1.0)
        if rng.random() < 0.5:

            def g(x, c=c, root=root):
                return (x - root) * (c[0] * c[0] + 0.1 + c[1] * (x - root) ** 2) + c[2] * 1e-3

        else:

            def g(x, k=k, root=root, c=c):
                return math.exp(k * (x - root)) - 1.0 + c[3] * 1e-4

        a, b = root - rng.uniform(0.5, 3.0), root + rng.uniform(0.5, 3.0)
        if g(a) * g(b) >= 0:
            continue
        xtol = 10.0 ** rng.uniform(-15, -6)
        seen: dict[str, list[float]] = {"ours": [], "theirs": []}

        def logged(name, g=g, seen=seen):
            return lambda x: (seen[name].append(x), g(x))[1]

        ours = _roots.brentq_python(logged("ours"), a, b, xtol=xtol, maxiter=200)
        theirs = optimize.brentq(logged("theirs"), a, b, xtol=xtol, maxiter=200)
        assert ours == theirs and seen["ours"] == seen["theirs"]


def test_the_static_sag_is_unchanged_against_scipys_brentq(monkeypatch):
    """The physical model's sag (brentq_python: no scipy.optimize import) is the root
    SciPy's brentq gives, to the bit, for the bundled sets."""
    from suspension_lib import params
    from suspension_lib.model import physical as physical_model

    q = physical_model.physical_vector(physical_model.load_physical())
    systems = [params.load(n).system for n in ("optf", "optt", "existing_design")]

    def sags() -> list[float]:
        return [
            physical_model._solve_sag(s.as_array(), q, 9.81 * s.mass_kg, s.max_travel_m)
            for s in systems
        ]

    ours = sags()
    monkeypatch.setattr(physical_model, "brentq_python", _scipys)
    assert ours == sags() and all(
        0.0 < z < s.max_travel_m for z, s in zip(ours, systems, strict=True)
    )


def _scipys(f, a, b, **kw):
    return float(optimize.brentq(f, a, b, **kw))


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
    monkeypatch.setattr(shock, "brentq", _scipys)
    monkeypatch.setattr(physical, "brentq", _scipys)
    assert ours == solved()


@pytest.mark.parametrize("solver", SOLVERS)
def test_nan_same_sign_bad_tolerance_and_no_convergence_raise_as_scipy(solver):
    with pytest.raises(ValueError, match="is NaN; solver cannot continue"):
        solver(lambda x: math.nan if x > 0.5 else -1.0, 0.0, 1.0)
    with pytest.raises(ValueError, match="different signs"):
        solver(lambda x: x * x + 1.0, -1.0, 1.0)
    with pytest.raises(ValueError, match="xtol too small"):
        solver(lambda x: x, -1.0, 1.0, xtol=0.0)
    with pytest.raises(ValueError, match="rtol too small"):
        solver(lambda x: x, -1.0, 1.0, rtol=1e-17)
    with pytest.raises(RuntimeError, match="Failed to converge"):
        solver(lambda x: math.copysign(abs(x - 0.3) ** 0.25, x - 0.3), -1.0, 1.0, maxiter=3)
