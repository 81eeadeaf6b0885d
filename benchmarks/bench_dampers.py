"""Benchmark of the dampers' root finding: ``suspension_lib._roots.brentq`` against SciPy's.

Usage::

    .venv/bin/python benchmarks/bench_dampers.py [--repeats 5] [--json PATH]

Times, round-robin, ``--repeats`` runs each after a warm-up, three damper workloads of
chapter 3 and the damper tests:

- ``shock``: rig strokes of the works shock (valve dynamics, a flow balance per step) at
  12.7 mm and 0.5, 2 and 5 Hz (``max_step_s = 2e-4``, as the tests);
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


@contextmanager
def root_finder(name: str):
    saved = [m.brentq for m in MODULES]
    if name == "scipy":
        for m in MODULES:
            m.brentq = _scipy_brentq
    try:
        yield
    finally:
        for m, f in zip(MODULES, saved, strict=True):
            m.brentq = f


def workloads() -> dict:
    sp = shock.ShockParams.load()
    fp = physical.PhysicalForkParams.load()
    optf = params.load("optf").system
    designs = [
        dataclasses.replace(optf, mass_kg=optf.mass_kg * s) for s in np.linspace(0.6, 1.6, 200)
    ]

    def strokes():
        runs = [rig.stroke_shock(sp, 0.0127, f, max_step_s=2e-4) for f in (0.5, 2.0, 5.0)]
        return np.concatenate([r.force for r in runs])

    zz, vv = np.meshgrid(
        fp.rig_mean_position_m + np.linspace(-0.05, 0.05, 7), np.linspace(-3, 3, 301)
    )

    def fork():
        return physical.fork_damping_force(fp, zz, vv).ravel()

    def sag():
        physical_model._SAGS.clear()  # every design solved, not read from the cache
        return np.array([physical_model.static_sag_m(s) for s in designs])

    return {"shock": strokes, "fork": fork, "sag": sag}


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
            f"{w:<6} scipy.optimize.brentq (baseline) {med['scipy']:.3f} s, ours "
            f"{med['ours']:.3f} s: {med['scipy'] / med['ours']:.2f}x; results bit-identical: {same}"
        )
    if args.json is not None:
        args.json.write_text(json.dumps(report, indent=2) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
