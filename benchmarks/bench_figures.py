"""Benchmark of the figures' cost in a chapter run: each figure drawn once for its PNG or also
by pyplot's REPL hook, in the same run.

In a Jupyter kernel (the inline backend) pyplot's REPL hook used to draw every new figure
onto a canvas nothing shows before the backend drew it again for its PNG;
:func:`suspension_lib.plotting._draw_each_figure_once` lets the backend show (and close) the
figures first. The baseline is the same notebook with a first cell that switches that off
(``plotting._draw_each_figure_once = lambda: None``), i.e. the library as it drew before.
Since 2026-12-25 that function also makes :func:`suspension_lib.plotting._png_drawn_once`
the kernel's PNG formatter of figures, so this baseline now lacks both;
``bench_figure_png.py`` measures the formatter alone (``results/figures.txt`` is from before).

Workloads: the chapter notebooks ch2, ch4 and ch7 with their own (book) parameters, each
executed by papermill in a fresh kernel, as ``suspension run`` and nbval do; the wall time of
the whole execution (kernel start, computation, figures). The two paths alternate
(:func:`_round_robin.round_robin`). A first cell on both paths records every
``Figure.draw`` (its seconds, and whether the REPL hook made it), so the printout shows the
drawing time itself beside the noisier time of the whole run. Prints the medians, the
ratios, and how many of the figures are the same PNG bytes on both paths (constrained layout
runs one pass fewer, so a figure whose layout had not settled may move by under a pixel).

Usage::

    python benchmarks/bench_figures.py [--repeats 2] [--json PATH]
"""

from __future__ import annotations

import ast
import hashlib
import sys
from pathlib import Path

import nbformat

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _chapter_paths import both, compare_paths, timing_text, write_report  # noqa: E402

CHAPTERS = ("ch2", "ch4", "ch7")
PATHS = ("redrawn (before)", "drawn once (ours)")
SWITCH_OFF = "from suspension_lib import plotting\nplotting._draw_each_figure_once = lambda: None"
# First cell of both paths: record each Figure.draw (its seconds, whether pyplot's REPL hook
# made it); the last cell prints the record.
COUNT_DRAWS = """
import time as _time, traceback as _traceback, matplotlib.figure as _mfig
_DRAWS = []
_draw = _mfig.Figure.draw
def _timed_draw(self, *args, **kwargs):
    t0 = _time.perf_counter()
    try:
        return _draw(self, *args, **kwargs)
    finally:
        hook = "draw_all" in [f.name for f in _traceback.extract_stack()]
        _DRAWS.append((hook, _time.perf_counter() - t0))
_mfig.Figure.draw = _timed_draw
"""
PRINT_DRAWS = "print(repr(_DRAWS))"


def _outcome(nb: nbformat.NotebookNode) -> dict:
    """SHA-256 (first 12 hex digits) of every PNG output in order, and the recorded draws."""
    pngs = [
        hashlib.sha256(out["data"]["image/png"].encode()).hexdigest()[:12]
        for cell in nb.cells
        if cell.cell_type == "code"
        for out in cell.get("outputs", [])
        if "image/png" in out.get("data", {})
    ]
    draws = ast.literal_eval(nb.cells[-1].outputs[0]["text"])
    return {
        "pngs": pngs,
        "draws": len(draws),
        "draws_by_hook": sum(hook for hook, _ in draws),
        "draw_s": sum(t for _, t in draws),
    }


def main(argv: list[str] | None = None) -> dict:
    cells = dict(zip(PATHS, (COUNT_DRAWS + SWITCH_OFF, COUNT_DRAWS), strict=True))
    args, runs = compare_paths(__doc__, 2, argv, CHAPTERS, cells, PRINT_DRAWS, _outcome)
    rows = {}
    for key, before, ours, timing in runs:
        same = sum(a == b for a, b in zip(before["pngs"], ours["pngs"], strict=True))
        rows[key] = {
            **timing,
            "figures": len(ours["pngs"]),
            "same_png_bytes": same,
            **both(before, ours, "draws", "draws_by_hook", "draw_s"),
        }
        print(
            timing_text(key, timing) + f"; {len(ours['pngs'])} figures, "
            f"{same} the same PNG bytes; draws {before['draws']} -> {ours['draws']} "
            f"({before['draws_by_hook']} -> {ours['draws_by_hook']} by the REPL hook), "
            f"drawing {before['draw_s']:.2f} s -> {ours['draw_s']:.2f} s (warm-up run)"
        )
    total_before = sum(r["before_s"] for r in rows.values())
    total_ours = sum(r["ours_s"] for r in rows.values())
    print(
        f"all three: before {total_before:.2f} s, ours {total_ours:.2f} s, ratio "
        f"{total_ours / total_before:.3f} (medians of {args.repeats}, alternated; wall time "
        "of a papermill execution in a fresh kernel, NUMBA_NUM_THREADS as set)"
    )
    return write_report(rows, args)


if __name__ == "__main__":
    main()
