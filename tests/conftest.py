"""Shared fixtures. No test writes into book/: results go to a temporary folder.

How ``make test`` spreads the tests over two workers is in the root ``conftest.py``."""

from __future__ import annotations

import pytest

from suspension_lib import params


@pytest.fixture(autouse=True)
def _results_elsewhere(tmp_path, monkeypatch):
    monkeypatch.setenv("SUSPENSION_RESULTS_DIR", str(tmp_path / "results"))


@pytest.fixture
def optf() -> params.ParameterSet:
    return params.load("optf")
