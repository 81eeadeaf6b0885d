"""Time responses: velocity steps and displacement steps (§4.2.2, §5.4; OPTT IPER).

Velocity step (Figs. 4.4-4.6; OPTT): at t = 0 the relative state is ``z = 0``, ``ż = v``
(compression) and the base moves at a constant velocity (a landing: the mass arrives at
``v`` on a base at rest, or any inertial frame). The first compression stroke, path 0-1-2 of
Fig. 4.5, ends where ż reaches 0. On it the listing takes the peak transmitted force
``F_p = max|m ẍ|`` (its ``AM``, including t = 0, where ``F = T_c v² + F_coul``) and the travel
``z`` at the stroke end (its ``XM``). The time-domain index (eqs. 5.7-5.9) is

    I_t = F_opt / F_p × 100 %,      F_opt = m v² / (2 z_max),

and the listing computes two forms: ``IT = 50·v²/(XM·AM)`` with the actual travel and
``THERIT = 50·v²/(1.09 ft·AM)`` with the travel limit (``params.max_travel_m``).

Displacement step (Figs. 4.3, 4.9): the base at rest, ``z(0) = z0``, ``ż(0) = 0``.

Numerical options (keyword arguments): ``step_s`` (fixed RK4 step, s) and ``time_limit_s``
(the longest time integrated while waiting for the stroke end, s); defaults in
:data:`DEFAULT_STEP_NUMERICS` (numerical choices, not thesis data).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Any

import numba
import numpy as np

from suspension_lib.model import _engine as engine
from suspension_lib.model.checks import lift_off_warnings, travel_warnings
from suspension_lib.model.forces import check_stick
from suspension_lib.model.physical import (
    PhysicalParams,
    check_model,
    check_system,
    load_physical,
    physical_vector,
    static_sag_m,
    static_tyre_deflection_m,
    stop_warnings,
)
from suspension_lib.params import SystemParams

DEFAULT_STEP_NUMERICS: dict[str, float] = {"step_s": 1e-4, "time_limit_s": 2.0}
"""Default numerical options of the step responses (see the module docstring)."""


def _step_numerics(numerics: dict[str, Any]) -> dict[str, float]:
    unknown = sorted(set(numerics) - set(DEFAULT_STEP_NUMERICS))
    if unknown:
        raise TypeError(
            f"unknown numerical option {unknown[0]!r}; valid: {', '.join(DEFAULT_STEP_NUMERICS)}"
        )
    out = {k: float(v) for k, v in {**DEFAULT_STEP_NUMERICS, **numerics}.items()}
    for key, value in out.items():
        if not (math.isfinite(value) and value > 0.0):
            raise ValueError(f"{key}: must be finite and > 0 (got {value})")
    return out


def _indices(mass: float, v: np.ndarray, peak: np.ndarray, travel: np.ndarray, limit: float):
    """IT (actual travel) and THERIT (travel limit), %, as OPTT computes them."""
    with np.errstate(divide="ignore", invalid="ignore"):
        f_opt_actual = mass * v**2 / (2.0 * travel)
        f_opt_limit = mass * v**2 / (2.0 * limit)
        return 100.0 * f_opt_actual / peak, 100.0 * f_opt_limit / peak


@dataclass(frozen=True)
class StepResult:
    """Response to a velocity step, first compression stroke (path 0-1-2).

    Attributes
    ----------
    velocity_m_per_s : float
        The step velocity v (ż at t = 0).
    peak_force_N : float
        ``F_p = max |m ẍ|`` on path 0-1-2, including t = 0.
    max_travel_m : float
        z at the end of the stroke (ż = 0), interpolated.
    stroke_time_s : float
        Time of the stroke end.
    it_percent : float
        ``I_t`` with the actual travel: ``m v²/(2 max_travel_m) / F_p × 100`` (OPTT's IT).
    it_limit_percent : float
        ``I_t`` with the travel limit ``params.max_travel_m`` (OPTT's THERIT).
    stroke_ended : bool
        Whether ż reached 0 within the time limit.
    hydraulic_stop_reached : bool
        Whether the travel reached ``Z_c``.
    evaluations : int
        Force evaluations.
    time_s, z_m, zdot_m_per_s, force_N : ndarray
        Samples of path 0-1-2 (or of the whole ``duration_s``): time, z, ż and the suspension
        force ``F = -m ẍ`` (N, > 0 compressing).
    status : str
        ``"ok"``, or ``"air_exhausted"``: the run stopped where z reached V0/A (the air
        column used up; its last sample is that event). ``max_travel_m`` is then the z of
        the event; the peak force and the indices are NaN (null in JSON): the force grows
        without bound as the gas volume vanishes.
    event_time_s : float or None
        Time of the air's exhaustion, s (None with ``status="ok"``).
    """

    velocity_m_per_s: float
    peak_force_N: float
    max_travel_m: float
    stroke_time_s: float
    it_percent: float
    it_limit_percent: float
    stroke_ended: bool
    hydraulic_stop_reached: bool
    evaluations: int
    time_s: np.ndarray
    z_m: np.ndarray
    zdot_m_per_s: np.ndarray
    force_N: np.ndarray
    warnings: tuple[str, ...] = ()
    """Travel past the limit, the air column exhausted, a stroke that did not end
    (:func:`step_warnings`)."""
    model: str = "listing"
    """The model (:data:`suspension_lib.model.physical.MODELS`)."""
    sag_m: float | None = None
    """Physical models: the static equilibrium z_s the step starts from, m (None: listing).
    ``max_travel_m`` is then the absolute travel from full extension, ``max_travel_m −
    sag_m`` the stroke about the equilibrium."""
    sag_percent: float | None = None
    """Physical models: the sag as a percentage of the travel limit."""
    airborne_time_s: float | None = None
    """Two-mass physical model: the time the wheel was off the ground over the run (to the
    stroke's end when the run stops there), s (None for the other models)."""
    tyre_compression_m: np.ndarray | None = None
    """Two-mass physical model: the tyre's compression u at the samples, m (from the
    unloaded tyre; ≤ 0 off the ground)."""
    lift_off: bool | None = None
    """Two-mass physical model: whether the wheel left the ground."""
    status: str = "ok"
    event_time_s: float | None = None

    def plot(
        self, ax: Any = None, kind: str = "fz", label: str | None = None, **kwargs: Any
    ) -> Any:
        """The F–z Lissajous path of the step (Fig. 4.5), or z against t (Fig. 4.4).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new book-style figure if ``None``.
        kind : {"fz", "zt"}
            Transmitted force against travel, or travel against time.
        label : str, optional
            Legend label (default ``"v = … m/s"``).
        **kwargs
            Passed to ``Axes.plot``.

        Returns
        -------
        matplotlib.axes.Axes

        Examples
        --------
        >>> from suspension_lib import params
        >>> from suspension_lib.model import transient
        >>> step = transient.velocity_step(params.load("optt").system, 2.0)
        >>> step.plot().get_ylabel()
        'transmitted force F [N]'
        >>> step.plot(kind="zt", label="v = 2 m/s").get_xlabel()
        'time t [s]'
        """
        from suspension_lib import plotting

        if ax is None:
            _, ax = plotting.figure()
        if label is None:
            label = f"v = {self.velocity_m_per_s:.2f} m/s"
        if kind == "fz":
            ax.plot(self.z_m * 1e3, self.force_N, label=label, **kwargs)
            plotting.label(ax, "relative displacement z [mm]", "transmitted force F [N]")
        elif kind == "zt":
            ax.plot(self.time_s, self.z_m * 1e3, label=label, **kwargs)
            plotting.label(ax, "time t [s]", "relative displacement z [mm]")
        else:
            raise ValueError(f"kind must be 'fz' or 'zt' (got {kind!r})")
        ax.legend()
        return ax


@dataclass(frozen=True)
class VelocityStepsResult:
    """Velocity steps over a set of velocities (vectorised; Fig. 4.6, Fig. 5.2).

    Attributes
    ----------
    velocities_m_per_s, peak_force_N, max_travel_m, it_percent, it_limit_percent : ndarray
        As :class:`StepResult`, one value per velocity.
    stroke_ended, hydraulic_stop_reached : ndarray of bool
    seconds : float
        Engine time, s.
    steps : list of StepResult or None
        Full results with trajectories (``trajectories=True``).
    status : ndarray of str or None
        Listing model: ``"ok"`` or ``"air_exhausted"`` per velocity (see :class:`StepResult`).
    """

    velocities_m_per_s: np.ndarray
    peak_force_N: np.ndarray
    max_travel_m: np.ndarray
    it_percent: np.ndarray
    it_limit_percent: np.ndarray
    stroke_ended: np.ndarray
    hydraulic_stop_reached: np.ndarray
    seconds: float
    steps: list[StepResult] | None = None
    warnings: tuple[str, ...] = ()
    """What makes some steps doubtful (:func:`step_warnings`)."""
    model: str = "listing"
    """The model (:data:`suspension_lib.model.physical.MODELS`)."""
    sag_m: float | None = None
    """Physical models: the static equilibrium z_s the steps start from, m."""
    sag_percent: float | None = None
    """Physical models: the sag as a percentage of the travel limit."""
    airborne_time_s: np.ndarray | None = None
    """Two-mass physical model: per velocity, the time the wheel was off the ground, s."""
    lift_off: np.ndarray | None = None
    """Two-mass physical model: per velocity, whether the wheel left the ground."""
    status: np.ndarray | None = None

    def stop_velocity_m_per_s(self, stop_travel_m: float) -> float:
        """Step velocity whose first stroke just reaches the hydraulic stop, m/s.

        Linear interpolation of the velocity against the travel at the stroke end (the
        travel grows with v); NaN when no step, or every step, reaches ``stop_travel_m``.
        """
        travel = self.max_travel_m
        if not (travel.min() < stop_travel_m <= travel.max()):
            return float("nan")
        return float(np.interp(stop_travel_m, travel, self.velocities_m_per_s))

    def plot(
        self,
        ax: Any = None,
        label: str | None = None,
        primary: str = "actual",
        color: Any = None,
    ) -> Any:
        """I_t against v with the actual travel (IT) and with the travel limit (THERIT; Fig. 5.2).

        The ``primary`` form is drawn solid with markers, the other dashed in the same colour.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new book-style figure if ``None``.
        label : str, optional
            Appended to the legend labels (``"IT, label"``, ``"THERIT, label"``).
        primary : {"actual", "limit"}
            Which form is drawn solid: ``"actual"`` (IT, Fig. 5.2) or ``"limit"`` (THERIT, the
            objective's form, Figs. 6.6 and 6.8). With ``"limit"`` the dashed IT line is thin and
            unlabelled, and the THERIT label reads ``"label (THERIT)"``.
        color : optional
            Colour of both lines; the axes' next colour if ``None``.

        Returns
        -------
        matplotlib.axes.Axes

        Examples
        --------
        >>> from suspension_lib import params
        >>> from suspension_lib.model import transient
        >>> steps = transient.velocity_steps(params.load("optt").system, [1.0, 2.0, 3.0])
        >>> ax = steps.plot(label="optt")
        >>> ax.get_xlabel(), ax.get_ylabel(), ax.get_legend_handles_labels()[1]
        ('step velocity v [m/s]', 'I_t [%]', ['IT, optt', 'THERIT, optt'])
        """
        from suspension_lib import plotting

        if primary not in ("actual", "limit"):
            raise ValueError(f"primary must be 'actual' or 'limit' (got {primary!r})")
        if ax is None:
            _, ax = plotting.figure()
        v = self.velocities_m_per_s
        suffix = "" if label is None else f", {label}"
        if primary == "actual":
            (line,) = ax.plot(
                v, self.it_percent, marker="o", ms=3, color=color, label=f"IT{suffix}"
            )
            ax.plot(
                v, self.it_limit_percent, ls="--", color=line.get_color(), label=f"THERIT{suffix}"
            )
        else:
            text = "THERIT" if label is None else f"{label} (THERIT)"
            (line,) = ax.plot(v, self.it_limit_percent, marker="o", ms=3, color=color, label=text)
            ax.plot(v, self.it_percent, ls="--", lw=1, color=line.get_color())
        plotting.label(ax, "step velocity v [m/s]", "I_t [%]")
        ax.legend()
        return ax

    def plot_travel(self, ax: Any = None, label: str | None = None, **kwargs: Any) -> Any:
        """Travel at the end of the first compression stroke against the step velocity.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new book-style figure if ``None``.
        label : str, optional
            Legend label.
        **kwargs
            Passed to ``Axes.plot``.

        Returns
        -------
        matplotlib.axes.Axes

        Examples
        --------
        >>> from suspension_lib import params
        >>> from suspension_lib.model import transient
        >>> steps = transient.velocity_steps(params.load("optt").system, [1.0, 2.0])
        >>> steps.plot_travel().get_ylabel()
        'travel at stroke end z [mm]'
        """
        from suspension_lib import plotting

        if ax is None:
            _, ax = plotting.figure()
        ax.plot(self.velocities_m_per_s, self.max_travel_m * 1000, label=label, **kwargs)
        plotting.label(ax, "step velocity v [m/s]", "travel at stroke end z [mm]")
        if label is not None:
            ax.legend()
        return ax

    def plot_surface(self, ax: Any = None, title: str | None = None, **kwargs: Any) -> Any:
        """The velocity-step response surface: F against z and v on path 0-1-2 (Figs. 4.6, 6.5).

        One F–z path per step velocity, drawn at its velocity on a 3-D axes; needs the
        trajectories (``velocity_steps(..., trajectories=True)``).

        Parameters
        ----------
        ax : 3-D matplotlib axes, optional
            Axes to draw on; a new book-style 3-D figure if ``None``.
        title : str, optional
            Axes title.
        **kwargs
            Passed to ``Axes.plot`` (default: one colour, thin lines).

        Returns
        -------
        matplotlib axes (3-D)

        Examples
        --------
        >>> from suspension_lib import params
        >>> from suspension_lib.model import transient
        >>> optt = params.load("optt").system
        >>> steps = transient.velocity_steps(optt, [1.0, 2.0], trajectories=True)
        >>> ax = steps.plot_surface()
        >>> ax.get_xlabel(), ax.get_ylabel(), ax.get_zlabel()
        ('travel z [mm]', 'step velocity v [m/s]', 'transmitted force F [N]')
        """
        from suspension_lib import plotting

        if self.steps is None:
            raise ValueError("no trajectories: call velocity_steps(..., trajectories=True)")
        if ax is None:
            _, ax = plotting.figure3d()
        kwargs.setdefault("color", "tab:blue")
        kwargs.setdefault("lw", 0.8)
        for step in self.steps:
            ax.plot(
                step.z_m * 1000,
                np.full_like(step.z_m, step.velocity_m_per_s),
                step.force_N,
                **kwargs,
            )
        plotting.label(ax, "travel z [mm]", "step velocity v [m/s]", title)
        ax.set_zlabel("transmitted force F [N]")
        return ax


@dataclass(frozen=True)
class DisplacementStepResult:
    """Free response from rest at ``z(0) = z0`` with the base at rest (Figs. 4.3, 4.9).

    Attributes
    ----------
    z0_m : float
        Initial relative displacement (> 0 compressed, < 0 extended).
    time_s, z_m, zdot_m_per_s : ndarray
        Samples: time, z, ż.
    force_N : ndarray
        Suspension force ``F = -m ẍ``, N.
    xddot_m_per_s2 : ndarray
        Absolute acceleration of the mass, m/s² (the rig's accelerometer).
    evaluations : int
        Force evaluations.
    """

    z0_m: float
    time_s: np.ndarray
    z_m: np.ndarray
    zdot_m_per_s: np.ndarray
    force_N: np.ndarray
    xddot_m_per_s2: np.ndarray
    evaluations: int

    def plot(
        self, ax: Any = None, quantity: str = "z", label: str | None = None, **kwargs: Any
    ) -> Any:
        """z against t (Fig. 4.3), or the mass acceleration against t (Fig. 4.9).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new book-style figure if ``None``.
        quantity : {"z", "acceleration"}
            Relative displacement z, mm, or the absolute acceleration of the mass, m/s².
        label : str, optional
            Legend label (default ``"z0 = … mm"``).
        **kwargs
            Passed to ``Axes.plot``.

        Returns
        -------
        matplotlib.axes.Axes

        Examples
        --------
        >>> from suspension_lib import params
        >>> from suspension_lib.model import transient
        >>> res = transient.displacement_step(params.load("optt").system, -0.06, 0.5)
        >>> res.plot().get_ylabel()
        'relative displacement z [mm]'
        >>> res.plot(quantity="acceleration").get_ylabel()
        'mass acceleration ẍ [m/s²]'
        """
        from suspension_lib import plotting

        if ax is None:
            _, ax = plotting.figure()
        if label is None:
            label = f"z0 = {self.z0_m * 1e3:.1f} mm"
        if quantity == "z":
            ax.plot(self.time_s, self.z_m * 1e3, label=label, **kwargs)
            plotting.label(ax, "time t [s]", "relative displacement z [mm]")
        elif quantity == "acceleration":
            ax.plot(self.time_s, self.xddot_m_per_s2, label=label, **kwargs)
            plotting.label(ax, "time t [s]", "mass acceleration ẍ [m/s²]")
        else:
            raise ValueError(f"quantity must be 'z' or 'acceleration' (got {quantity!r})")
        ax.legend()
        return ax


def _run_steps(
    params: SystemParams,
    z0: np.ndarray,
    zd0: np.ndarray,
    base_velocity: float,
    stick: str,
    duration_s: float | None,
    record: bool,
    num: dict[str, float],
) -> tuple[np.ndarray, np.ndarray, float]:
    mode = check_stick(stick)
    h = num["step_s"]
    t_max = num["time_limit_s"] if duration_s is None else float(duration_s)
    if not (math.isfinite(t_max) and t_max > 0.0):
        raise ValueError(f"duration_s: must be finite and > 0 (got {t_max})")
    n = z0.size
    table = params.as_table(n)
    m = int(math.ceil(t_max / h)) + 2 if record else 1
    recs = np.zeros((n, 4, m))
    # Load (or compile) the kernel with an empty call first, so ``seconds`` is engine time.
    empty = np.zeros(0)
    engine.step_grid(
        np.zeros((0, table.shape[1])), empty, empty, 0.0, h, t_max, mode, True, record, recs[:0], 1
    )
    start = time.perf_counter()
    out = engine.step_grid(
        table,
        np.ascontiguousarray(z0, dtype=np.float64),
        np.ascontiguousarray(zd0, dtype=np.float64),
        float(base_velocity),
        h,
        t_max,
        mode,
        duration_s is None,
        record,
        recs,
        numba.get_num_threads(),
    )
    return out, recs, time.perf_counter() - start


def step_warnings(
    params: SystemParams,
    max_travel_m: np.ndarray,
    stroke_ended: np.ndarray,
    exhausted: np.ndarray | None = None,
) -> tuple[str, ...]:
    """Warnings of velocity steps: travel past ``max_travel_m`` or ``V0/A``, a stroke that
    did not end within the time limit (a run stopped at the air's exhaustion, ``exhausted``,
    is reported as such, not as a stroke that did not end).

    Examples
    --------
    >>> import numpy as np
    >>> from suspension_lib import params
    >>> s = params.load("optt").system
    >>> step_warnings(s, np.array([0.2]), np.array([True]))
    ()
    >>> step_warnings(s, np.array([0.2, 0.25]), np.array([True, False]))  # doctest: +ELLIPSIS
    ('stroke: 1 of 2 compression strokes did not end within the time limit ...',)
    """
    notes = travel_warnings(params, max_travel_m, exhausted=exhausted)
    ended = np.asarray(stroke_ended, dtype=bool).ravel()
    if exhausted is not None:
        ended = ended | np.asarray(exhausted, dtype=bool).ravel()
    if not ended.all():
        which = (
            f"{int((~ended).sum())} of {ended.size} compression strokes"
            if ended.size > 1
            else ("the compression stroke")
        )
        notes += (
            f"stroke: {which} did not end within the time limit (time_limit_s); the travel "
            "and force are those reached by then",
        )
    return notes


def _exhausted(out: np.ndarray) -> np.ndarray:
    """Which rows of a step output stopped at the air's exhaustion (NaN in their peak force)."""
    flags = out[:, engine.STEP_STATUS] == engine.STATUS_AIR_EXHAUSTED
    out[flags, engine.STEP_PEAK_FORCE] = np.nan
    return flags


def _step_result(params: SystemParams, v: float, row: np.ndarray, rec: np.ndarray) -> StepResult:
    ns = int(row[engine.STEP_SAMPLES])
    travel = float(row[engine.STEP_MAX_TRAVEL])
    peak = float(row[engine.STEP_PEAK_FORCE])
    code = int(row[engine.STEP_STATUS])
    exhausted = code == engine.STATUS_AIR_EXHAUSTED
    it, it_lim = _indices(
        params.mass_kg, np.array(v), np.array(peak), np.array(travel), params.max_travel_m
    )
    return StepResult(
        velocity_m_per_s=float(v),
        peak_force_N=peak,
        max_travel_m=travel,
        stroke_time_s=float(row[engine.STEP_T_END]),
        it_percent=float(it),
        it_limit_percent=float(it_lim),
        stroke_ended=bool(row[engine.STEP_ENDED] > 0.5),
        hydraulic_stop_reached=travel >= params.hydraulic_stop_travel_m,
        evaluations=int(row[engine.STEP_EVALS]),
        time_s=rec[engine.SREC_T, :ns].copy(),
        z_m=rec[engine.SREC_Z, :ns].copy(),
        zdot_m_per_s=rec[engine.SREC_ZD, :ns].copy(),
        force_N=rec[engine.SREC_FORCE, :ns].copy(),
        warnings=step_warnings(
            params,
            np.array([travel]),
            np.array([row[engine.STEP_ENDED] > 0.5]),
            np.array([exhausted]),
        ),
        status=engine.STATUS_NAMES[code],
        event_time_s=float(row[engine.STEP_EVENT_T]) if exhausted else None,
    )


def velocity_step(
    params: SystemParams,
    velocity_m_per_s: float,
    stick: str = "thesis",
    duration_s: float | None = None,
    base_velocity_m_per_s: float = 0.0,
    model: str = "listing",
    physical: PhysicalParams | None = None,
    **numerics: Any,
) -> StepResult:
    """Response to a velocity step (OPTT IPER): ``z(0) = 0``, ``ż(0) = v``.

    Parameters
    ----------
    params : SystemParams
        The system (SI).
    velocity_m_per_s : float
        Step velocity v, m/s (> 0 compresses).
    stick : {"thesis", "karnopp"}
        Stick model (``thesis``: band-law friction, OPTT has no sticking mode).
    duration_s : float or None
        ``None``: stop at the end of the first compression stroke (path 0-1-2). A duration:
        integrate that long and return the whole response (rebound, sticking); the indices
        still refer to the first stroke.
    base_velocity_m_per_s : float
        Constant base velocity (only the guide friction, on ẋ = ż + ẏ, depends on it).
    model : {"listing", "physical", "physical-2dof"}
        The model. The physical ones start at the static equilibrium (the sag) with
        ``ż = v`` (the wheel at rest), use exact stick-slip (``stick`` is ignored) and have a
        base at rest; see :func:`velocity_steps` for the forces and indices reported.
    physical : PhysicalParams, optional
        Parameters of the physical model (default: the bundled ones).
    **numerics
        ``step_s``, ``time_limit_s``.

    Returns
    -------
    StepResult

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model.transient import velocity_step
    >>> r = velocity_step(params.load("optt").system, 2.0)
    >>> round(r.peak_force_N, 1), round(r.max_travel_m, 4), r.stroke_ended
    (555.8, 0.1731, True)
    >>> r = velocity_step(params.load("optt").system, 2.0, model="physical")
    >>> round(r.sag_m, 4), round(r.max_travel_m, 4), r.stroke_ended
    (0.0841, 0.2414, True)
    """
    num = _step_numerics(numerics)
    v = float(velocity_m_per_s)
    if not (math.isfinite(v) and v > 0.0):
        raise ValueError(f"velocity_m_per_s: must be finite and > 0 (got {v})")
    if check_model(model) != "listing":
        res = _physical_steps(params, np.array([v]), model, physical, duration_s, True, num)
        return res.steps[0]
    out, recs, _ = _run_steps(
        params, np.zeros(1), np.array([v]), base_velocity_m_per_s, stick, duration_s, True, num
    )
    _exhausted(out)
    return _step_result(params, v, out[0], recs[0])


def velocity_steps(
    params: SystemParams,
    velocities: np.ndarray | list[float],
    stick: str = "thesis",
    trajectories: bool = False,
    base_velocity_m_per_s: float = 0.0,
    model: str = "listing",
    physical: PhysicalParams | None = None,
    **numerics: Any,
) -> VelocityStepsResult:
    """Velocity steps for several velocities in parallel (first compression stroke each).

    Parameters
    ----------
    params : SystemParams
        The system (SI).
    velocities : array_like
        Step velocities, m/s (> 0).
    stick : {"thesis", "karnopp"}
        Stick model.
    trajectories : bool
        Also return one :class:`StepResult` with its samples per velocity.
    base_velocity_m_per_s : float
        Constant base velocity (listing model).
    model : {"listing", "physical", "physical-2dof"}
        The model. Physical: each step starts at the sag z_s with ``ż = v``; the peak force
        is the fork's force on the mass, ``F = m (g − ẍ)`` (its static part m g included),
        ``max_travel_m`` the absolute travel at the stroke end (from full extension), and
        the indices refer to the equilibrium: ``I_t = m v²/(2 Δz) / (F_p − m g)`` with
        ``Δz = z_max − z_s`` (actual) or ``max_travel_m − z_s`` (limit), the ideal
        constant-force stroke about the equilibrium.
    physical : PhysicalParams, optional
        Parameters of the physical model (default: the bundled ones).
    **numerics
        ``step_s``, ``time_limit_s``.

    Returns
    -------
    VelocityStepsResult

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model.transient import velocity_steps
    >>> r = velocity_steps(params.load("optt").system, [1.0, 2.0, 4.0])
    >>> r.max_travel_m.round(4), r.hydraulic_stop_reached
    (array([0.0926, 0.1731, 0.2799]), array([False, False,  True]))
    >>> r.it_percent.round(2)
    array([63.58, 69.26, 69.99])
    >>> r = velocity_steps(params.load("optt").system, [1.0, 6.0, 10.0], model="physical")
    >>> bool((r.max_travel_m <= params.load("optt").system.max_travel_m + 0.01).all())
    True
    """
    num = _step_numerics(numerics)
    v = np.asarray(velocities, dtype=float).ravel()
    if not (np.all(np.isfinite(v)) and np.all(v > 0.0)):
        raise ValueError("velocities: must be finite and > 0")
    if check_model(model) != "listing":
        return _physical_steps(params, v, model, physical, None, trajectories, num)
    out, recs, seconds = _run_steps(
        params, np.zeros_like(v), v, base_velocity_m_per_s, stick, None, trajectories, num
    )
    exhausted = _exhausted(out)
    travel = out[:, engine.STEP_MAX_TRAVEL]
    peak = out[:, engine.STEP_PEAK_FORCE]
    it, it_lim = _indices(params.mass_kg, v, peak, travel, params.max_travel_m)
    steps = None
    if trajectories:
        steps = [_step_result(params, v[i], out[i], recs[i]) for i in range(v.size)]
    return VelocityStepsResult(
        velocities_m_per_s=v,
        peak_force_N=peak.copy(),
        max_travel_m=travel.copy(),
        it_percent=it,
        it_limit_percent=it_lim,
        stroke_ended=out[:, engine.STEP_ENDED] > 0.5,
        hydraulic_stop_reached=travel >= params.hydraulic_stop_travel_m,
        seconds=seconds,
        steps=steps,
        warnings=step_warnings(params, travel, out[:, engine.STEP_ENDED] > 0.5, exhausted),
        status=np.asarray(engine.STATUS_NAMES)[out[:, engine.STEP_STATUS].astype(int)],
    )


def displacement_step(
    params: SystemParams,
    z0_m: float,
    duration_s: float,
    stick: str = "thesis",
    **numerics: Any,
) -> DisplacementStepResult:
    """Free response from rest at ``z(0) = z0`` with the base at rest (Fig. 4.3).

    Parameters
    ----------
    params : SystemParams
        The system (SI).
    z0_m : float
        Initial relative displacement, m (> 0 compressed, < 0 extended).
    duration_s : float
        Time integrated, s.
    stick : {"thesis", "karnopp"}
        Stick model (with ``karnopp`` the mass stops for good once the spring force falls
        within the seal's breakaway force).
    **numerics
        ``step_s``.

    Returns
    -------
    DisplacementStepResult

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model.transient import displacement_step
    >>> r = displacement_step(params.load("optt").system, z0_m=0.05, duration_s=1.0)
    >>> round(float(r.z_m[0]), 3), round(float(r.z_m[-1]), 4), round(float(r.time_s[-1]), 3)
    (0.05, 0.002, 1.0)
    """
    num = _step_numerics(numerics)
    out, recs, _ = _run_steps(
        params, np.array([float(z0_m)]), np.zeros(1), 0.0, stick, float(duration_s), True, num
    )
    ns = int(out[0, engine.STEP_SAMPLES])
    rec = recs[0]
    force = rec[engine.SREC_FORCE, :ns].copy()
    return DisplacementStepResult(
        z0_m=float(z0_m),
        time_s=rec[engine.SREC_T, :ns].copy(),
        z_m=rec[engine.SREC_Z, :ns].copy(),
        zdot_m_per_s=rec[engine.SREC_ZD, :ns].copy(),
        force_N=force,
        xddot_m_per_s2=-force / params.mass_kg,
        evaluations=int(out[0, engine.STEP_EVALS]),
    )


def _physical_steps(
    params: SystemParams,
    v: np.ndarray,
    model: str,
    physical: PhysicalParams | None,
    duration_s: float | None,
    record: bool,
    num: dict[str, float],
) -> VelocityStepsResult:
    """Velocity steps of the physical models from the static equilibrium (see velocity_steps)."""
    check_system(params)
    phys = physical or load_physical()
    two = model == "physical-2dof"
    q = physical_vector(phys, two_dof=two)
    sag = static_sag_m(params, phys)
    u_s = static_tyre_deflection_m(params, phys) if two else 0.0
    h = num["step_s"]
    t_max = num["time_limit_s"] if duration_s is None else float(duration_s)
    if not (math.isfinite(t_max) and t_max > 0.0):
        raise ValueError(f"duration_s: must be finite and > 0 (got {t_max})")
    n = v.size
    p = params.as_array()
    table = params.as_table(n)
    m = int(math.ceil(t_max / h)) + 2 if record else 1
    recs = np.zeros((n, engine.PSREC_UD + 1, m))
    empty = np.zeros(0)
    engine.physical_step_grid(
        np.zeros((0, p.size)), q, empty, empty, empty, empty, h, t_max, True, record, recs[:0], 1
    )
    start = time.perf_counter()
    out = engine.physical_step_grid(
        table,
        q,
        np.full(n, sag),
        np.ascontiguousarray(v, dtype=np.float64),
        np.full(n, u_s),
        np.zeros(n),
        h,
        t_max,
        duration_s is None,
        record,
        recs,
        numba.get_num_threads(),
    )
    seconds = time.perf_counter() - start
    travel = out[:, engine.STEP_MAX_TRAVEL].copy()
    peak = out[:, engine.STEP_PEAK_FORCE].copy()
    ended = out[:, engine.STEP_ENDED] > 0.5
    weight = params.mass_kg * phys.gravity_m_per_s2
    it, _ = _indices(params.mass_kg, v, peak - weight, travel - sag, params.max_travel_m)
    _, it_lim = _indices(params.mass_kg, v, peak - weight, travel - sag, params.max_travel_m - sag)
    sag_pct = 100.0 * sag / params.max_travel_m
    airborne = out[:, engine.PSTEP_AIRBORNE].copy()
    notes = stop_warnings(params, np.full(n, sag), travel) + step_warnings(
        params, np.minimum(travel, params.max_travel_m), ended
    )
    if two:
        notes = notes + lift_off_warnings(airborne, unit="s")
    steps = None
    if record:
        steps = []
        for i in range(n):
            ns = int(out[i, engine.STEP_SAMPLES])
            rec = recs[i]
            steps.append(
                StepResult(
                    velocity_m_per_s=float(v[i]),
                    peak_force_N=float(peak[i]),
                    max_travel_m=float(travel[i]),
                    stroke_time_s=float(out[i, engine.STEP_T_END]),
                    it_percent=float(it[i]),
                    it_limit_percent=float(it_lim[i]),
                    stroke_ended=bool(ended[i]),
                    hydraulic_stop_reached=bool(travel[i] >= params.hydraulic_stop_travel_m),
                    evaluations=int(out[i, engine.STEP_EVALS]),
                    time_s=rec[engine.SREC_T, :ns].copy(),
                    z_m=rec[engine.SREC_Z, :ns].copy(),
                    zdot_m_per_s=rec[engine.SREC_ZD, :ns].copy(),
                    force_N=rec[engine.SREC_FORCE, :ns].copy(),
                    tyre_compression_m=rec[engine.PSREC_U, :ns].copy() if two else None,
                    warnings=stop_warnings(params, [sag], [travel[i]])
                    + step_warnings(
                        params, np.minimum(travel[i : i + 1], params.max_travel_m), ended[i : i + 1]
                    )
                    + (lift_off_warnings(airborne[i : i + 1], unit="s") if two else ()),
                    model=model,
                    sag_m=sag,
                    sag_percent=sag_pct,
                    airborne_time_s=float(airborne[i]) if two else None,
                    lift_off=bool(airborne[i] > 0.0) if two else None,
                )
            )
    return VelocityStepsResult(
        velocities_m_per_s=v,
        peak_force_N=peak,
        max_travel_m=travel,
        it_percent=it,
        it_limit_percent=it_lim,
        stroke_ended=ended,
        hydraulic_stop_reached=travel >= params.hydraulic_stop_travel_m,
        seconds=seconds,
        steps=steps,
        warnings=notes,
        model=model,
        sag_m=sag,
        sag_percent=sag_pct,
        airborne_time_s=airborne if two else None,
        lift_off=airborne > 0.0 if two else None,
    )
