"""Benchmark of the test session's forked chapter kernels (``tests/support/kernel_fork.py``).

Usage::

    .venv/bin/python benchmarks/bench_kernel_fork.py [--repeats 5] [--json PATH]

In the same run, alternating: the committed chapters 2 and 5 (the two lightest, whose time is
mostly the kernel's start and the chapter's imports) executed as nbval executes them (one
kernel each, killed once the last cell has run, ``NUMBA_NUM_THREADS=1``), by an ordinary
kernel, by a kernel forked from a zygote that has imported the chapters' modules (numba's
default threading layer, GNU OpenMP here: the zygote loads no compiled code), and by one
forked from a zygote that has also loaded the engine's compiled code (the ``workqueue``
layer, as ``make test`` runs). Printed: the median wall time of each chapter on each path
(from the kernel's start to its kill), and the ratios to the ordinary kernel.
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

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests" / "support"))

import kernel_fork  # noqa: E402

CHAPTERS = ("ch2_models", "ch5_indices")
PATHS = ("ordinary", "forked", "forked+compiled")
#: The threading layer of each path's kernels (and zygote): the kernels' environment must be
#: their zygote's.
LAYER = {"ordinary": "default", "forked": "default", "forked+compiled": "workqueue"}


def run_chapter(name: str) -> float:
    import nbclient
    import nbformat

    from suspension_lib.reproduction.kernels import kernel_config

    folder = ROOT / "book" / "chapters"
    nb = nbformat.read(folder / f"{name}.ipynb", as_version=4)
    client = nbclient.NotebookClient(
        nb, kernel_name="python3", timeout=600, config=kernel_config(),
        resources={"metadata": {"path": str(folder)}},
    )  # fmt: skip
    start = time.perf_counter()
    client.execute()
    return time.perf_counter() - start


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args()
    os.environ["NUMBA_NUM_THREADS"] = "1"
    with tempfile.TemporaryDirectory() as tmp:
        os.environ["SUSPENSION_RESULTS_DIR"] = str(Path(tmp) / "results")
        os.environ["JUPYTER_PATH"] = kernel_fork.install_kernelspec(str(Path(tmp) / "jupyter"))
        os.environ["SUSPENSION_TEST_KERNEL_FORK"] = "1"  # the zygotes' environment
        log = Path(tmp) / "forks.log"
        os.environ["SUSPENSION_TEST_KERNEL_FORK_LOG"] = str(log)
        sockets, zygotes = {}, []
        for p in PATHS[1:]:
            sockets[p] = str(Path(tmp) / f"zygote-{LAYER[p]}.sock")
            env = {**os.environ, kernel_fork.SOCKET_ENV: sockets[p],
                   "NUMBA_THREADING_LAYER": LAYER[p]}  # fmt: skip
            zygotes.append(subprocess.Popen(
                [sys.executable, "-Xfrozen_modules=off", kernel_fork.__file__, "serve",
                 sockets[p]], stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, env=env,
            ))  # fmt: skip

        def use(p: str) -> None:
            os.environ["SUSPENSION_TEST_KERNEL_FORK"] = "0" if p == "ordinary" else "1"
            os.environ[kernel_fork.SOCKET_ENV] = sockets.get(p, sockets["forked"])
            os.environ["NUMBA_THREADING_LAYER"] = LAYER[p]

        try:
            times = {(c, p): [] for c in CHAPTERS for p in PATHS}
            for c in CHAPTERS:  # warm-up: the numba cache, the zygotes' imports
                for p in PATHS:
                    use(p)
                    run_chapter(c)
            for _ in range(args.repeats):
                for c in CHAPTERS:
                    for p in PATHS:
                        use(p)
                        times[(c, p)].append(run_chapter(c))
            forks = log.read_text().count(" forked ") if log.exists() else 0
        finally:
            for zygote in zygotes:
                zygote.kill()
                zygote.wait()
    expected = len(CHAPTERS) * (args.repeats + 1) * (len(PATHS) - 1)
    if forks != expected:
        sys.exit(f"{forks} kernels forked, {expected} expected")
    rows = {}
    print(f"medians of {args.repeats}, alternated (s, a chapter from its kernel's start):")
    for c in CHAPTERS:
        med = {p: statistics.median(times[(c, p)]) for p in PATHS}
        ratios = {p: med[p] / med["ordinary"] for p in PATHS[1:]}
        rows[c] = {"seconds_median": med, "runs_s": {p: times[(c, p)] for p in PATHS},
                   "ratio_over_ordinary": ratios}  # fmt: skip
        print(f"  {c}: " + ", ".join(f"{p} {med[p]:.2f} s" for p in PATHS) + "; ratio "
              + ", ".join(f"{p} {r:.3f}" for p, r in ratios.items()))  # fmt: skip
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1, allow_nan=False) + "\n")


if __name__ == "__main__":
    main()
