"""Set-up of ``make test``: one pytest run of the unit tests, the doctests and nbval.

Scheduling (issue #15): ``pytest -n 2 --dist loadgroup --no-loadscope-reorder`` runs the
work units on two xdist workers, longest first (:data:`LONGEST_FIRST`), so that no long unit
starts last while the other worker idles. A unit is one file (its module fixtures are built
once; a notebook's cells share one kernel, in order), the Dask files together, or one test
of :data:`ONE_UNIT_PER_TEST`.

Kernels: every kernel a test process starts is forked from a process that has imported the
chapters' modules (:func:`_start_kernel_zygote`, ``tests/support/kernel_fork.py``). nbval's
kernels are started over Unix-domain sockets, as the pipeline's
(:mod:`suspension_lib.reproduction.kernels`, which says why: over TCP a kernel can lose one of
its ports to the Dask tests on the other worker and die before it answers).

Doctests: only the package's modules are collected: the bundled notebooks and data are not Python
sources, and ``cli/__main__.py`` would run the command line on import. Figures use the
non-interactive Agg backend. Every doctest sees ``np`` (NumPy), runs in a temporary folder
and writes chapter results there (never into ``book/``).
"""

from __future__ import annotations

import contextlib
import gc
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

collect_ignore = [
    "suspension_lib/notebooks",
    "suspension_lib/data",
    "suspension_lib/cli/__main__.py",
]


def pytest_unconfigure(config):
    """Freeze the objects still alive out of the cyclic collector before this test process
    (the controller or an xdist worker) exits, as the ``suspension`` command does
    (``cli.main.console_main``): the collections of the interpreter's shutdown would traverse
    everything the tests loaded, for nothing (0.5-1 s a process, two runs each). Cleanups
    registered with the config still run."""
    gc.freeze()


def _start_kernel_zygote(config) -> None:
    """Chapter kernels forked from a process that has imported the chapters' modules
    (``tests/support/kernel_fork.py``, which says how and why), one such process per process
    that runs tests: an xdist worker, or pytest without xdist. Its kernelspec ``python3``
    goes first on ``JUPYTER_PATH`` for this process and those it starts; both are set before
    the zygote starts, so that its environment is the kernels'. Kernels started before it is
    ready, and kernels with another environment, start as without it."""
    if os.environ.get("SUSPENSION_TEST_KERNEL_FORK") == "0":
        return
    if config.pluginmanager.hasplugin("dsession"):  # the xdist controller runs no test
        return
    support = Path(__file__).parent / "tests" / "support"
    sys.path.insert(0, str(support))
    try:
        import kernel_fork
    finally:
        sys.path.remove(str(support))
    folder = tempfile.mkdtemp(prefix="suspension-kernels-")
    path = os.path.join(folder, "zygote.sock")
    previous = {k: os.environ.get(k) for k in ("JUPYTER_PATH", kernel_fork.SOCKET_ENV)}
    os.environ["JUPYTER_PATH"] = os.pathsep.join(
        filter(None, [kernel_fork.install_kernelspec(folder), previous["JUPYTER_PATH"]])
    )
    os.environ[kernel_fork.SOCKET_ENV] = path
    zygote = subprocess.Popen(
        [sys.executable, "-Xfrozen_modules=off", kernel_fork.__file__, "serve", path],
        stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
    )  # fmt: skip

    def stop():
        zygote.kill()
        zygote.wait()
        shutil.rmtree(folder, ignore_errors=True)
        for key, value in previous.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = value

    config.add_cleanup(stop)


def pytest_configure(config):
    """nbval's kernels over Unix-domain sockets, as the pipeline's
    (:mod:`suspension_lib.reproduction.kernels`). nbval already stops them as the pipeline
    does (killed once the notebook has run: ``RunningKernel.stop`` calls
    ``shutdown_kernel(now=True)``).

    nbval builds each kernel's ``KernelManager`` itself, with no configuration to pass, so
    the name its ``start_new_kernel`` looks up is replaced, for this process, by one that
    adds the socket settings of one more kernel. The sockets' folder goes at the end.
    """
    _start_kernel_zygote(config)
    try:
        import nbval.kernel
    except ImportError:
        return
    from suspension_lib.reproduction.kernels import kernel_sockets

    stack = contextlib.ExitStack()
    next_kernel = stack.enter_context(kernel_sockets())
    config.add_cleanup(stack.close)
    manager = nbval.kernel.KernelManager

    def kernel_manager(**kwargs):
        return manager(**next_kernel(), **kwargs)

    nbval.kernel.KernelManager = kernel_manager
    config.add_cleanup(lambda: setattr(nbval.kernel, "KernelManager", manager))


