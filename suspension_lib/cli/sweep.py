"""The ``suspension sweep`` command: objective landscapes over a grid of designs.

::

    suspension sweep NAME|FILE --objective NAME --vary KEY=LO:HI:N [--vary ...]
                     [--workers N | --scheduler ADDRESS] --out PATH [--resume]
                     [--option KEY=VALUE ...] [--max-cases N]
                     [--model listing|physical|physical-2dof]

``--model`` is the objective's ``model`` option (``--option model=...``): the frequency, time
and stochastic objectives take it (:mod:`suspension_lib.design.objectives`); the listing's
model is the default.

Thin wrapper over :func:`suspension_lib.sweep.run_sweep`, with the objective looked up by
name in :mod:`suspension_lib.cli.objectives`. Exit statuses:

* 2, one line, nothing written: bad input (:class:`~suspension_lib.params.ParameterError`
  or the CLI's ``UsageError``), checked before any work: the varies, a grid of more than
  ``--max-cases`` designs (default :data:`~suspension_lib.params.limits.MAX_CASES`), an
  ``--out`` that is a folder or cannot be written, an existing file with rows (without
  ``--resume``) or whose rows belong to another sweep, ``--option`` values that the
  objective rejects at the set's own design;
* 1, one line: a runtime failure (no scheduler at ``--scheduler``, a scheduler lost during
  the sweep: the finished rows are kept for ``--resume``), or a sweep in which every design
  failed;
* 0: the sweep finished (some designs may have failed: they are listed).

A tqdm bar shows the progress when standard error is a terminal. Heavy imports (Dask,
pandas) happen only when a sweep runs, so registering the command costs nothing.
"""

from __future__ import annotations

import argparse
import json
import logging
from typing import Any

from suspension_lib.cli.common import RuntimeFailure, UsageError, _progress, add_model_argument
from suspension_lib.params import ParameterError


def _usage_error(message: str) -> Exception:
    return UsageError(message)


def _parse_options(items: list[str]) -> dict[str, Any]:
    """``KEY=VALUE`` objective options; VALUE is read as JSON when it parses, else a string."""
    out: dict[str, Any] = {}
    for item in items:
        key, sep, text = item.partition("=")
        key = key.strip()
        if not sep or not key.isidentifier():
            raise ParameterError(f"{item}: --option needs KEY=VALUE with KEY a Python name")
        try:
            out[key] = json.loads(text)
        except json.JSONDecodeError:
            out[key] = text
    return out


def cmd_sweep(args: argparse.Namespace) -> int:
    """Run (or resume) a sweep and print where its results are."""
    from suspension_lib.cli import objectives

    if args.list_objectives:
        for name, description in objectives.available_objectives().items():
            print(f"{name}: {description}" if description else name)
        return 0
    missing = [
        flag
        for flag, value in (
            ("NAME|FILE", args.name),
            ("--objective", args.objective),
            ("--vary", args.vary),
            ("--out", args.out),
        )
        if not value
    ]
    if missing:
        raise _usage_error(f"the following arguments are required: {', '.join(missing)}")

    from suspension_lib import params

    pset = params.load(args.name)
    changes = params.parse_assignments(list(args.set))
    if changes:
        pset = pset.with_values(changes, reason="--set on the command line")
    from suspension_lib.sweep import ExecutionError

    # A lost scheduler is the one line of the RuntimeFailure below, not a logged traceback
    # (which the client's event loop may print after the sweep returns: the level stays up
    # when the scheduler is lost). Importing distributed configures its loggers: first.
    client_log = logging.getLogger("distributed.client")
    level = client_log.level
    if args.workers != 0:
        import distributed  # noqa: F401

        client_log.setLevel(logging.CRITICAL)
    options = _parse_options(args.option)
    if args.model != "listing":
        if "model" in options and options["model"] != args.model:
            raise _usage_error(f"--model {args.model} and --option model={options['model']} differ")
        options["model"] = args.model
    try:
        result = objectives.run_named_sweep(
            pset,
            args.objective,
            args.vary,
            args.out,
            workers=args.workers,
            scheduler=args.scheduler,
            resume=args.resume,
            retries=args.retries,
            progress=_progress(),
            batch_size=args.batch_size,
            options=options,
            max_cases=args.max_cases,
            check_options=True,
        )
    except ExecutionError as exc:  # no scheduler, or it went away: the finished rows are kept
        level = logging.CRITICAL
        raise RuntimeFailure(str(exc)) from None
    finally:
        client_log.setLevel(level)
    ok = len(result.frame) - result.failed
    print(
        f"results: {result.path} ({len(result.frame)} designs: {ok} ok, {result.failed} failed; "
        f"computed {result.computed}, reused {result.skipped}; {result.seconds:.1f} s)"
    )
    print(f"meta: {result.meta_path}")
    failed = result.frame[result.frame["status"] != "ok"]
    for _, row in failed.head(5).iterrows():
        design = ", ".join(f"{k}={row[k]:.6g}" for k, _ in result.varies)
        print(f"failed: design {row['design_id']} ({design}): {row['error']}")
    if len(failed) > 5:
        print(f"failed: ... and {len(failed) - 5} more (see the error column)")
    if len(result.frame) and result.failed == len(result.frame):
        first = failed["error"].iloc[0]
        raise RuntimeFailure(
            f"every design failed ({result.failed} of {len(result.frame)}; the first: {first})"
        )
    return 0


