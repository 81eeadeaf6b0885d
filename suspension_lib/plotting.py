"""One figure style for the whole book; the thesis value drawn beside ours.

Every chapter plots through these helpers so that figures look alike: our results as solid
lines, thesis values as open black markers (:data:`THESIS_STYLE`), axes always labelled in
the book's style: quantity, symbol, unit in square brackets (``"frequency f [Hz]"``,
``"transmissibility TR [-]"``). The result objects' ``plot`` methods label their axes this
way; a chapter notebook only adds titles and annotations.
"""

from __future__ import annotations

import base64
import functools
import io
import sys
from collections.abc import Sequence
from typing import Any

import matplotlib as mpl
import matplotlib.pyplot as plt
from matplotlib.figure import Figure
from matplotlib.layout_engine import ConstrainedLayoutEngine

STYLE: dict[str, Any] = {
    "figure.figsize": (6.4, 4.0),
    "figure.dpi": 100,
    "savefig.dpi": 100,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "axes.titlesize": 11,
    "axes.labelsize": 10,
    "legend.fontsize": 9,
    "legend.frameon": False,
    "lines.linewidth": 1.6,
    "font.family": "DejaVu Sans",
    "svg.hashsalt": "suspension_lib",
}
"""Matplotlib rc settings shared by every figure."""

THESIS_STYLE: dict[str, Any] = {
    "marker": "o",
    "markerfacecolor": "none",
    "markeredgecolor": "black",
    "color": "black",
    "linestyle": "none",
    "markersize": 6,
    "label": "thesis",
}
"""How a published thesis value is drawn."""


def _png_drawn_once(fig: Any, shown_before: Any) -> str | None:
    """The PNG (base64) a kernel shows for ``fig``: drawn once, when constrained layout
    placed it; otherwise what ``shown_before`` (the inline backend's formatter) gives.

    IPython's inline backend shows a figure as ``print_figure(fig, bbox_inches="tight")``.
    For a figure with a layout engine Matplotlib then draws it twice: once without rendering,
    in which the layout runs and every artist is placed, then (after measuring the extent of
    every artist for the tight box, a third pass over the ticks and texts) once more for the
    pixels. Constrained layout already keeps every artist inside the canvas, at its pad from
    the edge (all 38 figures of the book, checked 2026-12-25: the tight box is the canvas
    less 0.04 in all round, except the 3-D surfaces, whose box leaves 0.75 in of empty
    canvas on the left), so the canvas is the figure: ``canvas.print_png`` draws it once, the
    layout running inside that draw, and encodes the pixels. The image is the canvas, 640 x
    400 pixels for :func:`figure` (the tight crop with its 0.1 in pad gave 651 x 411).
    ``benchmarks/bench_figure_png.py`` times both ways on chapter runs.
    """
    if not fig.axes or not isinstance(fig.get_layout_engine(), ConstrainedLayoutEngine):
        return shown_before(fig)
    png = io.BytesIO()
    fig.canvas.print_png(png)
    return base64.b64encode(png.getvalue()).decode("ascii")


def _draw_each_figure_once() -> None:
    """In an IPython kernel with the inline backend, draw each figure once, for its PNG.

    After every cell IPython runs its ``post_execute`` callbacks in the order they were
    registered. When pyplot first resolves the inline backend it registers its REPL hook
    (``matplotlib.pyplot._draw_all_if_interactive``) and then the backend's
    ``matplotlib_inline.backend_inline.flush_figures``. The hook draws every stale figure
    onto its canvas, a render nothing shows; the flush then shows each figure (its PNG) and
    closes it. Moving the flush in front of the hook leaves the hook no figure to draw
    (closed, or not stale once shown), so each figure is drawn only for its PNG, and
    :func:`_png_drawn_once` (registered as the kernel's PNG formatter of figures) draws it
    once for that. Outside IPython, or with another backend, this does nothing (IPython is
    never imported here).

    Each figure was drawn three times (the hook, then the two passes of ``print_figure``
    with ``bbox_inches="tight"``), now once; ``benchmarks/bench_figures.py`` times chapter
    runs with and without the reordering, ``benchmarks/bench_figure_png.py`` with and without
    the formatter.
    """
    ipython = sys.modules.get("IPython")
    shell = ipython.get_ipython() if ipython is not None else None
    if shell is None:
        return
    callbacks = shell.events.callbacks.get("post_execute", [])
    names = [f"{getattr(f, '__module__', '')}.{getattr(f, '__qualname__', '')}" for f in callbacks]
    hook = "matplotlib.pyplot._draw_all_if_interactive"
    flush = "matplotlib_inline.backend_inline.flush_figures"
    if hook in names and flush in names and names.index(flush) > names.index(hook):
        callbacks.insert(names.index(hook), callbacks.pop(names.index(flush)))
    png = shell.display_formatter.formatters.get("image/png")
    if png is None:
        return
    try:
        shown = png.lookup_by_type(Figure)
    except KeyError:  # the backend shows figures as something else
        return
    if getattr(shown, "func", None) is not _png_drawn_once:
        png.for_type(Figure, functools.partial(_png_drawn_once, shown_before=shown))


