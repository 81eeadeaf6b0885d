"""The book pipeline: papermill executes the chapter notebooks, Jupyter Book builds the HTML.

``suspension book`` (and ``make book``) executes every available chapter source in
``notebooks/`` into ``book/chapters/`` (committed, with outputs: the published results),
writes ``book/scorecard.md`` from ``book/results/*.json`` and builds ``_build/html`` with
execution off and warnings as errors. ``suspension run`` executes one chapter with new
parameters into its own folder under ``runs/`` and never touches ``book/``.
"""

from __future__ import annotations

import datetime as _dt
import json
import math
import os
import shutil
import subprocess
import sys
import warnings
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from suspension_lib._resources import book_dir, checkout_root, load_yaml, require_checkout
from suspension_lib.params._input import unwritable_folder
from suspension_lib.reproduction import chapters as chapters_mod
from suspension_lib.reproduction.chapters import Chapter, notebook_parameters, source_digest
from suspension_lib.reproduction.kernels import kernel_config, kernel_sockets
from suspension_lib.reproduction.runs import ChapterFailed, check_inputs, dumps_strict, run_record
from suspension_lib.reproduction.scorecard import RESULTS_DIR_ENV, render_markdown, results_dir

KERNEL_NAME = "python3"
#: Metadata key in an executed notebook recording what it was executed from.
METADATA_KEY = "suspension"


#: Subfolder of a run folder that keeps the partial notebook of a failed run.
FAILED_DIR = "failed"


class PipelineError(RuntimeError):
    """A chapter could not be run as asked (bad parameter, bad output folder).

    Examples
    --------
    >>> from suspension_lib.reproduction import chapters, pipeline
    >>> pipeline.coerce_parameters(chapters.get("ch2"), {"colour": "red"})  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    suspension_lib...PipelineError: colour: not a parameter of ch2; ...
    """


def _number(value: Any) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


def _numbers(value: Any) -> Any:
    """YAML 1.1 reads ``1e-3`` as text: read such scalars (also inside lists) as numbers."""
    if isinstance(value, str):
        try:
            return float(value)
        except ValueError:
            return value
    if isinstance(value, list):
        return [_numbers(v) for v in value]
    return value


def _matches(default: Any, value: Any) -> bool:
    """Whether a parsed ``-p`` value has the type of the parameter's default."""
    if isinstance(default, bool):
        return isinstance(value, bool)
    if _number(default):
        return _number(value) and math.isfinite(float(value))
    if isinstance(default, str):
        return isinstance(value, str)
    if default is None:
        return True
    if isinstance(default, list | tuple):
        if not isinstance(value, list):
            return False
        kinds = {type(d) for d in default}
        if default and all(_number(d) for d in default):
            return all(_number(v) and math.isfinite(float(v)) for v in value)
        if kinds == {str}:
            return all(isinstance(v, str) for v in value)
        return True
    if isinstance(default, dict):
        return isinstance(value, dict) and set(value) <= set(default)
    return True


def coerce_parameters(chapter: Chapter, raw: Mapping[str, str]) -> dict[str, Any]:
    """Check ``-p KEY VALUE`` pairs against the chapter's parameters and parse the values.

    Values are read as YAML scalars or lists (``42``, ``0.5``, ``optt``, ``[1, 2]``); a value
    must have the type of the parameter's default: a finite number for a number, a list of
    numbers for a list of numbers, a list of names for a list of names, a mapping with the
    default's keys for a mapping. A string parameter takes the text as it is (``""`` too).

    Raises
    ------
    PipelineError
        On an unknown parameter (listing the valid ones) or a value of the wrong type.

    Examples
    --------
    >>> from suspension_lib.reproduction import chapters, pipeline
    >>> ch2 = chapters.get("ch2")
    >>> pipeline.coerce_parameters(ch2, {"param_sets": "[optt]", "travel_max_mm": "300"})
    {'param_sets': ['optt'], 'travel_max_mm': 300}
    >>> pipeline.coerce_parameters(ch2, {"travel_max_mm": "long"})  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    suspension_lib...PipelineError: travel_max_mm: expected a float ...
    """
    import yaml

    defaults = notebook_parameters(chapter)
    parsed: dict[str, Any] = {}
    for key, text in raw.items():
        if key not in defaults or key == "results_path":
            valid = sorted(k for k in defaults if k != "results_path")
            raise PipelineError(
                f"{key}: not a parameter of {chapter.key}; valid: {', '.join(valid)}"
            )
        default = defaults[key]
        if isinstance(default, str):
            parsed[key] = text
            continue
        try:
            value = _numbers(load_yaml(text))
        except yaml.YAMLError:
            value = text
        if isinstance(default, int) and not isinstance(default, bool) and _number(value):
            value = int(value) if float(value).is_integer() else value
        if not _matches(default, value):
            raise PipelineError(
                f"{key}: expected a {type(default).__name__} like the default {default!r} "
                f"(got {text!r})"
            )
        parsed[key] = value
    return parsed


