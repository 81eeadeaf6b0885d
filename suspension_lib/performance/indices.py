"""Performance indices as the listings compute them (§5.2, §5.4; OPTF/OPTT IPERF, IPER, UREAL).

Frequency domain (eq. 5.4, OPTF IPERF): for every amplitude of the listing's grid
(``XPP`` peak-to-peak, ``Y = XPP/2``), TR at ``f1 = FREQ(1)`` (the listing's fixed natural-
frequency estimate, from the *unscaled* set) and at ``f2 = 8·f1``, and

    I_f(Y) = TR(f1) + D·100·TR(f2),        U_f = Σ (I_f,j + I_f,j+1)·0.1/2,

a trapezoid over the amplitudes in XPP inches (OPTF UREAL; eq. 6.1). D is the thesis's
weight of the high-frequency transmissibility; the listing sets ``D = 1.`` and multiplies by
a further 100, so TR_h weighs 100 in the index.

Time domain (eq. 5.9, OPTT IPER): the 26 velocity steps ``v = 1.0 … 6.0 m/s``, ``IT`` (actual
travel) and ``THERIT`` (travel limit), and ``U_t = 500 − Σ (THERIT_j + THERIT_j+1)·0.2/2``
(OPTT UREAL; eq. 6.3 with the listing's offset; the objective uses THERIT).

Every grid and constant is read from ``data/procedures/listing_indices.yaml`` (with its
listing line); the library holds none of them.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from suspension_lib.model import _engine as engine
from suspension_lib.model.harmonic import physical_run_grid, run_grid
from suspension_lib.model.physical import PhysicalParams, check_model
from suspension_lib.model.transient import VelocityStepsResult, velocity_steps
from suspension_lib.params import SystemParams
from suspension_lib.performance.listing import (
    listing_amplitudes,
    listing_frequencies_hz,
    listing_velocities,
    load_listing_procedure,
)


def _trapezoid(values: np.ndarray, step: float) -> float:
    """The listings' trapezoid: Σ (a_j + a_j+1)·step/2."""
    return float(np.sum((values[:-1] + values[1:]) * step / 2.0))


