"""Benchmark of the engine's inlining: compile time and run time of the two inline options.

Numba inlines at its IR level the functions marked ``inline=INLINE``
(:data:`suspension_lib.model._cache.INLINE`, environment variable
``SUSPENSION_LIB_NUMBA_INLINE``): with ``always`` (the default) the force kernels
(:mod:`suspension_lib.model.forces`) and the engine's step bodies are inlined into the hot
loops of the entry points (the rare event branches call one compiled copy); with ``never``
nothing is inlined at the IR level (LLVM may still inline).

Workloads (engine time of one call each, ``thesis`` stick model where it applies):

* the 16 × 40 TR surface of ``optf`` (the listing's 16 amplitudes × 40 frequencies
  0.5 … 20 Hz), listing and physical model;
* the 26 velocity steps of ``optt`` (OPTT's velocity grid), listing and physical model.

Each variant runs in its own child process with its own, initially empty, numba cache folder:
the first child of a variant compiles (its warm-up is the **compile time** of the four
workloads' entry points), the later ones load the cache. The children alternate, ``--rounds``
times each; every child times each workload ``--repeats`` times after the warm-up; the
medians pool all repeats of a variant. The results must be identical between the variants
(inlining does not change the arithmetic).

Usage::

    python benchmarks/bench_inline.py [--repeats 7] [--rounds 2] [--json PATH]

``BENCH_INLINE_VARIANTS=always`` (comma-separated) runs only the named variants.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

VARIANTS = tuple(os.environ.get("BENCH_INLINE_VARIANTS", "always,never").split(","))
WORKLOADS = ("surface", "steps", "physical_surface", "physical_steps")


def child(repeats: int) -> dict:
    """Time the workloads in this process (its inline option is already fixed)."""
    from suspension_lib.model import _cache, transient
    from suspension_lib.model import harmonic as frequency
    from suspension_lib.params import ParameterSet
    from suspension_lib.performance import indices, listing

    optf = ParameterSet.load("optf").system
    optt = ParameterSet.load("optt").system
    _, y_grid = indices.listing_amplitudes()
    freqs = np.linspace(0.5, 20.0, 40)
    aa, ff = np.meshgrid(y_grid, freqs, indexing="ij")
    amps = aa.ravel()
    velocities = listing.listing_velocities()

    def surface():
        out, seconds = frequency.run_grid(optf, amps, ff.ravel())
        return seconds, out[:, 0].tolist()

    def steps():
        res = transient.velocity_steps(optt, velocities)
        return res.seconds, res.peak_force_N.tolist()

    def physical_surface():
        surf = frequency.surface(optf, y_grid, freqs, model="physical")
        return surf.seconds, surf.transmissibility.ravel().tolist()

    def physical_steps():
        res = transient.velocity_steps(optt, velocities, model="physical")
        return res.seconds, res.peak_force_N.tolist()

    work = {
        "surface": surface,
        "steps": steps,
        "physical_surface": physical_surface,
        "physical_steps": physical_steps,
    }
    values, warm = {}, {}
    for key, fn in work.items():  # warm-up: compile or load the cache
        start = time.perf_counter()
        values[key] = fn()[1]
        warm[key] = time.perf_counter() - start
    times: dict[str, list[float]] = {key: [] for key in work}
    for _ in range(repeats):
        for key, fn in work.items():
            times[key].append(fn()[0])
    return {
        "inline": _cache.INLINE,
        "warm_up_s": warm,
        "times": times,
        "values": values,
        "n_surface_cases": int(amps.size),
        "n_steps": int(velocities.size),
    }


def run_child(variant: str, repeats: int, cache_dir: str) -> dict:
    env = {**os.environ, "SUSPENSION_LIB_NUMBA_INLINE": variant, "NUMBA_CACHE_DIR": cache_dir}
    proc = subprocess.run(
        [sys.executable, __file__, "--child", "--repeats", str(repeats)],
        env=env,
        check=True,
        capture_output=True,
        text=True,
    )
    return json.loads(proc.stdout.strip().splitlines()[-1])


def main(argv: list[str] | None = None) -> dict | None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--json", type=Path, default=None)
    parser.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.child:
        print(json.dumps(child(args.repeats)))
        return None
    runs: dict[str, list[dict]] = {v: [] for v in VARIANTS}
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(args.rounds):
            for variant in VARIANTS:
                runs[variant].append(run_child(variant, args.repeats, f"{tmp}/{variant}"))
    ref = runs[VARIANTS[0]][0]
    identical = all(
        np.array_equal(r["values"][key], ref["values"][key], equal_nan=True)
        for rs in runs.values()
        for r in rs
        for key in WORKLOADS
    )
    rows = {}
    for variant, rs in runs.items():
        rows[variant] = {
            **{
                f"{key}_median_s": statistics.median(t for r in rs for t in r["times"][key])
                for key in WORKLOADS
            },
            "compile_s": sum(rs[0]["warm_up_s"].values()),
            "compile_by_workload_s": rs[0]["warm_up_s"],
            "cache_load_s": [sum(r["warm_up_s"].values()) for r in rs[1:]],
            "samples": sum(len(r["times"]["surface"]) for r in rs),
        }
    result = {
        "workloads": {
            "surface": f"optf TR surface {ref['n_surface_cases']} cases (16 x 40), listing",
            "steps": f"optt velocity steps, {ref['n_steps']} velocities, listing",
            "physical_surface": "the same surface, physical model",
            "physical_steps": "the same velocity steps, physical model",
        },
        "repeats": args.repeats,
        "rounds": args.rounds,
        "cpu_count": os.cpu_count(),
        "variants": rows,
        "ratio_over_always": {
            variant: {
                key: rows[variant][key] / rows["always"][key]
                for key in [f"{w}_median_s" for w in WORKLOADS] + ["compile_s"]
            }
            for variant in VARIANTS[1:]
        },
        "results_identical": identical,
    }
    for variant, row in rows.items():
        times = ", ".join(f"{key} {1e3 * row[f'{key}_median_s']:.2f} ms" for key in WORKLOADS)
        parts = ", ".join(f"{k} {v:.1f}" for k, v in row["compile_by_workload_s"].items())
        print(
            f"inline={variant:7s}: compile {row['compile_s']:.1f} s ({parts}); {times} "
            f"(medians of {row['samples']})"
        )
    for variant, ratio in result["ratio_over_always"].items():
        text = ", ".join(f"{key.removesuffix('_median_s')} {r:.3f}" for key, r in ratio.items())
        print(f"ratio {variant}/always: {text}")
    print(f"results identical: {identical}")
    if args.json is not None:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(result, indent=2) + "\n")
    return result


if __name__ == "__main__":
    main()
