"""The library's plot methods (book label style, what they draw) and the helpers moved out of
the chapter notebooks (plateau end, relief-valve dip, the thesis's best methods)."""

from __future__ import annotations

import base64
import collections
import re
import struct

import matplotlib
import numpy as np
import pandas as pd
import pytest

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from suspension_lib import (
    params,  # noqa: E402
    plotting,  # noqa: E402
    thesis,  # noqa: E402
)
from suspension_lib.dampers import ForkDamperParams, ShockParams, fork, rig, tables  # noqa: E402
from suspension_lib.model import harmonic, transient  # noqa: E402
from suspension_lib.performance import indices  # noqa: E402
from suspension_lib.reproduction.kernels import kernel_config, kernel_sockets  # noqa: E402
from suspension_lib.stochastic import linearization, report, spectra  # noqa: E402
from suspension_lib.stochastic import sm50 as truth  # noqa: E402

# A unit in round brackets at the end of a label, the style the book replaced by "[Hz]".
ROUND_UNIT = re.compile(r"\((Hz|mm|m|N|s|ms|m/s|%|kPa|m/s²|-)\)")


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def _labels(ax) -> list[str]:
    texts = [ax.get_xlabel(), ax.get_ylabel()]
    if hasattr(ax, "get_zlabel"):
        texts.append(ax.get_zlabel())
    return [t for t in texts if t]


def _assert_book_style(*axes) -> None:
    for ax in axes:
        labels = _labels(ax)
        assert labels, "every axis is labelled"
        for text in labels:
            assert not ROUND_UNIT.search(re.sub(r"\[.*\]", "", text)), text
        assert all(re.search(r"\[[^]]+\]", t) or t == "table row" for t in labels), labels


@pytest.fixture(scope="module")
def optf():
    return params.load("optf").system


@pytest.fixture(scope="module")
def optt():
    return params.load("optt").system


# --- plateau end (chapter 4) ---------------------------------------------------------------


def test_plateau_end_is_the_midpoint_of_the_first_slip(optf):
    freqs = np.linspace(0.2, 2.0, 19)
    res = harmonic.surface(optf, [0.0127], freqs, stick="thesis")
    i = int(np.argmax(~res.stuck[0]))
    assert 0 < i and res.stuck[0, :i].all()
    assert res.plateau_end_hz() == 0.5 * (freqs[i - 1] + freqs[i])
    # the thesis stick rule is eq. 4.1: the plateau ends within one grid step of it
    f_break = harmonic.break_frequency_hz(optf, 0.0127)
    assert abs(res.plateau_end_hz() - f_break) <= 0.5 * (freqs[1] - freqs[0])


def test_plateau_end_per_amplitude_row_and_nan_without_a_plateau(optf):
    res = harmonic.surface(optf, [0.00635, 0.0254], np.linspace(0.2, 3.0, 15))
    ends = [res.plateau_end_hz(0), res.plateau_end_hz(1)]
    assert ends[1] < ends[0]  # the break frequency falls with the amplitude (Fig. 4.2)
    sliding = harmonic.surface(optf, [0.0254], [2.0, 3.0])
    assert np.isnan(sliding.plateau_end_hz())


# --- relief-valve dip (chapter 3) ----------------------------------------------------------


def _rig_result(force: np.ndarray) -> rig.RigResult:
    t = np.linspace(0.0, 1.0, force.size)
    return rig.RigResult("shock", 0.0127, 1.0, 0.0127, t, t, t, force, 0 * force)


def test_compression_dip_is_the_largest_fall_in_the_first_quarter():
    force = np.zeros(13)  # quarter = 3: samples 0..3 count
    force[:4] = [0.0, 5.0, 2.0, 4.0]
    force[4:] = -100.0  # later falls do not count
    assert _rig_result(force).compression_dip_N == 3.0
    assert _rig_result(np.arange(13.0)).compression_dip_N == 0.0


