"""A design problem: a base set, the factors that vary, an injected objective, constraints.

The objective is a callable ``fn(system) -> {"objective": U, ...parts}`` (chapter 6's U_f
and U_t in :mod:`suspension_lib.design.objectives`, chapter 7's I_r in
:mod:`suspension_lib.stochastic.problem`); the problem adds the factor bookkeeping, the
cache, the evaluation count and the constraints, whatever the objective.

Constraints (the listings' CONST), as ``g(x) ≥ 0`` in this order: each varied factor ≥ 0,
except the V0 factor, which keeps the air column from being exhausted at full travel,
``c5·V0 ≥ A·z_max`` (the listing's ``X(5) − .872 ≥ 0``, 0.872 = AC·1.09/VO exactly,
computed here from the set; ``v0_floor=False`` drops it for chapter 7); then each part of
the objective named in ``margins`` ≥ 0 (in the time domain the travel margin, the
listing's ``1.09 − XMMAX ≥ 0``).

With ``model="physical"`` (:func:`chapter6_problem`) the ride-height constraints
(:data:`RIDE_HEIGHT_MARGINS`: the static sag within the band of
``data/physical/ride_height.yaml``, no bottom-out on the velocity steps) follow the thesis's,
as further margins handled by the same exterior penalty (eq. 6.4). In the time domain the
thesis's travel margin *is* the bottom-out margin (the physical steps start at the sag and
their travel is absolute), so it is not counted twice.
"""

from __future__ import annotations

import functools
import inspect
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from suspension_lib.design.factors import (
    FACTOR_ORDER,
    apply_design,
    check_variables,
    full_factors,
)
from suspension_lib.design.objectives import CHAPTER6_BATCH_OBJECTIVES, CHAPTER6_OBJECTIVES
from suspension_lib.model.physical import PhysicalParams, check_model, check_system
from suspension_lib.params import ParameterError, SystemParams

DOMAINS: tuple[str, ...] = tuple(CHAPTER6_OBJECTIVES)
"""Chapter 6's domains, ``frequency`` and ``time``."""

CHAPTER6_MARGINS: dict[str, tuple[str, ...]] = {"frequency": (), "time": ("travel_margin_m",)}
"""Parts of each chapter 6 objective that are constraints (≥ 0)."""

RIDE_HEIGHT_MARGINS: dict[str, tuple[str, ...]] = {
    "frequency": ("sag_min_margin_percent", "sag_max_margin_percent", "bottom_out_margin_m"),
    "time": ("sag_min_margin_percent", "sag_max_margin_percent"),
}
"""The physical model's ride-height margins of each domain, after :data:`CHAPTER6_MARGINS`
(:func:`~suspension_lib.design.objectives.ride_height_parts`)."""

#: Objective value returned for a design the model cannot evaluate (a factor < 0, or an air
#: column exhausted): large enough that no search accepts it, finite for DE.
INVALID_OBJECTIVE = 1e9

Objective = Callable[[SystemParams], Mapping[str, float]]
"""``fn(system) -> {"objective": U, part: value, ...}``."""

BatchObjective = Callable[[Sequence[SystemParams]], Sequence[Mapping[str, float]]]
"""``fn(systems) -> [{"objective": U, ...}, ...]``: the objective of many designs at once."""

DesignMap = Callable[[SystemParams, Mapping[str, float]], SystemParams]
"""``fn(base, factors) -> system``: how a full factor mapping becomes a system."""