def execute_chapter(
    chapter: Chapter,
    output: Path,
    parameters: Mapping[str, Any] | None = None,
    results_name: str | None = None,
    progress: bool = False,
) -> Path:
    """Execute a chapter's source notebook with papermill.

    Parameters
    ----------
    chapter : Chapter
    output : Path
        The executed notebook to write; the kernel runs in its folder.
    parameters : mapping, optional
        Values for the parameters cell (already checked by :func:`coerce_parameters`).
    results_name : str, optional
        Path of the results file, relative to ``output``'s folder (passed to the notebook
        as ``results_path``).
    progress : bool
        Show papermill's progress bar.

    Examples
    --------
    >>> from pathlib import Path
    >>> from suspension_lib.reproduction import chapters, pipeline
    >>> ch2 = chapters.get("ch2")
    >>> out = Path("runs") / "ch2" / f"{ch2.stem}.ipynb"
    >>> pipeline.execute_chapter(ch2, out, {"param_sets": ["optt"]})  # doctest: +SKIP
    PosixPath('runs/ch2/ch2_models.ipynb')
    """
    import logging

    import nbformat
    import papermill

    # Tearing a kernel down after a failed cell can make tornado log a ZMQ error of the
    # closed socket ("Socket operation on non-socket"): noise, not the failure, and it would
    # break the one-line error of `suspension run`.
    for name in ("tornado", "tornado.general", "tornado.application", "asyncio"):
        logging.getLogger(name).setLevel(logging.CRITICAL)
    output.parent.mkdir(parents=True, exist_ok=True)
    params = dict(parameters or {})
    if results_name is not None:
        params["results_path"] = results_name
    with kernel_sockets() as next_kernel:  # not TCP ports: see reproduction.kernels
        papermill.execute_notebook(
            str(chapter.source),
            str(output),
            parameters=params,
            kernel_name=KERNEL_NAME,
            cwd=str(output.parent),
            progress_bar=progress,
            log_output=False,
            report_mode=False,
            # Written once, when the run ends or a cell fails (papermill writes the partial
            # notebook before raising), not before and after every cell: nothing half-written
            # in the output folder, and ~90 writes of the whole notebook fewer for chapter 7
            # (11.0 s against 11.7 s of its user-set run, two runs each).
            request_save_on_cell_execute=False,
            config=kernel_config(next_kernel()),
        )
    nb = nbformat.read(output, as_version=4)
    nb.metadata.pop("papermill", None)  # timings and absolute paths: not reproducible
    nb.metadata[METADATA_KEY] = {"chapter": chapter.key, "source_sha256": source_digest(chapter)}
    for index, cell in enumerate(nb.cells):
        cell.metadata.pop("papermill", None)
        cell.metadata.pop("execution", None)
        if "injected-parameters" in cell.metadata.get("tags", []):
            cell["id"] = f"injected-parameters-{index}"  # papermill's id is random
        if cell.cell_type == "code":
            cell.outputs = [o for o in cell.outputs if not _is_object_repr(o)]
            _present(cell)
    nbformat.write(nb, output)
    return output


#: Tags the book reads (myst-nb): code inputs collapsed, papermill's injected cell removed.
HIDE_INPUT = "hide-input"
REMOVE_CELL = "remove-cell"


def _present(cell: Any) -> None:
    """Tag a code cell for the book: the input collapsed (a click shows it), and papermill's
    injected-parameters cell removed (the parameters cell already shows the defaults; a
    rerun's values are in its ``results.json``)."""
    tags = list(cell.metadata.get("tags", []))
    if "injected-parameters" in tags:
        wanted = REMOVE_CELL
    elif any(t.startswith("remove") or t.startswith("hide") for t in tags):
        return
    else:
        wanted = HIDE_INPUT
    if wanted not in tags:
        cell.metadata["tags"] = [*tags, wanted]


def _is_object_repr(output: Any) -> bool:
    """An ``execute_result`` that only shows an object's address (``<matplotlib... at 0x..>``):
    noise on the page and a needless difference between two executions."""
    if output.get("output_type") != "execute_result":
        return False
    data = output.get("data", {})
    text = "".join(data.get("text/plain", ""))
    if set(data) != {"text/plain"}:
        return False
    return (text.lstrip("[").startswith("<") and " at 0x" in text) or text.startswith("Text(")


