"""Benchmark of the engine's lanes (two cases per thread advanced together, issue #15).

Usage::

    .venv/bin/python benchmarks/bench_lanes.py [--repeats 3] [--searches 300] [--json PATH]
        [--only WORKLOAD ...]

The baselines are the kernels the lanes replaced, defined here: a ``prange`` over the cases,
each integrated alone (one case at a time per thread) by ``harmonic_case`` (the cases dealt
round-robin to the threads as ``run_grid`` dealt them), ``step_case`` or
``physical_step_case``, or for the physical harmonic runs (which have no one-case function)
by the lanes with one case each. Both run the same cases in the same run, round-robin after
a warm-up (compilation), with 1 thread (as in ``make test``) and 2 (the book); medians of
``--repeats`` engine times and their ratio. Every case's outputs must be bit-identical on
both paths (checked; the run fails if not).

Workloads (``thesis`` stick model, default numerics):

- ``search``: the cases of the first ``--searches`` evaluations of chapter 6's frequency-
  domain search (sequential polling, the book's), 32 cases each; the search's designs reach
  the degenerate corner where many cases never settle (400 periods).
- ``surface``: the 16 × 40 TR surface of ``optf`` (the listing's amplitudes × 0.5 … 20 Hz).
- ``time search``: the velocity steps (26 cases each) of chapter 6's time-domain search of
  the listing model (``optt``, the text's mass), every evaluation.
- ``physical time search``: the same on the physical model (one mass, gravity, stops),
  the first ``--searches`` evaluations of chapter 8's bounded time-domain search.
- ``physical search``: the steady states of the first ``--searches`` evaluations of
  chapter 8's bounded frequency-domain search of the physical model (one mass, the
  engine's accelerated steady states, as the book runs it).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
from pathlib import Path

import numba
import numpy as np
from numba import njit, prange

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _round_robin import round_robin  # noqa: E402

from suspension_lib import design as objectives  # noqa: E402
from suspension_lib import params  # noqa: E402
from suspension_lib.design import chapter6_problem  # noqa: E402
from suspension_lib.model import _engine as engine  # noqa: E402
from suspension_lib.model.harmonic import DEFAULT_NUMERICS  # noqa: E402
from suspension_lib.performance import indices  # noqa: E402

NUMERICS = tuple(
    DEFAULT_NUMERICS[k]
    for k in ("steps_per_period", "tolerance", "min_periods", "max_periods", "consecutive")
)


@njit(parallel=True)
def one_case_at_a_time(table, amps, freqs, mode, steps, tol, lo, hi, consecutive, accelerate):
    """The grid kernel before the lanes: each case alone through ``harmonic_case`` (the
    cases in one contiguous block per thread)."""
    out = np.empty((amps.shape[0], engine.N_OUT))
    dummy = np.empty((5, 1))
    record = amps.shape[0] < 0  # False, as a run-time value (the library's specialization)
    for c in prange(amps.shape[0]):
        r = engine.harmonic_case(
            table[c], amps[c], freqs[c], mode, steps, tol, lo, hi, consecutive, record, dummy,
            accelerate,
        )  # fmt: skip
        engine._write_harmonic(out, c, r)
    return out


@njit(parallel=True)
def one_step_at_a_time(table, z0s, zd0s, vb, h, t_max, mode, stop_at_stroke_end):
    """The step kernel before the lanes: each case alone through ``step_case``."""
    out = np.empty((z0s.shape[0], engine.N_STEP_OUT))
    dummy = np.empty((4, 1))
    record = z0s.shape[0] < 0  # False, as a run-time value
    for c in prange(z0s.shape[0]):
        r = engine.step_case(
            table[c], mode, z0s[c], zd0s[c], vb, h, t_max, stop_at_stroke_end, record, dummy
        )
        engine._write_step(out, c, r)
    return out


@njit(parallel=True)
def one_physical_step_at_a_time(table, q, z0s, zd0s, u0s, ud0s, h, t_max, stop_at_stroke_end):
    """The physical step kernel before the lanes: each case alone (``physical_step_case``)."""
    out = np.empty((z0s.shape[0], engine.N_PSTEP_OUT))
    dummy = np.empty((6, 1))
    record = z0s.shape[0] < 0  # False, as a run-time value
    for c in prange(z0s.shape[0]):
        r = engine.physical_step_case(
            table[c], q, z0s[c], zd0s[c], u0s[c], ud0s[c], h, t_max, stop_at_stroke_end, record,
            dummy,
        )  # fmt: skip
        engine._write_physical_step(out, c, r)
    return out


@njit(parallel=True)
def one_physical_case_at_a_time(
    table, q, z_s, u_s, amps, freqs, steps, tol, lo, hi, consecutive, accelerate
):
    """Each case alone (the cases in one contiguous block per thread): the engine's lanes
    given one case each (``first = c``, ``stride = n``), so that one lane is busy. The
    one-case function the lanes replaced (``physical_harmonic_case``, measured against in
    ``results/lanes.txt`` up to 3c2f72e) is gone from the engine: the library never ran a
    physical harmonic case alone."""
    n = amps.shape[0]
    out = np.empty((n, engine.N_POUT))
    for c in prange(n):
        engine._phys_harmonic_lanes(
            table, q, z_s, u_s, amps, freqs, steps, tol, lo, hi, consecutive, accelerate,
            np.int64(c), np.int64(n), out,
        )  # fmt: skip
    return out


def spied_calls(kernel: str, problem, n: int, **options) -> list[tuple]:
    """The arguments of the engine's ``kernel`` in the first n evaluations of ``problem``'s
    search (``design.optimize_design``), without the thread count."""
    calls = []
    grid = getattr(engine, kernel)

    def spy(*args):
        if args[0].shape[0]:
            calls.append(args[:-1])
        return grid(*args)

    setattr(engine, kernel, spy)
    try:
        objectives.optimize_design(problem, seed=0, max_nfev=n, **options)
    finally:
        setattr(engine, kernel, grid)
    return calls[:n]


def search_calls(n: int) -> list[tuple]:
    """The (table, amplitudes, frequencies) of the first n evaluations of chapter 6's search."""
    problem = chapter6_problem(params.load("optf").system, "frequency")
    return [call[:3] for call in spied_calls("harmonic_grid", problem, n)]


