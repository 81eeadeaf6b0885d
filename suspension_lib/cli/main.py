"""The ``suspension`` command: thin wrappers over the library's functions.

Every error a user can cause (an unknown key, a bad value, an unknown chapter) prints one
line on standard error and exits with status 2, with no traceback and nothing written.
"""

from __future__ import annotations

import argparse
import os
import sys
import warnings
from collections.abc import Sequence
from typing import Any

from suspension_lib.cli import params as params_commands
from suspension_lib.cli import run as run_commands
from suspension_lib.cli.common import (
    EXIT_FAILURE,
    EXIT_USAGE,
    RuntimeFailure,
    UsageError,
    _Parser,
)
from suspension_lib.params import ParameterError

# --- parser -----------------------------------------------------------------------------


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="suspension",
        description="Reproduce van Vliet (1983): parameter sets, chapter runs, the book.",
    )
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    params_commands.add_parser(sub)
    run_commands.add_parser(sub)
    _register_more(sub)
    return parser


def _register_more(sub: Any) -> None:
    """The chapter commands: simulate, optimize, sweep, stochastic, damper."""
    from suspension_lib.cli import damper as damper_commands
    from suspension_lib.cli import optimize as optimize_commands
    from suspension_lib.cli import simulate as simulate_commands
    from suspension_lib.cli import stochastic as stochastic_commands
    from suspension_lib.cli import sweep as sweep_commands

    simulate_commands.add_parser(sub)
    optimize_commands.add_parser(sub)
    sweep_commands.add_parser(sub)
    stochastic_commands.add_parser(sub)
    damper_commands.add_parser(sub)


def _if_loaded(module: str, name: str) -> tuple[type[BaseException], ...]:
    """The exception class ``module.name`` if that module is loaded, else nothing.

    The chapter pipeline's exceptions are caught without importing it (it loads pandas,
    0.5 s at start-up): a module that was never imported raised none of its exceptions.
    """
    loaded = sys.modules.get(module)
    return (getattr(loaded, name),) if loaded is not None else ()


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``suspension`` console script."""
    # Overflow and invalid-value warnings of NumPy would print multi-line notices; a result that
    # is not finite is reported as null with a warning of its own (common.strict).
    warnings.filterwarnings("ignore", category=RuntimeWarning)
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
        return int(args.func(args) or 0)
    except (
        UsageError,
        ParameterError,
        ValueError,
        *_if_loaded("suspension_lib.reproduction.pipeline", "PipelineError"),
    ) as exc:
        print(f"suspension: error: {_one_line(exc)}", file=sys.stderr)
        return EXIT_USAGE
    except (
        RuntimeFailure,
        *_if_loaded("suspension_lib.reproduction.runs", "ChapterFailed"),
    ) as exc:
        print(f"suspension: error: {_one_line(exc)}", file=sys.stderr)
        return EXIT_FAILURE
    except BrokenPipeError:  # output piped into `head`
        sys.stderr.close()
        return 0
    except KeyboardInterrupt:
        print("suspension: interrupted", file=sys.stderr)
        return 130
    except Exception as exc:  # a runtime failure: one line, exit 1 (SUSPENSION_DEBUG=1 re-raises)
        if os.environ.get("SUSPENSION_DEBUG"):
            raise
        print(f"suspension: error: {type(exc).__name__}: {_one_line(exc)}", file=sys.stderr)
        return EXIT_FAILURE


def _one_line(exc: BaseException) -> str:
    text = " ".join(line.strip() for line in str(exc).splitlines() if line.strip())
    return text or type(exc).__name__


if __name__ == "__main__":
    sys.exit(main())