def build_book(
    execute: bool = True,
    quiet: bool = False,
    progress: bool = False,
    only: Sequence[str] | None = None,
) -> Path:
    """Execute the chapters (optional), write the scorecard page and build the HTML.

    Parameters
    ----------
    execute : bool
        Execute the chapter notebooks into ``book/chapters`` first.
    quiet, progress : bool
        Less output; papermill's progress bar.
    only : sequence of str, optional
        Execute only these chapters (keys, stems or thesis numbers, :func:`chapters.get`);
        the others keep their published notebooks.

    Returns
    -------
    Path
        The built ``index.html``.

    Examples
    --------
    >>> from suspension_lib.reproduction import pipeline
    >>> index = pipeline.build_book(execute=False, quiet=True)  # minutes  # doctest: +SKIP
    >>> index.parts[-3:]  # doctest: +SKIP
    ('_build', 'html', 'index.html')
    """
    if execute:
        selected = chapters_mod.available()
        if only is not None:
            keys = {chapters_mod.get(name).key for name in only}
            selected = [c for c in selected if c.key in keys]
        for chapter in selected:
            if not quiet:
                print(f"executing {chapter.stem}.ipynb", file=sys.stderr)
            execute_chapter(
                chapter,
                book_dir() / "chapters" / f"{chapter.stem}.ipynb",
                results_name=f"../results/{chapter.key}.json",
                progress=progress,
            )
    write_scorecard()
    build_html(quiet=quiet)
    index = require_checkout("building the book") / "_build" / "html" / "index.html"
    if not index.is_file():
        raise PipelineError("the book build did not produce _build/html/index.html")
    return index


def write_scorecard() -> Path:
    """Write ``book/scorecard.md`` from the published results files.

    Examples
    --------
    >>> from suspension_lib.reproduction import pipeline
    >>> from suspension_lib.reproduction import scorecard
    >>> scorecard.render_markdown(scorecard.results_dir()).splitlines()[0]
    '# Reproduction scorecard'
    >>> pipeline.write_scorecard().name  # writes book/scorecard.md  # doctest: +SKIP
    'scorecard.md'
    """
    path = book_dir() / "scorecard.md"
    text = render_markdown(results_dir())
    if not path.is_file() or path.read_text(encoding="utf-8") != text:
        path.write_text(text, encoding="utf-8")  # unchanged: no rebuild of the page
    return path


def build_html(quiet: bool = False) -> None:
    """Run ``jupyter-book build`` on the checkout root with warnings as errors.

    Examples
    --------
    >>> from suspension_lib.reproduction import pipeline
    >>> pipeline.build_html(quiet=True)  # jupyter-book, a minute  # doctest: +SKIP
    """
    jb = Path(sys.executable).with_name("jupyter-book")
    root = require_checkout("building the book")
    cmd = [str(jb), "build", str(root), "--builder", "html", "-W", "--keep-going"]
    if quiet:
        cmd.append("--quiet")
    done = subprocess.run(cmd, capture_output=quiet, text=True)
    if done.returncode != 0:
        if quiet:
            sys.stderr.write(done.stdout[-5000:] + done.stderr[-5000:])
        raise PipelineError(f"jupyter-book build failed (exit {done.returncode})")


def default_run_dir(chapter: Chapter) -> Path:
    """``runs/<chapter>-<timestamp>/`` under the current folder.

    Examples
    --------
    >>> from suspension_lib.reproduction import chapters, pipeline
    >>> d = pipeline.default_run_dir(chapters.get("ch4"))
    >>> d.parent.name, d.name.startswith("ch4-")
    ('runs', True)
    """
    stamp = _dt.datetime.now().strftime("%Y%m%d-%H%M%S")
    return Path("runs") / f"{chapter.key}-{stamp}"


def _prepare_out_dir(out_dir: Path) -> Path:
    """The run folder, checked before anything runs: not inside the book, not a file, empty
    (or holding only a ``failed/`` folder from an earlier failed run), and writable."""
    out = out_dir.expanduser().resolve()
    root = checkout_root()
    if root is not None:
        book = (root / "book").resolve()
        if out == book or book in out.parents:
            raise PipelineError(f"{out_dir}: a rerun never writes into the published book ({book})")
    if out.exists() and not out.is_dir():
        raise PipelineError(f"{out_dir}: is a file; --out needs a folder")
    if out.is_dir() and any(p.name != FAILED_DIR for p in out.iterdir()):
        raise PipelineError(f"{out_dir}: output folder exists and is not empty")
    parent = next((p for p in (out, *out.parents) if p.exists()), None)
    reason = "not a folder" if parent is None or not parent.is_dir() else unwritable_folder(parent)
    if reason:
        raise PipelineError(f"{out_dir}: cannot create the output folder there ({reason})")
    return out


