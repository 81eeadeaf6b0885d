"""Benchmark of ``make install`` from nothing: uv against pip, in the same run.

A fresh clone (CI, a new contributor) starts ``make test`` with ``make install``. Each repeat
clones this checkout into a temporary folder and times ``make install INSTALLER=uv`` and
``make install INSTALLER=pip`` (the way the Makefile installed before), alternating which goes
first, each with empty download caches of its own (``UV_CACHE_DIR``, ``PIP_CACHE_DIR`` in the
temporary folder), so that neither is helped by the other's downloads or by an earlier run.
Both then list their packages (``pip freeze``): the two venvs must hold the same versions.

Prints the medians, the ratio and whether the package sets agree.

Usage::

    python benchmarks/bench_install.py [--repeats 2] [--json PATH]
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

ROOT = Path(__file__).resolve().parents[1]
INSTALLERS = ("uv", "pip")


def _install(installer: str, work: Path) -> tuple[float, list[str]]:
    """Seconds of ``make install INSTALLER=installer`` in a new clone, and its packages."""
    clone = work / f"clone-{installer}"
    subprocess.run(["git", "clone", "-q", str(ROOT), str(clone)], check=True)
    env = {
        **os.environ,
        "UV_CACHE_DIR": str(work / f"uv-cache-{installer}"),
        "PIP_CACHE_DIR": str(work / f"pip-cache-{installer}"),
    }
    env.pop("VIRTUAL_ENV", None)
    t0 = time.perf_counter()
    subprocess.run(
        ["make", "install", f"INSTALLER={installer}"],
        cwd=clone, env=env, check=True, capture_output=True, text=True,
    )  # fmt: skip
    seconds = time.perf_counter() - t0
    freeze = subprocess.run(
        [str(clone / ".venv" / "bin" / "python"), "-m", "pip", "freeze", "--exclude-editable"],
        check=True, capture_output=True, text=True,
    ).stdout.split()  # fmt: skip
    return seconds, sorted(p for p in freeze if not p.lower().startswith("uv=="))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args(argv)
    times: dict[str, list[float]] = {i: [] for i in INSTALLERS}
    packages: dict[str, list[str]] = {}
    for r in range(args.repeats):
        order = INSTALLERS if r % 2 == 0 else INSTALLERS[::-1]
        for installer in order:
            with tempfile.TemporaryDirectory() as tmp:
                seconds, freeze = _install(installer, Path(tmp))
            times[installer].append(seconds)
            packages.setdefault(installer, freeze)
            print(f"  run {r + 1}: {installer:3s} {seconds:6.1f} s", flush=True)
    med = {i: statistics.median(t) for i, t in times.items()}
    same = packages["uv"] == packages["pip"]
    print(f"make install from nothing ({os.cpu_count()} cores, medians of {args.repeats}):")
    for i in INSTALLERS:
        runs = ", ".join(f"{t:.1f}" for t in times[i])
        print(f"  INSTALLER={i:3s}  {med[i]:6.1f} s   runs {runs}")
    print(f"  uv / pip = {med['uv'] / med['pip']:.2f} ({med['pip'] - med['uv']:.1f} s saved)")
    print(f"  same {len(packages['uv'])} packages and versions in both venvs: {same}")
    if args.json:
        args.json.write_text(
            json.dumps({"seconds": times, "medians_s": med, "same_packages": same}, indent=1) + "\n"
        )
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
