"""Benchmark of the engine's lanes (two cases per thread advanced together, issue #15).

Usage::

    .venv/bin/python benchmarks/bench_lanes.py [--repeats 3] [--searches 300] [--json PATH]

The baseline is the kernel the lanes replaced, defined here: a ``prange`` over the cases,
each integrated alone by ``harmonic_case`` (one case at a time per thread), the cases dealt
round-robin to the threads as ``run_grid`` dealt them. Both run the
same cases in the same run, round-robin after a warm-up (compilation), with 1 thread (as in
``make test``) and 2 (the book); medians of ``--repeats`` engine times and their ratio.
Every case's outputs must be bit-identical on both paths (checked; the run fails if not).

Workloads (the listing model, ``thesis`` stick model, default numerics):

- ``search``: the cases of the first ``--searches`` evaluations of chapter 6's frequency-
  domain search (sequential polling, the book's), 32 cases each; the search's designs reach
  the degenerate corner where many cases never settle (400 periods).
- ``surface``: the 16 × 40 TR surface of ``optf`` (the listing's amplitudes × 0.5 … 20 Hz).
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


def search_calls(n: int) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """The (table, amplitudes, frequencies) of the first n evaluations of chapter 6's search."""
    calls = []
    grid = engine.harmonic_grid

    def spy(*args):
        calls.append(args[:3])
        return grid(*args)

    problem = chapter6_problem(params.load("optf").system, "frequency")
    engine.harmonic_grid = spy
    try:
        objectives.optimize_design(problem, seed=0, max_nfev=n)
    finally:
        engine.harmonic_grid = grid
    return calls[:n]


def surface_call() -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    amps, freqs = np.meshgrid(indices.listing_amplitudes()[1], np.linspace(0.5, 20.0, 40))
    table = params.load("optf").system.as_table(amps.size)
    return [(table, amps.ravel().copy(), freqs.ravel().copy())]


PATHS = ("one case at a time", "lanes")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--searches", type=int, default=300)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args()
    workloads = {"search": search_calls(args.searches), "surface": surface_call()}
    current = {"path": PATHS[0]}

    @contextlib.contextmanager
    def on_path(path):
        current["path"] = path
        yield

    def load(calls, threads):
        def run():
            numba.set_num_threads(threads)
            outs = []
            for table, amps, freqs in calls:
                common = (table, amps, freqs, engine.MODE_THESIS, *NUMERICS, False)
                if current["path"] == "lanes":
                    outs.append(engine.harmonic_grid(*common, threads))
                else:
                    # Dealt round-robin to the threads' blocks, as run_grid did for it.
                    order = np.argsort(np.arange(amps.size) % threads, kind="stable")
                    dealt = one_case_at_a_time(table[order], amps[order], freqs[order], *common[3:])
                    out = np.empty_like(dealt)
                    out[order] = dealt
                    outs.append(out)
            return np.vstack(outs)

        return run

    threads = [t for t in (1, 2) if t <= numba.config.NUMBA_NUM_THREADS]
    loads = {
        f"{name}, {t} thread{'s' if t > 1 else ''}": load(calls, t)
        for name, calls in workloads.items()
        for t in threads
    }
    results, medians = round_robin(loads, PATHS, on_path, args.repeats)
    rows = {}
    print(f"medians of {args.repeats} (engine seconds), round-robin after a warm-up:")
    for key in loads:
        base, ours = (results[(key, p)] for p in PATHS)
        same = bool(np.array_equal(base, ours, equal_nan=True))
        steps = float(ours[:, engine.OUT_PERIODS].sum()) * NUMERICS[0]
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
