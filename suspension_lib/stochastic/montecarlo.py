"""Monte Carlo check of chapter 7: the nonlinear model under a truly random base input.

The thesis could not simulate a random input; it replaced the spectrum by a sweep of
harmonics (SM50, :mod:`.truth`) and by equivalent linearizations (:mod:`.linearization`).
Here the same line spectrum is turned into random base accelerations, the nonlinear model
is integrated in the time domain, and the response spectra are estimated line by line.

Input: random-phase superposition (Shinozuka & Jan 1972)
    Each line ``i`` (mean square ``S_i`` at ``f_i``, band ``[f_i − Δ_i/2, f_i + Δ_i/2)``
    between the midpoints to its neighbours) is split into ``K`` sub-lines (``subdivisions``)
    of mean square ``S_i/K`` each, at the centres of ``K`` equal sub-bands, or with
    ``jitter`` at a uniformly random frequency inside its sub-band::

        ÿ(t) = Σ_ij a_ij cos(ω_ij t + φ_ij),   a_ij = √(2 S_i/K),   φ_ij ~ U(0, 2π),
        ẏ(t) = Σ_ij (a_ij/ω_ij) sin(ω_ij t + φ_ij).

    With ``K = 1`` and no jitter the input has exactly the line spectrum (every line at its
    frequency; the record is periodic with period 1/Δf) and the randomness is in the phases
    only: the linear response spectrum is then exactly ``|H_a(f_i)|² S_i`` for every seed, and
    a nonlinear response varies with the phases. With jitter the input is a non-periodic,
    asymptotically Gaussian process whose power is spread over each band; the expected
    linear response is the band average of ``|H|²`` (:func:`expected_linear_response`).
    The phases (and the jitter) come from a seeded :class:`numpy.random.Generator`; the
    seeds of the replications are spawned from one :class:`numpy.random.SeedSequence`, so
    the same seed gives the same result.

Model and integrator
    The base-excited model of :mod:`suspension_lib.model.forces` (``m ẍ = −F(z, ż, ẋ)``, the
    band-law frictions of the ``thesis`` stick model, no whole-run stick test: a random
    input has no single amplitude to test), integrated with the engine's compiled RK4 step
    (:func:`suspension_lib.model._engine._rk4`, the force kernels of
    :mod:`suspension_lib.model.forces`
    inlined) at a fixed step ``h``, the base motion evaluated at the stage times. The
    hydraulic-stop regime is taken at the start of each step (not event-located as in the
    harmonic engine; it is off in the ``stochastic`` set). The run starts with the mass
    moving with the base (``z = ż = 0``) and ``transient_s`` is discarded.

Estimator
    Hann-windowed periodogram (``scipy.signal.periodogram``, density scaling, mean
    removed) of the record of ``ẍ`` and of ``z``, integrated over each line's band: the
    mean square per line. The record length should be an integer number of periods
    ``1/Δf`` (the default 60 s is 120 periods of the 0.5 Hz grid): exact lines then fall on
    periodogram bins, and the Hann window keeps their power within ±1 bin, far inside the
    band. The power of ``ẍ`` outside every band (harmonics above the last line, the DC
    component) is reported as ``outside_fraction``. ``rms_displacement_m`` is the square
    root of the line's mean square of ``z``, as SM50's "rms displacement per line".

Uncertainty
    ``n_seeds`` independent replications; mean and a 95 % Student-t confidence interval
    of the mean for every line (and for the totals).
"""

from __future__ import annotations

import math
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numba import njit

from suspension_lib.model._cache import njit_cached
from suspension_lib.model._engine import MODE_THESIS, _accel, _rk4
from suspension_lib.model.forces import stop_engaged
from suspension_lib.params import ParameterError, SystemParams
from suspension_lib.stochastic.linearization import apply_case, case_name
from suspension_lib.stochastic.spectra import Spectrum

