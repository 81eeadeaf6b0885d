"""Benchmark of the command's start-up: what a user waits for one steady-state point.

Measures the process time (user + system CPU of the child, from ``os.wait4``) and the wall
time of, in the same run and alternating:

* ``python -c pass`` (the interpreter alone: the floor),
* ``python -c "import suspension_lib.cli.main"`` (the parser and what it imports),
* ``suspension params list`` (a command without physics),
* ``suspension simulate steady-state optf --amplitude-mm 12.7 --frequency-hz 1.5 --json``
  (one point, with the compiled engine loaded from a warm numba cache),
* the same point as the command ran before issue #15's start-up work (the baseline),
* the same point with numba's lowering registries loaded before its cached code is (what the
  command did before it loaded cached code without them),
* one point of the physical model, and the same with ``scipy.optimize`` imported first (what
  its sag solver did before it had a root finder of its own).

Medians of ``--repeats`` runs; the steady-state point is run once before timing so the cache
is warm. The issue's goal is a steady-state point in ≤ 0.6 s of process time.

Usage::

    python benchmarks/bench_startup.py [--repeats 7] [--json PATH]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

CASES: dict[str, list[str]] = {
    "python -c pass": ["-c", "pass"],
    "import suspension_lib.cli.main": ["-c", "import suspension_lib.cli.main"],
    "suspension params list": ["-m", "suspension_lib.cli.main", "params", "list"],
    "suspension simulate steady-state": [
        "-m",
        "suspension_lib.cli.main",
        "simulate",
        "steady-state",
        "optf",
        "--amplitude-mm",
        "12.7",
        "--frequency-hz",
        "1.5",
        "--json",
    ],
}
# The same point as the command ran before issue #15's start-up work: NumPy (with OpenBLAS's
# threads) and numba imported the usual way first, so the command's lean import is skipped,
# and main() returned without freezing the garbage collector before exit.
CASES["steady-state, numba imported as usual"] = [
    "-c",
    "import numba, sys; from suspension_lib.cli.main import main; "
    "sys.exit(main(" + repr(CASES["suspension simulate steady-state"][2:]) + "))",
]
# The same point with numba's lowering registries loaded before the cached code, as the
# command did until numba's cache loading skipped them (cli.main's
# _load_cached_code_without_registries): what that change saves, in the same run.
CASES["steady-state, registries loaded first"] = [
    "-c",
    "import sys; import suspension_lib.cli.main as m\n"
    "def refresh():\n"
    "    from numba.core.registry import cpu_target\n"
    "    cpu_target.target_context.refresh()\n"
    "m._load_cached_code_without_registries = refresh\n"
    "sys.exit(m.main(" + repr(CASES["suspension simulate steady-state"][2:]) + "))",
]
# One point of the physical model: its static sag is a root, solved without importing
# scipy.optimize (_roots.brentq_python); the second case imports it first, as the sag solver
# did before.
PHYSICAL = [*CASES["suspension simulate steady-state"][2:], "--model", "physical"]
CASES["simulate steady-state --model physical"] = ["-m", "suspension_lib.cli.main", *PHYSICAL]
CASES["physical, scipy.optimize imported first"] = [
    "-c",
    "import sys, scipy.optimize; from suspension_lib.cli.main import main; "
    "sys.exit(main(" + repr(PHYSICAL) + "))",
]
GOAL_S = 0.6


# An installed package has its bytecode cached (pip compiles it; an editable checkout writes it
# on first import). Some sandboxes set PYTHONDONTWRITEBYTECODE, which would make every child
# recompile the package's sources (about 0.15 s); the children run without it.
ENV = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}


def _time(args: list[str]) -> tuple[float, float]:
    """(process CPU seconds, wall seconds) of one child run."""
    start = time.perf_counter()
    proc = subprocess.Popen(
        [sys.executable, *args], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=ENV
    )
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    if os.waitstatus_to_exitcode(status) != 0:
        raise RuntimeError(f"{args}: exit status {status}")
    return usage.ru_utime + usage.ru_stime, wall


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args()
    _time(CASES["suspension simulate steady-state"])  # warm the numba and bytecode caches
    samples: dict[str, list[tuple[float, float]]] = {name: [] for name in CASES}
    for _ in range(args.repeats):
        for name, argv in CASES.items():
            samples[name].append(_time(argv))
    rows = []
    floor = statistics.median(c for c, _ in samples["python -c pass"])
    for name, runs in samples.items():
        cpu = statistics.median(c for c, _ in runs)
        wall = statistics.median(w for _, w in runs)
        rows.append({"case": name, "cpu_s": cpu, "wall_s": wall, "cpu_over_python": cpu / floor})
        print(f"{name:<38} cpu {cpu:6.3f} s  wall {wall:6.3f} s  ({cpu / floor:5.1f}× python)")
    point = next(r for r in rows if r["case"] == "suspension simulate steady-state")
    verdict = "met" if point["cpu_s"] <= GOAL_S else "missed"
    print(f"goal: steady-state point ≤ {GOAL_S} s of process time: {verdict}")
    if args.json:
        doc = {"repeats": args.repeats, "goal_cpu_s": GOAL_S, "goal": verdict, "rows": rows}
        args.json.write_text(json.dumps(doc, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
