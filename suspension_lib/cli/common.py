"""What every command shares: the usage error (one line, exit 2), the parser, set loading,
and strict output (no NaN or Infinity; warnings on stderr and in the JSON)."""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Sequence
from typing import Any, NoReturn

from suspension_lib import params

EXIT_USAGE = 2
"""Exit status of a user error (bad input): one line on stderr, nothing written."""
EXIT_FAILURE = 1
"""Exit status of a runtime failure (a chapter's cell raised, a lost scheduler, a result
that did not converge, ...)."""


class UsageError(Exception):
    """A user error: one line, exit status 2."""


class RuntimeFailure(Exception):
    """A failure at run time that is not the user's input: one line, exit status 1."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:  # one line, no usage dump
        if message.endswith("expected one argument"):
            option = message.split()[1].rstrip(":") if message.startswith("argument ") else ""
            message += (
                f" (a value that starts with '-' is written {option}=VALUE, e.g. {option}=-1:2:3)"
                if option.startswith("--")
                else ""
            )
        raise UsageError(message)


def _fail(message: str) -> NoReturn:
    raise UsageError(message)


def _load_set(name: str, assignments: Sequence[str] = ()) -> params.ParameterSet:
    pset = params.load(name)
    changes = params.parse_assignments(list(assignments))
    return pset.with_values(changes, reason="--set on the command line") if changes else pset


def load_set_checked(
    name: str, assignments: Sequence[str] = ()
) -> tuple[params.ParameterSet, list[str]]:
    """A parameter set with ``--set`` applied, and its plausibility warnings."""
    from suspension_lib.params.limits import plausibility_warnings

    pset = _load_set(name, assignments)
    return pset, list(plausibility_warnings(pset.system))


def _progress() -> bool:
    return sys.stderr.isatty()


def add_set_arguments(p: argparse.ArgumentParser, name_help: str = "bundled set or YAML file"):
    """The arguments every set-based command takes: NAME|FILE, ``--set``, ``--json``."""
    p.add_argument("name", metavar="NAME|FILE", help=name_help)
    p.add_argument(
        "--set", action="append", default=[], metavar="KEY=VALUE", help="override a value (SI)"
    )
    p.add_argument("--json", action="store_true", help="print JSON")


def add_model_argument(p: argparse.ArgumentParser, choices: Sequence[str] | None = None) -> None:
    """``--model listing|physical|physical-2dof`` (default the listing's model)."""
    from suspension_lib.model import MODELS

    p.add_argument(
        "--model",
        choices=tuple(choices or MODELS),
        default="listing",
        help="listing (the thesis's, default), physical (gravity, sag, travel stops, "
        "stick-slip) or physical-2dof (with the unsprung mass on the tyre)",
    )


def strict(value: Any, warnings: list[str], path: str = "") -> Any:
    """``value`` with every NaN or Infinity replaced by ``None`` and a warning naming it."""
    if isinstance(value, float) and not math.isfinite(value):
        warnings.append(f"{path or 'value'}: not finite ({value}); reported as null")
        return None
    if isinstance(value, dict):
        return {k: strict(v, warnings, f"{path}.{k}" if path else str(k)) for k, v in value.items()}
    if isinstance(value, list | tuple):
        bad = [i for i, v in enumerate(value) if isinstance(v, float) and not math.isfinite(v)]
        if bad and all(not isinstance(v, list | dict) for v in value):
            warnings.append(f"{path}: {len(bad)} value(s) not finite; reported as null")
            return [None if i in set(bad) else v for i, v in enumerate(value)]
        return [strict(v, warnings, f"{path}[{i}]") for i, v in enumerate(value)]
    return value


def emit(out: dict[str, Any], as_json: bool, warnings: Sequence[str] = ()) -> None:
    """Print a command's result: strict JSON (``warnings`` included) or ``key: value`` lines.

    Every warning also goes to standard error as ``suspension: warning: ...``.
    """
    notes = list(warnings)
    clean = strict(out, notes)
    for note in notes:
        print(f"suspension: warning: {note}", file=sys.stderr)
    if as_json:
        print(json.dumps({**clean, "warnings": notes}, allow_nan=False))
        return
    for key, value in clean.items():
        if isinstance(value, list | dict):
            value = json.dumps(value, allow_nan=False)
        elif isinstance(value, float):
            value = f"{value:.6g}"
        print(f"{key}: {value}")
