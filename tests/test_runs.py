"""``suspension run`` and ``suspension compare``: inputs checked before a kernel starts,
what was used recorded, a failing cell kept apart, a rerun set beside the book."""

from __future__ import annotations

import hashlib
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from support.cli import run_main

from suspension_lib._resources import book_dir
from suspension_lib.reproduction import chapters, runs
from suspension_lib.reproduction.pipeline import PipelineError, coerce_parameters


def cli(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k != "SUSPENSION_RESULTS_DIR"}
    return subprocess.run(
        [sys.executable, "-m", "suspension_lib.cli.main", *args],
        capture_output=True, text=True, cwd=cwd, timeout=600, env=env,
    )  # fmt: skip


def one_line(done: subprocess.CompletedProcess, code: int, *fragments: str) -> str:
    assert done.returncode == code, done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in done.stderr, done.stderr
    for fragment in fragments:
        assert fragment in lines[0], lines[0]
    return lines[0]


@pytest.mark.parametrize(
    ("key", "text", "ok"),
    [
        ("velocity_max_m_per_s", "1e-3", 0.001),  # YAML 1.1 would read this as text
        ("velocity_max_m_per_s", "nan", None),
        ("velocity_max_m_per_s", "[1]", None),
        ("travel_max_mm", "inf", None),
        ("param_sets", "[optt, optf]", ["optt", "optf"]),
        ("param_sets", "[1, 2]", None),
        ("param_sets", "optt", None),
    ],
)
def test_parameter_types_follow_the_default(key, text, ok):
    chapter = chapters.get("ch2")
    if ok is None:
        with pytest.raises(PipelineError, match=key):
            coerce_parameters(chapter, {key: text})
    else:
        assert coerce_parameters(chapter, {key: text})[key] == ok


def test_list_elements_are_checked():
    with pytest.raises(PipelineError, match="fig41_frequencies_hz"):
        coerce_parameters(chapters.get("ch4"), {"fig41_frequencies_hz": "[a, b, 3]"})
    assert coerce_parameters(chapters.get("ch4"), {"time_set": ""}) == {"time_set": ""}


def test_relative_paths_resolve_against_the_callers_folder(tmp_path):
    src = Path(chapters.get("ch2").source).parent.parent / "data" / "params" / "optt.yaml"
    (tmp_path / "mine.yaml").write_bytes(src.read_bytes())
    out = runs.check_inputs(chapters.get("ch4"), {"time_set": "mine.yaml"}, cwd=tmp_path)
    assert out["time_set"] == str((tmp_path / "mine.yaml").resolve())


@pytest.mark.parametrize(
    ("args", "fragments"),
    [
        (["-p", "time_set", "nope"], ("time_set", "unknown parameter set")),
        (["-p", "time_set", ""], ("time_set", "needs a set name")),
        (["-p", "time_set", "missing.yaml"], ("time_set", "not found")),
        (["-p", "time_mass_alternative", "zzz"], ("no alternative 'zzz'", "-p time_mass")),
        (["-p", "fig41_frequencies_hz", "[a, b, c]"], ("fig41_frequencies_hz",)),
        (["-p", "time_set", "optt", "-p", "time_set", "optf"], ("given twice",)),
        (["-p", "results_path", "x.json"], ("not a parameter",)),
    ],
)
def test_bad_run_input_is_one_line_and_starts_nothing(
    tmp_path, args, fragments, capfd, monkeypatch
):
    """In this process (:func:`support.cli.run_main`); the tests below run the console."""
    out = tmp_path / "out"
    done = run_main(capfd, monkeypatch, "run", "ch4", *args, "--out", str(out), cwd=tmp_path,
                    drop_env=("SUSPENSION_RESULTS_DIR",))  # fmt: skip
    one_line(done, 2, *fragments)
    assert not out.exists()


def test_out_must_be_a_folder(tmp_path):
    target = tmp_path / "file"
    target.write_text("keep")
    one_line(cli("run", "ch2", "--out", str(target), cwd=tmp_path), 2, "is a file")
    assert target.read_text() == "keep"


@pytest.mark.skipif(not Path("/proc/self").is_dir(), reason="needs Linux /proc")
def test_out_where_nothing_can_be_created_is_one_line_exit_2(tmp_path):
    # /proc refuses new files even to root, for whom os.access says "writable"
    one_line(cli("run", "ch2", "--out", "/proc/suspension-run", cwd=tmp_path), 2,
             "/proc/suspension-run: cannot create the output folder there")  # fmt: skip


def test_user_set_without_the_alternative_says_what_to_pass(tmp_path):
    done = cli("params", "new", "heavy", "--from", "optt", "--set", "mass_kg=35",
               "--out", "heavy.yaml", cwd=tmp_path)  # fmt: skip
    assert done.returncode == 0, done.stderr
    done = cli("run", "ch4", "-p", "time_set", "heavy.yaml", "--out", "o", cwd=tmp_path)
    one_line(done, 2, "set heavy has no alternative 'text'", "-p time_mass_alternative ''")


