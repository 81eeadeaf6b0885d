"""The ``suspension`` command: thin wrappers over the library's functions.

Every error a user can cause (an unknown key, a bad value, an unknown chapter) prints one
line on standard error and exits with status 2, with no traceback and nothing written.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from typing import Any, NoReturn

from . import chapters, params
from .params import ParameterError
from .pipeline import PipelineError

EXIT_USAGE = 2


class UsageError(Exception):
    """A user error: one line, exit status 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:  # one line, no usage dump
        raise UsageError(message)


def _fail(message: str) -> NoReturn:
    raise UsageError(message)


def _load_set(name: str, assignments: Sequence[str] = ()) -> params.ParameterSet:
    pset = params.load(name)
    changes = params.parse_assignments(list(assignments))
    return pset.with_values(changes, reason="--set on the command line") if changes else pset


def _progress() -> bool:
    return sys.stderr.isatty()


# --- params -----------------------------------------------------------------------------


def cmd_params_list(args: argparse.Namespace) -> int:
    for name in params.list_sets():
        print(name)
    return 0


def cmd_params_show(args: argparse.Namespace) -> int:
    pset = _load_set(args.name, args.set)
    if args.json:
        print(json.dumps(pset.to_json_dict(), indent=1))
        return 0
    print(f"{pset.name}: {pset.title}")
    width = max(len(k) for k in params.SYSTEM_KEYS)
    for row in pset.rows():
        listing = f"  [{row['listing']}]" if row["listing"] else ""
        print(
            f"  {row['key']:<{width}}  {row['value']:>12.6g} {row['unit']:<6} "
            f"{row['provenance']:<10} {row['source']}{listing}"
        )
    for key, alts in pset.alternatives.items():
        for alt in alts:
            print(
                f"  alternative {key}={alt.value:.6g} ({alt.label}, {alt.provenance.kind}): "
                f"{alt.provenance.source}"
            )
    return 0


# --- run / book -------------------------------------------------------------------------


def cmd_run(args: argparse.Namespace) -> int:
    from pathlib import Path

    from .pipeline import run_chapter

    try:
        chapter = chapters.get(args.chapter)
    except KeyError as exc:
        _fail(exc.args[0])
    if not chapter.available:
        _fail(f"{chapter.key}: chapter not built yet (no {chapter.source.name})")
    raw: dict[str, str] = {}
    for key, value in args.p or []:
        raw[key] = value
    out = run_chapter(chapter, raw, Path(args.out) if args.out else None, progress=_progress())
    for name, path in out.items():
        print(f"{name}: {path}")
    return 0


def cmd_book(args: argparse.Namespace) -> int:
    from .pipeline import build_book

    index = build_book(execute=not args.no_execute, quiet=args.quiet, progress=_progress())
    print(f"book: {index}")
    return 0


# --- parser -----------------------------------------------------------------------------


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="suspension",
        description="Reproduce van Vliet (1983): parameter sets, chapter runs, the book.",
    )
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    p_params = sub.add_parser("params", help="bundled parameter sets")
    psub = p_params.add_subparsers(dest="params_command", required=True, parser_class=_Parser)
    p_list = psub.add_parser("list", help="one set name a line")
    p_list.set_defaults(func=cmd_params_list)
    p_show = psub.add_parser("show", help="values, units and provenance of a set")
    p_show.add_argument("name", help="bundled set name or YAML file")
    p_show.add_argument("--json", action="store_true", help="print JSON")
    p_show.add_argument(
        "--set", action="append", default=[], metavar="KEY=VALUE", help="override a value (SI)"
    )
    p_show.set_defaults(func=cmd_params_show)

    p_run = sub.add_parser("run", help="rerun a chapter notebook with new parameters")
    p_run.add_argument("chapter", help="chapter key, e.g. ch2")
    p_run.add_argument(
        "-p", nargs=2, action="append", metavar=("KEY", "VALUE"), help="notebook parameter"
    )
    p_run.add_argument("--out", help="output folder (default runs/<chapter>-<timestamp>/)")
    p_run.set_defaults(func=cmd_run)

    p_book = sub.add_parser("book", help="execute the chapters and build the HTML book")
    p_book.add_argument(
        "--no-execute", action="store_true", help="build from the committed notebooks"
    )
    p_book.add_argument("--quiet", action="store_true")
    p_book.set_defaults(func=cmd_book)

    _register_more(sub)
    return parser


def _register_more(sub: Any) -> None:
    """Hook for chapter commands (simulate, damper, optimize, ...) added by later modules."""


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``suspension`` console script."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
        return int(args.func(args) or 0)
    except (UsageError, ParameterError, PipelineError) as exc:
        message = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        print(f"suspension: error: {message}", file=sys.stderr)
        return EXIT_USAGE
    except BrokenPipeError:  # output piped into `head`
        sys.stderr.close()
        return 0
    except KeyboardInterrupt:
        print("suspension: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
