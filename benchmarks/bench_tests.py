"""Benchmark of ``make test``: its wall time, and where the workers' time goes.

Usage::

    .venv/bin/python benchmarks/bench_tests.py [--top 20] [--json PATH]
    python3 benchmarks/bench_tests.py --baseline REV [--rounds 2] [--json PATH]

Without ``--baseline`` it runs ``make test`` once, as CI does (from the checkout's root, with
its ``.venv``), with the pytest plugin :mod:`_unit_timer` loaded, and prints: the wall time
of ``make test`` and of pytest alone, each xdist worker's busy time, the sum (the work the
two cores share), the longest work units, and the goal of issue #15 (``make test`` in
<= 3 min from a warm ``.venv``).

With ``--baseline REV`` it measures this checkout's ``HEAD`` (committed work only) against the
commit ``REV`` in the same run: both are cloned into a temporary folder and each first runs
``make test`` from nothing (no ``.venv``, empty uv and pip download caches of its own, an
empty numba cache: a fresh clone, as CI has; the baseline first), then ``--rounds`` warm
rounds alternate the order (A B, B A, ...), so that the machine's drift falls on both. It
prints every run, the fresh times, the warm medians and their ratio, and the goals of issue
#15 (<= 5 min fresh, <= 3 min warm). Two clones and 2 + 2 x rounds suites: about 30 min on
2 cores with the default 2 rounds. The machine's noise is about ±10 % between runs, and its
slow phases make the same suite up to 1.3 times as long (ch6 under nbval 66.7-98 s, the same
code): every suite is therefore bracketed by a *host probe* (:func:`host_probe`, a fixed
workload on both cores from this checkout's ``.venv``, before and after it), printed with the
run, so that runs at the same speed of the machine can be told from the others.
"""

from __future__ import annotations

import argparse
import collections
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
GOAL_WARM_S = 180.0
GOAL_FRESH_S = 300.0


#: The host probe's workload, one process a core: the engine (the 16 x 40 optf surface, one
#: thread) and plain Python, as the suite mixes them; prints its seconds (imports excluded).
PROBE = """
import time
from suspension_lib import params
from suspension_lib.model import harmonic
system = params.load("optf").system
amps, freqs = [0.00635 * (k + 1) for k in range(16)], [0.5 + 0.25 * k for k in range(40)]
harmonic.surface(system, amps, freqs)
t0 = time.perf_counter()
for _ in range(12):
    harmonic.surface(system, amps, freqs)
total = 0
for i in range(6_000_000):
    total += i * i % 7
print(time.perf_counter() - t0)
"""


def host_probe() -> float:
    """Seconds of :data:`PROBE` (the mean of two copies run at once, one a core), from this
    checkout's ``.venv`` whatever is measured: the speed of the machine at that moment
    (1.75-1.90 s on the 2-core machine, 2026-12-25 03:20 UTC, a fast phase)."""
    python = ROOT / ".venv" / "bin" / "python"
    if not python.is_file():
        raise SystemExit(f"bench_tests.py: the host probe runs in {python.parent.parent}: "
                         "make install first")  # fmt: skip
    env = dict(os.environ, NUMBA_NUM_THREADS="1")
    procs = [
        subprocess.Popen(
            [str(python), "-c", PROBE], cwd=ROOT, env=env, stdout=subprocess.PIPE, text=True
        )  # fmt: skip
        for _ in range(2)
    ]
    seconds = [float(p.communicate()[0].strip().splitlines()[-1]) for p in procs]
    return statistics.mean(seconds)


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


def run_suite(root: Path, top: int, extra_env: dict[str, str] | None = None) -> dict:
    """Run ``make test`` in ``root`` with the unit timer; its times and longest units."""
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, UNIT_TIMER_DIR=tmp, **(extra_env or {}))
        env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT / "benchmarks"),
                                                          env.get("PYTHONPATH")]))  # fmt: skip
        env["PYTEST_ADDOPTS"] = " ".join(
            filter(None, [env.get("PYTEST_ADDOPTS"), "-p _unit_timer"])
        )
        before = host_probe()
        t0 = time.perf_counter()
        done = subprocess.run(["make", "test"], cwd=root, env=env, capture_output=True, text=True)
        wall = time.perf_counter() - t0
        after = host_probe()
        report = summarize(Path(tmp), top)
    tail = done.stdout.strip().splitlines()[-1] if done.stdout.strip() else ""
    m = re.search(r" in ([0-9.]+)s", tail)
    report.update(
        make_test_s=wall,
        host_probe_s=[before, after],
        pytest_s=float(m.group(1)) if m else None,
        summary=tail,
        returncode=done.returncode,
    )
    if done.returncode != 0:
        sys.stderr.write(done.stdout[-3000:] + done.stderr[-3000:])
    return report


