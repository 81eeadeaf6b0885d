"""Benchmark of a rerun's HTML page: :func:`pipeline.render_html` against nbconvert's own
``HTMLExporter``, in the same run.

``suspension run`` (and every chapter run of the tests) ends by rendering the executed
notebook to a standalone HTML page. nbconvert's classic exporter renders its template, then
parses the whole page with BeautifulSoup (the figures' base64 data included) only to give
images an ``alt`` attribute, and serializes it again; the library's exporter stops after the
template and gives the figures their alternative text through the outputs' metadata
(:func:`suspension_lib.reproduction.pipeline._html_exporter`).

Workloads: the committed book chapters (``book/chapters/*.ipynb``, with their outputs), each
rendered by a fresh exporter, as a run does; the two paths alternate
(:func:`_round_robin.round_robin`). Prints the medians, the ratio, and whether both pages show
the same text and images (parsed with BeautifulSoup).

Usage::

    python benchmarks/bench_render.py [--repeats 5] [--json PATH]
"""

from __future__ import annotations

import argparse
import contextlib
import json
import shutil
import sys
import tempfile
import warnings
from pathlib import Path

import nbformat
from bs4 import BeautifulSoup

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _round_robin import round_robin  # noqa: E402

from suspension_lib._resources import book_dir  # noqa: E402
from suspension_lib.reproduction import pipeline  # noqa: E402

PATHS = ("nbconvert HTMLExporter (before)", "render_html (ours)")


def _nbconvert(notebook: Path) -> str:
    """The page as :func:`pipeline.render_html` made it before: nbconvert's exporter whole."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        exporter = pipeline._html_exporter(soup_pass=True)
        body, _ = exporter.from_notebook_node(nbformat.read(notebook, as_version=4))
    return body


def _ours(notebook: Path) -> str:
    return pipeline.render_html(notebook).read_text(encoding="utf-8")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    work = Path(tempfile.mkdtemp(prefix="bench-render-"))
    try:
        notebooks = []
        for src in sorted((book_dir() / "chapters").glob("ch*.ipynb")):
            notebooks.append(work / src.name)
            shutil.copy2(src, notebooks[-1])
        active = {"path": PATHS[0]}

        def load(nb: Path):
            return lambda: (_nbconvert if active["path"] == PATHS[0] else _ours)(nb)

        @contextlib.contextmanager
        def path_context(path: str):
            active["path"] = path
            yield

        loads = {nb.stem: load(nb) for nb in notebooks}
        results, medians = round_robin(loads, PATHS, path_context, args.repeats)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    report, total = {}, {p: 0.0 for p in PATHS}
    print(f"HTML page of each book chapter, medians of {args.repeats}:")
    for name, m in medians.items():
        a, b = (BeautifulSoup(results[(name, p)], "html.parser") for p in PATHS)
        same = a.get_text() == b.get_text() and [i["src"] for i in a.find_all("img")] == [
            i["src"] for i in b.find_all("img")
        ]
        described = all(i.get("alt") for i in b.find_all("img"))
        for p in PATHS:
            total[p] += m[p]
        ratio = m[PATHS[1]] / m[PATHS[0]]
        print(
            f"  {name:24s} {m[PATHS[0]]:6.3f} s -> {m[PATHS[1]]:6.3f} s (ratio {ratio:.2f}); "
            f"{len(b.find_all('img'))} figures; same text and images: {same}; "
            f"every figure described: {described}"
        )
        report[name] = {**{p: m[p] for p in PATHS}, "ratio": ratio, "same": same}
    ratio = total[PATHS[1]] / total[PATHS[0]]
    print(f"  {'all chapters':24s} {total[PATHS[0]]:6.3f} s -> {total[PATHS[1]]:6.3f} s "
          f"(ratio {ratio:.2f})")  # fmt: skip
    if args.json:
        args.json.write_text(
            json.dumps({"repeats": args.repeats, "chapters": report, "total_s": total}, indent=1)
            + "\n"
        )


if __name__ == "__main__":
    main()