@dataclass(frozen=True)
class FrequencyIndexResult:
    """The frequency-domain index over the listing's amplitude grid (Fig. 5.1).

    Attributes
    ----------
    xpp_in : ndarray
        Peak-to-peak amplitudes, in (the listing's XPP).
    amplitudes_m : ndarray
        Y = XPP/2, m.
    fundamental_hz, high_hz : float
        f1 = FREQ(1) (from the unscaled set) and f2 = 8·f1.
    tr_fundamental, tr_high : ndarray
        TR(f1) (the listing's TR_p) and TR(f2) (TR_h) per amplitude.
    stuck_fundamental : ndarray of bool
        Whether the run at f1 stuck.
    index : ndarray
        I_f = TR(f1) + D·weight·TR(f2) per amplitude.
    objective : float
        U_f, the listing's trapezoid over XPP.
    weight_D, weight_factor : float
        D and the listing's factor 100.
    converged : bool
        Every run met the steady-state tolerance.
    max_abs_relative_displacement_m : float
        Largest ``|z|`` over the steady-state periods of all the cases, m (the travel used).
    seconds : float
        Engine time, s.
    stick : str
        Stick model used.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.performance.indices import frequency_index
    >>> r = frequency_index(params.load("optf").system)
    >>> r.index.shape, r.converged, r.weight_D
    ((16,), True, 1.0)
    >>> r.index[:3].round(3)
    array([5.708, 5.815, 7.061])
    """

    xpp_in: np.ndarray
    amplitudes_m: np.ndarray
    fundamental_hz: float
    high_hz: float
    tr_fundamental: np.ndarray
    tr_high: np.ndarray
    stuck_fundamental: np.ndarray
    index: np.ndarray
    max_abs_relative_displacement_m: float
    objective: float
    weight_D: float
    weight_factor: float
    converged: bool
    seconds: float
    stick: str
    periods: np.ndarray | None = None
    """Periods the engine integrated per case (the 2·16 runs: f1 first, then 8·f1)."""

    def plot(self, ax: Any = None, label: str | None = None, **kwargs: Any) -> Any:
        """I_f against Y (Figs. 5.1, 6.4, 6.7).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new book-style figure (titled with U_f) if ``None``.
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
        >>> from suspension_lib.performance import indices
        >>> res = indices.frequency_index(params.load("optf").system)
        >>> ax = res.plot(label="optf")
        >>> ax.get_xlabel(), ax.get_ylabel()
        ('amplitude Y [mm]', 'I_f = TR(f1) + 100·TR(8 f1) [-]')
        """
        from suspension_lib import plotting

        new = ax is None
        if new:
            _, ax = plotting.figure()
        kwargs.setdefault("marker", "o")
        kwargs.setdefault("ms", 3)
        ax.plot(self.amplitudes_m * 1e3, self.index, label=label, **kwargs)
        title = f"U_f = {self.objective:.3f}" if new else None
        plotting.label(ax, "amplitude Y [mm]", "I_f = TR(f1) + 100·TR(8 f1) [-]", title)
        if label is not None:
            ax.legend()
        return ax

    def plot_parts(self, ax: Any = None, label: str | None = None) -> Any:
        """The two parts of I_f against Y: TR(f1) (solid, markers) and TR(8 f1) (dashed).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new book-style figure if ``None``.
        label : str, optional
            Appended to the legend labels (``"TR(f1), label"``, ``"TR(8 f1), label"``).

        Returns
        -------
        matplotlib.axes.Axes

        Examples
        --------
        >>> from suspension_lib import params
        >>> from suspension_lib.performance import indices
        >>> ax = indices.frequency_index(params.load("optf").system).plot_parts(label="optf")
        >>> ax.get_legend_handles_labels()[1]
        ['TR(f1), optf', 'TR(8 f1), optf']
        """
        from suspension_lib import plotting

        if ax is None:
            _, ax = plotting.figure()
        suffix = "" if label is None else f", {label}"
        y = self.amplitudes_m * 1000
        ax.plot(y, self.tr_fundamental, marker="o", ms=3, label=f"TR(f1){suffix}")
        ax.plot(y, self.tr_high, ls="--", label=f"TR(8 f1){suffix}")
        plotting.label(ax, "amplitude Y [mm]", "transmissibility TR [-]")
        ax.legend()
        return ax


def frequency_index(
    params: SystemParams,
    params_unscaled: SystemParams | None = None,
    stick: str = "thesis",
    model: str = "listing",
    physical: PhysicalParams | None = None,
    **numerics: Any,
) -> FrequencyIndexResult:
    """The frequency-domain index I_f and the objective U_f, as OPTF IPERF/UREAL compute them.

    Parameters
    ----------
    params : SystemParams
        The (possibly scaled) design evaluated.
    params_unscaled : SystemParams or None
        The set f1 is computed from (the listing uses the unscaled K, VO, MRTA); ``None``
        uses ``params``.
    stick : {"thesis", "karnopp"}
        Stick model.
    model : {"listing", "physical", "physical-2dof"}
        The model of the steady states (:func:`frequency_indices`).
    physical : PhysicalParams, optional
        Parameters of the physical model (default: the bundled ones).
    **numerics
        Steady-state options (see :mod:`suspension_lib.model.harmonic`).

    Returns
    -------
    FrequencyIndexResult

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.performance.indices import frequency_index
    >>> r = frequency_index(params.load("optf").system)
    >>> round(r.objective, 4), round(r.fundamental_hz, 3)
    (13.0913, 1.384)
    """
    return frequency_indices([params], params_unscaled, stick, model, physical, **numerics)[0]


