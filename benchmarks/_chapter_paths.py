"""Chapter notebooks timed on two paths of the library, each run in a fresh kernel.

Used by the benchmarks whose workload is a whole chapter run (``bench_figures.py``,
``bench_figure_png.py``): each chapter's notebook gets a first cell per path (which switches
the library to that path and starts what it records) and a last cell (which prints the
record); papermill executes it in a fresh kernel, as ``suspension run`` and nbval do, and
:func:`_round_robin.round_robin` alternates the paths.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import tempfile
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

import nbformat
import papermill
from _round_robin import round_robin

from suspension_lib.reproduction import chapters
from suspension_lib.reproduction.kernels import kernel_config, kernel_sockets


def time_chapter_paths(
    keys: Sequence[str],
    first_cells: Mapping[str, str],
    last_cell: str,
    outcome: Callable[[nbformat.NotebookNode], Any],
    repeats: int,
) -> tuple[dict[tuple[str, str], Any], dict[str, dict[str, float]]]:
    """``outcome`` of each chapter's warm-up run by (chapter, path), and the median seconds
    of the whole execution by chapter and path (the paths are the keys of ``first_cells``)."""
    paths = list(first_cells)
    state = {"path": paths[-1]}
    with tempfile.TemporaryDirectory() as tmp:
        os.environ["SUSPENSION_RESULTS_DIR"] = tmp
        sources = {}
        for key in keys:
            source = chapters.get(key).source
            for path, first in first_cells.items():
                nb = nbformat.read(source, as_version=4)
                nb.cells.insert(0, nbformat.v4.new_code_cell(first))
                nb.cells.append(nbformat.v4.new_code_cell(last_cell))
                sources[(key, path)] = Path(tmp) / f"{path.split()[0]}-{source.name}"
                nbformat.write(nb, sources[(key, path)])

        def load(key: str) -> Callable[[], Any]:
            def run() -> Any:
                out = Path(tmp) / f"out-{key}.ipynb"
                with kernel_sockets() as next_kernel:  # as the pipeline starts its kernels
                    nb = papermill.execute_notebook(
                        str(sources[(key, state["path"])]), str(out), kernel_name="python3",
                        progress_bar=False, cwd=tmp, config=kernel_config(next_kernel()),
                    )  # fmt: skip
                return outcome(nb)

            return run

        @contextlib.contextmanager
        def path_context(path: str):
            state["path"] = path
            yield

        return round_robin({key: load(key) for key in keys}, paths, path_context, repeats)


def parse_args(doc: str, repeats: int, argv: list[str] | None) -> argparse.Namespace:
    """``--repeats`` (default ``repeats``) and ``--json PATH`` of a chapter-path benchmark."""
    parser = argparse.ArgumentParser(description=doc.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=repeats)
    parser.add_argument("--json", type=Path, default=None)
    return parser.parse_args(argv)


def timing_row(medians: Mapping[str, float]) -> dict[str, float]:
    """A chapter's median seconds on the two paths (before, ours) and their ratio."""
    before, ours = medians.values()
    return {"before_s": before, "ours_s": ours, "ratio": ours / before}


def write_report(rows: dict, args: argparse.Namespace) -> dict:
    """The report of the chapters' ``rows``, written to ``args.json`` if given."""
    report = {"chapters": rows, "repeats": args.repeats,
              "numba_threads": os.environ.get("NUMBA_NUM_THREADS")}  # fmt: skip
    if args.json is not None:
        args.json.write_text(json.dumps(report, indent=2) + "\n", encoding="utf-8")
    return report


def compare_paths(
    doc: str,
    repeats: int,
    argv: list[str] | None,
    keys: Sequence[str],
    first_cells: Mapping[str, str],
    last_cell: str,
    outcome: Callable[[nbformat.NotebookNode], Any],
) -> tuple[argparse.Namespace, list[tuple[str, Any, Any, dict[str, float]]]]:
    """A benchmark's arguments (:func:`parse_args`) and, for each chapter, the outcomes of
    its warm-up runs on the two paths (before, ours) and its :func:`timing_row`."""
    args = parse_args(doc, repeats, argv)
    results, medians = time_chapter_paths(keys, first_cells, last_cell, outcome, args.repeats)
    before, ours = first_cells
    runs = [(k, results[(k, before)], results[(k, ours)], timing_row(medians[k])) for k in keys]
    return args, runs


def timing_text(key: str, timing: Mapping[str, float]) -> str:
    """``"ch3: run before 8.34 s, ours 8.59 s (ratio 1.030)"`` of a :func:`timing_row`."""
    return (
        f"{key}: run before {timing['before_s']:6.2f} s, ours {timing['ours_s']:6.2f} s "
        f"(ratio {timing['ratio']:.3f})"
    )


def both(before: Mapping[str, Any], ours: Mapping[str, Any], *fields: str) -> dict:
    """``{field: {"before": …, "ours": …}}`` of the two paths' outcomes."""
    return {f: {"before": before[f], "ours": ours[f]} for f in fields}
