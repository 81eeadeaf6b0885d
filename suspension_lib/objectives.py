"""The optimization objectives of chapter 6 over the five multiplicative design factors.

As in PROGRAMS OPTF and OPTT (Appendix II), a design is a set of factors that multiply the
parameter set's values (all start at 1.0): COPT(1) scales T_p + T_or (both directions),
COPT(2) T_hyd, COPT(3) k, COPT(4) F_seal and COPT(5) V0 (with MRT fixed, so P0 ∝ 1/factor).

* U_f (eq. 6.1): the trapezoid of I_f over the 16 listing amplitudes (OPTF UREAL), with the
  frequencies f1 and 8·f1 from the *unscaled* set, as OPTF computes them once.
* U_t (eq. 6.3): 500 − the trapezoid of THERIT over the 26 velocity steps (OPTT UREAL).

Constraints (CONST): the factors of T, T_hyd, k and F_seal stay ≥ 0; the V0 factor keeps
the air column from being exhausted at full travel, ``c5·V0 ≥ A·z_max`` (the listing's
``X(5) − .872 ≥ 0``, 0.872 = AC·1.09/VO exactly, computed here from the set); in the time
domain the largest travel over the velocity steps stays ≤ z_max (``1.09 − XMMAX ≥ 0``).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from . import indices
from .params import ParameterError, SystemParams
from .sweep import DESIGN_FACTORS, apply_design, register_objective

FACTOR_ORDER: tuple[str, ...] = ("T", "Thyd", "k", "Fseal", "V0")
"""The listings' design vector order, COPT(1..5) (Table 6.1 rows)."""

DOMAINS: tuple[str, ...] = ("frequency", "time")

#: Objective value returned for a design the model cannot evaluate (a factor < 0, or an air
#: column exhausted): large enough that no search accepts it, finite for DE.
INVALID_OBJECTIVE = 1e9


