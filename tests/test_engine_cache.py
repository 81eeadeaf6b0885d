"""The numba cache of the model: keyed on every compiled-in source, nothing written at import.

Each test imports a copy of the package in a fresh interpreter (``PYTHONDONTWRITEBYTECODE``
so that Python's own bytecode cache does not count as a write).
"""

from __future__ import annotations

import ast
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import suspension_lib
from suspension_lib.model import _cache, _engine, forces

PACKAGE = Path(suspension_lib.__file__).resolve().parent

PROBE = """
import ast
import json
from suspension_lib.model import _cache, _engine, forces, harmonic, transient
print(json.dumps({
    "engine": _engine.harmonic_case._cache.cache_path,
    "steps": _engine.step_grid._cache.cache_path,
    "kernel": forces.air_force._cache.cache_path,
    "digest": _cache.DIGEST,
    "file": _cache.__file__,
}))
"""


def _no_numba_cache(folder: str, names: list[str]) -> list[str]:
    """What the copy leaves out: numba's caches (the digest folders and any index or data
    file), so that every probe starts with none. Python's bytecode stays: with it a probe
    imports the package in 0.46 s instead of 0.53-0.78 s (it would compile every module's
    source again, as ``PYTHONDONTWRITEBYTECODE`` writes no .pyc), and it is valid for the copy
    (``copytree`` keeps the sources' times; an edited source is compiled again)."""
    return [n for n in names if n.startswith("model-") or n.endswith((".nbi", ".nbc"))]


@pytest.fixture
def package_copy(tmp_path: Path) -> Path:
    """A copy of the package without any numba cache, importable from the returned folder."""
    root = tmp_path / "site"
    shutil.copytree(PACKAGE, root / "suspension_lib", ignore=_no_numba_cache)
    return root


def _probe(root: Path, **env: str) -> dict:
    environ = {
        k: v
        for k, v in os.environ.items()
        if not k.startswith("NUMBA_CACHE") and k != "SUSPENSION_LIB_NUMBA_INLINE"
    }
    environ.update(PYTHONPATH=str(root), PYTHONDONTWRITEBYTECODE="1", **env)
    proc = subprocess.run(
        [sys.executable, "-c", PROBE],
        env=environ,
        cwd=root,
        capture_output=True,
        text=True,
        check=True,
    )
    out = json.loads(proc.stdout.strip().splitlines()[-1])
    assert out["file"].startswith(str(root))  # the copy was imported
    return out


def _snapshot(folder: Path) -> dict[str, tuple[int, int]]:
    return {
        str(p.relative_to(folder)): (p.stat().st_size, p.stat().st_mtime_ns)
        for p in folder.rglob("*")
    }


def test_importing_writes_and_deletes_nothing_in_the_package(package_copy):
    # A stale cache of the old layout (what the former guard deleted at import) stays put.
    stale = package_copy / "suspension_lib" / "model" / "__pycache__"
    stale.mkdir(exist_ok=True)  # it holds the copied bytecode
    (stale / "_engine.harmonic_case-481.py311.nbi").write_bytes(b"stale")
    before = _snapshot(package_copy)
    _probe(package_copy)
    _probe(package_copy)
    assert _snapshot(package_copy) == before


def test_cache_folder_is_named_after_all_compiled_in_sources(package_copy):
    first = _probe(package_copy)
    model = package_copy / "suspension_lib" / "model"
    assert first["engine"] == first["steps"] == first["kernel"]
    assert Path(first["engine"]) == model / "__pycache__" / f"model-{first['digest']}"
    seen = {first["engine"]}
    # An edit of any compiled-in source (the key order of params/sets.py included) moves it.
    for source in ("params/sets.py", "model/forces.py", "model/_engine.py"):
        path = package_copy / "suspension_lib" / source
        path.write_text(path.read_text() + "\n# edited\n")
        now = _probe(package_copy)
        assert now["engine"] not in seen, source
        seen.add(now["engine"])


