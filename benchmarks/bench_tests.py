"""Benchmark of ``make test``: its wall time, and where the workers' time goes.

Usage::

    .venv/bin/python benchmarks/bench_tests.py [--top 20] [--json PATH]

Runs ``make test`` once, as CI does (from the checkout's root, with its ``.venv``), with the
pytest plugin :mod:`_unit_timer` loaded, and prints: the wall time of ``make test`` and of
pytest alone, each xdist worker's busy time, the sum (the work the two cores share), the
longest work units, and the goal of issue #15 (``make test`` in <= 3 min from a warm
``.venv``). It has no baseline in the same run: a second suite would double the 7 minutes it
takes; compare its printout with an earlier one on the same machine, or run it on two
checkouts one after the other. The machine's noise is about ±10 % between runs.
"""

from __future__ import annotations

import argparse
import collections
import json
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
GOAL_WARM_S = 180.0


def summarize(folder: Path, top: int) -> dict:
    """Per-worker busy time and per-unit time from the plugin's JSON lines."""
    workers = {}
    units: dict[str, float] = collections.defaultdict(float)
    for path in sorted(folder.glob("*.jsonl")):
        rows = [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines()]
        workers[path.stem] = sum(r["t1"] - r["t0"] for r in rows)
        for r in rows:
            units[r["unit"]] += r["t1"] - r["t0"]
    longest = sorted(units.items(), key=lambda kv: -kv[1])[:top]
    return {"workers_s": workers, "units_s": dict(longest), "sum_s": sum(workers.values())}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--top", type=int, default=20)
    parser.add_argument("--json", type=Path, default=None)
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, UNIT_TIMER_DIR=tmp)
        env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT / "benchmarks"),
                                                          env.get("PYTHONPATH")]))  # fmt: skip
        env["PYTEST_ADDOPTS"] = " ".join(
            filter(None, [env.get("PYTEST_ADDOPTS"), "-p _unit_timer"])
        )
        t0 = time.perf_counter()
        done = subprocess.run(["make", "test"], cwd=ROOT, env=env, capture_output=True, text=True)
        wall = time.perf_counter() - t0
        report = summarize(Path(tmp), args.top)
    tail = done.stdout.strip().splitlines()[-1] if done.stdout.strip() else ""
    m = re.search(r" in ([0-9.]+)s", tail)
    report.update(
        make_test_s=wall,
        pytest_s=float(m.group(1)) if m else None,
        summary=tail,
        returncode=done.returncode,
    )
    print(f"make test: {wall:.1f} s (exit {done.returncode}); pytest: {tail}")
    print("worker busy: " + ", ".join(f"{w} {s:.0f} s" for w, s in report["workers_s"].items())
          + f"; sum {report['sum_s']:.0f} s")  # fmt: skip
    for unit, seconds in report["units_s"].items():
        print(f"  {seconds:7.1f} s  {unit}")
    verdict = "met" if wall <= GOAL_WARM_S else "missed"
    print(f"goal: make test <= {GOAL_WARM_S:.0f} s from a warm .venv: {verdict}")
    if args.json is not None:
        args.json.write_text(json.dumps(report, indent=2) + "\n", encoding="utf-8")
    if done.returncode != 0:
        sys.stderr.write(done.stdout[-3000:] + done.stderr[-3000:])
    return done.returncode


if __name__ == "__main__":
    raise SystemExit(main())
