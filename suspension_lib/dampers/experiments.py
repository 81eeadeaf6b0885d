"""The thesis's damper experiments: held-out split, calibration of the physical laws, tables.

Issue 14. The experimental columns of Tables 3.1 (fork) and 3.2 (shock) are the data (the rig
of Table 6.3 is in :mod:`suspension_lib.design.rig`). The rows held out of every fit are fixed
in ``data/dampers/experiments/holdout.yaml`` (committed before any fit ran); :func:`load_split`
reads them and the calibrations never see a held-out row.

Calibrations (each deterministic: fixed start, bounded :func:`scipy.optimize.least_squares`)

* **Fork** (:func:`calibrate_fork`):
  the physical law of :mod:`~suspension_lib.dampers.physical` with the ring's radial
  clearance δ (both annuli), one damper-rod orifice area, the seal friction ``F_s`` and its
  viscous band ``v_b``: 4 parameters on the 5 fitted rows. ``C_d`` (0.7) and the critical
  Reynolds numbers (2300 annulus, 10 orifice) are fixed inside their literature ranges.
* **Shock** (:func:`calibrate_shock`): orifice 1 and 2 areas and the seal friction, 3 parameters
  on the 3 fitted rows; fitted on the quasi-static mid-stroke ΔF
  (:func:`.shock.quasi_static_force`), checked with the valve dynamics
  (:func:`~suspension_lib.dampers.physical.stroke_shock`).

Comparison tables (:func:`fork_comparison`, :func:`shock_comparison`): for every row the
experiment, the thesis's simulation, this project's listing-style (thesis-law) model and the
physical model, with their errors; :func:`held_out_summary` gives the mean absolute error of
each model on the fitted and on the held-out rows apart.
``python -m suspension_lib.design.rig [fork|shock|rig|all] [--write]`` reruns the fits.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import yaml
from scipy.optimize import least_squares

from suspension_lib import thesis
from suspension_lib._resources import load_yaml
from suspension_lib.dampers import calibrate, physical
from suspension_lib.dampers.fork import ForkDamperParams
from suspension_lib.dampers.rig import stroke_fork, stroke_shock, thesis_half_stroke_m
from suspension_lib.dampers.shock import ShockParams, quasi_static_force
from suspension_lib.params.dampers import dampers_dir, load_damper_set

__all__ = [
    "FIT_SIZES",
    "MODELS",
    "ExperimentFit",
    "calibrate_fork",
    "calibrate_shock",
    "comparison_summary",
    "display_frame",
    "fork_comparison",
    "held_out_summary",
    "load_split",
    "plot_stroke_comparison",
    "shock_comparison",
    "split_rows",
    "with_errors",
    "write_physical_set",
]

MODELS: tuple[str, ...] = ("thesis_sim", "listing", "physical")
"""The three models compared with the experiment: the thesis's simulation, this project's
thesis-law (listing-style) model, and the physical model."""


SHOCK_MAX_STEP_S: float = 1e-4
"""Time step of the shock's valve integration in the comparisons, s (ΔF within 0.01 % of
2.5e-5 s, :mod:`.calibrate`)."""

FIT_SIZES: dict[str, tuple[int, int]] = {"3.1": (4, 5), "3.2": (3, 3), "6.3": (3, 4)}
"""Table → (fitted parameters, fitted experimental values) of the calibrations here."""

_FORK_SET, _SHOCK_SET = "betor_fork_physical", "works_shock_physical"


# --- the split ------------------------------------------------------------------------------


@cache
def load_split() -> dict[str, Any]:
    """The held-out split, ``data/dampers/experiments/holdout.yaml`` (``tables`` → id → entry).

    Examples
    --------
    >>> load_split()["tables"]["3.1"]["held_out_rows"]
    [2, 7]
    """
    return load_yaml((dampers_dir() / "experiments" / "holdout.yaml").read_text(encoding="utf-8"))


def split_rows(table_id: str) -> tuple[tuple[Any, ...], tuple[Any, ...]]:
    """``(fitted, held_out)``: 0-based rows of Table 3.1 / 3.2, or amplitudes (mm) of Table 6.3.

    Examples
    --------
    >>> split_rows("3.2")
    ((0, 2, 3), (1, 4))
    >>> split_rows("6.3")
    ((6.35, 19.0), (12.7, 25.4))
    """
    entry = load_split()["tables"][table_id]
    if table_id == "6.3":
        return (
            tuple(float(a) for a in entry["fitted_amplitudes_mm"]),
            tuple(float(a) for a in entry["held_out_amplitudes_mm"]),
        )
    return (
        tuple(int(r) - 1 for r in entry["fitted_rows"]),
        tuple(int(r) - 1 for r in entry["held_out_rows"]),
    )


@dataclass
class ExperimentFit:
    """Outcome of a calibration against the experiments.

    Attributes
    ----------
    damper : str
        ``"fork"``, ``"shock"`` or ``"rig"``.
    table_id : str
        ``"3.1"``, ``"3.2"`` or ``"6.3"``.
    values : dict
        Fitted key → value (SI, or a factor).
    fitted, held_out : tuple
        Fitted and held-out rows (0-based) or amplitudes (mm).
    n_parameters, n_values : int
        Number of fitted parameters and of fitted data values.
    cost : float
        Sum of squared residuals over the fitted values (relative for ΔF, absolute for TR).
    params : object
        The fitted parameter object.
    note : str
        How the fit was done.

    Examples
    --------
    >>> fit = ExperimentFit("shock", "3.2", {"seal_friction_N": 0.0}, (0, 2, 3), (1, 4), 3, 3, 0.0)
    >>> fit.rows_text()  # doctest: +ELLIPSIS
    '3 parameters fitted on 3 experimental values of Table 3.2 (rows 1, 3, 4); held out ...'
    """

    damper: str
    table_id: str
    values: dict[str, float]
    fitted: tuple[Any, ...]
    held_out: tuple[Any, ...]
    n_parameters: int
    n_values: int
    cost: float
    params: Any = field(default=None, repr=False)
    note: str = ""

    def rows_text(self) -> str:
        """E.g. ``"4 parameters fitted on 5 values of Table 3.1 (rows 1, 3, 4, 5, 6); ..."``."""

        def fmt(items: tuple[Any, ...]) -> str:
            if self.table_id == "6.3":
                return ", ".join(f"{a:g} mm" for a in items)
            return "rows " + ", ".join(str(i + 1) for i in items)

        return (
            f"{self.n_parameters} parameters fitted on {self.n_values} experimental values of "
            f"Table {self.table_id} ({fmt(self.fitted)}); held out {fmt(self.held_out)} "
            "(data/dampers/experiments/holdout.yaml)"
        )


def _table(table_id: str) -> tuple[pd.DataFrame, list[float], list[float], np.ndarray]:
    df = thesis.load_table(table_id)
    zs = [thesis_half_stroke_m(a) for a in df.amplitude_mm]
    return df, zs, list(df.frequency_hz), df.delta_force_exp_N.to_numpy(dtype=float)


# --- fork -----------------------------------------------------------------------------------

_FORK_KEYS = (
    "path1_outer_radius_m",
    "path2_inner_radius_m",
    "rod_orifice_1_area_m2",
    "rod_orifice_2_area_m2",
    "rod_orifice_3_area_m2",
    "seal_friction_N",
    "friction_band_m_per_s",
)


def _fork_base() -> physical.PhysicalForkParams:
    """The thesis-law fork's geometry with the physical law's fixed values (start of the fit)."""
    base = ForkDamperParams.load().as_dict()
    base.update(
        discharge_coefficient=0.7,
        annulus_reynolds_critical=2300.0,
        orifice_reynolds_critical=10.0,
        seal_friction_N=20.0,
        friction_band_m_per_s=0.05,
    )
    return physical.PhysicalForkParams.from_mapping(base)


def _fork_candidate(base: physical.PhysicalForkParams, x: np.ndarray) -> Any:
    """``x`` = (log δ, log rod-orifice area, F_s, log v_b); δ and the area as :mod:`.calibrate`."""
    geometry = np.array([x[0], x[1], math.log(base.discharge_coefficient)])
    p = calibrate._fork_candidate(base, geometry, base.reynolds_critical)
    return p.replace(
        discharge_coefficient=base.discharge_coefficient,
        seal_friction_N=float(x[2]),
        friction_band_m_per_s=math.exp(x[3]),
    )


def calibrate_fork(base: physical.PhysicalForkParams | None = None) -> ExperimentFit:
    """Fit the physical fork law to the fitted rows of Table 3.1's experimental column.

    Parameters: ring clearance δ, rod-orifice area (the three equal), seal friction and its
    band (log parameters for δ, area and band; relative residuals; fixed start).

    Examples
    --------
    >>> fit = calibrate_fork()
    >>> fit.n_parameters, fit.n_values, fit.held_out
    (4, 5, (1, 6))
    """
    base = base or _fork_base()
    _, zs, fs, target = _table("3.1")
    fit, held = split_rows("3.1")

    def residuals(x: np.ndarray) -> np.ndarray:
        p = _fork_candidate(base, x)
        return np.array([physical.fork_delta_force(p, zs[i], fs[i]) / target[i] - 1 for i in fit])

    x0 = np.array([math.log(6e-5), math.log(2e-6), 20.0, math.log(0.05)])
    lower = np.array([math.log(5e-6), math.log(1e-8), 0.0, math.log(0.005)])
    upper = np.array([math.log(5e-4), math.log(5e-5), 400.0, math.log(0.3)])
    sol = least_squares(residuals, x0, bounds=(lower, upper))
    p = _fork_candidate(base, sol.x)
    values = {k: float(getattr(p, k)) for k in _FORK_KEYS}
    note = (
        f"ring radial clearance {1e6 * math.exp(sol.x[0]):.2f} µm; C_d = "
        f"{p.discharge_coefficient:g}, Re_c annulus {p.annulus_reynolds_critical:g}, orifice "
        f"{p.orifice_reynolds_critical:g} fixed (literature)"
    )
    return ExperimentFit(
        "fork", "3.1", values, fit, held, 4, len(fit), float(np.sum(sol.fun**2)), p, note
    )


# --- shock ----------------------------------------------------------------------------------

_SHOCK_KEYS = ("orifice_1_area_m2", "orifice_2_area_m2", "seal_friction_N")


def _shock_base() -> physical.PhysicalShockParams:
    base = ShockParams.load().as_dict()
    base.update(seal_friction_N=20.0, friction_band_m_per_s=0.01)
    return physical.PhysicalShockParams.from_mapping(base)


def _shock_quasi_static_delta(p: physical.PhysicalShockParams, z_half: float, f: float) -> float:
    v = 2.0 * math.pi * f * z_half
    zm = p.rig_mean_position_m
    friction = physical.seal_friction_force(p.seal_friction_N, p.friction_band_m_per_s, v)
    return quasi_static_force(p, zm, v)[0] - quasi_static_force(p, zm, -v)[0] + 2 * float(friction)


def calibrate_shock(base: physical.PhysicalShockParams | None = None) -> ExperimentFit:
    """Fit orifice 1, orifice 2 and the seal friction to Table 3.2's experimental column.

    The fit uses the quasi-static mid-stroke ΔF (valves at their steady lift); the
    comparison (:func:`shock_comparison`) strokes the valve dynamics.

    Examples
    --------
    >>> print(calibrate_shock().rows_text())  # doctest: +NORMALIZE_WHITESPACE
    3 parameters fitted on 3 experimental values of Table 3.2 (rows 1, 3, 4);
    held out rows 2, 5 (data/dampers/experiments/holdout.yaml)
    """
    base = base or _shock_base()
    _, zs, fs, target = _table("3.2")
    fit, held = split_rows("3.2")

    def candidate(x: np.ndarray) -> physical.PhysicalShockParams:
        return base.replace(
            orifice_1_area_m2=math.exp(x[0]), orifice_2_area_m2=math.exp(x[1]), seal_friction_N=x[2]
        )

    def residuals(x: np.ndarray) -> np.ndarray:
        p = candidate(x)
        return np.array([_shock_quasi_static_delta(p, zs[i], fs[i]) / target[i] - 1 for i in fit])

    sol = least_squares(
        residuals,
        np.array([math.log(7e-6), math.log(2e-6), 20.0]),
        bounds=([math.log(1e-7), math.log(1e-9), 0.0], [math.log(1e-4), math.log(1e-4), 300.0]),
        diff_step=1e-4,
        xtol=1e-10,
    )
    p = candidate(sol.x)
    values = {k: float(getattr(p, k)) for k in _SHOCK_KEYS}
    note = "quasi-static mid-stroke ΔF in the fit; valve dynamics as the thesis's in the comparison"
    return ExperimentFit(
        "shock", "3.2", values, fit, held, 3, len(fit), float(np.sum(sol.fun**2)), p, note
    )


# --- writing and reading the calibrated data ---------------------------------------------------

_PHYSICAL_SOURCES: dict[str, dict[str, str]] = {
    "discharge_coefficient": {
        "provenance": "assumed",
        "source": (
            "inside 0.6–0.85, sharp-edged (about 0.61; verified: the tabulated sharp-edged "
            "orifice values 0.60–0.66, Encyclopaedia Britannica 11th ed., 'Hydromechanics') to "
            "short orifices (l/d 2–10, about 0.8: Lichtarowicz, Duggins & Markland, 'Discharge "
            "coefficients for incompressible non-cavitating flow through long orifices', "
            "J. Mech. Eng. Sci. 7(2), 210–219, 1965; reference verified, the 0.8 not verified)"
        ),
    },
    "annulus_reynolds_critical": {
        "provenance": "assumed",
        "source": (
            "2300 inside 2000–3000. Pipes: about 2000–2300 (Reynolds 1883, lower critical value "
            "about 2050; reported 1760–2320; verified). Concentric annuli by radius ratio: Dou, "
            "Khoo & Tsai, 'Determining the critical condition for turbulent transition in a "
            "full-developed annulus flow', J. Petroleum Sci. Eng. 71, 2010 (reference verified, "
            "its values not read); Hanks & Bonner, 'Transitional flow phenomena in concentric "
            "annuli', Ind. Eng. Chem. Fundam., 1971 (not verified). The 2000–3000 range for "
            "annuli is not verified"
        ),
        "note": (
            "On the rig the gap Reynolds number stays below 610 even if one annulus carried "
            "all the flow of the fastest row (0.48 m/s): the annuli stay laminar, and the "
            "thesis's fitted switch at 170 has no counterpart in the literature."
        ),
    },
    "orifice_reynolds_critical": {
        "provenance": "assumed",
        "source": (
            "10 inside 5–20: the laminar orifice law C_d = δ√Re, δ ≈ 0.2, meets the turbulent "
            "C_d ≈ 0.61 at Re ≈ (0.61/0.2)² ≈ 9 (Merritt, 'Hydraulic Control Systems', Wiley "
            "1967, after Wuest 1954)"
        ),
    },
    "friction_band_m_per_s": {
        "provenance": "assumed",
        "source": (
            "viscous band of the seal friction near ż = 0, the thesis's device (§2.3, ref. 84)"
        ),
    },
}


def write_physical_set(fit: ExperimentFit, path: str | Path | None = None) -> Path:
    """Write the physical damper set of a fork or shock fit, every value with its provenance.

    Values shared with the thesis-law set keep its provenance and source; the fitted values get
    provenance ``calibrated`` and :meth:`ExperimentFit.rows_text` as source.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from dataclasses import asdict
    >>> out = write_physical_set(calibrate_shock(), Path(tempfile.mkdtemp()) / "s.yaml")
    >>> new = asdict(physical.PhysicalShockParams.from_yaml(out))
    >>> bundled = asdict(physical.PhysicalShockParams.load())

    The bundled set again, to the 6 digits written; the seal friction sits on its bound 0
    (a few 1e-12 N, whose digits depend on the machine's floating point), compared in N:

    >>> all(math.isclose(new[k], bundled[k], rel_tol=1e-5, abs_tol=1e-6 if k.endswith("_N")
    ...                  else 0.0) for k in new)
    True
    """
    name = _FORK_SET if fit.damper == "fork" else _SHOCK_SET
    base_cls = ForkDamperParams if fit.damper == "fork" else ShockParams
    base = load_damper_set(base_cls.DEFAULT_SET, base_cls)
    p = fit.params
    params: dict[str, Any] = {}
    units = p.units()
    for key in p.keys():
        value = float(getattr(p, key))
        entry: dict[str, Any] = {"value": float(f"{value:.6g}"), "unit": units[key]}
        if key in fit.values:
            entry.update(provenance="calibrated", source=f"experiments.py: {fit.rows_text()}")
        elif key in _PHYSICAL_SOURCES:
            entry.update(_PHYSICAL_SOURCES[key])
        else:
            prov = base.provenance[key]
            entry.update(provenance=prov.kind, source=f"as {base.name}: {prov.source}")
            if key == "reynolds_critical":
                entry["note"] = "the thesis's switch; not used by the physical law"
        params[key] = entry
    doc = {
        "name": name,
        "title": f"Physical law of the {base.title.split(',')[0]} (issue 14)",
        "description": (
            "The geometry of the thesis-law set with the physical law of "
            "suspension_lib/dampers/physical.py, calibrated against the experimental column "
            f"of Table {fit.table_id}: {fit.rows_text()}. {fit.note}."
        ),
        "parameters": params,
    }
    out = Path(path) if path is not None else dampers_dir() / f"{name}.yaml"
    out.write_text(yaml.safe_dump(doc, sort_keys=False, allow_unicode=True, width=100), "utf-8")
    return out


# --- four-way comparisons ---------------------------------------------------------------------


def _error(model: pd.Series, exp: pd.Series, relative: bool) -> pd.Series:
    return 100.0 * (model - exp) / exp if relative else model - exp


def with_errors(out: pd.DataFrame, relative: bool) -> pd.DataFrame:
    """Add a ``<model>_error`` column per model of :data:`MODELS`: ``model − experiment``,
    in percent of the experiment when ``relative``.

    Examples
    --------
    >>> f = pd.DataFrame({"experiment": [100.0], "thesis_sim": [110.0], "listing": [90.0],
    ...                   "physical": [101.0]})
    >>> with_errors(f, relative=True).filter(like="_error").round(1).iloc[0].tolist()
    [10.0, -10.0, 1.0]
    """
    for m in MODELS:
        out[f"{m}_error"] = _error(out[m], out["experiment"], relative)
    return out


def _delta_frame(table_id: str, listing: list[float], phys: list[float]) -> pd.DataFrame:
    df = thesis.load_table(table_id)
    _, held = split_rows(table_id)
    out = pd.DataFrame(
        {
            "row": np.arange(1, len(df) + 1),
            "amplitude_mm": df.amplitude_mm.astype(float),
            "frequency_hz": df.frequency_hz.astype(float),
            "held_out": [i in held for i in range(len(df))],
            "experiment": df.delta_force_exp_N.astype(float),
            "thesis_sim": df.delta_force_sim_N.astype(float),
            "listing": listing,
            "physical": phys,
        }
    )
    return with_errors(out, relative=True)


def fork_comparison(
    physical_params: physical.PhysicalForkParams | None = None,
    listing_params: ForkDamperParams | None = None,
) -> pd.DataFrame:
    """Table 3.1, four ways: experiment, thesis simulation, listing-style and physical model.

    Returns
    -------
    pandas.DataFrame
        One row per table row: ``row`` (1-based), ``amplitude_mm``, ``frequency_hz``,
        ``held_out``, ``experiment``, ``thesis_sim``, ``listing``, ``physical`` (ΔF, N) and
        ``<model>_error`` (``100 (model − experiment) / experiment``, %).

    Examples
    --------
    >>> f = fork_comparison().set_index("row")
    >>> round(float(f.loc[7, "physical"]), 1), bool(f.loc[7, "held_out"])
    (582.6, True)
    """
    pp = physical_params or physical.PhysicalForkParams.load()
    lp = listing_params or ForkDamperParams.load()
    _, zs, fs, _ = _table("3.1")
    drive = list(zip(zs, fs, strict=True))
    return _delta_frame(
        "3.1",
        [stroke_fork(lp, z, f).delta_force_N for z, f in drive],
        [physical.fork_delta_force(pp, z, f) for z, f in drive],
    )


def shock_comparison(
    physical_params: physical.PhysicalShockParams | None = None,
    listing_params: ShockParams | None = None,
    max_step_s: float = SHOCK_MAX_STEP_S,
) -> pd.DataFrame:
    """Table 3.2, four ways (columns as :func:`fork_comparison`); valve dynamics in both.

    Examples
    --------
    >>> f = shock_comparison(max_step_s=1e-3)  # 2000 steps a cycle: ΔF within 0.1 N
    >>> f.set_index("row").loc[5, ["experiment", "physical"]].to_numpy(float).round(1).tolist()
    [2708.8, 2607.9]"""
    pp = physical_params or physical.PhysicalShockParams.load()
    lp = listing_params or ShockParams.load()
    _, zs, fs, _ = _table("3.2")
    drive = list(zip(zs, fs, strict=True))
    kw = {"max_step_s": max_step_s}
    return _delta_frame(
        "3.2",
        [stroke_shock(lp, z, f, **kw).delta_force_N for z, f in drive],
        [physical.stroke_shock(pp, z, f, **kw).delta_force_N for z, f in drive],
    )


def held_out_summary(frame: pd.DataFrame) -> pd.DataFrame:
    """Mean absolute error of each model on the fitted and the held-out rows (a table).

    Returns
    -------
    pandas.DataFrame
        Index ``(quantity, split)`` (``quantity`` only for Table 6.3, else ``"delta_force"``),
        one column per model of :data:`MODELS`.

    Examples
    --------
    >>> f = pd.DataFrame({"held_out": [True, False], "experiment": [100.0, 200.0],
    ...                   "thesis_sim": [110.0, 190.0], "listing": [90.0, 200.0],
    ...                   "physical": [101.0, 220.0]})
    >>> f = with_errors(f, relative=True)
    >>> held_out_summary(f).round(2).to_dict("index")[("delta_force", "held out")]
    {'thesis_sim': 10.0, 'listing': 10.0, 'physical': 1.0}
    """
    f = frame.copy()
    if "quantity" not in f:
        f["quantity"] = "delta_force"
    f["split"] = np.where(f["held_out"], "held out", "fitted")
    cols = [f"{m}_error" for m in MODELS]
    out = f.groupby(["quantity", "split"])[cols].agg(lambda s: float(np.mean(np.abs(s))))
    out.columns = list(MODELS)
    return out


COMPARISON_NAMES: dict[tuple[str, str], str] = {
    ("3.1", "delta_force"): "fork ΔF [%]",
    ("3.2", "delta_force"): "shock ΔF [%]",
    ("6.3", "tr_p"): "rig TR_p [-]",
    ("6.3", "tr_h"): "rig TR_h [-]",
}
"""(table, quantity) → the row label of :func:`comparison_summary` (with the error's unit)."""


def comparison_summary(frames: dict[str, pd.DataFrame]) -> pd.DataFrame:
    """Mean absolute error against the experiment of every model, fitted and held-out apart.

    Parameters
    ----------
    frames : dict
        Table id (``"3.1"``, ``"3.2"``, ``"6.3"``) → its four-way frame
        (:func:`fork_comparison`, :func:`shock_comparison`,
        :func:`suspension_lib.design.rig.rig_comparison`); any subset.

    Returns
    -------
    pandas.DataFrame
        Columns ``comparison`` (:data:`COMPARISON_NAMES`), ``split`` (held out first), one per
        model of :data:`MODELS`, ``n_parameters`` and ``n_values`` (of the physical model's
        fit, :data:`FIT_SIZES`).

    Examples
    --------
    >>> s = comparison_summary({"3.1": fork_comparison()})
    >>> held = s.set_index("split").loc["held out"]
    >>> round(float(held.physical), 2), int(held.n_parameters), int(held.n_values)
    (13.0, 4, 5)
    """
    rows = []
    for table_id, frame in frames.items():
        for (quantity, split), r in held_out_summary(frame).iterrows():
            rows.append(
                {
                    "comparison": COMPARISON_NAMES[(table_id, quantity)],
                    "split": split,
                    **{m: float(r[m]) for m in MODELS},
                    "n_parameters": FIT_SIZES[table_id][0],
                    "n_values": FIT_SIZES[table_id][1],
                }
            )
    order = list(COMPARISON_NAMES.values())
    out = pd.DataFrame(rows)
    out["_k"] = out.comparison.map(order.index)
    return (
        out.sort_values(["_k", "split"], ascending=[True, False])
        .drop(columns="_k")
        .reset_index(drop=True)
    )


_DISPLAY_NAMES = {
    "thesis_sim": "thesis simulation",
    "listing": "thesis-law model (ours)",
    "physical": "physical model (ours)",
}


def display_frame(
    frame: pd.DataFrame, unit: str, names: dict[str, str] | None = None
) -> pd.DataFrame:
    """A four-way frame with reader's column names and a ``split`` column (fitted / held out).

    Parameters
    ----------
    frame : pandas.DataFrame
        :func:`fork_comparison`, :func:`shock_comparison` or
        :func:`suspension_lib.design.rig.rig_comparison` (one quantity).
    unit : str
        Unit of the values (``"N"``, ``"-"``); the errors are in percent when the frame's
        errors are relative (``unit`` not ``"-"``), else in ``unit``.
    names : dict, optional
        Model (:data:`MODELS`) → the name a reader sees, for the models it names (the rig:
        ``{"listing": "listing-style rig (ours)", ...}``).

    Examples
    --------
    >>> f = pd.DataFrame({"row": [1], "amplitude_mm": [25.4], "frequency_hz": [1.0],
    ...                   "held_out": [True], "experiment": [100.0], "thesis_sim": [110.0],
    ...                   "listing": [90.0], "physical": [101.0]})
    >>> list(display_frame(with_errors(f, relative=True), "N").columns)[3:6]
    ['experiment [N]', 'thesis simulation [N]', 'thesis-law model (ours) [N]']
    """
    err_unit = "%" if unit != "-" else unit
    shown = {**_DISPLAY_NAMES, **(names or {})}
    out = frame.drop(columns=[c for c in ("held_out", "quantity") if c in frame])
    out.insert(len(out.columns), "split", np.where(frame["held_out"], "held out", "fitted"))
    names = {
        "row": "row",
        "amplitude_mm": "stroke [mm]" if "frequency_hz" in frame else "Y [mm]",
        "frequency_hz": "f [Hz]",
        "experiment": f"experiment [{unit}]",
        **{m: f"{n} [{unit}]" for m, n in shown.items()},
        **{f"{m}_error": f"{n.split(' (')[0]} − exp. [{err_unit}]" for m, n in shown.items()},
    }
    return out.rename(columns=names)


# --- figures ----------------------------------------------------------------------------------


def plot_stroke_comparison(
    which: str,
    amplitude_mm: float,
    frequency_hz: float,
    axes: Any = None,
    listing_params: Any = None,
    physical_params: Any = None,
) -> Any:
    """F–D and F–V diagrams of the thesis's law beside the physical law (Figs. 3.2–3.7).

    Parameters
    ----------
    which : {"fork", "shock"}
    amplitude_mm, frequency_hz : float
        The table "amplitude" (read as the stroke, :mod:`suspension_lib.dampers.rig`) and the
        frequency.
    axes : sequence of two matplotlib Axes, optional
        F–D and F–V axes; a new 1 × 2 figure if ``None``.

    Returns
    -------
    numpy.ndarray of matplotlib.axes.Axes

    Examples
    --------
    >>> axes = plot_stroke_comparison("fork", 25.4, 3.0)
    >>> [len(ax.lines) for ax in axes]  # two laws, two zero lines
    [4, 4]
    """
    from suspension_lib import plotting

    if axes is None:
        _, axes = plotting.figure(ncols=2)
    z = thesis_half_stroke_m(amplitude_mm)
    if which == "fork":
        lp = listing_params or ForkDamperParams.load()
        pp = physical_params or physical.PhysicalForkParams.load()
        runs = {"thesis law": stroke_fork(lp, z, frequency_hz), "physical law": None}
        runs["physical law"] = physical.stroke_fork(pp, z, frequency_hz)
    elif which == "shock":
        lp = listing_params or ShockParams.load()
        pp = physical_params or physical.PhysicalShockParams.load()
        kw = {"max_step_s": SHOCK_MAX_STEP_S}
        runs = {
            "thesis law": stroke_shock(lp, z, frequency_hz, **kw),
            "physical law": physical.stroke_shock(pp, z, frequency_hz, **kw),
        }
    else:
        raise ValueError(f"which must be 'fork' or 'shock' (got {which!r})")
    for name, r in runs.items():
        style = {"ls": "--"} if name == "thesis law" else {}
        r.plot(ax=axes[0], kind="fd", label=name, **style)
        r.plot(ax=axes[1], kind="fv", label=name, **style)
    axes[0].set_title(f"{which}: stroke {amplitude_mm:g} mm, {frequency_hz:g} Hz")
    axes[1].legend()
    return axes