def _failure(exc: Exception, out: Path, notebook: Path) -> ChapterFailed:
    """Move the partial notebook to ``out/failed/`` and describe the failing cell in one line."""
    failed = out / FAILED_DIR
    failed.mkdir(parents=True, exist_ok=True)
    kept = failed / notebook.name
    if notebook.is_file():
        os.replace(notebook, kept)
    for leftover in out.iterdir():
        if leftover.name != FAILED_DIR:
            shutil.rmtree(leftover) if leftover.is_dir() else leftover.unlink()
    cell = getattr(exc, "exec_count", None)
    name = getattr(exc, "ename", type(exc).__name__)
    value = str(getattr(exc, "evalue", exc)).strip().splitlines()
    where = f"cell [{cell}]" if cell is not None else "a cell"
    return ChapterFailed(
        f"{notebook.stem} failed in {where}: {name}: {value[0] if value else ''} "
        f"(partial notebook: {kept})"
    )


def run_chapter(
    chapter: Chapter,
    parameters: Mapping[str, str],
    out_dir: Path | None = None,
    progress: bool = False,
    cwd: Path | None = None,
) -> dict[str, Path]:
    """Rerun one chapter with new parameters into its own folder (never into ``book/``).

    Every input is checked before a kernel starts (:func:`coerce_parameters`,
    :func:`~suspension_lib.reproduction.runs.check_inputs`: parameter types, sets,
    alternatives, relative paths resolved against ``cwd``). The results file gets a ``run``
    record of what was used (:func:`~suspension_lib.reproduction.runs.run_record`).

    Parameters
    ----------
    chapter : Chapter
    parameters : mapping of str to str
        Raw ``-p KEY VALUE`` pairs; checked against the notebook's parameters cell.
    out_dir : Path, optional
        Output folder; :func:`default_run_dir` if omitted. It must not lie inside ``book/``
        and must be empty or new (a ``failed/`` folder of an earlier run is replaced).
    cwd : Path, optional
        The caller's folder for relative file names (default: the current one).

    Returns
    -------
    dict
        Paths of the executed ``notebook``, its ``html`` render and the ``results`` file.

    Raises
    ------
    PipelineError, ParameterError
        Bad input, before anything runs.
    ChapterFailed
        A cell raised; the partial notebook is kept in ``out/failed/``.

    Examples
    --------
    >>> from suspension_lib import _resources
    >>> from suspension_lib.reproduction import chapters, pipeline
    >>> ch2 = chapters.get("ch2")
    >>> from pathlib import Path
    >>> p = {"travel_max_mm": "300"}
    >>> pipeline.run_chapter(ch2, p, out_dir=_resources.book_dir() / "x")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    suspension_lib...PipelineError: .../book/x: a rerun never writes into ...
    >>> runs = pipeline.run_chapter(ch2, p, out_dir=Path("runs/ch2"))  # a minute  # doctest: +SKIP
    >>> sorted(runs)  # doctest: +SKIP
    ['html', 'notebook', 'results']
    """
    import papermill

    params = check_inputs(chapter, coerce_parameters(chapter, parameters), cwd)
    out = _prepare_out_dir(out_dir or default_run_dir(chapter))
    shutil.rmtree(out / FAILED_DIR, ignore_errors=True)
    notebook = out / f"{chapter.stem}.ipynb"
    try:
        execute_chapter(
            chapter, notebook, parameters=params, results_name="results.json", progress=progress
        )
    except papermill.PapermillExecutionError as exc:
        raise _failure(exc, out, notebook) from None
    results = out / "results.json"
    if not results.is_file():
        raise ChapterFailed(
            f"{chapter.stem} wrote no {results.name} in {out}"
            + (
                f" ({RESULTS_DIR_ENV} is set: unset it for a rerun)"
                if os.environ.get(RESULTS_DIR_ENV)
                else ""
            )
        )
    document = json.loads(results.read_text(encoding="utf-8"))
    document["run"] = run_record(chapter, params)
    tmp = results.with_suffix(".json.tmp")
    tmp.write_text(dumps_strict(document) + "\n", encoding="utf-8")
    os.replace(tmp, results)
    html = render_html(notebook)
    return {"notebook": notebook, "html": html, "results": results}