DEFAULT_STEP_S = 5e-4
"""Integration step, s (100 steps per period at 20 Hz; RK4 error ~1e-6 relative)."""
CONFIDENCE = 0.95
"""Level of the confidence intervals."""


# --- input ------------------------------------------------------------------------------


def band_edges_hz(frequencies_hz: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper band edge of each line: the midpoints to its neighbours.

    The first and last bands are symmetric about their line. A single line gets the band
    ``[f/2, 3f/2)``.

    Parameters
    ----------
    frequencies_hz : ndarray
        Line frequencies, strictly increasing, Hz.

    Returns
    -------
    lower, upper : ndarray
        Band edges, Hz (a band is ``[lower, upper)``).

    Examples
    --------
    >>> from suspension_lib.stochastic.montecarlo import band_edges_hz
    >>> band_edges_hz([1.0, 2.0, 4.0])
    (array([0.5, 1.5, 3. ]), array([1.5, 3. , 5. ]))
    >>> band_edges_hz([5.0])
    (array([2.5]), array([7.5]))
    """
    f = np.asarray(frequencies_hz, float)
    if f.size == 1:
        return f * 0.5, f * 1.5
    mid = 0.5 * (f[1:] + f[:-1])
    lower = np.concatenate([[f[0] - (mid[0] - f[0])], mid])
    upper = np.concatenate([mid, [f[-1] + (f[-1] - mid[-1])]])
    return lower, upper


@dataclass(frozen=True)
class RandomBase:
    """One realization of the random base motion (a sum of cosines).

    Attributes
    ----------
    acceleration_amplitudes_m_per_s2, omega_rad_per_s, phases_rad : ndarray
        ``a_ij``, ``ω_ij`` and ``φ_ij`` of every sub-line, flattened line by line.

    Examples
    --------
    >>> import numpy as np
    >>> from suspension_lib.stochastic import spectra
    >>> from suspension_lib.stochastic.montecarlo import random_base
    >>> two_lines = spectra.white(1.0, frequencies_hz=np.array([1.0, 2.0]))
    >>> base = random_base(two_lines, np.random.default_rng(0))
    >>> base.acceleration_amplitudes_m_per_s2.round(4), base.omega_rad_per_s.round(4)
    (array([1.4142, 1.4142]), array([ 6.2832, 12.5664]))
    >>> base.acceleration(np.array([0.0, 0.25])).round(4)
    array([-1.0975,  1.2476])
    """

    acceleration_amplitudes_m_per_s2: np.ndarray
    omega_rad_per_s: np.ndarray
    phases_rad: np.ndarray

    def acceleration(self, t_s: np.ndarray) -> np.ndarray:
        """Base acceleration ``ÿ(t)``, m/s² (for plots and checks; the integrator has its own)."""
        t = np.asarray(t_s, float)[..., None]
        return np.sum(
            self.acceleration_amplitudes_m_per_s2
            * np.cos(self.omega_rad_per_s * t + self.phases_rad),
            axis=-1,
        )


def random_base(
    spectrum: Spectrum,
    rng: np.random.Generator,
    subdivisions: int = 1,
    jitter: bool = False,
) -> RandomBase:
    """A random-phase realization of ``spectrum`` (see the module docstring).

    Parameters
    ----------
    spectrum : Spectrum
        Line spectrum, mean square per line.
    rng : numpy.random.Generator
        Source of the phases (and of the jitter).
    subdivisions : int
        Sub-lines per line ``K`` (≥ 1).
    jitter : bool
        Draw each sub-line's frequency uniformly in its sub-band (else its centre).

    Examples
    --------
    >>> import numpy as np
    >>> from suspension_lib.stochastic import spectra
    >>> from suspension_lib.stochastic.montecarlo import random_base
    >>> field = spectra.load("field")
    >>> base = random_base(field, np.random.default_rng(1), subdivisions=4, jitter=True)
    >>> base.phases_rad.size
    160
    >>> t = np.arange(0.0, 200.0, 0.01)
    >>> round(float(np.mean(base.acceleration(t) ** 2)), 2), round(field.total_ms_m2_per_s4, 2)
    (42.62, 42.65)
    """
    if subdivisions < 1:
        raise ParameterError(f"subdivisions: must be >= 1 (got {subdivisions})")
    lo, hi = band_edges_hz(spectrum.frequencies_hz)
    k = int(subdivisions)
    width = (hi - lo) / k
    offsets = rng.uniform(0.0, 1.0, (lo.size, k)) if jitter else np.full((lo.size, k), 0.5)
    if k == 1 and not jitter:
        f = spectrum.frequencies_hz[:, None].copy()
    else:
        f = lo[:, None] + width[:, None] * (np.arange(k)[None, :] + offsets)
    amp = np.repeat(np.sqrt(2.0 * spectrum.ms_acceleration_m2_per_s4 / k)[:, None], k, axis=1)
    phases = rng.uniform(0.0, 2.0 * math.pi, (lo.size, k))
    return RandomBase(amp.ravel(), 2.0 * math.pi * f.ravel(), phases.ravel())


# --- integrator -------------------------------------------------------------------------


@njit(inline="always")
def _base_motion(amp, omega, phase, t):
    """Base acceleration and velocity of the sum of cosines at time t."""
    ydd = 0.0
    yd = 0.0
    for i in range(amp.size):
        arg = omega[i] * t + phase[i]
        ydd += amp[i] * math.cos(arg)
        yd += amp[i] / omega[i] * math.sin(arg)
    return ydd, yd


@njit_cached()
def _base_table(amp, omega, phase, h, n):  # pragma: no cover - compiled
    """The base motion the integrator reads: ÿ and ẏ at t = 0, and at the middle and the end
    of each of n steps (row k: ÿ(t + h/2), ẏ(t + h/2), ÿ(t + h), ẏ(t + h), t = k h)."""
    tab = np.empty((n, 4))
    for k in range(n):
        t = k * h
        tab[k, 0], tab[k, 1] = _base_motion(amp, omega, phase, t + 0.5 * h)
        tab[k, 2], tab[k, 3] = _base_motion(amp, omega, phase, t + h)
    ydd0, yd0 = _base_motion(amp, omega, phase, 0.0)
    return ydd0, yd0, tab


@njit_cached()
def _integrate(p, ydd0, yd0, tab, h, n_skip, n_rec):  # pragma: no cover - compiled
    """RK4 from z = ż = 0 on the base motion ``tab`` of :func:`_base_table`; records ẍ and z
    at every step after ``n_skip`` steps."""
    xdd = np.empty(n_rec)
    zz = np.empty(n_rec)
    z = 0.0
    zd = 0.0
    stop = stop_engaged(p, z)
    mode = np.int64(MODE_THESIS)  # not the literal: the engine's compiled _rk4 and _accel
    a = _accel(p, mode, 0.0, stop, z, zd, ydd0, yd0)
    for n in range(n_skip + n_rec):
        if n >= n_skip:
            xdd[n - n_skip] = a + ydd0
            zz[n - n_skip] = z
        yddm, ydm, ydde, yde = tab[n, 0], tab[n, 1], tab[n, 2], tab[n, 3]
        z, zd, a = _rk4(p, mode, 0.0, stop, z, zd, a, h, yddm, ydm, ydde, yde)
        now = stop_engaged(p, z)
        if now != stop:
            stop = now
            a = _accel(p, mode, 0.0, stop, z, zd, ydde, yde)
        ydd0 = ydde
    return xdd, zz


#: Base-motion tables by their realization (issue #15). The sum of cosines of the base motion
#: is 93 % of a simulation, and it does not depend on the system: chapter 7 runs its four
#: nonlinearity cases on the same realizations, so each table is computed once and read by
#: the four. Keyed by the sub-lines' amplitudes, frequencies and phases, the step and the
#: number of steps; at most _BASE_TABLES_BYTES are kept (beyond, the cache starts afresh).
_BASE_TABLES: dict[tuple, tuple[float, float, np.ndarray]] = {}
_BASE_TABLES_BYTES = 256 * 2**20


def _base_motion_table(base: RandomBase, h: float, n: int) -> tuple[float, float, np.ndarray]:
    """:func:`_base_table` of ``base``, once per realization (:data:`_BASE_TABLES`)."""
    key = (*_realization_key(base), h, n)
    if key not in _BASE_TABLES:
        arrays = (base.acceleration_amplitudes_m_per_s2, base.omega_rad_per_s, base.phases_rad)
        table = _base_table(*(np.ascontiguousarray(a, dtype=float) for a in arrays), h, n)
        kept = sum(t[2].nbytes for t in _BASE_TABLES.values())
        if kept + table[2].nbytes > _BASE_TABLES_BYTES:
            _BASE_TABLES.clear()
        table[2].flags.writeable = False
        _BASE_TABLES[key] = table
    return _BASE_TABLES[key]


def simulate(
    params: SystemParams,
    base: RandomBase,
    duration_s: float,
    transient_s: float = 10.0,
    step_s: float = DEFAULT_STEP_S,
) -> tuple[np.ndarray, np.ndarray]:
    """Integrate the nonlinear model under a random base motion.

    Parameters
    ----------
    params : SystemParams
        The system (the nonlinearity case already applied).
    base : RandomBase
        The base motion (:func:`random_base`).
    duration_s, transient_s, step_s : float
        Recorded length, discarded start, and integration step, s.

    Returns
    -------
    xdd, z : ndarray
        Absolute acceleration ẍ (m/s²) and relative displacement z (m) at the steps of the
        record (sample interval ``step_s``).

    Examples
    --------
    >>> import numpy as np
    >>> from suspension_lib import params
    >>> from suspension_lib.stochastic import spectra
    >>> from suspension_lib.stochastic.montecarlo import random_base, simulate
    >>> base = random_base(spectra.load("field"), np.random.default_rng(0))
    >>> xdd, z = simulate(params.load("stochastic").system, base, duration_s=2.0, transient_s=1.0)
    >>> xdd.shape, round(float(np.mean(xdd ** 2)), 2), round(float(np.std(z)), 4)
    ((4000,), 7.9, 0.0433)
    """
    for name, v in (("duration_s", duration_s), ("step_s", step_s)):
        if not (math.isfinite(v) and v > 0.0):
            raise ParameterError(f"{name}: must be a finite number > 0 (got {v})")
    if not (math.isfinite(transient_s) and transient_s >= 0.0):
        raise ParameterError(f"transient_s: must be finite and >= 0 (got {transient_s})")
    n_rec = int(round(duration_s / step_s))
    n_skip = int(round(transient_s / step_s))
    ydd0, yd0, tab = _base_motion_table(base, float(step_s), n_skip + n_rec)
    return _integrate(params.as_array(), ydd0, yd0, tab, float(step_s), n_skip, n_rec)


# --- estimator --------------------------------------------------------------------------


def line_mean_squares(
    signal: np.ndarray, step_s: float, frequencies_hz: np.ndarray
) -> tuple[np.ndarray, float]:
    """Mean square of a record in each line's band (Hann periodogram, see module docstring).

    Parameters
    ----------
    signal : ndarray
        Uniformly sampled record.
    step_s : float
        Sample interval, s.
    frequencies_hz : ndarray
        Line frequencies; the bands are :func:`band_edges_hz`.

    Returns
    -------
    per_line : ndarray
        Mean square per line (units of the signal squared).
    outside_fraction : float
        Share of the (mean-removed) mean square outside every band.

    Examples
    --------
    >>> import numpy as np
    >>> from suspension_lib.stochastic.montecarlo import line_mean_squares
    >>> t = np.arange(0.0, 100.0, 0.01)
    >>> signal = 2.0 * np.cos(2 * np.pi * 3.0 * t)
    >>> per_line, outside = line_mean_squares(signal, 0.01, np.array([1.0, 3.0, 5.0]))
    >>> per_line.round(3), round(outside, 4)
    (array([0., 2., 0.]), 0.0)
    """
    from scipy.signal import periodogram

    f, psd = periodogram(
        np.asarray(signal, float),
        fs=1.0 / step_s,
        window="hann",
        detrend="constant",
        scaling="density",
    )
    df = f[1] - f[0]
    lo, hi = band_edges_hz(frequencies_hz)
    cumulative = np.concatenate([[0.0], np.cumsum(psd * df)])
    i_lo = np.searchsorted(f, lo, side="left")
    i_hi = np.searchsorted(f, hi, side="left")
    per_line = cumulative[i_hi] - cumulative[i_lo]
    total = cumulative[-1]
    outside = 1.0 - per_line.sum() / total if total > 0.0 else 0.0
    return per_line, float(outside)


def _ci(samples: np.ndarray, axis: int = 0) -> np.ndarray:
    from scipy.stats import t as student

    n = samples.shape[axis]
    if n < 2:
        return np.full(np.delete(samples.shape, axis), np.nan)
    q = student.ppf(0.5 + 0.5 * CONFIDENCE, n - 1)
    return q * samples.std(axis=axis, ddof=1) / math.sqrt(n)


# --- the Monte Carlo run ----------------------------------------------------------------


@dataclass(frozen=True)
class MonteCarloResult:
    """Response spectra estimated from random-input simulations, with uncertainty.

    The attributes ``frequencies_hz``, ``ms_acceleration`` and ``rms_displacement_m`` have
    the meaning of :class:`.truth.TrueResponse`'s, so the result can be given wherever a
    reference spectrum is (:func:`.errors.error_measures`, :func:`.errors.error_table`).

    Attributes
    ----------
    case, spectrum_name : str
        Nonlinearity case and input spectrum.
    is_reconstruction : bool
        Whether the input spectrum is the reconstructed field spectrum.
    frequencies_hz, input_ms_acceleration : ndarray
        Lines and their S_i, (m/s²)².
    input_ms_samples, ms_acceleration_samples : ndarray
        Per replication and line: mean square of the synthesized base acceleration and of
        ẍ in the band, (m/s²)², shape ``(n_seeds, n_lines)``.
    ms_displacement_samples : ndarray
        Per replication and line: mean square of z in the band, m².
    outside_fraction : ndarray
        Per replication: share of the ms of ẍ outside every band.
    seed : int
        Root seed; replication ``r`` uses ``SeedSequence(seed).spawn(n)[r]``.
    duration_s, transient_s, step_s : float
        Record, discarded transient, integration step.
    subdivisions : int
        Sub-lines per line.
    jitter : bool
        Random sub-line frequencies.
    seconds : float
        Wall time of the simulations.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.stochastic import spectra
    >>> from suspension_lib.stochastic.montecarlo import monte_carlo
    >>> mc = monte_carlo(params.load("stochastic").system, spectra.load("field"), n_seeds=2,
    ...                  duration_s=4.0, transient_s=1.0)
    >>> mc.n_seeds, mc.ms_acceleration.shape, mc.ms_acceleration_ci.shape, mc.label
    (2, (40,), (40,), 'Monte Carlo (2 seeds, all, field (reconstruction))')
    """

    case: str
    spectrum_name: str
    is_reconstruction: bool
    frequencies_hz: np.ndarray
    input_ms_acceleration: np.ndarray
    input_ms_samples: np.ndarray
    ms_acceleration_samples: np.ndarray
    ms_displacement_samples: np.ndarray
    outside_fraction: np.ndarray
    seed: int
    duration_s: float
    transient_s: float
    step_s: float
    subdivisions: int
    jitter: bool
    seconds: float

    @property
    def n_seeds(self) -> int:
        """Number of replications."""
        return int(self.ms_acceleration_samples.shape[0])

    @property
    def ms_acceleration(self) -> np.ndarray:
        """Mean over replications of the ms acceleration per line, (m/s²)²."""
        return self.ms_acceleration_samples.mean(axis=0)

    @property
    def ms_acceleration_ci(self) -> np.ndarray:
        """Half-width of the 95 % confidence interval of :attr:`ms_acceleration`."""
        return _ci(self.ms_acceleration_samples)

    @property
    def rms_displacement_m(self) -> np.ndarray:
        """Mean over replications of the rms relative displacement per line, m."""
        return np.sqrt(self.ms_displacement_samples).mean(axis=0)

    @property
    def rms_displacement_ci_m(self) -> np.ndarray:
        """Half-width of the 95 % confidence interval of :attr:`rms_displacement_m`, m."""
        return _ci(np.sqrt(self.ms_displacement_samples))

    @property
    def total_ms_acceleration(self) -> tuple[float, float]:
        """Mean and CI half-width of the in-band total ms acceleration, (m/s²)²."""
        s = self.ms_acceleration_samples.sum(axis=1)
        return float(s.mean()), float(_ci(s[:, None])[0])

    @property
    def total_ms_displacement(self) -> tuple[float, float]:
        """Mean and CI half-width of the in-band total ms relative displacement, m²."""
        s = self.ms_displacement_samples.sum(axis=1)
        return float(s.mean()), float(_ci(s[:, None])[0])

    @property
    def label(self) -> str:
        """``Monte Carlo (n seeds, case, spectrum)`` for legends."""
        spec = self.spectrum_name + (" (reconstruction)" if self.is_reconstruction else "")
        return f"Monte Carlo ({self.n_seeds} seeds, {self.case}, {spec})"

    def plot(self, axes: Any = None, **kwargs: Any) -> Any:
        """Mean ms acceleration and rms displacement per line with their 95 % intervals.

        Parameters
        ----------
        axes : pair of Axes, optional
            Where to draw (ms acceleration, rms displacement in mm); new ones if ``None``.
        **kwargs
            Passed to ``Axes.errorbar``.
        """
        from suspension_lib import plotting

        if axes is None:
            _, axes = plotting.figure(ncols=2)
        kwargs.setdefault("label", f"Monte Carlo, mean ± 95 % CI ({self.n_seeds} seeds)")
        kwargs.setdefault("color", "tab:red")
        f = self.frequencies_hz
        axes[0].errorbar(
            f, self.ms_acceleration, yerr=self.ms_acceleration_ci, fmt=".", capsize=2, **kwargs
        )
        axes[1].errorbar(
            f,
            self.rms_displacement_m * 1e3,
            yerr=self.rms_displacement_ci_m * 1e3,
            fmt=".",
            capsize=2,
            **kwargs,
        )
        return axes


def monte_carlo(
    params: SystemParams,
    spectrum: Spectrum,
    case: str | Sequence[float] = "all",
    n_seeds: int = 8,
    duration_s: float = 60.0,
    transient_s: float = 10.0,
    step_s: float = DEFAULT_STEP_S,
    subdivisions: int = 1,
    jitter: bool = False,
    seed: int = 0,
    progress: bool = False,
) -> MonteCarloResult:
    """Monte Carlo response spectra of the nonlinear model under random base motion.

    Parameters
    ----------
    params : SystemParams
        Parameter set before the switches (the ``stochastic`` set for chapter 7).
    spectrum : Spectrum
        Input line spectrum.
    case : str or triple
        Nonlinearity case (:func:`.linearization.apply_case`).
    n_seeds : int
        Replications (≥ 1; ≥ 2 for a confidence interval).
    duration_s, transient_s, step_s : float
        Record length, discarded start, integration step, s.
    subdivisions : int
        Sub-lines per line (see :func:`random_base`).
    jitter : bool
        Random sub-line frequencies.
    seed : int
        Root seed.
    progress : bool
        Show a progress bar over the replications (tqdm, on standard error, only when it is
        a terminal; never in the book).

    Returns
    -------
    MonteCarloResult

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.stochastic import spectra
    >>> from suspension_lib.stochastic.montecarlo import monte_carlo
    >>> mc = monte_carlo(params.load("stochastic").system, spectra.load("field"), n_seeds=2,
    ...                  duration_s=4.0, transient_s=1.0, seed=3)
    >>> mean, half_width = mc.total_ms_acceleration
    >>> round(mean, 2), round(half_width, 2)
    (6.46, 14.03)
    """
    if n_seeds < 1:
        raise ParameterError(f"n_seeds: must be >= 1 (got {n_seeds})")
    system = apply_case(params, case)
    f = spectrum.frequencies_hz
    children = np.random.SeedSequence(seed).spawn(n_seeds)
    acc = np.empty((n_seeds, f.size))
    disp = np.empty((n_seeds, f.size))
    inp = np.empty((n_seeds, f.size))
    outside = np.empty(n_seeds)
    start = time.perf_counter()
    bar = None
    if progress and sys.stderr.isatty():
        from tqdm import tqdm

        bar = tqdm(total=n_seeds, desc="Monte Carlo", unit="seed", file=sys.stderr)
    for r, child in enumerate(children):
        if bar is not None and r:
            bar.update(1)
        base = random_base(spectrum, np.random.default_rng(child), subdivisions, jitter)
        xdd, z = simulate(system, base, duration_s, transient_s, step_s)
        acc[r], outside[r] = line_mean_squares(xdd, step_s, f)
        disp[r], _ = line_mean_squares(z, step_s, f)
        inp[r] = _input_line_ms(base, f, transient_s, step_s, xdd.size)
    if bar is not None:
        bar.update(1)
        bar.close()
    seconds = time.perf_counter() - start
    return MonteCarloResult(
        case=case_name(case),
        spectrum_name=spectrum.name,
        is_reconstruction=spectrum.is_reconstruction,
        frequencies_hz=f.copy(),
        input_ms_acceleration=spectrum.ms_acceleration_m2_per_s4.copy(),
        input_ms_samples=inp,
        ms_acceleration_samples=acc,
        ms_displacement_samples=disp,
        outside_fraction=outside,
        seed=int(seed),
        duration_s=float(duration_s),
        transient_s=float(transient_s),
        step_s=float(step_s),
        subdivisions=int(subdivisions),
        jitter=bool(jitter),
        seconds=float(seconds),
    )


#: Line mean squares of the input records by realization and record (issue #15). The base
#: motion does not depend on the nonlinearity case, so the cases of a study (chapter 7 runs
#: each of them with the same seeds) share one synthesis and periodogram of each input record.
_INPUT_MS: dict[tuple, np.ndarray] = {}
_INPUT_MS_SIZE = 256


def _realization_key(base: RandomBase) -> tuple[bytes, bytes, bytes]:
    """A realization's identity for the caches: its sub-lines' amplitudes, frequencies and
    phases, as bytes."""
    return tuple(
        np.ascontiguousarray(a, dtype=float).tobytes()
        for a in (base.acceleration_amplitudes_m_per_s2, base.omega_rad_per_s, base.phases_rad)
    )


def _input_line_ms(
    base: RandomBase, frequencies_hz: np.ndarray, transient_s: float, step_s: float, n: int
) -> np.ndarray:
    """Line mean squares of the input record of ``base`` (n samples from the transient's end,
    in the bands of the lines ``frequencies_hz``), once per realization (:data:`_INPUT_MS`)."""
    key = (*_realization_key(base), frequencies_hz.tobytes(), float(transient_s), float(step_s), n)
    if key not in _INPUT_MS:
        if len(_INPUT_MS) >= _INPUT_MS_SIZE:
            _INPUT_MS.clear()
        t = transient_s + step_s * np.arange(n)
        ms, _ = line_mean_squares(_chunked_acceleration(base, t), step_s, frequencies_hz)
        ms.flags.writeable = False
        _INPUT_MS[key] = ms
    return _INPUT_MS[key]


def _chunked_acceleration(base: RandomBase, t: np.ndarray, chunk: int = 20000) -> np.ndarray:
    """:meth:`RandomBase.acceleration` in chunks (bounded memory)."""
    return np.concatenate([base.acceleration(t[i : i + chunk]) for i in range(0, t.size, chunk)])


# --- exact expectation for a linear system ----------------------------------------------


def expected_linear_response(
    mass_kg: float,
    damping_N_s_per_m: float,
    stiffness_N_per_m: float,
    spectrum: Spectrum,
    subdivisions: int = 1,
    jitter: bool = False,
    nodes: int = 48,
) -> tuple[np.ndarray, np.ndarray]:
    """Expected line mean squares of a linear oscillator under :func:`random_base` input.

    ``E[ms ẍ]_i = S_i · mean_j |H_a(f_ij)|²`` and ``E[ms z]_i = S_i · mean_j |H_r/ω²|²(f_ij)``
    over the sub-lines j, with ``|H_a|² = (k² + c²ω²)/D`` and ``|H_r/ω²|² = m²/D`` (eqs.
    7.1/7.2); with jitter each sub-band is averaged by Gauss-Legendre quadrature (``nodes``
    points), the expectation over the uniform sub-line frequency.

    Returns
    -------
    ms_acceleration : ndarray
        (m/s²)² per line.
    ms_displacement : ndarray
        m² per line.

    Examples
    --------
    >>> import numpy as np
    >>> from suspension_lib.stochastic import spectra
    >>> from suspension_lib.stochastic.linearization import linear_response
    >>> from suspension_lib.stochastic.montecarlo import expected_linear_response
    >>> white = spectra.white(1.0)
    >>> acc, disp2 = expected_linear_response(30.0, 300.0, 3000.0, white)
    >>> bool(np.allclose(acc, linear_response(30.0, 300.0, 3000.0, white)[0]))
    True
    >>> acc_j, _ = expected_linear_response(30.0, 300.0, 3000.0, white, subdivisions=4, jitter=True)
    >>> round(float(acc_j.sum()), 3), round(float(acc.sum()), 3)
    (9.241, 9.249)
    """
    lo, hi = band_edges_hz(spectrum.frequencies_hz)
    k = int(subdivisions)
    width = (hi - lo) / k
    if jitter:
        x, wq = np.polynomial.legendre.leggauss(nodes)
        u, weights = 0.5 * (x + 1.0), 0.5 * wq
    else:
        u, weights = np.array([0.5]), np.array([1.0])
    if k == 1 and not jitter:
        f = spectrum.frequencies_hz[:, None, None]
    else:
        f = lo[:, None, None] + width[:, None, None] * (np.arange(k)[None, :, None] + u)
    w = 2.0 * math.pi * f
    den = (stiffness_N_per_m - mass_kg * w**2) ** 2 + (damping_N_s_per_m * w) ** 2
    ha = (stiffness_N_per_m**2 + (damping_N_s_per_m * w) ** 2) / den
    hz = mass_kg**2 / den
    avg = lambda h: np.sum(h * weights, axis=-1).mean(axis=-1)  # noqa: E731
    s = spectrum.ms_acceleration_m2_per_s4
    return avg(ha) * s, avg(hz) * s


__all__ = [
    "CONFIDENCE",
    "DEFAULT_STEP_S",
    "MonteCarloResult",
    "RandomBase",
    "band_edges_hz",
    "expected_linear_response",
    "line_mean_squares",
    "monte_carlo",
    "random_base",
    "simulate",
]
