"""The package installs like a library: a wheel, installed non-editable into a folder of its
own, finds its bundled data and notebooks from a working folder outside the repository."""

from __future__ import annotations

import functools
import json
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
from support import small_budgets

import suspension_lib
from suspension_lib._resources import checkout_root

ROOT = checkout_root()
pytestmark = pytest.mark.skipif(ROOT is None, reason="needs the source checkout to build from")


def _source_copy(work: Path) -> Path:
    """What the wheel is built from: the package and ``pyproject.toml``, copied out of the
    checkout. Built in place, setuptools would keep its ``build/lib`` in the checkout, and a
    module deleted since the last build would stay there and go into the next wheel."""
    src = work / "src"
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc")
    shutil.copytree(ROOT / "suspension_lib", src / "suspension_lib", ignore=ignore)
    shutil.copy2(ROOT / "pyproject.toml", src / "pyproject.toml")
    return src


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> Path:
    """Build the wheel from a copy of the checkout's package and install it with
    ``pip --target`` (no deps)."""
    work = tmp_path_factory.mktemp("wheel")
    dist = work / "dist"
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps", "--no-build-isolation",
         "-w", str(dist), str(_source_copy(work))],
        check=True, capture_output=True, text=True,
    )  # fmt: skip
    wheels = list(dist.glob("suspension_lib-*.whl"))
    assert len(wheels) == 1, wheels
    names = zipfile.ZipFile(wheels[0]).namelist()
    for needed in (
        "suspension_lib/data/params/optf.yaml",
        "suspension_lib/data/thesis/table_3_1.csv",
        "suspension_lib/data/spectra/white.csv",
        "suspension_lib/notebooks/ch4_system.ipynb",
    ):
        assert needed in names, f"{needed} missing from the wheel"
    site = work / "site"
    subprocess.run(
        [sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "--target", str(site),
         str(wheels[0])],
        check=True, capture_output=True, text=True,
    )  # fmt: skip
    return site


def _run(site: Path, cwd: Path, *args: str, timeout: float = 600) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if not k.startswith("SUSPENSION_")}
    env["PYTHONPATH"] = str(site)
    return subprocess.run(
        [sys.executable, "-m", "suspension_lib.cli.main", *args],
        cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout,
    )  # fmt: skip


def test_the_installed_package_is_the_wheel(installed, tmp_path):
    env = {**os.environ, "PYTHONPATH": str(installed)}
    done = subprocess.run(
        [sys.executable, "-c", "import suspension_lib; print(suspension_lib.__file__)"],
        cwd=tmp_path, env=env, capture_output=True, text=True, check=True,
    )  # fmt: skip
    assert Path(done.stdout.strip()).is_relative_to(installed)
    assert not Path(done.stdout.strip()).is_relative_to(Path(suspension_lib.__file__).parent)


def test_the_wheel_holds_the_modules_of_the_checkout_and_no_others(installed):
    def modules(root: Path) -> set[str]:
        found = root.rglob("*.py")
        return {str(p.relative_to(root)) for p in found if "__pycache__" not in p.parts}

    assert modules(installed / "suspension_lib") == modules(ROOT / "suspension_lib")


def test_params_list_from_outside_the_repository(installed, tmp_path):
    done = _run(installed, tmp_path, "params", "list")
    assert done.returncode == 0, done.stderr
    assert {"optf", "optt", "existing_design", "stochastic"} <= set(done.stdout.split())


@functools.cache
def _cache_path(site: Path | None) -> Path:
    """The numba cache folder of the engine's compiled functions, of the installed copy at
    ``site`` or (None) of this checkout (asked once per folder: each answer is a Python
    process that imports the engine, about 0.6 s)."""
    code = "from suspension_lib.model._engine import harmonic_case as f; print(f._cache.cache_path)"
    env = {k: v for k, v in os.environ.items() if not k.startswith("SUSPENSION_")}
    if site is not None:
        env["PYTHONPATH"] = str(site)
    done = subprocess.run(
        [sys.executable, "-c", code],
        cwd=site or ROOT, env=env, capture_output=True, text=True, check=True,
    )  # fmt: skip
    return Path(done.stdout.strip())


def test_the_installed_copy_compiles_into_its_own_cache(installed, tmp_path):
    """From an empty cache the installed copy compiles what it calls and saves it in its own
    cache folder (inside the installed package, not this checkout's). A force kernel stands
    for the engine: the same locator and cache class, 1 s of compilation instead of the
    10 s of the steady-state function."""
    theirs = _cache_path(installed)
    assert theirs != _cache_path(None)
    assert theirs.is_relative_to(installed) or "NUMBA_CACHE_DIR" in os.environ
    before = set(theirs.glob("*.nbi")) if theirs.is_dir() else set()
    code = (
        "from suspension_lib import params; from suspension_lib.model.forces import forces; "
        "print(float(forces(params.load('optf').system, 0.01, 0.5).total_N))"
    )
    env = {k: v for k, v in os.environ.items() if not k.startswith("SUSPENSION_")}
    env["PYTHONPATH"] = str(installed)
    done = subprocess.run(
        [sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr[-3000:]
    assert float(done.stdout) > 0.0
    new = {p.name for p in set(theirs.glob("*.nbi")) - before}
    assert "forces.suspension_force" in {name.split("-")[0] for name in new}, sorted(new)


def _seed_cache(site: Path) -> None:
    """Copy this checkout's compiled engine into the installed copy's cache folder: numba
    keys a cached function on the content of its source, the same in both, and compiling
    the engine from nothing again would cost about 50 s (the compilation itself is checked
    by test_the_installed_copy_compiles_into_its_own_cache)."""
    ours, theirs = _cache_path(None), _cache_path(site)
    if ours.is_dir():
        theirs.mkdir(parents=True, exist_ok=True)
        for f in ours.iterdir():
            if f.suffix in (".nbi", ".nbc") and not (theirs / f.name).exists():
                shutil.copy2(f, theirs / f.name)


def test_steady_state_from_outside_the_repository(installed, tmp_path):
    _seed_cache(installed)
    done = _run(
        installed, tmp_path, "simulate", "steady-state", "optf",
        "--amplitude-mm", "12.7", "--frequency-hz", "1.5", "--json",
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    out = json.loads(done.stdout)
    assert 0.0 < out["transmissibility"] < 10.0


def test_run_a_chapter_from_outside_the_repository(installed, tmp_path):
    """A whole chapter from the wheel, with the compiled engine of this checkout
    (:func:`_seed_cache`), on a small grid (what is checked is that it runs from the wheel)."""
    _seed_cache(installed)
    out = tmp_path / "my-ch4"
    small = [arg for key, value in small_budgets.CH4.items() for arg in ("-p", key, value)]
    done = _run(installed, tmp_path, "run", "ch4", *small, "--out", str(out), timeout=900)
    assert done.returncode == 0, done.stderr[-3000:]
    results = json.loads((out / "results.json").read_text())
    assert results["claims"], "the rerun wrote no claims"
    assert (out / "ch4_system.html").is_file()
