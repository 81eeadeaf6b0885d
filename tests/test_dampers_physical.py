"""Physical damper laws, held-out split, calibration against the experiments (issue 14)."""

from __future__ import annotations

import json
import math

import matplotlib
import numpy as np
import pytest
import yaml

from suspension_lib.cli.main import main as cli_main
from suspension_lib.dampers import experiments as ex
from suspension_lib.dampers import fork as fork_model
from suspension_lib.dampers import physical as ph
from suspension_lib.dampers import shock as shock_model
from suspension_lib.dampers.fork import ForkDamperParams
from suspension_lib.dampers.shock import ShockParams
from suspension_lib.design import rig
from suspension_lib.params import ParameterError
from suspension_lib.params.dampers import dampers_dir, list_damper_sets, load_damper_set

matplotlib.use("Agg")

MAX_STEP_N = 10.0
MAX_STEP_REL = 0.005
"""Largest allowed change of the damping force between velocities 1 mm/s apart:
``MAX_STEP_N + MAX_STEP_REL |F|`` (10 N plus 0.5 % of the force; a quadratic law's own step is
``2 |F| dv / v``, 0.2 % at 1 m/s; the thesis law's laminar → turbulent switch drops 170 N)."""

VELOCITIES = np.round(np.arange(-1000, 1001) * 1e-3, 3)
"""−1 … 1 m/s in 1 mm/s steps (covers Tables 3.1 and 3.2: at most 0.48 m/s)."""


def _fork_positions(p: ForkDamperParams) -> list[float]:
    """One position in each damper-rod orifice region (eqs. 2.11–2.14)."""
    z1, z2 = p.orifice_location_1_m, p.orifice_location_2_m
    return [0.5 * z1, p.rig_mean_position_m, 0.5 * (z2 + p.orifice_location_3_m)]


def _fork_physical_force(p: ph.PhysicalForkParams, z: float) -> np.ndarray:
    friction = ph.seal_friction_force(p.seal_friction_N, p.friction_band_m_per_s, VELOCITIES)
    return ph.fork_damping_force(p, z, VELOCITIES) + friction


def _shock_physical_force(p: ShockParams) -> np.ndarray:
    f = np.array([ph.shock_damping_force(p, float(v)) for v in VELOCITIES])
    if isinstance(p, ph.PhysicalShockParams):
        f = f + ph.seal_friction_force(p.seal_friction_N, p.friction_band_m_per_s, VELOCITIES)
    return f


def _bundled_sets():
    """Every bundled damper parameter set with the physical class that reads it."""
    out = []
    for name in list_damper_sets():
        doc = yaml.safe_load((dampers_dir() / f"{name}.yaml").read_text(encoding="utf-8"))
        if not isinstance(doc, dict) or "parameters" not in doc:
            continue  # not a parameter set
        keys = set(doc["parameters"])
        for cls in (ph.PhysicalForkParams, ph.PhysicalShockParams, ForkDamperParams, ShockParams):
            if keys == set(cls.keys()):
                out.append((name, cls))
                break
        else:
            raise AssertionError(f"{name}: no damper class reads it")
    return out


def _as_physical(name: str, cls: type):
    """The physical law of a set: a physical set as it is, a thesis-law set with its geometry."""
    p = load_damper_set(name, cls).params
    if cls is ForkDamperParams:
        base = ex._fork_base().as_dict()
        base.update({k: getattr(p, k) for k in ForkDamperParams.keys()})
        base["discharge_coefficient"] = ex._fork_base().discharge_coefficient
        return ph.PhysicalForkParams.from_mapping(base)
    return p


# --- the split --------------------------------------------------------------------------------


def test_split_holds_out_enough_rows_spread_over_the_range():
    split = ex.load_split()["tables"]
    for table_id, n_rows in (("3.1", 7), ("3.2", 5)):
        fitted, held = ex.split_rows(table_id)
        assert len(held) >= 2 and not set(fitted) & set(held)
        assert sorted(fitted + held) == list(range(n_rows))
        assert split[table_id]["reason"]
    # not only interpolations: the fastest row is held out in both damper tables
    assert 6 in ex.split_rows("3.1")[1] and 4 in ex.split_rows("3.2")[1]
    fitted, held = ex.split_rows("6.3")
    assert len(held) >= 2 and max(held) == 25.4 and not set(fitted) & set(held)


@pytest.mark.parametrize("name", ["betor_fork_physical", "works_shock_physical"])
def test_calibrated_sets_name_the_split_and_fitted_values(name):
    pset = load_damper_set(
        name, ph.PhysicalForkParams if "fork" in name else ph.PhysicalShockParams
    )
    fitted_keys = ex._FORK_KEYS if "fork" in name else ex._SHOCK_KEYS
    for key in fitted_keys:
        assert pset.provenance[key].kind == "calibrated"
        assert "holdout.yaml" in pset.provenance[key].source
    for key in ph.LITERATURE_RANGES:
        if hasattr(pset.params, key):
            assert "19" in pset.provenance[key].source  # an author-and-year citation
    for key, prov in pset.provenance.items():
        assert prov.source, key