def apply_style() -> None:
    """Apply :data:`STYLE` to matplotlib (idempotent).

    Examples
    --------
    >>> import matplotlib as mpl
    >>> from suspension_lib import plotting
    >>> plotting.apply_style()
    >>> mpl.rcParams["axes.spines.top"]
    False
    """
    mpl.rcParams.update(STYLE)


def figure(ncols: int = 1, nrows: int = 1, **kwargs: Any) -> tuple[plt.Figure, Any]:
    """A new figure in the book style; returns ``(fig, axes)`` like :func:`plt.subplots`.

    Parameters
    ----------
    ncols, nrows : int, optional
        Panels; the figure grows with them.
    **kwargs
        Passed to :func:`matplotlib.pyplot.subplots` (``figsize`` and ``layout`` have
        book defaults).

    Returns
    -------
    tuple
        The figure and its axes (one Axes, or an array of them).

    Examples
    --------
    >>> from suspension_lib import plotting
    >>> fig, axes = plotting.figure(ncols=2)
    >>> len(axes), fig.get_size_inches().round(2).tolist()
    (2, [9.92, 4.0])
    """
    apply_style()
    width, height = STYLE["figure.figsize"]
    kwargs.setdefault(
        "figsize", (width * (1 + 0.55 * (ncols - 1)), height * (1 + 0.8 * (nrows - 1)))
    )
    kwargs.setdefault("layout", "constrained")
    made = plt.subplots(nrows, ncols, **kwargs)
    _draw_each_figure_once()
    return made


def label(ax: Any, xlabel: str, ylabel: str, title: str | None = None) -> Any:
    """Label both axes in the book style: quantity, symbol, unit in brackets.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes.
    xlabel, ylabel : str
        Axis labels, e.g. ``"travel z [mm]"``, ``"transmissibility TR [-]"``.
    title : str, optional
        Axes title (left unchanged if ``None`` or empty).

    Returns
    -------
    matplotlib.axes.Axes
        ``ax``.

    Examples
    --------
    >>> from suspension_lib import plotting
    >>> _, ax = plotting.figure()
    >>> plotting.label(ax, "frequency f [Hz]", "transmissibility TR [-]").get_xlabel()
    'frequency f [Hz]'
    """
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    return ax


def thesis_points(
    ax: Any, x: Sequence[float], y: Sequence[float], label: str = "thesis", **kw: Any
) -> Any:
    """Draw published thesis values as open black markers beside our curves.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes.
    x, y : sequence of float
        The published points.
    label : str, optional
        Legend label.
    **kw
        Overrides of :data:`THESIS_STYLE`.

    Returns
    -------
    list of matplotlib.lines.Line2D

    Examples
    --------
    >>> from suspension_lib import plotting
    >>> _, ax = plotting.figure()
    >>> (line,) = plotting.thesis_points(ax, [1, 2], [10.0, 20.0])
    >>> line.get_marker(), line.get_label()
    ('o', 'thesis')
    """
    style = {**THESIS_STYLE, "label": label, **kw}
    return ax.plot(x, y, **style)


def thesis_line(ax: Any, value: float, label: str = "thesis", axis: str = "y", **kw: Any) -> Any:
    """Draw a single published value as a dashed black reference line.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes.
    value : float
        The value.
    label : str, optional
        Legend label.
    axis : {"y", "x"}
        A horizontal line at ``y = value`` or a vertical one at ``x = value``.
    **kw
        Overrides of the style (e.g. ``linestyle=":"``).

    Returns
    -------
    matplotlib.lines.Line2D

    Examples
    --------
    >>> from suspension_lib import plotting
    >>> _, ax = plotting.figure()
    >>> plotting.thesis_line(ax, 2.8, "thesis: 2.8 m/s", axis="x").get_xdata()
    [2.8, 2.8]
    """
    style = {"color": "black", "linestyle": "--", "linewidth": 1.0, "label": label, **kw}
    return ax.axhline(value, **style) if axis == "y" else ax.axvline(value, **style)


def figure3d(**kwargs: Any) -> tuple[plt.Figure, Any]:
    """A new figure in the book style with one 3-D axes (response surfaces).

    Examples
    --------
    >>> from suspension_lib import plotting
    >>> fig, ax = plotting.figure3d()
    >>> ax.name
    '3d'
    """
    apply_style()
    kwargs.setdefault("figsize", (STYLE["figure.figsize"][0], STYLE["figure.figsize"][1] * 1.3))
    fig = plt.figure(layout="constrained", **kwargs)
    _draw_each_figure_once()
    return fig, fig.add_subplot(projection="3d")