def test_rerun_records_what_it_used_and_compares_with_the_book(tmp_path):
    done = cli("params", "new", "heavy", "--from", "optt", "--set", "mass_kg=35",
               "--out", "heavy.yaml", cwd=tmp_path)  # fmt: skip
    assert done.returncode == 0, done.stderr
    done = cli("run", "ch2", "-p", "param_sets", "[optt, heavy.yaml]", "--out", "o", "--compare",
               cwd=tmp_path)  # fmt: skip
    assert done.returncode == 0, done.stderr
    assert "TCP without encryption" not in done.stderr
    assert "Your element with mimetype" not in done.stderr  # nbconvert on glue's outputs
    assert "ch2: " in done.stdout and " changed" in done.stdout
    doc = json.loads((tmp_path / "o" / "results.json").read_text())
    run = doc["run"]
    heavy = str((tmp_path / "heavy.yaml").resolve())
    assert run["parameters"]["param_sets"] == ["optt", heavy]
    entry = run["parameter_sets"]["param_sets"][heavy]
    assert entry["sha256"] == hashlib.sha256((tmp_path / "heavy.yaml").read_bytes()).hexdigest()
    assert entry["values"]["mass_kg"] == {"value": 35.0, "unit": "kg"}
    assert run["library_version"] and run["source_sha256"]
    assert run["git"] is None or len(run["git"]["commit"]) == 40
    done = cli("compare", "o", "--json", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    cmp = json.loads(done.stdout)
    assert cmp["chapter"] == "ch2" and sum(cmp["counts"].values()) == len(cmp["rows"])


def test_a_failing_cell_keeps_the_partial_notebook_and_the_folder_reusable(tmp_path):
    out = tmp_path / "o"
    done = cli("run", "ch4", "-p", "fig41_frequencies_hz", "[1, 2]", "--out", "o", cwd=tmp_path)
    line = one_line(done, 1, "ch4_system failed in cell", "ValueError")
    assert "failed/ch4_system.ipynb" in line
    assert sorted(p.name for p in out.iterdir()) == ["failed"]
    assert (out / "failed" / "ch4_system.ipynb").is_file()
    done = cli("run", "ch2", "--out", "o", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert not (out / "failed").exists() and (out / "results.json").is_file()


def test_compare_finds_a_changed_value(tmp_path):
    published = book_dir() / "results" / "ch2.json"
    doc = json.loads(published.read_text())
    claim = next(c for c in doc["claims"] if isinstance(c["reproduced"], float))
    claim["reproduced"] = claim["reproduced"] * 2 + 1
    rerun = tmp_path / "results.json"
    rerun.write_text(json.dumps(doc))
    result = runs.compare(tmp_path)
    changed = [r for r in result.rows if r.status == "changed"]
    assert [r.id for r in changed] == [claim["id"]]
    assert changed[0].change == pytest.approx(claim["reproduced"] - changed[0].published)
    assert claim["id"] in result.to_text(only_changes=True)


def test_compare_refuses_what_is_not_a_results_file(tmp_path):
    with pytest.raises(runs.ParameterError, match="no results.json"):
        runs.compare(tmp_path)


def test_the_executed_notebook_is_written_once_the_run_ends(tmp_path, monkeypatch):
    """Nothing half-written: while its cells run, a chapter's output notebook does not exist
    (papermill's default saves it before and after every cell: ~90 writes of the whole
    notebook for chapter 7, 0.7 s of a 12 s run)."""
    import nbformat

    from suspension_lib.reproduction import pipeline

    source = tmp_path / "source"
    source.mkdir()
    probe = "import pathlib\nprint('written before the end:', pathlib.Path('probe.ipynb').exists())"
    nb = nbformat.v4.new_notebook(
        cells=[
            nbformat.v4.new_code_cell("results_path = None", metadata={"tags": ["parameters"]}),
            nbformat.v4.new_code_cell(probe),
        ]
    )
    nbformat.write(nb, source / "probe.ipynb")
    monkeypatch.setattr(chapters, "notebooks_dir", lambda: source)
    chapter = chapters.Chapter(key="probe", stem="probe", title="Probe", thesis_chapter=0)
    out = pipeline.execute_chapter(chapter, tmp_path / "out" / "probe.ipynb")
    printed = "".join(o.get("text", "") for o in nbformat.read(out, as_version=4).cells[-1].outputs)
    assert printed == "written before the end: False\n"


def test_a_run_without_results_fails_loudly(tmp_path, monkeypatch):
    """A notebook that wrote no results.json (e.g. SUSPENSION_RESULTS_DIR redirected it) is a
    failure, not a run whose ``results`` path does not exist."""
    from suspension_lib.reproduction import pipeline

    monkeypatch.setattr(pipeline, "execute_chapter", lambda *args, **kwargs: None)
    with pytest.raises(runs.ChapterFailed, match="wrote no results.json .*SUSPENSION_RESULTS_DIR"):
        pipeline.run_chapter(chapters.get("ch2"), {}, out_dir=tmp_path / "o")


def test_every_set_parameter_of_a_chapter_is_checked_before_the_kernel():
    # ch3's physical damper sets are checked like the thesis's: a bad name is one line.
    ch3 = chapters.get("ch3")
    defaults = chapters.notebook_parameters(ch3)
    for name in ch3.sets:
        assert name in defaults, f"{name} is not a parameter of {ch3.stem}"
    with pytest.raises(runs.ParameterError, match="shock_physical_set: zzz"):
        runs.check_inputs(ch3, {"shock_physical_set": "zzz"})
    # every notebook parameter named *_set or *_sets is declared in its chapter's spec
    for chapter in chapters.CHAPTERS:
        if not chapter.available:
            continue
        named = {k for k in chapters.notebook_parameters(chapter) if k.endswith(("_set", "_sets"))}
        assert named <= set(chapter.sets), (chapter.key, named - set(chapter.sets))


def test_book_chapters_option_refuses_an_unknown_chapter():
    r = subprocess.run(
        [sys.executable, "-m", "suspension_lib.cli.main", "book", "--chapters", "ch2,ch9"],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 2
    assert r.stderr.strip().splitlines() == [
        "suspension: error: --chapters: ch9: unknown chapter; chapters: "
        + ", ".join(c.key for c in chapters.CHAPTERS)
    ]


@pytest.mark.parametrize("key", [c.key for c in chapters.available()])
def test_notebook_parameters_are_papermills(key):
    """The parameters the CLI checks are those papermill finds and injects into."""
    import ast

    import papermill

    chapter = chapters.get(key)
    theirs = {}
    for name, spec in papermill.inspect_notebook(str(chapter.source)).items():
        try:
            theirs[name] = ast.literal_eval(spec["default"])
        except (ValueError, SyntaxError):
            theirs[name] = spec["default"]
    ours = chapters.notebook_parameters(chapter)
    assert list(ours) == list(theirs) and ours == theirs


def test_the_rerun_page_shows_what_nbconvert_shows(tmp_path):
    """:func:`pipeline.render_html` skips nbconvert's BeautifulSoup pass: the page must still
    show the same text, tables and figures as nbconvert's own exporter, with the remote
    scripts off and every figure described (its alternative text)."""
    import base64
    import io

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import nbformat
    from bs4 import BeautifulSoup
    from nbconvert import HTMLExporter

    from suspension_lib.reproduction import pipeline

    fig, ax = plt.subplots(figsize=(1, 1))
    ax.plot([0, 1])
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    plt.close(fig)
    png = base64.b64encode(buf.getvalue()).decode("ascii")
    v4 = nbformat.v4
    table = {"text/html": "<table><tr><td>1.5</td></tr></table>", "text/plain": "t"}
    alt = {"image/png": {"alt": "given"}}
    cells = [
        v4.new_markdown_cell("# Title\n\nText with $x^2$ & <b>bold</b>."),
        v4.new_code_cell("plot()", outputs=[v4.new_output("display_data", {"image/png": png})]),
        v4.new_code_cell(
            "table()", outputs=[v4.new_output("execute_result", table, execution_count=1)]
        ),
        v4.new_code_cell(
            "described()", outputs=[v4.new_output("display_data", {"image/png": png}, metadata=alt)]
        ),
    ]
    path = tmp_path / "page.ipynb"
    nbformat.write(v4.new_notebook(cells=cells), path)
    before = path.read_bytes()
    ours = BeautifulSoup(pipeline.render_html(path).read_text(encoding="utf-8"), "html.parser")
    assert path.read_bytes() == before  # the alternative texts do not go into the notebook
    nbconvert = pipeline._html_exporter(soup_pass=True)
    assert type(nbconvert) is HTMLExporter  # nbconvert's own class, its pass included
    body, _ = nbconvert.from_notebook_node(nbformat.read(path, as_version=4))
    theirs = BeautifulSoup(body, "html.parser")
    assert ours.get_text() == theirs.get_text()
    assert [i["src"] for i in ours.find_all("img")] == [i["src"] for i in theirs.find_all("img")]
    assert [i["alt"] for i in ours.find_all("img")] == ["Figure 1 of page", "given"]
    assert len(ours.find_all("table")) == len(theirs.find_all("table")) == 1
    assert not [s for s in ours.find_all("script") if s.get("src", "").startswith("http")]