def frequency_indices(
    designs: Sequence[SystemParams],
    params_unscaled: SystemParams | None = None,
    stick: str = "thesis",
    model: str = "listing",
    physical: PhysicalParams | None = None,
    **numerics: Any,
) -> list[FrequencyIndexResult]:
    """:func:`frequency_index` of many designs in one engine call (parallel over all cases).

    Every case (design × amplitude × frequency) is integrated on its own, so each result is
    the one :func:`frequency_index` gives for that design, to the bit; only ``seconds``
    differs: it is the engine time of the whole call, shared by its designs.

    Parameters
    ----------
    designs : sequence of SystemParams
        The designs evaluated.
    params_unscaled : SystemParams or None
        The set f1 is computed from for every design; ``None``: each design's own.
    stick : {"thesis", "karnopp"}
        Stick model (listing model).
    model : {"listing", "physical", "physical-2dof"}
        The model of the steady states: the listing's (one engine call for all the designs),
        or a physical one (:func:`~suspension_lib.model.harmonic.physical_run_grid`, one
        call per design; exact stick-slip, ``stick`` is ignored; ``max_abs_relative_
        displacement_m`` is then the largest ``|z − z_s|`` about the sag).
    physical : PhysicalParams, optional
        Parameters of the physical model (default: the bundled ones).
    **numerics
        Steady-state options (see :mod:`suspension_lib.model.harmonic`).

    Returns
    -------
    list of FrequencyIndexResult
        One per design, in order.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.performance.indices import frequency_index, frequency_indices
    >>> optf = params.load("optf").system
    >>> stiffer = optf.replace(spring_rate_N_per_m=1.2 * optf.spring_rate_N_per_m)
    >>> rs = frequency_indices([optf, stiffer], params_unscaled=optf)
    >>> [round(r.objective, 4) for r in rs]  # doctest: +ELLIPSIS
    [13.0913, ...]
    >>> rs[1].objective == frequency_index(stiffer, params_unscaled=optf).objective
    True
    """
    spec = load_listing_procedure()["frequency_domain"]
    xpp, amps = listing_amplitudes()
    n = amps.size
    tables, cases_a, cases_f, freqs = [], [], [], []
    for design in designs:
        f = listing_frequencies_hz(design if params_unscaled is None else params_unscaled)
        freqs.append(f)
        tables.append(np.broadcast_to(design.as_array(), (2 * n, design.as_array().size)))
        cases_a.append(np.concatenate([amps, amps]))
        cases_f.append(np.concatenate([np.full(n, f.fundamental_hz), np.full(n, f.high_hz)]))
    if not tables:
        return []
    if check_model(model) == "listing":
        out_all, seconds = run_grid(
            np.concatenate(tables),
            np.concatenate(cases_a),
            np.concatenate(cases_f),
            stick,
            **numerics,
        )
        col = {"tr": engine.OUT_TR, "stuck": engine.OUT_STUCK, "conv": engine.OUT_CONVERGED}
        col["periods"] = engine.OUT_PERIODS
        zabs = out_all[:, engine.OUT_MAX_Z]
    else:
        outs, seconds, zs = [], 0.0, []
        for design, a, fr in zip(designs, cases_a, cases_f, strict=True):
            out, sec, sag = physical_run_grid(design, a, fr, model, physical, **numerics)
            outs.append(out)
            seconds += sec
            zs.append(
                np.maximum(
                    np.abs(out[:, engine.POUT_ZMIN] - sag), np.abs(out[:, engine.POUT_ZMAX] - sag)
                )
            )
        out_all, zabs = np.concatenate(outs), np.concatenate(zs)
        col = {"tr": engine.POUT_TR, "stuck": engine.POUT_STUCK, "conv": engine.POUT_CONVERGED}
        col["periods"] = engine.POUT_PERIODS
        stick = "karnopp"
    d = float(spec["weight_D"]["value"])
    w = float(spec["weight_factor"]["value"])
    step = float(spec["objective_trapezoid_step"]["value"])
    results = []
    for j, f in enumerate(freqs):
        rows = slice(2 * n * j, 2 * n * (j + 1))
        out = out_all[rows]
        tr = out[:, col["tr"]]
        index = tr[:n] + d * w * tr[n:]
        results.append(
            FrequencyIndexResult(
                xpp_in=xpp,
                amplitudes_m=amps,
                fundamental_hz=f.fundamental_hz,
                high_hz=f.high_hz,
                tr_fundamental=tr[:n].copy(),
                tr_high=tr[n:].copy(),
                stuck_fundamental=out[:n, col["stuck"]] > 0.5,
                index=index,
                max_abs_relative_displacement_m=float(np.max(zabs[rows])),
                objective=_trapezoid(index, step),
                weight_D=d,
                weight_factor=w,
                converged=bool(np.all(out[:, col["conv"]] > 0.5)),
                seconds=seconds,
                stick=stick,
                periods=out[:, col["periods"]].astype(int),
            )
        )
    return results