def frequency_objective(
    system: SystemParams, base: SystemParams | None = None, stick: str = "thesis"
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

    Returns
    -------
    dict
        ``objective`` (U_f), ``if_first`` and ``if_last`` (I_f at the smallest and largest
        amplitude), ``tr_fundamental_max``, ``tr_high_max``.
    """
    r = indices.frequency_index(system, params_unscaled=base, stick=stick)
    return {
        "objective": r.objective,
        "if_first": float(r.index[0]),
        "if_last": float(r.index[-1]),
        "tr_fundamental_max": float(r.tr_fundamental.max()),
        "tr_high_max": float(r.tr_high.max()),
    }


def time_objective(system: SystemParams, stick: str = "thesis") -> dict[str, float]:
    """U_t of one design and its parts (eq. 6.3, OPTT UREAL).

    Returns
    -------
    dict
        ``objective`` (U_t), ``max_travel_m`` (largest stroke over the velocity steps, the
        listing's XMMAX), ``travel_margin_m`` (z_max − max travel, the constraint PHI(5)),
        ``integral_it`` and ``it_peak_percent``.
    """
    r = indices.time_index(system, stick=stick)
    travel = float(np.max(r.steps.max_travel_m))
    return {
        "objective": r.objective,
        "max_travel_m": travel,
        "travel_margin_m": system.max_travel_m - travel,
        "integral_it": r.integral_it,
        "it_peak_percent": float(np.max(r.steps.it_percent)),
    }


register_objective("frequency", frequency_objective, "U_f: trapezoid of I_f over Y (eq. 6.1, OPTF)")
register_objective("time", time_objective, "U_t: 500 − trapezoid of THERIT over v (eq. 6.3, OPTT)")


@dataclass
class DesignProblem:
    """A chapter 6 optimization problem: a base set, a domain, the factors that vary.

    Parameters
    ----------
    base : SystemParams
        The existing design (all factors 1.0).
    domain : {"frequency", "time"}
        Which objective.
    variables : sequence of str
        Factors varied (subset of :data:`FACTOR_ORDER`); the others stay at 1.0.
    stick : str
        Stick model of the simulations.
    """

    base: SystemParams
    domain: str
    variables: Sequence[str] = FACTOR_ORDER
    stick: str = "thesis"
    evaluations: int = field(default=0, init=False)

    def __post_init__(self) -> None:
        if self.domain not in DOMAINS:
            raise ParameterError(
                f"domain: must be one of {', '.join(DOMAINS)} (got {self.domain!r})"
            )
        unknown = [v for v in self.variables if v not in DESIGN_FACTORS]
        if unknown or not self.variables:
            raise ParameterError(
                f"vars: {unknown[0] if unknown else '(empty)'} is not a design factor; "
                f"factors: {', '.join(FACTOR_ORDER)}"
            )
        self.variables = tuple(self.variables)
        self._cache: dict[bytes, dict[str, float]] = {}

    @property
    def v0_factor_min(self) -> float:
        """Smallest V0 factor that keeps air at full travel, A·z_max/V0 (the listing's 0.872)."""
        b = self.base
        return b.air_area_m2 * b.max_travel_m / b.air_volume_m3

    def factors(self, x: Sequence[float]) -> dict[str, float]:
        """Full factor mapping for a point of the varied factors."""
        out = dict.fromkeys(FACTOR_ORDER, 1.0)
        out.update(zip(self.variables, map(float, x), strict=True))
        return out

    def system(self, x: Sequence[float]) -> SystemParams:
        """The design's parameters (raises ParameterError for an unusable design)."""
        return apply_design(self.base, self.factors(x))

    def evaluate(self, x: Sequence[float]) -> dict[str, float]:
        """Objective and parts of a design (cached); invalid designs get INVALID_OBJECTIVE."""
        key = np.round(np.asarray(x, float), 12).tobytes()
        if key not in self._cache:
            try:
                system = self.system(x)
            except ParameterError:
                self._cache[key] = {"objective": INVALID_OBJECTIVE}
            else:
                self.evaluations += 1
                if self.domain == "frequency":
                    self._cache[key] = frequency_objective(system, self.base, self.stick)
                else:
                    self._cache[key] = time_objective(system, self.stick)
        return self._cache[key]

    def objective(self, x: Sequence[float]) -> float:
        """U_f or U_t of a design."""
        return float(self.evaluate(x)["objective"])

    def constraints(self) -> list[Callable[[np.ndarray], float]]:
        """The listings' CONST, as functions g(x) ≥ 0 of the varied factors."""
        gs: list[Callable[[np.ndarray], float]] = []
        for i, name in enumerate(self.variables):
            if name == "V0":
                gs.append(lambda x, i=i: float(x[i]) - self.v0_factor_min)
            else:
                gs.append(lambda x, i=i: float(x[i]))
        if self.domain == "time":
            gs.append(lambda x: float(self.evaluate(x).get("travel_margin_m", -1.0)))
        return gs

    def feasible(self, x: Sequence[float]) -> bool:
        """Whether a design meets every constraint."""
        return all(g(np.asarray(x, float)) >= 0.0 for g in self.constraints())


def factors_to_si(base: SystemParams, factors: Mapping[str, float]) -> dict[str, float]:
    """The SI values a factor mapping gives (Table 6.1 style: k, V0, F_seal, T, T_hyd).

    For T the compression coefficient is reported (the extension one scales with it).
    """
    s = apply_design(base, factors)
    return {
        "k": s.spring_rate_N_per_m,
        "V0": s.air_volume_m3,
        "Fseal": s.seal_friction_N,
        "T": s.quadratic_damping_compression_kg_per_m,
        "Thyd": s.hydraulic_stop_damping_kg_per_m,
    }


__all__: list[Any] = [
    "DOMAINS",
    "DesignProblem",
    "FACTOR_ORDER",
    "INVALID_OBJECTIVE",
    "factors_to_si",
    "frequency_objective",
    "time_objective",
]
