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

import argparse
import ast
import contextlib
import hashlib
import json
import os
import sys
import tempfile
from pathlib import Path

import nbformat
import papermill

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _round_robin import round_robin  # noqa: E402

from suspension_lib.reproduction import chapters  # noqa: E402
from suspension_lib.reproduction.kernels import kernel_config, kernel_sockets  # noqa: E402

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
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--json", type=Path, default=None)
    args = parser.parse_args(argv)
    state = {"path": PATHS[1]}
    with tempfile.TemporaryDirectory() as tmp:
        os.environ["SUSPENSION_RESULTS_DIR"] = tmp
        sources = {}
        for key in CHAPTERS:
            source = chapters.get(key).source
            for path, first in zip(PATHS, (COUNT_DRAWS + SWITCH_OFF, COUNT_DRAWS), strict=True):
                nb = nbformat.read(source, as_version=4)
                nb.cells.insert(0, nbformat.v4.new_code_cell(first))
                nb.cells.append(nbformat.v4.new_code_cell(PRINT_DRAWS))
                sources[(key, path)] = Path(tmp) / f"{path.split()[0]}-{source.name}"
                nbformat.write(nb, sources[(key, path)])

        def load(key: str):
            def run() -> dict:
                out = Path(tmp) / f"out-{key}.ipynb"
                with kernel_sockets() as next_kernel:  # as the pipeline starts its kernels
                    nb = papermill.execute_notebook(
                        str(sources[(key, state["path"])]), str(out), kernel_name="python3",
                        progress_bar=False, cwd=tmp, config=kernel_config(next_kernel()),
                    )  # fmt: skip
                return _outcome(nb)

            return run

        @contextlib.contextmanager
        def path_context(path: str):
            state["path"] = path
            yield

        results, medians = round_robin(
            {key: load(key) for key in CHAPTERS}, PATHS, path_context, args.repeats
        )
    rows = {}
    for key in CHAPTERS:
        before, ours = results[(key, PATHS[0])], results[(key, PATHS[1])]
        same = sum(a == b for a, b in zip(before["pngs"], ours["pngs"], strict=True))
        m = medians[key]
        rows[key] = {
            "before_s": m[PATHS[0]],
            "ours_s": m[PATHS[1]],
            "ratio": m[PATHS[1]] / m[PATHS[0]],
            "figures": len(ours["pngs"]),
            "same_png_bytes": same,
            "draws": {"before": before["draws"], "ours": ours["draws"]},
            "draws_by_hook": {"before": before["draws_by_hook"], "ours": ours["draws_by_hook"]},
            "draw_s": {"before": before["draw_s"], "ours": ours["draw_s"]},
        }
        print(
            f"{key}: run before {m[PATHS[0]]:6.2f} s, ours {m[PATHS[1]]:6.2f} s "
            f"(ratio {rows[key]['ratio']:.3f}); {len(ours['pngs'])} figures, "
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
    report = {"chapters": rows, "repeats": args.repeats,
              "numba_threads": os.environ.get("NUMBA_NUM_THREADS")}  # fmt: skip
    if args.json is not None:
        args.json.write_text(json.dumps(report, indent=2) + "\n", encoding="utf-8")
    return report


if __name__ == "__main__":
    main()
