"""The damper test rig of §3.1 and §3.3: sinusoidal stroking, F–D and F–V diagrams, ΔF.

One end of the damper is fixed (to the load cell), the other is driven sinusoidally about the
mean position ``z_m``::

    z(t) = z_m − Z cos(ω t),   ż(t) = Z ω sin(ω t),

which is ``z_m + Z sin(ω t')`` with ``t' = t − T/4``: the run starts at rest at the extended
end of the stroke (for the shock: valves seated), compresses through mid-stroke at ``t = T/4``
and extends through mid-stroke at ``t = 3T/4``. ``ΔF`` is the peak-to-peak force at mid-stroke
(Fig. 3.1): ``F(T/4) − F(3T/4)``, where the velocity is largest and the air or gas force is
the same in both directions.

**Amplitude or stroke.** The thesis's Tables 3.1 and 3.2 head the column "amplitude". For the
shock, Appendix I shows that 25.4 mm is the *stroke* (peak-to-peak): the scaling
``z/0.5`` and ``ż/15.7 = ż/(2π·5·0.5)`` (in, in/s) of Table I.1 and pot 45,
``β·Amp/157 = 0.3185`` → Amp = 0.5 in. Both tables come from the same rig and the same
author, so this project reads the "amplitude" of **both** tables as the stroke:
``Z = amplitude / 2`` (:data:`THESIS_AMPLITUDE_IS_STROKE`, :func:`thesis_half_stroke_m`). The
functions here take the half-stroke ``Z`` in metres.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from suspension_lib.dampers import fork as fork_model
from suspension_lib.dampers import shock as shock_model
from suspension_lib.dampers.fork import ForkDamperParams
from suspension_lib.dampers.shock import ShockParams

__all__ = [
    "THESIS_AMPLITUDE_IS_STROKE",
    "RigResult",
    "delta_force",
    "stroke",
    "stroke_fork",
    "stroke_shock",
    "thesis_half_stroke_m",
]

THESIS_AMPLITUDE_IS_STROKE: bool = True
"""The "amplitude" column of Tables 3.1 and 3.2 is read as the stroke (peak-to-peak)."""

DEFAULT_MAX_STEP_S: float = 2.5e-5
"""Largest time step of the shock's valve integration, s (the valves ring at ~2 ms periods)."""

MAX_STEPS_PER_CYCLE: int = 200_000
"""Cap on the time steps of one shock cycle (very slow strokes use longer steps)."""


def thesis_half_stroke_m(amplitude_mm: float) -> float:
    """Half-stroke ``Z`` (m) of the drive for a thesis table "amplitude" in mm.

    With :data:`THESIS_AMPLITUDE_IS_STROKE` the table value is the stroke, so ``Z = A/2``.

    Examples
    --------
    >>> from suspension_lib.dampers.rig import thesis_half_stroke_m
    >>> thesis_half_stroke_m(25.4)
    0.0127
    """
    return amplitude_mm * 1e-3 / (2.0 if THESIS_AMPLITUDE_IS_STROKE else 1.0)