def test_fork_without_valves_has_no_dip():
    run = rig.stroke_fork(ForkDamperParams.load(), 0.0127, 1.0)
    assert run.compression_dip_N == 0.0


# --- thesis statements (chapter 7) ---------------------------------------------------------


def test_best_methods_of_section_7_5_3():
    assert thesis.best_methods("white") == {
        "coulomb": "DHLFM",
        "quadratic": "DHLEM",
        "coulomb_quadratic": "DHLEM",
        "all": "DHLFM",
    }
    assert set(thesis.best_methods("field").values()) == {"DHLFM"}
    assert set(thesis.best_methods("field", "close").values()) == {"DHLEM"}
    assert thesis.best_methods("white", "close") == {}
    assert list(thesis.best_methods("field")) == list(linearization.CASES)


def test_best_methods_rows_cite_their_source():
    df = pd.read_csv(thesis._thesis_dir() / "best_methods.csv")
    assert df["source"].str.contains("OCR line").all()
    for _, row in df.iterrows():
        assert row["best"] in row["quote"]


def test_best_methods_unknown_arguments():
    with pytest.raises(KeyError, match="known: white, field"):
        thesis.best_methods("pink")
    with pytest.raises(KeyError, match="valid: best, close"):
        thesis.best_methods("white", "worst")


# --- plot methods --------------------------------------------------------------------------


def test_surface_plots_in_book_style(optf):
    res = harmonic.surface(optf, [0.00635, 0.0254], [1.0, 2.0, 3.0])
    _assert_book_style(res.plot(title="TR"))
    ax = res.plot(surface=False, label="thesis stick model")
    _assert_book_style(ax)
    np.testing.assert_array_equal(ax.lines[1].get_ydata(), res.transmissibility[1])
    assert {line.get_label() for line in ax.lines} == {"thesis stick model"}


def test_steady_state_plot_labels(optf):
    res = harmonic.steady_state(optf, 0.0127, 3.0, trajectory=True)
    _assert_book_style(res.plot())
    _assert_book_style(harmonic.steady_state(optf, 0.0127, 3.0).plot())


def test_step_plots(optt):
    step = transient.velocity_step(optt, 2.0)
    _assert_book_style(step.plot(), step.plot(kind="zt"))
    with pytest.raises(ValueError, match="kind"):
        step.plot(kind="tz")
    disp = transient.displacement_step(optt, -0.06, 0.3)
    ax = disp.plot(quantity="acceleration", label="fork alone")
    _assert_book_style(disp.plot(), ax)
    np.testing.assert_array_equal(ax.lines[0].get_ydata(), disp.xddot_m_per_s2)
    with pytest.raises(ValueError, match="quantity"):
        disp.plot(quantity="force")


def test_velocity_steps_plots(optt):
    steps = transient.velocity_steps(optt, [1.0, 2.0, 3.0], trajectories=True)
    ax = steps.plot(label="optt", color="C3")
    _assert_book_style(ax, steps.plot_travel(), steps.plot_surface(title="Fig. 4.6"))
    assert [line.get_color() for line in ax.lines] == ["C3", "C3"]
    assert ax.lines[1].get_linestyle() == "--"
    limit = steps.plot(primary="limit", label="existing")
    np.testing.assert_array_equal(limit.lines[0].get_ydata(), steps.it_limit_percent)
    assert limit.get_legend_handles_labels()[1] == ["existing (THERIT)"]
    surface = steps.plot_surface()
    assert len(surface.lines) == 3
    with pytest.raises(ValueError, match="trajectories"):
        transient.velocity_steps(optt, [1.0]).plot_surface()


def test_index_plots(optf, optt):
    fres = indices.frequency_index(optf)
    ax = fres.plot(label="optf")
    _assert_book_style(ax, fres.plot_parts(label="optf"))
    np.testing.assert_array_equal(ax.lines[0].get_ydata(), fres.index)
    assert fres.plot().get_title().startswith("U_f = ")
    tres = indices.time_index(optt)
    _assert_book_style(tres.plot(), tres.plot(primary="limit"))