@dataclass
class DesignProblem:
    """An optimization problem over multiplicative design factors, with an injected objective.

    Parameters
    ----------
    base : SystemParams
        The existing design (all factors 1.0).
    objective : callable
        ``fn(system) -> {"objective": U, ...}`` (e.g. a :func:`functools.partial` of
        :func:`~suspension_lib.design.objectives.frequency_objective`).
    variables : sequence of str
        Factors varied (from ``factor_names``); the others stay at 1.0.
    margins : tuple of str
        Parts of the objective's result constrained to be ≥ 0 (a design without the part
        counts as violating it).
    v0_floor : bool
        Constrain the V0 factor to keep air at full travel (chapter 6), else V0 ≥ 0.
    factor_names : tuple of str
        Every factor of the problem (:data:`~suspension_lib.design.factors.FACTOR_ORDER`).
    design_map : callable
        ``fn(base, factors) -> SystemParams`` (default
        :func:`~suspension_lib.design.factors.apply_design`).
    on_evaluate : callable, optional
        Called with the evaluation count after each new evaluation (progress bars).
    batch_objective_fn : callable, optional
        ``fn(systems) -> [result, ...]``: the objective of many designs at once (one engine
        call), giving for each design what ``objective`` gives; :meth:`evaluate_many` uses it.

    Examples
    --------
    >>> from suspension_lib import params
    >>> def stiffness(system):
    ...     return {"objective": system.spring_rate_N_per_m}
    >>> p = DesignProblem(params.load("optf").system, stiffness, variables=("k", "V0"))
    >>> p.objective([2.0, 1.0]) == 2 * p.objective([1.0, 1.0]), p.evaluations
    (True, 2)
    >>> p.objective([1.0, -1.0])  # an invalid design
    1000000000.0
    """

    base: SystemParams
    objective_fn: Objective
    variables: Sequence[str] = FACTOR_ORDER
    margins: tuple[str, ...] = ()
    v0_floor: bool = True
    factor_names: tuple[str, ...] = FACTOR_ORDER
    design_map: DesignMap = apply_design
    on_evaluate: Callable[[int], None] | None = None
    batch_objective_fn: BatchObjective | None = None
    evaluations: int = field(default=0, init=False)

    def __post_init__(self) -> None:
        self.variables = check_variables(self.variables, self.factor_names)
        self._cache: dict[bytes, dict[str, float]] = {}

    @property
    def v0_factor_min(self) -> float:
        """Smallest V0 factor that keeps air at full travel, A·z_max/V0 (the listing's 0.872)."""
        b = self.base
        return b.air_area_m2 * b.max_travel_m / b.air_volume_m3

    def factors(self, x: Sequence[float]) -> dict[str, float]:
        """Full factor mapping (every factor of ``factor_names``) for a point of the varied ones."""
        return full_factors(self.variables, x, self.factor_names)

    def system(self, x: Sequence[float]) -> SystemParams:
        """The design's parameters (raises ParameterError for an unusable design)."""
        return self.design_map(self.base, self.factors(x))

    @staticmethod
    def _key(x: Sequence[float]) -> bytes:
        return np.round(np.asarray(x, float), 12).tobytes()

    def _store(self, key: bytes, result: Mapping[str, float]) -> None:
        """Cache a new evaluation, count it, report it to ``on_evaluate``."""
        self.evaluations += 1
        self._cache[key] = dict(result)
        if self.on_evaluate is not None:
            self.on_evaluate(self.evaluations)

    def evaluate(self, x: Sequence[float]) -> dict[str, float]:
        """Objective and parts of a design (cached); invalid designs get INVALID_OBJECTIVE."""
        key = self._key(x)
        if key not in self._cache:
            try:
                system = self.system(x)
            except ParameterError:
                self._cache[key] = {"objective": INVALID_OBJECTIVE}
            else:
                self._store(key, self._evaluate_or_invalid(system))
        return self._cache[key]

    def _evaluate_or_invalid(self, system: SystemParams) -> dict[str, float]:
        """:meth:`evaluate_system`, or INVALID_OBJECTIVE when the objective finds the design
        unusable (a ParameterError: e.g. the physical model's sag past the travel)."""
        try:
            return self.evaluate_system(system)
        except ParameterError:
            return {"objective": INVALID_OBJECTIVE}

    def evaluate_many(self, xs: Sequence[Sequence[float]]) -> list[dict[str, float]]:
        """:meth:`evaluate` of many designs, the new ones together in one batched call.

        With ``batch_objective_fn`` the designs not yet cached are evaluated in one call
        (each counted, cached and reported to ``on_evaluate`` as :meth:`evaluate` does);
        without it, one by one.

        Examples
        --------
        >>> from suspension_lib import params
        >>> def stiffness(system):
        ...     return {"objective": system.spring_rate_N_per_m}
        >>> def stiffnesses(systems):
        ...     return [stiffness(s) for s in systems]
        >>> p = DesignProblem(params.load("optf").system, stiffness, variables=("k",),
        ...                   batch_objective_fn=stiffnesses)
        >>> [r["objective"] / p.base.spring_rate_N_per_m for r in p.evaluate_many([[1], [2], [1]])]
        [1.0, 2.0, 1.0]
        >>> p.evaluations
        2
        """
        new: dict[bytes, SystemParams] = {}
        for x in xs:
            key = self._key(x)
            if key in self._cache or key in new:
                continue
            try:
                new[key] = self.system(x)
            except ParameterError:
                self._cache[key] = {"objective": INVALID_OBJECTIVE}
        if self.batch_objective_fn is not None and len(new) > 1:
            results = list(self.batch_objective_fn(list(new.values())))
            for key, result in zip(new, results, strict=True):
                self._store(key, result)
        else:
            for key, system in new.items():
                self._store(key, self._evaluate_or_invalid(system))
        return [self._cache[self._key(x)] for x in xs]

    def within_bounds(self, x: Sequence[float]) -> bool:
        """Whether a design meets the factor constraints (each factor ≥ 0, the V0 floor):
        the constraints known without evaluating it."""
        gs = self.constraints()[: len(self.variables)]
        return all(g(np.asarray(x, float)) >= 0.0 for g in gs)

    def evaluate_system(self, system: SystemParams) -> dict[str, float]:
        """Objective and parts of one design's parameters (uncached)."""
        return dict(self.objective_fn(system))

    def objective(self, x: Sequence[float]) -> float:
        """The objective of a design."""
        return float(self.evaluate(x)["objective"])

    def constraints(self) -> list[Callable[[np.ndarray], float]]:
        """The constraints as functions g(x) ≥ 0 of the varied factors (module docstring)."""
        gs: list[Callable[[np.ndarray], float]] = []
        for i, name in enumerate(self.variables):
            if name == "V0" and self.v0_floor:
                gs.append(lambda x, i=i: float(x[i]) - self.v0_factor_min)
            else:
                gs.append(lambda x, i=i: float(x[i]))
        for part in self.margins:
            gs.append(lambda x, part=part: float(self.evaluate(x).get(part, -1.0)))
        return gs

    def feasible(self, x: Sequence[float]) -> bool:
        """Whether a design meets every constraint."""
        return all(g(np.asarray(x, float)) >= 0.0 for g in self.constraints())


