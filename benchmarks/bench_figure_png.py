"""Benchmark of how a kernel turns a figure into its PNG: IPython's tight box, or one draw.

IPython's inline backend shows a figure as ``print_figure(fig, bbox_inches="tight")``: for a
figure with constrained layout Matplotlib draws it without rendering (the layout runs),
measures every artist for the tight box, then draws it again for the pixels.
:func:`suspension_lib.plotting._png_drawn_once` (the kernel's PNG formatter of figures once
:func:`suspension_lib.plotting.figure` has made one) draws a constrained figure once, the
canvas as laid out. The baseline is the same notebook with a first cell that switches it off
(``plotting._png_drawn_once`` replaced by IPython's formatter), i.e. the library as it showed
figures before.

Workloads: the chapter notebooks ch3, ch4 and ch7 (the most figures) with their book
parameters, each executed by papermill in a fresh kernel, as ``suspension run`` and nbval do;
the wall time of the whole execution. The two paths alternate
(:func:`_round_robin.round_robin`). A first cell on both paths times every formatting of a
figure into its outputs (the drawing, the layout, the tight box, the encoding), so the
printout shows the figures' own time beside the noisier time of the whole run, and the
images' sizes in pixels on both paths.

Usage::

    python benchmarks/bench_figure_png.py [--repeats 3] [--json PATH]
"""

from __future__ import annotations

import ast
import base64
import struct
import sys
from pathlib import Path

import nbformat

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _chapter_paths import both, compare_paths, timing_text, write_report  # noqa: E402

CHAPTERS = ("ch3", "ch4", "ch7")
PATHS = ("tight box (before)", "drawn once (ours)")
SWITCH_OFF = (
    "from suspension_lib import plotting\n"
    "plotting._png_drawn_once = lambda fig, shown_before: shown_before(fig)"
)
# First cell of both paths: time each formatting of a figure; the last cell prints them.
TIME_FIGURES = """
import time as _time
from IPython import get_ipython as _get_ipython
_SHOWN = []
_format = _get_ipython().display_formatter.format
def _timed_format(obj, *args, **kwargs):
    t0 = _time.perf_counter()
    try:
        return _format(obj, *args, **kwargs)
    finally:
        if type(obj).__name__ == "Figure":
            _SHOWN.append(_time.perf_counter() - t0)
_get_ipython().display_formatter.format = _timed_format
"""
PRINT_FIGURES = "print(repr(_SHOWN))"


def _png_size(data: str) -> tuple[int, int]:
    """Width and height in pixels of a base64 PNG (its IHDR chunk)."""
    return struct.unpack(">II", base64.b64decode(data)[16:24])


def _outcome(nb: nbformat.NotebookNode) -> dict:
    """The pixel sizes of the PNG outputs in order, and the figures' formatting seconds."""
    sizes = [
        _png_size(out["data"]["image/png"])
        for cell in nb.cells
        if cell.cell_type == "code"
        for out in cell.get("outputs", [])
        if "image/png" in out.get("data", {})
    ]
    shown = ast.literal_eval(nb.cells[-1].outputs[0]["text"])
    return {"sizes": sizes, "figures_s": sum(shown), "formatted": len(shown)}


def main(argv: list[str] | None = None) -> dict:
    cells = dict(zip(PATHS, (TIME_FIGURES + SWITCH_OFF, TIME_FIGURES), strict=True))
    args, runs = compare_paths(__doc__, 3, argv, CHAPTERS, cells, PRINT_FIGURES, _outcome)
    rows = {}
    for key, before, ours, timing in runs:
        rows[key] = {
            **timing,
            "figures": len(ours["sizes"]),
            **both(before, ours, "figures_s", "sizes"),
        }
        print(
            timing_text(key, timing) + f"; {len(ours['sizes'])} figures, formatted in "
            f"{before['figures_s']:.2f} s -> {ours['figures_s']:.2f} s (warm-up run); pixels "
            f"{before['sizes'][0]} -> {ours['sizes'][0]} (first figure)"
        )
    total_before = sum(r["before_s"] for r in rows.values())
    total_ours = sum(r["ours_s"] for r in rows.values())
    fig_before = sum(r["figures_s"]["before"] for r in rows.values())
    fig_ours = sum(r["figures_s"]["ours"] for r in rows.values())
    print(
        f"all three: runs {total_before:.2f} s -> {total_ours:.2f} s, ratio "
        f"{total_ours / total_before:.3f} (medians of {args.repeats}, alternated; wall time of "
        f"a papermill execution in a fresh kernel); figures {fig_before:.2f} s -> "
        f"{fig_ours:.2f} s, ratio {fig_ours / fig_before:.3f} (warm-up runs)"
    )
    return write_report(rows, args)


if __name__ == "__main__":
    main()
