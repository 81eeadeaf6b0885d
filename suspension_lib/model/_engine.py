"""Compiled fixed-step RK4 integrator of the base-excited suspension system.

The physics (forces, stick rules) is in :mod:`suspension_lib.model.forces`; this module only
integrates it, vectorised over a grid of cases with ``numba.prange`` (one case per thread
iteration).

Equations integrated
--------------------
In the relative coordinate ``z = x - y`` with the base ``y(t) = Y sin ωt + v_b t``
(harmonic excitation, or a base moving at constant velocity ``v_b`` for the steps)::

    z̈ = -ÿ(t) - F(z, ż, ẋ)/m,       ẋ = ż + ẏ(t),       ẍ = z̈ + ÿ = -F/m.

Time stepping
-------------
Classical RK4 with a fixed step ``h`` (``T/steps_per_period`` for harmonic runs). The base
motion at the stage times is tabulated once per case (the stage times repeat every period).
The derivative at the end of a step is the first stage of the next one, so a step costs
four force evaluations. Inside a step the force law is kept in one *regime* (hydraulic stop
engaged or not; for the ``karnopp`` model: stuck, or slipping in a fixed direction), so the
right-hand side is smooth over every stage. Regime changes are *events* located inside the
step by the one event-location routine :func:`_bisection`: for a crossing of the state (ż
through 0, z through Z_c) it bisects the cubic Hermite interpolant of the step (end values
and derivatives); an RK4 sub-step of that length lands on it, and the step continues from
the event in the new regime. While stuck the motion is exact (``ż = 0``); the breakaway
time is found by the same bisection on the analytic holding force. The step responses use
it once more on the step length, for the end of the compression stroke and the corner
where ż enters the friction band.

The engine's state is the tuple ``(z, ż, z̈, stop, stuck, s)`` (``s`` the slip direction of
the ``karnopp`` model), the base motion over a step the tuple ``(ÿ0, ẏ0, ÿ_mid, ẏ_mid,
ÿ_end, ẏ_end)`` and the excitation the tuple ``(Y, ω, v_b)``.

Measurements
------------
Harmonic runs start from the listing's rest state (``x = ẋ = 0``) and are integrated period
by period. Steady state is declared when the state at the start of consecutive periods
agrees, ``max(|Δz|/Y, |Δż|/(Yω)) ≤ tolerance``, for ``consecutive`` periods in a row (and
at least ``min_periods``); after ``max_periods`` the run stops and reports
``converged = False``. The transmissibility is the thesis's velocity ratio
``max|ẋ|/(Yω)`` over the last period and the relative amplitude half the peak-to-peak ``z``,
both from the extrema of the per-step cubic Hermite interpolants (the true peak between
samples, not the largest sample). Only periods that can turn out to be the last one are
tracked.

Compilation
-----------
The entry points (:func:`harmonic_case`, :func:`harmonic_grid`, :func:`step_case`,
:func:`step_grid`) are cached on disk in a folder named after a digest of every source
compiled into them (this file, forces.py, the parameter key order of params/sets.py; see
:mod:`suspension_lib.model._cache`), so an edit of any of them recompiles and importing
never deletes or writes a file. The force kernels and the per-step advance are inlined at
the numba IR level into the hot loop of each entry point (``inline="always"``); an event
branch (a stick-slip change, a stop, the stroke's end) calls one separately compiled copy
instead, so that a large body is not compiled once per call site.
``benchmarks/bench_inline.py`` measures ``inline="never"`` against it, both variants in the
same run, each from an empty cache, medians of 15 repeats on 2 cores
(``benchmarks/results/inline.json``): inlined, the 16 × 40 optf TR surface takes 83 ms against
164 ms (ratio 2.0), the 26 velocity steps of optt 2.9 ms against 5.2 ms, the physical surface
120 ms against 250 ms, the physical steps 3.4 ms against 6.6 ms, with identical results; the
compilation of those four entry points takes 83 s inlined against 38 s. Inlining is kept: the
compilation is paid once per installation (the cache), the run time at every call.

A separately compiled function (``@njit`` without ``inline``, or an entry point) is called
from compiled code with run-time values only, never a literal ``True``, ``False`` or integer
constant: numba compiles one specialization per literal argument type
(``Literal[bool](True)``, ``Literal[bool](False)`` and ``bool`` are three compilations of
the same body). ``bool(True)`` and ``np.int64(MODE_THESIS)`` are typed ``bool`` and
``int64``; the arithmetic is the same (the results are bit-identical). From an empty cache
on 2 cores this took the two precompile processes of ``make test`` from 84–87 s and 62 s to
51–64 s and 41–48 s (two runs each); ``tests/test_engine_cache.py`` checks the call sites.
One literal is kept, where the specialization is worth its compilation: the stick model that
:func:`harmonic_grid` passes to its lanes (:func:`_harmonic_lanes`, one compiled copy per
model, whose inlined force kernel then has no branch for the other model).

Lanes
-----
:func:`harmonic_grid` advances :data:`LANES` cases of a thread together, one step each per
round, with the stages of their RK4 steps interleaved: one case's step is a chain of
dependent operations, and two chains keep the processor busier than one. A step with an event
is taken again, alone, by :func:`_advance`; the period bookkeeping is the one of
:func:`harmonic_case` (:func:`_period_begin`, :func:`_period_end`, :func:`_harmonic_result`).
Each case's result is the one :func:`harmonic_case` computes alone, to the bit
(``tests/test_engine_lanes.py``). The step responses (:func:`step_grid`, lanes
:func:`_step_lanes`) and the physical model's grids (:func:`physical_harmonic_grid`,
:func:`physical_step_grid`; :func:`_phys_harmonic_lanes`, :func:`_phys_step_lanes`) run in
lanes the same way, their bookkeeping shared with the one-case functions
(:func:`step_case`, :func:`physical_step_case`), which the recorded step responses still use
(one case per thread iteration); the physical harmonic runs have no one-case function (none
is recorded), a case alone in its lanes is the reference. Measured on 1 thread
(``benchmarks/results/lanes.txt``): 0.55 of the time of one case at a time on chapter 6's
frequency search, 0.65 on its time-domain search, 0.66 on chapter 8's physical time-domain
search, 0.88 on its physical frequency search (accelerated steady states: few periods per
case, many of them tracked). The step lanes take the stick model as a run-time value (one
compiled copy): with it as a literal (two) their stages ran at 0.59 of one case at a time instead
of 0.65, but the precompile of ``make test`` from an empty cache took 62 s instead of 53 s.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from suspension_lib.model._cache import INLINE, njit_cached
from suspension_lib.model.forces import (
    I_BAND,
    I_K,
    I_MASS,
    I_SEAL,
    I_ZC,
    I_ZMAX,
    Q_CT,
    Q_G,
    Q_KS,
    Q_KT,
    Q_MU,
    Q_TWO,
    air_exhaustion_travel,
    guide_friction,
    held_seal_force,
    non_friction_force,
    physical_non_friction_force,
    stop_engaged,
    suspension_force,
    thesis_whole_run_stuck,
    tyre_force,
    tyre_in_contact,
)

MODE_THESIS: int = 0
"""Engine code of the ``thesis`` stick model (band-law frictions, whole-run stick test)."""
MODE_KARNOPP: int = 1
"""Engine code of the ``karnopp`` stick model (event-located stick-slip of the seal)."""

#: Most events handled inside one step before the rest of the step is taken without
#: event handling (a safeguard; never reached in the tests).
MAX_EVENTS_PER_STEP: int = 8
#: Bisection iterations used to locate an event (2^-60 ≈ 9e-19 of the bracket: below the
#: resolution of a double, so the located time is as exact as the bracket allows).
BISECTION_ITERATIONS: int = 60
#: Leading coefficient of the derivative of a Hermite cubic below which the derivative is
#: treated as linear (avoids dividing by zero; any physical cubic is many orders larger, so
#: only an exactly quadratic or linear interpolant takes that branch).
CUBIC_DEGENERATE: float = 1e-300
#: An event closer to the start of a (sub-)step than this fraction of the step is the event
#: just handled, seen again through rounding (the bisection puts it within 2^-60 of the step,
#: ``t + u·h`` rounds at ~1e-16): it is not handled again, which would loop on zero-length
#: sub-steps. Well above the rounding, far below any physical event spacing.
EVENT_AT_START_FRACTION: float = 1e-14
#: Relative offset that puts z just below Z_c when the hydraulic stop disengages: a few
#: units in the last place of Z_c (ulp(1) ≈ 2.2e-16), so that ``z < Z_c`` holds exactly.
STOP_EXIT_OFFSET: float = 1e-15
#: Relative gap ``(z_ex − z)/z_ex`` below which a run approaching the air's exhaustion is
#: stopped: the sub-steps toward z_ex (each ending where an RK4 stage first reaches it) are
#: repeated, within the events allowed in one step, until the end of one is this close.
EXHAUSTION_GAP: float = 1e-9
#: Largest spectral radius of the secant estimate of the period map's Jacobian for which
#: the steady state is extrapolated (closer to 1 the extrapolation amplifies the error of the
#: estimate as 1/(1 − ρ)).
EXTRAPOLATION_MAX_RADIUS: float = 0.999
#: Largest extrapolated jump of the state, in units of Y (z) and Yω (ż); a larger one is not
#: taken (the map is far from affine there).
EXTRAPOLATION_MAX_JUMP: float = 100.0
#: |det [Δ0 Δ1]| below this fraction of |Δ0||Δ1|: the differences are parallel, the scalar
#: (Aitken) extrapolation is used.
EXTRAPOLATION_PARALLEL: float = 1e-6
#: With ``accelerate``, a case stops early, not converged, when this many secant estimates
#: in a row (one per period) predict that the period map will not contract to the tolerance
#: within the periods left: spectral radius ρ ≥ 1 (an undamped design: the forced period map
#: of a conservative system preserves area, det J = 1), or ``ln(tol/err)/ln ρ`` more periods
#: than ``max_periods`` allows. Such a case would reach ``max_periods`` unconverged anyway.
GIVE_UP_ESTIMATES: int = 8
#: What :func:`_extrapolation_update` tells a harmonic case to do after a period.
EXTRAPOLATE_NONE, EXTRAPOLATE_JUMP, EXTRAPOLATE_GIVE_UP = range(3)
#: Slack when counting the steps of a step response, ``ceil(t_max/h - slack)``: a t_max that
#: is a whole number of steps up to rounding (0.3/0.001 = 300.00000000000006) gives that
#: number, not one more.
STEP_COUNT_SLACK: float = 1e-9

#: Status of a run: integrated to its end.
STATUS_OK: int = 0
#: Status of a run: stopped where the air column is exhausted (z reaches
#: :func:`~suspension_lib.model.forces.air_exhaustion_travel`, ≈ V0/A).
STATUS_AIR_EXHAUSTED: int = 1
#: Status names, indexed by the status codes.
STATUS_NAMES: tuple[str, ...] = ("ok", "air_exhausted")

# Columns of the harmonic-grid output array.
(
    OUT_TR,
    OUT_REL_AMP,
    OUT_STUCK,
    OUT_PERIODS,
    OUT_CONVERGED,
    OUT_EVALS,
    OUT_MAX_Z,
    OUT_STATUS,
    OUT_EVENT_T,
) = range(9)
N_OUT: int = 9
# Rows of the harmonic trajectory record.
REC_T, REC_Z, REC_ZD, REC_XD, REC_XDD = range(5)
# Columns of the step output array.
(
    STEP_PEAK_FORCE,
    STEP_MAX_TRAVEL,
    STEP_T_END,
    STEP_ENDED,
    STEP_EVALS,
    STEP_SAMPLES,
    STEP_STATUS,
    STEP_EVENT_T,
) = range(8)
N_STEP_OUT: int = 8
# Rows of the step trajectory record.
SREC_T, SREC_Z, SREC_ZD, SREC_FORCE = range(4)


# --- building blocks ------------------------------------------------------------------------


@njit(inline=INLINE)
def _accel_inline(p, mode, s, stop, z, zd, ydd, yd):
    """Relative acceleration z̈ in the current regime (slipping or band law)."""
    xd = zd + yd
    if mode == MODE_THESIS:
        f = suspension_force(p, z, zd, xd, stop)
    else:
        f = non_friction_force(p, z, zd, stop) + p[I_SEAL] * s + guide_friction(p, xd)
    return -ydd - f / p[I_MASS]


@njit
def _accel(p, mode, s, stop, z, zd, ydd, yd):
    """:func:`_accel_inline` as a plain call (for the rare evaluations at events)."""
    return _accel_inline(p, mode, s, stop, z, zd, ydd, yd)


@njit(inline=INLINE)
def _rk4_stage_point(st, z, zd, h, kz, kv, sz, sv):
    """Where stage ``st`` (0-3) of a classical RK4 step of length h evaluates the force.

    ``kz, kv`` are the previous stage's slopes, ``sz, sv`` the weighted sums of the stages
    so far (1, 2, 2 ...); the last "stage" is the step's end, ``z + h/6 Σ``. Returns
    ``(z, ż)`` at the stage, the stage's base-motion sample being the step's middle for
    stages 0-1 and its end for stages 2-3.
    """
    if st < 3:
        c = 0.5 * h if st < 2 else h
        return z + c * kz, zd + c * kv
    return z + h / 6.0 * sz, zd + h / 6.0 * sv


@njit(inline=INLINE)
def _rk4_stage_accumulate(st, vv, acc, kz, kv, sz, sv):
    """The slopes and weighted sums after stage ``st`` (0-2) evaluated ``(ż, z̈) = (vv, acc)``."""
    w = 2.0 if st < 2 else 1.0
    return vv, acc, sz + w * vv, sv + w * acc


@njit
def _rk4_reach(p, mode, s, stop, z, zd, a0, h, ydd_m, yd_m, ydd_e, yd_e):
    """One classical RK4 step of length h (4 evaluations): z, ż and z̈ at its end, and the
    largest z at which a stage evaluated the force (the stages' reach, for the air's
    exhaustion).

    The stages run in a loop so that the force kernel is compiled (inlined) once; the lanes
    of :func:`harmonic_grid` take the same stages (:func:`_rk4_stage_point`,
    :func:`_rk4_stage_accumulate`) for several cases at once.
    """
    kz = zd
    kv = a0
    sz = zd
    sv = a0
    zz = z
    vv = zd
    acc = a0
    reach = z
    for st in range(4):
        zz, vv = _rk4_stage_point(st, z, zd, h, kz, kv, sz, sv)
        if zz > reach:
            reach = zz
        if st < 2:
            bydd = ydd_m
            byd = yd_m
        else:
            bydd = ydd_e
            byd = yd_e
        acc = _accel_inline(p, mode, s, stop, zz, vv, bydd, byd)
        if st < 3:
            kz, kv, sz, sv = _rk4_stage_accumulate(st, vv, acc, kz, kv, sz, sv)
    return zz, vv, acc, reach


@njit
def _rk4(p, mode, s, stop, z, zd, a0, h, ydd_m, yd_m, ydd_e, yd_e):
    """One classical RK4 step of length h; returns z, ż and z̈ at the end (4 evaluations)."""
    zz, vv, acc, _reach = _rk4_reach(p, mode, s, stop, z, zd, a0, h, ydd_m, yd_m, ydd_e, yd_e)
    return zz, vv, acc


@njit
def _base(amp, omega, vb, t):
    """Base acceleration ÿ and velocity ẏ at time t (y = Y sin ωt + v_b t)."""
    if amp == 0.0:
        return 0.0, vb
    sn = math.sin(omega * t)
    cs = math.cos(omega * t)
    return -amp * omega * omega * sn, amp * omega * cs + vb


@njit(inline=INLINE)
def _hermite_coefficients(y0, d0, y1, d1, h):
    """Coefficients c1, c2, c3 of the cubic Hermite interpolant ``y0 + u(c1 + u(c2 + u c3))``.

    The interpolant on [0, h] of the end values y0, y1 and derivatives d0, d1, in the
    fraction ``u`` of the step.
    """
    c1 = h * d0
    c2 = -3.0 * y0 - 2.0 * h * d0 + 3.0 * y1 - h * d1
    c3 = 2.0 * y0 + h * d0 - 2.0 * y1 + h * d1
    return c1, c2, c3


@njit
def _hermite(y0, d0, y1, d1, h, u):
    """Cubic Hermite interpolant on [0, h] at fraction u of the step."""
    c1, c2, c3 = _hermite_coefficients(y0, d0, y1, d1, h)
    return y0 + u * (c1 + u * (c2 + u * c3))


@njit
def _hermite_extrema(y0, d0, y1, d1, h):
    """Minimum and maximum over [0, h] of the cubic Hermite interpolant."""
    lo = min(y0, y1)
    hi = max(y0, y1)
    c1, c2, c3 = _hermite_coefficients(y0, d0, y1, d1, h)
    # Stationary points: c1 + 2 c2 u + 3 c3 u² = 0 with 0 < u < 1.
    qa = 3.0 * c3
    qb = 2.0 * c2
    if abs(qa) < CUBIC_DEGENERATE:
        if qb != 0.0:
            u = -c1 / qb
            if 0.0 < u < 1.0:
                v = y0 + u * (c1 + u * (c2 + u * c3))
                lo = min(lo, v)
                hi = max(hi, v)
        return lo, hi
    disc = qb * qb - 4.0 * qa * c1
    if disc < 0.0:
        return lo, hi
    sq = math.sqrt(disc)
    # Numerically stable roots of the quadratic.
    q = -0.5 * (qb + sq) if qb >= 0.0 else -0.5 * (qb - sq)
    for k in range(2):
        if k == 0:
            u = q / qa
        else:
            if q == 0.0:
                continue
            u = c1 / q
        if 0.0 < u < 1.0:
            v = y0 + u * (c1 + u * (c2 + u * c3))
            lo = min(lo, v)
            hi = max(hi, v)
    return lo, hi


# --- event location ---------------------------------------------------------------------------


def _bisection(inside):
    """The one event-location routine of the engine, compiled for the predicate ``inside``.

    Returns the compiled ``bisect(lo, hi, args)``: ``inside(x, args)`` is true before the
    event (at ``lo``) and false after it (at ``hi``); :data:`BISECTION_ITERATIONS` halvings
    keep that bracket, and ``bisect`` returns its right end, the first point known to be
    past the event (so the new regime applies from there on). The predicate is a closure
    constant of ``bisect`` (not a first-class function value, which numba could not cache).
    """

    @njit
    def bisect(lo, hi, args):
        for _ in range(BISECTION_ITERATIONS):
            mid = 0.5 * (lo + hi)
            if inside(mid, args):
                lo = mid
            else:
                hi = mid
        return hi

    return bisect


@njit
def _hermite_on_side(u, args):
    """Whether the Hermite interpolant ``args = (y0, d0, y1, d1, h, side)`` is on ``side``."""
    y0, d0, y1, d1, h, side = args
    return side * _hermite(y0, d0, y1, d1, h, u) > 0.0


_bisect_hermite = _bisection(_hermite_on_side)


@njit
def _hermite_root(y0, d0, y1, d1, h, side):
    """Fraction u in (0, 1] where the Hermite interpolant leaves the side ``side`` of 0.

    The start counts as on the side ``side``; the end is not (``side·y1 ≤ 0``).
    """
    return _bisect_hermite(0.0, 1.0, (y0, d0, y1, d1, h, side))


@njit
def _seal_holds(t, args):
    """Whether the seal holds the stuck mass at time t (``args = (p, z, stop, exc)``)."""
    p, z, stop, exc = args
    ydd, yd = _base(exc[0], exc[1], exc[2], t)
    return abs(held_seal_force(p, z, ydd, yd, stop)) <= p[I_SEAL]


_bisect_breakaway = _bisection(_seal_holds)


@njit
def _air_left(length, args):
    """Whether an RK4 step of ``length`` keeps every stage short of the air's exhaustion.

    ``args = (p, mode, s, stop, z, ż, z̈, t, exc, z_ex)``, the state at the step's start t.
    """
    p, mode, s, stop, z, zd, a, t, exc, zex = args
    bm_ydd, bm_yd = _base(exc[0], exc[1], exc[2], t + 0.5 * length)
    be_ydd, be_yd = _base(exc[0], exc[1], exc[2], t + length)
    reach = _rk4_reach(p, mode, s, stop, z, zd, a, length, bm_ydd, bm_yd, be_ydd, be_yd)[3]
    return reach < zex


_bisect_air = _bisection(_air_left)


# --- one step -----------------------------------------------------------------------------------


@njit
def _track(track, ext, z0, zd0, a0, z1, zd1, a1, yd0, ydd0, yd1, ydd1, h):
    """Update the running extrema of ẋ (ext[0], ext[1]) and z (ext[2], ext[3]) on a sub-step."""
    if not track:
        return
    lo, hi = _hermite_extrema(zd0 + yd0, a0 + ydd0, zd1 + yd1, a1 + ydd1, h)
    if lo < ext[0]:
        ext[0] = lo
    if hi > ext[1]:
        ext[1] = hi
    lo, hi = _hermite_extrema(z0, zd0, z1, zd1, h)
    if lo < ext[2]:
        ext[2] = lo
    if hi > ext[3]:
        ext[3] = hi


@njit(inline=INLINE)
def _slip_reversed(mode, s, zd1):
    """Whether a ``karnopp`` slip in direction s ended inside the step (ż reached 0)."""
    return mode == MODE_KARNOPP and s * zd1 <= 0.0


@njit(inline=INLINE)
def _stop_crossed(stop, zc, z1):
    """Whether z crossed Z_c inside the step, into or out of the hydraulic stop (eq. 2.47)."""
    return (not stop and z1 >= zc) or (stop and z1 < zc)


@njit(inline=INLINE)
def _advance_inline(p, mode, exc, t0, h, state, base, ext, track):
    """Advance the state over one step [t0, t0 + h], handling the events inside it.

    ``exc = (Y, ω, v_b)`` is the excitation, ``state = (z, ż, z̈, stop, stuck, s)`` the
    state at t0 and ``base = (ÿ0, ẏ0, ÿ_mid, ẏ_mid, ÿ_end, ẏ_end)`` the base acceleration
    and velocity at the start, middle and end of the step. ``ext`` holds the running
    extrema (see :func:`_track`) and, in ext[4], the largest |ẍ| at an event (the right
    limit after a regime change); the extrema are only updated when ``track`` is true.

    Air exhaustion: when a stage of the step would evaluate the force at or past
    ``z_ex`` (:func:`~suspension_lib.model.forces.air_exhaustion_travel`), the longest step
    whose stages stay short of it is located by :func:`_bisection` on the step length, the
    step ends there (its other events still handled) and its end time is written into
    ext[5]; the caller stops the run. The floored volume of the kernel is never integrated
    through (only within the bisection's 2^-60 of the step).

    Returns the state at t0 + h, the force evaluations used, and whether any part of the
    step slipped.
    """
    amp, omega, vb = exc
    z, zd, a, stop, stuck, s = state
    ydd0, yd0, ydd_m, yd_m, ydd_e, yd_e = base
    t = t0
    t_end = t0 + h
    evals = 0
    slipped = not stuck
    full = True
    zc = p[I_ZC]
    fs_max = p[I_SEAL]
    b_ydd0 = ydd0
    b_yd0 = yd0
    zex = air_exhaustion_travel(p)
    exhausted = False  # the current sub-step ends at the air's exhaustion
    approached = False  # ... or some earlier one of this step did
    t_ex = -np.inf  # start of the sub-step already shortened to the exhaustion
    for it in range(MAX_EVENTS_PER_STEP + 1):
        hs = t_end - t
        if hs <= 0.0:
            break
        if full:
            bm_ydd, bm_yd, be_ydd, be_yd = ydd_m, yd_m, ydd_e, yd_e
        else:
            bm_ydd, bm_yd = _base(amp, omega, vb, t + 0.5 * hs)
            be_ydd, be_yd = ydd_e, yd_e
        if stuck:
            # Exact motion with the base: ż = 0, z fixed. Does the seal still hold at the end?
            if abs(held_seal_force(p, z, be_ydd, be_yd, stop)) <= fs_max:
                _track(track, ext, z, 0.0, 0.0, z, 0.0, 0.0, b_yd0, b_ydd0, be_yd, be_ydd, hs)
                if exhausted:
                    ext[5] = t_end
                return (z, 0.0, 0.0, stop, True, s), evals, slipped
            # Breakaway inside the step: where the analytic holding force exceeds F_coul1.
            te = _bisect_breakaway(t, t_end, (p, z, stop, exc))
            eydd, eyd = _base(amp, omega, vb, te)
            _track(track, ext, z, 0.0, 0.0, z, 0.0, 0.0, b_yd0, b_ydd0, eyd, eydd, te - t)
            fs = held_seal_force(p, z, eydd, eyd, stop)
            s = 1.0 if fs > 0.0 else -1.0
            stuck = False
            slipped = True
            zd = 0.0
            a = _accel(p, mode, s, stop, z, 0.0, eydd, eyd)
            evals += 1
            t = te
            b_ydd0, b_yd0 = eydd, eyd
            full = False
            continue
        z1, zd1, a1, reach = _rk4_reach(
            p, mode, s, stop, z, zd, a, hs, bm_ydd, bm_yd, be_ydd, be_yd
        )
        evals += 4
        if reach >= zex and t != t_ex:
            # The air column would be used up inside this sub-step: end the step there.
            length = _bisect_air(0.0, hs, (p, mode, s, stop, z, zd, a, t, exc, zex))
            evals += 4 * BISECTION_ITERATIONS
            t_ex = t
            t_end = t + length
            ydd_e, yd_e = _base(amp, omega, vb, t_end)
            exhausted = True
            approached = True
            full = False
            continue
        kind = 0
        u = 1.0
        if _slip_reversed(mode, s, zd1):
            kind = 1
            u = _hermite_root(zd, a, zd1, a1, hs, s)
        if _stop_crossed(stop, zc, z1):
            side = -1.0 if not stop else 1.0
            uz = _hermite_root(z - zc, zd, z1 - zc, zd1, hs, side)
            if kind == 0 or uz < u:
                kind = 2
                u = uz
        if kind == 0 or u * hs <= EVENT_AT_START_FRACTION * h:
            if kind == 1:
                # Immediate return to ż = 0 after a breakaway: hold again.
                stuck = True
                zd1 = 0.0
                a1 = 0.0
            _track(track, ext, z, zd, a, z1, zd1, a1, b_yd0, b_ydd0, be_yd, be_ydd, hs)
            if exhausted:
                if not stuck and zex - z1 > EXHAUSTION_GAP * zex and it + 2 <= MAX_EVENTS_PER_STEP:
                    # The stages reached z_ex, the step's end not yet: go on toward the event
                    # from there (the gap shrinks at every such sub-step).
                    z, zd, a = z1, zd1, a1
                    t = t_end
                    b_ydd0, b_yd0 = be_ydd, be_yd
                    t_end = t0 + h
                    ydd_e, yd_e = base[4], base[5]
                    exhausted = False
                    full = False
                    continue
                ext[5] = t_end
            return (z1, zd1, a1, stop, stuck, s), evals, slipped
        # An event at t + u·hs: land on it with an RK4 sub-step of that length.
        te = t + u * hs
        eydd, eyd = _base(amp, omega, vb, te)
        mydd, myd = _base(amp, omega, vb, t + 0.5 * u * hs)
        ze, zde, ae = _rk4(p, mode, s, stop, z, zd, a, u * hs, mydd, myd, eydd, eyd)
        evals += 4
        if kind == 1:
            zde = 0.0
        _track(track, ext, z, zd, a, ze, zde, ae, b_yd0, b_ydd0, eyd, eydd, u * hs)
        z, zd = ze, zde
        if kind == 1:
            fs = held_seal_force(p, z, eydd, eyd, stop)
            if abs(fs) <= fs_max:
                stuck = True
                a = 0.0
            else:
                s = 1.0 if fs > 0.0 else -1.0
                a = _accel(p, mode, s, stop, z, zd, eydd, eyd)
                evals += 1
        else:
            stop = not stop
            # Put z on the regime's side of Z_c (the bisection leaves it within 2^-60 h).
            if stop and z < zc:
                z = zc
            elif not stop and z >= zc:
                z = zc - STOP_EXIT_OFFSET * max(1.0, abs(zc))
            a = _accel(p, mode, s, stop, z, zd, eydd, eyd)
            evals += 1
        xdd = abs(a + eydd)
        if xdd > ext[4]:
            ext[4] = xdd
        t = te
        b_ydd0, b_yd0 = eydd, eyd
        full = False
    # Safeguard: too many events in one step; take the rest without event handling.
    if approached:
        # ... but never past the air's exhaustion: stop where the step has got to.
        ext[5] = t
        return (z, zd, a, stop, stuck, s), evals, slipped
    hs = t_end - t
    if hs > 0.0:
        if stuck:
            return (z, 0.0, 0.0, stop, True, s), evals, slipped
        bm_ydd, bm_yd = _base(amp, omega, vb, t + 0.5 * hs)
        z1, zd1, a1 = _rk4(p, mode, s, stop, z, zd, a, hs, bm_ydd, bm_yd, ydd_e, yd_e)
        evals += 4
        _track(track, ext, z, zd, a, z1, zd1, a1, b_yd0, b_ydd0, yd_e, ydd_e, hs)
        return (z1, zd1, a1, stop, stuck, s), evals, slipped
    return (z, zd, a, stop, stuck, s), evals, slipped


@njit
def _advance(p, mode, exc, t0, h, state, base, ext, track):
    """:func:`_advance_inline` as a plain call (the step responses: one compiled copy)."""
    return _advance_inline(p, mode, exc, t0, h, state, base, ext, track)


# --- harmonic excitation ----------------------------------------------------------------------


@njit
def _period_map_fixed_point(hz, hv):
    """Fixed point of the period map extrapolated from four consecutive period starts.

    ``hz``, ``hv``: z/Y and ż/(Yω) at the starts of four consecutive periods, x0 … x3. The
    map is taken as affine near its fixed point x*, ``x_{k+1} − x* = J (x_k − x*)``, with
    J the secant estimate from the three differences, ``[Δ1 Δ2] = J [Δ0 Δ1]`` (a 2 × 2
    minimal-polynomial extrapolation, exact for a linear system); then
    ``x* = x3 + (I − J)^{-1} J Δ2``. When Δ0 and Δ1 are parallel (one real mode left) the
    scalar ratio λ = Δ1·Δ2/Δ1·Δ1 gives ``x* = x3 + λ/(1 − λ) Δ2`` (Aitken's Δ²).

    Returns (ok, z*/Y, ż*/(Yω), ρ); ``ok`` is false when the estimate is not contracting
    (spectral radius ρ of J ≥ :data:`EXTRAPOLATION_MAX_RADIUS`) or the jump exceeds
    :data:`EXTRAPOLATION_MAX_JUMP` (both in units of Y and Yω); ρ is ``inf`` when the
    differences vanish (no estimate).
    """
    a0 = hz[1] - hz[0]
    b0 = hv[1] - hv[0]
    a1 = hz[2] - hz[1]
    b1 = hv[2] - hv[1]
    a2 = hz[3] - hz[2]
    b2 = hv[3] - hv[2]
    det = a0 * b1 - a1 * b0
    n0 = math.hypot(a0, b0)
    n1 = math.hypot(a1, b1)
    if abs(det) > EXTRAPOLATION_PARALLEL * n0 * n1:
        # J = [Δ1 Δ2] [Δ0 Δ1]^-1
        i00 = b1 / det
        i01 = -a1 / det
        i10 = -b0 / det
        i11 = a0 / det
        j00 = a1 * i00 + a2 * i10
        j01 = a1 * i01 + a2 * i11
        j10 = b1 * i00 + b2 * i10
        j11 = b1 * i01 + b2 * i11
        tr = j00 + j11
        dt = j00 * j11 - j01 * j10
        # Spectral radius of J from its characteristic polynomial λ² − tr λ + dt.
        disc = tr * tr - 4.0 * dt
        if disc >= 0.0:
            sq = math.sqrt(disc)
            rho = max(abs(0.5 * (tr + sq)), abs(0.5 * (tr - sq)))
        else:
            rho = math.sqrt(abs(dt))
        if rho >= EXTRAPOLATION_MAX_RADIUS:
            return False, 0.0, 0.0, rho
        # y = J Δ2, then solve (I − J) w = y.
        y0 = j00 * a2 + j01 * b2
        y1 = j10 * a2 + j11 * b2
        m00 = 1.0 - j00
        m01 = -j01
        m10 = -j10
        m11 = 1.0 - j11
        dm = m00 * m11 - m01 * m10
        w0 = (m11 * y0 - m01 * y1) / dm
        w1 = (m00 * y1 - m10 * y0) / dm
    else:
        if n1 == 0.0:
            return False, 0.0, 0.0, np.inf
        lam = (a1 * a2 + b1 * b2) / (n1 * n1)
        rho = abs(lam)
        if rho >= EXTRAPOLATION_MAX_RADIUS:
            return False, 0.0, 0.0, rho
        w0 = lam / (1.0 - lam) * a2
        w1 = lam / (1.0 - lam) * b2
    if not (math.hypot(w0, w1) <= EXTRAPOLATION_MAX_JUMP):
        return False, 0.0, 0.0, rho
    return True, hz[3] + w0, hv[3] + w1, rho


@njit
def _periods_to_contract(rho, err, tolerance):
    """Periods a map contracting at rate ρ needs to bring the change ``err`` below
    ``tolerance``, ``ln(tol/err)/ln ρ`` (``inf`` for ρ ≥ 1 or no estimate)."""
    if not rho < 1.0 or err <= tolerance:
        return np.inf if not rho < 1.0 else 0.0
    if rho <= 0.0:
        return 1.0
    return math.log(tolerance / err) / math.log(rho)


@njit(inline=INLINE)
def _extrapolation_update(hz, hv, nh, hopeless, count, err, tolerance, left, z0, v0, z1, v1):
    """The bookkeeping of ``accelerate`` after a period that slipped throughout (both cases).

    ``hz``, ``hv`` hold the last ``nh`` period starts (z/Y, ż/(Yω)); the period went from
    (z0, v0) to (z1, v1), scaled alike, with change ``err`` and ``count`` periods in a row
    within ``tolerance``; ``left`` periods remain. With four starts and no period within the
    tolerance yet, the period map's fixed point is estimated (:func:`_period_map_fixed_point`);
    ``hopeless`` counts the estimates in a row that predict no convergence within ``left``
    periods (:func:`_periods_to_contract`).

    Returns (action, z*/Y, ż*/(Yω), nh, hopeless): :data:`EXTRAPOLATE_JUMP` to the fixed point,
    :data:`EXTRAPOLATE_GIVE_UP` after :data:`GIVE_UP_ESTIMATES` hopeless estimates, or
    :data:`EXTRAPOLATE_NONE` (the oldest start dropped when the estimate was not taken).
    """
    if nh == 0:
        hz[0] = z0
        hv[0] = v0
        nh = 1
    hz[nh] = z1
    hv[nh] = v1
    nh += 1
    if nh < 4:
        return EXTRAPOLATE_NONE, 0.0, 0.0, nh, hopeless
    ok = False
    zs = 0.0
    vs = 0.0
    if count == 0:
        ok, zs, vs, rho = _period_map_fixed_point(hz, hv)
        if not ok and _periods_to_contract(rho, err, tolerance) > left:
            hopeless += 1
        else:
            hopeless = 0
    else:
        hopeless = 0
    if hopeless >= GIVE_UP_ESTIMATES:
        return EXTRAPOLATE_GIVE_UP, 0.0, 0.0, nh, hopeless
    if ok:
        return EXTRAPOLATE_JUMP, zs, vs, 0, hopeless
    for j in range(3):
        hz[j] = hz[j + 1]
        hv[j] = hv[j + 1]
    return EXTRAPOLATE_NONE, 0.0, 0.0, 3, hopeless


#: Cases one thread of :func:`harmonic_grid` advances together, step by step (its *lanes*).
#: A case's RK4 step is one chain of dependent operations (each stage's force needs the one
#: before), so one case at a time leaves most of the processor idle (~100 ns a step here);
#: the stages of two independent cases interleave in its pipeline. ``benchmarks/bench_lanes.py``
#: (``benchmarks/results/lanes.txt``): 2 lanes take 0.57 of the time of one case at a time
#: (about 58 against 101 ns a step, one thread), on the chapter 6 search's cases and on the
#: optf surface. On 16 cases that all run long, 2 to 8 lanes all took 57-62 ns a step; on the
#: search (few cases run long in each call) 3 and 4 lanes took 1.4 and 1.2 times as long as 2.
#: Each lanes function writes its stage loop out, on its own 1-D per-lane arrays: one shared
#: helper on (4, LANES) work arrays (tried 2026-12-24) made the lanes no faster than one case
#: at a time (ratio 0.90 on the search instead of 0.55), the stage values kept in memory.
LANES: int = 2

#: What :func:`_period_end` tells a harmonic case to do after a period.
PERIOD_GO_ON, PERIOD_CONVERGED, PERIOD_GIVE_UP = range(3)


@njit(inline=INLINE)
def _harmonic_tables(amp, omega, steps, tab_ydd, tab_yd):
    """Base acceleration and velocity at the stage times j·h/2 of one period (they repeat
    every period), into ``tab_ydd``, ``tab_yd`` (length ``2·steps + 1``)."""
    for j in range(2 * steps + 1):
        ph = math.pi * j / steps
        tab_ydd[j] = -amp * omega * omega * math.sin(ph)
        tab_yd[j] = amp * omega * math.cos(ph)


@njit(inline=INLINE)
def _harmonic_start(p, mode, ydd0, yd0):
    """OPTF's initial state: the mass at rest (x = ẋ = 0) while the base starts moving
    with ``(ÿ, ẏ)(0) = (ydd0, yd0)``; one force evaluation."""
    z = 0.0
    zd = -yd0
    stop = stop_engaged(p, z)
    s = -1.0
    a = _accel(p, mode, s, stop, z, zd, ydd0, yd0)
    return (z, zd, a, stop, False, s)


@njit(inline=INLINE)
def _period_begin(ext, k, count, hopeless, consecutive, min_periods, max_periods):
    """Reset the period's extrema in ``ext``; whether period k needs them tracked (only a
    period that can turn out to be the last one does)."""
    ext[0] = np.inf
    ext[1] = -np.inf
    ext[2] = np.inf
    ext[3] = -np.inf
    ext[4] = 0.0
    return (
        (count + 1 >= consecutive and k + 1 >= min_periods)
        or k == max_periods - 1
        or hopeless >= GIVE_UP_ESTIMATES - 1
    )


@njit(inline=INLINE)
def _period_end(
    p, mode, amp, vscale, tolerance, consecutive, min_periods, max_periods, accelerate,
    done, count, nh, hopeless, hz, hv, z_start, zd_start, stuck_start, state, ydd0, yd0,
):  # fmt: skip
    """The steady-state rule after ``done`` periods, and ``accelerate``'s jump.

    The period went from ``(z_start, zd_start, stuck_start)`` to ``state``; ``count``
    periods in a row met the tolerance before it. Returns (action, count, nh, hopeless,
    state, evaluations): :data:`PERIOD_CONVERGED`, :data:`PERIOD_GIVE_UP` (``accelerate``
    predicts no convergence) or :data:`PERIOD_GO_ON`, with the state the next period starts
    from (moved to the extrapolated fixed point when ``accelerate`` jumps; ``(ÿ, ẏ)`` at a
    period's start ``(ydd0, yd0)``).
    """
    z, zd, a, stop, stuck, s = state
    err = max(abs(z - z_start) / amp, abs(zd - zd_start) / vscale)
    if stuck != stuck_start:
        err = np.inf
    if err <= tolerance:
        count += 1
    else:
        count = 0
    if count >= consecutive and done >= min_periods:
        return PERIOD_CONVERGED, count, nh, hopeless, state, 0
    if accelerate:
        if stuck or stuck_start or not math.isfinite(err):
            nh = 0
            hopeless = 0
        else:
            action, zs, vs, nh, hopeless = _extrapolation_update(
                hz, hv, nh, hopeless, count, err, tolerance, max_periods - done,
                z_start / amp, zd_start / vscale, z / amp, zd / vscale,
            )  # fmt: skip
            if action == EXTRAPOLATE_GIVE_UP:
                return PERIOD_GIVE_UP, count, nh, hopeless, state, 0
            if action == EXTRAPOLATE_JUMP:
                z = zs * amp
                zd = vs * vscale
                stop = stop_engaged(p, z)
                if mode == MODE_KARNOPP:
                    s = 1.0 if zd > 0.0 else -1.0
                a = _accel(p, mode, s, stop, z, zd, ydd0, yd0)
                return PERIOD_GO_ON, count, nh, hopeless, (z, zd, a, stop, stuck, s), 1
    return PERIOD_GO_ON, count, nh, hopeless, state, 0


@njit(inline=INLINE)
def _harmonic_result(ext, vscale, amp, tolerance, slipped_any, done, converged, evals):
    """The outputs of a run that completed ``done`` periods (see :func:`harmonic_case`)."""
    tr = max(abs(ext[0]), abs(ext[1])) / vscale
    rel = 0.5 * (ext[3] - ext[2])
    zabs = max(abs(ext[2]), abs(ext[3]))
    # Stuck: no slip in the last period, or a slip smaller than the tolerance (the karnopp
    # model approaches the edge of its stick region asymptotically, with ever smaller slips).
    stuck_out = (not slipped_any) or (ext[3] - ext[2]) <= tolerance * amp
    return tr, rel, stuck_out, done, converged, evals, zabs, STATUS_OK, np.nan


@njit_cached()
def harmonic_case(
    p,
    amp,
    freq,
    mode,
    steps,
    tolerance,
    min_periods,
    max_periods,
    consecutive,
    record,
    rec,
    accelerate=False,
):
    """Steady-state response of one case to ``y = Y sin(2π f t)``.

    Parameters
    ----------
    p : ndarray
        Parameter vector (SYSTEM_KEYS order, SI).
    amp, freq : float
        Base amplitude Y (m) and frequency f (Hz).
    mode : int
        :data:`MODE_THESIS` or :data:`MODE_KARNOPP`.
    steps : int
        RK4 steps per period.
    tolerance : float
        Steady-state tolerance on ``max(|Δz|/Y, |Δż|/(Yω))`` between period starts.
    min_periods, max_periods, consecutive : int
        At least ``min_periods`` periods; at most ``max_periods``; ``consecutive`` periods in a
        row within the tolerance.
    record : bool
        Whether to write the last period's samples into ``rec`` (shape (5, steps + 1): t, z,
        ż, ẋ, ẍ).
    accelerate : bool
        Opt-in acceleration of the steady state: while the period-to-period change is above
        the tolerance and the last four period starts slipped in one regime, the state
        jumps to the fixed point of the period map extrapolated from them
        (:func:`_period_map_fixed_point`), then the periods go on under the same
        steady-state rule (the result is still a trajectory that met it). A case whose
        estimates predict, :data:`GIVE_UP_ESTIMATES` periods in a row, that it cannot
        meet the rule within ``max_periods`` (:func:`_periods_to_contract`; an undamped
        design) stops there, not converged, with that period's values, as it would have
        ended at ``max_periods``. Off: the listing's period-by-period settling, bit for
        bit.

    Returns
    -------
    tuple
        (TR, relative amplitude (m), stuck, periods, converged, evaluations, max |z| (m),
        status, event time (s)). A run that exhausts the air column (status
        :data:`STATUS_AIR_EXHAUSTED`) stops at that event: TR and the relative amplitude
        are NaN (no period was completed after it), ``converged`` is false, max |z| is the z
        of the event and the event time its time (NaN for a run with status
        :data:`STATUS_OK`).
    """
    omega = 2.0 * math.pi * freq
    if mode == MODE_THESIS and thesis_whole_run_stuck(p, amp, freq):
        # The listing's rule: x = y for the whole run (TR = 1, z = 0).
        if record:
            for i in range(steps + 1):
                t = i / (steps * freq)
                ydd, yd = _base(amp, omega, 0.0, t)
                rec[REC_T, i] = t
                rec[REC_Z, i] = 0.0
                rec[REC_ZD, i] = 0.0
                rec[REC_XD, i] = yd
                rec[REC_XDD, i] = ydd
        return 1.0, 0.0, True, 0, True, 0, 0.0, STATUS_OK, np.nan
    period = 1.0 / freq
    h = period / steps
    tab_ydd = np.empty(2 * steps + 1)
    tab_yd = np.empty(2 * steps + 1)
    _harmonic_tables(amp, omega, steps, tab_ydd, tab_yd)
    state = _harmonic_start(p, mode, tab_ydd[0], tab_yd[0])
    z, zd, a, stop, stuck, s = state
    exc = (amp, omega, 0.0)
    evals = 1
    ext = np.empty(6)
    ext[5] = -1.0  # the time of an air exhaustion (set by _advance_inline)
    hz = np.empty(4)  # period starts for the extrapolation, z/Y and ż/(Yω)
    hv = np.empty(4)
    nh = 0
    hopeless = 0  # consecutive estimates that predict no convergence within max_periods
    count = 0
    converged = False
    done = 0
    slipped_any = True
    vscale = amp * omega
    for k in range(max_periods):
        z_start = z
        zd_start = zd
        stuck_start = stuck
        slipped_any = False
        t0 = k * period
        track = _period_begin(ext, k, count, hopeless, consecutive, min_periods, max_periods)
        for i in range(steps):
            if record:
                rec[REC_T, i] = t0 + i * h
                rec[REC_Z, i] = z
                rec[REC_ZD, i] = zd
                rec[REC_XD, i] = zd + tab_yd[2 * i]
                rec[REC_XDD, i] = a + tab_ydd[2 * i]
            base = (
                tab_ydd[2 * i],
                tab_yd[2 * i],
                tab_ydd[2 * i + 1],
                tab_yd[2 * i + 1],
                tab_ydd[2 * i + 2],
                tab_yd[2 * i + 2],
            )
            state, ev, sl = _advance_inline(p, mode, exc, t0 + i * h, h, state, base, ext, track)
            z, zd, a, stop, stuck, s = state
            evals += ev
            if sl:
                slipped_any = True
            if ext[5] >= 0.0:
                break
        if ext[5] >= 0.0:
            # The air column is exhausted: the run stops at the event, no steady state.
            return np.nan, np.nan, False, k + 1, False, evals, abs(z), STATUS_AIR_EXHAUSTED, ext[5]
        if record:
            rec[REC_T, steps] = t0 + period
            rec[REC_Z, steps] = z
            rec[REC_ZD, steps] = zd
            rec[REC_XD, steps] = zd + tab_yd[2 * steps]
            rec[REC_XDD, steps] = a + tab_ydd[2 * steps]
        done = k + 1
        action, count, nh, hopeless, state, ev = _period_end(
            p, mode, amp, vscale, tolerance, consecutive, min_periods, max_periods, accelerate,
            done, count, nh, hopeless, hz, hv, z_start, zd_start, stuck_start, state,
            tab_ydd[0], tab_yd[0],
        )  # fmt: skip
        z, zd, a, stop, stuck, s = state
        evals += ev
        if action == PERIOD_CONVERGED:
            converged = True
            break
        if action == PERIOD_GIVE_UP:
            break
    return _harmonic_result(ext, vscale, amp, tolerance, slipped_any, done, converged, evals)


@njit(inline=INLINE)
def _write_harmonic(out, c, result):
    """Row c of :func:`harmonic_grid`'s output from a :func:`harmonic_case` result tuple."""
    tr, rel, stuck, periods, conv, evals, zabs, status, t_ev = result
    out[c, OUT_TR] = tr
    out[c, OUT_REL_AMP] = rel
    out[c, OUT_STUCK] = 1.0 if stuck else 0.0
    out[c, OUT_PERIODS] = periods
    out[c, OUT_CONVERGED] = 1.0 if conv else 0.0
    out[c, OUT_EVALS] = evals
    out[c, OUT_MAX_Z] = zabs
    out[c, OUT_STATUS] = status
    out[c, OUT_EVENT_T] = t_ev


@njit
def _harmonic_lanes(
    params, amps, freqs, mode, steps, tolerance, min_periods, max_periods, consecutive,
    accelerate, first, stride, out,
):  # fmt: skip
    """The cases ``first, first + stride, …`` of :func:`harmonic_grid`, :data:`LANES` at a
    time, each to the bit as :func:`harmonic_case` computes it alone.

    Every lane holds one case's run, at its own period and step. A round advances every
    lane by one step: the RK4 stages of the lanes that slip are taken together, stage by
    stage (:func:`_rk4_stage_point`, :func:`_rk4_stage_accumulate`: the operations of
    :func:`_rk4_reach`, in its order), so that their dependency chains overlap. A lane whose
    step holds an event (stuck, a slip reversal, the stop's edge, a stage reaching the air's
    exhaustion) takes the step again with :func:`_advance`, which handles it from the same
    start (its first RK4 step is the one just taken). After its last step a lane's period
    ends as in :func:`harmonic_case` (:func:`_period_end`); a finished case writes its row
    of ``out`` and the lane takes the next case.
    """
    # The mode as a run-time value for the separately compiled functions (a literal would
    # compile them once more); the inlined force kernels of the stages see the literal.
    run_mode = np.int64(mode)
    n = amps.shape[0]
    width = 2 * steps + 1
    tab_ydd = np.empty((LANES, width))
    tab_yd = np.empty((LANES, width))
    ext = np.empty((LANES, 6))
    hz = np.empty((LANES, 4))
    hv = np.empty((LANES, 4))
    case = np.full(LANES, -1, dtype=np.int64)
    need = np.ones(LANES, dtype=np.bool_)
    # Per lane (one column each): the state (z, ż, z̈, stop, stuck, s), the excitation, the
    # period's start and the counters of harmonic_case; then this round's RK4 step.
    lz, lzd, la, ls, lamp, lomega, lperiod, lh, lzex, lzc, z_start, zd_start = np.zeros((12, LANES))
    lstop, lstuck, stuck_start, track, slipped_any, plain = np.zeros((6, LANES), dtype=np.bool_)
    period_k, step_i, count, nh, hopeless, evals = np.zeros((6, LANES), dtype=np.int64)
    hs, kz, kv, sz, sv, z1, zd1, a1, reach = np.zeros((9, LANES))
    nxt = first
    while True:
        # A lane that needs a case takes the next one that is not stuck for the whole run
        # (those are written at once), and starts it as harmonic_case does.
        busy = False
        for ln in range(LANES):
            if need[ln]:
                need[ln] = False
                case[ln] = -1
                while nxt < n:
                    c = nxt
                    nxt += stride
                    p = params[c]
                    amp = amps[c]
                    freq = freqs[c]
                    if mode == MODE_THESIS and thesis_whole_run_stuck(p, amp, freq):
                        result = (1.0, 0.0, True, 0, True, 0, 0.0, STATUS_OK, np.nan)
                        _write_harmonic(out, c, result)
                        continue
                    omega = 2.0 * math.pi * freq
                    period = 1.0 / freq
                    case[ln] = c
                    lamp[ln] = amp
                    lomega[ln] = omega
                    lperiod[ln] = period
                    lh[ln] = period / steps
                    lzex[ln] = air_exhaustion_travel(p)
                    lzc[ln] = p[I_ZC]
                    _harmonic_tables(amp, omega, steps, tab_ydd[ln], tab_yd[ln])
                    state = _harmonic_start(p, run_mode, tab_ydd[ln, 0], tab_yd[ln, 0])
                    lz[ln], lzd[ln], la[ln], lstop[ln], lstuck[ln], ls[ln] = state
                    evals[ln] = 1
                    ext[ln, 5] = -1.0
                    nh[ln] = 0
                    hopeless[ln] = 0
                    count[ln] = 0
                    period_k[ln] = 0
                    step_i[ln] = 0
                    z_start[ln] = lz[ln]
                    zd_start[ln] = lzd[ln]
                    stuck_start[ln] = lstuck[ln]
                    slipped_any[ln] = False
                    track[ln] = _period_begin(
                        ext[ln], 0, 0, 0, consecutive, min_periods, max_periods
                    )
                    break
            if case[ln] >= 0:
                busy = True
        if not busy:
            return
        # The step of every slipping lane, the stages of all lanes together.
        for ln in range(LANES):
            plain[ln] = False
            if case[ln] < 0 or lstuck[ln]:
                continue
            t = period_k[ln] * lperiod[ln] + step_i[ln] * lh[ln]
            hs[ln] = (t + lh[ln]) - t
            if hs[ln] > 0.0:
                plain[ln] = True
                kz[ln] = lzd[ln]
                kv[ln] = la[ln]
                sz[ln] = lzd[ln]
                sv[ln] = la[ln]
                reach[ln] = lz[ln]
        for st in range(4):
            for ln in range(LANES):
                if not plain[ln]:
                    continue
                zz, vv = _rk4_stage_point(
                    st, lz[ln], lzd[ln], hs[ln], kz[ln], kv[ln], sz[ln], sv[ln]
                )
                if zz > reach[ln]:
                    reach[ln] = zz
                j = 2 * step_i[ln] + (1 if st < 2 else 2)
                acc = _accel_inline(
                    params[case[ln]], mode, ls[ln], lstop[ln], zz, vv, tab_ydd[ln, j], tab_yd[ln, j]
                )
                if st < 3:
                    kz[ln], kv[ln], sz[ln], sv[ln] = _rk4_stage_accumulate(
                        st, vv, acc, kz[ln], kv[ln], sz[ln], sv[ln]
                    )
                else:
                    z1[ln] = zz
                    zd1[ln] = vv
                    a1[ln] = acc
        # Each lane's step: the plain one taken, or the step again with its events.
        for ln in range(LANES):
            c = case[ln]
            if c < 0:
                continue
            i = step_i[ln]
            j = 2 * i
            if (
                plain[ln]
                and reach[ln] < lzex[ln]
                and not _slip_reversed(mode, ls[ln], zd1[ln])
                and not _stop_crossed(lstop[ln], lzc[ln], z1[ln])
            ):
                if track[ln]:
                    _track(
                        track[ln], ext[ln], lz[ln], lzd[ln], la[ln], z1[ln], zd1[ln], a1[ln],
                        tab_yd[ln, j], tab_ydd[ln, j], tab_yd[ln, j + 2], tab_ydd[ln, j + 2],
                        hs[ln],
                    )  # fmt: skip
                lz[ln] = z1[ln]
                lzd[ln] = zd1[ln]
                la[ln] = a1[ln]
                evals[ln] += 4
                slipped_any[ln] = True
            else:
                base = (
                    tab_ydd[ln, j],
                    tab_yd[ln, j],
                    tab_ydd[ln, j + 1],
                    tab_yd[ln, j + 1],
                    tab_ydd[ln, j + 2],
                    tab_yd[ln, j + 2],
                )
                state = (lz[ln], lzd[ln], la[ln], lstop[ln], lstuck[ln], ls[ln])
                state, ev, sl = _advance(
                    params[c], run_mode, (lamp[ln], lomega[ln], 0.0),
                    period_k[ln] * lperiod[ln] + i * lh[ln], lh[ln], state, base, ext[ln],
                    track[ln],
                )  # fmt: skip
                lz[ln], lzd[ln], la[ln], lstop[ln], lstuck[ln], ls[ln] = state
                evals[ln] += ev
                if sl:
                    slipped_any[ln] = True
                if ext[ln, 5] >= 0.0:
                    # The air column is exhausted: the run stops at the event.
                    result = (
                        np.nan, np.nan, False, period_k[ln] + 1, False, evals[ln], abs(lz[ln]),
                        STATUS_AIR_EXHAUSTED, ext[ln, 5],
                    )  # fmt: skip
                    _write_harmonic(out, c, result)
                    need[ln] = True
                    continue
            step_i[ln] = i + 1
            if i + 1 < steps:
                continue
            done = period_k[ln] + 1
            amp = lamp[ln]
            vscale = amp * lomega[ln]
            state = (lz[ln], lzd[ln], la[ln], lstop[ln], lstuck[ln], ls[ln])
            action, count[ln], nh[ln], hopeless[ln], state, ev = _period_end(
                params[c], run_mode, amp, vscale, tolerance, consecutive, min_periods, max_periods,
                accelerate, done, count[ln], nh[ln], hopeless[ln], hz[ln], hv[ln],
                z_start[ln], zd_start[ln], stuck_start[ln], state, tab_ydd[ln, 0], tab_yd[ln, 0],
            )  # fmt: skip
            lz[ln], lzd[ln], la[ln], lstop[ln], lstuck[ln], ls[ln] = state
            evals[ln] += ev
            if action != PERIOD_GO_ON or done == max_periods:
                result = _harmonic_result(
                    ext[ln], vscale, amp, tolerance, slipped_any[ln], done,
                    action == PERIOD_CONVERGED, evals[ln],
                )  # fmt: skip
                _write_harmonic(out, c, result)
                need[ln] = True
                continue
            period_k[ln] = done
            step_i[ln] = 0
            z_start[ln] = lz[ln]
            zd_start[ln] = lzd[ln]
            stuck_start[ln] = lstuck[ln]
            slipped_any[ln] = False
            track[ln] = _period_begin(
                ext[ln], done, count[ln], hopeless[ln], consecutive, min_periods, max_periods
            )


@njit_cached(parallel=True)
def harmonic_grid(
    params,
    amps,
    freqs,
    mode,
    steps,
    tolerance,
    min_periods,
    max_periods,
    consecutive,
    accelerate,
    threads,
):
    """Steady-state responses of many cases in parallel.

    Each of ``threads`` threads (``numba.get_num_threads()``, which compiled code cannot
    call without losing the on-disk cache) takes every ``threads``-th case (so each gets a
    similar mix of cheap, stuck or fast-settling, and expensive cases) and runs them
    :data:`LANES` at a time (:func:`_harmonic_lanes`); each case's result is the one
    :func:`harmonic_case` gives alone, to the bit.

    Parameters
    ----------
    params : ndarray, shape (n, N_KEYS)
        One parameter vector per case.
    amps, freqs : ndarray, shape (n,)
        Base amplitude Y (m) and frequency (Hz) of each case.
    mode, steps, tolerance, min_periods, max_periods, consecutive, accelerate
        As :func:`harmonic_case`.
    threads : int
        Threads to share the cases (at least 1).

    Returns
    -------
    ndarray, shape (n, N_OUT)
        Columns ``OUT_TR`` … ``OUT_EVENT_T`` (booleans as 0/1).
    """
    n = amps.shape[0]
    out = np.empty((n, N_OUT))
    threads = min(threads, n)
    # The thread's first case and the stride as int64 (the parfor's index is unsigned, and
    # numba types uint64 + int64 as float64).
    for g in prange(threads):
        # The stick model as a literal: one compiled copy of the lanes per model (its force
        # kernel without the other model's branch: 1.7x faster stages).
        if mode == MODE_THESIS:
            _harmonic_lanes(
                params, amps, freqs, MODE_THESIS, steps, tolerance, min_periods, max_periods,
                consecutive, accelerate, np.int64(g), np.int64(threads), out,
            )  # fmt: skip
        else:
            _harmonic_lanes(
                params, amps, freqs, MODE_KARNOPP, steps, tolerance, min_periods, max_periods,
                consecutive, accelerate, np.int64(g), np.int64(threads), out,
            )  # fmt: skip
    return out


# --- steps --------------------------------------------------------------------------------------


@njit
def _initial_regime(p, mode, z, zd, vb):
    """Regime at t = 0 for a step: stuck (karnopp, ż = 0 and the seal holds), else slipping."""
    stop = stop_engaged(p, z)
    if mode == MODE_KARNOPP and zd == 0.0:
        fs = held_seal_force(p, z, 0.0, vb, stop)
        if abs(fs) <= p[I_SEAL]:
            return stop, True, 1.0
        return stop, False, (1.0 if fs > 0.0 else -1.0)
    return stop, False, (1.0 if zd >= 0.0 else -1.0)


@njit
def _initial_state(p, mode, z0, zd0, vb):
    """The state ``(z, ż, z̈, stop, stuck, s)`` at t = 0 of a step response."""
    stop, stuck, s = _initial_regime(p, mode, z0, zd0, vb)
    if stuck:
        return (z0, 0.0, 0.0, stop, stuck, s)
    return (z0, zd0, _accel(p, mode, s, stop, z0, zd0, 0.0, vb), stop, stuck, s)


@njit
def _still_above(length, args):
    """Whether ż is still above ``level`` after advancing the step by ``length``.

    ``args = (p, mode, exc, t, state, base, ext, track, level, counter)``; the force
    evaluations are added to ``counter[0]``.
    """
    p, mode, exc, t, state, base, ext, track, level, counter = args
    end, ev, _sl = _advance(p, mode, exc, t, length, state, base, ext, track)
    counter[0] += ev
    return end[1] > level


_bisect_step_length = _bisection(_still_above)


@njit
def _velocity_crossing(p, mode, exc, t, h, state, base, ext, track, level, counter):
    """Where ż falls through ``level`` inside the step [t, t + h] from ``state``.

    Bisection (:func:`_bisection`) on the length of the step, then one advance over the
    located length. Returns that length and the state there; the force evaluations are
    added to ``counter[0]``.
    """
    args = (p, mode, exc, t, state, base, ext, track, level, counter)
    length = _bisect_step_length(0.0, h, args)
    end, ev, _sl = _advance(p, mode, exc, t, length, state, base, ext, track)
    counter[0] += ev
    return length, end


@njit(inline=INLINE)
def _record_sample(record, rec, ns, t, z, zd, force):
    """Write sample ``ns`` of a step response (t, z, ż, F) when recording."""
    if record:
        rec[SREC_T, ns] = t
        rec[SREC_Z, ns] = z
        rec[SREC_ZD, ns] = zd
        rec[SREC_FORCE, ns] = force


@njit
def _sampled_peak(fhist, evhist, nf):
    """Largest sampled |m ẍ|, refined by a parabola through the three samples around it.

    The refinement applies to a smooth interior maximum only: not at the ends and not when
    an event or the band corner lies in the steps on either side (``evhist``).
    """
    peak = 0.0
    j = 0
    for k in range(nf):
        if fhist[k] > peak:
            peak = fhist[k]
            j = k
    if 0 < j < nf - 1 and not evhist[j] and not evhist[j + 1]:
        f0, f1, f2 = fhist[j - 1], fhist[j], fhist[j + 1]
        den = f0 - 2.0 * f1 + f2
        if den < 0.0:
            peak = max(peak, f1 - 0.125 * (f2 - f0) ** 2 / den)
    return peak


@njit(inline=INLINE)
def _stroke_step(
    p, mode, run_mode, exc, base, t, h, start, state, ext, counter, fhist, evhist, nf, peak_extra
):
    """Phases 1 and 2 of :func:`step_case` after a step [t, t + h] of the compression stroke
    from ``start`` to ``state`` (``ext[4]``: the largest |ẍ| at its events).

    Phase 1, the stroke goes on: the force peaks of the step are collected (the sample at
    its end into ``fhist``, ``evhist``; the events' right limits and the band corner into
    ``peak_extra``). Phase 2, the stroke ends inside the step: its end is located. ``mode``
    is the stick model of the branches (a literal in :func:`_step_lanes`), ``run_mode`` the
    same as a run-time value for the separately compiled event location.

    Returns (ended, nf, peak_extra, length, end): whether the stroke ended in the step, the
    samples and extra peak so far, and where it ended (the step's length to it and the
    state there).
    """
    mass = p[I_MASS]
    band = p[I_BAND]
    if ext[4] > 0.0:
        peak_extra = max(peak_extra, mass * ext[4])
    kink = False
    if mode == MODE_THESIS and start[1] > band and state[1] <= band:
        # ż enters the friction band: the force has a corner (a local maximum while the
        # friction falls off) between the samples. Locate it like the stroke end.
        kink = True
        _len, corner = _velocity_crossing(
            p, run_mode, exc, t, h, start, base, ext, bool(False), band, counter
        )
        peak_extra = max(peak_extra, abs(mass * corner[2]))
    if state[1] > 0.0:
        fhist[nf] = abs(mass * state[2])
        evhist[nf] = ext[4] > 0.0 or kink
        return False, nf + 1, peak_extra, h, state
    length, end = _velocity_crossing(
        p, run_mode, exc, t, h, start, base, ext, bool(False), 0.0, counter
    )
    return True, nf, max(peak_extra, abs(mass * end[2])), length, end


@njit(inline=INLINE)
def _stroke_result(fhist, evhist, nf, peak_extra, in_stroke, status, z0, zmax):
    """Phase 3 of :func:`step_case`: the stroke's peak force (N) and largest travel (m)."""
    peak = _sampled_peak(fhist, evhist, nf)
    if not in_stroke and status == STATUS_OK:
        zmax = z0
    return max(peak, peak_extra), zmax


@njit_cached()
def step_case(p, mode, z0, zd0, vb, h, t_max, stop_at_stroke_end, record, rec):
    """Free response after a step: z(0) = z0, ż(0) = ż0, base at constant velocity v_b.

    The first compression stroke (path 0-1-2 of Fig. 4.5) ends where ż falls from > 0 to 0;
    it is located by bisection on the step length. The peak transmitted force is
    ``max |m ẍ|`` over the samples of that stroke, including t = 0 (as OPTT's AM) and the
    right limits at regime changes and the corner where ż enters the friction band (the
    force peaks there as the band-law friction falls off; located by bisection), refined by a
    parabola through the three samples around a smooth interior maximum.

    Parameters
    ----------
    p : ndarray
        Parameter vector.
    mode : int
        Stick model code.
    z0, zd0, vb : float
        Initial relative displacement (m) and velocity (m/s); base velocity (m/s).
    h, t_max : float
        Step (s) and the longest time integrated (s).
    stop_at_stroke_end : bool
        Stop at the end of the first compression stroke (else integrate to ``t_max``).
    record : bool
        Write the samples into ``rec`` (shape (4, m) with m ≥ ceil(t_max/h) + 2: t, z, ż, the
        suspension force F = -m ẍ (N)).

    Returns
    -------
    tuple
        (peak force N, max travel m, stroke-end time s, stroke ended, evaluations, samples,
        status, event time s). A run that exhausts the air column stops there (status
        :data:`STATUS_AIR_EXHAUSTED`, its last sample the event): the travel is the z of the
        event, the peak force that of the samples before it, the event time its time (NaN
        with :data:`STATUS_OK`).
    """
    mass = p[I_MASS]
    exc = (0.0, 0.0, vb)
    base = (0.0, vb, 0.0, vb, 0.0, vb)  # the base velocity is constant
    state = _initial_state(p, mode, z0, zd0, vb)
    evals = 1  # force evaluations: the initial state, then the steps
    counter = np.zeros(1, dtype=np.int64)  # ... and the bisections of the event locations
    ext = np.zeros(6)
    status = STATUS_OK
    t_event = np.nan
    nmax = int(math.ceil(t_max / h - STEP_COUNT_SLACK))
    # |m ẍ| at the samples of the stroke, and whether an event lies in the step before each.
    fhist = np.empty(nmax + 1)
    evhist = np.zeros(nmax + 1, dtype=np.bool_)
    fhist[0] = abs(mass * state[2])
    nf = 1
    peak_extra = 0.0
    ended = False
    in_stroke = zd0 > 0.0
    zmax = z0
    t_end = 0.0
    ns = 0
    for i in range(nmax):
        t = i * h
        _record_sample(record, rec, ns, t, state[0], state[1], -mass * state[2])
        ns += 1
        start = state
        ext[4] = 0.0
        ext[5] = -1.0
        # The extrema of the steps are not tracked: the stroke's travel is z at its end.
        state, ev, _sl = _advance(p, mode, exc, t, h, start, base, ext, bool(False))
        evals += ev
        if ext[5] >= 0.0:
            # The air column is exhausted: stop the run at the event.
            status = STATUS_AIR_EXHAUSTED
            t_event = ext[5]
            zmax = state[0]
            _record_sample(record, rec, ns, t_event, state[0], state[1], -mass * state[2])
            ns += 1
            break
        if not in_stroke or ended:
            continue
        ended, nf, peak_extra, length, end = _stroke_step(
            p, mode, mode, exc, base, t, h, start, state, ext, counter, fhist, evhist, nf,
            peak_extra,
        )  # fmt: skip
        if not ended:
            continue
        zmax = end[0]
        t_end = t + length
        if stop_at_stroke_end:
            _record_sample(record, rec, ns, t_end, end[0], 0.0, -mass * end[2])
            ns += 1
            break
    if not (ended and stop_at_stroke_end) and status == STATUS_OK:
        _record_sample(record, rec, ns, nmax * h, state[0], state[1], -mass * state[2])
        ns += 1
    peak, zmax = _stroke_result(fhist, evhist, nf, peak_extra, in_stroke, status, z0, zmax)
    return peak, zmax, t_end, ended, evals + counter[0], ns, status, t_event


@njit(inline=INLINE)
def _write_step(out, c, result):
    """Row c of :func:`step_grid`'s output from a :func:`step_case` result tuple."""
    pk, zm, te, ended, evals, ns, status, t_ev = result
    out[c, STEP_PEAK_FORCE] = pk
    out[c, STEP_MAX_TRAVEL] = zm
    out[c, STEP_T_END] = te
    out[c, STEP_ENDED] = 1.0 if ended else 0.0
    out[c, STEP_EVALS] = evals
    out[c, STEP_SAMPLES] = ns
    out[c, STEP_STATUS] = status
    out[c, STEP_EVENT_T] = t_ev


@njit
def _step_lanes(params, mode, z0s, zd0s, vb, h, t_max, stop_at_stroke_end, first, stride, out):
    """The cases ``first, first + stride, …`` of :func:`step_grid` (not recorded),
    :data:`LANES` at a time, each to the bit as :func:`step_case` computes it alone.

    As :func:`_harmonic_lanes`: a round advances every lane by one step, the RK4 stages of
    the slipping lanes taken together (:func:`_rk4_stage_point`,
    :func:`_rk4_stage_accumulate`); a lane whose step holds an event takes it again with
    :func:`_advance`. The stroke's bookkeeping after the step is :func:`step_case`'s
    (:func:`_stroke_step`, :func:`_stroke_result`); a finished case writes its row of
    ``out`` and the lane takes the next case.
    """
    run_mode = np.int64(mode)
    n = z0s.shape[0]
    nmax = int(math.ceil(t_max / h - STEP_COUNT_SLACK))
    exc = (0.0, 0.0, vb)
    base = (0.0, vb, 0.0, vb, 0.0, vb)
    fhist = np.empty((LANES, nmax + 1))
    evhist = np.zeros((LANES, nmax + 1), dtype=np.bool_)
    ext = np.zeros((LANES, 6))
    counter = np.zeros((LANES, 1), dtype=np.int64)
    case = np.full(LANES, -1, dtype=np.int64)
    need = np.ones(LANES, dtype=np.bool_)
    # Per lane (one column each): the state (z, ż, z̈, stop, stuck, s) and step_case's
    # variables of the stroke; then this round's RK4 step.
    lz, lzd, la, ls, lzex, lzc, peak_extra, zmax, t_end, t_event = np.zeros((10, LANES))
    lstop, lstuck, in_stroke, ended, plain = np.zeros((5, LANES), dtype=np.bool_)
    step_i, nf, ns, evals, status = np.zeros((5, LANES), dtype=np.int64)
    hs, kz, kv, sz, sv, z1, zd1, a1, reach = np.zeros((9, LANES))
    nxt = first
    while True:
        busy = False
        for ln in range(LANES):
            if need[ln]:
                need[ln] = False
                case[ln] = -1
                if nxt < n:
                    c = nxt
                    nxt += stride
                    p = params[c]
                    case[ln] = c
                    state = _initial_state(p, run_mode, z0s[c], zd0s[c], vb)
                    lz[ln], lzd[ln], la[ln], lstop[ln], lstuck[ln], ls[ln] = state
                    lzex[ln] = air_exhaustion_travel(p)
                    lzc[ln] = p[I_ZC]
                    evals[ln] = 1
                    counter[ln, 0] = 0
                    status[ln] = STATUS_OK
                    t_event[ln] = np.nan
                    fhist[ln, 0] = abs(p[I_MASS] * la[ln])
                    nf[ln] = 1
                    peak_extra[ln] = 0.0
                    ended[ln] = False
                    in_stroke[ln] = zd0s[c] > 0.0
                    zmax[ln] = z0s[c]
                    t_end[ln] = 0.0
                    ns[ln] = 0
                    step_i[ln] = 0
            if case[ln] >= 0:
                busy = True
        if not busy:
            return
        # The step of every slipping lane, the stages of all lanes together.
        for ln in range(LANES):
            plain[ln] = False
            if case[ln] < 0 or lstuck[ln] or step_i[ln] >= nmax:
                continue
            t = step_i[ln] * h
            hs[ln] = (t + h) - t
            if hs[ln] > 0.0:
                plain[ln] = True
                kz[ln] = lzd[ln]
                kv[ln] = la[ln]
                sz[ln] = lzd[ln]
                sv[ln] = la[ln]
                reach[ln] = lz[ln]
        for st in range(4):
            for ln in range(LANES):
                if not plain[ln]:
                    continue
                zz, vv = _rk4_stage_point(
                    st, lz[ln], lzd[ln], hs[ln], kz[ln], kv[ln], sz[ln], sv[ln]
                )
                if zz > reach[ln]:
                    reach[ln] = zz
                acc = _accel_inline(params[case[ln]], mode, ls[ln], lstop[ln], zz, vv, 0.0, vb)
                if st < 3:
                    kz[ln], kv[ln], sz[ln], sv[ln] = _rk4_stage_accumulate(
                        st, vv, acc, kz[ln], kv[ln], sz[ln], sv[ln]
                    )
                else:
                    z1[ln] = zz
                    zd1[ln] = vv
                    a1[ln] = acc
        # Each lane's step: the plain one taken, or the step again with its events; then
        # step_case's bookkeeping of the stroke.
        for ln in range(LANES):
            c = case[ln]
            if c < 0:
                continue
            p = params[c]
            i = step_i[ln]
            finished = i >= nmax
            if not finished:
                t = i * h
                ns[ln] += 1  # the sample at t (not recorded)
                start = (lz[ln], lzd[ln], la[ln], lstop[ln], lstuck[ln], ls[ln])
                ext[ln, 4] = 0.0
                ext[ln, 5] = -1.0
                if (
                    plain[ln]
                    and reach[ln] < lzex[ln]
                    and not _slip_reversed(mode, ls[ln], zd1[ln])
                    and not _stop_crossed(lstop[ln], lzc[ln], z1[ln])
                ):
                    state = (z1[ln], zd1[ln], a1[ln], lstop[ln], lstuck[ln], ls[ln])
                    evals[ln] += 4
                else:
                    state, ev, _sl = _advance(
                        p, run_mode, exc, t, h, start, base, ext[ln], bool(False)
                    )
                    evals[ln] += ev
                lz[ln], lzd[ln], la[ln], lstop[ln], lstuck[ln], ls[ln] = state
                step_i[ln] = i + 1
                finished = i + 1 >= nmax
                if ext[ln, 5] >= 0.0:
                    # The air column is exhausted: stop the run at the event.
                    status[ln] = STATUS_AIR_EXHAUSTED
                    t_event[ln] = ext[ln, 5]
                    zmax[ln] = state[0]
                    ns[ln] += 1
                    finished = True
                elif in_stroke[ln] and not ended[ln]:
                    done, nf[ln], peak_extra[ln], length, end = _stroke_step(
                        p, mode, run_mode, exc, base, t, h, start, state, ext[ln], counter[ln],
                        fhist[ln], evhist[ln], nf[ln], peak_extra[ln],
                    )  # fmt: skip
                    if done:
                        ended[ln] = True
                        zmax[ln] = end[0]
                        t_end[ln] = t + length
                        if stop_at_stroke_end:
                            ns[ln] += 1
                            finished = True
            if not finished:
                continue
            if not (ended[ln] and stop_at_stroke_end) and status[ln] == STATUS_OK:
                ns[ln] += 1
            peak, zm = _stroke_result(
                fhist[ln], evhist[ln], nf[ln], peak_extra[ln], in_stroke[ln], status[ln],
                z0s[c], zmax[ln],
            )  # fmt: skip
            result = (
                peak, zm, t_end[ln], ended[ln], evals[ln] + counter[ln, 0], ns[ln], status[ln],
                t_event[ln],
            )  # fmt: skip
            _write_step(out, c, result)
            need[ln] = True


@njit_cached(parallel=True)
def step_grid(params, z0s, zd0s, vb, h, t_max, mode, stop_at_stroke_end, record, recs, threads):
    """Many step responses in parallel (one parameter vector and initial state per case).

    Returns an array of shape (n, N_STEP_OUT); with ``record`` the samples of case c are
    written into ``recs[c]`` (shape (n, 4, m)), one case per thread iteration
    (:func:`step_case`). Without, each of ``threads`` threads (as :func:`harmonic_grid`)
    takes every ``threads``-th case and runs them :data:`LANES` at a time
    (:func:`_step_lanes`), each case's row the one :func:`step_case` gives alone, to the bit.
    """
    n = z0s.shape[0]
    out = np.empty((n, N_STEP_OUT))
    if record:
        for c in prange(n):
            result = step_case(
                params[c], mode, z0s[c], zd0s[c], vb, h, t_max, stop_at_stroke_end, record, recs[c]
            )
            _write_step(out, c, result)
        return out
    threads = min(threads, n)
    for g in prange(threads):
        _step_lanes(
            params, mode, z0s, zd0s, vb, h, t_max, stop_at_stroke_end, np.int64(g),
            np.int64(threads), out,
        )  # fmt: skip
    return out


# --- the physical model (issue 13) ------------------------------------------------------------
#
# Gravity, the charged air spring, the travel stops and exact Coulomb stick-slip of the seal,
# for one mass on the base or two masses (sprung m on the fork, unsprung m_u on the tyre).
# State ``(z, ż, u, u̇, z̈, ü, stop, stuck, s, air)``: z the fork's compression, u the tyre's
# compression from the unloaded tyre (0 for one mass, whose fork foot follows the base),
# ``stop`` the hydraulic stop, ``stuck`` the seal holding (ż = 0), ``s`` the slip direction,
# ``air`` the wheel off the ground (always false for one mass). Positive down, so gravity
# is +g:
#
#     ẍ_s = g − F/m,   m_u ẍ_u = F + m_u g − F_t   (one mass: ẍ_u = ÿ),
#     z̈ = ẍ_s − ẍ_u,   ü = ẍ_u − ÿ,   F = F_nf(z, ż) + F_coul1 s   (slipping),
#
# with the tyre force F_t = max(0, k_t u + c_t u̇) in contact and F_t = 0 off the ground
# (the tyre is unilateral: it pushes, never pulls). Lift-off (k_t u + c_t u̇ through 0
# downward) and touch-down (u through 0 upward, or k_t u + c_t u̇ through 0 upward while
# u > 0) are events located on the step's Hermite interpolants of u and of k_t u + c_t u̇,
# as the other events; the time off the ground is summed over the tracked steps.
#
# While stuck the two move together (z fixed, ż = 0) and the seal holds
# ``F_s = m g − F_nf(z, 0) − m ẍ_u`` as long as |F_s| ≤ F_coul1 (breakaway located by
# bisection of the stuck step's length). The slip-to-stick event (s ż through 0) and the
# hydraulic stop (z through Z_c) are located on the step's Hermite interpolant, as in the
# listing modes. The travel stops are smooth (Hunt-Crossley, zero force at contact): a step
# whose z leaves [0, max_travel_m] (at its ends or between them, on the Hermite cubic) is
# taken again in sub-steps no longer than CONTACT_STEP_FRACTION·(μ/k_s)^(1/2), μ the
# reduced mass of the contact, so the stiff contact is resolved (RK4 is then accurate to
# about (0.05)^4 per sub-step) at a cost paid only while a stop is touched.

#: Sub-step of a step that touches a travel stop, as a fraction of (μ/k_s)^(1/2) (1/ω_c).
CONTACT_STEP_FRACTION: float = 0.05
#: Largest ω·h allowed for the two-mass model's wheel-hop mode in a harmonic run (more steps
#: per period are taken at low frequencies: RK4 with ω h = 0.25 has a relative amplitude
#: error per step of about (ωh)^6/144 ≈ 2e-6).
WHEEL_HOP_STEP: float = 0.25
#: Bound on the Hermite derivative basis functions, 4/27, rounded up (see _phys_touches).
HERMITE_BOUND: float = 0.15

# Columns of the physical harmonic output.
(
    POUT_TR,
    POUT_REL_AMP,
    POUT_ZMIN,
    POUT_ZMAX,
    POUT_STUCK,
    POUT_PERIODS,
    POUT_CONVERGED,
    POUT_EVALS,
    POUT_AIRBORNE,
    POUT_MIN_TYRE,
) = range(10)
N_POUT: int = 10
# Extra columns of the physical step output (after the STEP_* columns).
PSTEP_AIRBORNE: int = N_STEP_OUT
PSTEP_MIN_TYRE: int = N_STEP_OUT + 1
N_PSTEP_OUT: int = N_STEP_OUT + 2
# Extra rows of the physical step record (after the SREC_* rows): u, u̇ of the two masses.
PSREC_U: int = 4
PSREC_UD: int = 5


@njit(inline=INLINE)
def _phys_acc(p, q, s, stop, stuck, air, z, zd, u, ud, ydd):
    """(z̈, ü) of the physical model in the current regime (``air``: no tyre force).

    Every parameter is read, and the tyre force computed, before the fork's force kernel:
    an array read after the inlined kernel (in the branches below) kept numba's reference
    counting of ``p`` and ``q`` (NRT incref/decref calls) in every evaluation, which the
    counts in the compiled code showed (5 calls per evaluation; none this way).
    """
    m = p[I_MASS]
    seal = p[I_SEAL]
    g = q[Q_G]
    mu = q[Q_MU]
    two = q[Q_TWO] > 0.5
    ft = 0.0 if air else tyre_force(q, u, ud)
    if stuck:
        if two:
            xdd_u = g - ft / (m + mu)
            return 0.0, xdd_u - ydd
        return 0.0, 0.0
    f = physical_non_friction_force(p, q, z, zd, stop) + seal * s
    if two:
        xdd_u = (f + mu * g - ft) / mu
    else:
        xdd_u = ydd
    return g - f / m - xdd_u, xdd_u - ydd


@njit
def _phys_acc_call(p, q, s, stop, stuck, air, z, zd, u, ud, ydd):
    """:func:`_phys_acc` as a plain call (after the events of a segment: one compiled copy)."""
    return _phys_acc(p, q, s, stop, stuck, air, z, zd, u, ud, ydd)


@njit
def _phys_hold(p, q, z, u, ud, stop, air, ydd):
    """Seal force that keeps the fork stuck (ż = 0), N: ``m g − F_nf(z, 0) − m ẍ_u``."""
    m = p[I_MASS]
    g = q[Q_G]
    mu = q[Q_MU]
    two = q[Q_TWO] > 0.5
    ft = 0.0 if air else tyre_force(q, u, ud)
    if two:
        xdd_u = g - ft / (m + mu)
    else:
        xdd_u = ydd
    return m * g - physical_non_friction_force(p, q, z, 0.0, stop) - m * xdd_u


@njit(inline=INLINE)
def _phys_stage_point(st, stuck, z, zd, u, ud, h, kz, kv, ku, kw, sz, sv, su, sw):
    """Where stage ``st`` (0-3) of the physical model's RK4 step of length h evaluates its
    accelerations: ``(z, ż, u, u̇)`` from the previous stage's slopes ``k*`` and the weighted
    sums ``s*`` (the last "stage" is the step's end, ``y + h/6 Σ``; stuck, ż ends at 0)."""
    if st < 3:
        c = 0.5 * h if st < 2 else h
        return z + c * kz, zd + c * kv, u + c * ku, ud + c * kw
    return (
        z + h / 6.0 * sz,
        0.0 if stuck else zd + h / 6.0 * sv,
        u + h / 6.0 * su,
        ud + h / 6.0 * sw,
    )


@njit(inline=INLINE)
def _phys_stage_accumulate(st, stuck, vv, ww, a, b, sz, sv, su, sw):
    """The slopes and weighted sums after stage ``st`` (0-2) evaluated ``(ż, u̇, z̈, ü)``
    (stuck, z stays: its slope is 0)."""
    w = 2.0 if st < 2 else 1.0
    kz = 0.0 if stuck else vv
    return kz, a, ww, b, sz + w * kz, sv + w * a, su + w * ww, sw + w * b


@njit
def _phys_rk4(p, q, s, stop, stuck, air, z, zd, u, ud, az, au, h, ydd_m, ydd_e):
    """One RK4 step of the physical model; the state and derivatives at its end.

    One mass: u = u̇ = ü = 0 throughout and the tyre never lifts off, so the u terms stay
    exactly zero and z, ż get the arithmetic of the two-mass steps.
    """
    two = q[Q_TWO] > 0.5
    if not two:
        if stuck:
            return z, 0.0, 0.0, 0.0, 0.0, 0.0
        u = 0.0
        ud = 0.0
        au = 0.0
        air = False
    # The stages run in a loop, so that the force kernel is compiled (inlined) once, on
    # (z, ż, u, u̇); stuck, z stays (k_z = 0) and ż ends at 0. The sums run in the order of
    # the classical formula y + h/6·(k1 + 2 k2 + 2 k3 + k4). The lanes of
    # physical_step_grid take the same stages (_phys_stage_point, _phys_stage_accumulate).
    kz = 0.0 if stuck else zd
    kv = az
    ku = ud
    kw = au
    sz, sv, su, sw = kz, kv, ku, kw
    zz, vv, uu, ww = z, zd, u, ud
    a = az
    b = au
    for st in range(4):
        bydd = ydd_m if st < 2 else ydd_e
        zz, vv, uu, ww = _phys_stage_point(
            st, stuck, z, zd, u, ud, h, kz, kv, ku, kw, sz, sv, su, sw
        )
        a, b = _phys_acc(p, q, s, stop, stuck, air, zz, vv, uu, ww, bydd)
        if st < 3:
            kz, kv, ku, kw, sz, sv, su, sw = _phys_stage_accumulate(
                st, stuck, vv, ww, a, b, sz, sv, su, sw
            )
    if not two:
        return zz, vv, 0.0, 0.0, a, 0.0
    return zz, vv, uu, ww, a, b


@njit(inline=INLINE)
def _phys_touches(p, z0, zd0, z1, zd1, h):
    """Whether z leaves [0, max_travel_m] on the step (ends or the Hermite cubic between).

    A cheap bound first: the Hermite cubic stays within ``[min(z0, z1), max(z0, z1)]``
    widened by ``(4/27) h (|ż0| + |ż1|)`` (the largest Hermite derivative basis function is
    4/27); only a step whose bound reaches a stop gets its exact extrema.
    """
    wide = HERMITE_BOUND * h * (abs(zd0) + abs(zd1))
    if min(z0, z1) - wide > 0.0 and max(z0, z1) + wide < p[I_ZMAX]:
        return False
    lo, hi = _hermite_extrema(z0, zd0, z1, zd1, h)
    return lo < 0.0 or hi > p[I_ZMAX]


@njit
def _phys_track(ext, z0, zd0, ud0, az0, au0, z1, zd1, ud1, az1, au1, yd0, ydd0, yd1, ydd1, h):
    """Running extrema of ẋ_s (ext[0], ext[1]) and z (ext[2], ext[3]) on a segment."""
    lo, hi = _hermite_extrema(
        zd0 + ud0 + yd0, az0 + au0 + ydd0, zd1 + ud1 + yd1, az1 + au1 + ydd1, h
    )
    ext[0] = min(ext[0], lo)
    ext[1] = max(ext[1], hi)
    _phys_track_z(ext, z0, zd0, z1, zd1, h)


@njit(inline=INLINE)
def _phys_track_z(ext, z0, zd0, z1, zd1, h):
    """Running extrema of z (ext[2], ext[3]) on a segment."""
    lo, hi = _hermite_extrema(z0, zd0, z1, zd1, h)
    ext[2] = min(ext[2], lo)
    ext[3] = max(ext[3], hi)


@njit
def _phys_holds_after(length, args):
    """Whether the seal still holds after a stuck RK4 step of ``length`` (for the bisection)."""
    p, q, exc, t, z, u, ud, au, stop, air = args
    ydd_m, _ = _base(exc[0], exc[1], exc[2], t + 0.5 * length)
    ydd_e, _ = _base(exc[0], exc[1], exc[2], t + length)
    _z1, _zd1, u1, ud1, _a1, _b1 = _phys_rk4(
        p, q, 1.0, stop, bool(True), air, z, 0.0, u, ud, 0.0, au, length, ydd_m, ydd_e
    )
    return abs(_phys_hold(p, q, z, u1, ud1, stop, air, ydd_e)) <= p[I_SEAL]


_bisect_phys_breakaway = _bisection(_phys_holds_after)

#: Returned by :func:`_tyre_event` when the tyre's contact does not change on the step.
NO_EVENT: float = 2.0


@njit(inline=INLINE)
def _tyre_event(q, u0, ud0, au0, u1, ud1, au1, air, h):
    """Fraction of the (sub-)step where the tyre's contact changes, or :data:`NO_EVENT`.

    In contact (``air`` false) the wheel lifts off where ``k_t u + c_t u̇`` (or, failing
    that, u) leaves the positive side; off the ground it touches down where u (or, if the
    step starts with u > 0, ``k_t u + c_t u̇``) enters it. Located on the cubic Hermite
    interpolants of the step (derivatives u̇, ü and ``k_t u̇ + c_t ü``).
    """
    kt = q[Q_KT]
    ct = q[Q_CT]
    f0 = kt * u0 + ct * ud0
    f1 = kt * u1 + ct * ud1
    contact_end = u1 > 0.0 and f1 > 0.0
    if contact_end != air:
        return NO_EVENT
    if not air:
        if f1 <= 0.0:
            return _hermite_root(f0, kt * ud0 + ct * au0, f1, kt * ud1 + ct * au1, h, 1.0)
        return _hermite_root(u0, ud0, u1, ud1, h, 1.0)
    if u0 <= 0.0:
        return _hermite_root(u0, ud0, u1, ud1, h, -1.0)
    return _hermite_root(f0, kt * ud0 + ct * au0, f1, kt * ud1 + ct * au1, h, -1.0)


@njit(inline=INLINE)
def _tyre_track(q, ext, air, length, u1, ud1):
    """Time off the ground (ext[4], s) and smallest k_t u + c_t u̇ at the ends of the pieces
    in contact (ext[5], N) on a piece of ``length`` s that ends at (u1, u̇1)."""
    if air:
        ext[4] += length
    else:
        ext[5] = min(ext[5], q[Q_KT] * u1 + q[Q_CT] * ud1)


@njit
def _phys_segment(p, q, exc, t0, h, state, ydd_m, ydd_e, ext, track):
    """Advance the physical state over [t0, t0 + h] with its events (slip/stick, Z_c, tyre).

    Returns the state at the end, the force evaluations, whether any part slipped and
    whether z left [0, max_travel_m] (a stop was touched) on any segment. A plain call, one
    compiled copy: the plain steps of the lanes are their own (:func:`_phys_harmonic_lanes`,
    :func:`_phys_step_lanes`), and the steps that come here (events, the recorded runs of
    :func:`physical_step_case`) are few. Inlined into :func:`_phys_advance` as well, it was
    two copies more to compile: the physical part of ``make test``'s precompile took 61.8 s
    from an empty cache, against 38.8 s; the recorded runs take 1.1-1.25 times as long
    (``benchmarks/results/lanes.txt``).
    """
    amp, omega, vb = exc
    z, zd, u, ud, az, au, stop, stuck, s, air = state
    t = t0
    t_end = t0 + h
    evals = 0
    slipped = not stuck
    touched = False
    zc = p[I_ZC]
    two = q[Q_TWO] > 0.5
    full = True
    for _ in range(MAX_EVENTS_PER_STEP + 1):
        hs = t_end - t
        if hs <= 0.0:
            break
        if full:
            bm, be = ydd_m, ydd_e
        else:
            bm, _yd = _base(amp, omega, vb, t + 0.5 * hs)
            be = ydd_e
        z1, zd1, u1, ud1, az1, au1 = _phys_rk4(
            p, q, s, stop, stuck, air, z, zd, u, ud, az, au, hs, bm, be
        )
        evals += 4
        if _phys_touches(p, z, zd, z1, zd1, hs):
            touched = True
        ft = NO_EVENT
        if two:
            ft = _tyre_event(q, u, ud, au, u1, ud1, au1, air, hs)
        if stuck:
            hb = hs
            if ft <= 1.0:
                # The tyre's contact changes while stuck: go there if the seal still holds.
                lt = ft * hs
                bm2, _yd = _base(amp, omega, vb, t + 0.5 * lt)
                be2, _yd = _base(amp, omega, vb, t + lt)
                _z, _zd, u2, ud2, _a, au2 = _phys_rk4(
                    p, q, s, stop, bool(True), air, z, 0.0, u, ud, 0.0, au, lt, bm2, be2
                )
                evals += 4
                if abs(_phys_hold(p, q, z, u2, ud2, stop, air, be2)) <= p[I_SEAL]:
                    if track:
                        ydd0, yd0 = _base(amp, omega, vb, t)
                        yd1 = _base(amp, omega, vb, t + lt)[1]
                        _phys_track(
                            ext,
                            z,
                            0.0,
                            ud,
                            0.0,
                            au,
                            z,
                            0.0,
                            ud2,
                            0.0,
                            au2,
                            yd0,
                            ydd0,
                            yd1,
                            be2,
                            lt,
                        )
                        _tyre_track(q, ext, air, lt, u2, ud2)
                    u, ud = u2, ud2
                    air = not air
                    az, au = _phys_acc_call(p, q, s, stop, bool(True), air, z, 0.0, u, ud, be2)
                    evals += 1
                    t = t + lt
                    full = False
                    continue
                hb = lt
            elif abs(_phys_hold(p, q, z, u1, ud1, stop, air, be)) <= p[I_SEAL]:
                if track:
                    yd0 = _base(amp, omega, vb, t)[1]
                    ydd0 = _base(amp, omega, vb, t)[0]
                    yd1 = _base(amp, omega, vb, t_end)[1]
                    _phys_track(
                        ext, z, 0.0, ud, 0.0, au, z, 0.0, ud1, 0.0, au1, yd0, ydd0, yd1, be, hs
                    )
                    if two:
                        _tyre_track(q, ext, air, hs, u1, ud1)
                return (z, 0.0, u1, ud1, 0.0, au1, stop, True, s, air), evals, slipped, touched
            length = _bisect_phys_breakaway(0.0, hb, (p, q, exc, t, z, u, ud, au, stop, air))
            bm2, _yd = _base(amp, omega, vb, t + 0.5 * length)
            be2, _yd = _base(amp, omega, vb, t + length)
            _z, _zd, u1, ud1, _a, au1 = _phys_rk4(
                p, q, s, stop, bool(True), air, z, 0.0, u, ud, 0.0, au, length, bm2, be2
            )
            evals += 4
            if track:
                ydd0, yd0 = _base(amp, omega, vb, t)
                yd1 = _base(amp, omega, vb, t + length)[1]
                _phys_track(
                    ext, z, 0.0, ud, 0.0, au, z, 0.0, ud1, 0.0, au1, yd0, ydd0, yd1, be2, length
                )
                if two:
                    _tyre_track(q, ext, air, length, u1, ud1)
            fs = _phys_hold(p, q, z, u1, ud1, stop, air, be2)
            s = 1.0 if fs > 0.0 else -1.0
            stuck = False
            slipped = True
            u, ud, zd = u1, ud1, 0.0
            az, au = _phys_acc_call(p, q, s, stop, bool(False), air, z, 0.0, u, ud, be2)
            evals += 1
            t = t + length
            full = False
            continue
        kind = 0
        frac = 1.0
        if s * zd1 <= 0.0:
            kind = 1
            frac = _hermite_root(zd, az, zd1, az1, hs, s)
        if (not stop and z1 >= zc) or (stop and z1 < zc):
            side = -1.0 if not stop else 1.0
            fz = _hermite_root(z - zc, zd, z1 - zc, zd1, hs, side)
            if fz < frac:
                kind = 2
                frac = fz
        if ft <= 1.0 and (kind == 0 or ft < frac):
            kind = 3
            frac = ft
        if kind == 0:
            if track:
                ydd0, yd0 = _base(amp, omega, vb, t)
                yd1 = _base(amp, omega, vb, t_end)[1]
                _phys_track(ext, z, zd, ud, az, au, z1, zd1, ud1, az1, au1, yd0, ydd0, yd1, be, hs)
                if two:
                    _tyre_track(q, ext, air, hs, u1, ud1)
            return (z1, zd1, u1, ud1, az1, au1, stop, stuck, s, air), evals, slipped, touched
        te = t + frac * hs
        bm2, _yd = _base(amp, omega, vb, t + 0.5 * frac * hs)
        be2, _yd = _base(amp, omega, vb, te)
        z1, zd1, u1, ud1, az1, au1 = _phys_rk4(
            p, q, s, stop, stuck, air, z, zd, u, ud, az, au, frac * hs, bm2, be2
        )
        evals += 4
        if track:
            ydd0, yd0 = _base(amp, omega, vb, t)
            yd1 = _base(amp, omega, vb, te)[1]
            _phys_track(
                ext, z, zd, ud, az, au, z1, zd1, ud1, az1, au1, yd0, ydd0, yd1, be2, frac * hs
            )
            if two:
                _tyre_track(q, ext, air, frac * hs, u1, ud1)
        z, zd, u, ud = z1, zd1, u1, ud1
        if kind == 1:
            zd = 0.0
            fs = _phys_hold(p, q, z, u, ud, stop, air, be2)
            if abs(fs) <= p[I_SEAL]:
                stuck = True
            else:
                s = 1.0 if fs > 0.0 else -1.0
        elif kind == 2:
            stop = not stop
            z = zc if stop else zc * (1.0 - STOP_EXIT_OFFSET)
        else:
            air = not air
        az, au = _phys_acc_call(p, q, s, stop, stuck, air, z, zd, u, ud, be2)
        evals += 1
        t = te
        full = False
    hs = t_end - t
    if hs > 0.0:
        bm, _yd = _base(amp, omega, vb, t + 0.5 * hs)
        z, zd, u, ud, az, au = _phys_rk4(
            p, q, s, stop, stuck, air, z, zd, u, ud, az, au, hs, bm, ydd_e
        )
        evals += 4
        if track and two:
            _tyre_track(q, ext, air, hs, u, ud)
    return (z, zd, u, ud, az, au, stop, stuck, s, air), evals, slipped, touched


@njit
def _contact_step(p, q):
    """Longest sub-step while a stop is touched: CONTACT_STEP_FRACTION·(μ/k_s)^(1/2), s."""
    m = p[I_MASS]
    mu = m
    if q[Q_TWO] > 0.5:
        mu = m * q[Q_MU] / (m + q[Q_MU])
    return CONTACT_STEP_FRACTION * math.sqrt(mu / q[Q_KS])


@njit(inline=INLINE)
def _phys_advance(p, q, exc, t0, h, state, ydd_m, ydd_e, ext, track, hc):
    """One step of the physical model, taken again in sub-steps ≤ hc if it touches a stop."""
    start_ext = (ext[0], ext[1], ext[2], ext[3], ext[4], ext[5])
    end, evals, slipped, touched = _phys_segment(p, q, exc, t0, h, state, ydd_m, ydd_e, ext, track)
    if not touched or h <= hc:
        return end, evals, slipped
    ext[0], ext[1], ext[2], ext[3], ext[4], ext[5] = start_ext
    n = int(math.ceil(h / hc))
    hs = h / n
    st = state
    slipped = False
    amp, omega, vb = exc
    for i in range(n):
        ts = t0 + i * hs
        bm, _yd = _base(amp, omega, vb, ts + 0.5 * hs)
        be, _yd = _base(amp, omega, vb, ts + hs)
        st, ev, sl, _tch = _phys_segment(p, q, exc, ts, hs, st, bm, be, ext, track)
        evals += ev
        slipped = slipped or sl
    return st, evals, slipped


@njit
def _phys_advance_call(p, q, exc, t0, h, state, ydd_m, ydd_e, ext, track, hc):
    """:func:`_phys_advance` as a plain call (the stroke end's location: one compiled copy)."""
    return _phys_advance(p, q, exc, t0, h, state, ydd_m, ydd_e, ext, track, hc)


@njit
def _phys_initial(p, q, exc, z, zd, u, ud, ydd):
    """The state at t = 0: stuck if ż = 0 and the seal holds, else slipping along ż.

    With two masses the wheel is off the ground unless the tyre is in contact
    (:func:`~suspension_lib.model.forces.tyre_in_contact`).
    """
    stop = stop_engaged(p, z)
    air = q[Q_TWO] > 0.5 and not tyre_in_contact(q, u, ud)
    if zd == 0.0:
        fs = _phys_hold(p, q, z, u, ud, stop, air, ydd)
        if abs(fs) <= p[I_SEAL]:
            az, au = _phys_acc(p, q, 1.0, stop, True, air, z, 0.0, u, ud, ydd)
            return (z, 0.0, u, ud, az, au, stop, True, 1.0, air)
        s = 1.0 if fs > 0.0 else -1.0
    else:
        s = 1.0 if zd > 0.0 else -1.0
    az, au = _phys_acc(p, q, s, stop, False, air, z, zd, u, ud, ydd)
    return (z, zd, u, ud, az, au, stop, False, s, air)


@njit(inline=INLINE)
def _phys_harmonic_steps(p, q, freq, steps):
    """RK4 steps per period of a physical harmonic case: ``steps``, or more with two masses
    so that ω h of the wheel-hop mode stays within :data:`WHEEL_HOP_STEP`."""
    if q[Q_TWO] > 0.5:
        w_hop = math.sqrt((q[Q_KT] + p[I_K]) / q[Q_MU])
        need = int(math.ceil((1.0 / freq) * w_hop / WHEEL_HOP_STEP))
        if need > steps:
            return need
    return steps


@njit(inline=INLINE)
def _phys_harmonic_start(p, q, z_s, u_s, amp, omega, steps, tab):
    """The road's acceleration at the stage times j·h/2 of one period into ``tab`` (length
    ``2·steps + 1``), and the state at t = 0: the static equilibrium (z_s, u_s) with the
    masses at rest while the road starts moving at ``Y ω``."""
    for j in range(2 * steps + 1):
        tab[j] = -amp * omega * omega * math.sin(math.pi * j / steps)
    exc = (amp, omega, 0.0)
    yd0 = amp * omega
    if q[Q_TWO] > 0.5:
        return _phys_initial(p, q, exc, z_s, 0.0, u_s, -yd0, tab[0])
    return _phys_initial(p, q, exc, z_s, -yd0, 0.0, 0.0, tab[0])


@njit(inline=INLINE)
def _phys_period_end(
    p, q, amp, vscale, tolerance, consecutive, min_periods, max_periods, accelerate, done,
    count, nh, hopeless, hz, hv, s0, state, ydd0,
):  # fmt: skip
    """The steady-state rule of :func:`physical_harmonic_grid` after ``done`` periods (the
    last from ``s0`` to ``state``), and ``accelerate``'s jump (one mass). Returns (action,
    count, nh, hopeless, state, evaluations) as :func:`_period_end`."""
    two = q[Q_TWO] > 0.5
    err = max(abs(state[0] - s0[0]) / amp, abs(state[1] - s0[1]) / vscale)
    if two:
        err = max(err, abs(state[2] - s0[2]) / amp, abs(state[3] - s0[3]) / vscale)
    if state[7] != s0[7] or state[9] != s0[9]:
        err = np.inf
    if err <= tolerance:
        count += 1
    else:
        count = 0
    if count >= consecutive and done >= min_periods:
        return PERIOD_CONVERGED, count, nh, hopeless, state, 0
    if accelerate:
        if state[7] or s0[7] or not math.isfinite(err):
            nh = 0
            hopeless = 0
        else:
            action, zs, vs, nh, hopeless = _extrapolation_update(
                hz, hv, nh, hopeless, count, err, tolerance, max_periods - done,
                s0[0] / amp, s0[1] / vscale, state[0] / amp, state[1] / vscale,
            )  # fmt: skip
            if action == EXTRAPOLATE_GIVE_UP:
                return PERIOD_GIVE_UP, count, nh, hopeless, state, 0
            if action == EXTRAPOLATE_JUMP:
                # One mass: the wheel is the road (u = u̇ = 0), slipping along ż.
                z = zs * amp
                zd = vs * vscale
                stop = stop_engaged(p, z)
                sgn = 1.0 if zd > 0.0 else -1.0
                az, au = _phys_acc(p, q, sgn, stop, False, False, z, zd, 0.0, 0.0, ydd0)
                state = (z, zd, 0.0, 0.0, az, au, stop, False, sgn, False)
                return PERIOD_GO_ON, count, nh, hopeless, state, 1
    return PERIOD_GO_ON, count, nh, hopeless, state, 0


@njit(inline=INLINE)
def _phys_harmonic_result(ext, q, vscale, amp, period, tolerance, slipped_any, done, conv, evals):
    """The outputs of a physical run that completed ``done`` periods (see
    :func:`physical_harmonic_grid`)."""
    tr = max(abs(ext[0]), abs(ext[1])) / vscale
    rel = 0.5 * (ext[3] - ext[2])
    stuck_out = (not slipped_any) or (ext[3] - ext[2]) <= tolerance * amp
    airborne = ext[4] / period
    min_tyre = ext[5] if q[Q_TWO] > 0.5 else np.nan
    return tr, rel, ext[2], ext[3], stuck_out, done, conv, evals, airborne, min_tyre


@njit(inline=INLINE)
def _write_physical_harmonic(out, c, result):
    """Row c of :func:`physical_harmonic_grid`'s output from a case's result tuple."""
    tr, rel, zmin, zmax, stuck, periods, conv, evals, air, ftmin = result
    out[c, POUT_TR] = tr
    out[c, POUT_REL_AMP] = rel
    out[c, POUT_ZMIN] = zmin
    out[c, POUT_ZMAX] = zmax
    out[c, POUT_STUCK] = 1.0 if stuck else 0.0
    out[c, POUT_PERIODS] = periods
    out[c, POUT_CONVERGED] = 1.0 if conv else 0.0
    out[c, POUT_EVALS] = evals
    out[c, POUT_AIRBORNE] = air
    out[c, POUT_MIN_TYRE] = ftmin


@njit
def _phys_harmonic_lanes(
    params, q, z_s, u_s, amps, freqs, steps, tolerance, min_periods, max_periods, consecutive,
    accelerate, first, stride, out,
):  # fmt: skip
    """The cases ``first, first + stride, …`` of :func:`physical_harmonic_grid`,
    :data:`LANES` at a time, each to the bit as it runs alone (no other lane busy).

    As the listing's :func:`_harmonic_lanes`: a round advances every lane by one step, the
    RK4 stages of the slipping lanes taken together (:func:`_phys_stage_point`,
    :func:`_phys_stage_accumulate`); a step that touches a travel stop or holds an event
    (stuck, ż through 0, the stop's edge, the tyre's contact) is taken again by
    :func:`_phys_advance_call` from the same start. The period bookkeeping is the case's
    (:func:`_period_begin`, :func:`_phys_period_end`, :func:`_phys_harmonic_result`).
    """
    n = amps.shape[0]
    two = q[Q_TWO] > 0.5
    width = 1
    for c in range(first, n, stride):
        width = max(width, 2 * _phys_harmonic_steps(params[c], q, freqs[c], steps) + 1)
    tab = np.empty((LANES, width))
    ext = np.empty((LANES, 6))
    hz = np.empty((LANES, 4))
    hv = np.empty((LANES, 4))
    case = np.full(LANES, -1, dtype=np.int64)
    need = np.ones(LANES, dtype=np.bool_)
    # Per lane (one column each): the state (z, ż, u, u̇, z̈, ü, stop, stuck, s, air), the
    # excitation, the period's start s0 and the case's counters; then this round's step.
    lz, lzd, lu, lud, laz, lau, ls, lamp, lomega, lperiod, lh, lhc, lzc = np.zeros((13, LANES))
    s0z, s0zd, s0u, s0ud, s0az, s0au, s0s, hs = np.zeros((8, LANES))
    lstop, lstuck, lair, s0stop, s0stuck, s0air, track, slipped_any, plain = np.zeros(
        (9, LANES), dtype=np.bool_
    )
    lsteps, period_k, step_i, count, nh, hopeless, evals = np.zeros((7, LANES), dtype=np.int64)
    kz, kv, ku, kw, sz, sv, su, sw, z1, zd1, u1, ud1, a1, b1 = np.zeros((14, LANES))
    use_accel = accelerate and not two
    nxt = first
    while True:
        busy = False
        for ln in range(LANES):
            if need[ln]:
                need[ln] = False
                case[ln] = -1
                if nxt < n:
                    c = nxt
                    nxt += stride
                    p = params[c]
                    case[ln] = c
                    amp = amps[c]
                    freq = freqs[c]
                    omega = 2.0 * math.pi * freq
                    period = 1.0 / freq
                    st_c = _phys_harmonic_steps(p, q, freq, steps)
                    lsteps[ln] = st_c
                    lamp[ln] = amp
                    lomega[ln] = omega
                    lperiod[ln] = period
                    lh[ln] = period / st_c
                    lhc[ln] = _contact_step(p, q)
                    lzc[ln] = p[I_ZC]
                    state = _phys_harmonic_start(p, q, z_s[c], u_s[c], amp, omega, st_c, tab[ln])
                    (
                        lz[ln], lzd[ln], lu[ln], lud[ln], laz[ln], lau[ln], lstop[ln], lstuck[ln],
                        ls[ln], lair[ln],
                    ) = state  # fmt: skip
                    (
                        s0z[ln], s0zd[ln], s0u[ln], s0ud[ln], s0az[ln], s0au[ln], s0stop[ln],
                        s0stuck[ln], s0s[ln], s0air[ln],
                    ) = state  # fmt: skip
                    evals[ln] = 1
                    count[ln] = 0
                    nh[ln] = 0
                    hopeless[ln] = 0
                    period_k[ln] = 0
                    step_i[ln] = 0
                    slipped_any[ln] = False
                    track[ln] = _period_begin(
                        ext[ln], 0, 0, 0, consecutive, min_periods, max_periods
                    )
                    ext[ln, 5] = np.inf
            if case[ln] >= 0:
                busy = True
        if not busy:
            return
        # The step of every slipping lane, the stages of all lanes together (one mass: the
        # u terms zero, as in _phys_rk4).
        for ln in range(LANES):
            plain[ln] = False
            if case[ln] < 0 or lstuck[ln]:
                continue
            t = period_k[ln] * lperiod[ln] + step_i[ln] * lh[ln]
            hs[ln] = (t + lh[ln]) - t
            if hs[ln] > 0.0:
                plain[ln] = True
                if not two:
                    lu[ln] = 0.0
                    lud[ln] = 0.0
                    lau[ln] = 0.0
                kz[ln] = lzd[ln]
                kv[ln] = laz[ln]
                ku[ln] = lud[ln]
                kw[ln] = lau[ln]
                sz[ln], sv[ln], su[ln], sw[ln] = kz[ln], kv[ln], ku[ln], kw[ln]
        for st in range(4):
            for ln in range(LANES):
                if not plain[ln]:
                    continue
                zz, vv, uu, ww = _phys_stage_point(
                    st, False, lz[ln], lzd[ln], lu[ln], lud[ln], hs[ln], kz[ln], kv[ln], ku[ln],
                    kw[ln], sz[ln], sv[ln], su[ln], sw[ln],
                )  # fmt: skip
                air = lair[ln] and two
                bydd = tab[ln, 2 * step_i[ln] + (1 if st < 2 else 2)]
                a, b = _phys_acc(
                    params[case[ln]], q, ls[ln], lstop[ln], False, air, zz, vv, uu, ww, bydd
                )
                if st < 3:
                    kz[ln], kv[ln], ku[ln], kw[ln], sz[ln], sv[ln], su[ln], sw[ln] = (
                        _phys_stage_accumulate(
                            st, False, vv, ww, a, b, sz[ln], sv[ln], su[ln], sw[ln]
                        )
                    )
                elif two:
                    z1[ln], zd1[ln], u1[ln], ud1[ln], a1[ln], b1[ln] = zz, vv, uu, ww, a, b
                else:
                    z1[ln], zd1[ln], u1[ln], ud1[ln], a1[ln], b1[ln] = zz, vv, 0.0, 0.0, a, 0.0
        # Each lane's step: the plain one taken, or the step again with its events; then the
        # period's end (_phys_period_end).
        for ln in range(LANES):
            c = case[ln]
            if c < 0:
                continue
            p = params[c]
            i = step_i[ln]
            amp = lamp[ln]
            omega = lomega[ln]
            h = lh[ln]
            t = period_k[ln] * lperiod[ln] + i * h
            ydd_m = tab[ln, 2 * i + 1]
            ydd_e = tab[ln, 2 * i + 2]
            ft = NO_EVENT
            if plain[ln] and two:
                ft = _tyre_event(
                    q, lu[ln], lud[ln], lau[ln], u1[ln], ud1[ln], b1[ln], lair[ln], hs[ln]
                )
            if (
                plain[ln]
                and ft == NO_EVENT
                and ls[ln] * zd1[ln] > 0.0
                and not _stop_crossed(lstop[ln], lzc[ln], z1[ln])
                and not _phys_touches(p, lz[ln], lzd[ln], z1[ln], zd1[ln], hs[ln])
            ):
                if track[ln]:
                    ydd0, yd0 = _base(amp, omega, 0.0, t)
                    yd1 = _base(amp, omega, 0.0, t + h)[1]
                    _phys_track(
                        ext[ln], lz[ln], lzd[ln], lud[ln], laz[ln], lau[ln], z1[ln], zd1[ln],
                        ud1[ln], a1[ln], b1[ln], yd0, ydd0, yd1, ydd_e, hs[ln],
                    )  # fmt: skip
                    if two:
                        _tyre_track(q, ext[ln], lair[ln], hs[ln], u1[ln], ud1[ln])
                lz[ln], lzd[ln], lu[ln], lud[ln], laz[ln], lau[ln] = (
                    z1[ln], zd1[ln], u1[ln], ud1[ln], a1[ln], b1[ln]
                )  # fmt: skip
                evals[ln] += 4
                slipped_any[ln] = True
            else:
                state = (
                    lz[ln], lzd[ln], lu[ln], lud[ln], laz[ln], lau[ln], lstop[ln], lstuck[ln],
                    ls[ln], lair[ln],
                )  # fmt: skip
                state, ev, sl = _phys_advance_call(
                    p, q, (amp, omega, 0.0), t, h, state, ydd_m, ydd_e, ext[ln], track[ln],
                    lhc[ln],
                )  # fmt: skip
                (
                    lz[ln], lzd[ln], lu[ln], lud[ln], laz[ln], lau[ln], lstop[ln], lstuck[ln],
                    ls[ln], lair[ln],
                ) = state  # fmt: skip
                evals[ln] += ev
                if sl:
                    slipped_any[ln] = True
            step_i[ln] = i + 1
            if i + 1 < lsteps[ln]:
                continue
            done = period_k[ln] + 1
            vscale = amp * omega
            s0 = (
                s0z[ln], s0zd[ln], s0u[ln], s0ud[ln], s0az[ln], s0au[ln], s0stop[ln], s0stuck[ln],
                s0s[ln], s0air[ln],
            )  # fmt: skip
            state = (
                lz[ln], lzd[ln], lu[ln], lud[ln], laz[ln], lau[ln], lstop[ln], lstuck[ln],
                ls[ln], lair[ln],
            )  # fmt: skip
            action, count[ln], nh[ln], hopeless[ln], state, ev = _phys_period_end(
                p, q, amp, vscale, tolerance, consecutive, min_periods, max_periods, use_accel,
                done, count[ln], nh[ln], hopeless[ln], hz[ln], hv[ln], s0, state, tab[ln, 0],
            )  # fmt: skip
            (
                lz[ln], lzd[ln], lu[ln], lud[ln], laz[ln], lau[ln], lstop[ln], lstuck[ln],
                ls[ln], lair[ln],
            ) = state  # fmt: skip
            evals[ln] += ev
            if action != PERIOD_GO_ON or done == max_periods:
                result = _phys_harmonic_result(
                    ext[ln], q, vscale, amp, lperiod[ln], tolerance, slipped_any[ln], done,
                    action == PERIOD_CONVERGED, evals[ln],
                )  # fmt: skip
                _write_physical_harmonic(out, c, result)
                need[ln] = True
                continue
            period_k[ln] = done
            step_i[ln] = 0
            (
                s0z[ln], s0zd[ln], s0u[ln], s0ud[ln], s0az[ln], s0au[ln], s0stop[ln], s0stuck[ln],
                s0s[ln], s0air[ln],
            ) = state  # fmt: skip
            slipped_any[ln] = False
            track[ln] = _period_begin(
                ext[ln], done, count[ln], hopeless[ln], consecutive, min_periods, max_periods
            )
            ext[ln, 5] = np.inf


@njit_cached(parallel=True)
def physical_harmonic_grid(
    params,
    q,
    z_s,
    u_s,
    amps,
    freqs,
    steps,
    tolerance,
    min_periods,
    max_periods,
    consecutive,
    accelerate,
    threads,
):
    """Steady-state responses of the physical model to the roads ``y = Y sin 2πft``, many
    cases in parallel (one ``q`` for all; ``z_s`` and ``u_s`` per case: the sag follows the
    parameters).

    Each case starts at the static equilibrium (z = z_s, u = u_s) with the masses at rest
    while the road starts moving, and runs period by period to the steady state of
    :func:`harmonic_case` (on z, ż and, with two masses, u, u̇, and the wheel's contact;
    :func:`_phys_period_end`). ``accelerate`` as in :func:`harmonic_case` (one mass only: the
    extrapolation is of the two-dimensional period map of z, ż; ignored with two masses,
    which the caller refuses). A case's row: TR = max|ẋ_s|/(Yω) over the last period, the
    relative amplitude, z_min and z_max (absolute, from full extension), stuck, periods,
    converged, evaluations, the airborne fraction (the part of the last period the wheel was
    off the ground) and the smallest tyre force ``k_t u + c_t u̇`` at the ends of the last
    period's pieces in contact, N (0 and NaN for one mass); an array of shape (n, N_POUT),
    columns ``POUT_*``.

    Each of ``threads`` threads (as :func:`harmonic_grid`) takes every ``threads``-th case
    and runs them :data:`LANES` at a time (:func:`_phys_harmonic_lanes`). A case's row does
    not depend on the cases beside it: with ``threads`` ≥ n each case runs alone in its lanes,
    and the rows are the same to the bit (``tests/test_engine_lanes.py``).
    """
    n = amps.shape[0]
    out = np.empty((n, N_POUT))
    threads = min(threads, n)
    for g in prange(threads):
        _phys_harmonic_lanes(
            params, q, z_s, u_s, amps, freqs, steps, tolerance, min_periods, max_periods,
            consecutive, accelerate, np.int64(g), np.int64(threads), out,
        )  # fmt: skip
    return out


@njit
def _phys_zd_above(length, args):
    """Whether ż is still > 0 after advancing the physical step by ``length``."""
    p, q, exc, t, state, ext, hc, counter = args
    end, ev, _sl = _phys_advance_call(p, q, exc, t, length, state, 0.0, 0.0, ext, bool(False), hc)
    counter[0] += ev
    return end[1] > 0.0 and not end[7]


_bisect_phys_stroke = _bisection(_phys_zd_above)


@njit
def _phys_record(rec, ns, t, state, zd, m, g):
    """Sample ``ns`` of a physical step record: t, z, ż, F = m (g − ẍ_s), and, if ``rec``
    has the rows, the tyre's compression u and its rate u̇ (PSREC_U, PSREC_UD)."""
    rec[SREC_T, ns] = t
    rec[SREC_Z, ns] = state[0]
    rec[SREC_ZD, ns] = zd
    rec[SREC_FORCE, ns] = m * (g - state[4] - state[5])
    if rec.shape[0] > PSREC_UD:
        rec[PSREC_U, ns] = state[2]
        rec[PSREC_UD, ns] = state[3]


@njit(inline=INLINE)
def _phys_stroke_end(p, q, exc, t, h, start, ext, hc, counter, two, stop_at_stroke_end, before):
    """Where the compression stroke ends inside the step [t, t + h] from ``start`` (ż
    falls to 0: bisection on the step's length), as :func:`physical_step_case` locates it.

    With two masses and a run that stops there, the time off the ground and the smallest
    tyre force become those up to the stroke's end (``before``: ext[4], ext[5] before the
    step). Returns (length, the state at the end, evaluations); the bisection's are added to
    ``counter[0]``.
    """
    length = _bisect_phys_stroke(0.0, h, (p, q, exc, t, start, ext, hc, counter))
    end, evals, _sl = _phys_advance_call(
        p, q, exc, t, length, start, 0.0, 0.0, ext, bool(False), hc
    )
    if two and stop_at_stroke_end:
        # The run ends at the stroke's end: the wheel's time off the ground to there.
        part = np.empty(6)
        part[4] = 0.0
        part[5] = np.inf
        _e, ev, _sl = _phys_advance_call(
            p, q, exc, t, length, start, 0.0, 0.0, part, bool(True), hc
        )
        evals += ev
        ext[4] = before[0] + part[4]
        ext[5] = min(before[1], part[5])
    return length, end, evals


@njit_cached()
def physical_step_case(p, q, z0, zd0, u0, ud0, h, t_max, stop_at_stroke_end, record, rec):
    """Free response of the physical model from ``(z0, ż0, u0, u̇0)``, the road at rest.

    The first compression stroke ends where ż falls to 0 (bisection on the step length).
    The transmitted force is the fork's force on the sprung mass, ``F = m (g − ẍ_s)``
    (springs, damping, friction, stops); its peak over the stroke's samples (step ends and
    the stroke end) is returned with the largest z of the stroke (absolute travel, the
    Hermite maximum over every step), the stroke-end time and whether it ended. ``rec``
    (4, m) or (6, m): t, z, ż, F and, with 6 rows, u, u̇. Returns (peak force, max z,
    t_end, ended, evaluations, samples, airborne time, smallest tyre force): with two
    masses the time the wheel was off the ground over the run (to the stroke end when the
    run stops there), s, and the smallest ``k_t u + c_t u̇`` at the ends of its pieces in
    contact, N (0 and NaN for one mass).
    """
    m = p[I_MASS]
    g = q[Q_G]
    two = q[Q_TWO] > 0.5
    hc = _contact_step(p, q)
    exc = (0.0, 0.0, 0.0)
    state = _phys_initial(p, q, exc, z0, zd0, u0, ud0, 0.0)
    evals = 1
    counter = np.zeros(1, dtype=np.int64)
    ext = np.empty(6)
    _phys_step_ext(ext)
    nmax = int(math.ceil(t_max / h - STEP_COUNT_SLACK))
    peak = abs(m * (g - state[4] - state[5]))
    in_stroke = zd0 > 0.0
    ended = False
    zmax = z0
    t_end = 0.0
    ns = 0
    for i in range(nmax):
        t = i * h
        if record:
            _phys_record(rec, ns, t, state, state[1], m, g)
        ns += 1
        start = state
        stroke = in_stroke and not ended
        before = (ext[4], ext[5])
        # Two masses: tracked throughout for the time off the ground (the extrema of z are
        # only read up to the stroke's end, so tracking them on does not change them).
        state, ev, _sl = _phys_advance(p, q, exc, t, h, start, 0.0, 0.0, ext, stroke or two, hc)
        evals += ev
        if not stroke:
            continue
        if state[1] > 0.0 and not state[7]:
            peak = max(peak, abs(m * (g - state[4] - state[5])))
            continue
        length, end, ev = _phys_stroke_end(
            p, q, exc, t, h, start, ext, hc, counter, two, stop_at_stroke_end, before
        )
        evals += ev
        peak = max(peak, abs(m * (g - end[4] - end[5])))
        t_end = t + length
        ended = True
        zmax = max(ext[3], end[0])
        if stop_at_stroke_end:
            if record:
                _phys_record(rec, ns, t_end, end, 0.0, m, g)
            ns += 1
            break
    if not (ended and stop_at_stroke_end):
        if record:
            _phys_record(rec, ns, nmax * h, state, state[1], m, g)
        ns += 1
    if in_stroke and not ended:
        zmax = ext[3]
    min_tyre = ext[5] if two else np.nan
    return peak, zmax, t_end, ended, evals + counter[0], ns, ext[4], min_tyre


@njit(inline=INLINE)
def _phys_step_ext(ext):
    """The running values of a physical step response at its start: the extrema of ẋ_s
    and z (none yet), the time off the ground (0) and the smallest tyre force (none yet)."""
    ext[0] = np.inf
    ext[1] = -np.inf
    ext[2] = np.inf
    ext[3] = -np.inf
    ext[4] = 0.0
    ext[5] = np.inf


@njit(inline=INLINE)
def _write_physical_step(out, c, result):
    """Row c of :func:`physical_step_grid`'s output from a :func:`physical_step_case` tuple."""
    pk, zm, te, ended, evals, ns, air, ftmin = result
    out[c, STEP_PEAK_FORCE] = pk
    out[c, STEP_MAX_TRAVEL] = zm
    out[c, STEP_T_END] = te
    out[c, STEP_ENDED] = 1.0 if ended else 0.0
    out[c, STEP_EVALS] = evals
    out[c, STEP_SAMPLES] = ns
    out[c, STEP_STATUS] = STATUS_OK  # the travel stops end the stroke before V0/A
    out[c, STEP_EVENT_T] = np.nan
    out[c, PSTEP_AIRBORNE] = air
    out[c, PSTEP_MIN_TYRE] = ftmin


@njit
def _phys_step_lanes(
    params, q, z0s, zd0s, u0s, ud0s, h, t_max, stop_at_stroke_end, first, stride, out
):
    """The cases ``first, first + stride, …`` of :func:`physical_step_grid` (not recorded),
    :data:`LANES` at a time, each to the bit as :func:`physical_step_case` computes it alone.

    As the listing's :func:`_step_lanes`: the RK4 stages of the slipping lanes are taken
    together (:func:`_phys_stage_point`, :func:`_phys_stage_accumulate`: the operations of
    :func:`_phys_rk4`, in its order); a step that touches a stop or holds an event (stuck,
    ż through 0, the stop's edge, the tyre's contact) is taken again by
    :func:`_phys_advance_call` from the same start. A plain step tracks only the extrema of
    z (and the tyre's contact), the only ones a step response reads.
    """
    n = z0s.shape[0]
    g = q[Q_G]
    two = q[Q_TWO] > 0.5
    nmax = int(math.ceil(t_max / h - STEP_COUNT_SLACK))
    exc = (0.0, 0.0, 0.0)
    ext = np.empty((LANES, 6))
    counter = np.zeros((LANES, 1), dtype=np.int64)
    case = np.full(LANES, -1, dtype=np.int64)
    need = np.ones(LANES, dtype=np.bool_)
    # Per lane (one column each): the state (z, ż, u, u̇, z̈, ü, stop, stuck, s, air) and
    # physical_step_case's variables; then this round's RK4 step.
    lz, lzd, lu, lud, laz, lau, ls, lhc, lzc, peak, zmax, t_end = np.zeros((12, LANES))
    lstop, lstuck, lair, in_stroke, ended, plain = np.zeros((6, LANES), dtype=np.bool_)
    step_i, ns, evals = np.zeros((3, LANES), dtype=np.int64)
    hs, kz, kv, ku, kw, sz, sv, su, sw, z1, zd1, u1, ud1, a1, b1 = np.zeros((15, LANES))
    nxt = first
    while True:
        busy = False
        for ln in range(LANES):
            if need[ln]:
                need[ln] = False
                case[ln] = -1
                if nxt < n:
                    c = nxt
                    nxt += stride
                    p = params[c]
                    case[ln] = c
                    state = _phys_initial(p, q, exc, z0s[c], zd0s[c], u0s[c], ud0s[c], 0.0)
                    (
                        lz[ln], lzd[ln], lu[ln], lud[ln], laz[ln], lau[ln], lstop[ln], lstuck[ln],
                        ls[ln], lair[ln],
                    ) = state  # fmt: skip
                    lhc[ln] = _contact_step(p, q)
                    lzc[ln] = p[I_ZC]
                    evals[ln] = 1
                    counter[ln, 0] = 0
                    _phys_step_ext(ext[ln])
                    peak[ln] = abs(p[I_MASS] * (g - laz[ln] - lau[ln]))
                    in_stroke[ln] = zd0s[c] > 0.0
                    ended[ln] = False
                    zmax[ln] = z0s[c]
                    t_end[ln] = 0.0
                    ns[ln] = 0
                    step_i[ln] = 0
            if case[ln] >= 0:
                busy = True
        if not busy:
            return
        # The step of every slipping lane, the stages of all lanes together (one mass: the
        # u terms zero, as in _phys_rk4).
        for ln in range(LANES):
            plain[ln] = False
            if case[ln] < 0 or lstuck[ln] or step_i[ln] >= nmax:
                continue
            t = step_i[ln] * h
            hs[ln] = (t + h) - t
            if hs[ln] > 0.0:
                plain[ln] = True
                if not two:
                    lu[ln] = 0.0
                    lud[ln] = 0.0
                    lau[ln] = 0.0
                kz[ln] = lzd[ln]
                kv[ln] = laz[ln]
                ku[ln] = lud[ln]
                kw[ln] = lau[ln]
                sz[ln], sv[ln], su[ln], sw[ln] = kz[ln], kv[ln], ku[ln], kw[ln]
        for st in range(4):
            for ln in range(LANES):
                if not plain[ln]:
                    continue
                zz, vv, uu, ww = _phys_stage_point(
                    st, False, lz[ln], lzd[ln], lu[ln], lud[ln], hs[ln], kz[ln], kv[ln], ku[ln],
                    kw[ln], sz[ln], sv[ln], su[ln], sw[ln],
                )  # fmt: skip
                air = lair[ln] and two
                a, b = _phys_acc(
                    params[case[ln]], q, ls[ln], lstop[ln], False, air, zz, vv, uu, ww, 0.0
                )
                if st < 3:
                    kz[ln], kv[ln], ku[ln], kw[ln], sz[ln], sv[ln], su[ln], sw[ln] = (
                        _phys_stage_accumulate(
                            st, False, vv, ww, a, b, sz[ln], sv[ln], su[ln], sw[ln]
                        )
                    )
                elif two:
                    z1[ln], zd1[ln], u1[ln], ud1[ln], a1[ln], b1[ln] = zz, vv, uu, ww, a, b
                else:
                    z1[ln], zd1[ln], u1[ln], ud1[ln], a1[ln], b1[ln] = zz, vv, 0.0, 0.0, a, 0.0
        # Each lane's step: the plain one taken, or the step again with its events; then
        # physical_step_case's bookkeeping of the stroke.
        for ln in range(LANES):
            c = case[ln]
            if c < 0:
                continue
            p = params[c]
            m = p[I_MASS]
            i = step_i[ln]
            finished = i >= nmax
            if not finished:
                t = i * h
                ns[ln] += 1  # the sample at t (not recorded)
                start = (
                    lz[ln], lzd[ln], lu[ln], lud[ln], laz[ln], lau[ln], lstop[ln], lstuck[ln],
                    ls[ln], lair[ln],
                )  # fmt: skip
                stroke = in_stroke[ln] and not ended[ln]
                before = (ext[ln, 4], ext[ln, 5])
                track = stroke or two
                ft = NO_EVENT
                if plain[ln] and two:
                    ft = _tyre_event(
                        q, lu[ln], lud[ln], lau[ln], u1[ln], ud1[ln], b1[ln], lair[ln], hs[ln]
                    )
                if (
                    plain[ln]
                    and ft == NO_EVENT
                    and ls[ln] * zd1[ln] > 0.0
                    and not _stop_crossed(lstop[ln], lzc[ln], z1[ln])
                    and not _phys_touches(p, lz[ln], lzd[ln], z1[ln], zd1[ln], hs[ln])
                ):
                    if track:
                        _phys_track_z(ext[ln], lz[ln], lzd[ln], z1[ln], zd1[ln], hs[ln])
                        if two:
                            _tyre_track(q, ext[ln], lair[ln], hs[ln], u1[ln], ud1[ln])
                    state = (
                        z1[ln], zd1[ln], u1[ln], ud1[ln], a1[ln], b1[ln], lstop[ln], lstuck[ln],
                        ls[ln], lair[ln],
                    )  # fmt: skip
                    evals[ln] += 4
                else:
                    state, ev, _sl = _phys_advance_call(
                        p, q, exc, t, h, start, 0.0, 0.0, ext[ln], track, lhc[ln]
                    )
                    evals[ln] += ev
                (
                    lz[ln], lzd[ln], lu[ln], lud[ln], laz[ln], lau[ln], lstop[ln], lstuck[ln],
                    ls[ln], lair[ln],
                ) = state  # fmt: skip
                step_i[ln] = i + 1
                finished = i + 1 >= nmax
                if stroke:
                    if state[1] > 0.0 and not state[7]:
                        peak[ln] = max(peak[ln], abs(m * (g - state[4] - state[5])))
                    else:
                        length, end, ev = _phys_stroke_end(
                            p, q, exc, t, h, start, ext[ln], lhc[ln], counter[ln], two,
                            stop_at_stroke_end, before,
                        )  # fmt: skip
                        evals[ln] += ev
                        peak[ln] = max(peak[ln], abs(m * (g - end[4] - end[5])))
                        t_end[ln] = t + length
                        ended[ln] = True
                        zmax[ln] = max(ext[ln, 3], end[0])
                        if stop_at_stroke_end:
                            ns[ln] += 1
                            finished = True
            if not finished:
                continue
            if not (ended[ln] and stop_at_stroke_end):
                ns[ln] += 1
            if in_stroke[ln] and not ended[ln]:
                zmax[ln] = ext[ln, 3]
            min_tyre = ext[ln, 5] if two else np.nan
            result = (
                peak[ln], zmax[ln], t_end[ln], ended[ln], evals[ln] + counter[ln, 0], ns[ln],
                ext[ln, 4], min_tyre,
            )  # fmt: skip
            _write_physical_step(out, c, result)
            need[ln] = True


@njit_cached(parallel=True)
def physical_step_grid(
    params, q, z0s, zd0s, u0s, ud0s, h, t_max, stop_at_stroke_end, record, recs, threads
):
    """Many physical step responses in parallel; columns as :func:`step_grid` (STEP_*), then
    the time off the ground (PSTEP_AIRBORNE, s) and the smallest tyre force in contact
    (PSTEP_MIN_TYRE, N). Recorded, one case per thread iteration
    (:func:`physical_step_case`); else each of ``threads`` threads takes every
    ``threads``-th case, :data:`LANES` at a time (:func:`_phys_step_lanes`), each case's
    row the one :func:`physical_step_case` gives alone, to the bit."""
    n = z0s.shape[0]
    out = np.empty((n, N_PSTEP_OUT))
    if record:
        for c in prange(n):
            result = physical_step_case(
                params[c], q, z0s[c], zd0s[c], u0s[c], ud0s[c], h, t_max, stop_at_stroke_end,
                record, recs[c],
            )  # fmt: skip
            _write_physical_step(out, c, result)
        return out
    threads = min(threads, n)
    for g in prange(threads):
        _phys_step_lanes(
            params, q, z0s, zd0s, u0s, ud0s, h, t_max, stop_at_stroke_end, np.int64(g),
            np.int64(threads), out,
        )  # fmt: skip
    return out
