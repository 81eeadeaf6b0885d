"""Benchmark of the book's HTML build from nothing, with and without the sidebar shortcut.

``book/_ext/sphinx_toctree_titles.py`` spares Sphinx 7.4 a full copy of every document's
contents (the API page's lists every documented object) for each page's sidebar. Two copies
of the committed book (``git ls-files`` of this checkout, its ``.venv`` shared), one with
the extension taken out of ``_config.yml`` (the baseline), are built with ``jupyter-book
build -W`` from an empty ``_build`` each time, alternating (a warm-up build of each first:
Python's bytecode and the imports). Prints the medians, their ratio, and whether the two
copies' HTML is byte-identical (the shortcut must not change a page).

Usage::

    python benchmarks/bench_book_build.py [--repeats 2] [--json PATH]
"""

from __future__ import annotations

import argparse
import filecmp
import json
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PATHS = ("Sphinx's toctree (before)", "shortcut (ours)")
EXTENSION_LINE = "    sphinx_toctree_titles: book/_ext\n"


def make_copy(folder: Path, shortcut: bool) -> Path:
    """The committed files of the checkout in ``folder``; the extension out if not ``shortcut``."""
    files = subprocess.run(
        ["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=True
    ).stdout.split(b"\0")
    for name in filter(None, files):
        src = ROOT / name.decode()
        if src.is_file():
            dst = folder / name.decode()
            dst.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dst)
    config = folder / "_config.yml"
    text = config.read_text(encoding="utf-8")
    assert EXTENSION_LINE in text, "the extension is not in _config.yml"
    if not shortcut:
        config.write_text(text.replace(EXTENSION_LINE, ""), encoding="utf-8")
    return folder


def build(folder: Path) -> float:
    """Build the HTML from nothing; seconds."""
    shutil.rmtree(folder / "_build", ignore_errors=True)
    jb = Path(sys.executable).with_name("jupyter-book")
    t0 = time.perf_counter()
    subprocess.run(
        [str(jb), "build", str(folder), "--builder", "html", "-W", "--keep-going", "--quiet"],
        check=True,
        capture_output=True,
    )
    return time.perf_counter() - t0


def identical(a: Path, b: Path) -> bool:
    """Whether two HTML trees hold the same files with the same bytes."""
    cmp = filecmp.dircmp(a, b, ignore=[])
    if cmp.left_only or cmp.right_only or cmp.funny_files:
        return False
    _, mismatch, errors = filecmp.cmpfiles(a, b, cmp.common_files, shallow=False)
    return not mismatch and not errors and all(identical(a / d, b / d) for d in cmp.common_dirs)


def main(argv: list[str] | None = None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        copies = {
            path: make_copy(Path(tmp) / f"copy{i}", shortcut=i == 1) for i, path in enumerate(PATHS)
        }
        for path in PATHS:  # warm-up
            build(copies[path])
        same = identical(*(copies[p] / "_build" / "html" for p in PATHS))
        runs: dict[str, list[float]] = {p: [] for p in PATHS}
        for k in range(args.repeats):
            for path in PATHS if k % 2 == 0 else PATHS[::-1]:
                runs[path].append(build(copies[path]))
    out = {
        "repeats": args.repeats,
        "runs_s": runs,
        "median_s": {p: statistics.median(runs[p]) for p in PATHS},
        "html_identical": same,
    }
    base, ours = (out["median_s"][p] for p in PATHS)
    out["ratio"] = ours / base
    for path in PATHS:
        print(f"{path:>26}: {out['median_s'][path]:.1f} s "
              f"(runs {', '.join(f'{t:.1f}' for t in runs[path])})")  # fmt: skip
    print(f"book HTML from nothing, medians of {args.repeats}, alternated: {base:.1f} s -> "
          f"{ours:.1f} s (ratio {out['ratio']:.3f}); HTML byte-identical: {same}")  # fmt: skip
    if args.json:
        args.json.write_text(json.dumps(out, indent=1) + "\n", encoding="utf-8")
    return out


if __name__ == "__main__":
    main()