@dataclass(frozen=True)
class TimeIndexResult:
    """The time-domain index over the listing's velocity grid (Fig. 5.2).

    Attributes
    ----------
    steps : VelocityStepsResult
        The 26 velocity steps (peak force, travel, IT, THERIT per velocity).
    objective : float
        U_t = offset − trapezoid(THERIT) (OPTT UREAL).
    integral_it : float
        The same trapezoid over IT (OPTT's FI, computed there but unused).
    stop_velocity_m_per_s : float
        Step velocity whose first stroke just reaches Z_c, interpolated between the grid
        velocities (NaN if none reaches it).
    seconds : float
        Engine time, s.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.performance.indices import time_index
    >>> r = time_index(params.load("optt").system)
    >>> r.steps.velocities_m_per_s.size, round(r.integral_it, 2)
    (26, 344.36)
    """

    steps: VelocityStepsResult
    objective: float
    integral_it: float
    stop_velocity_m_per_s: float
    seconds: float

    def plot(self, ax: Any = None, **kwargs: Any) -> Any:
        """I_t against v, actual travel and travel limit (Fig. 5.2).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new book-style figure (titled with U_t) if ``None``.
        **kwargs
            Passed to :meth:`VelocityStepsResult.plot` (``label``, ``primary``, ``color``).

        Returns
        -------
        matplotlib.axes.Axes

        Examples
        --------
        >>> from suspension_lib import params
        >>> from suspension_lib.performance import indices
        >>> res = indices.time_index(params.load("optt").system)
        >>> res.plot().get_title().startswith("U_t = ")
        True
        """
        new = ax is None
        ax = self.steps.plot(ax, **kwargs)
        if new:
            ax.set_title(f"U_t = {self.objective:.2f}")
        return ax


def time_index(
    params: SystemParams,
    stick: str = "thesis",
    model: str = "listing",
    physical: PhysicalParams | None = None,
    **numerics: Any,
) -> TimeIndexResult:
    """The time-domain index and the objective U_t, as OPTT IPER/UREAL compute them.

    Parameters
    ----------
    params : SystemParams
        The design evaluated (travel limit ``max_travel_m``, stop at ``hydraulic_stop_travel_m``).
    stick : {"thesis", "karnopp"}
        Stick model (OPTT has no sticking mode: ``thesis`` integrates the band law).
    model : {"listing", "physical", "physical-2dof"}
        The model of the steps (:func:`~suspension_lib.model.transient.velocity_steps`; the
        physical steps start at the sag and THERIT refers to the travel left above it).
    physical : PhysicalParams, optional
        Parameters of the physical model (default: the bundled ones).
    **numerics
        Step options (see :mod:`suspension_lib.model.transient`).

    Returns
    -------
    TimeIndexResult

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.performance.indices import time_index
    >>> r = time_index(params.load("optt").system)
    >>> round(r.objective, 3), round(r.stop_velocity_m_per_s, 3)
    (246.978, 2.597)
    """
    spec = load_listing_procedure()["time_domain"]
    v = listing_velocities()
    start = time.perf_counter()
    steps = velocity_steps(params, v, stick=stick, model=model, physical=physical, **numerics)
    seconds = time.perf_counter() - start
    step = float(spec["objective_trapezoid_step"]["value"])
    offset = float(spec["objective_offset"]["value"])
    return TimeIndexResult(
        steps=steps,
        objective=offset - _trapezoid(steps.it_limit_percent, step),
        integral_it=_trapezoid(steps.it_percent, step),
        stop_velocity_m_per_s=steps.stop_velocity_m_per_s(params.hydraulic_stop_travel_m),
        seconds=seconds,
    )