@pytest.fixture(autouse=True)
def _doctest_setup(request):
    if type(request.node).__name__ != "DoctestItem":
        yield
        return
    import matplotlib
    import numpy as np

    # Set here, not through MPLBACKEND: the environment would reach the notebook kernels of
    # other tests (nbval, papermill) and replace their inline backend.
    matplotlib.use("Agg")
    request.getfixturevalue("doctest_namespace")["np"] = np
    tmp_path = request.getfixturevalue("tmp_path")
    monkeypatch = request.getfixturevalue("monkeypatch")
    monkeypatch.setenv("SUSPENSION_RESULTS_DIR", str(tmp_path / "results"))
    monkeypatch.chdir(tmp_path)
    yield
    if "matplotlib.pyplot" in sys.modules:
        sys.modules["matplotlib.pyplot"].close("all")


#: Test files that start Dask clusters: they share one xdist worker, so two clusters never
#: compete for the two cores at once (a worker missing its heartbeat under load fails a test).
DASK_TEST_FILES = {"test_sweep", "test_sweep_trust"}


@pytest.fixture(autouse=True)
def _environment_kept(request):
    """The environment of the test process as it was before each Dask test: Dask's nanny
    writes its workers' variables (``OMP_NUM_THREADS=1``, ``MKL_NUM_THREADS``,
    ``OPENBLAS_NUM_THREADS``, ``MALLOC_TRIM_THRESHOLD_``, ``PYTHONHASHSEED``,
    ``__DASK_PARENT_PID``) into the environment of the process that starts it, and every
    process a later test starts there (the chapter kernels) would inherit them."""
    if Path(request.node.path).stem not in DASK_TEST_FILES:
        yield
        return
    saved = dict(os.environ)
    yield
    os.environ.clear()
    os.environ.update(saved)


#: Files whose tests are independent chapter runs: each test is a unit of its own.
ONE_UNIT_PER_TEST = {"test_chapters_user_set"}

#: The longest work units, longest first, as measured on the 2-core machine with a warm numba
#: cache (one worker's seconds, 2026-12-24, benchmarks/bench_tests.py): the three heavy
#: chapters under nbval (ch6 70, ch8 36, ch7 18), the wheel (17), test_runs (15), the Dask
#: group (22), the user-set run of ch7 (14), test_cli (11), the user-set runs of ch8 and ch6
#: (10, 9), ch3 under nbval and its user-set run (6 each). The browser tests build the
#: book's HTML first (a few seconds when little changed, 35 s from nothing, as in a fresh
#: clone; 14 s of browser tests after it): they go early, so that a fresh clone's long build
#: never starts last. A unit not named here follows them, in collection order. A wrong order
#: costs time, never a result.
LONGEST_FIRST = (
    "ch6_optimization.ipynb",
    "ch8_physical.ipynb",
    "ch7_stochastic.ipynb",
    "test_runs",
    "test_wheel",
    "test_browser",
    "dask",
    "test_chapters_user_set[ch7]",
    "ch3_dampers.ipynb",
    "test_cli",
    "test_chapters_user_set[ch8]",
    "test_dampers_physical",
    "test_chapters_user_set[ch6]",
    "test_chapters_user_set[ch3]",
)


def _unit(item: pytest.Item) -> str:
    """The xdist group (work unit) of a collected item."""
    path = Path(item.path)
    if path.suffix == ".ipynb":
        return path.name
    if path.stem in DASK_TEST_FILES:
        return "dask"
    if path.stem in ONE_UNIT_PER_TEST:
        callspec = getattr(item, "callspec", None)
        return f"{path.stem}[{callspec.id}]" if callspec is not None else item.name
    if path.name.startswith("test_"):
        return path.stem
    return str(path.relative_to(Path(__file__).parent).with_suffix(""))


def pytest_collection_modifyitems(config, items):
    """One xdist group per work unit, the units of :data:`LONGEST_FIRST` moved to the front
    (a stable sort: the items of a unit keep their order)."""
    rank = {unit: k for k, unit in enumerate(LONGEST_FIRST)}
    units = {}
    for item in items:
        marker = item.get_closest_marker("xdist_group")
        unit = marker.args[0] if marker is not None and marker.args else _unit(item)
        if marker is None:
            item.add_marker(pytest.mark.xdist_group(unit))
        units[item.nodeid] = unit
    items.sort(key=lambda item: rank.get(units[item.nodeid], len(rank)))