def test_inline_option_and_numba_cache_dir_are_honoured(package_copy, tmp_path):
    base = _probe(package_copy)
    never = _probe(package_copy, SUSPENSION_LIB_NUMBA_INLINE="never")
    assert never["digest"] != base["digest"]
    user = _probe(package_copy, NUMBA_CACHE_DIR=str(tmp_path / "numba"))
    assert user["engine"].startswith(str(tmp_path / "numba"))
    assert user["engine"].endswith(f"model-{base['digest']}")


def test_compiled_in_covers_the_engine_the_kernels_and_the_key_order():
    files = {p.resolve() for p in _cache.COMPILED_IN}
    assert Path(_engine.__file__).resolve() in files
    assert Path(forces.__file__).resolve() in files
    assert (PACKAGE / "params" / "sets.py").resolve() in files
    # The kernels' constant indices come from SYSTEM_KEYS, defined in params/sets.py.
    from suspension_lib.params import sets

    assert forces.SYSTEM_KEYS is sets.SYSTEM_KEYS


# --- one compilation per function ------------------------------------------------------------

#: The sources of the decorated compiled code (the shock and the linearization compile plain
#: Python functions at run time and are not decorated).
DECORATED = ("model/_engine.py", "model/forces.py", "stochastic/montecarlo.py")


def _decorator_name(node: ast.expr) -> tuple[str | None, bool]:
    """(name, has an ``inline`` option) of a decorator ``@njit``, ``@njit(...)``, ``@kernel``."""
    call = node if isinstance(node, ast.Call) else None
    target = call.func if call else node
    name = getattr(target, "id", getattr(target, "attr", None))
    return name, bool(call and any(k.arg == "inline" for k in call.keywords))


def test_separately_compiled_functions_get_no_literal_arguments():
    """A literal True/False/int passed to a separately compiled function (one not inlined in
    numba's IR) compiles it once more for that literal's type; such specializations took
    about 30 s of the 85 s precompile from an empty cache (see the _engine docstring). Every
    call from compiled code passes run-time values."""
    trees = {name: ast.parse((PACKAGE / name).read_text(encoding="utf-8")) for name in DECORATED}
    separate, compiled, constants = set(), [], set()
    for tree in trees.values():
        for node in tree.body:
            if isinstance(node, ast.FunctionDef):
                decorators = [_decorator_name(d) for d in node.decorator_list]
                names = {name for name, _ in decorators}
                if names & {"njit", "njit_cached", "kernel"}:
                    compiled.append(node)
                if any(n in ("njit", "njit_cached") and not inline for n, inline in decorators):
                    separate.add(node.name)
            elif isinstance(node, (ast.Assign, ast.AnnAssign)):
                value = node.value
                targets = node.targets if isinstance(node, ast.Assign) else [node.target]
                if isinstance(value, ast.Constant) and isinstance(value.value, int):
                    constants.update(t.id for t in targets if isinstance(t, ast.Name))
    assert {"_advance", "_phys_rk4", "harmonic_case", "_harmonic_lanes", "_step_lanes"} <= separate
    assert "_integrate" in separate
    assert "MODE_THESIS" in constants
    literal = []
    for function in compiled:
        for call in ast.walk(function):
            if not (isinstance(call, ast.Call) and getattr(call.func, "id", None) in separate):
                continue
            for arg in [*call.args, *(k.value for k in call.keywords)]:
                if (isinstance(arg, ast.Constant) and isinstance(arg.value, int)) or (
                    isinstance(arg, ast.Name) and arg.id in constants
                ):
                    literal.append(f"{function.name}:{call.lineno}: {ast.unparse(call)[:60]}")
    # The literals kept on purpose (see harmonic_grid): the stick model, one compiled copy of
    # the lanes per model, whose stages are faster without the other model's branch.
    kept = [s for s in literal if s.startswith("harmonic_grid:")]
    assert len(kept) == 2 and all("_harmonic_lanes(" in s for s in kept), kept
    assert not [s for s in literal if s not in kept], "\n".join(literal)