def landing_velocity_m_per_s(height_m: float) -> float:
    """Velocity of a free fall from ``height_m``, ``v = √(2 g h)``, m/s (§4.2.2).

    §4.2.2 relates the jumps of "up to two meters" to the velocity steps "of up to 6.3 m/s"
    a landing on both wheels produces; ``g`` is the standard gravity of
    ``data/physical`` (:func:`suspension_lib.model.physical.load_physical`).

    Examples
    --------
    >>> from suspension_lib.performance.indices import landing_velocity_m_per_s
    >>> round(landing_velocity_m_per_s(2.0), 3)
    6.263
    """
    from suspension_lib.model.physical import load_physical

    h = float(height_m)
    if not (np.isfinite(h) and h >= 0.0):
        raise ValueError(f"height_m: must be finite and >= 0 (got {h})")
    return float(np.sqrt(2.0 * load_physical().gravity_m_per_s2 * h))


@dataclass(frozen=True)
class FirstStrokeResult:
    """Path 0-1-2 of velocity steps, read as §5.3 reads Fig. 4.5(a).

    Attributes
    ----------
    velocities_m_per_s : ndarray
        The step velocities v.
    energy_J : ndarray
        ``∫ F dz`` over path 0-1-2 (the area beneath it), J.
    kinetic_energy_J : ndarray
        ``m v²/2``, J: what the stroke must store and dissipate.
    peak_force_N, peak_force_travel_m, max_travel_m : ndarray
        ``F_p``, the travel z at which it occurs, and the travel at the stroke end.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.performance.indices import first_stroke
    >>> r = first_stroke(params.load("optt").system, [2.0])
    >>> r.velocities_m_per_s.tolist(), bool(r.energy_mismatch[0] < 1e-3)
    ([2.0], True)
    """

    velocities_m_per_s: np.ndarray
    energy_J: np.ndarray
    kinetic_energy_J: np.ndarray
    peak_force_N: np.ndarray
    peak_force_travel_m: np.ndarray
    max_travel_m: np.ndarray

    @property
    def energy_mismatch(self) -> np.ndarray:
        """``|∫F dz − m v²/2| / (m v²/2)`` per step."""
        return np.abs(self.energy_J - self.kinetic_energy_J) / self.kinetic_energy_J


def first_stroke(
    params: SystemParams, velocities: Sequence[float] | np.ndarray | None = None, **numerics: Any
) -> FirstStrokeResult:
    """Energy beneath path 0-1-2 and where its peak force lies (§5.3, Fig. 4.5(a)).

    "The area beneath path 0-1-2 is the energy stored and dissipated during the first quarter
    period of response" (§5.3): with the base moving at constant velocity, the stroke stops
    the mass relative to the base, so the area must equal ``m v²/2``.

    Parameters
    ----------
    params : SystemParams
        The system.
    velocities : array_like, optional
        Step velocities, m/s (default: the listing's 26, 1-6 m/s).
    **numerics
        Step options (see :mod:`suspension_lib.model.transient`).

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.performance.indices import first_stroke
    >>> r = first_stroke(params.load("optt").system, [1.0, 4.0])
    >>> bool(r.energy_mismatch.max() < 1e-3), bool(r.peak_force_travel_m[1] < r.max_travel_m[1])
    (True, True)
    """
    v = listing_velocities() if velocities is None else np.asarray(velocities, float)
    steps = velocity_steps(params, v, trajectories=True, **numerics).steps or []
    energy = np.array([float(np.trapezoid(s.force_N, s.z_m)) for s in steps])
    at_peak = np.array([float(s.z_m[int(np.argmax(s.force_N))]) for s in steps])
    return FirstStrokeResult(
        velocities_m_per_s=v,
        energy_J=energy,
        kinetic_energy_J=0.5 * params.mass_kg * v**2,
        peak_force_N=np.array([s.peak_force_N for s in steps]),
        peak_force_travel_m=at_peak,
        max_travel_m=np.array([s.max_travel_m for s in steps]),
    )
