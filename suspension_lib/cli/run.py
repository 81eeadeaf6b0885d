"""``suspension run``, ``suspension compare`` and ``suspension book``.

::

    suspension run CHAPTER [-p KEY VALUE ...] [--out FOLDER] [--compare]
    suspension compare RUN_FOLDER|RESULTS.json [--against PUBLISHED.json] [--changes] [--json]
    suspension book [--no-execute] [--quiet] [--chapters ch2,ch4]

``run`` checks every input before a kernel starts (one line, exit 2), resolves relative
file names against the current folder, records what it used in ``results.json`` and, when a
cell fails, keeps the partial notebook in ``FOLDER/failed/`` (exit 1; the folder stays
reusable). ``compare`` sets each claim of a rerun beside the published one.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from suspension_lib.cli.common import UsageError, _fail, _progress
from suspension_lib.reproduction import chapters


def cmd_run(args: argparse.Namespace) -> int:
    from suspension_lib.reproduction.pipeline import run_chapter

    try:
        chapter = chapters.get(args.chapter)
    except KeyError as exc:
        _fail(exc.args[0])
    if not chapter.available:
        _fail(f"{chapter.key}: chapter not built yet (no {chapter.source.name})")
    raw: dict[str, str] = {}
    for key, value in args.p or []:
        if key in raw:
            _fail(f"-p {key}: given twice")
        raw[key] = value
    out = run_chapter(chapter, raw, Path(args.out) if args.out else None, progress=_progress())
    for name, path in out.items():
        print(f"{name}: {path}")
    if args.compare:
        from suspension_lib.reproduction.runs import compare

        print(compare(out["results"]).to_text(only_changes=True))
    return 0


def cmd_compare(args: argparse.Namespace) -> int:
    from suspension_lib.reproduction.runs import compare, dumps_strict

    result = compare(args.run, args.against)
    if args.json:
        print(dumps_strict(result.to_json_dict()))
    else:
        print(result.to_text(only_changes=args.changes))
    return 0


def cmd_book(args: argparse.Namespace) -> int:
    from suspension_lib.reproduction.pipeline import build_book

    only = None
    if args.chapters:
        only = [name.strip() for name in args.chapters.split(",") if name.strip()]
        for name in only:
            try:
                chapters.get(name)
            except KeyError as exc:
                raise UsageError(f"--chapters: {exc.args[0]}") from None
    index = build_book(
        execute=not args.no_execute, quiet=args.quiet, progress=_progress(), only=only
    )
    print(f"book: {index}")
    return 0


def add_parser(sub: Any) -> None:
    """Register ``run``, ``compare`` and ``book``."""
    p_run = sub.add_parser("run", help="rerun a chapter notebook with new parameters")
    p_run.add_argument("chapter", help="chapter key, e.g. ch2")
    p_run.add_argument(
        "-p", nargs=2, action="append", metavar=("KEY", "VALUE"), help="notebook parameter"
    )
    p_run.add_argument("--out", help="output folder (default runs/<chapter>-<timestamp>/)")
    p_run.add_argument(
        "--compare", action="store_true", help="print the claims that differ from the book"
    )
    p_run.set_defaults(func=cmd_run)

    p_cmp = sub.add_parser("compare", help="a rerun's claims beside the published ones")
    p_cmp.add_argument("run", help="run folder or results file")
    p_cmp.add_argument("--against", help="published results file (default: the book's)")
    p_cmp.add_argument("--changes", action="store_true", help="only the rows that changed")
    p_cmp.add_argument("--json", action="store_true", help="print JSON")
    p_cmp.set_defaults(func=cmd_compare)

    p_book = sub.add_parser("book", help="execute the chapters and build the HTML book")
    p_book.add_argument(
        "--no-execute", action="store_true", help="build from the committed notebooks"
    )
    p_book.add_argument("--quiet", action="store_true")
    p_book.add_argument(
        "--chapters",
        metavar="LIST",
        help="execute only these chapters, comma-separated (ch2,ch4); the rest stay as published",
    )
    p_book.set_defaults(func=cmd_book)
