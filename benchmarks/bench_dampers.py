"""Benchmark of the dampers' root finding: ``suspension_lib._roots.brentq`` against SciPy's.

Usage::

    .venv/bin/python benchmarks/bench_dampers.py [--repeats 5] [--json PATH]

Times, round-robin, ``--repeats`` runs each after a warm-up, three damper workloads of
chapter 3 and the damper tests:

- ``simulate``: rig strokes of the works shock (``shock.simulate``: valve dynamics and a flow
  balance per time step) at 12.7 mm and 0.5, 2 and 5 Hz (``max_step_s = 2e-4``); the
  baseline runs its time loop as Python with :func:`scipy.optimize.brentq` (the loop before
  it was compiled);
- ``shock``: the shock's quasi-static force (valve lifts set by the pressure) at 401 velocities
  from -2 to 2 m/s (a flow balance per velocity; ``simulate()``'s time loop is compiled and
  does not use either root finder);
- ``fork``: the physical fork's damping force on a grid of 7 positions × 301 velocities
  (nested flow balances: each path's flow inverted inside the balance);
- ``sag``: the physical model's static sag of 200 designs (mass scaled).

Each with the library's root finder (``ours``: SciPy's compiled Brent routine without the
per-call ``np.isnan`` wrapper) and with :func:`scipy.optimize.brentq` swapped in (``scipy``,
the baseline). It prints the medians, their ratio and whether the results are bit-identical.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
from contextlib import contextmanager
from pathlib import Path

import numpy as np
from _round_robin import round_robin  # benchmarks/ is on sys.path (run as a script)
from scipy import optimize

from suspension_lib import params
from suspension_lib.dampers import physical, rig, shock
from suspension_lib.model import physical as physical_model

PATHS = ("scipy", "ours")
MODULES = (shock, physical, physical_model)


def _scipy_brentq(f, a, b, **kw):
    return float(optimize.brentq(f, a, b, **kw))


def _scipy_root(c, v3, v4, lifts, dt, q, xtol, rtol, maxiter, two):
    """The shock's flow-balance root by scipy.optimize.brentq on the Python balance."""
    if q == 0.0:
        return 0.0, shock._BALANCE_OK
    lo, hi = shock._bracket_at(c, q, two)
    f = lambda x: shock._balance(x, c, v3, v4, lifts, dt, q)  # noqa: E731
    return optimize.brentq(f, lo, hi, xtol=xtol, rtol=rtol, maxiter=maxiter), shock._BALANCE_OK


#: The Python loop of shock.simulate() (the baseline of ``simulate``): the module's functions
#: as Python, the root by scipy.optimize.brentq.
_PYTHON_LOOP = {
    "_simulate_kernel": lambda: shock._simulate_loop,
    "_flows_jit": shock._flows_at,
    "_total_jit": shock._total,
    "_valve_step_jit": shock._valve_step,
    "_bracket_jit": shock._bracket_at,
    "_root_jit": _scipy_root,
}


@contextmanager
def root_finder(name: str):
    saved = [m.brentq for m in MODULES]
    loop = {k: getattr(shock, k) for k in _PYTHON_LOOP}
    if name == "scipy":
        for m in MODULES:
            m.brentq = _scipy_brentq
        for k, v in _PYTHON_LOOP.items():
            setattr(shock, k, v)
    try:
        yield
    finally:
        for m, f in zip(MODULES, saved, strict=True):
            m.brentq = f
        for k, v in loop.items():
            setattr(shock, k, v)


def workloads() -> dict:
    sp = shock.ShockParams.load()
    fp = physical.PhysicalForkParams.load()
    optf = params.load("optf").system
    designs = [
        dataclasses.replace(optf, mass_kg=optf.mass_kg * s) for s in np.linspace(0.6, 1.6, 200)
    ]

    velocities = np.linspace(-2.0, 2.0, 401)

    def strokes():
        return np.array(
            [shock.quasi_static_force(sp, sp.rig_mean_position_m, v) for v in velocities]
        )

    zz, vv = np.meshgrid(
        fp.rig_mean_position_m + np.linspace(-0.05, 0.05, 7), np.linspace(-3, 3, 301)
    )

    def fork():
        return physical.fork_damping_force(fp, zz, vv).ravel()

    def sag():
        physical_model._SAGS.clear()  # every design solved, not read from the cache
        return np.array([physical_model.static_sag_m(s) for s in designs])

    def simulate():
        runs = [rig.stroke_shock(sp, 0.0127, f, max_step_s=2e-4) for f in (0.5, 2.0, 5.0)]
        return np.concatenate([r.force for r in runs])

    return {"simulate": simulate, "shock": strokes, "fork": fork, "sag": sag}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--json", type=Path, default=None)
    args = parser.parse_args(argv)
    loads = workloads()
    results, medians = round_robin(loads, PATHS, root_finder, args.repeats)
    report = {"repeats": args.repeats, "workloads": {}}
    for w in loads:
        med = medians[w]
        same = bool(np.array_equal(results[(w, "scipy")], results[(w, "ours")], equal_nan=True))
        report["workloads"][w] = {
            "median_s": med,
            "ratio": med["scipy"] / med["ours"],
            "bit_identical": same,
        }
        print(
            f"{w:<8} scipy.optimize.brentq (baseline) {med['scipy']:.3f} s, ours "
            f"{med['ours']:.3f} s: {med['scipy'] / med['ours']:.2f}x; results bit-identical: {same}"
        )
    if args.json is not None:
        args.json.write_text(json.dumps(report, indent=2) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
