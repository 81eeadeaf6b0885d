"""One figure style for the whole book; the thesis value drawn beside ours.

Every chapter plots through these helpers so that figures look alike: our results as solid
lines, thesis values as open black markers (:data:`THESIS_STYLE`), axes always labelled
with units.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import matplotlib as mpl
import matplotlib.pyplot as plt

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


def apply_style() -> None:
    """Apply :data:`STYLE` to matplotlib (idempotent)."""
    mpl.rcParams.update(STYLE)


def figure(ncols: int = 1, nrows: int = 1, **kwargs: Any) -> tuple[plt.Figure, Any]:
    """A new figure in the book style; returns ``(fig, axes)`` like :func:`plt.subplots`."""
    apply_style()
    width, height = STYLE["figure.figsize"]
    kwargs.setdefault(
        "figsize", (width * (1 + 0.55 * (ncols - 1)), height * (1 + 0.8 * (nrows - 1)))
    )
    kwargs.setdefault("layout", "constrained")
    return plt.subplots(nrows, ncols, **kwargs)


def label(ax: Any, xlabel: str, ylabel: str, title: str | None = None) -> Any:
    """Label both axes (include the unit in brackets, e.g. ``"travel z [mm]"``)."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    return ax


def thesis_points(
    ax: Any, x: Sequence[float], y: Sequence[float], label: str = "thesis", **kw: Any
) -> Any:
    """Draw published thesis values as open black markers beside our curves."""
    style = {**THESIS_STYLE, "label": label, **kw}
    return ax.plot(x, y, **style)


def thesis_line(ax: Any, value: float, label: str = "thesis", axis: str = "y", **kw: Any) -> Any:
    """Draw a single published value as a dashed black reference line."""
    style = {"color": "black", "linestyle": "--", "linewidth": 1.0, "label": label, **kw}
    return ax.axhline(value, **style) if axis == "y" else ax.axvline(value, **style)


def figure3d(**kwargs: Any) -> tuple[plt.Figure, Any]:
    """A new figure in the book style with one 3-D axes (response surfaces)."""
    apply_style()
    kwargs.setdefault("figsize", (STYLE["figure.figsize"][0], STYLE["figure.figsize"][1] * 1.3))
    fig = plt.figure(layout="constrained", **kwargs)
    return fig, fig.add_subplot(projection="3d")
