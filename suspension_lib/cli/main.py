"""The ``suspension`` command: thin wrappers over the library's functions.

Every error a user can cause (an unknown key, a bad value, an unknown chapter) prints one
line on standard error and exits with status 2, with no traceback and nothing written.
"""

from __future__ import annotations

import argparse
import gc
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


ENGINE_COMMANDS: frozenset[str] = frozenset(
    {"simulate", "optimize", "sweep", "stochastic", "damper"}
)
"""The commands that load the compiled engine (numba)."""

#: Modules numba probes for while it is imported and initialized and the command never uses:
#: SciPy's BLAS (``numba.np.arraymath``, loaded with numba's CPU target, imports
#: ``scipy.linalg.cython_blas`` to pick the BLAS inner product of ``np.correlate``/
#: ``np.convolve`` in compiled code, which the engine has none of; SciPy then pulls in
#: numpy.f2py, unittest and charset_normalizer) and coverage.py (``numba.misc.
#: coverage_support``, for line reports under a running coverage).
NUMBA_PROBES: tuple[str, ...] = ("scipy", "coverage")


def _import_numba_lean() -> None:
    """Import numba and initialize its CPU target with :data:`NUMBA_PROBES` hidden
    (start-up, issue #15).

    A hidden module is ``None`` in ``sys.modules`` while numba is imported and its target
    context loads its registries (what the first call of a compiled function does anyway),
    so its probe fails as if the package were not installed; afterwards the entry is
    removed, and later imports (chapter 7's SciPy) work as usual. numba's scan of the
    installed packages for third-party ``numba_extensions`` entry points (importlib.metadata,
    which the command never needs) is marked done, and compiled code is loaded from numba's
    cache without its lowering registries (:func:`_load_cached_code_without_registries`).
    Only the command line does this; the library imports numba normally. The cyclic garbage
    collector is paused meanwhile: the objects numba creates live as long as the process,
    and collecting while they are made only traverses them again and again.
    """
    if "numba" in sys.modules:
        return
    hidden = [name for name in NUMBA_PROBES if name not in sys.modules]
    for name in hidden:
        sys.modules[name] = None  # type: ignore[assignment]
    collecting = gc.isenabled()
    gc.disable()
    try:
        from numba.core import entrypoints

        entrypoints._already_initialized = True
        _load_cached_code_without_registries()
    finally:
        for name in hidden:
            if sys.modules.get(name, 0) is None:
                del sys.modules[name]
        if collecting:
            gc.enable()


def _load_cached_code_without_registries() -> None:
    """Load compiled functions from numba's cache without first loading what compiling needs.

    numba's ``Cache.load_overload`` refreshes the CPU target before it loads a cached
    function: it imports and installs every lowering registry (linalg, random, typed
    containers, datetime, ...: about 250 registries, 0.15-0.25 s of process time, issue #15),
    which only compiling uses. Loading cached code needs the NRT (the compiled code calls
    its memory functions; ``rtsys.initialize`` is what the refresh does first) and the cached
    library itself. This replaces the method for the process with one that initializes the
    NRT and loads. A cache miss still compiles as usual: numba's compiler refreshes both
    contexts itself before it compiles (``numba.core.compiler``), so the registries are
    loaded then. With a numba whose cache lacks the private methods this relies on, nothing
    is replaced and the usual refresh runs (same results, slower start).
    """
    from numba.core import caching
    from numba.core.runtime import rtsys

    cache = caching.Cache
    if not all(hasattr(cache, m) for m in ("_load_overload", "_guard_against_spurious_io_errors")):
        from numba.core.registry import cpu_target

        cpu_target.target_context.refresh()
        return

    def load_overload(self: Any, sig: Any, target_context: Any) -> Any:
        rtsys.initialize(target_context)
        with self._guard_against_spurious_io_errors():
            return self._load_overload(sig, target_context)
        return None  # the guard swallowed an I/O error: compile instead

    cache.load_overload = load_overload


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
        if args.command in ENGINE_COMMANDS:
            _import_numba_lean()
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


def console_main() -> None:
    """The ``suspension`` console script: :func:`main`, then exit with its status.

    Before the interpreter exits, the objects still alive are frozen out of the cyclic garbage
    collector (:func:`gc.freeze`): its collections at exit would otherwise traverse numba's
    compiled-code objects, about 0.25 s of process time after a one-point ``simulate``
    (issue #15). Nothing else changes: output is flushed and ``atexit`` handlers run as usual.
    Tests call :func:`main`, which freezes nothing.
    """
    status = main()
    gc.freeze()
    sys.exit(status)


if __name__ == "__main__":
    console_main()