ACCELERATED_MODELS: tuple[str, ...] = ("listing", "physical")
"""The models whose U_f can take accelerated steady states (not ``physical-2dof``: the
extrapolation is of the one-mass period map)."""


def chapter6_problem(
    base: SystemParams,
    domain: str,
    variables: Sequence[str] = FACTOR_ORDER,
    stick: str = "thesis",
    model: str = "listing",
    physical: PhysicalParams | None = None,
    accelerate: bool = False,
    **options: Any,
) -> DesignProblem:
    """Chapter 6's problem of a domain: U_f (eq. 6.1) or U_t (eq. 6.3) over the factors.

    Parameters
    ----------
    base : SystemParams
        The existing design (all factors 1.0); for U_f also the unscaled set f1 comes from.
    domain : {"frequency", "time"}
        Which objective (:data:`~suspension_lib.design.objectives.CHAPTER6_OBJECTIVES`).
    variables : sequence of str
        Factors varied.
    stick : str
        Stick model of the simulations (listing model).
    model : {"listing", "physical", "physical-2dof"}
        The listing's model (the thesis's problem, unchanged) or a physical one, with the
        ride-height constraints :data:`RIDE_HEIGHT_MARGINS` beside the thesis's.
    physical : PhysicalParams, optional
        Parameters of the physical model (default: the bundled ones).
    accelerate : bool
        U_f's steady states with the opt-in acceleration (``accelerate`` of
        :mod:`suspension_lib.model.harmonic`; frequency domain, the models of
        :data:`ACCELERATED_MODELS`). Off (default): the thesis's period-by-period settling,
        what chapter 6 uses.
    **options
        Further :class:`DesignProblem` fields (``on_evaluate``).

    Examples
    --------
    >>> from suspension_lib import params
    >>> p = chapter6_problem(params.load("optt").system, "time", variables=("k", "V0"))
    >>> p.variables, p.margins, round(p.v0_factor_min, 3)
    (('k', 'V0'), ('travel_margin_m',), 0.872)
    >>> chapter6_problem(params.load("optt").system, "time", model="physical").margins
    ('travel_margin_m', 'sag_min_margin_percent', 'sag_max_margin_percent')
    """
    if domain not in CHAPTER6_OBJECTIVES:
        raise ParameterError(f"domain: must be one of {', '.join(DOMAINS)} (got {domain!r})")
    try:
        check_model(model)
    except ValueError as exc:
        raise ParameterError(str(exc)) from None
    fn = CHAPTER6_OBJECTIVES[domain]
    if accelerate and (model not in ACCELERATED_MODELS or domain != "frequency"):
        raise ParameterError(
            "accelerate: the steady-state acceleration is for U_f of the listing and the "
            "one-mass physical model"
        )
    if model != "listing":
        check_system(base)
        options.pop("batch_objective_fn", None)
        if "base" in inspect.signature(fn).parameters:
            fast = {"accelerate": True} if accelerate else {}
            objective = functools.partial(fn, base=base, model=model, physical=physical, **fast)
        else:
            objective = functools.partial(fn, model=model, physical=physical)
        margins = CHAPTER6_MARGINS[domain] + RIDE_HEIGHT_MARGINS[domain]
        return DesignProblem(base, objective, variables, margins=margins, v0_floor=True, **options)
    fast = {"accelerate": True} if accelerate else {}
    if "base" in inspect.signature(fn).parameters:  # U_f: f1 from the unscaled set
        objective = functools.partial(fn, base=base, stick=stick, **fast)
    else:
        objective = functools.partial(fn, stick=stick)
    batch = CHAPTER6_BATCH_OBJECTIVES.get(domain)
    if batch is not None:
        options.setdefault(
            "batch_objective_fn", functools.partial(batch, base=base, stick=stick, **fast)
        )
    return DesignProblem(
        base, objective, variables, margins=CHAPTER6_MARGINS[domain], v0_floor=True, **options
    )


__all__ = [
    "ACCELERATED_MODELS",
    "CHAPTER6_MARGINS",
    "BatchObjective",
    "DOMAINS",
    "INVALID_OBJECTIVE",
    "RIDE_HEIGHT_MARGINS",
    "DesignMap",
    "DesignProblem",
    "Objective",
    "chapter6_problem",
]