# --- monotone and continuous ------------------------------------------------------------------


@pytest.mark.parametrize("name,cls", _bundled_sets(), ids=[n for n, _ in _bundled_sets()])
def test_physical_damping_force_is_monotone_and_continuous_for_every_set(name, cls):
    p = _as_physical(name, cls)
    if isinstance(p, ForkDamperParams):
        forces = [_fork_physical_force(p, z) for z in _fork_positions(p)]
    else:
        forces = [_shock_physical_force(p)]
    for f in forces:
        steps = np.diff(f)
        assert np.all(steps >= -1e-9), f"{name}: not monotone ({steps.min():.3g} N)"
        bound = MAX_STEP_N + MAX_STEP_REL * np.abs(f[1:])
        assert np.all(np.abs(steps) <= bound), f"{name}: step {np.max(steps):.3g} N"


def test_calibrated_fit_is_monotone_and_continuous():
    fit = ex.calibrate_fork()
    for z in _fork_positions(fit.params):
        steps = np.diff(_fork_physical_force(fit.params, z))
        assert np.all(steps >= -1e-9) and np.max(steps) <= MAX_STEP_N  # the fork: < 2 N


def test_thesis_fork_law_breaks_the_bound_the_physical_law_keeps():
    p = ForkDamperParams.load()
    f = fork_model.damping_force(p, p.rig_mean_position_m, VELOCITIES)
    assert np.min(np.diff(f)) < -(MAX_STEP_N + MAX_STEP_REL * np.max(np.abs(f)))  # issue 14


def test_annulus_and_orifice_drops_are_continuous_at_their_critical_reynolds_numbers():
    p = ph.PhysicalForkParams.load()
    a, b = p.path1_outer_radius_m, p.path1_inner_radius_m
    area = math.pi * (a * a - b * b)
    q_c = (
        p.annulus_reynolds_critical * p.viscosity_Pa_s * area / (p.density_kg_per_m3 * 2 * (a - b))
    )
    lo, hi = (
        ph.annulus_pressure_drop(a, b, q_c * (1 - 1e-9), p),
        ph.annulus_pressure_drop(a, b, q_c * (1 + 1e-9), p),
    )
    assert hi > lo and hi - lo < 1e-6 * lo
    area_o = 2e-6
    d = math.sqrt(4 * area_o / math.pi)
    q_o = p.orifice_reynolds_critical * p.viscosity_Pa_s * area_o / (p.density_kg_per_m3 * d)
    lo, hi = (
        ph.orifice_pressure_drop(area_o, q_o * (1 - 1e-9), p),
        ph.orifice_pressure_drop(area_o, q_o * (1 + 1e-9), p),
    )
    assert hi > lo and hi - lo < 1e-6 * lo


def test_literature_ranges_are_enforced():
    p = ph.PhysicalForkParams.load()
    with pytest.raises(ParameterError, match="discharge_coefficient"):
        p.replace(discharge_coefficient=0.95)
    with pytest.raises(ParameterError, match="annulus_reynolds_critical"):
        p.replace(annulus_reynolds_critical=170.0)
    for key, (lo, hi) in ph.LITERATURE_RANGES.items():
        assert lo <= getattr(p, key) <= hi


