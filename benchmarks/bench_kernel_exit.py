"""Benchmark of a chapter kernel's end: killed (the pipeline's way) against a graceful shutdown.

A Jupyter kernel that has run a chapter holds numba's, pandas' and matplotlib's objects;
when it shuts down gracefully (nbclient's default), Python's collections during interpreter
shutdown traverse all of them, and ipykernel 7.4's shutdown can hang until jupyter_client
sends SIGTERM. The pipeline kills its kernels once the notebook has run
(:data:`suspension_lib.reproduction.kernels.SHUTDOWN`). Both paths run the chapter 2
notebook (the book's parameters) in a fresh kernel started as the pipeline starts its
kernels (:func:`~suspension_lib.reproduction.kernels.kernel_config`, its ``shutdown_kernel``
set to ``"graceful"`` for the baseline), alternating (a warm-up run of each first), and
measure, from the moment the last cell has run: the wall time until nbclient has stopped the
kernel, and the kernel's CPU time spent in it (its CPU at the end, from the parent's
``RUSAGE_CHILDREN``, minus its CPU before the shutdown, from ``psutil``). Prints the medians,
their ratio, and how many shutdowns took over 2 s (a hang).

Usage::

    python benchmarks/bench_kernel_exit.py [--repeats 9] [--json PATH]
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
from suspension_lib.reproduction.kernels import kernel_config, kernel_sockets

PATHS = ("graceful (before)", "killed (ours)")

#: A shutdown longer than this, seconds, is counted as a hang (a normal one takes < 0.5 s).
HANG_S = 2.0


def _children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run_once(killed: bool) -> dict[str, float]:
    """Run chapter 2 in a fresh kernel; the shutdown's wall time and the kernel's CPU in it."""
    chapter = chapters.get("ch2")
    nb = nbformat.read(chapter.source, as_version=4)
    with kernel_sockets() as next_kernel:
        config = kernel_config(next_kernel())
        if not killed:
            config.NotebookClient.shutdown_kernel = "graceful"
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
    ap.add_argument("--repeats", type=int, default=9)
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
                              "wall_median_s": statistics.median(wall),
                              "hangs": sum(w > HANG_S for w in wall)}  # fmt: skip
    base, ours = (out["paths"][p] for p in PATHS)
    for path in PATHS:
        r = out["paths"][path]
        print(f"{path:>20}: kernel CPU in the shutdown {r['cpu_median_s']:.3f} s, "
              f"shutdown wall {r['wall_median_s']:.3f} s, {r['hangs']} over {HANG_S:g} s "
              f"(wall runs {', '.join(f'{w:.2f}' for w in r['wall_s'])})")  # fmt: skip
    out["wall_ratio"] = ours["wall_median_s"] / base["wall_median_s"]
    print(f"chapter 2, medians of {args.repeats}, alternated: shutdown wall "
          f"{base['wall_median_s']:.3f} s -> {ours['wall_median_s']:.3f} s "
          f"(ratio {out['wall_ratio']:.3f}); kernel CPU in it "
          f"{base['cpu_median_s']:.3f} s -> {ours['cpu_median_s']:.3f} s")  # fmt: skip
    if args.json:
        args.json.write_text(json.dumps(out, indent=1) + "\n", encoding="utf-8")
    return out


if __name__ == "__main__":
    main()
