"""The `suspension` command: outputs, and one-line errors with exit status 2."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from support.cli import run_main

from suspension_lib import params
from suspension_lib._resources import book_dir, checkout_root

ROOT_DIR = checkout_root()


def run(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "suspension_lib.cli.main", *args],
        capture_output=True,
        text=True,
        cwd=cwd or ROOT_DIR,
        timeout=300,
        env={k: v for k, v in os.environ.items() if k != "SUSPENSION_RESULTS_DIR"},
    )


def assert_usage_error(done: subprocess.CompletedProcess, *fragments: str) -> None:
    assert done.returncode == 2, done.stderr
    assert done.stdout == ""
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1, done.stderr
    assert "Traceback" not in done.stderr
    for fragment in fragments:
        assert fragment in lines[0]


def test_params_list():
    done = run("params", "list")
    assert done.returncode == 0
    assert done.stdout.split() == params.list_sets()


def test_params_show_json():
    done = run("params", "show", "optf", "--json")
    assert done.returncode == 0
    doc = json.loads(done.stdout)
    entry = doc["parameters"]["mass_kg"]
    assert entry["unit"] == "kg"
    assert entry["provenance"]["kind"] == "listing"
    assert entry["provenance"]["us_expression"] == "M"
    assert set(doc["parameters"]) == set(params.SYSTEM_KEYS)


def test_params_show_text_and_set():
    done = run("params", "show", "optt", "--set", "mass_kg=28.8")
    assert done.returncode == 0
    assert "mass_kg" in done.stdout and "28.8" in done.stdout and "user" in done.stdout


@pytest.mark.parametrize(
    ("args", "fragments"),
    [
        (("params", "show", "nope"), ("nope: unknown parameter set",)),
        (("params", "show", "optf", "--set", "mass_kg=-1"), ("mass_kg: must be > 0",)),
        (("params", "show", "optf", "--set", "mass_kg=abc"), ("mass_kg: must be a number",)),
        (("params", "show", "optf", "--set", "mass_kg=inf"), ("mass_kg: must be finite",)),
        (("params", "show", "optf", "--set", "wheel=1"), ("wheel: unknown parameter key",)),
        (
            ("params", "show", "optf", "--set", "air_volume_m3=1e-5"),
            ("air_volume_m3: must exceed",),
        ),
        (("params", "show", "optf", "--set", "air_volume_m3=0"), ("air_volume_m3: must be > 0",)),
        (("params", "frobnicate"), ("invalid choice",)),
        (("run", "ch99"), ("ch99: unknown chapter",)),
        (("run", "ch2", "-p", "bogus", "1"), ("bogus: not a parameter of ch2", "param_sets")),
        (("run", "ch2", "-p", "travel_max_mm", "far"), ("travel_max_mm: expected a float",)),
    ],
)
def test_bad_input_is_one_line_exit_2(args, fragments, tmp_path, capfd, monkeypatch):
    """In this process (:func:`support.cli.run_main`); the console's own exit with a usage
    error is the subprocess of the two tests below."""
    before = sorted(p.name for p in (book_dir() / "results").iterdir())
    cwd = tmp_path if args[0] == "run" else ROOT_DIR
    done = run_main(capfd, monkeypatch, *args, cwd=cwd, drop_env=("SUSPENSION_RESULTS_DIR",))
    assert_usage_error(done, *fragments)
    assert not (tmp_path / "runs").exists()  # nothing written
    assert sorted(p.name for p in (book_dir() / "results").iterdir()) == before


def test_run_refuses_to_write_into_the_book():
    done = run("run", "ch2", "--out", str(book_dir() / "chapters"))
    assert_usage_error(done, "never writes into the published book")


def test_run_refuses_non_empty_folder(tmp_path):
    (tmp_path / "keep.txt").write_text("mine")
    done = run("run", "ch2", "--out", str(tmp_path))
    assert_usage_error(done, "not empty")
    assert (tmp_path / "keep.txt").read_text() == "mine"


def test_run_chapter_into_its_own_folder(tmp_path):
    published = (book_dir() / "chapters" / "ch2_models.ipynb").read_bytes()
    out = tmp_path / "study"
    done = run(
        "run", "ch2", "-p", "param_sets", "[optt]", "-p", "travel_max_mm", "200", "--out", str(out)
    )
    assert done.returncode == 0, done.stderr
    assert (out / "ch2_models.ipynb").is_file()
    html = (out / "ch2_models.html").read_text()
    assert "optt" in html and '<script src="http' not in html
    results = json.loads((out / "results.json").read_text())
    assert results["chapter"] == "ch2" and results["parameter_sets"] == ["optt"]
    assert (book_dir() / "chapters" / "ch2_models.ipynb").read_bytes() == published


def test_default_run_folder_is_under_runs(tmp_path):
    done = run("run", "ch2", "-p", "param_sets", "[stochastic]", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    folders = list((tmp_path / "runs").iterdir())
    assert len(folders) == 1 and folders[0].name.startswith("ch2-")