def _nonnegative_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be an integer >= 0 (got {text!r})") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be an integer >= 0 (got {value})")
    return value


def _positive_int(text: str) -> int:
    value = _nonnegative_int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be an integer >= 1 (got {value})")
    return value


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register ``sweep`` on the ``suspension`` command's subparsers.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        The object returned by ``add_subparsers`` (its ``parser_class`` raises on errors).

    Returns
    -------
    argparse.ArgumentParser
        The ``sweep`` parser.
    """
    from suspension_lib.params.limits import MAX_CASES

    p = subparsers.add_parser(
        "sweep",
        help="objective landscapes over a grid of designs (Dask; resumable)",
        description=(
            "Evaluate an objective at every design of a grid and stream one row per design "
            "into a CSV file. KEY is a design factor (k, V0, Fseal, T, Thyd: multiplies the "
            "set's value) or a parameter key (absolute SI value). Without --workers or "
            "--scheduler a local Dask cluster with one worker per core runs the designs; "
            "--workers 0 runs them in this process."
        ),
    )
    p.add_argument("name", nargs="?", metavar="NAME|FILE", help="bundled set name or YAML file")
    p.add_argument(
        "--objective",
        metavar="NAME",
        help="registered objective, e.g. frequency, time, stochastic, static "
        "(list them with --list-objectives)",
    )
    p.add_argument(
        "--vary",
        action="append",
        default=[],
        metavar="KEY=LO:HI:N",
        help="a varied key: N values from LO to HI (or KEY=V1,V2,...); repeat for a grid, "
        "the first varies slowest",
    )
    where = p.add_mutually_exclusive_group()
    where.add_argument(
        "--workers",
        type=_nonnegative_int,
        metavar="N",
        help="local Dask workers (default: one per core); 0 runs in-process without Dask",
    )
    where.add_argument(
        "--scheduler", metavar="ADDRESS", help="an existing Dask scheduler, tcp://HOST:PORT"
    )
    p.add_argument("--out", metavar="PATH", help="results file (CSV); sidecar PATH.meta.json")
    p.add_argument(
        "--resume", action="store_true", help="continue PATH: compute only the missing designs"
    )
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="override (SI)")
    p.add_argument(
        "--option",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="objective option (VALUE read as JSON when possible)",
    )
    p.add_argument(
        "--retries", type=_nonnegative_int, default=2, metavar="N", help="retries (default 2)"
    )
    p.add_argument(
        "--batch-size",
        type=_positive_int,
        metavar="N",
        help="designs per Dask task (default: adaptive, about 0.25 s of work per task)",
    )
    p.add_argument(
        "--max-cases",
        type=_positive_int,
        default=MAX_CASES,
        metavar="N",
        help=f"largest grid run, designs and values of one key (default {MAX_CASES})",
    )
    add_model_argument(p)
    p.add_argument("--list-objectives", action="store_true", help="print the registered objectives")
    p.set_defaults(func=cmd_sweep)
    return p