@dataclass
class RigResult:
    """One steady cycle of a stroking test.

    Attributes
    ----------
    damper : str
        ``"fork"`` or ``"shock"``.
    amplitude_m, frequency_hz, mean_position_m : float
        Half-stroke ``Z``, frequency and mean position ``z_m`` of the drive.
    t, z, zdot, force, spring_force : numpy.ndarray
        Time from the start of the cycle (s), displacement (m), velocity (m/s), total force (N)
        and its air or gas part (N), one cycle, ``t = 0`` at the extended end.
    extra : dict
        Further histories (the shock's ``dp``, valve lifts and flows).

    Examples
    --------
    >>> from suspension_lib.dampers import ForkDamperParams
    >>> from suspension_lib.dampers.rig import stroke_fork
    >>> r = stroke_fork(ForkDamperParams.load(), 0.0127, 3.0, points_per_cycle=400)
    >>> r.damper, r.t.size, round(r.peak_velocity_m_per_s, 4)
    ('fork', 401, 0.2394)
    >>> {k: round(v, 1) for k, v in r.summary().items()}
    {'delta_force_N': 322.7, 'peak_compression_N': 227.2, 'peak_extension_N': -200.9}
    >>> list(r.to_frame().columns)
    ['t_s', 'z_m', 'zdot_m_per_s', 'force_N', 'spring_force_N']
    """

    damper: str
    amplitude_m: float
    frequency_hz: float
    mean_position_m: float
    t: NDArray[np.float64]
    z: NDArray[np.float64]
    zdot: NDArray[np.float64]
    force: NDArray[np.float64]
    spring_force: NDArray[np.float64]
    extra: dict[str, NDArray[np.float64]] = field(default_factory=dict)

    @property
    def _quarter(self) -> int:
        return (self.t.size - 1) // 4

    @property
    def mid_stroke_compression_N(self) -> float:
        """Force at mid-stroke while compressing (``t = T/4``), N."""
        return float(self.force[self._quarter])

    @property
    def mid_stroke_extension_N(self) -> float:
        """Force at mid-stroke while extending (``t = 3T/4``), N."""
        return float(self.force[3 * self._quarter])

    @property
    def delta_force_N(self) -> float:
        """Peak-to-peak force at mid-stroke ΔF (Fig. 3.1), N."""
        return self.mid_stroke_compression_N - self.mid_stroke_extension_N

    @property
    def peak_compression_N(self) -> float:
        """Largest force of the cycle (compression positive), N."""
        return float(np.max(self.force))

    @property
    def peak_extension_N(self) -> float:
        """Smallest (most negative) force of the cycle, N."""
        return float(np.min(self.force))

    @property
    def peak_velocity_m_per_s(self) -> float:
        """``Z ω``, m/s."""
        return self.amplitude_m * 2.0 * math.pi * self.frequency_hz

    @property
    def compression_dip_N(self) -> float:
        """Largest fall of the force while the compression velocity still rises, N.

        Over the first quarter cycle (``0 ≤ t ≤ T/4``, from the extended end to mid-stroke)
        the velocity ``ż = Zω sin ωt`` rises, so a damping force without valve dynamics only
        grows; a fall below the running maximum there is a relief-valve dip of Fig. 3.7
        (§3.4.2). 0 when the force never falls.

        Examples
        --------
        >>> from suspension_lib.dampers import ForkDamperParams, rig
        >>> run = rig.stroke_fork(ForkDamperParams.load(), 0.0127, 1.0)
        >>> run.compression_dip_N
        0.0
        """
        f = self.force[: self._quarter + 1]
        return float(np.max(np.maximum.accumulate(f) - f))

    def peak_offset(self, direction: str = "compression", part: str = "damping") -> float:
        """Where the force peaks in one direction of the stroke, as ``(z − z_m) / Z``.

        §3.4: "for sinusoidal excitation, the peak damping force is generated at mid-stroke"
        (offset 0, where ``|ż|`` is largest), while the peak of the whole force "may occur
        elsewhere due to the skewness of the F-D diagram" that the air or gas force adds.

        Parameters
        ----------
        direction : {"compression", "extension"}
            The half cycle: compression (``0 ≤ t ≤ T/2``, largest force) or extension
            (``T/2 ≤ t ≤ T``, most negative force).
        part : {"damping", "total"}
            The damping force (``force − spring_force``) or the whole force.

        Returns
        -------
        float
            ``(z − z_m)/Z`` at the peak: 0 at mid-stroke, +1 at the compressed end, −1 at the
            extended end.

        Examples
        --------
        >>> from suspension_lib.dampers import ForkDamperParams, rig
        >>> run = rig.stroke_fork(ForkDamperParams.load(), 0.0127, 1.0, points_per_cycle=400)
        >>> run.peak_offset("compression"), run.peak_offset("extension")
        (0.0, 0.0)
        >>> run.peak_offset("compression", part="total") > 0  # skewed by the air column
        True
        """
        if direction not in ("compression", "extension") or part not in ("damping", "total"):
            raise ValueError(f"peak_offset: direction or part not known ({direction!r}, {part!r})")
        f = self.force - self.spring_force if part == "damping" else self.force
        half = 2 * self._quarter
        if direction == "compression":
            i = int(np.argmax(f[: half + 1]))
        else:
            i = half + int(np.argmin(f[half:]))
        return float(round((self.z[i] - self.mean_position_m) / self.amplitude_m, 12))

    def mid_stroke_peak_ratio(self, direction: str = "compression") -> float:
        """Damping force at mid-stroke over its peak in that direction, [-] (1: the peak is
        at mid-stroke; see :meth:`peak_offset`).

        Examples
        --------
        >>> from suspension_lib.dampers import ForkDamperParams, rig
        >>> run = rig.stroke_fork(ForkDamperParams.load(), 0.0127, 1.0, points_per_cycle=400)
        >>> run.mid_stroke_peak_ratio("compression"), run.mid_stroke_peak_ratio("extension")
        (1.0, 1.0)
        """
        if direction not in ("compression", "extension"):
            raise ValueError(f"mid_stroke_peak_ratio: direction not known ({direction!r})")
        f = self.force - self.spring_force
        q = self._quarter
        if direction == "compression":
            return float(f[q] / np.max(f[: 2 * q + 1]))
        return float(f[3 * q] / np.min(f[2 * q :]))

    @property
    def damping_share(self) -> float:
        """Share of the damping force in the force at mid-stroke, both directions, [-].

        ``(|F_d(T/4)| + |F_d(3T/4)|) / (|F_d(T/4)| + |F_d(3T/4)| + 2 |F_s(z_m)|)`` with
        ``F_d = force − spring_force`` the damping part and ``F_s`` the air or gas force: above
        1/2 the damping force dominates where ΔF is read (§3.4.2).

        Examples
        --------
        >>> from suspension_lib.dampers import ForkDamperParams, rig
        >>> p = ForkDamperParams.load()
        >>> slow, fast = (rig.stroke_fork(p, 0.0127, f, points_per_cycle=400) for f in (1.0, 3.0))
        >>> 0.0 < slow.damping_share < fast.damping_share < 1.0
        True
        """
        q = self._quarter
        damping = abs(self.force[q] - self.spring_force[q]) + abs(
            self.force[3 * q] - self.spring_force[3 * q]
        )
        spring = abs(self.spring_force[q]) + abs(self.spring_force[3 * q])
        return float(damping / (damping + spring))

    def summary(self) -> dict[str, float]:
        """The JSON summary of the CLI: ΔF and the peak forces, N."""
        return {
            "delta_force_N": self.delta_force_N,
            "peak_compression_N": self.peak_compression_N,
            "peak_extension_N": self.peak_extension_N,
        }

    def to_frame(self) -> pd.DataFrame:
        """The cycle as a table.

        Columns ``t_s``, ``z_m``, ``zdot_m_per_s``, ``force_N`` and ``spring_force_N``.
        """
        return pd.DataFrame(
            {
                "t_s": self.t,
                "z_m": self.z,
                "zdot_m_per_s": self.zdot,
                "force_N": self.force,
                "spring_force_N": self.spring_force,
            }
        )

    def to_csv(self, path: str | Path) -> Path:
        """Write the F–D curve (:meth:`to_frame`) as CSV."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        self.to_frame().to_csv(path, index=False, float_format="%.8g")
        return path

    def plot(
        self, ax: Any = None, kind: str = "fd", label: str | None = None, **kwargs: Any
    ) -> Any:
        """Draw the Lissajous diagram of Fig. 3.1.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new figure if ``None``.
        kind : {"fd", "fv"}
            Force–displacement (displacement in mm) or force–velocity (m/s) diagram.
        label : str, optional
            Legend label; by default ``"Z mm, f Hz"``.

        Returns
        -------
        matplotlib.axes.Axes
        """
        from suspension_lib import plotting

        if ax is None:
            _, ax = plotting.figure()
        if label is None:
            label = f"stroke {2e3 * self.amplitude_m:.1f} mm, {self.frequency_hz:g} Hz"
        if kind == "fd":
            ax.plot(1e3 * self.z, self.force, label=label, **kwargs)
            ax.set_xlabel("displacement z [mm]")
        elif kind == "fv":
            ax.plot(self.zdot, self.force, label=label, **kwargs)
            ax.set_xlabel("velocity ż [m/s]")
        else:
            raise ValueError(f"kind must be 'fd' or 'fv' (got {kind!r})")
        ax.set_ylabel("force F [N]")
        ax.axhline(0.0, color="0.7", lw=0.6)
        return ax

    def plot_valve_opening(self, axes: Any = None, valve: int = 4, max_lift_m: float = 1.0) -> Any:
        """The compression half of a shock run: F–D, and Δp and a valve's lift against time.

        Fig. 3.7's view of the relief-valve dips: the left panel draws the force against the
        displacement while compressing, the right one the pressure drop (kPa) and the lift of
        ``valve`` in % of ``max_lift_m`` against the time from the extended end (ms).

        Parameters
        ----------
        axes : pair of matplotlib.axes.Axes, optional
            Where to draw; a new two-panel book-style figure if ``None``.
        valve : int, optional
            The valve whose lift is drawn (``extra["u<valve>"]``).
        max_lift_m : float, optional
            Lift drawn as 100 %, m (``ShockParams.valve(valve)["max_lift"]``).

        Returns
        -------
        pair of matplotlib.axes.Axes

        Examples
        --------
        >>> from suspension_lib.dampers import ShockParams, rig
        >>> ps = ShockParams.load()
        >>> run = rig.stroke_shock(ps, 0.0127, 1.0, max_step_s=1e-4)
        >>> axes = run.plot_valve_opening(max_lift_m=ps.valve(4)["max_lift"])
        >>> axes[1].get_legend_handles_labels()[1]
        ['Δp, 1 Hz', 'u4 [% of u_max], 1 Hz']
        """
        from suspension_lib import plotting

        if "dp" not in self.extra:
            raise ValueError("no pressure drop recorded: a shock run (stroke_shock) is needed")
        if axes is None:
            _, axes = plotting.figure(ncols=2)
        comp = self.zdot > 0
        f = self.frequency_hz
        axes[0].plot(1e3 * self.z[comp], self.force[comp], label=f"{f:g} Hz")
        axes[1].plot(1e3 * self.t[comp], self.extra["dp"][comp] / 1e3, label=f"Δp, {f:g} Hz")
        lift = 100 * self.extra[f"u{valve}"][comp] / max_lift_m
        axes[1].plot(1e3 * self.t[comp], lift, ":", label=f"u{valve} [% of u_max], {f:g} Hz")
        plotting.label(axes[0], "displacement z [mm]", "force F [N]")
        plotting.label(axes[1], "time from the extended end t [ms]", "Δp [kPa] / lift [%]")
        return axes


def _check_drive(amplitude_m: float, frequency_hz: float) -> None:
    from suspension_lib.params import ParameterError

    if not (math.isfinite(amplitude_m) and amplitude_m > 0):
        raise ParameterError(f"amplitude: must be > 0 (got {amplitude_m!r})")
    if not (math.isfinite(frequency_hz) and frequency_hz > 0):
        raise ParameterError(f"frequency: must be > 0 (got {frequency_hz!r})")


def _drive(amplitude_m: float, frequency_hz: float, mean: float, n: int, cycles: int = 1):
    omega = 2.0 * math.pi * frequency_hz
    t = np.linspace(0.0, cycles / frequency_hz, cycles * n + 1)
    phase = omega * t
    return t, mean - amplitude_m * np.cos(phase), amplitude_m * omega * np.sin(phase)


def stroke_fork(
    p: ForkDamperParams,
    amplitude_m: float,
    frequency_hz: float,
    mean_position_m: float | None = None,
    points_per_cycle: int = 2000,
) -> RigResult:
    """Stroke the front fork (algebraic model, eqs. 2.4, 2.10, 2.18) over one cycle.

    Parameters
    ----------
    p : ForkDamperParams
    amplitude_m : float
        Half-stroke ``Z``, m.
    frequency_hz : float
        Drive frequency ``f``, Hz.
    mean_position_m : float, optional
        ``z_m``; ``p.rig_mean_position_m`` by default.
    points_per_cycle : int, optional
        Samples per cycle (rounded up to a multiple of 4).

    Examples
    --------
    >>> from suspension_lib.dampers import ForkDamperParams
    >>> from suspension_lib.dampers.rig import stroke_fork, thesis_half_stroke_m
    >>> r = stroke_fork(ForkDamperParams.load(), thesis_half_stroke_m(25.4), 3.0)
    >>> round(r.delta_force_N, 1)
    322.7
    """
    _check_drive(amplitude_m, frequency_hz)
    mean = p.rig_mean_position_m if mean_position_m is None else mean_position_m
    n = 4 * max(1, math.ceil(points_per_cycle / 4))
    t, z, zdot = _drive(amplitude_m, frequency_hz, mean, n)
    fk = fork_model.air_force(p, z)
    f = fork_model.damping_force(p, z, zdot) + fk
    return RigResult("fork", amplitude_m, frequency_hz, mean, t, z, zdot, f, fk)


def stroke_shock(
    p: ShockParams,
    amplitude_m: float,
    frequency_hz: float,
    mean_position_m: float | None = None,
    steps_per_cycle: int | None = None,
    max_step_s: float = DEFAULT_MAX_STEP_S,
    cycles: int = 1,
) -> RigResult:
    """Stroke the rear shock: valve dynamics integrated in time (:func:`.shock.simulate`).

    The run starts at the extended end, at rest with the valves seated, which is also where a
    steady cycle starts (the valves close before the end of compression and stay shut while
    extending), so one cycle is the steady one; ``cycles > 1`` repeats it to check.

    Parameters
    ----------
    p : ShockParams
    amplitude_m, frequency_hz : float
        Half-stroke ``Z`` (m) and frequency (Hz).
    mean_position_m : float, optional
        ``z_m``; ``p.rig_mean_position_m`` by default.
    steps_per_cycle : int, optional
        Time steps per cycle; by default enough for ``max_step_s`` and at least 2000.
    max_step_s : float, optional
        Largest step when ``steps_per_cycle`` is not given, s.
    cycles : int, optional
        Cycles to run; the last is returned.

    Examples
    --------
    >>> from suspension_lib.dampers import ShockParams
    >>> from suspension_lib.dampers.rig import stroke_shock, thesis_half_stroke_m
    >>> r = stroke_shock(ShockParams.load(), thesis_half_stroke_m(25.4), 5.0, max_step_s=1e-4)
    >>> round(r.delta_force_N, 1), sorted(r.extra)[:3]
    (2621.5, ['Q1', 'Q2', 'Q3'])
    """
    _check_drive(amplitude_m, frequency_hz)
    mean = p.rig_mean_position_m if mean_position_m is None else mean_position_m
    if steps_per_cycle is None:
        steps_per_cycle = min(
            MAX_STEPS_PER_CYCLE, max(2000, math.ceil(1.0 / (frequency_hz * max_step_s)))
        )
    n = 4 * max(1, math.ceil(steps_per_cycle / 4))
    t, z, zdot = _drive(amplitude_m, frequency_hz, mean, n, cycles)
    sim = shock_model.simulate(p, t, z, zdot)
    s = slice((cycles - 1) * n, cycles * n + 1)
    extra = {
        k: getattr(sim, k)[s]
        for k in ("dp", "u3", "u4", "v3", "v4", "Q1", "Q2", "Q3", "Q4", "Q_leak", "Q_piston")
    }
    return RigResult(
        "shock",
        amplitude_m,
        frequency_hz,
        mean,
        t[s] - t[s][0],
        z[s],
        zdot[s],
        sim.force[s],
        sim.gas_force[s],
        extra,
    )


def stroke(
    p: ForkDamperParams | ShockParams, amplitude_m: float, frequency_hz: float, **kwargs: Any
) -> RigResult:
    """Stroke either damper: :func:`stroke_fork` or :func:`stroke_shock` by the parameter type.

    Examples
    --------
    >>> from suspension_lib.dampers import ForkDamperParams
    >>> from suspension_lib.dampers.rig import stroke
    >>> stroke(ForkDamperParams.load(), 0.0127, 3.0).damper
    'fork'
    >>> stroke(None, 0.0127, 3.0)
    Traceback (most recent call last):
        ...
    TypeError: unknown damper parameters NoneType
    """
    if isinstance(p, ForkDamperParams):
        return stroke_fork(p, amplitude_m, frequency_hz, **kwargs)
    if isinstance(p, ShockParams):
        return stroke_shock(p, amplitude_m, frequency_hz, **kwargs)
    raise TypeError(f"unknown damper parameters {type(p).__name__}")


def delta_force(
    p: ForkDamperParams | ShockParams, amplitude_m: float, frequency_hz: float, **kwargs: Any
) -> float:
    """ΔF (N), the peak-to-peak force at mid-stroke, for half-stroke ``Z`` (m) and ``f`` (Hz).

    Examples
    --------
    >>> from suspension_lib.dampers import ForkDamperParams
    >>> from suspension_lib.dampers.rig import delta_force
    >>> round(delta_force(ForkDamperParams.load(), 0.0127, 3.0), 1)
    322.7
    """
    return stroke(p, amplitude_m, frequency_hz, **kwargs).delta_force_N
