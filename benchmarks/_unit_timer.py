"""pytest plugin of ``bench_tests.py``: the wall time of every test, by xdist work unit.

Loaded with ``-p _unit_timer`` (``benchmarks/`` on ``PYTHONPATH``); each worker appends one
JSON line per test (its work unit, the ``xdist_group`` that ``conftest.py`` gives it, and its
start and end) to ``$UNIT_TIMER_DIR/<worker>.jsonl``.
"""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

import pytest


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_protocol(item, nextitem):
    folder = os.environ.get("UNIT_TIMER_DIR")
    t0 = time.time()
    yield
    if not folder:
        return
    marker = item.get_closest_marker("xdist_group")
    unit = marker.args[0] if marker is not None and marker.args else item.nodeid
    worker = os.environ.get("PYTEST_XDIST_WORKER", "main")
    row = {"unit": unit, "id": item.nodeid, "t0": t0, "t1": time.time()}
    with (Path(folder) / f"{worker}.jsonl").open("a", encoding="utf-8") as f:
        f.write(json.dumps(row) + "\n")
