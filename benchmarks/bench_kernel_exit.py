"""Benchmark of a chapter kernel's exit: with and without the library's fast-exit argument.

A Jupyter kernel that has run a chapter holds numba's, pandas' and matplotlib's objects;
when it shuts down, Python's collections during interpreter shutdown traverse all of them.
:data:`suspension_lib.reproduction.kernels.FAST_EXIT_ARGUMENT` has the kernel freeze them out
of the collector (:func:`gc.freeze`, registered with :mod:`atexit`) instead. Both paths run
the chapter 2 notebook (the book's parameters) in a fresh kernel started as the pipeline
starts its kernels (:func:`~suspension_lib.reproduction.kernels.kernel_config`, the argument
removed for the baseline), alternating (a warm-up run of each first), and measure, from
the moment the last cell has run: the wall time of the graceful shutdown nbclient makes, and
the kernel's CPU time spent in it (its CPU at the end, from the parent's ``RUSAGE_CHILDREN``,
minus its CPU before the shutdown, from ``psutil``). Prints the medians and their ratio.

Usage::

    python benchmarks/bench_kernel_exit.py [--repeats 5] [--json PATH]
"""

from __future__ import annotations

import argparse
import json
import resource
import statistics
import time
from pathlib import Path

import nbformat
import psutil
from nbclient import NotebookClient

from suspension_lib.reproduction import chapters
from suspension_lib.reproduction.kernels import FAST_EXIT_ARGUMENT, kernel_config, kernel_sockets

PATHS = ("plain exit (before)", "fast exit (ours)")


def _children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run_once(fast: bool) -> dict[str, float]:
    """Run chapter 2 in a fresh kernel; the shutdown's wall time and the kernel's CPU in it."""
    chapter = chapters.get("ch2")
    nb = nbformat.read(chapter.source, as_version=4)
    with kernel_sockets() as next_kernel:
        config = kernel_config(next_kernel())
        args = list(config.NotebookClient.extra_arguments)
        config.NotebookClient.extra_arguments = (
            args if fast else [a for a in args if a != FAST_EXIT_ARGUMENT]
        )
        client = NotebookClient(
            nb,
            kernel_name="python3",
            timeout=600,
            config=config,
            resources={"metadata": {"path": str(chapter.source.parent)}},
        )
        with client.setup_kernel():
            for index, cell in enumerate(nb.cells):
                client.execute_cell(cell, index)
            times = psutil.Process(client.km.provisioner.process.pid).cpu_times()
            before = times.user + times.system
            children = _children_cpu()
            t0 = time.perf_counter()
        wall = time.perf_counter() - t0
    return {"shutdown_wall_s": wall, "shutdown_cpu_s": _children_cpu() - children - before}


def main(argv: list[str] | None = None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args(argv)
    for path in PATHS:  # warm-up: the numba cache and the files read, for both
        run_once(path == PATHS[1])
    runs: dict[str, list[dict[str, float]]] = {p: [] for p in PATHS}
    for k in range(args.repeats):
        for path in PATHS if k % 2 == 0 else PATHS[::-1]:
            runs[path].append(run_once(path == PATHS[1]))
    out: dict = {"repeats": args.repeats, "paths": {}}
    for path in PATHS:
        cpu = [r["shutdown_cpu_s"] for r in runs[path]]
        wall = [r["shutdown_wall_s"] for r in runs[path]]
        out["paths"][path] = {"cpu_s": cpu, "wall_s": wall,
                              "cpu_median_s": statistics.median(cpu),
                              "wall_median_s": statistics.median(wall)}  # fmt: skip
    base, ours = (out["paths"][p] for p in PATHS)
    for path in PATHS:
        r = out["paths"][path]
        print(f"{path:>20}: kernel CPU in the shutdown {r['cpu_median_s']:.3f} s, "
              f"shutdown wall {r['wall_median_s']:.3f} s "
              f"(CPU runs {', '.join(f'{c:.2f}' for c in r['cpu_s'])})")  # fmt: skip
    out["cpu_ratio"] = ours["cpu_median_s"] / base["cpu_median_s"]
    print(f"chapter 2, medians of {args.repeats}, alternated: kernel CPU in the shutdown "
          f"{base['cpu_median_s']:.3f} s -> {ours['cpu_median_s']:.3f} s "
          f"(ratio {out['cpu_ratio']:.3f})")  # fmt: skip
    if args.json:
        args.json.write_text(json.dumps(out, indent=1) + "\n", encoding="utf-8")
    return out


if __name__ == "__main__":
    main()
