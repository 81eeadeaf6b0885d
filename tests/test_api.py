"""The public API: every top-level name resolves, the top level is lazy, every public function
and class of the user-facing modules documents itself with a numpydoc ``Examples`` section
(the examples run as doctests in ``make test``)."""

from __future__ import annotations

import importlib
import importlib.util
import inspect
import pkgutil
import re
import subprocess
import sys
from pathlib import Path

import pytest

import suspension_lib

# The modules whose public functions and classes must carry an ``Examples`` section: every
# public module of these subpackages (so a module added later is walked too), and a few
# top-level ones. Public: no leading underscore and defined in that module (not re-exported).
# ``plot*`` functions and the result classes' plot methods belong to the figures and are not
# walked here.
DOCUMENTED_PACKAGES = (
    "suspension_lib.params",
    "suspension_lib.dampers",
    "suspension_lib.performance",
    "suspension_lib.reproduction",
    "suspension_lib.stochastic",
)
DOCUMENTED_EXTRA_MODULES = ("suspension_lib.units", "suspension_lib._resources")
# Documented by other work (the stochastic design problem belongs with chapter 6's).
NOT_WALKED = ("suspension_lib.stochastic.problem",)


def _documented_modules() -> list[str]:
    names = list(DOCUMENTED_EXTRA_MODULES)
    for package in DOCUMENTED_PACKAGES:
        path = importlib.import_module(package).__path__
        for info in pkgutil.iter_modules(path, prefix=package + "."):
            short = info.name.rpartition(".")[2]
            if not short.startswith("_") and info.name not in NOT_WALKED:
                names.append(info.name)
    return names


# Entry functions of modules otherwise documented by other work.
DOCUMENTED_FUNCTIONS = (
    "suspension_lib.model.harmonic.steady_state",
    "suspension_lib.model.harmonic.surface",
    "suspension_lib.model.harmonic.run_grid",
    "suspension_lib.model.transient.velocity_step",
    "suspension_lib.model.transient.velocity_steps",
    "suspension_lib.model.transient.displacement_step",
)


def _public_objects(module_name: str) -> list[tuple[str, object]]:
    module = importlib.import_module(module_name)
    out = []
    for name, obj in vars(module).items():
        if name.startswith("_") or name.startswith("plot"):
            continue
        if not (inspect.isfunction(obj) or inspect.isclass(obj)):
            continue
        if getattr(obj, "__module__", None) != module_name:
            continue
        out.append((f"{module_name}.{name}", obj))
    return out


def _documented() -> list[tuple[str, object]]:
    objects = [item for m in _documented_modules() for item in _public_objects(m)]
    for path in DOCUMENTED_FUNCTIONS:
        module_name, _, name = path.rpartition(".")
        objects.append((path, getattr(importlib.import_module(module_name), name)))
    return objects


def _has_examples(obj: object) -> bool:
    doc = inspect.getdoc(obj) or ""
    lines = doc.splitlines()
    return (
        any(
            line.strip() == "Examples" and i + 1 < len(lines) and set(lines[i + 1].strip()) == {"-"}
            for i, line in enumerate(lines)
        )
        and ">>> " in doc
    )


@pytest.mark.parametrize("name", suspension_lib.__all__)
def test_every_exported_name_resolves(name):
    assert getattr(suspension_lib, name) is not None
    assert name in dir(suspension_lib)


def test_exports_point_at_their_home_module():
    """Each exported function or class is the object its module defines (no wrappers)."""
    for name, (module_name, attribute) in suspension_lib._EXPORTS.items():
        module = importlib.import_module(module_name)
        assert getattr(suspension_lib, name) is getattr(module, attribute), name


def test_unknown_name_is_an_attribute_error():
    with pytest.raises(AttributeError, match="no attribute 'no_such_name'"):
        suspension_lib.no_such_name  # noqa: B018


def test_import_is_lazy_and_does_not_load_numba():
    """``import suspension_lib`` (and the CLI's entry module) must not import numba."""
    code = (
        "import sys, suspension_lib, suspension_lib.cli.main; "
        "print(sorted(m for m in sys.modules if m == 'numba' or m.startswith('numba.')))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    ).stdout
    assert out.strip() == "[]", f"numba imported at start-up: {out.strip()}"


def test_the_walk_finds_the_public_api():
    modules = _documented_modules()
    assert "suspension_lib.dampers.rig" in modules and "suspension_lib.units" in modules
    assert "suspension_lib.stochastic.problem" not in modules
    names = {name for name, _ in _documented()}
    assert "suspension_lib.params.sets.load" in names
    assert "suspension_lib.stochastic.linearization.linearize" in names
    assert len(names) > 100


def test_every_public_function_and_class_has_examples():
    missing = [name for name, obj in _documented() if not _has_examples(obj)]
    assert not missing, f"{len(missing)} without a numpydoc Examples section: " + ", ".join(missing)


def test_make_test_runs_the_doctests():
    makefile = (Path(suspension_lib.__file__).parent.parent / "Makefile").read_text(
        encoding="utf-8"
    )
    target = makefile.split("\ntest:", 1)[1].split("\n\n", 1)[0]
    assert "--doctest-modules" in target and "suspension_lib" in target


def test_doctest_collection_skips_notebooks_data_and_main(request):
    """``pytest --doctest-modules suspension_lib`` collects only the package's modules.

    A session that collects the whole package with its doctests (``make test``; every
    xdist worker collects the whole suite, nothing deselected) has the items to check;
    otherwise a collection is run for this test (3-4 s)."""
    config = request.config
    whole = (
        config.getoption("doctestmodules")
        and "suspension_lib" in [a.rstrip("/") for a in config.args]
        and not config.getoption("keyword")
        and not config.getoption("markexpr")
    )
    items = request.session.items if whole else []
    collected = [
        i.nodeid for i in items if i.nodeid.startswith("suspension_lib/") and "::" in i.nodeid
    ]
    if not collected:
        root = Path(suspension_lib.__file__).parent.parent
        done = subprocess.run(
            [sys.executable, "-m", "pytest", "-q", "--collect-only", "--doctest-modules"]
            + ["-p", "no:cacheprovider", "suspension_lib"],
            capture_output=True,
            text=True,
            cwd=root,
        )
        assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
        collected = [line for line in done.stdout.splitlines() if "::" in line]
    assert collected
    assert not [c for c in collected if "notebooks/" in c or "data/" in c or "__main__" in c]


def test_api_page_documents_every_public_module():
    """``book/api.md`` has an ``automodule`` for every public module outside ``cli/``."""
    root = Path(suspension_lib.__file__).parent
    page = (root.parent / "book" / "api.md").read_text(encoding="utf-8")
    listed = set(re.findall(r"^\.\. automodule:: (\S+)", page, re.M))
    modules = [
        info.name
        for info in pkgutil.walk_packages([str(root)], prefix="suspension_lib.")
        if not info.ispkg
        and not info.name.startswith("suspension_lib.cli.")
        and not any(part.startswith("_") for part in info.name.split(".")[1:])
    ]
    missing = sorted(set(modules) - listed)
    assert not missing, f"book/api.md lacks: {', '.join(missing)}"
    unknown = sorted(m for m in listed if importlib.util.find_spec(m) is None)
    assert not unknown, f"book/api.md names modules that do not exist: {', '.join(unknown)}"
