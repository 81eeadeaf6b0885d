"""What a result must say about itself: travel past the limit, an exhausted air column, a
steady state not reached, a wheel that leaves the ground.

The listing model has no travel stops, so a run can report a stroke no fork can make; where
the air column would be used up (``z`` reaching ``V0/A``, to
:data:`~suspension_lib.model.forces.AIR_VOLUME_FLOOR`) the engine stops the run with the
status ``air_exhausted`` (:data:`~suspension_lib.model._engine.STATUS_NAMES`). These checks
turn such results into warnings that every result object carries (``warnings``) and every
command prints.

Examples
--------
>>> from suspension_lib import params
>>> from suspension_lib.model.checks import travel_warnings
>>> system = params.load("optt").system
>>> travel_warnings(system, [0.10])
()
>>> print(travel_warnings(system, [0.3442])[0])  # doctest: +ELLIPSIS
travel: max |z| = 344.2 mm exceeds the travel limit max_travel_m = 332.2 mm ...
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from suspension_lib.params import SystemParams


def exhaustion_travel_m(system: SystemParams) -> float:
    """Travel at which the air column is used up, ``V0/A`` (eq. 2.44), m (∞ without air).

    Examples
    --------
    >>> from suspension_lib import params
    >>> round(exhaustion_travel_m(params.load("optf").system), 4)
    0.381
    """
    if system.air_area_m2 <= 0.0:
        return float("inf")
    return system.air_volume_m3 / system.air_area_m2


def travel_warnings(
    system: SystemParams,
    abs_z_m: Sequence[float] | np.ndarray,
    what: str = "",
    exhausted: Sequence[bool] | np.ndarray | None = None,
) -> tuple[str, ...]:
    """Warnings for relative displacements past the travel limit or the air's exhaustion.

    Parameters
    ----------
    system : SystemParams
        The system (its ``max_travel_m``, ``V0`` and ``A``).
    abs_z_m : array_like
        ``max |z|`` of each case, m (NaN entries are ignored).
    what : str
        What the cases are, for the message (``"of 12 of 640 cases"``).
    exhausted : array_like of bool, optional
        Per case, whether the engine stopped the run at the air's exhaustion (status
        ``air_exhausted``); without it a case counts as exhausted when its ``max |z|``
        reaches ``V0/A``.

    Returns
    -------
    tuple of str
    """
    z = np.asarray(abs_z_m, dtype=float).ravel()
    flags = None if exhausted is None else np.asarray(exhausted, dtype=bool).ravel()
    if flags is not None:
        flags = flags[np.isfinite(z)]
    z = z[np.isfinite(z)]
    if z.size == 0:
        return ()
    out = []
    zmax = float(z.max())
    many = z.size > 1
    if zmax > system.max_travel_m:
        count = f" in {int((z > system.max_travel_m).sum())} of {z.size} cases" if many else ""
        out.append(
            f"travel: max |z| = {1e3 * zmax:.1f} mm exceeds the travel limit max_travel_m = "
            f"{1e3 * system.max_travel_m:.1f} mm{count}{what} (the listing model has no travel "
            "stops: the result is not physical)"
        )
    limit = exhaustion_travel_m(system)
    if flags is None:
        flags = z >= limit
    if flags.any():
        count = f" in {int(flags.sum())} of {z.size} cases" if many else ""
        out.append(
            f"air volume exhausted: z reaches V0/A = {1e3 * limit:.1f} mm{count}{what}; the run "
            "is stopped there (status air_exhausted): the quantities it did not reach (the "
            "steady state, the peak force and indices of the stroke) are not computed (null)"
        )
    return tuple(out)


def convergence_warnings(
    converged: Sequence[bool] | np.ndarray,
    max_periods: int,
    tolerance: float,
    exhausted: Sequence[bool] | np.ndarray | None = None,
) -> tuple[str, ...]:
    """A warning when a steady state was not reached within ``max_periods``.

    Cases in ``exhausted`` (stopped at the air's exhaustion) are not converged either; they
    are counted in a warning of their own.

    Examples
    --------
    >>> convergence_warnings([True, False, False], 400, 1e-3)  # doctest: +ELLIPSIS
    ('not converged: 2 of 3 cases did not reach the steady-state tolerance 0.001 within ...',)
    >>> print(*convergence_warnings([False], 400, 1e-3, exhausted=[True]))  # doctest: +ELLIPSIS
    not converged: the run was stopped at the air column's exhaustion before a steady state ...
    """
    c = np.asarray(converged, dtype=bool).ravel()
    ex = np.zeros_like(c) if exhausted is None else np.asarray(exhausted, dtype=bool).ravel()
    out = []
    bad = int((~c & ~ex).sum())
    if bad:
        which = f"{bad} of {c.size} cases did not" if c.size > 1 else "the run did not"
        out.append(
            f"not converged: {which} reach the steady-state tolerance {tolerance:g} within "
            f"{max_periods} periods; the transmissibility is that of the last period"
        )
    stopped = int(ex.sum())
    if stopped:
        which = f"{stopped} of {c.size} cases were" if c.size > 1 else "the run was"
        out.append(
            f"not converged: {which} stopped at the air column's exhaustion before a steady "
            "state (no transmissibility: null)"
        )
    return tuple(out)


def lift_off_warnings(
    airborne: Sequence[float] | np.ndarray, unit: str = "fraction"
) -> tuple[str, ...]:
    """A warning when the wheel leaves the ground (two-mass physical model).

    The tyre is a unilateral contact (:func:`~suspension_lib.model.forces.tyre_force`): where
    the road pulls away faster than the wheel follows, the wheel flies and the fork's
    response is no longer that of a wheel on the road.

    Parameters
    ----------
    airborne : sequence of float
        Per case, the part of the last period off the ground (``unit="fraction"``, steady
        states) or the time off the ground, s (``unit="s"``, steps).
    unit : {"fraction", "s"}
        How ``airborne`` is given.

    Examples
    --------
    >>> lift_off_warnings([0.0, 0.0])
    ()
    >>> print(lift_off_warnings([0.0, 0.43])[0])  # doctest: +ELLIPSIS
    lift-off: the wheel leaves the ground in 1 of 2 cases (off the ground for up to 43.0 % ...
    >>> print(lift_off_warnings([0.012], unit="s")[0])  # doctest: +ELLIPSIS
    lift-off: the wheel leaves the ground (off the ground for 12.0 ms); ...
    """
    if unit not in ("fraction", "s"):
        raise ValueError(f"unit: 'fraction' or 's' (got {unit!r})")
    a = np.asarray(airborne, dtype=float).ravel()
    flying = a > 0.0
    n = int(flying.sum())
    if not n:
        return ()
    worst = float(np.nanmax(a))
    how = (
        f"{100.0 * worst:.1f} % of the last period"
        if unit == "fraction"
        else (f"{1e3 * worst:.1f} ms")
    )
    which = f" in {n} of {a.size} cases" if a.size > 1 else ""
    upto = "up to " if a.size > 1 else ""
    return (
        f"lift-off: the wheel leaves the ground{which} (off the ground for {upto}{how}); "
        "the tyre only pushes, so the response is that of a flying wheel for that time",
    )
