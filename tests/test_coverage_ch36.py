"""Coverage of chapters 3 and 6 (issue 12), and "every simulated figure has a row".

The figures a chapter plots are read from its *source* notebook (the titles and captions of
its plotting calls, ``Fig. N.M``), not from the executed book, which the lead re-executes; each
must have a checklist row ``fig_N_M`` in ``data/thesis/claims.csv`` and a claim pattern in
``data/thesis/claim_checklist.csv`` that answers it.
"""

from __future__ import annotations

import ast
import csv
import json
import re
from importlib import resources

import numpy as np
import pytest

from suspension_lib import params, thesis
from suspension_lib._resources import data_dir
from suspension_lib.dampers import ForkDamperParams, rig
from suspension_lib.design import chapter6_problem, optimize_design
from suspension_lib.design.problem import DesignProblem
from suspension_lib.design.search import perturbed_starts
from suspension_lib.params import ParameterError
from suspension_lib.reproduction import scorecard

CHAPTERS = (3, 6)
FIGURE_CHAPTERS = (3, 4, 5, 6, 7)
# Calls whose string arguments title or caption a figure.
TITLE_CALLS = {"set_title", "suptitle", "set_caption", "plot", "plot_surface", "title"}
FIG = re.compile(r"Figs?\.\s*(\d+\.\d+(?:\s*(?:,|and|-|–|/)\s*(?:\d+\.)?\d+)*)")


def _notebook(chapter: int):
    folder = resources.files("suspension_lib") / "notebooks"
    (path,) = [p for p in folder.iterdir() if p.name.startswith(f"ch{chapter}_")]
    return json.loads(path.read_text(encoding="utf-8"))


def _strings(node: ast.AST) -> list[str]:
    """The literal text of a string or f-string node (the f-string's constant parts)."""
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return [node.value]
    if isinstance(node, ast.JoinedStr):
        return ["".join(v.value for v in node.values if isinstance(v, ast.Constant))]
    return []


def _is_axes(node: ast.AST) -> bool:
    base = node.value if isinstance(node, ast.Subscript) else node
    return isinstance(base, ast.Name) and base.id in ("ax", "axes")


def _title_strings(source: str) -> list[str]:
    """Strings passed to a titling call, as a ``title=`` keyword, or beside an axes (a plotting
    call's or a loop tuple's ``ax``/``axes[i]`` followed by its title)."""
    tree = ast.parse(source)
    out: list[str] = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Call):
            name = getattr(node.func, "attr", getattr(node.func, "id", ""))
            args = list(node.args)
            if name in TITLE_CALLS or any(_is_axes(a) for a in args):
                for a in args:
                    out += _strings(a)
            for kw in node.keywords:
                if kw.arg == "title":
                    out += _strings(kw.value)
        elif isinstance(node, ast.Tuple) and any(_is_axes(e) for e in node.elts):
            for e in node.elts:
                out += _strings(e)
        elif isinstance(node, ast.Assign) and any(
            isinstance(t, ast.Name) and ("title" in t.id or "caption" in t.id) for t in node.targets
        ):
            out += _strings(node.value)
    return out


def _expand(spec: str) -> list[str]:
    """``"6.4, 6.7"`` → [6.4, 6.7]; ``"7.10-7.13"`` → 7.10 … 7.13; ``"7.10/7.11"`` → both."""
    parts = re.split(r"\s*(,|and|/|-|–)\s*", spec)
    chapter = parts[0].split(".")[0]
    figs: list[str] = []
    last = None
    for i in range(0, len(parts), 2):
        token = parts[i] if "." in parts[i] else f"{chapter}.{parts[i]}"
        n = int(token.split(".")[1])
        if i >= 2 and parts[i - 1] in ("-", "–") and last is not None:
            figs += [f"{chapter}.{k}" for k in range(last + 1, n + 1)]
        else:
            figs.append(token)
        last = n
    return figs


def plotted_figures(chapter: int) -> set[str]:
    """Thesis figures ``"N.M"`` of this chapter that its source notebook titles or captions."""
    found: set[str] = set()
    for cell in _notebook(chapter)["cells"]:
        if cell["cell_type"] != "code":
            continue
        source = "".join(cell["source"])
        if "Fig" not in source:
            continue
        for text in _title_strings(source):
            for m in FIG.finditer(text):
                found.update(f for f in _expand(m.group(1)) if f.split(".")[0] == str(chapter))
    return found


def _gaps() -> dict[str, dict[str, str]]:
    with (data_dir() / "thesis" / "coverage_gaps.csv").open(encoding="utf-8") as fh:
        return {r["id"]: r for r in csv.DictReader(fh)}