def test_damper_plots():
    pf = ForkDamperParams.load()
    ax = fork.plot_damping_law(pf, pf.rig_mean_position_m, np.linspace(-0.5, 0.5, 21))
    _assert_book_style(ax)
    assert len(ax.lines) == 3
    run = rig.stroke_fork(pf, 0.0127, 1.0)
    _assert_book_style(run.plot(), run.plot(kind="fv"))
    ps = ShockParams.load()
    shock = rig.stroke_shock(ps, 0.0127, 1.0, max_step_s=1e-4)
    axes = shock.plot_valve_opening(max_lift_m=ps.valve(4)["max_lift"])
    _assert_book_style(*axes)
    with pytest.raises(ValueError, match="shock run"):
        run.plot_valve_opening()


def test_table_comparison_plot():
    t = pd.DataFrame(
        {
            "thesis_sim_N": [10.0, 20.0, 30.0],
            "thesis_exp_N": [11.0, 19.0, 28.0],
            "model_N": [10.5, 21.0, 29.0],
            "fitted": [True, False, True],
        }
    )
    ax = tables.plot_comparison(t, title="Table 3.1, fork")
    _assert_book_style(ax)
    fitted, held = ax.lines[2], ax.lines[3]
    np.testing.assert_array_equal(fitted.get_xdata(), [1, 3])
    np.testing.assert_array_equal(held.get_ydata(), [21.0])


def test_stochastic_plots():
    system = params.load("stochastic").system
    sp = spectra.white(0.1, np.array([2.0, 6.0]))
    res = linearization.linearize(system, sp, "DHLFM")
    ax = linearization.plot_spectrum(res, "displacement", title="Fig. 7.17")
    _assert_book_style(ax, sp.plot())
    np.testing.assert_array_equal(ax.lines[0].get_ydata(), res.rms_displacement_m * 1e3)
    with pytest.raises(ValueError, match="quantity"):
        linearization.plot_spectrum(res, "velocity")
    _assert_book_style(*res.plot(truth=truth.true_response(system, sp)))
    side = pd.DataFrame(
        {"quantity": ["acceleration", "displacement"], "thesis": [2.0, np.nan], "ours": [1.0, 0.5]}
    )
    ax = report.plot_side_by_side(side)
    _assert_book_style(ax)
    assert len(ax.lines[1].get_xdata()) == 0  # the blank thesis cell is left out


#: Cells run in a real kernel: every Figure.draw is recorded with the figure and whether
#: pyplot's REPL hook (``draw_all``) made it.
_DRAW_COUNTER = """
import traceback
import matplotlib.figure
import matplotlib.pyplot as plt
from suspension_lib import plotting
DRAWS = []
_draw = matplotlib.figure.Figure.draw
def _counted(self, *args, **kwargs):
    names = [frame.name for frame in traceback.extract_stack()]
    DRAWS.append((self.get_label(), "draw_all" in names))
    return _draw(self, *args, **kwargs)
matplotlib.figure.Figure.draw = _counted
"""


def _png_pixels(data: str) -> tuple[int, int]:
    """Width and height in pixels of a base64 PNG (its IHDR chunk)."""
    return struct.unpack(">II", base64.b64decode(data)[16:24])


