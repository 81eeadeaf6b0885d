"""Where the library finds its bundled files: package data through :mod:`importlib.resources`.

Parameter sets, damper sets, thesis tables, spectra, procedures and the chapter notebooks
ship inside the package (``suspension_lib/data/`` and ``suspension_lib/notebooks/``), so an
installed wheel finds them wherever it is run from. The published book (``book/``) and the
benchmarks exist only in a source checkout: :func:`checkout_root` says whether there is one.

Examples
--------
>>> from suspension_lib import _resources
>>> (_resources.data_dir() / "params" / "optf.yaml").is_file()
True
"""

from __future__ import annotations

import os
from functools import cache
from importlib.resources import files
from pathlib import Path
from typing import Any

DATA_DIR_ENV = "SUSPENSION_DATA_DIR"
"""Environment variable that replaces the bundled ``data/`` folder (tests, forks)."""


@cache
def package_dir() -> Path:
    """The installed package folder (a file-system install; zip imports are not supported).

    Looked up once per process: :func:`importlib.resources.files` takes about 0.1 ms, and the
    bundled files are found through it at every design a search or sweep evaluates (three
    times per U_f; 0.5 s of chapter 6's 1600-design U_f landscape).

    Examples
    --------
    >>> from suspension_lib import _resources
    >>> _resources.package_dir().name
    'suspension_lib'
    """
    return Path(str(files("suspension_lib")))


def data_dir() -> Path:
    """The bundled ``data/`` folder; :data:`DATA_DIR_ENV` overrides it.

    Examples
    --------
    >>> from suspension_lib import _resources
    >>> sorted(p.name for p in _resources.data_dir().iterdir() if p.is_dir())
    ['dampers', 'limits', 'params', 'physical', 'procedures', 'spectra', 'thesis']
    """
    override = os.environ.get(DATA_DIR_ENV)
    return Path(override) if override else package_dir() / "data"


def notebooks_dir() -> Path:
    """The chapter source notebooks bundled with the package.

    Examples
    --------
    >>> from suspension_lib import _resources
    >>> sorted(p.name for p in _resources.notebooks_dir().glob("ch*.ipynb"))[:2]
    ['ch2_models.ipynb', 'ch3_dampers.ipynb']
    """
    return package_dir() / "notebooks"


def checkout_root() -> Path | None:
    """The source checkout holding the package, or ``None`` for an installed wheel.

    A checkout is recognised by the book's table of contents beside the package folder.

    Examples
    --------
    >>> from suspension_lib import _resources
    >>> root = _resources.checkout_root()
    >>> root is None or (root / "_toc.yml").is_file()
    True
    """
    root = package_dir().parent
    return root if (root / "_toc.yml").is_file() and (root / "book").is_dir() else None


def require_checkout(what: str) -> Path:
    """The checkout root, or a one-line error naming what needs it.

    Raises
    ------
    FileNotFoundError
        When the package runs from an installed wheel.

    Examples
    --------
    >>> from suspension_lib import _resources
    >>> if _resources.checkout_root() is not None:
    ...     print(_resources.require_checkout("the book") == _resources.checkout_root())
    ...
    True
    """
    root = checkout_root()
    if root is None:
        raise FileNotFoundError(
            f"{what} needs a source checkout of suspension_lib (the installed package has no "
            "book/ folder)"
        )
    return root


def book_dir() -> Path:
    """The ``book/`` folder of the published book (source checkout only).

    Examples
    --------
    >>> from suspension_lib import _resources
    >>> if _resources.checkout_root() is not None:
    ...     print(_resources.book_dir().name)
    ...
    book
    """
    return require_checkout("the published book") / "book"


def benchmark_results_dir() -> Path | None:
    """``benchmarks/results/`` of the checkout, or ``None`` outside one.

    Examples
    --------
    >>> from suspension_lib import _resources
    >>> d = _resources.benchmark_results_dir()
    >>> d is None or d.parts[-2:] == ("benchmarks", "results")
    True
    """
    root = checkout_root()
    return None if root is None else root / "benchmarks" / "results"


def load_yaml(stream: Any) -> Any:
    """``yaml.safe_load`` with libyaml's parser when PyYAML has it (``CSafeLoader``).

    The same document: only the parser is C (the constructor and the resolver of the plain
    and the C safe loader are the same Python classes), about 10x faster on the bundled
    sets, which every command reads at start-up.

    Examples
    --------
    >>> load_yaml("a: 1.5\\nb: [1, x]")
    {'a': 1.5, 'b': [1, 'x']}
    """
    import yaml

    return yaml.load(stream, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
