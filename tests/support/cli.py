"""The ``suspension`` command run in the test process (:func:`main`), with the result a
subprocess would give.

The console script (``cli.main.console_main``) only calls :func:`main` and exits with its
status, so a check of exit status and output that needs no fresh interpreter runs here: about
0.3-0.7 s of process time less a case (an interpreter's start and the command's imports).
What only a fresh interpreter shows (the console's own exit, what the command imports, its
start-up) is checked by the tests that start ``python -m suspension_lib.cli.main``.
"""

from __future__ import annotations

import os
import subprocess
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from suspension_lib.cli.main import main


@contextmanager
def _within(cwd: Path, environ: dict[str, str]) -> Iterator[None]:
    before_cwd, before_env = os.getcwd(), dict(os.environ)
    os.chdir(cwd)
    os.environ.clear()
    os.environ.update(environ)
    try:
        yield
    finally:
        os.chdir(before_cwd)
        os.environ.clear()
        os.environ.update(before_env)


def run_main(capfd, *args: str, cwd: Path, drop_env: tuple[str, ...] = ()):
    """``suspension ARGS`` in folder ``cwd`` without the variables ``drop_env``, as a
    :class:`subprocess.CompletedProcess` (what :func:`main` printed on the file descriptors
    1 and 2, and its status)."""
    capfd.readouterr()
    environ = {k: v for k, v in os.environ.items() if k not in drop_env}
    with _within(cwd, environ):
        code = main(list(args))
    out = capfd.readouterr()
    return subprocess.CompletedProcess(["suspension", *args], code, out.out, out.err)