def time_search_calls(n: int) -> list[tuple]:
    """The step_grid calls of chapter 6's time-domain search (optt, the text's mass)."""
    system = params.load("optt").with_alternative("mass_kg", "text").system
    return spied_calls("step_grid", chapter6_problem(system, "time"), n)


def physical_time_search_calls(n: int) -> list[tuple]:
    """The physical_step_grid calls of chapter 8's bounded time-domain search."""
    system = params.load("optt").with_alternative("mass_kg", "text").system
    problem = chapter6_problem(system, "time", model="physical")
    return spied_calls("physical_step_grid", problem, n, bounds=(0.2, 5.0))


def physical_search_calls(n: int) -> list[tuple]:
    """The physical_harmonic_grid calls of chapter 8's bounded frequency-domain search."""
    problem = chapter6_problem(
        params.load("optf").system, "frequency", model="physical", accelerate=True
    )
    return spied_calls("physical_harmonic_grid", problem, n, bounds=(0.2, 5.0))


def surface_call() -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    amps, freqs = np.meshgrid(indices.listing_amplitudes()[1], np.linspace(0.5, 20.0, 40))
    table = params.load("optf").system.as_table(amps.size)
    return [(table, amps.ravel().copy(), freqs.ravel().copy())]


PATHS = ("one case at a time", "lanes")
WORKLOADS = ("search", "surface", "time search", "physical time search", "physical search")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--searches", type=int, default=300)
    ap.add_argument("--json", type=Path)
    ap.add_argument("--only", nargs="+", choices=WORKLOADS, help="these workloads only")
    args = ap.parse_args()
    calls = {
        "search": lambda: ("harmonic", search_calls(args.searches)),
        "surface": lambda: ("harmonic", surface_call()),
        "time search": lambda: ("step", time_search_calls(2000)),
        "physical time search": lambda: (
            "physical step",
            physical_time_search_calls(args.searches),
        ),
        "physical search": lambda: ("physical harmonic", physical_search_calls(args.searches)),
    }
    workloads = {name: calls[name]() for name in args.only or WORKLOADS}
    current = {"path": PATHS[0]}

    @contextlib.contextmanager
    def on_path(path):
        current["path"] = path
        yield

    def harmonic(call, threads):
        table, amps, freqs = call
        common = (table, amps, freqs, engine.MODE_THESIS, *NUMERICS, False)
        if current["path"] == "lanes":
            return engine.harmonic_grid(*common, threads)
        # Dealt round-robin to the threads' blocks, as run_grid did for it.
        order = np.argsort(np.arange(amps.size) % threads, kind="stable")
        dealt = one_case_at_a_time(table[order], amps[order], freqs[order], *common[3:])
        out = np.empty_like(dealt)
        out[order] = dealt
        return out

    def step(call, threads):
        if current["path"] == "lanes":
            return engine.step_grid(*call, threads)
        return one_step_at_a_time(*call[:8])

    def physical_step(call, threads):
        if current["path"] == "lanes":
            return engine.physical_step_grid(*call, threads)
        return one_physical_step_at_a_time(*call[:9])

    def physical_harmonic(call, threads):
        if current["path"] == "lanes":
            return engine.physical_harmonic_grid(*call, threads)
        # Dealt round-robin to the threads' blocks, as physical_run_grid dealt them.
        table, q, z_s, u_s, amps, freqs, *numerics = call
        order = np.argsort(np.arange(amps.size) % threads, kind="stable")
        dealt = one_physical_case_at_a_time(
            table[order], q, z_s[order], u_s[order], amps[order], freqs[order], *numerics
        )
        out = np.empty_like(dealt)
        out[order] = dealt
        return out

    kernels = {
        "harmonic": harmonic,
        "step": step,
        "physical step": physical_step,
        "physical harmonic": physical_harmonic,
    }

    def load(kind, calls, threads):
        def run():
            numba.set_num_threads(threads)
            return np.vstack([kernels[kind](call, threads) for call in calls])

        return run

    threads = [t for t in (1, 2) if t <= numba.config.NUMBA_NUM_THREADS]
    loads = {
        f"{name}, {t} thread{'s' if t > 1 else ''}": load(kind, calls, t)
        for name, (kind, calls) in workloads.items()
        for t in threads
    }
    kinds = {
        f"{name}, {t} thread{'s' if t > 1 else ''}": kind
        for name, (kind, _calls) in workloads.items()
        for t in threads
    }
    results, medians = round_robin(loads, PATHS, on_path, args.repeats)
    rows = {}
    print(f"medians of {args.repeats} (engine seconds), round-robin after a warm-up:")
    for key in loads:
        base, ours = (results[(key, p)] for p in PATHS)
        same = bool(np.array_equal(base, ours, equal_nan=True))
        if kinds[key] == "harmonic":
            steps = float(ours[:, engine.OUT_PERIODS].sum()) * NUMERICS[0]
        else:  # four force evaluations a step (sub-steps and event location included)
            evals = {"step": engine.STEP_EVALS, "physical step": engine.STEP_EVALS}
            steps = float(ours[:, evals.get(kinds[key], engine.POUT_EVALS)].sum()) / 4.0
        med = medians[key]
        ratio = med["lanes"] / med[PATHS[0]]
        rows[key] = {
            "seconds_median": med,
            "ratio_lanes_over_one_case": ratio,
            "cases": int(ours.shape[0]),
            "steps": steps,
            "ns_per_step": {p: 1e9 * med[p] / steps for p in PATHS},
            "bit_identical": same,
        }
        print(
            f"  {key}: one case at a time {med[PATHS[0]]:.2f} s, lanes {med['lanes']:.2f} s, "
            f"ratio {ratio:.3f}; {ours.shape[0]} cases, "
            f"{rows[key]['ns_per_step'][PATHS[0]]:.0f} -> {rows[key]['ns_per_step']['lanes']:.0f}"
            f" ns a step; bit-identical: {same}"
        )
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1, allow_nan=False) + "\n")
    if not all(r["bit_identical"] for r in rows.values()):
        sys.exit("the lanes changed a result")


if __name__ == "__main__":
    main()