def test_title_parser_reads_the_forms_the_notebooks_use():
    src = (
        'ax.set_title("3 Hz (cf. Fig. 3.3)")\n'
        'axes[0].set_title(f"Figs. 6.4, 6.7: {x}")\n'
        'surf.plot(ax, title="Fig. 6.3: surface")\n'
        'for a, t in ((two, axes[0], "Fig. 7.15: two"),):\n    pass\n'
        'display(df.style.set_caption("Figs. 7.10-7.13: error"))\n'
        'title = "Fig. 7.17: five"\n'
        'claims.append(Claim(description="Fig. 9.9: not a title"))\n'
    )
    texts = _title_strings(src)
    figs = {f for t in texts for m in FIG.finditer(t) for f in _expand(m.group(1))}
    assert figs == {"3.3", "6.4", "6.7", "6.3", "7.15", "7.10", "7.11", "7.12", "7.13", "7.17"}


def test_chapters_3_and_6_have_no_open_gaps():
    gaps = _gaps()
    assert not [g for g, r in gaps.items() if int(r["chapter"]) in CHAPTERS], "open gaps left"
    df = thesis.claims()
    answered = {i for _, ids in scorecard.checklist_map() for i in ids}
    rows = df[df["checkable"] & df["chapter"].isin(CHAPTERS)]
    missing = sorted(set(rows["id"]) - answered)
    assert not missing, f"checkable rows no claim pattern answers: {missing}"


def _figure_params():
    out = []
    for chapter in FIGURE_CHAPTERS:
        out += [(chapter, fig) for fig in sorted(plotted_figures(chapter))]
    return out


def test_every_chapter_plots_some_thesis_figure():
    for chapter in FIGURE_CHAPTERS:
        assert plotted_figures(chapter), f"ch{chapter}: no 'Fig. N.M' title or caption found"


@pytest.mark.parametrize(("chapter", "figure"), _figure_params(), ids=lambda x: str(x))
def test_every_plotted_figure_has_a_checklist_row_and_a_claim(chapter, figure):
    checklist_id = "fig_" + figure.replace(".", "_")
    df = thesis.claims()
    assert checklist_id in set(df["id"]), f"Fig. {figure} (ch{chapter}): no row in claims.csv"
    answered = {i for _, ids in scorecard.checklist_map() for i in ids}
    # A figure nothing can check (checkable=no, with why_not) is the scorecard's automatic
    # "not reproducible" row; every other one needs a claim pattern.
    row = df[df["id"] == checklist_id].iloc[0]
    if not row["checkable"]:
        assert str(row["why_not"]).strip(), f"Fig. {figure}: checkable=no without why_not"
        return
    assert checklist_id in answered, f"Fig. {figure} (ch{chapter}): no claim_checklist pattern"


@pytest.fixture(scope="module")
def fork_run():
    return rig.stroke_fork(ForkDamperParams.load(), 0.0127, 1.0, points_per_cycle=400)


def test_peak_offset_and_ratio_at_mid_stroke(fork_run):
    for d in ("compression", "extension"):
        assert fork_run.peak_offset(d) == 0.0
        assert fork_run.mid_stroke_peak_ratio(d) == pytest.approx(1.0)
    total = fork_run.peak_offset("compression", part="total")
    assert 0.0 < total <= 1.0
    with pytest.raises(ValueError):
        fork_run.peak_offset("sideways")
    with pytest.raises(ValueError):
        fork_run.mid_stroke_peak_ratio("sideways")


def test_damping_share_grows_with_frequency():
    p = ForkDamperParams.load()
    slow, fast = (rig.stroke_fork(p, 0.0127, f, points_per_cycle=400).damping_share for f in (1, 3))
    assert 0.0 < slow < fast < 1.0


def test_perturbed_starts_are_seeded_and_bounded():
    a = perturbed_starts(("k", "T", "V0"), 5, 0.25, seed=3)
    assert a == perturbed_starts(("k", "T", "V0"), 5, 0.25, seed=3)
    assert a != perturbed_starts(("k", "T", "V0"), 5, 0.25, seed=4)
    values = np.array([list(s.values()) for s in a])
    assert values.shape == (5, 3) and np.all(np.abs(values - 1.0) <= 0.25)
    assert perturbed_starts(("k",), 0, 0.1) == []
    with pytest.raises(ParameterError):
        perturbed_starts(("k",), 2, 1.0)


def test_optimize_design_from_a_start():
    base = params.load("optf").system

    def u(system):
        return {"objective": (system.spring_rate_N_per_m / base.spring_rate_N_per_m - 0.8) ** 2}

    problem = DesignProblem(base, u, variables=("k",))
    plain = optimize_design(problem, max_nfev=200)
    moved = optimize_design(problem, max_nfev=200, start={"k": 1.3})
    assert moved.factors["k"] == pytest.approx(0.8, abs=0.01)
    assert plain.objective_initial == pytest.approx(0.04)  # U at all factors 1.0
    assert moved.objective_initial == pytest.approx(0.25)  # U at the start k = 1.3


def test_chapter6_problem_accepts_a_perturbed_start():
    problem = chapter6_problem(params.load("optt").system, "time")
    (start,) = perturbed_starts(problem.variables, 1, 0.2, seed=0)
    opt = optimize_design(problem, max_nfev=40, max_total_nfev=40, start=start)
    assert opt.nfev < 100 and np.isfinite(opt.objective_final)
