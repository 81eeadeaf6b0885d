"""The ``suspension`` command run in the test process (:func:`main`), with the result a
subprocess would give.

The console script (``cli.main.console_main``) only calls :func:`main` and exits with its
status, so a check of exit status and output that needs no fresh interpreter runs here: about
0.3-0.7 s of process time less a case (an interpreter's start and the command's imports).
What only a fresh interpreter shows (the console's own exit, what the command imports, its
start-up) is checked by the tests that start ``python -m suspension_lib.cli.main``.
"""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest

from suspension_lib.cli.main import main


def run_main(
    capfd: pytest.CaptureFixture,
    monkeypatch: pytest.MonkeyPatch,
    *args: str,
    cwd: Path,
    drop_env: tuple[str, ...] = (),
) -> subprocess.CompletedProcess:
    """``suspension ARGS`` in folder ``cwd`` without the variables ``drop_env`` (for the
    rest of the test, through ``monkeypatch``), as a :class:`subprocess.CompletedProcess`
    (what :func:`main` printed on the file descriptors 1 and 2, and its status)."""
    monkeypatch.chdir(cwd)
    for name in drop_env:
        monkeypatch.delenv(name, raising=False)
    capfd.readouterr()
    code = main(list(args))
    out = capfd.readouterr()
    return subprocess.CompletedProcess(["suspension", *args], code, out.out, out.err)