def probe_text(report: dict) -> str:
    """The host probes around a suite, as printed."""
    before, after = report["host_probe_s"]
    return f"host probe {before:.2f} s before, {after:.2f} s after"


def print_suite(report: dict) -> None:
    """The printout of one suite: times, the workers' busy time, the longest units."""
    print(f"make test: {report['make_test_s']:.1f} s (exit {report['returncode']}); "
          f"pytest: {report['summary']}; {probe_text(report)}")  # fmt: skip
    print("worker busy: " + ", ".join(f"{w} {s:.0f} s" for w, s in report["workers_s"].items())
          + f"; sum {report['sum_s']:.0f} s")  # fmt: skip
    for unit, seconds in report["units_s"].items():
        print(f"  {seconds:7.1f} s  {unit}")


def against_baseline(rev: str, rounds: int, top: int) -> dict:
    """Fresh and warm suites of ``rev`` (A) and of this checkout's HEAD (B), alternated."""
    head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=ROOT, check=True,
                          capture_output=True, text=True).stdout.strip()  # fmt: skip
    runs: dict[str, list[dict]] = {"A": [], "B": []}
    with tempfile.TemporaryDirectory() as work:
        clones = {"A": Path(work) / "A", "B": Path(work) / "B"}
        for name, commit in (("A", rev), ("B", head)):
            subprocess.run(["git", "clone", "-q", str(ROOT), str(clones[name])], check=True)
            subprocess.run(["git", "checkout", "-q", commit], cwd=clones[name], check=True)
        order = ["A", "B"] + [n for r in range(rounds) for n in (("A", "B"), ("B", "A"))[r % 2]]
        for k, name in enumerate(order):
            caches = {"UV_CACHE_DIR": f"{work}/uv-{name}", "PIP_CACHE_DIR": f"{work}/pip-{name}"}
            report = run_suite(clones[name], top, caches)
            report["kind"] = "fresh" if k < 2 else "warm"
            runs[name].append(report)
            print(f"{report['kind']:5s} {name}: make test {report['make_test_s']:.1f} s, "
                  f"pytest {report['pytest_s']} s, workers' busy time {report['sum_s']:.0f} s, "
                  f"exit {report['returncode']}; {probe_text(report)}", flush=True)  # fmt: skip
    label = {"A": f"baseline {rev}", "B": f"HEAD {head[:7]}"}
    summary = {}
    for name in ("A", "B"):
        fresh = next(r for r in runs[name] if r["kind"] == "fresh")
        warm = [r["make_test_s"] for r in runs[name] if r["kind"] == "warm"]
        summary[name] = {"commit": rev if name == "A" else head, "fresh_s": fresh["make_test_s"],
                         "warm_s": warm, "warm_median_s": statistics.median(warm)}  # fmt: skip
        print(f"{label[name]:>20s}: fresh {fresh['make_test_s']:.1f} s; warm "
              + ", ".join(f"{w:.1f}" for w in warm)
              + f" s (median {summary[name]['warm_median_s']:.1f} s)")  # fmt: skip
    a, b = summary["A"], summary["B"]
    print(
        f"HEAD / baseline: fresh {b['fresh_s'] / a['fresh_s']:.3f}, "
        f"warm median {b['warm_median_s'] / a['warm_median_s']:.3f}"
    )
    for goal, key, limit in (("fresh clone", "fresh_s", GOAL_FRESH_S),
                             ("warm .venv", "warm_median_s", GOAL_WARM_S)):  # fmt: skip
        verdict = "met" if b[key] <= limit else "missed"
        print(f"goal: make test <= {limit:.0f} s from a {goal}: {verdict} ({b[key]:.1f} s)")
    return {"runs": runs, "summary": summary, "rounds": rounds}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--top", type=int, default=20)
    parser.add_argument("--json", type=Path, default=None)
    parser.add_argument("--baseline", default=None, help="a commit to measure HEAD against")
    parser.add_argument("--rounds", type=int, default=2)
    args = parser.parse_args(argv)
    if args.baseline is not None:
        report = against_baseline(args.baseline, args.rounds, args.top)
        failed = any(r["returncode"] != 0 for rs in report["runs"].values() for r in rs)
    else:
        report = run_suite(ROOT, args.top)
        print_suite(report)
        wall = report["make_test_s"]
        verdict = "met" if wall <= GOAL_WARM_S else "missed"
        print(f"goal: make test <= {GOAL_WARM_S:.0f} s from a warm .venv: {verdict}")
        failed = report["returncode"] != 0
    if args.json is not None:
        args.json.write_text(json.dumps(report, indent=2) + "\n", encoding="utf-8")
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
