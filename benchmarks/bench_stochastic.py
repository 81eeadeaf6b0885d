"""Benchmark of chapter 7's stochastic linearization: the harmonic iterations' paths.

Usage::

    .venv/bin/python benchmarks/bench_stochastic.py [--repeats 5] [--max-nfev 300] [--json PATH]

Times, round-robin, ``--repeats`` runs each after a warm-up, two workloads of chapter 7 on the
``stochastic`` set and the field RECONSTRUCTION spectrum:

- ``linearize``: :func:`~suspension_lib.stochastic.linearization.linearize_all` of every
  nonlinearity case (the six methods; Tables 7.1/7.2);
- ``optimize``: Table 7.4's five-factor DHLFM optimization (Hooke-Jeeves + random search,
  ``--max-nfev`` evaluations per pattern search; chapter 7 runs it with 1500).

Each on three paths of the damping laws and the iterations' damping fixed point:

- ``array`` (the first baseline: the laws as they were before issue #15, NumPy scalars under
  ``errstate`` at every call, in the Python loop);
- ``float`` (the second baseline: the laws in Python floats, in the Python loop; the library
  from the first #15 change to the compiled loop): the fixed point
  ``linearization._damping_fixed_point`` run by Python with Python's ``x ** y``;
- ``compiled`` (the library: that loop compiled by numba).

It prints the medians, the ratios against both baselines, and whether the three paths gave
bit-identical results.
"""

from __future__ import annotations

import argparse
import json
from contextlib import contextmanager
from pathlib import Path

import numpy as np
from _round_robin import round_robin  # benchmarks/ is on sys.path (run as a script)

from suspension_lib import params
from suspension_lib.stochastic import linearization, spectra
from suspension_lib.stochastic import problem as stochastic_problem

PATHS = ("array", "float", "compiled")


def _array_force_law(v, quadratic, coulomb, laminar):
    with np.errstate(divide="ignore"):
        return float(linearization._force_law(np.asarray(v, float), quadratic, coulomb, laminar))


def _array_energy_law(w, z, quadratic, coulomb, laminar):
    with np.errstate(divide="ignore"):
        law = linearization._energy_law
        return float(law(np.asarray(w, float), np.asarray(z, float), quadratic, coulomb, laminar))


@contextmanager
def damping_path(name: str):
    """The path: ``compiled`` (the library's), ``float`` or ``array`` (module docstring)."""
    names = ("_plain", "_fixed_point", "_force_law_compiled", "_energy_law_compiled")
    saved = {k: getattr(linearization, k) for k in names}
    if name != "compiled":
        linearization._fixed_point()  # compiled once, then bypassed
        linearization._fixed_point = lambda: linearization._damping_fixed_point
        linearization._force_law_compiled = linearization._force_law
        linearization._energy_law_compiled = linearization._energy_law
    if name == "array":
        linearization._plain = lambda a, b: False
        linearization._force_law_compiled = _array_force_law
        linearization._energy_law_compiled = _array_energy_law
    try:
        yield
    finally:
        for k, v in saved.items():
            setattr(linearization, k, v)


def workloads(max_nfev: int) -> dict:
    system = params.load("stochastic").system
    field = spectra.load("field")

    def linearize():
        out = [linearization.linearize_all(system, field, case) for case in linearization.CASES]
        return np.concatenate(
            [np.concatenate([r.ms_acceleration, r.equivalent_damping_N_s_per_m])
             for res in out for r in res.values()]
        )  # fmt: skip

    def optimize():
        o = stochastic_problem.optimize(
            system, stochastic_problem.TABLE_7_4_VARIABLES, field, weight_D=1.0, seed=0,
            max_nfev=max_nfev,
        )  # fmt: skip
        return np.array([*o.factors.values(), o.nfev, *o.optimal_response.ms_acceleration])

    return {"linearize": linearize, "optimize": optimize}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--max-nfev", type=int, default=300)
    parser.add_argument("--json", type=Path, default=None)
    args = parser.parse_args(argv)
    loads = workloads(args.max_nfev)
    results, medians = round_robin(loads, PATHS, damping_path, args.repeats)
    report = {"repeats": args.repeats, "max_nfev": args.max_nfev, "workloads": {}}
    for w in loads:
        med = medians[w]
        same = all(
            np.array_equal(results[(w, "compiled")], results[(w, p)], equal_nan=True) for p in PATHS
        )
        report["workloads"][w] = {
            "median_s": med,
            "ratio_vs_array": med["array"] / med["compiled"],
            "ratio_vs_float": med["float"] / med["compiled"],
            "bit_identical": bool(same),
        }
        print(
            f"{w:<10} array (baseline) {med['array']:.3f} s, float (baseline) "
            f"{med['float']:.3f} s, compiled {med['compiled']:.3f} s: "
            f"{med['array'] / med['compiled']:.1f}x and {med['float'] / med['compiled']:.1f}x; "
            f"results bit-identical: {same}"
        )
    if args.json is not None:
        args.json.write_text(json.dumps(report, indent=2) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
