"""Benchmark of the opt-in steady-state acceleration (``accelerate=True``, issue #15).

Usage::

    .venv/bin/python benchmarks/bench_steady.py [--repeats 7] [--json PATH]

In the same run, alternating the two variants after a warm-up (compilation): the 16 × 40 TR
surface of ``optf`` (the listing's amplitudes × 0.5 … 20 Hz, ``thesis`` stick model), the
thesis's period-by-period settling (default) against the accelerated run: medians of
``--repeats`` engine times, their ratio, the periods integrated and the largest relative TR
difference. The optimizer with and without the acceleration is ``bench_optimize.py``'s.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from suspension_lib import params  # noqa: E402
from suspension_lib.model import harmonic  # noqa: E402
from suspension_lib.performance import indices  # noqa: E402


def surface_times(base, repeats: int) -> dict:
    amps = indices.listing_amplitudes()[1]
    freqs = np.linspace(0.5, 20.0, 40)
    harmonic.surface(base, amps[:1], freqs[:2])
    harmonic.surface(base, amps[:1], freqs[:2], accelerate=True)
    times: dict[str, list[float]] = {"default": [], "accelerated": []}
    res = {}
    for _ in range(repeats):
        for name, acc in (("default", False), ("accelerated", True)):
            r = harmonic.surface(base, amps, freqs, accelerate=acc)
            times[name].append(r.seconds)
            res[name] = r
    med = {k: statistics.median(v) for k, v in times.items()}
    d = np.abs(res["accelerated"].transmissibility / res["default"].transmissibility - 1.0)
    return {
        "seconds_median": med,
        "runs_s": times,
        "ratio_default_over_accelerated": med["default"] / med["accelerated"],
        "periods_total": {k: int(r.periods.sum()) for k, r in res.items()},
        "periods_max": {k: int(r.periods.max()) for k, r in res.items()},
        "converged": {k: int(r.converged.sum()) for k, r in res.items()},
        "max_relative_tr_difference": float(d.max()),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args()
    base = params.load("optf").system
    surf = surface_times(base, args.repeats)
    med = surf["seconds_median"]
    print(f"16 x 40 optf surface, medians of {args.repeats} (engine time):")
    print(
        f"  default {1e3 * med['default']:.1f} ms, accelerated {1e3 * med['accelerated']:.1f} ms, "
        f"ratio {surf['ratio_default_over_accelerated']:.2f}x; periods "
        f"{surf['periods_total']['default']} -> {surf['periods_total']['accelerated']} "
        f"(max {surf['periods_max']['default']} -> {surf['periods_max']['accelerated']}); "
        f"converged {surf['converged']}; max relative TR difference "
        f"{surf['max_relative_tr_difference']:.2e}"
    )
    rows = {"surface_16x40": surf}
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1, allow_nan=False) + "\n")


if __name__ == "__main__":
    main()
