"""Frequency responses: steady-state transmissibility under harmonic base excitation (§4.2).

The thesis measures the transmissibility as a velocity ratio (§4.2.1: "amplitude ratio (in
this case velocity ratio)"): with the base ``y = Y sin ωt``,

    ``TR = max |ẋ| / (Y ω)``, over a steady-state period,

OPTF's ``TR(KK)=AMAX/(AMP*(FREQ(KK)*6.28))`` with ``AMAX = max|Y(2)|``. The listing samples
10 points a period after a fixed 10 s; here the steady state is detected and the true peak
between the samples is taken (see :mod:`suspension_lib.model._engine`).

Numerical options (keyword arguments ``**numerics`` of the functions below; defaults in
:data:`DEFAULT_NUMERICS`, numerical choices of this project, not thesis data):

``steps_per_period``
    RK4 steps per excitation period.
``tolerance``
    Steady state when ``max(|Δz|/Y, |Δż|/(Yω)) ≤ tolerance`` between the states at the start
    of consecutive periods.
``consecutive``
    Number of consecutive periods that must meet the tolerance.
``min_periods``, ``max_periods``
    Bounds on the number of periods integrated; a case that reaches ``max_periods`` reports
    ``converged = False``.
``accelerate``
    Opt-in (default ``False``, the thesis's period-by-period settling, which the thesis's
    chapters of the book use; chapter 8 takes the acceleration for the physical model's U_f):
    where a case settles slowly, jump to the fixed point of the period map extrapolated
    from the last four period starts (a secant/minimal-polynomial step on the Poincaré map,
    exact for a linear system; :func:`suspension_lib.model._engine._period_map_fixed_point`),
    then go on under the same steady-state rule. The listing model and the one-mass
    physical model (``physical``); refused for ``physical-2dof``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import numba
import numpy as np

from suspension_lib.model import _engine as engine
from suspension_lib.model.checks import (
    convergence_warnings,
    lift_off_warnings,
    travel_warnings,
)
from suspension_lib.model.forces import N_KEYS, check_stick
from suspension_lib.model.forces import break_frequency_hz as break_frequency_hz  # re-export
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
from suspension_lib.params.limits import check_excitation

DEFAULT_NUMERICS: dict[str, float | int] = {
    "steps_per_period": 100,
    "tolerance": 1e-3,
    "consecutive": 2,
    "min_periods": 3,
    "max_periods": 400,
    "accelerate": False,
}
"""Default numerical options of the steady-state runs (see the module docstring)."""


def _numerics(numerics: dict[str, Any]) -> dict[str, Any]:
    unknown = sorted(set(numerics) - set(DEFAULT_NUMERICS))
    if unknown:
        raise TypeError(
            f"unknown numerical option {unknown[0]!r}; valid: {', '.join(DEFAULT_NUMERICS)}"
        )
    out = {**DEFAULT_NUMERICS, **numerics}
    for key in ("steps_per_period", "consecutive", "min_periods", "max_periods"):
        out[key] = int(out[key])
        if out[key] < 1:
            raise ValueError(f"{key}: must be >= 1 (got {out[key]})")
    out["tolerance"] = float(out["tolerance"])
    out["accelerate"] = bool(out["accelerate"])
    if not out["tolerance"] > 0.0:
        raise ValueError(f"tolerance: must be > 0 (got {out['tolerance']})")
    return out


def _check_positive(name: str, values: np.ndarray) -> None:
    if not (np.all(np.isfinite(values)) and np.all(values > 0.0)):
        raise ValueError(f"{name}: must be finite and > 0")


@dataclass(frozen=True)
class SteadyStateResult:
    """Steady-state response to ``y = Y sin 2πft``.

    Attributes
    ----------
    amplitude_m, frequency_hz : float
        The excitation.
    stick : str
        Stick model used.
    transmissibility : float
        ``max|ẋ| / (Yω)`` over the last period (1 when stuck).
    relative_amplitude_m : float
        Half the peak-to-peak relative displacement z over the last period, m.
    max_abs_relative_displacement_m : float
        ``max |z|`` over the last period, m.
    stuck : bool
        The mass moved with the base over the last period (``thesis``: the whole-run rule of
        eq. 4.1 applied; ``karnopp``: no slip, or a slip below the tolerance).
    periods : int
        Periods integrated (0 when the ``thesis`` rule sticks the whole run).
    converged : bool
        Whether the steady-state tolerance was met within ``max_periods``.
    evaluations : int
        Force evaluations used.
    time_s, z_m, zdot_m_per_s, xdot_m_per_s, xddot_m_per_s2 : ndarray or None
        Samples of the last period (with ``trajectory=True``).
    mass_kg : float
        The mass (for :attr:`force_N`).
    status : str
        ``"ok"``, or ``"air_exhausted"``: the run stopped where z reached V0/A (the air
        column used up); TR and the relative amplitude are then NaN (null in JSON), no
        trajectory is returned and ``max_abs_relative_displacement_m`` is the z of the event.
    event_time_s : float or None
        Time of the air's exhaustion, s (None with ``status="ok"``).
    """

    amplitude_m: float
    frequency_hz: float
    stick: str
    transmissibility: float
    relative_amplitude_m: float
    max_abs_relative_displacement_m: float
    stuck: bool
    periods: int
    converged: bool
    evaluations: int
    mass_kg: float
    time_s: np.ndarray | None = None
    z_m: np.ndarray | None = None
    zdot_m_per_s: np.ndarray | None = None
    xdot_m_per_s: np.ndarray | None = None
    xddot_m_per_s2: np.ndarray | None = None
    warnings: tuple[str, ...] = ()
    """What makes the result doubtful (:mod:`suspension_lib.model.checks`): travel past the
    limit, the air column exhausted, no steady state reached."""
    model: str = "listing"
    """The model (:data:`suspension_lib.model.physical.MODELS`)."""
    sag_m: float | None = None
    """Physical models: the static equilibrium z_s from full extension, m (None: listing)."""
    sag_percent: float | None = None
    """Physical models: the sag as a percentage of ``max_travel_m``."""
    min_travel_m: float | None = None
    """Physical models: the smallest z over the last period, from full extension, m."""
    max_travel_reached_m: float | None = None
    """Physical models: the largest z over the last period, from full extension, m
    (``max_travel_m`` plus at most the stop's penetration)."""
    airborne_fraction: float | None = None
    """Two-mass physical model: the part of the last period the wheel was off the ground
    (the tyre pushes, never pulls; 0 when it stays in contact; None for the other models)."""
    lift_off: bool | None = None
    """Two-mass physical model: whether the wheel left the ground in the last period."""
    min_tyre_force_N: float | None = None
    """Two-mass physical model: the smallest ``k_t u + c_t u̇`` at the ends of the last
    period's pieces in contact, N (≈ 0 at a lift-off: the events are located; the force
    applied is never negative)."""
    status: str = "ok"
    event_time_s: float | None = None

    @property
    def force_N(self) -> np.ndarray | None:
        """Suspension force ``F = -m ẍ`` over the last period, N (with ``trajectory=True``)."""
        return None if self.xddot_m_per_s2 is None else -self.mass_kg * self.xddot_m_per_s2

    def plot(self, ax: Any = None) -> Any:
        """Plot the last period: force against z (Lissajous) if recorded, else a TR marker.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new book-style figure if ``None``.

        Returns
        -------
        matplotlib.axes.Axes

        Examples
        --------
        >>> from suspension_lib import params
        >>> from suspension_lib.model import harmonic
        >>> res = harmonic.steady_state(params.load("optf").system, 0.0127, 3.0, trajectory=True)
        >>> res.plot().get_xlabel()
        'relative displacement z [mm]'
        """
        from suspension_lib import plotting

        if ax is None:
            _, ax = plotting.figure()
        if self.z_m is not None:
            ax.plot(self.z_m * 1e3, self.force_N)
            plotting.label(ax, "relative displacement z [mm]", "suspension force F = -m ẍ [N]")
        else:
            ax.plot([self.frequency_hz], [self.transmissibility], "o")
            plotting.label(ax, "frequency f [Hz]", "transmissibility TR [-]")
        ax.set_title(
            f"Y = {self.amplitude_m * 1e3:.2f} mm, f = {self.frequency_hz:.3g} Hz, "
            f"TR = {self.transmissibility:.3f} ({self.stick})"
        )
        return ax


@dataclass(frozen=True)
class SurfaceResult:
    """Transmissibility over a grid of amplitudes and frequencies (Fig. 4.2).

    Attributes
    ----------
    amplitudes_m, frequencies_hz : ndarray
        The grid axes (Y in m, f in Hz).
    transmissibility : ndarray, shape (n_amplitudes, n_frequencies)
        TR per case.
    relative_amplitude_m : ndarray
        Half peak-to-peak z per case, m.
    stuck, converged : ndarray of bool
        Per case.
    periods : ndarray of int
        Periods integrated per case.
    seconds : float
        Engine time (the compiled grid call only), s.
    stick : str
        Stick model used.
    """

    amplitudes_m: np.ndarray
    frequencies_hz: np.ndarray
    transmissibility: np.ndarray
    relative_amplitude_m: np.ndarray
    stuck: np.ndarray
    converged: np.ndarray
    periods: np.ndarray
    seconds: float
    stick: str
    max_abs_relative_displacement_m: np.ndarray | None = None
    """``max |z|`` of each case over its last period, m."""
    warnings: tuple[str, ...] = ()
    """What makes some cases doubtful (:mod:`suspension_lib.model.checks`)."""
    model: str = "listing"
    """The model (:data:`suspension_lib.model.physical.MODELS`)."""
    sag_m: float | None = None
    """Physical models: the static equilibrium z_s, m (None: listing)."""
    sag_percent: float | None = None
    """Physical models: the sag as a percentage of ``max_travel_m``."""
    min_travel_m: np.ndarray | None = None
    """Physical models: the smallest z of each case over its last period, m."""
    max_travel_reached_m: np.ndarray | None = None
    """Physical models: the largest z of each case over its last period, m."""
    evaluations: np.ndarray | None = None
    """Physical models: force evaluations per case."""
    airborne_fraction: np.ndarray | None = None
    """Two-mass physical model: the part of each case's last period the wheel was off the
    ground (None for the other models)."""
    lift_off: np.ndarray | None = None
    """Two-mass physical model: whether the wheel left the ground in each case's last
    period."""
    min_tyre_force_N: np.ndarray | None = None
    """Two-mass physical model: the smallest ``k_t u + c_t u̇`` at the ends of each case's
    pieces in contact over its last period, N."""
    status: np.ndarray | None = None
    """Listing model: the status of each case, ``"ok"`` or ``"air_exhausted"`` (stopped where
    z reached V0/A; its TR is NaN)."""

    def plateau_end_hz(self, row: int = 0) -> float:
        """Lowest frequency at which the mass slips, at one amplitude of the grid, Hz.

        The end of the stiction plateau of Fig. 4.1, interpolated halfway between the last
        stuck and the first sliding grid frequency. The simulated counterpart of the break
        frequency of eq. 4.1 (:func:`break_frequency_hz`).

        Parameters
        ----------
        row : int, optional
            Index of the amplitude in :attr:`amplitudes_m`.

        Returns
        -------
        float
            The plateau end, Hz; NaN when the lowest grid frequency already slides or when no
            grid frequency does (no plateau end on the grid).

        Examples
        --------
        >>> import numpy as np
        >>> from suspension_lib import params
        >>> from suspension_lib.model import harmonic
        >>> optf = params.load("optf").system
        >>> res = harmonic.surface(optf, [0.0127], np.linspace(0.2, 2.0, 10))
        >>> f_break = float(harmonic.break_frequency_hz(optf, 0.0127))
        >>> round(res.plateau_end_hz(), 2), round(f_break, 2)
        (1.1, 1.07)
        """
        moving = ~self.stuck[row]
        i = int(np.argmax(moving))
        return (
            float(0.5 * (self.frequencies_hz[i - 1] + self.frequencies_hz[i])) if i > 0 else np.nan
        )

    def plot(
        self,
        ax: Any = None,
        surface: bool = True,
        label: str | None = None,
        title: str | None = None,
        **kwargs: Any,
    ) -> Any:
        """Plot TR against f and Y: a 3-D surface (Figs. 4.2, 6.3), or one curve per amplitude.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on (a 3-D one for the surface); a new book-style figure if ``None``.
        surface : bool, optional
            Draw the surface when the grid has more than one amplitude and frequency;
            otherwise (or with ``False``) one TR curve per amplitude (Figs. 4.1, 4.8).
        label : str, optional
            Legend label of the curves (default ``"Y = … mm"``; ignored for the surface).
        title : str, optional
            Axes title.
        **kwargs
            Passed to ``plot_surface`` or ``Axes.plot``.

        Returns
        -------
        matplotlib.axes.Axes

        Examples
        --------
        >>> from suspension_lib import params
        >>> from suspension_lib.model import harmonic
        >>> res = harmonic.surface(params.load("optf").system, [0.00635, 0.0254], [1.0, 3.0])
        >>> ax = res.plot()
        >>> ax.get_xlabel(), ax.get_ylabel(), ax.get_zlabel()
        ('frequency f [Hz]', 'amplitude Y [mm]', 'transmissibility TR [-]')
        >>> res.plot(surface=False, label="thesis stick model").get_legend_handles_labels()[1]
        ['thesis stick model', 'thesis stick model']
        """
        from suspension_lib import plotting

        if surface and len(self.amplitudes_m) > 1 and len(self.frequencies_hz) > 1:
            if ax is None:
                _, ax = plotting.figure3d()
            ff, yy = np.meshgrid(self.frequencies_hz, self.amplitudes_m * 1e3)
            kwargs.setdefault("cmap", "viridis")
            kwargs.setdefault("linewidth", 0)
            ax.plot_surface(ff, yy, self.transmissibility, **kwargs)
            plotting.label(ax, "frequency f [Hz]", "amplitude Y [mm]", title)
            ax.set_zlabel("transmissibility TR [-]")
            return ax
        if ax is None:
            _, ax = plotting.figure()
        for i, amp in enumerate(self.amplitudes_m):
            text = f"Y = {amp * 1e3:.2f} mm" if label is None else label
            ax.plot(self.frequencies_hz, self.transmissibility[i], label=text, **kwargs)
        plotting.label(ax, "frequency f [Hz]", "transmissibility TR [-]", title)
        ax.legend()
        return ax


_ENGINE_LOADED: set[str] = set()


def _load_engine(q: np.ndarray | None = None) -> None:
    """Load (or compile) a grid kernel once per process with an empty call, so ``seconds``
    is engine time: the listing's, or with ``q`` (a physical parameter vector) the physical
    model's. Only the first call does it: an empty parallel launch costs 7-30 ms on a
    loaded two-core machine, which a sequential optimizer would pay at every evaluation."""
    kernel = "listing" if q is None else "physical"
    if kernel in _ENGINE_LOADED:
        return
    empty = np.zeros(0)
    if q is None:
        engine.harmonic_grid(np.zeros((0, N_KEYS)), empty, empty, 0, 1, 1.0, 1, 1, 1, False, 1)
    else:
        engine.physical_harmonic_grid(
            np.zeros((0, N_KEYS)), q, empty, empty, empty, empty, 1, 1.0, 1, 1, 1, False, 1
        )
    _ENGINE_LOADED.add(kernel)


def run_grid(
    params: SystemParams | np.ndarray,
    amplitudes_m: np.ndarray,
    frequencies_hz: np.ndarray,
    stick: str = "thesis",
    **numerics: Any,
) -> tuple[np.ndarray, float]:
    """Run the compiled engine on flat arrays of cases; return its output and the seconds.

    ``params`` is one :class:`SystemParams` for every case or an array of parameter vectors,
    shape (n, N_KEYS). The output columns are ``engine.OUT_*``.

    Examples
    --------
    >>> import numpy as np
    >>> from suspension_lib import params
    >>> from suspension_lib.model import _engine as engine
    >>> from suspension_lib.model.harmonic import run_grid
    >>> optf = params.load("optf").system
    >>> out, seconds = run_grid(optf, np.array([0.0127, 0.0127]), np.array([1.5, 8.0]))
    >>> out.shape[0], out[:, engine.OUT_TR].round(3)
    (2, array([1.551, 0.073]))
    """
    num = _numerics(numerics)
    mode = check_stick(stick)
    amps = np.ascontiguousarray(amplitudes_m, dtype=np.float64).ravel()
    freqs = np.ascontiguousarray(frequencies_hz, dtype=np.float64).ravel()
    if amps.shape != freqs.shape:
        raise ValueError("amplitudes_m and frequencies_hz must have the same number of cases")
    _check_positive("amplitude_m", amps)
    _check_positive("frequency_hz", freqs)
    if isinstance(params, SystemParams):
        table = params.as_table(amps.size)
    else:
        table = np.ascontiguousarray(params, dtype=np.float64)
        if table.shape != (amps.size, N_KEYS):
            raise ValueError(f"params: expected shape ({amps.size}, 15), got {table.shape}")
    _load_engine()
    start = time.perf_counter()
    out = engine.harmonic_grid(
        table,
        amps,
        freqs,
        mode,
        num["steps_per_period"],
        num["tolerance"],
        num["min_periods"],
        num["max_periods"],
        num["consecutive"],
        num["accelerate"],
        numba.get_num_threads(),
    )
    seconds = time.perf_counter() - start
    return out, seconds


def steady_state(
    params: SystemParams,
    amplitude_m: float,
    frequency_hz: float,
    stick: str = "thesis",
    trajectory: bool = False,
    model: str = "listing",
    physical: PhysicalParams | None = None,
    **numerics: Any,
) -> SteadyStateResult:
    """Steady-state response of the system to ``y = Y sin 2πft``.

    Parameters
    ----------
    params : SystemParams
        The system (SI).
    amplitude_m : float
        Base displacement amplitude Y, m (> 0).
    frequency_hz : float
        Excitation frequency f, Hz (> 0).
    stick : {"thesis", "karnopp"}
        Stick model (see :mod:`suspension_lib.model.forces`).
    trajectory : bool
        Also return the samples of the last period (listing model only).
    model : {"listing", "physical", "physical-2dof"}
        The listing's model (default) or the physical one (:mod:`suspension_lib.model.physical`;
        its friction is always exact stick-slip, ``stick`` is ignored).
    physical : PhysicalParams, optional
        Parameters of the physical model (default: the bundled ones).
    **numerics
        Numerical options (see the module docstring).

    Returns
    -------
    SteadyStateResult

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model.harmonic import steady_state
    >>> r = steady_state(params.load("optf").system, amplitude_m=0.0127, frequency_hz=1.5)
    >>> round(r.transmissibility, 3), r.converged, r.stuck
    (1.551, True, False)
    >>> r = steady_state(params.load("optf").system, 0.0127, 1.5, trajectory=True)
    >>> r.time_s.size, round(float(r.z_m.max() - r.z_m.min()), 4)
    (101, 0.0536)
    >>> r = steady_state(params.load("optf").system, 0.0127, 3.0, model="physical")
    >>> round(r.sag_m, 4), round(r.sag_percent, 1), round(r.transmissibility, 3)
    (0.1479, 44.5, 0.328)
    """
    if check_model(model) != "listing":
        if trajectory:
            raise ValueError("trajectory: recorded for the listing model only")
        check_excitation(params, float(amplitude_m), float(frequency_hz))
        res = surface(
            params, [amplitude_m], [frequency_hz], model=model, physical=physical, **numerics
        )
        return SteadyStateResult(
            amplitude_m=float(amplitude_m),
            frequency_hz=float(frequency_hz),
            stick="karnopp",
            transmissibility=float(res.transmissibility[0, 0]),
            relative_amplitude_m=float(res.relative_amplitude_m[0, 0]),
            max_abs_relative_displacement_m=float(res.max_abs_relative_displacement_m[0, 0]),
            stuck=bool(res.stuck[0, 0]),
            periods=int(res.periods[0, 0]),
            converged=bool(res.converged[0, 0]),
            evaluations=int(res.evaluations[0, 0]),
            mass_kg=params.mass_kg,
            warnings=res.warnings,
            model=model,
            sag_m=res.sag_m,
            sag_percent=res.sag_percent,
            min_travel_m=float(res.min_travel_m[0, 0]),
            max_travel_reached_m=float(res.max_travel_reached_m[0, 0]),
            **(
                {}
                if res.airborne_fraction is None
                else {
                    "airborne_fraction": float(res.airborne_fraction[0, 0]),
                    "lift_off": bool(res.lift_off[0, 0]),
                    "min_tyre_force_N": float(res.min_tyre_force_N[0, 0]),
                }
            ),
        )
    num = _numerics(numerics)
    mode = check_stick(stick)
    check_excitation(params, float(amplitude_m), float(frequency_hz))
    rec = np.zeros((5, num["steps_per_period"] + 1))
    tr, rel, stuck, periods, conv, evals, zabs, status, t_event = engine.harmonic_case(
        params.as_array(),
        float(amplitude_m),
        float(frequency_hz),
        mode,
        num["steps_per_period"],
        num["tolerance"],
        num["min_periods"],
        num["max_periods"],
        num["consecutive"],
        bool(trajectory),
        rec,
        num["accelerate"],
    )
    traj: dict[str, np.ndarray | None] = dict.fromkeys(
        ("time_s", "z_m", "zdot_m_per_s", "xdot_m_per_s", "xddot_m_per_s2")
    )
    exhausted = status == engine.STATUS_AIR_EXHAUSTED
    if trajectory and not exhausted:
        traj = {
            "time_s": rec[engine.REC_T].copy(),
            "z_m": rec[engine.REC_Z].copy(),
            "zdot_m_per_s": rec[engine.REC_ZD].copy(),
            "xdot_m_per_s": rec[engine.REC_XD].copy(),
            "xddot_m_per_s2": rec[engine.REC_XDD].copy(),
        }
    return SteadyStateResult(
        amplitude_m=float(amplitude_m),
        frequency_hz=float(frequency_hz),
        stick=stick,
        transmissibility=float(tr),
        relative_amplitude_m=float(rel),
        max_abs_relative_displacement_m=float(zabs),
        stuck=bool(stuck),
        periods=int(periods),
        converged=bool(conv),
        evaluations=int(evals),
        mass_kg=params.mass_kg,
        **traj,
        warnings=travel_warnings(params, [zabs], exhausted=[exhausted])
        + convergence_warnings([conv], num["max_periods"], num["tolerance"], [exhausted]),
        status=engine.STATUS_NAMES[status],
        event_time_s=float(t_event) if exhausted else None,
    )


def surface(
    params: SystemParams,
    amplitudes_m: np.ndarray | list[float],
    frequencies_hz: np.ndarray | list[float],
    stick: str = "thesis",
    model: str = "listing",
    physical: PhysicalParams | None = None,
    **numerics: Any,
) -> SurfaceResult:
    """Transmissibility over the grid amplitudes × frequencies (Fig. 4.2), all cases in parallel.

    Parameters
    ----------
    params : SystemParams
        The system (SI).
    amplitudes_m, frequencies_hz : array_like
        Grid axes: Y in m and f in Hz (all > 0).
    stick : {"thesis", "karnopp"}
        Stick model (listing model; the physical models always use exact stick-slip).
    model : {"listing", "physical", "physical-2dof"}
        The model (see :func:`steady_state`).
    physical : PhysicalParams, optional
        Parameters of the physical model (default: the bundled ones).
    **numerics
        Numerical options (see the module docstring).

    Returns
    -------
    SurfaceResult
        ``transmissibility[i, j]`` is TR at ``amplitudes_m[i]``, ``frequencies_hz[j]``;
        ``seconds`` is the engine time.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model.harmonic import surface
    >>> s = surface(params.load("optf").system, [0.00635, 0.0254], [1.0, 2.0, 8.0])
    >>> s.transmissibility.shape
    (2, 3)
    >>> s.transmissibility.round(3)
    array([[1.   , 0.631, 0.068],
           [2.376, 0.667, 0.107]])
    >>> bool(s.converged.all())
    True
    """
    amps = np.asarray(amplitudes_m, dtype=float).ravel()
    freqs = np.asarray(frequencies_hz, dtype=float).ravel()
    if amps.size and freqs.size:
        _check_positive("amplitude_m", amps)
        _check_positive("frequency_hz", freqs)
        check_excitation(params, float(amps.max()), float(freqs.max()))
    aa, ff = np.meshgrid(amps, freqs, indexing="ij")
    if check_model(model) != "listing":
        return _physical_surface(params, amps, freqs, aa, ff, model, physical, numerics)
    out, seconds = run_grid(params, aa.ravel(), ff.ravel(), stick, **numerics)
    shape = aa.shape
    num = _numerics(numerics)
    zabs = out[:, engine.OUT_MAX_Z].reshape(shape)
    converged = out[:, engine.OUT_CONVERGED].reshape(shape) > 0.5
    codes = out[:, engine.OUT_STATUS].reshape(shape).astype(int)
    exhausted = codes == engine.STATUS_AIR_EXHAUSTED
    notes = convergence_warnings(converged, num["max_periods"], num["tolerance"], exhausted)
    if isinstance(params, SystemParams):
        notes = travel_warnings(params, zabs, exhausted=exhausted) + notes
    return SurfaceResult(
        amplitudes_m=amps,
        frequencies_hz=freqs,
        transmissibility=out[:, engine.OUT_TR].reshape(shape),
        relative_amplitude_m=out[:, engine.OUT_REL_AMP].reshape(shape),
        stuck=out[:, engine.OUT_STUCK].reshape(shape) > 0.5,
        converged=converged,
        periods=out[:, engine.OUT_PERIODS].reshape(shape).astype(int),
        seconds=seconds,
        stick=stick,
        max_abs_relative_displacement_m=zabs,
        warnings=notes,
        status=np.asarray(engine.STATUS_NAMES)[codes],
    )


def physical_run_grid(
    params: SystemParams,
    amplitudes_m: np.ndarray,
    frequencies_hz: np.ndarray,
    model: str = "physical",
    physical: PhysicalParams | None = None,
    **numerics: Any,
) -> tuple[np.ndarray, float, float]:
    """Run the physical model's compiled grid on flat arrays of cases.

    Returns the output (columns ``engine.POUT_*``), the engine seconds and the sag (m).

    Examples
    --------
    >>> import numpy as np
    >>> from suspension_lib import params
    >>> from suspension_lib.model import _engine as engine
    >>> from suspension_lib.model.harmonic import physical_run_grid
    >>> optf = params.load("optf").system
    >>> out, seconds, sag = physical_run_grid(optf, np.array([0.0127]), np.array([8.0]))
    >>> round(float(out[0, engine.POUT_TR]), 3), round(sag, 4)
    (0.077, 0.1479)
    """
    num = _numerics(numerics)
    check_system(params)
    phys = physical or load_physical()
    two = check_model(model) == "physical-2dof"
    if two and num["accelerate"]:
        raise ValueError(
            "accelerate: the steady-state acceleration is for the listing and the one-mass "
            "physical model (not physical-2dof)"
        )
    q = physical_vector(phys, two_dof=two)
    amps = np.ascontiguousarray(amplitudes_m, dtype=np.float64).ravel()
    freqs = np.ascontiguousarray(frequencies_hz, dtype=np.float64).ravel()
    _check_positive("amplitude_m", amps)
    _check_positive("frequency_hz", freqs)
    sag = static_sag_m(params, phys)
    u_s = static_tyre_deflection_m(params, phys) if two else 0.0
    n = amps.size
    table = params.as_table(n)
    _load_engine(q)
    start = time.perf_counter()
    out = engine.physical_harmonic_grid(
        table,
        q,
        np.full(n, sag),
        np.full(n, u_s),
        amps,
        freqs,
        num["steps_per_period"],
        num["tolerance"],
        num["min_periods"],
        num["max_periods"],
        num["consecutive"],
        num["accelerate"],
        numba.get_num_threads(),
    )
    seconds = time.perf_counter() - start
    return out, seconds, sag


def _physical_surface(
    params: SystemParams,
    amps: np.ndarray,
    freqs: np.ndarray,
    aa: np.ndarray,
    ff: np.ndarray,
    model: str,
    physical: PhysicalParams | None,
    numerics: dict[str, Any],
) -> SurfaceResult:
    """:func:`surface` for the physical models."""
    out, seconds, sag = physical_run_grid(
        params, aa.ravel(), ff.ravel(), model, physical, **numerics
    )
    num = _numerics(numerics)
    shape = aa.shape
    zmin = out[:, engine.POUT_ZMIN].reshape(shape)
    zmax = out[:, engine.POUT_ZMAX].reshape(shape)
    converged = out[:, engine.POUT_CONVERGED].reshape(shape) > 0.5
    two = check_model(model) == "physical-2dof"
    airborne = out[:, engine.POUT_AIRBORNE].reshape(shape)
    notes = stop_warnings(params, zmin, zmax) + convergence_warnings(
        converged, num["max_periods"], num["tolerance"]
    )
    if two:
        notes = notes + lift_off_warnings(airborne)
    return SurfaceResult(
        amplitudes_m=amps,
        frequencies_hz=freqs,
        transmissibility=out[:, engine.POUT_TR].reshape(shape),
        relative_amplitude_m=out[:, engine.POUT_REL_AMP].reshape(shape),
        stuck=out[:, engine.POUT_STUCK].reshape(shape) > 0.5,
        converged=converged,
        periods=out[:, engine.POUT_PERIODS].reshape(shape).astype(int),
        seconds=seconds,
        stick="karnopp",
        max_abs_relative_displacement_m=np.maximum(np.abs(zmin - sag), np.abs(zmax - sag)),
        warnings=notes,
        model=model,
        sag_m=sag,
        sag_percent=100.0 * sag / params.max_travel_m,
        min_travel_m=zmin,
        max_travel_reached_m=zmax,
        evaluations=out[:, engine.POUT_EVALS].reshape(shape),
        airborne_fraction=airborne if two else None,
        lift_off=airborne > 0.0 if two else None,
        min_tyre_force_N=out[:, engine.POUT_MIN_TYRE].reshape(shape) if two else None,
    )
