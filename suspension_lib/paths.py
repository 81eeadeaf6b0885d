"""Locations of the project's data and book folders."""

from __future__ import annotations

import os
from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parent
ROOT_DIR = PACKAGE_DIR.parent
"""The checkout root (the package is installed in editable mode)."""


def data_dir() -> Path:
    """The ``data/`` folder; the environment variable ``SUSPENSION_DATA_DIR`` overrides it."""
    return Path(os.environ.get("SUSPENSION_DATA_DIR", ROOT_DIR / "data"))


def book_dir() -> Path:
    """The ``book/`` folder of the published book."""
    return ROOT_DIR / "book"


def notebooks_dir() -> Path:
    """The source notebooks, ``notebooks/``."""
    return ROOT_DIR / "notebooks"
