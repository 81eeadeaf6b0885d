"""Every chapter notebook runs with a user set (issue: trustworthy inputs and outputs).

A user set is made the way a user makes one (``suspension params new`` from a bundled set with
the mass changed; for chapter 3, whose sets are damper sets that ``params new`` does not make, a
copy of the bundled fork and shock files under a new name with one value changed). Every
chapter ch2-ch8 is then run with it through ``pipeline.run_chapter`` with budgets small enough
for a test; each run must succeed, write strict JSON and record the
user set by name, file and SHA-256.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import pytest
from support import small_budgets

from suspension_lib import _resources
from suspension_lib.cli.main import main
from suspension_lib.reproduction import chapters, pipeline
from suspension_lib.reproduction.scorecard import RESULTS_DIR_ENV


def strict_json(text: str) -> dict:
    def refuse(token: str) -> float:
        raise AssertionError(f"non-strict JSON token {token}")

    return json.loads(text, parse_constant=refuse)


def _new_set(folder: Path, name: str, base: str, assignment: str) -> Path:
    out = folder / f"{name}.yaml"
    code = main(["params", "new", name, "--from", base, "--set", assignment, "--out", str(out)])
    assert code == 0 and main(["params", "check", str(out)]) == 0
    return out


def _damper_copy(folder: Path, bundled: str, name: str, key: str, value: str) -> Path:
    """A bundled damper file under a new name with one value changed (a user's own set)."""
    text = (_resources.data_dir() / "dampers" / f"{bundled}.yaml").read_text(encoding="utf-8")
    assert text.startswith(f"name: {bundled}\n")
    start = text.index(f"\n  {key}:\n")
    at = text.index("value:", start)
    end = text.index("\n", at)
    text = f"name: {name}\n" + text[len(f"name: {bundled}\n") : at] + f"value: {value}" + text[end:]
    out = folder / f"{name}.yaml"
    out.write_text(text, encoding="utf-8")
    return out


@pytest.fixture(scope="module")
def user_sets(tmp_path_factory) -> dict[str, Path]:
    folder = tmp_path_factory.mktemp("user_sets")
    return {
        "time": _new_set(folder, "heavy_optt", "optt", "mass_kg=35"),
        "frequency": _new_set(folder, "heavy_optf", "optf", "mass_kg=35"),
        "stochastic": _new_set(folder, "light_stochastic", "stochastic", "mass_kg=30"),
        "fork": _damper_copy(folder, "betor_fork", "my_fork", "viscosity_Pa_s", "0.01"),
        "shock": _damper_copy(folder, "works_shock", "my_shock", "discharge_coefficient", "0.7"),
        "fork-physical": _damper_copy(
            folder, "betor_fork_physical", "my_fork_physical", "discharge_coefficient", "0.65"
        ),
        "shock-physical": _damper_copy(
            folder, "works_shock_physical", "my_shock_physical", "discharge_coefficient", "0.65"
        ),
    }


def _parameters(key: str, sets: dict[str, Path]) -> dict[str, str]:
    """Each chapter's -p values: the user sets, and budgets small enough for a test."""
    both = {"frequency_set": str(sets["frequency"]), "time_set": str(sets["time"])}
    return {
        "ch2": {"param_sets": f"['{sets['time']}', '{sets['frequency']}']"},
        "ch3": {
            "fork_set": str(sets["fork"]),
            "shock_set": str(sets["shock"]),
            "fork_physical_set": str(sets["fork-physical"]),
            "shock_physical_set": str(sets["shock-physical"]),
            "max_step_s": "1e-4",
        },
        "ch4": {
            **both,
            "time_mass_alternative": "",  # a user set's own mass replaces the alternatives
            **small_budgets.CH4,
        },
        "ch5": {**both, "time_mass_alternatives": "['']"},
        "ch6": {
            **both,
            "time_mass_alternative": "",
            "max_nfev": "20",
            "de_maxiter": "1",
            "de_popsize": "2",
            "landscape_n": "3",
            "perturbed_n": "{'frequency': 1, 'time': 1}",
            "perturbed_max_nfev": "{'frequency': 20, 'time': 20}",
        },
        "ch7": {
            "param_set": str(sets["stochastic"]),
            "optimization_max_nfev": "10",
            "balanced_D_alternative": "False",
            "mc_seeds": "1",
            "mc_duration_s": "2.0",
            "mc_transient_s": "0.5",
            "mc_step_s": "1e-3",
        },
        "ch8": {
            **both,
            "stochastic_set": str(sets["stochastic"]),
            "time_mass_alternative": "",
            "max_nfev": "10",
            "de_maxiter": "1",
            "de_popsize": "2",
            "robustness_seeds": "[0]",
            "robustness_max_nfev": "5",
        },
    }[key]


#: The user set each chapter's set parameters name.
USED = {
    "ch2": {"param_sets": ("time", "frequency")},
    "ch3": {
        "fork_set": ("fork",),
        "shock_set": ("shock",),
        "fork_physical_set": ("fork-physical",),
        "shock_physical_set": ("shock-physical",),
    },
    "ch4": {"frequency_set": ("frequency",), "time_set": ("time",)},
    "ch5": {"frequency_set": ("frequency",), "time_set": ("time",)},
    "ch6": {"frequency_set": ("frequency",), "time_set": ("time",)},
    "ch7": {"param_set": ("stochastic",)},
    "ch8": {
        "frequency_set": ("frequency",),
        "time_set": ("time",),
        "stochastic_set": ("stochastic",),
    },
}


def test_every_chapter_has_a_case():
    assert sorted(USED) == sorted(c.key for c in chapters.available())
    assert all(set(USED[c.key]) == set(c.sets) for c in chapters.available())


@pytest.mark.parametrize("key", sorted(USED))
def test_chapter_runs_with_a_user_set(key, user_sets, tmp_path, monkeypatch):
    monkeypatch.delenv(RESULTS_DIR_ENV)  # a rerun writes its results into its own folder
    chapter = chapters.get(key)
    runs = pipeline.run_chapter(chapter, _parameters(key, user_sets), out_dir=tmp_path / key)
    document = strict_json(runs["results"].read_text(encoding="utf-8"))
    assert document["claims"], key
    record = document["run"]["parameter_sets"]
    for parameter, kinds in USED[key].items():
        for kind in kinds:
            path = user_sets[kind]
            entry = record[parameter][str(path)]
            assert entry["name"] == path.stem
            assert Path(entry["file"]) == path
            assert entry["sha256"] == hashlib.sha256(path.read_bytes()).hexdigest()
            assert entry["values"], (key, parameter)
    assert runs["notebook"].is_file() and runs["html"].is_file()
