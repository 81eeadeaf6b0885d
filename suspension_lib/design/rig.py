"""The test rig of Table 6.3, and the three calibrations against the thesis's experiments.

Chapter 6 verifies its three-parameter optimum (Table 6.2) on a test rig: the chapter 4 system
model with guidance friction (eq. 4.3), driven harmonically, TR at the listing's two
frequencies. :func:`rig_system` builds it as chapter 6 does (the Table 6.2 factors applied to
``optf`` by :func:`suspension_lib.design.factors.apply_design`); :func:`calibrate_rig` fits the
rig's guidance friction, a factor on the seal friction and one on the quadratic damping to the
experimental TR_p and TR_h at the amplitudes the split of
``data/dampers/experiments/holdout.yaml`` names (3 parameters on 4 values, by a grid search:
friction makes TR piecewise flat), with the rig's mass 28.8 kg (§4.3).

The damper calibrations (Tables 3.1 and 3.2) are in :mod:`suspension_lib.dampers.experiments`;
:func:`comparison_summary` sets all three side by side (held-out rows apart), and
``python -m suspension_lib.design.rig [fork|shock|rig|all] [--write]`` reruns the fits.

This module sits in ``design/`` because the rig carries chapter 6's design (it needs the design
factors and the listing's frequencies), above the damper models it compares.
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import yaml

from suspension_lib import params as system_params
from suspension_lib import thesis
from suspension_lib._resources import load_yaml
from suspension_lib.dampers.experiments import (
    ExperimentFit,
    calibrate_fork,
    calibrate_shock,
    fork_comparison,
    held_out_summary,
    shock_comparison,
    split_rows,
    with_errors,
    write_physical_set,
)
from suspension_lib.dampers.experiments import comparison_summary as experiments_comparison_summary
from suspension_lib.design.factors import apply_design
from suspension_lib.model import _engine as engine
from suspension_lib.model import harmonic
from suspension_lib.params import SystemParams
from suspension_lib.params.dampers import dampers_dir
from suspension_lib.performance import indices
from suspension_lib.performance.listing import listing_frequencies_hz

__all__ = [
    "RIG_GRID",
    "RIG_MASS_KG",
    "RigSetting",
    "calibrate_rig",
    "comparison_summary",
    "listing_rig",
    "load_rig_setting",
    "main",
    "plot_rig_tr",
    "rig_comparison",
    "rig_system",
    "rig_transmissibility",
    "write_rig_setting",
]


RIG_MASS_KG: float = 28.8
"""Mass of the test rig, kg (§4.3: "the amount of mass used (28.8 kg)")."""


_RIG_FILE = Path("experiments") / "table_6_3_rig.yaml"


@dataclass(frozen=True)
class RigSetting:
    """The rig's calibrated values (``data/dampers/experiments/table_6_3_rig.yaml``).

    Attributes
    ----------
    guide_friction_N : float
        Guidance-bearing friction (eq. 4.3), N.
    seal_factor, damping_factor : float
        Factors on the design's seal friction and quadratic damping (compression and extension).
    mass_kg : float
        Rig mass, kg.
    """

    guide_friction_N: float
    seal_factor: float
    damping_factor: float
    mass_kg: float = RIG_MASS_KG


@cache
def _thesis_3_factors() -> dict[str, float]:
    t62 = thesis.load_table("6.2").set_index("parameter")
    return {f: float(t62.loc[f, "optimal"] / t62.loc[f, "existing"]) for f in t62.index}


def listing_rig(
    system: SystemParams | None = None, guide_friction_ratio: float = 1.0
) -> tuple[SystemParams, SystemParams]:
    """``(unscaled rig, design)`` as chapter 6 builds Table 6.3 from the thesis's Table 6.2.

    Parameters
    ----------
    system : SystemParams, optional
        The frequency-domain set (``optf`` when not given).
    guide_friction_ratio : float
        Guidance friction (eq. 4.3) as a multiple of the set's seal friction (assumed: the
        thesis does not publish it).

    Returns
    -------
    tuple of SystemParams
        The rig with the existing design, and with the Table 6.2 factors applied. The thesis's
        V0 factor breaks CONST's bound, so the travel limit is lowered to 90 % of the design's
        air column (the frequency runs never come near it).

    Examples
    --------
    >>> unscaled, design = listing_rig()
    >>> unscaled.guide_friction_N == unscaled.seal_friction_N, round(1000 * design.max_travel_m)
    (True, 145)
    """
    s = system if system is not None else system_params.load("optf").system
    factors = _thesis_3_factors()
    v0_column_m = factors["V0"] * s.air_volume_m3 / s.air_area_m2
    rig = s.replace(
        guide_friction_N=guide_friction_ratio * s.seal_friction_N,
        max_travel_m=min(s.max_travel_m, 0.9 * v0_column_m),
    )
    return rig, apply_design(rig, factors)


@cache
def _listing_rig() -> tuple[SystemParams, SystemParams]:
    return listing_rig()


def rig_system(setting: RigSetting | None = None) -> SystemParams:
    """The thesis's three-parameter optimum on the rig; with ``setting``, the calibrated rig.

    Without ``setting``: chapter 6's listing-style rig (``optf`` mass, guidance friction equal
    to the seal friction).

    Examples
    --------
    >>> rig_system(load_rig_setting()).mass_kg, round(rig_system().mass_kg, 1)
    (28.8, 42.4)
    """
    _, design = _listing_rig()
    if setting is None:
        return design
    return design.replace(
        mass_kg=setting.mass_kg,
        guide_friction_N=setting.guide_friction_N,
        seal_friction_N=design.seal_friction_N * setting.seal_factor,
        quadratic_damping_compression_kg_per_m=design.quadratic_damping_compression_kg_per_m
        * setting.damping_factor,
        quadratic_damping_extension_kg_per_m=design.quadratic_damping_extension_kg_per_m
        * setting.damping_factor,
    )


@cache
def _rig_frequencies() -> Any:
    return listing_frequencies_hz(_listing_rig()[0])


def rig_transmissibility(
    system: SystemParams, amplitudes_mm: Sequence[float]
) -> tuple[np.ndarray, np.ndarray]:
    """``(TR_p, TR_h)`` per amplitude, at the listing's low and high frequencies of the rig.

    The frequencies are chapter 6's (``FREQ(1)``, ``FREQ(2) = 8 FREQ(1)`` of the unscaled
    listing rig), whatever the system's mass, so that only the physics differs.

    Examples
    --------
    >>> trp, trh = rig_transmissibility(rig_system(load_rig_setting()), [12.7])
    >>> round(float(trp[0]), 3), round(float(trh[0]), 3)  # experiment 1.625, 0.234
    (1.0, 0.235)
    """
    freqs = _rig_frequencies()
    amps = np.asarray(amplitudes_mm, dtype=float) * 1e-3
    n = amps.size
    out, _ = harmonic.run_grid(
        system,
        np.concatenate([amps, amps]),
        np.concatenate([np.full(n, freqs.fundamental_hz), np.full(n, freqs.high_hz)]),
    )
    tr = out[:, engine.OUT_TR]
    return tr[:n].copy(), tr[n:].copy()


RIG_GRID: dict[str, np.ndarray] = {
    "guide_friction_N": np.linspace(0.0, 60.0, 13),
    "seal_factor": np.geomspace(0.5, 4.0, 10),
    "damping_factor": np.geomspace(0.5, 16.0, 16),
}
"""Grid of :func:`calibrate_rig` (13 × 10 × 16 = 2080 designs, about a minute)."""


def calibrate_rig(grid: dict[str, np.ndarray] | None = None) -> ExperimentFit:
    """Fit the rig's guidance friction, seal-friction and damping factors to Table 6.3.

    Least squares of the absolute TR errors (TR_p and TR_h) at the fitted amplitudes, by a
    grid search (TR is piecewise flat in the frictions: stuck cases give TR_p = 1 exactly).

    Examples
    --------
    >>> grid = {"guide_friction_N": [0.0, 10.0], "seal_factor": [1.0], "damping_factor": [1.0, 3.0]}
    >>> calibrate_rig(grid).values
    {'guide_friction_N': 10.0, 'seal_factor': 1.0, 'damping_factor': 3.0, 'mass_kg': 28.8}
    """
    grid = grid or RIG_GRID
    fit, held = split_rows("6.3")
    t63 = thesis.load_table("6.3").set_index("amplitude_mm")
    target = np.concatenate([t63.loc[list(fit), "tr_p_exp"], t63.loc[list(fit), "tr_h_exp"]])
    best: tuple[float, RigSetting] | None = None
    for g in grid["guide_friction_N"]:
        for s in grid["seal_factor"]:
            for d in grid["damping_factor"]:
                setting = RigSetting(float(g), float(s), float(d))
                trp, trh = rig_transmissibility(rig_system(setting), fit)
                cost = float(np.sum((np.concatenate([trp, trh]) - target) ** 2))
                if best is None or cost < best[0] - 1e-12:
                    best = (cost, setting)
    assert best is not None
    cost, setting = best
    values = {
        "guide_friction_N": setting.guide_friction_N,
        "seal_factor": setting.seal_factor,
        "damping_factor": setting.damping_factor,
        "mass_kg": setting.mass_kg,
    }
    note = f"grid search {' × '.join(str(len(v)) for v in grid.values())}; mass 28.8 kg (§4.3)"
    return ExperimentFit("rig", "6.3", values, fit, held, 3, 2 * len(fit), cost, setting, note)


def write_rig_setting(fit: ExperimentFit, path: str | Path | None = None) -> Path:
    """Write the rig's calibrated values (``data/dampers/experiments/table_6_3_rig.yaml``).

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> fit = ExperimentFit("rig", "6.3", {"guide_friction_N": 10.0, "seal_factor": 1.0,
    ...                     "damping_factor": 3.0, "mass_kg": 28.8}, (6.35, 19.0), (12.7, 25.4),
    ...                     3, 4, 0.0)
    >>> load_rig_setting(write_rig_setting(fit, Path(tempfile.mkdtemp()) / "r.yaml"))
    RigSetting(guide_friction_N=10.0, seal_factor=1.0, damping_factor=3.0, mass_kg=28.8)"""
    doc = {
        "name": "table_6_3_rig",
        "description": f"Test rig of Table 6.3 (issue 14): {fit.rows_text()}; {fit.note}.",
        "values": {k: float(f"{v:.6g}") for k, v in fit.values.items()},
    }
    out = Path(path) if path is not None else dampers_dir() / _RIG_FILE
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(yaml.safe_dump(doc, sort_keys=False, allow_unicode=True, width=100), "utf-8")
    return out


def load_rig_setting(path: str | Path | None = None) -> RigSetting:
    """The calibrated rig of Table 6.3.

    Examples
    --------
    >>> load_rig_setting().mass_kg
    28.8
    """
    p = Path(path) if path is not None else dampers_dir() / _RIG_FILE
    return RigSetting(**load_yaml(p.read_text(encoding="utf-8"))["values"])


def rig_comparison(
    setting: RigSetting | None = None,
    listing: tuple[SystemParams, SystemParams] | None = None,
) -> pd.DataFrame:
    """Table 6.3, four ways, long format: one row per amplitude and quantity (TR_p, TR_h).

    ``listing`` is chapter 6's rig (the listing's grid amplitude nearest to the row, as the
    chapter prints it); ``physical`` the calibrated rig (:func:`load_rig_setting`) at the row's
    amplitude. Errors are absolute (``model − experiment``). ``listing``: the
    ``(unscaled rig, design)`` of :func:`listing_rig` (its defaults when not given).

    Examples
    --------
    >>> r = rig_comparison()
    >>> r[r.held_out & (r.quantity == "tr_h")].physical.round(3).tolist()
    [0.235, 0.42]
    """
    setting = setting or load_rig_setting()
    t63 = thesis.load_table("6.3")
    unscaled, design = listing if listing is not None else _listing_rig()
    ri = indices.frequency_index(design, params_unscaled=unscaled)
    amps = t63.amplitude_mm.to_numpy(dtype=float)
    trp, trh = rig_transmissibility(rig_system(setting), amps)
    _, held = split_rows("6.3")
    rows = []
    for k, a in enumerate(amps):
        j = int(np.argmin(np.abs(ri.amplitudes_m * 1000 - a)))
        for q, listing, phys in (
            ("tr_p", ri.tr_fundamental[j], trp[k]),
            ("tr_h", ri.tr_high[j], trh[k]),
        ):
            rows.append(
                {
                    "amplitude_mm": a,
                    "quantity": q,
                    "held_out": a in held,
                    "experiment": float(t63[f"{q}_exp"].iloc[k]),
                    "thesis_sim": float(t63[f"{q}_num"].iloc[k]),
                    "listing": float(listing),
                    "physical": float(phys),
                }
            )
    return with_errors(pd.DataFrame(rows), relative=False)


def comparison_summary(
    fork: pd.DataFrame | None = None,
    shock: pd.DataFrame | None = None,
    rig: pd.DataFrame | None = None,
) -> pd.DataFrame:
    """Mean absolute error against the experiment of every model, fitted and held-out apart.

    Parameters
    ----------
    fork, shock, rig : pandas.DataFrame, optional
        :func:`fork_comparison`, :func:`shock_comparison`, :func:`rig_comparison`; computed
        when not given.

    Returns
    -------
    pandas.DataFrame
        Columns ``comparison`` (``fork ΔF [%]``, ``shock ΔF [%]``, ``rig TR_p [-]``,
        ``rig TR_h [-]``), ``split``, one per model of :data:`MODELS`, ``n_parameters`` and
        ``n_values`` (of the physical model's fit).

    Examples
    --------
    >>> s = comparison_summary(shock=shock_comparison(max_step_s=1e-3))
    >>> s[s.split == "held out"].set_index("comparison").physical.round(3).to_dict()
    {'fork ΔF [%]': 12.997, 'shock ΔF [%]': 11.868, 'rig TR_p [-]': 0.361, 'rig TR_h [-]': 0.073}
    """
    return experiments_comparison_summary(
        {
            "3.1": fork if fork is not None else fork_comparison(),
            "3.2": shock if shock is not None else shock_comparison(),
            "6.3": rig if rig is not None else rig_comparison(),
        }
    )


def plot_rig_tr(
    setting: RigSetting | None = None,
    axes: Any = None,
    n: int = 16,
    listing: tuple[SystemParams, SystemParams] | None = None,
) -> Any:
    """TR_p and TR_h against amplitude: listing-style and calibrated rig, Table 6.3's points.

    Experimental points are open markers (filled grey where held out), the thesis's numerical
    column crosses. ``listing`` as :func:`rig_comparison`.

    Examples
    --------
    >>> axes = plot_rig_tr(n=4)
    >>> [len(ax.lines) for ax in axes]
    [5, 5]
    """
    from suspension_lib import plotting

    setting = setting or load_rig_setting()
    if axes is None:
        _, axes = plotting.figure(ncols=2)
    t63 = thesis.load_table("6.3")
    amps = np.linspace(6.35, 25.4, n)
    curves = {
        "listing-style rig": rig_transmissibility(
            (listing if listing is not None else _listing_rig())[1], amps
        ),
        "calibrated rig": rig_transmissibility(rig_system(setting), amps),
    }
    _, held = split_rows("6.3")
    is_held = t63.amplitude_mm.isin(held).to_numpy()
    for ax, q, k in ((axes[0], "tr_p", 0), (axes[1], "tr_h", 1)):
        for name, tr in curves.items():
            ax.plot(amps, tr[k], label=name)
        a = t63.amplitude_mm.to_numpy()
        ax.plot(
            a[~is_held],
            t63[f"{q}_exp"][~is_held],
            **{**plotting.THESIS_STYLE, "label": "experiment (fitted)"},
        )
        ax.plot(
            a[is_held],
            t63[f"{q}_exp"][is_held],
            **{**plotting.THESIS_STYLE, "markerfacecolor": "0.6", "label": "experiment (held out)"},
        )
        ax.plot(a, t63[f"{q}_num"], "kx", label="thesis simulation")
        plotting.label(ax, "amplitude Y [mm]", f"{'TR_p' if k == 0 else 'TR_h'} [-]")
    axes[1].legend()
    return axes


def _report(fit: ExperimentFit, frame: pd.DataFrame) -> str:
    lines = [f"{fit.damper}: {fit.rows_text()}; cost {fit.cost:.4g}", f"  {fit.note}"]
    lines += [f"  {k} = {v:.6g}" for k, v in fit.values.items()]
    lines.append(frame.round(3).to_string(index=False))
    lines.append(held_out_summary(frame).round(3).to_string())
    return "\n".join(lines)


def main(argv: Sequence[str] | None = None) -> int:
    """Command line: calibrate against the experiments, optionally write the data files."""
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("which", choices=("fork", "shock", "rig", "all"), nargs="?", default="all")
    ap.add_argument(
        "--write", action="store_true", help="write the fitted values into data/dampers"
    )
    args = ap.parse_args(argv)
    todo = ("fork", "shock", "rig") if args.which == "all" else (args.which,)
    for which in todo:
        if which == "fork":
            fit = calibrate_fork()
            frame = fork_comparison(physical_params=fit.params)
        elif which == "shock":
            fit = calibrate_shock()
            frame = shock_comparison(physical_params=fit.params)
        else:
            fit = calibrate_rig()
            frame = rig_comparison(setting=fit.params)
        print(_report(fit, frame))
        if args.write:
            path = write_rig_setting(fit) if which == "rig" else write_physical_set(fit)
            print(f"  written: {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