def test_a_figure_in_a_kernel_is_drawn_once_for_its_png():
    """In a Jupyter kernel (the inline backend) a figure of plotting.figure/figure3d is drawn
    once, by the PNG it is shown as (plotting._png_drawn_once): not first by pyplot's REPL
    hook (plotting's _draw_each_figure_once), nor twice with a tight box. A plain pyplot
    figure before any of ours shows what this saves: the hook's draw, then the two passes of
    IPython's tight box; its PNG is the tight box, ours the canvas."""
    import nbclient
    import nbformat

    cells = [
        _DRAW_COUNTER,
        "fig = plt.figure(label='plain'); fig.add_subplot().plot([0, 1], [0, 1])",
        "fig, ax = plotting.figure(label='ours'); ax.loglog([1, 10], [1, 100])",
        "fig, ax = plotting.figure3d(label='ours3d'); ax.plot([0, 1], [0, 1], [0, 1])",
        "print(DRAWS)",
    ]
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(c) for c in cells])
    with kernel_sockets() as next_kernel:
        config = kernel_config(next_kernel())
        nbclient.NotebookClient(nb, kernel_name="python3", timeout=120, config=config).execute()
    pngs = [
        [out["data"]["image/png"] for out in cell.outputs if "image/png" in out.get("data", {})]
        for cell in nb.cells[1:4]
    ]
    assert [len(p) for p in pngs] == [1, 1, 1]
    sizes = [_png_pixels(p[0]) for p in pngs]
    assert sizes[1] == (640, 400) and sizes[2] == (640, 520), sizes  # the canvas, at 100 dpi
    assert sizes[0] != (640, 480), sizes  # the plain figure's tight box, not its canvas
    draws = eval(nb.cells[4].outputs[0]["text"])  # noqa: S307 (our own print of a list)
    count = collections.Counter(label for label, _ in draws)
    assert count == {"plain": 3, "ours": 1, "ours3d": 1}, draws
    assert {label for label, hook in draws if hook} == {"plain"}, draws


def _book_like_figures():
    """Figures of :func:`plotting.figure` and :func:`plotting.figure3d` with what the book's
    figures carry: titles, labels with mathtext, legends, log axes, two by two panels."""
    fig, ax = plotting.figure()
    ax.plot([0.1, 10.0], [1.0, 2.0], label="ours")
    plotting.thesis_points(ax, [1.0, 5.0], [1.5, 1.8])
    plotting.label(ax, "frequency f [Hz]", "transmissibility TR [-]", "Fig. 4.1")
    ax.legend()
    yield fig
    fig, axes = plotting.figure(ncols=2, nrows=2)
    axes[1, 1].loglog([0.1, 100.0], [1e-4, 10.0], label="case")
    for k, ax in enumerate(axes.flat):
        plotting.label(ax, "frequency f [Hz]", "PSD $S_z$ [m²/Hz]", f"panel {k}")
    axes[1, 1].legend(loc="lower left")
    yield fig
    fig, ax = plotting.figure3d()
    ax.plot([0.0, 1.0], [0.0, 1.0], [0.0, 1.0])
    ax.set_xlabel("frequency f [Hz]")
    ax.set_ylabel("amplitude Y [mm]")
    ax.set_zlabel("TR [-]")
    ax.set_title("Fig. 4.2")
    yield fig


def test_constrained_figures_lie_inside_their_canvas():
    """What _png_drawn_once relies on: constrained layout keeps every artist of a book-style
    figure inside the canvas (the tight box IPython would crop to lies within it), so the
    canvas as drawn loses nothing; its PNG is the canvas's size."""
    for fig in _book_like_figures():
        fig.canvas.draw()
        box = fig.get_tightbbox(fig.canvas.get_renderer())
        width, height = fig.get_size_inches()
        assert box.x0 >= 0.0 and box.y0 >= 0.0, box
        assert box.x1 <= width and box.y1 <= height, (box, width, height)
        png = plotting._png_drawn_once(fig, shown_before=None)
        assert _png_pixels(png) == (round(width * 100), round(height * 100))
        plt.close(fig)


def test_other_figures_are_shown_as_before():
    """A figure without constrained layout, or without axes, goes to the formatter the
    kernel had (IPython's tight box)."""
    seen = []
    for fig in (plt.figure(), plt.figure(layout="tight")):
        fig.add_subplot().plot([0, 1])
        assert plotting._png_drawn_once(fig, shown_before=seen.append) is None
        plt.close(fig)
    empty = plt.figure(layout="constrained")
    assert plotting._png_drawn_once(empty, shown_before=seen.append) is None
    plt.close(empty)
    assert len(seen) == 3
