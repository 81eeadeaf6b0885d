"""Design optimization of chapter 6: design factors, problems with an injected objective,
Hooke-Jeeves pattern search, random search and the differential-evolution check.

* :mod:`.factors`: the one table of design factors and the one design → SI mapping;
* :mod:`.objectives`: U_f (eq. 6.1), U_t (eq. 6.3) and a cheap static evaluator;
* :mod:`.problem`: :class:`DesignProblem` (objective injected as a callable);
* :mod:`.hooke_jeeves`: the pattern search, the exterior penalty, the random search;
* :mod:`.search`: :func:`optimize_design`, the DE check, seeded random starts and helpers to
  read optima.

With ``model="physical"`` the chapter 6 problems add the ride-height constraints (the sag band
and no bottom-out, :data:`RIDE_HEIGHT_MARGINS`; chapter 8).
"""

from suspension_lib.design.factors import (
    DESIGN_FACTORS,
    FACTOR_ORDER,
    FACTOR_SPACE,
    STOCHASTIC_FACTORS,
    apply_design,
    factors_to_si,
    si_values,
)
from suspension_lib.design.objectives import (
    CHAPTER6_OBJECTIVES,
    frequency_objective,
    ride_height_parts,
    static_evaluator,
    time_objective,
)
from suspension_lib.design.problem import (
    DOMAINS,
    INVALID_OBJECTIVE,
    RIDE_HEIGHT_MARGINS,
    DesignProblem,
    chapter6_problem,
)
from suspension_lib.design.search import (
    DesignOptimum,
    RandomStarts,
    crossing_velocity,
    differential_evolution_check,
    factor_direction,
    factor_range_violations,
    local_minima,
    optimize_design,
    random_start_optima,
)

__all__ = [
    "CHAPTER6_OBJECTIVES",
    "DESIGN_FACTORS",
    "DOMAINS",
    "FACTOR_ORDER",
    "FACTOR_SPACE",
    "INVALID_OBJECTIVE",
    "RIDE_HEIGHT_MARGINS",
    "STOCHASTIC_FACTORS",
    "DesignOptimum",
    "DesignProblem",
    "RandomStarts",
    "apply_design",
    "chapter6_problem",
    "crossing_velocity",
    "differential_evolution_check",
    "factor_direction",
    "factor_range_violations",
    "factors_to_si",
    "frequency_objective",
    "local_minima",
    "optimize_design",
    "random_start_optima",
    "ride_height_parts",
    "si_values",
    "static_evaluator",
    "time_objective",
]
