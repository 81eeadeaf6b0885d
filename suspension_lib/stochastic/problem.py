"""Stochastic optimization of chapter 7 (§7.6.2, eq. 7.3, Tables 7.3 and 7.4).

The performance index for random input (Karnopp & Trikha) is

    I_r = E[ẍ²] + D·E[z²]                                                     (7.3)

evaluated with an equivalent linearization (the thesis uses DHLFM) of the nonlinear model
under the input spectrum.

Choices the thesis does not state (reading notes §6 item 3)
-----------------------------------------------------------
*How E[·] sums over the lines.* The spectra are power spectra (mean square per line), so
the expected mean squares are the **sums of the line mean squares**: ``E[ẍ²] = Σ_i S_a,i``
(eq. 7.1) and ``E[z²] = Σ_i z_rms,i²`` (eq. 7.2), the total mean squares.

*Units of D.* D carries s⁻⁴. Both terms are lengths squared over the same time unit, so
changing from SI to the listings' ft-s units divides *both* by 0.3048²: I_r changes by a
constant factor and **the optimum is the same for D = 1 in SI and in program units**. What
D = 1 does not do is weight the two terms comparably: for the ``stochastic`` set under the
field reconstruction, E[ẍ²] ≈ 12 (m/s²)² and E[z²] ≈ 4×10⁻⁴ m², so D = 1 s⁻⁴ gives the
displacement about 3×10⁻⁵ of the index. D = 1 is used as printed (SI, identical to program
units); the displacement is kept in check mainly by the stroke constraint below.

*Design factors.* As in chapter 6 (:mod:`suspension_lib.design.problem`, OPTISEP's COPT), a
design is a set of multiplicative factors on the base set, all starting at 1.0: ``k``,
``V0``, ``Fseal``, ``T`` (T_p + T_or, both directions), ``Thyd`` (see
:data:`suspension_lib.design.factors.DESIGN_FACTORS`) and, for Table 7.4, ``P0``. Without ``P0``
among the variables, the V0 factor keeps MRT fixed (chapter 6's convention, P0 ∝ 1/c_V);
with it, ``P0`` multiplies the initial pressure independently of V0: MRT = c_V·c_P·MRT₀
(reading notes, Table 7.4: P0 needs a factor on the gas constant besides V0).

*Constraints.* Every factor ≥ 0, and a stroke (rattle-space) constraint: three times the
total rms relative displacement stays within the stroke and the air column,
``3·√E[z²] ≤ min(z_max, V0/A)`` (the ``g ≥ 0`` form is the margin in m). A smaller V0 also
shortens the usable stroke: ``z_max = min(z_max,0, 0.9·V0/A)`` (SHL50's ``ZMAX=.9*VO/AC``,
which is how the ``stochastic`` set defines its stroke). The thesis's own
constraints for these runs are not printed; chapter 6's ``c5·V0 ≥ A·z_max`` would forbid
both V0 optima the thesis reports (ratios 0.79 and 0.02 against a minimum of 0.9 for the
``stochastic`` set), so it is not used here.

*Model.* The Appendix III model (``stochastic`` set, the "laboratory model without guidance
stiction" of Table 7.3) with all three nonlinearities, linearized by DHLFM with the
default (tight) tolerances, field spectrum (the **reconstruction**).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pandas as pd

from suspension_lib.design.factors import (
    FACTOR_ORDER,
    PRESSURE_FACTOR,
    STOCHASTIC_FACTORS,
    apply_design,
    si_values,
)
from suspension_lib.design.hooke_jeeves import seek
from suspension_lib.design.problem import DesignMap, DesignProblem, Objective
from suspension_lib.model.physical import (
    PhysicalParams,
    about_equilibrium,
    check_model,
    sag_margins_percent,
    static_sag_m,
)
from suspension_lib.params import ParameterError, SystemParams
from suspension_lib.stochastic.linearization import METHODS, LinearizationResult, linearize
from suspension_lib.stochastic.spectra import Spectrum, load

TABLE_7_3_VARIABLES: tuple[str, ...] = ("T", "V0")
"""The two-parameter problem (orifice area → T, air column volume V0; D = 0)."""
TABLE_7_4_VARIABLES: tuple[str, ...] = ("k", "V0", "Fseal", "T", "P0")
"""The five-parameter problem (D = 1), in the row order of Table 7.4."""
ZMAX_FRACTION = 0.9
"""Usable stroke as a fraction of the air column V0/A when V0 is reduced (SHL50's
``ZMAX=.9*VO/AC``, the stroke of the ``stochastic`` set)."""
STROKE_PEAK_FACTOR = 3.0
"""Peak factor of the stroke constraint (3σ of the relative displacement)."""


def stochastic_index(result: LinearizationResult, weight_D: float = 0.0) -> dict[str, float]:
    """I_r of eq. 7.3 from a linearization's response spectra.

    Parameters
    ----------
    result : LinearizationResult
        Response spectra of the design (any method).
    weight_D : float
        The weight D, s⁻⁴ (see the module docstring).

    Returns
    -------
    dict
        ``objective`` (I_r, (m/s²)²), ``ms_acceleration`` (E[ẍ²] = Σ S_a,i),
        ``ms_displacement`` (E[z²] = Σ z_rms,i², m²), ``rms_displacement_m``,
        ``peak_ms_acceleration`` (largest line of S_a) and ``peak_frequency_hz``.
    """
    acc = float(np.sum(result.ms_acceleration))
    ms_z = float(np.sum(result.rms_displacement_m**2))
    i = int(np.argmax(result.ms_acceleration))
    return {
        "objective": acc + weight_D * ms_z,
        "ms_acceleration": acc,
        "ms_displacement": ms_z,
        "rms_displacement_m": math.sqrt(ms_z),
        "peak_ms_acceleration": float(result.ms_acceleration[i]),
        "peak_frequency_hz": float(result.frequencies_hz[i]),
    }


def stochastic_objective(
    system: SystemParams,
    spectrum: Spectrum | str = "field",
    weight_D: float = 0.0,
    method: str = "DHLFM",
    model: str = "listing",
    physical: PhysicalParams | None = None,
) -> dict[str, float]:
    """I_r (eq. 7.3) of one design and its parts, with the stroke margin.

    Parameters
    ----------
    system : SystemParams
        The design (all nonlinearities as set; the ``all`` case is applied).
    spectrum : Spectrum or str
        Input spectrum or a name for :func:`.spectra.load` (default: the field
        **reconstruction**).
    weight_D : float
        D of eq. 7.3, s⁻⁴.
    method : str
        Linearization method (:data:`.linearization.METHODS`; the thesis uses DHLFM).
    model : {"listing", "physical"}
        ``physical``: the one-mass physical model linearized about its sag
        (:func:`~suspension_lib.model.physical.about_equilibrium`: gravity balanced by the
        static forces, the air spring's increment about z_s); the stops become the stroke
        constraint on both sides, ``min(z_s, z_max − z_s) − 3·√E[z²]``, and the result
        carries the sag margins (:func:`~suspension_lib.model.physical.sag_margins_percent`).
        The linearization has one mass: ``physical-2dof`` is refused.
    physical : PhysicalParams, optional
        Parameters of the physical model (default: the bundled ones).

    Returns
    -------
    dict
        :func:`stochastic_index`'s fields and ``stroke_margin_m`` =
        ``min(z_max, V0/A) − 3·√E[z²]`` (the constraint, ≥ 0 when met).

    Examples
    --------
    >>> from suspension_lib import params
    >>> out = stochastic_objective(params.load("stochastic").system, model="physical")
    >>> round(out["sag_percent"], 1), out["stroke_margin_m"] > 0
    (32.9, True)
    """
    spec = load(spectrum) if isinstance(spectrum, str) else spectrum
    if check_model(model) != "listing":
        if model != "physical":
            raise ParameterError("model: the stochastic linearization has one mass (physical)")
        sag = static_sag_m(system, physical)
        out = stochastic_index(
            linearize(about_equilibrium(system, physical), spec, method, "all"), weight_D
        )
        stroke = min(sag, system.max_travel_m - sag)
        out["stroke_margin_m"] = stroke - STROKE_PEAK_FACTOR * out["rms_displacement_m"]
        out.update(sag_margins_percent(system, phys=physical))
        return out
    out = stochastic_index(linearize(system, spec, method, "all"), weight_D)
    column = system.air_volume_m3 / system.air_area_m2 if system.air_area_m2 > 0 else math.inf
    out["stroke_margin_m"] = (
        min(system.max_travel_m, column) - STROKE_PEAK_FACTOR * out["rms_displacement_m"]
    )
    return out


def balanced_weight(
    system: SystemParams, spectrum: Spectrum | str = "field", method: str = "DHLFM"
) -> float:
    """The D that gives both terms of eq. 7.3 the same size for ``system``: E[ẍ²]/E[z²], s⁻⁴.

    A sensitivity alternative to the printed D = 1 (see the module docstring).
    """
    parts = stochastic_objective(system, spectrum, 0.0, method)
    return parts["ms_acceleration"] / parts["ms_displacement"]


def stochastic_system(
    base: SystemParams, factors: Mapping[str, float], pressure_varied: bool = False
) -> SystemParams:
    """The system of a chapter 7 design (see the module docstring for ``P0`` and the stroke).

    Parameters
    ----------
    base : SystemParams
        The existing design.
    factors : mapping
        Every factor of :data:`STOCHASTIC_FACTORS`.
    pressure_varied : bool
        ``P0`` is a variable: MRT = c_V·c_P·MRT₀ (else MRT stays fixed, P0 ∝ 1/c_V).

    Examples
    --------
    >>> from suspension_lib import params
    >>> base = params.load("stochastic").system
    >>> f = {**dict.fromkeys(STOCHASTIC_FACTORS, 1.0), "V0": 0.5}
    >>> stochastic_system(base, f).air_gas_constant_J == base.air_gas_constant_J
    True
    """
    design: dict[str, float] = {name: factors[name] for name in FACTOR_ORDER}
    if pressure_varied:
        design["air_gas_constant_J"] = (
            base.air_gas_constant_J * factors["V0"] * factors[PRESSURE_FACTOR]
        )
    if base.air_area_m2 > 0.0:
        column = factors["V0"] * base.air_volume_m3 / base.air_area_m2
        design["max_travel_m"] = min(base.max_travel_m, ZMAX_FRACTION * column)
    return apply_design(base, design)


@dataclass
class StochasticProblem(DesignProblem):
    """A chapter 7 optimization problem: a :class:`~suspension_lib.design.problem.DesignProblem`
    whose injected objective is the stochastic index I_r (:func:`stochastic_objective`).

    The caching, the evaluation count and the factor bookkeeping are the design problem's;
    this class builds the objective from the spectrum, D and the method, adds the ``P0``
    factor (:func:`stochastic_system`) and the stroke constraint (``stroke_margin_m`` ≥ 0,
    no V0 floor).

    Parameters
    ----------
    base : SystemParams
        The existing design (all factors 1.0), e.g. the ``stochastic`` set.
    variables : sequence of str
        Factors varied, from :data:`STOCHASTIC_FACTORS`.
    spectrum : Spectrum
        Input spectrum (default: the field reconstruction).
    weight_D : float
        D of eq. 7.3, s⁻⁴.
    method : str
        Linearization method (DHLFM, the thesis's).
    model : {"listing", "physical"}
        The model (:func:`stochastic_objective`); ``physical`` adds the sag band's margins
        to the (two-sided) stroke constraint.

    Examples
    --------
    >>> from suspension_lib import params
    >>> p = StochasticProblem(params.load("stochastic").system, variables=("T", "V0"))
    >>> p.factors([0.5, 1.0])["P0"], p.margins
    (1.0, ('stroke_margin_m',))
    """

    objective_fn: Objective | None = field(default=None, init=False)
    variables: Sequence[str] = TABLE_7_3_VARIABLES
    spectrum: Spectrum | None = None
    weight_D: float = 0.0
    method: str = "DHLFM"
    model: str = "listing"
    margins: tuple[str, ...] = field(default=("stroke_margin_m",), init=False)
    v0_floor: bool = field(default=False, init=False)
    factor_names: tuple[str, ...] = field(default=STOCHASTIC_FACTORS, init=False)
    design_map: DesignMap = field(default=apply_design, init=False)

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.method not in METHODS:
            raise ParameterError(f"method: must be one of {', '.join(METHODS)}")
        if not (math.isfinite(self.weight_D) and self.weight_D >= 0.0):
            raise ParameterError(f"weight_D: must be finite and >= 0 (got {self.weight_D})")
        if self.spectrum is None:
            self.spectrum = load("field")
        if self.model != "listing":
            self.margins = ("stroke_margin_m", "sag_min_margin_percent", "sag_max_margin_percent")
        self.objective_fn = functools.partial(
            stochastic_objective,
            spectrum=self.spectrum,
            weight_D=self.weight_D,
            method=self.method,
            model=self.model,
        )
        self.design_map = functools.partial(
            stochastic_system, pressure_varied=PRESSURE_FACTOR in self.variables
        )

    def physical(self, x: Sequence[float]) -> dict[str, float]:
        """Table 7.3/7.4-style SI values of a design: k, V0, F_seal, T, P0 (kPa)."""
        values = si_values(self.system(x), ("k", "V0", "Fseal", "T", "P0"))
        values["P0"] /= 1e3
        return values


@dataclass(frozen=True)
class StochasticOptimum:
    """Result of :func:`optimize`.

    Attributes
    ----------
    problem : StochasticProblem
    factors : dict
        Optimal factor of every varied variable.
    existing, optimal : dict
        :func:`stochastic_objective` fields of the existing design and of the optimum.
    existing_values, optimal_values : dict
        :meth:`StochasticProblem.physical` of both.
    ratios : dict
        optimal/existing of k, V0, Fseal, T, P0 (what Tables 7.3/7.4 compare).
    existing_response, optimal_response : LinearizationResult
        The spectra of both designs (Figs. 7.15-7.17).
    nfev : int
        Distinct objective evaluations.
    message : str
        Optimizer message.
    improved_by_random_search : bool
    """

    problem: StochasticProblem
    factors: dict[str, float]
    existing: dict[str, float]
    optimal: dict[str, float]
    existing_values: dict[str, float]
    optimal_values: dict[str, float]
    ratios: dict[str, float]
    existing_response: LinearizationResult
    optimal_response: LinearizationResult
    nfev: int
    message: str
    improved_by_random_search: bool

    @property
    def peak_reduction_percent(self) -> float:
        """Reduction of the peak line of the ms acceleration spectrum, % (Fig. 7.15)."""
        return 100.0 * (
            1.0 - self.optimal["peak_ms_acceleration"] / self.existing["peak_ms_acceleration"]
        )

    @property
    def ms_reduction_percent(self) -> float:
        """Reduction of the total ms acceleration E[ẍ²], %."""
        return 100.0 * (1.0 - self.optimal["ms_acceleration"] / self.existing["ms_acceleration"])


def optimize(
    base: SystemParams,
    variables: Sequence[str] = TABLE_7_3_VARIABLES,
    spectrum: Spectrum | str = "field",
    weight_D: float = 0.0,
    method: str = "DHLFM",
    seed: int = 0,
    max_nfev: int = 1500,
    rmin: float = 0.5,
    rmax: float = 1.5,
    **seek_options: Any,
) -> StochasticOptimum:
    """Minimize I_r by the chapter 6 optimizer (Hooke-Jeeves from 1.0, then a random search).

    Parameters
    ----------
    base : SystemParams
        Existing design.
    variables : sequence of str
        Factors varied (:data:`TABLE_7_3_VARIABLES`, :data:`TABLE_7_4_VARIABLES`).
    spectrum : Spectrum or str
        Input spectrum (default: the field reconstruction).
    weight_D : float
        D of eq. 7.3, s⁻⁴.
    method : str
        Linearization method.
    seed : int
        Seed of the random search (:func:`suspension_lib.design.hooke_jeeves.seek`).
    max_nfev : int
        Evaluation budget of each pattern search.
    rmin, rmax : float
        Range estimate of the factors: steps are 0.1 and 0.01 of ``rmax − rmin`` (OPTF's
        F and G); the random box has half that range.
    **seek_options
        Further options of :func:`suspension_lib.design.hooke_jeeves.seek`.
    """
    spec = load(spectrum) if isinstance(spectrum, str) else spectrum
    problem = StochasticProblem(
        base, variables=tuple(variables), spectrum=spec, weight_D=weight_D, method=method
    )
    x0 = np.ones(len(problem.variables))
    result = seek(
        problem.objective,
        x0,
        rmin,
        rmax,
        constraints=problem.constraints(),
        seed=seed,
        max_nfev=max_nfev,
        **seek_options,
    )
    ex_sys, opt_sys = problem.system(x0), problem.system(result.x)
    existing_values, optimal_values = problem.physical(x0), problem.physical(result.x)
    ratios = {k: optimal_values[k] / existing_values[k] for k in existing_values}
    return StochasticOptimum(
        problem=problem,
        factors=dict(zip(problem.variables, map(float, result.x), strict=True)),
        existing=problem.evaluate(x0),
        optimal=problem.evaluate(result.x),
        existing_values=existing_values,
        optimal_values=optimal_values,
        ratios=ratios,
        existing_response=linearize(ex_sys, spec, method, "all"),
        optimal_response=linearize(opt_sys, spec, method, "all"),
        nfev=int(result.nfev),
        message=result.message,
        improved_by_random_search=bool(result.improved_by_random_search),
    )


def thesis_ratios(table: pd.DataFrame) -> dict[str, float]:
    """optimal/existing per parameter of ``thesis.load_table("7.3")`` or ``("7.4")``.

    Parameters
    ----------
    table : pandas.DataFrame
        Columns ``parameter``, ``existing``, ``optimal``.
    """
    return {
        str(r["parameter"]): float(r["optimal"]) / float(r["existing"]) for _, r in table.iterrows()
    }


def same_direction(ours: float, thesis: float, rtol: float = 1e-3) -> bool:
    """Whether two ratios move the same way from 1 (both up or both down; both ≈ 1 too)."""
    a = 0 if abs(ours - 1.0) <= rtol else (1 if ours > 1.0 else -1)
    b = 0 if abs(thesis - 1.0) <= rtol else (1 if thesis > 1.0 else -1)
    return a == b


__all__ = [
    "STOCHASTIC_FACTORS",
    "balanced_weight",
    "stochastic_system",
    "STROKE_PEAK_FACTOR",
    "ZMAX_FRACTION",
    "StochasticOptimum",
    "StochasticProblem",
    "TABLE_7_3_VARIABLES",
    "TABLE_7_4_VARIABLES",
    "optimize",
    "same_direction",
    "stochastic_index",
    "stochastic_objective",
    "thesis_ratios",
]
