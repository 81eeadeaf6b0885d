"""The test session's forked chapter kernels (``tests/support/kernel_fork.py``) show a chapter
what an ordinary kernel shows it."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import nbclient
import nbformat
import pytest
from support import kernel_fork

from suspension_lib.reproduction.kernels import kernel_config

#: A chapter's imports, then what they and the kernel set that a cell can see.
PROBE = """
import json, os, sys, warnings
preloaded = "pandas" in sys.modules
import matplotlib, matplotlib.pyplot as plt, numpy as np, pandas as pd
from suspension_lib import design, params, plotting
from suspension_lib.dampers import experiments
from suspension_lib.stochastic import montecarlo
from pandas._config import config as pd_config
fig, ax = plt.subplots()
plt.close(fig)
state = {
    "pandas": sorted((k, repr(pd.get_option(k))) for k in pd_config._registered_options),
    "rcParams": sorted((k, repr(v)) for k, v in matplotlib.rcParams.items()),
    "backend": matplotlib.get_backend(),
    "numpy": repr(sorted(np.get_printoptions().items())),
    "warnings": [[f[0], f[1] and f[1].pattern, f[2].__qualname__, f[3], f[4]]
                 for f in warnings.filters],
    "path": sys.path,
    "argv0": sys.argv[0],
    "cwd": os.getcwd(),
    "env": sorted(os.environ.items()),
    "main": sorted(k for k in vars(sys.modules["__main__"]) if not k.startswith("_")),
}
print(json.dumps({"preloaded": preloaded, "state": state}))
"""


#: A chapter's first engine call, and whether the engine's code was there before it.
ENGINE_PROBE = """
import json
from suspension_lib.model import _engine, harmonic
from suspension_lib.params import ParameterSet
loaded = len(_engine.harmonic_grid.overloads)
s = harmonic.surface(ParameterSet.load("optf").system, [0.0127, 0.05], [1.5, 4.0])
print(json.dumps({"loaded": loaded, "tr": s.transmissibility.tolist()}))
"""


def _probe(folder) -> tuple[dict, dict]:
    """What :data:`PROBE` and then :data:`ENGINE_PROBE` print, in one kernel."""
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(PROBE), nbformat.v4.new_code_cell(ENGINE_PROBE)]
    nbclient.NotebookClient(
        nb, kernel_name="python3", timeout=120, config=kernel_config(),
        resources={"metadata": {"path": str(folder)}},
    ).execute()  # fmt: skip
    printed = []
    for cell in nb.cells:
        text = "".join(o["text"] for o in cell.outputs if o.get("name") == "stdout")
        printed.append(json.loads(text.strip().splitlines()[-1]))
    return printed[0], printed[1]


@pytest.fixture
def zygote(tmp_path, monkeypatch):
    """A zygote of this test's own (the session's may refuse: its environment is the one of
    its start), with its kernelspec first on JUPYTER_PATH."""
    path = str(tmp_path / "zygote.sock")
    kernels = tmp_path / "jupyter"
    monkeypatch.setenv(
        "JUPYTER_PATH",
        os.pathsep.join(filter(None, [kernel_fork.install_kernelspec(str(kernels)),
                                      os.environ.get("JUPYTER_PATH")])),
    )  # fmt: skip
    monkeypatch.setenv(kernel_fork.SOCKET_ENV, path)
    monkeypatch.delenv("SUSPENSION_TEST_KERNEL_FORK", raising=False)
    monkeypatch.setenv("NUMBA_THREADING_LAYER", "workqueue")  # as make test: fork-safe
    process = subprocess.Popen(
        [sys.executable, "-Xfrozen_modules=off", kernel_fork.__file__, "serve", path],
        stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, text=True,
    )  # fmt: skip
    # Ready once it has imported (a launcher would otherwise wait READY_TIMEOUT_S at most,
    # then start an ordinary kernel, on a loaded machine).
    assert process.stdout.readline().strip() == "ready"
    yield process
    process.kill()
    process.wait()


def test_a_forked_kernel_shows_a_chapter_what_an_ordinary_one_does(zygote, tmp_path, monkeypatch):
    """The same options, settings, paths and environment; and the engine's compiled code,
    which the zygote has loaded from numba's cache (the threading layer survives the fork), is
    there before a chapter's first engine call, which computes what an ordinary kernel (which
    loads the code itself) and this process compute, to the bit."""
    from suspension_lib.model import harmonic
    from suspension_lib.params import ParameterSet

    forked, forked_engine = _probe(tmp_path)
    monkeypatch.setenv("SUSPENSION_TEST_KERNEL_FORK", "0")
    ordinary, ordinary_engine = _probe(tmp_path)
    here = harmonic.surface(ParameterSet.load("optf").system, [0.0127, 0.05], [1.5, 4.0])
    assert forked_engine["loaded"] > 0 and ordinary_engine["loaded"] == 0
    assert forked_engine["tr"] == ordinary_engine["tr"] == here.transmissibility.tolist()
    assert forked["preloaded"] and not ordinary["preloaded"]
    ordinary["state"]["env"] = [
        kv for kv in ordinary["state"]["env"] if kv[0] != "SUSPENSION_TEST_KERNEL_FORK"
    ]
    # The warnings filters: the same, in the same order within each category (the imports'
    # filters go before ipykernel's own in a forked kernel, after them in an ordinary one;
    # only filters that can match the same warning compete).
    filters = {name: [json.loads(json.dumps(f)) for f in kernel["state"].pop("warnings")]
               for name, kernel in (("forked", forked), ("ordinary", ordinary))}  # fmt: skip
    assert sorted(map(repr, filters["forked"])) == sorted(map(repr, filters["ordinary"]))
    for category in {f[2] for f in filters["ordinary"]}:
        assert [f for f in filters["forked"] if f[2] == category] == [
            f for f in filters["ordinary"] if f[2] == category
        ], category
    for key, value in ordinary["state"].items():
        assert forked["state"][key] == value, key


def test_no_compiled_code_is_loaded_under_a_layer_that_does_not_survive_a_fork():
    """Under GNU OpenMP (numba's choice without TBB) a child forked after the layer started
    terminates: the zygote then loads nothing and starts no threading layer (under
    ``workqueue`` it loads: the test above)."""
    code = (
        "import sys; sys.path.insert(0, sys.argv[1]); import kernel_fork; "
        "from suspension_lib.model import _engine; from numba.np.ufunc import parallel; "
        "kernel_fork._load_compiled(); "
        "print(len(_engine.harmonic_grid.overloads), parallel._is_initialized)"
    )
    env = {**os.environ, "NUMBA_THREADING_LAYER": "omp"}
    done = subprocess.run(
        [sys.executable, "-c", code, os.path.dirname(kernel_fork.__file__)], env=env,
        capture_output=True, text=True, check=True,
    )  # fmt: skip
    assert done.stdout.strip() == "0 False", done.stdout