def test_physical_shock_is_the_thesis_shock_plus_seal_friction():
    p = ph.PhysicalShockParams.load().replace(seal_friction_N=30.0)
    base = ShockParams.from_mapping({k: getattr(p, k) for k in ShockParams.keys()})
    r = ph.stroke_shock(p, 0.0127, 3.0, max_step_s=1e-4)
    r0 = shock_model.simulate(base, r.t, r.z, r.zdot)
    assert r.delta_force_N == pytest.approx(
        r0.force[(r.t.size - 1) // 4] - r0.force[3 * ((r.t.size - 1) // 4)] + 60.0, rel=1e-9
    )


# --- calibrations and comparisons ---------------------------------------------------------------


def test_fork_calibration_reproduces_the_bundled_set():
    fit = ex.calibrate_fork()
    stored = ph.PhysicalForkParams.load()
    assert fit.fitted == ex.split_rows("3.1")[0] and fit.n_parameters <= fit.n_values
    for k, v in fit.values.items():
        assert getattr(stored, k) == pytest.approx(v, rel=1e-5), k


def test_shock_calibration_reproduces_the_bundled_set():
    fit = ex.calibrate_shock()
    stored = ph.PhysicalShockParams.load()
    assert fit.n_parameters <= fit.n_values
    for k, v in fit.values.items():
        assert getattr(stored, k) == pytest.approx(v, rel=1e-5, abs=1e-9), k


def test_fork_comparison_and_held_out_summary():
    frame = ex.fork_comparison()
    assert list(frame.row[frame.held_out]) == [2, 7]
    for m in ex.MODELS:
        assert f"{m}_error" in frame
    summary = ex.held_out_summary(frame)
    held = summary.loc[("delta_force", "held out")]
    # thesis simulation 1.38 %, our thesis-law model 5.22 %, the physical law 13.0 %
    assert held["thesis_sim"] == pytest.approx(1.377, abs=0.01)
    assert held["listing"] == pytest.approx(5.219, abs=0.01)
    assert held["physical"] == pytest.approx(13.0, abs=0.1)


def test_shock_comparison_uses_the_split():
    frame = ex.shock_comparison()
    assert list(frame.row[frame.held_out]) == [2, 5]
    held = ex.held_out_summary(frame).loc[("delta_force", "held out")]
    assert held["thesis_sim"] == pytest.approx(8.112, abs=0.01)
    assert held["physical"] == pytest.approx(11.87, abs=0.1)


def test_rig_comparison_is_long_with_both_quantities():
    frame = rig.rig_comparison()
    assert set(frame.quantity) == {"tr_p", "tr_h"} and len(frame) == 8
    assert set(frame.amplitude_mm[frame.held_out]) == {12.7, 25.4}
    summary = ex.held_out_summary(frame)
    assert summary.loc[("tr_p", "held out"), "thesis_sim"] == pytest.approx(0.180, abs=1e-3)
    assert summary.loc[("tr_h", "held out"), "thesis_sim"] == pytest.approx(0.053, abs=1e-3)


@pytest.mark.slow
def test_rig_calibration_reproduces_the_stored_setting():
    fit = rig.calibrate_rig()
    stored = rig.load_rig_setting()
    assert fit.n_parameters <= fit.n_values
    for k, v in fit.values.items():
        assert getattr(stored, k) == pytest.approx(v, rel=1e-5), k


# --- figures and command line -------------------------------------------------------------------


def test_plots_draw_both_laws_and_the_rig():
    axes = ex.plot_stroke_comparison("fork", 25.4, 3.0)
    assert len(axes[0].lines) >= 2 and len(axes[1].lines) >= 2
    axes = rig.plot_rig_tr(n=4)
    assert len(axes[0].lines) == 5
    import matplotlib.pyplot as plt

    plt.close("all")


@pytest.mark.parametrize("which", ["fork", "shock"])
def test_cli_law_option(which, capsys):
    argv = ["damper", which, "--amplitude-mm", "25.4", "--frequency-hz", "3", "--json"]
    assert cli_main([*argv, "--law", "physical"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["law"] == "physical" and doc["params"].endswith("_physical")
    assert cli_main(argv) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["law"] == "thesis" and not doc["params"].endswith("_physical")


def test_cli_rejects_a_thesis_set_with_the_physical_law(capsys):
    argv = ["damper", "fork", "--law", "physical", "--params", "betor_fork"]
    assert cli_main([*argv, "--amplitude-mm", "25.4", "--frequency-hz", "3"]) == 2
    assert "annulus_reynolds_critical" in capsys.readouterr().err


def test_comparison_summary_states_parameters_beside_values():
    fork = ex.fork_comparison()
    shock = ex.shock_comparison()
    rig_frame = rig.rig_comparison()
    summary = rig.comparison_summary(fork, shock, rig_frame)
    assert len(summary) == 8 and set(summary.split) == {"fitted", "held out"}
    assert (summary.n_parameters <= summary.n_values).all()
    assert ex.FIT_SIZES["3.1"] == (ex.calibrate_fork().n_parameters, 5)


def test_display_frame_names_the_split_and_the_models():
    frame = ex.fork_comparison()
    shown = ex.display_frame(frame, "N")
    assert list(shown.split) == ["held out" if h else "fitted" for h in frame.held_out]
    assert "physical model (ours) [N]" in shown and "physical model − exp. [%]" in shown
    names = {"physical": "calibrated rig (ours)"}
    rig_shown = ex.display_frame(rig.rig_comparison().query("quantity == 'tr_p'"), "-", names)
    assert "calibrated rig (ours) [-]" in rig_shown and "calibrated rig − exp. [-]" in rig_shown
    assert "Y [mm]" in rig_shown and "quantity" not in rig_shown


def test_listing_rig_guide_friction_ratio_and_comparison_argument():
    unscaled, design = rig.listing_rig(guide_friction_ratio=2.0)
    assert unscaled.guide_friction_N == 2.0 * unscaled.seal_friction_N
    default = rig.rig_comparison()
    same = rig.rig_comparison(listing=rig.listing_rig())
    assert default.equals(same)
    other = rig.rig_comparison(listing=(unscaled, design))
    assert not other.listing.equals(default.listing)
    assert other.physical.equals(default.physical)  # the calibrated rig does not move
