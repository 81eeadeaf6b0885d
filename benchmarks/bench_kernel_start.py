"""Benchmark of a chapter kernel's start beside a process that takes loopback ports.

What it shows: over TCP (Jupyter's default) a kernel can die at start because another
process was given one of the ports its manager had picked and released
(:mod:`suspension_lib.reproduction.kernels`); over Unix-domain sockets, the library's way on
POSIX, it cannot. In the same run, alternating, each path starts ``--kernels`` kernels (a
``KernelManager`` as nbval builds it, then ``wait_for_ready``) while a child process keeps
opening loopback listeners and connections on ports the OS picks (what a Dask cluster does
at start). Printed per path: the kernels that died, and the median start time of the others.

Usage::

    python benchmarks/bench_kernel_start.py [--kernels 20] [--rounds 2] [--json PATH]
"""

from __future__ import annotations

import argparse
import json
import os
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

PATHS = ("tcp", "unix sockets")


def churn(seconds: float) -> None:
    """Open loopback listeners and connections on OS-picked ports for ``seconds``."""
    end = time.monotonic() + seconds
    server = socket.socket()
    server.bind(("127.0.0.1", 0))
    server.listen(512)
    address = server.getsockname()
    held: list[socket.socket] = []
    while time.monotonic() < end:
        listener = socket.socket()
        listener.bind(("127.0.0.1", 0))
        listener.listen(1)
        client = socket.socket()
        client.connect(address)
        accepted, _ = server.accept()
        held += [listener, client, accepted]
        if len(held) > 3000:
            for s in held[:1500]:
                s.close()
            del held[:1500]


def start_kernels(path: str, n: int, next_kernel) -> tuple[int, list[float]]:
    """Start and stop ``n`` kernels on one path: (kernels that died, start times of the rest)."""
    from jupyter_client.manager import KernelManager

    died, seconds = 0, []
    for _ in range(n):
        settings = next_kernel() if path == "unix sockets" else {}
        km = KernelManager(kernel_name="python3", **settings)
        t0 = time.perf_counter()
        with open(os.devnull, "w") as devnull:
            km.start_kernel(stderr=devnull, cwd=tempfile.gettempdir())
        kc = km.client()
        kc.start_channels()
        try:
            kc.wait_for_ready(timeout=60)
        except RuntimeError:
            died += 1
        else:
            seconds.append(time.perf_counter() - t0)
        kc.stop_channels()
        km.shutdown_kernel(now=True)
    return died, seconds


def main(argv: list[str] | None = None) -> dict | None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--kernels", type=int, default=20, help="kernels per path and round")
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--json", type=Path, default=None)
    ap.add_argument("--churn", type=float, default=None, help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.churn is not None:
        churn(args.churn)
        return None
    from suspension_lib.reproduction.kernels import kernel_sockets

    died = dict.fromkeys(PATHS, 0)
    seconds: dict[str, list[float]] = {p: [] for p in PATHS}
    child = subprocess.Popen([sys.executable, __file__, "--churn", "3600"])
    try:
        with kernel_sockets() as next_kernel:
            for _ in range(args.rounds):
                for path in PATHS:
                    d, s = start_kernels(path, args.kernels, next_kernel)
                    died[path] += d
                    seconds[path] += s
    finally:
        child.kill()
        child.wait()
    n = args.kernels * args.rounds
    doc = {
        "kernels_per_path": n,
        "died": died,
        "start_median_s": {p: statistics.median(s) if s else None for p, s in seconds.items()},
        "cpu_count": os.cpu_count(),
    }
    for p in PATHS:
        median = doc["start_median_s"][p]
        shown = "-" if median is None else f"{median:.2f} s"
        print(f"{p:>12}: {died[p]:2d} of {n} kernels died at start; median start {shown}")
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(doc, indent=1) + "\n")
    return doc


if __name__ == "__main__":
    main()