#: Alternative text of a rerun's figure in its HTML (``{k}``: the figure's number, ``{stem}``:
#: the chapter's file name). nbconvert's exporter gives every image without one a generic text
#: ("No description has been provided for this image").
FIGURE_ALT = "Figure {k} of {stem}"


def _html_exporter(soup_pass: bool = False) -> Any:
    """nbconvert's classic HTML exporter, no remote scripts, without its BeautifulSoup pass
    over the page (``soup_pass=True``: nbconvert's ``HTMLExporter`` as it is, the same
    configuration; the reference of the test and of ``benchmarks/bench_render.py``).

    ``HTMLExporter.from_notebook_node`` renders the template, then parses the whole page
    with BeautifulSoup (``html.parser``, the figures' base64 data included) to give images
    without one an ``alt`` attribute and the cells of the *lab* template a ``tabindex``, and
    serializes it again. The classic template has no such cells, and :func:`render_html`
    gives each figure its alternative text through the output's metadata, which the
    template writes (``get_metadata('alt', 'image/png')``); the pass then changes nothing
    but the serialization. On chapter 7's rerun it took 0.5-0.9 s of a render of 0.8-1.2 s
    (three renders each, the same process); ``tests/test_runs.py`` checks that the page
    shows the same text and images as nbconvert's own.
    """
    from nbconvert import HTMLExporter
    from nbconvert.exporters.templateexporter import TemplateExporter
    from nbconvert.filters.highlight import Highlight2HTML
    from nbconvert.filters.widgetsdatatypefilter import WidgetsDataTypeFilter

    class _Exporter(HTMLExporter):
        def from_notebook_node(self, nb: Any, resources: Any = None, **kw: Any) -> Any:
            # HTMLExporter.from_notebook_node (nbconvert 7.18) up to the template, then the
            # page as the template wrote it.
            langinfo = nb.metadata.get("language_info", {})
            lexer = langinfo.get("pygments_lexer", langinfo.get("name", None))
            highlight = self.filters.get(
                "highlight_code", Highlight2HTML(pygments_lexer=lexer, parent=self)
            )
            resources = self._init_resources(resources)
            data_type = WidgetsDataTypeFilter(
                notebook_metadata=self._nb_metadata, parent=self, resources=resources
            )
            self.register_filter("highlight_code", highlight)
            self.register_filter("filter_data_type", data_type)
            return TemplateExporter.from_notebook_node(self, nb, resources, **kw)

    exporter = (HTMLExporter if soup_pass else _Exporter)(template_name="classic")
    exporter.mathjax_url = ""  # no script from outside; math stays as TeX source
    exporter.require_js_url = ""
    exporter.jquery_url = ""
    return exporter


def _figure_alt_texts(nb: Any, stem: str) -> None:
    """Give every image output without alternative text :data:`FIGURE_ALT` (in place)."""
    k = 0
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        for out in cell.get("outputs", []):
            for mime in ("image/png", "image/jpeg"):
                if mime in out.get("data", {}):
                    k += 1
                    meta = out.setdefault("metadata", {}).setdefault(mime, {})
                    if not (meta.get("alt") or out["metadata"].get("alt")):
                        meta["alt"] = FIGURE_ALT.format(k=k, stem=stem)


def render_html(notebook: Path) -> Path:
    """Render an executed notebook to a standalone HTML file beside it (no remote scripts).

    nbconvert's classic template (:func:`_html_exporter`); every figure has alternative text
    (:data:`FIGURE_ALT` where the notebook gives none). The notebook file is not changed.

    Examples
    --------
    >>> import nbformat
    >>> from pathlib import Path
    >>> from suspension_lib.reproduction import pipeline
    >>> nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell("# Hello")])
    >>> nbformat.write(nb, "hello.ipynb")
    >>> html = pipeline.render_html(Path("hello.ipynb"))
    >>> html.name, "Hello" in html.read_text(encoding="utf-8")
    ('hello.html', True)
    """
    import nbformat

    nb = nbformat.read(notebook, as_version=4)
    _figure_alt_texts(nb, notebook.stem)
    with warnings.catch_warnings():
        # glue's papermill.record outputs have no HTML form; the glued value is shown where
        # the book uses it, so nbconvert's "not able to be represented" is no news to a user.
        warnings.filterwarnings(
            "ignore", message="Your element with mimetype", category=UserWarning
        )
        body, _ = _html_exporter().from_notebook_node(nb)
    html = notebook.with_suffix(".html")
    html.write_text(body, encoding="utf-8")
    return html
