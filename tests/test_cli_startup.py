"""The command's start-up (issue #15 item 2): what it loads, and that loading less loses nothing.

Timing is in ``benchmarks/bench_startup.py``; these tests check the mechanisms, in fresh
interpreters (a test process has numba and SciPy loaded already).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest


def _python(code: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        timeout=300,
        env={**os.environ, **(env or {})},
        check=False,
    )


def test_parser_and_params_commands_load_no_compiled_code() -> None:
    proc = _python(
        "import sys, io, contextlib\n"
        "from suspension_lib.cli.main import main\n"
        "with contextlib.redirect_stdout(io.StringIO()):\n"
        "    status = main(['params', 'list'])\n"
        "print(status, sorted(m for m in ('numba', 'scipy', 'llvmlite') if m in sys.modules))\n"
    )
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split() == ["0", "[]"]


def test_lean_numba_import_hides_nothing_afterwards() -> None:
    """numba is loaded with SciPy hidden from its probes; afterwards SciPy imports as usual and
    a compiled function that needs nothing of SciPy runs."""
    proc = _python(
        "import sys\n"
        "from suspension_lib.cli.main import _import_numba_lean, NUMBA_PROBES\n"
        "_import_numba_lean()\n"
        "assert 'numba' in sys.modules\n"
        "assert all(sys.modules.get(m, 0) is not None for m in NUMBA_PROBES), 'left hidden'\n"
        "import gc; assert gc.isenabled()\n"
        "import scipy.linalg, numba, numpy as np\n"
        "f = numba.njit(lambda x: np.sum(x * x))\n"
        "print(f(np.arange(4.0)), scipy.linalg.solve([[2.0]], [4.0])[0])\n"
    )
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split() == ["14.0", "2.0"]


def test_cached_code_loads_without_numba_lowering_registries() -> None:
    """A steady-state point through the command loads the engine from numba's cache without
    the registries only compiling needs, gives the library's value to the bit, and a function
    compiled afterwards in the same process still works (the compiler loads them itself)."""
    code = (
        "import sys, io, json, contextlib\n"
        "from suspension_lib.cli.main import main\n"
        "out = io.StringIO()\n"
        "argv = ['simulate', 'steady-state', 'optf', '--amplitude-mm', '12.7',\n"
        "        '--frequency-hz', '1.5', '--json']\n"
        "with contextlib.redirect_stdout(out):\n"
        "    status = main(argv)\n"
        "loaded = sorted(m for m in ('numba.np.linalg', 'numba.typed.typeddict',\n"
        "                            'numba.np.random.generator_methods') if m in sys.modules)\n"
        "from suspension_lib import params\n"
        "from suspension_lib.model.harmonic import steady_state\n"
        "r = steady_state(params.load('optf').system, 0.0127, 1.5)\n"
        "same = json.loads(out.getvalue())['transmissibility'] == r.transmissibility\n"
        "import numba, numpy as np\n"
        "f = numba.njit(lambda x: np.linalg.norm(x))\n"
        "print(status, loaded, same, f(np.array([3.0, 4.0])))\n"
    )
    warm = "import io, contextlib\nfrom suspension_lib.cli.main import main\n"
    warm += "with contextlib.redirect_stdout(io.StringIO()):\n"
    warm += "    main(['simulate', 'steady-state', 'optf', '--amplitude-mm', '12.7'])\n"
    _python(warm)  # a cold cache compiles here (and loads the registries for it)
    proc = _python(code)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split() == ["0", "[]", "True", "5.0"]


def test_openblas_setting_does_not_leak_into_child_processes() -> None:
    proc = _python("import os, suspension_lib.cli\nprint(os.environ.get('OPENBLAS_NUM_THREADS'))")
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == str(os.environ.get("OPENBLAS_NUM_THREADS"))


@pytest.mark.parametrize(
    ("argv", "status"),
    [
        (
            [
                "simulate",
                "steady-state",
                "optf",
                "--amplitude-mm",
                "12.7",
                "--frequency-hz",
                "1.5",
                "--json",
            ],
            0,
        ),
        (["simulate", "steady-state", "nosuchset", "--amplitude-mm", "12.7"], 2),
    ],
)
def test_console_script_exit_status_and_output(argv: list[str], status: int) -> None:
    """``python -m suspension_lib.cli`` (the console script's function) exits with main's
    status and flushes its whole output before exit."""
    proc = subprocess.run(
        [sys.executable, "-m", "suspension_lib.cli", *argv],
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert proc.returncode == status, proc.stderr
    if status == 0:
        doc = json.loads(proc.stdout)
        assert doc["converged"] is True and doc["transmissibility"] > 1.0
    else:
        assert proc.stderr.startswith("suspension: error:")
        assert len(proc.stderr.strip().splitlines()) == 1
