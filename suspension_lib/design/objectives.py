"""The objectives a design is judged by: chapter 6's U_f and U_t, and a cheap static one.

Each objective is ``fn(system, ...) -> dict[str, float]``: the objective first, then its
parts. They are injected into a :class:`~suspension_lib.design.problem.DesignProblem` and
into :func:`suspension_lib.sweep.run_sweep` as callables (module-level functions, so that
Dask pickles them by reference).

* U_f (eq. 6.1): the trapezoid of I_f over the 16 listing amplitudes (OPTF UREAL), with the
  frequencies f1 and 8·f1 from the *unscaled* set, as OPTF computes them once.
* U_t (eq. 6.3): 500 − the trapezoid of THERIT over the 26 velocity steps (OPTT UREAL).
* :func:`static_evaluator`: the small-motion natural frequency and the static force at full
  travel (not a thesis objective; for tests and demonstrations of the sweeps).

With ``model="physical"`` (or ``"physical-2dof"``) U_f and U_t are computed the same way on
the physical model's steady states and velocity steps (:mod:`suspension_lib.model.physical`),
and the result carries the ride-height parts (:func:`ride_height_parts`): the static sag
against the band of ``data/physical/ride_height.yaml`` and the bottom-out margin on the
listing's velocity steps (up to the thesis's largest, 6 m/s). The listing model's results
are unchanged (the same code path, to the bit).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from suspension_lib.model import physical as physical_model
from suspension_lib.model.forces import air_spring_force_N, air_spring_stiffness_N_per_m
from suspension_lib.model.physical import PhysicalParams, RideHeightBand
from suspension_lib.params import ParameterError, SystemParams
from suspension_lib.performance import indices
from suspension_lib.performance.listing import listing_velocities


def frequency_objective(
    system: SystemParams,
    base: SystemParams | None = None,
    stick: str = "thesis",
    model: str = "listing",
    physical: PhysicalParams | None = None,
    accelerate: bool = False,
) -> dict[str, float]:
    """U_f of one design and its parts (eq. 6.1, OPTF UREAL).

    Parameters
    ----------
    system : SystemParams
        The design evaluated (SI).
    base : SystemParams, optional
        The unscaled set the listing's f1 = FREQ(1) comes from; ``system`` if omitted.
    stick : str
        Stick model.
    model : {"listing", "physical", "physical-2dof"}
        The model (module docstring).
    physical : PhysicalParams, optional
        Parameters of the physical model (default: the bundled ones).
    accelerate : bool
        The steady states with the opt-in acceleration of
        :mod:`suspension_lib.model.harmonic` (``accelerate``; the listing and the one-mass
        physical model); default the thesis's period-by-period settling.

    Returns
    -------
    dict
        ``objective`` (U_f), ``max_travel_m`` (largest ``|z|`` of the runs; physical: about
        the sag), ``if_first`` and ``if_last`` (I_f at the smallest and largest
        amplitude), ``tr_fundamental_max``, ``tr_high_max``; physical models also
        :func:`ride_height_parts` and the split of U_f (:func:`frequency_objective_split`):
        ``uf_fundamental_part`` (the trapezoid of TR(f1)) and ``uf_high_part`` (of the
        weighted 100·D·TR(8·f1)).

    Examples
    --------
    >>> from suspension_lib import params
    >>> out = frequency_objective(params.load("optf").system)
    >>> list(out)[:2], round(out["objective"], 3)
    (['objective', 'max_travel_m'], 13.091)
    """
    if physical_model.check_model(model) == "listing":
        return frequency_objectives([system], base=base, stick=stick, accelerate=accelerate)[0]
    if accelerate and model == "physical-2dof":
        raise ParameterError(
            "accelerate: the steady-state acceleration is for the listing and the one-mass "
            "physical model"
        )
    fast = {"accelerate": True} if accelerate else {}
    r = indices.frequency_index(system, base, stick, model=model, physical=physical, **fast)
    return {
        **_frequency_parts(r),
        **frequency_objective_split(r),
        **ride_height_parts(system, model, physical),
    }


def frequency_objective_split(r: indices.FrequencyIndexResult) -> dict[str, float]:
    """U_f (eq. 6.1) split into its two terms: the trapezoid of TR(f1) (the resonance) and
    the trapezoid of the weighted D·100·TR(8·f1) (the high frequency); they add up to U_f.

    The trapezoid is linear, so each term is U_f times its share of the summed index.

    Examples
    --------
    >>> from suspension_lib import params
    >>> r = indices.frequency_index(params.load("optf").system)
    >>> parts = frequency_objective_split(r)
    >>> round(parts["uf_fundamental_part"] + parts["uf_high_part"], 4) == round(r.objective, 4)
    True
    """
    total = float(np.sum(r.index[:-1] + r.index[1:]))
    share = float(np.sum(r.tr_fundamental[:-1] + r.tr_fundamental[1:])) / total if total else 0.0
    return {
        "uf_fundamental_part": r.objective * share,
        "uf_high_part": r.objective * (1.0 - share),
    }


def _frequency_parts(r: indices.FrequencyIndexResult) -> dict[str, float]:
    """The parts of U_f a frequency-index result gives (:func:`frequency_objective`)."""
    return {
        "objective": r.objective,
        "max_travel_m": r.max_abs_relative_displacement_m,
        "if_first": float(r.index[0]),
        "if_last": float(r.index[-1]),
        "tr_fundamental_max": float(r.tr_fundamental.max()),
        "tr_high_max": float(r.tr_high.max()),
    }


def frequency_objectives(
    systems: Sequence[SystemParams],
    base: SystemParams | None = None,
    stick: str = "thesis",
    accelerate: bool = False,
) -> list[dict[str, float]]:
    """:func:`frequency_objective` of many designs in one engine call (parallel over cases).

    Each result is the one :func:`frequency_objective` gives for that design, to the bit
    (:func:`~suspension_lib.performance.indices.frequency_indices`).

    Parameters
    ----------
    systems : sequence of SystemParams
        The designs evaluated (SI).
    base : SystemParams, optional
        The unscaled set f1 comes from; each design's own if omitted.
    stick : str
        Stick model.
    accelerate : bool
        As :func:`frequency_objective`.

    Returns
    -------
    list of dict
        One :func:`frequency_objective` result per design, in order.

    Examples
    --------
    >>> from suspension_lib import params
    >>> optf = params.load("optf").system
    >>> soft = optf.replace(spring_rate_N_per_m=0.8 * optf.spring_rate_N_per_m)
    >>> both = frequency_objectives([optf, soft], base=optf)
    >>> round(both[0]["objective"], 3), both[1] == frequency_objective(soft, base=optf)
    (13.091, True)
    """
    return [
        _frequency_parts(r)
        for r in indices.frequency_indices(
            systems, params_unscaled=base, stick=stick, accelerate=accelerate
        )
    ]


def time_objective(
    system: SystemParams,
    stick: str = "thesis",
    model: str = "listing",
    physical: PhysicalParams | None = None,
) -> dict[str, float]:
    """U_t of one design and its parts (eq. 6.3, OPTT UREAL).

    Parameters
    ----------
    system : SystemParams
        The design evaluated (SI).
    stick : str
        Stick model.
    model : {"listing", "physical", "physical-2dof"}
        The model (module docstring).
    physical : PhysicalParams, optional
        Parameters of the physical model (default: the bundled ones).

    Returns
    -------
    dict
        ``objective`` (U_t), ``max_travel_m`` (largest stroke over the velocity steps, the
        listing's XMMAX; physical: the absolute travel from full extension),
        ``travel_margin_m`` (z_max − max travel, the constraint PHI(5); physical: the
        bottom-out margin), ``integral_it`` and ``it_peak_percent``; physical models also
        :func:`ride_height_parts` (whose ``bottom_out_margin_m`` is ``travel_margin_m``).

    Examples
    --------
    >>> from suspension_lib import params
    >>> out = time_objective(params.load("optt").system)
    >>> round(out["objective"], 2), out["travel_margin_m"] < 0  # optt's set strokes past z_max
    (246.98, True)
    """
    if physical_model.check_model(model) == "listing":
        r = indices.time_index(system, stick=stick)
    else:
        r = indices.time_index(system, stick=stick, model=model, physical=physical)
    travel = float(np.max(r.steps.max_travel_m))
    out = {
        "objective": r.objective,
        "max_travel_m": travel,
        "travel_margin_m": system.max_travel_m - travel,
        "integral_it": r.integral_it,
        "it_peak_percent": float(np.max(r.steps.it_percent)),
    }
    if model != "listing":
        out.update(ride_height_parts(system, model, physical, bottom_out_m=out["travel_margin_m"]))
    return out


def bottom_out_margin_m(
    system: SystemParams, model: str = "physical", physical: PhysicalParams | None = None
) -> float:
    """``max_travel_m`` − the largest travel of the listing's velocity steps, m (physical).

    The steps (1 to 6 m/s, the thesis's design velocities) start at the sag; a negative
    margin is a bottom-out (the stroke runs into the stop by that much).

    Examples
    --------
    >>> from suspension_lib import params
    >>> round(bottom_out_margin_m(params.load("optt").system) * 1000, 2)  # mm
    -0.84
    """
    from suspension_lib.model.transient import velocity_steps

    steps = velocity_steps(system, listing_velocities(), model=model, physical=physical)
    return float(system.max_travel_m - np.max(steps.max_travel_m))


def ride_height_parts(
    system: SystemParams,
    model: str = "physical",
    physical: PhysicalParams | None = None,
    band: RideHeightBand | None = None,
    bottom_out_m: float | None = None,
) -> dict[str, float]:
    """The ride-height constraints of a physical design, as margins ``g ≥ 0``.

    Parameters
    ----------
    system : SystemParams
        The design (SI).
    model : {"physical", "physical-2dof"}
        The model of the velocity steps.
    physical : PhysicalParams, optional
        Parameters of the physical model (default: the bundled ones).
    band : RideHeightBand, optional
        The sag band (default: ``data/physical/ride_height.yaml``, 25-35 %).
    bottom_out_m : float, optional
        The bottom-out margin when the caller has run the steps already (U_t).

    Returns
    -------
    dict
        ``sag_m``, ``sag_percent``, ``sag_min_margin_percent``, ``sag_max_margin_percent``
        (:func:`~suspension_lib.model.physical.sag_margins_percent`) and
        ``bottom_out_margin_m`` (:func:`bottom_out_margin_m`).

    Examples
    --------
    >>> from suspension_lib import params
    >>> parts = ride_height_parts(params.load("optf").system)
    >>> round(parts["sag_percent"], 1), parts["sag_max_margin_percent"] < 0  # too much sag
    (44.5, True)
    """
    if bottom_out_m is None:
        bottom_out_m = bottom_out_margin_m(system, model, physical)
    return {
        "sag_m": physical_model.static_sag_m(system, physical),
        **physical_model.sag_margins_percent(system, band, physical),
        "bottom_out_margin_m": float(bottom_out_m),
    }


def static_evaluator(system: SystemParams) -> dict[str, float]:
    """Static elastic force at full travel and small-motion natural frequency (cheap, demo).

    Physics-light, for tests and demonstrations of the sweep machinery, not a thesis
    objective. The air spring is the listing's (eqs. 2.44-2.46,
    :func:`~suspension_lib.model.forces.air_spring_force_N`); its tangent stiffness at
    ``z = 0`` (:func:`~suspension_lib.model.forces.air_spring_stiffness_N_per_m`) gives the
    undamped natural frequency of the sprung mass ``f_n = sqrt((k + MRT A²/V0²)/m) / 2π``.
    Friction and damping are ignored.

    Parameters
    ----------
    system : SystemParams
        The design (SI).

    Returns
    -------
    dict
        ``natural_frequency_hz`` (the objective), ``force_at_max_travel_N`` (spring + air at
        ``z_max``), ``spring_force_N``, ``air_force_N`` and ``air_stiffness_N_per_m``.

    Examples
    --------
    >>> from suspension_lib import params
    >>> out = static_evaluator(params.load("optf").system)
    >>> list(out)[0], round(out["natural_frequency_hz"], 3) > 0
    ('natural_frequency_hz', True)
    """
    k = system.spring_rate_N_per_m
    z = system.max_travel_m
    air = air_spring_force_N(system, z)
    k_air = air_spring_stiffness_N_per_m(system)
    return {
        "natural_frequency_hz": math.sqrt((k + k_air) / system.mass_kg) / (2.0 * math.pi),
        "force_at_max_travel_N": k * z + air,
        "spring_force_N": k * z,
        "air_force_N": air,
        "air_stiffness_N_per_m": k_air,
    }


CHAPTER6_OBJECTIVES = {"frequency": frequency_objective, "time": time_objective}
"""Chapter 6's objective of each domain (``suspension optimize DOMAIN``)."""

CHAPTER6_BATCH_OBJECTIVES = {"frequency": frequency_objectives}
"""The domains whose objective has a batched form (many designs in one engine call)."""

__all__ = [
    "CHAPTER6_BATCH_OBJECTIVES",
    "CHAPTER6_OBJECTIVES",
    "bottom_out_margin_m",
    "frequency_objective",
    "frequency_objective_split",
    "frequency_objectives",
    "ride_height_parts",
    "static_evaluator",
    "time_objective",
]
