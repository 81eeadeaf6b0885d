"""Damper force of the Works Performance rear shock absorber (thesis §2.2.2, eqs. 2.19–2.37).

Sign convention as in :mod:`.fork`: ``z`` from full extension, compression positive; a positive
force resists compression; ``Δp = p_a − p_b`` is the pressure drop from the accumulator side
``a`` (full piston area) to the rod side ``b``; it is positive in compression.

Model
-----
* Flow through the piston (incompressible, eq. 2.21): ``Q = ż (A_p − A_r)``.
* Orifice 1, always open (eqs. 2.6, 2.27): ``Q1 = C_d Â1* sgn(Δp) √(2|Δp|/ρ)``.
* Orifice 2 behind a check valve, compression only (eq. 2.28).
* Orifices 3 and 4, ball relief valves, compression only (eqs. 2.29–2.37): flow
  ``Q_j = π d_j u_j C_d √(2Δp/ρ)`` with the lift ``0 ≤ u_j ≤ u_j,max = d_j/4`` (the lift at
  which the curtain area ``π d_j u`` equals the orifice area ``π d_j²/4``). The three stages are
  the seat (stage 1, ``u = 0``), the free valve (stage 2) and the stop (stage 3, ``u = u_max``).
  In stage 2 the ball is a mass–spring–damper (eq. 2.31/2.35),
  ``m_j ü_j + c_j u̇_j + k_j (u_j,i + u_j) = Δp A_vj``, where the spring preload ``k_j u_j,i``
  is written out (the thesis leaves it implicit in its stage thresholds ``k_j u_j,i / Â_j*``).
  The seat and the stop are inelastic: the ball stays there while the net force presses it on.
* A laminar leakage past the piston band, ``Q_leak = G_leak Δp`` (assumed small; it makes the
  flow balance smooth at ``Δp = 0``).
* Flow balance (eq. 2.26) ``Q = Q1 + Q2 + Q3 + Q4 + Q_leak`` for ``Δp`` at every time step,
  by bracketed root finding (Brent's method: :func:`scipy.optimize.brentq`, and in the
  compiled time loop of :func:`simulate` SciPy's algorithm written out): the sum is strictly
  increasing in ``Δp``, also with the valve positions of the step, which are advanced by
  backward Euler and so also increase with ``Δp``.
* Gas accumulator (eqs. 2.23–2.25): ``F = Δp (A_p − A_r) + [MRT/(V0 − A_r z) − p_at] A_r``.
  In extension only orifice 1 (and the leakage) carry the flow, which gives eq. 2.24.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from suspension_lib._roots import brentq
from suspension_lib.params import ParameterError
from suspension_lib.params.dampers import DamperParams, spec

__all__ = [
    "ShockParams",
    "ShockSimulation",
    "gas_force",
    "orifice_flows",
    "pressure_drop",
    "quasi_static_force",
    "simulate",
    "steady_valve_lift",
]

VALVES = (3, 4)


@dataclass(frozen=True)
class ShockParams(DamperParams):
    """Geometry, valves and gas of the rear shock absorber, SI units (thesis §2.2.2).

    Build it with :meth:`load` (bundled ``works_shock``), :meth:`from_yaml` or
    :meth:`from_mapping`. A valve mass of 0 makes that valve quasi-static.

    Examples
    --------
    >>> from suspension_lib.dampers.shock import ShockParams
    >>> p = ShockParams.load()
    >>> round(p.annulus_area_m2 * 1e4, 3)  # cm²
    9.39
    >>> v = p.valve(3)
    >>> round(v["cracking_pressure"] / 1e5, 2)  # bar
    7.1
    """

    DEFAULT_SET = "works_shock"

    piston_diameter_m: float = field(metadata=spec("m", "Piston (bore) diameter, A_p (2.19)."))
    rod_diameter_m: float = field(metadata=spec("m", "Piston-rod diameter, A_r (2.19)."))
    orifice_1_area_m2: float = field(metadata=spec("m²", "Always-open orifice Â1* (2.22, 2.27)."))
    orifice_2_area_m2: float = field(
        metadata=spec("m²", "Check-valve orifice Â2*, compression only (2.28).", strict=False)
    )
    discharge_coefficient: float = field(metadata=spec("1", "Orifice discharge coefficient C_d."))
    density_kg_per_m3: float = field(metadata=spec("kg/m³", "Oil density ρ."))
    leakage_conductance_m3_per_Pa_s: float = field(
        metadata=spec("m³/(Pa·s)", "Laminar leakage past the piston band, Q = G Δp.", strict=False)
    )
    valve3_orifice_diameter_m: float = field(
        metadata=spec("m", "Orifice diameter d3 of relief valve 3 (Â3* = π d3²/4, u_max = d3/4).")
    )
    valve3_ball_area_m2: float = field(
        metadata=spec("m²", "Area A_v3 the pressure acts on (2.31).")
    )
    valve3_spring_rate_N_per_m: float = field(metadata=spec("N/m", "Spring rate k3 (2.31)."))
    valve3_preload_m: float = field(
        metadata=spec("m", "Spring preload u3,i (stage thresholds, §2.2.2).", strict=False)
    )
    valve3_mass_kg: float = field(
        metadata=spec("kg", "Moving mass m3 of valve 3; 0 = quasi-static (2.31).", strict=False)
    )
    valve3_damping_N_s_per_m: float = field(
        metadata=spec("N·s/m", "Damping c3 of valve 3 (2.31).", strict=False)
    )
    valve4_orifice_diameter_m: float = field(metadata=spec("m", "Orifice diameter d4 of valve 4."))
    valve4_ball_area_m2: float = field(metadata=spec("m²", "Area A_v4 (2.35)."))
    valve4_spring_rate_N_per_m: float = field(metadata=spec("N/m", "Spring rate k4 (2.35)."))
    valve4_preload_m: float = field(metadata=spec("m", "Spring preload u4,i.", strict=False))
    valve4_mass_kg: float = field(
        metadata=spec("kg", "Moving mass m4; 0 = quasi-static.", strict=False)
    )
    valve4_damping_N_s_per_m: float = field(
        metadata=spec("N·s/m", "Damping c4 of valve 4 (2.35).", strict=False)
    )
    gas_constant_J: float = field(
        metadata=spec("J", "Isothermal gas constant MRT = p̂V of the accumulator (2.24).")
    )
    gas_volume_m3: float = field(metadata=spec("m³", "Gas volume V0 at full extension (2.23)."))
    atmospheric_pressure_Pa: float = field(metadata=spec("Pa", "Atmospheric pressure p_at (2.24)."))
    rig_mean_position_m: float = field(
        metadata=spec("m", "Mean position of the rig's stroke, from full extension.", strict=False)
    )

    def _check(self) -> None:
        if not self.rod_diameter_m < self.piston_diameter_m:
            raise ParameterError("rod_diameter_m: must be smaller than piston_diameter_m")

    # -- derived -------------------------------------------------------------------------
    @property
    def piston_area_m2(self) -> float:
        """Piston area ``A_p``, m²."""
        return math.pi / 4 * self.piston_diameter_m**2

    @property
    def rod_area_m2(self) -> float:
        """Rod area ``A_r``, m²."""
        return math.pi / 4 * self.rod_diameter_m**2

    @property
    def annulus_area_m2(self) -> float:
        """Effective piston area ``A_p − A_r`` of the flow balance (eq. 2.21), m²."""
        return self.piston_area_m2 - self.rod_area_m2

    def valve(self, j: int) -> dict[str, float]:
        """Data of relief valve ``j`` (3 or 4) with the derived orifice area, lift and stages.

        Keys: ``d``, ``area`` (A_v), ``k``, ``preload``, ``mass``, ``damping``, ``orifice_area``
        (Â* = π d²/4), ``max_lift`` (d/4), ``cracking_pressure`` (k u_i / A_v, end of stage 1),
        ``full_open_pressure`` (k (u_i + u_max) / A_v, start of stage 3), SI.
        """
        if j not in VALVES:
            raise ValueError(f"valve must be 3 or 4 (got {j})")
        g = {n: getattr(self, f"valve{j}_{n}") for n in ("orifice_diameter_m", "ball_area_m2")}
        d, area = g["orifice_diameter_m"], g["ball_area_m2"]
        k = getattr(self, f"valve{j}_spring_rate_N_per_m")
        ui = getattr(self, f"valve{j}_preload_m")
        umax = d / 4.0
        return {
            "d": d,
            "area": area,
            "k": k,
            "preload": ui,
            "mass": getattr(self, f"valve{j}_mass_kg"),
            "damping": getattr(self, f"valve{j}_damping_N_s_per_m"),
            "orifice_area": math.pi * d**2 / 4.0,
            "max_lift": umax,
            "cracking_pressure": k * ui / area,
            "full_open_pressure": k * (ui + umax) / area,
        }


# --- flows and pressure ------------------------------------------------------------------------


def _constants(p: ShockParams) -> tuple[float, float, float, float, float, float, float]:
    """The flow laws' data as a tuple (C_d, ρ, Â1*, Â2*, d3, d4, G_leak), SI: what
    :func:`_flows_at` and :func:`_bracket_at` read, in Python and in the compiled loop."""
    return (
        p.discharge_coefficient,
        p.density_kg_per_m3,
        p.orifice_1_area_m2,
        p.orifice_2_area_m2,
        p.valve3_orifice_diameter_m,
        p.valve4_orifice_diameter_m,
        p.leakage_conductance_m3_per_Pa_s,
    )


def orifice_flows(p: ShockParams, dp: float, u3: float = 0.0, u4: float = 0.0) -> dict[str, float]:
    """Flow through each path at pressure drop ``Δp`` and valve lifts ``u3``, ``u4``, m³/s.

    Eqs. 2.27, 2.28, 2.32/2.33 and 2.36/2.37; positive from side ``a`` to side ``b``.
    Returns keys ``Q1``, ``Q2``, ``Q3``, ``Q4``, ``Q_leak`` and ``Q`` (their sum).

    Examples
    --------
    >>> from suspension_lib.dampers.shock import ShockParams, orifice_flows
    >>> p = ShockParams.load()
    >>> q = orifice_flows(p, 5e5)
    >>> sorted(q)
    ['Q', 'Q1', 'Q2', 'Q3', 'Q4', 'Q_leak']
    >>> q["Q3"], q["Q4"]
    (0.0, 0.0)
    >>> round(q["Q"] * 1e6, 2)  # cm³/s
    202.2
    """
    q1, q2, q3, q4, ql = q = _flows(p, dp, u3, u4)
    return {"Q1": q1, "Q2": q2, "Q3": q3, "Q4": q4, "Q_leak": ql, "Q": _total(q)}


def _flows(
    p: ShockParams, dp: float, u3: float, u4: float
) -> tuple[float, float, float, float, float]:
    """(Q1, Q2, Q3, Q4, Q_leak) of :func:`orifice_flows` as a tuple, m³/s."""
    return _flows_at(_constants(p), dp, u3, u4)


def _flows_at(
    c: tuple[float, float, float, float, float, float, float], dp: float, u3: float, u4: float
) -> tuple[float, float, float, float, float]:
    """:func:`_flows` on the data :func:`_constants` (no attribute lookups: the solvers call
    it millions of times; compiled as it is for :func:`simulate`)."""
    cd, rho, a1, a2, d3, d4, leak = c
    s = cd * math.sqrt(2.0 * abs(dp) / rho)  # C_d √(2|Δp|/ρ), m/s
    q1 = math.copysign(a1 * s, dp)
    if dp > 0:
        q2 = a2 * s
        q3 = math.pi * d3 * min(max(u3, 0.0), d3 / 4) * s
        q4 = math.pi * d4 * min(max(u4, 0.0), d4 / 4) * s
    else:
        q2 = q3 = q4 = 0.0
    ql = leak * dp
    return q1, q2, q3, q4, ql


def _total(q: tuple[float, float, float, float, float]) -> float:
    """The net flow ``Q1 + Q2 + Q3 + Q4 + Q_leak`` of :func:`_flows`, m³/s."""
    return q[0] + q[1] + q[2] + q[3] + q[4]


def _bracket(p: ShockParams, q: float) -> tuple[float, float]:
    """Bracket of the flow-balance root for piston flow ``q`` (orifice 1 alone bounds it)."""
    return _bracket_at(_constants(p), q, 2.0)


def _bracket_at(
    c: tuple[float, float, float, float, float, float, float], q: float, two: float
) -> tuple[float, float]:
    """:func:`_bracket` on the data :func:`_constants`; ``two`` is 2.0, passed at run time so
    that compiled, ``x ** two`` is C's ``pow`` as Python's ``x ** 2`` is (not ``x * x``)."""
    cd, rho, a1 = c[0], c[1], c[2]
    leak = c[6]
    bound = 0.5 * rho * (q / (cd * a1)) ** two
    if leak > 0:
        bound = min(bound, abs(q) / leak)
    bound = bound * (1.0 + 1e-9) + 1e-12
    return (0.0, bound) if q > 0 else (-bound, 0.0)


#: Tolerances of the flow balance's root: ``Δp`` within ``xtol + rtol·|Δp|``, Pa.
BALANCE_XTOL_PA, BALANCE_RTOL = 1e-9, 1e-12


def _solve(balance: Any, p: ShockParams, q: float) -> float:
    if q == 0.0:
        return 0.0
    lo, hi = _bracket(p, q)
    return float(brentq(balance, lo, hi, xtol=BALANCE_XTOL_PA, rtol=BALANCE_RTOL, maxiter=200))


def pressure_drop(p: ShockParams, zdot: float, u3: float = 0.0, u4: float = 0.0) -> float:
    """Solve the flow balance ``ż (A_p − A_r) = Σ Q_i(Δp)`` (eqs. 2.21, 2.26) for ``Δp``, Pa.

    Valve lifts are held at ``u3``, ``u4``. Bracketed root finding (``brentq``) on a bracket
    bounded by orifice 1 alone; the balance is strictly increasing in ``Δp``.

    Examples
    --------
    >>> from suspension_lib.dampers.shock import ShockParams, pressure_drop
    >>> p = ShockParams.load()
    >>> round(pressure_drop(p, 0.2) / 1e5, 3), round(pressure_drop(p, -0.2) / 1e5, 3)  # bar
    (4.315, -6.605)
    """
    q = zdot * p.annulus_area_m2
    return _solve(lambda dp: orifice_flows(p, dp, u3, u4)["Q"] - q, p, q)


def steady_valve_lift(p: ShockParams, j: int, dp: float) -> float:
    """Quasi-static lift of relief valve ``j`` at ``Δp``: ``clip(Δp A_v / k − u_i, 0, u_max)``, m.

    Stage 1 below ``k u_i / A_v``, stage 3 above ``k (u_i + u_max) / A_v`` (§2.2.2).

    Examples
    --------
    >>> from suspension_lib.dampers.shock import ShockParams, steady_valve_lift
    >>> p = ShockParams.load()
    >>> [round(steady_valve_lift(p, 3, dp) * 1e3, 4) for dp in (0.0, 2e6, 1e8)]  # mm
    [0.0, 1.905, 1.905]
    """
    v = p.valve(j)
    return min(max(dp * v["area"] / v["k"] - v["preload"], 0.0), v["max_lift"])


def quasi_static_force(p: ShockParams, z: float, zdot: float) -> tuple[float, float, float, float]:
    """Damper force with quasi-static valves (steady flow, no valve inertia), N.

    Returns ``(F, Δp, u3, u4)``: ``Δp`` solves the flow balance with the valve lifts that the
    pressure itself sets (:func:`steady_valve_lift`), again by ``brentq``; ``F`` from eq. 2.25.

    Examples
    --------
    >>> from suspension_lib.dampers.shock import ShockParams, quasi_static_force
    >>> p = ShockParams.load()
    >>> f, dp, u3, u4 = quasi_static_force(p, p.rig_mean_position_m, 0.5)
    >>> round(f, 1), round(dp / 1e5, 2)
    (288.6, 1.79)
    """
    q = zdot * p.annulus_area_m2

    def balance(dp: float) -> float:
        return (
            orifice_flows(p, dp, steady_valve_lift(p, 3, dp), steady_valve_lift(p, 4, dp))["Q"] - q
        )

    dp = _solve(balance, p, q)
    u3, u4 = steady_valve_lift(p, 3, dp), steady_valve_lift(p, 4, dp)
    return float(dp * p.annulus_area_m2 + gas_force(p, z)), dp, u3, u4


def gas_force(p: ShockParams, z: ArrayLike) -> NDArray[np.float64] | float:
    """Accumulator force ``[MRT/(V0 − A_r z) − p_at] A_r`` (eqs. 2.23–2.25), N.

    Raises
    ------
    ParameterError
        If the rod would exhaust the gas volume.

    Examples
    --------
    >>> from suspension_lib.dampers.shock import ShockParams, gas_force
    >>> p = ShockParams.load()
    >>> round(gas_force(p, 0.0), 2)
    110.9
    >>> gas_force(p, [0.0, 0.05]).round(2)
    array([110.9 , 156.47])
    """
    zz = np.asarray(z, dtype=float)
    volume = p.gas_volume_m3 - p.rod_area_m2 * zz
    if np.any(volume <= 0):
        raise ParameterError(
            f"gas_volume_m3: the gas is exhausted at z = {float(np.max(zz)):.4g} m"
        )
    out = (p.gas_constant_J / volume - p.atmospheric_pressure_Pa) * p.rod_area_m2
    return float(out) if out.ndim == 0 else out


# --- time simulation ------------------------------------------------------------------------


@dataclass
class ShockSimulation:
    """Time history of a shock simulation (arrays of one length, SI).

    Attributes: ``t``, ``z``, ``zdot``, ``force``, ``gas_force``, ``dp`` (Δp), ``u3``, ``u4``
    (valve lifts), ``v3``, ``v4`` (valve velocities), ``Q1`` … ``Q4``, ``Q_leak`` and ``Q_piston``
    (= ż (A_p − A_r)).

    Examples
    --------
    >>> import numpy as np
    >>> from suspension_lib.dampers.shock import ShockParams, simulate
    >>> t = np.linspace(0.0, 0.01, 101)
    >>> sim = simulate(ShockParams.load(), t, 0.05 + 0.1 * t, np.full_like(t, 0.1))
    >>> sim.force.shape, bool(sim.u3.max() >= 0.0)
    ((101,), True)
    """

    t: NDArray[np.float64]
    z: NDArray[np.float64]
    zdot: NDArray[np.float64]
    force: NDArray[np.float64]
    gas_force: NDArray[np.float64]
    dp: NDArray[np.float64]
    u3: NDArray[np.float64]
    u4: NDArray[np.float64]
    v3: NDArray[np.float64]
    v4: NDArray[np.float64]
    Q1: NDArray[np.float64]
    Q2: NDArray[np.float64]
    Q3: NDArray[np.float64]
    Q4: NDArray[np.float64]
    Q_leak: NDArray[np.float64]
    Q_piston: NDArray[np.float64]


def _valve_dynamics(v: dict[str, float]) -> tuple[float, float, float, float, float, float]:
    """The data :func:`_valve_step` uses, from :meth:`ShockParams.valve`: mass, damping, k,
    A_v, preload u_i and max lift (SI), as a tuple (no dict lookups per step)."""
    return v["mass"], v["damping"], v["k"], v["area"], v["preload"], v["max_lift"]


def _valve_step(
    v: tuple[float, float, float, float, float, float], u: float, w: float, dp: float, dt: float
) -> tuple[float, float]:
    """Backward-Euler step of ``m ü + c u̇ + k (u_i + u) = Δp A_v`` with the seat and the stop.

    ``v`` is :func:`_valve_dynamics` of the valve. Returns the new lift and velocity; the lift
    is a non-decreasing function of ``Δp``.
    """
    m, c, k, area, preload, max_lift = v
    drive = max(dp, 0.0) * area - k * (preload + u)
    w_new = (drive + m * w / dt) / (m / dt + c + k * dt)
    u_new = u + dt * w_new
    if u_new <= 0.0:
        return 0.0, 0.0
    if u_new >= max_lift:
        return max_lift, 0.0
    return u_new, w_new


# --- the compiled time loop ---------------------------------------------------------------
#
# simulate() solves a flow balance at every time step by Brent's method: 2.4 million balance
# evaluations in chapter 3, each a few microseconds of Python (issue #15). The loop below is
# compiled with numba. It evaluates the same functions (_flows_at, _total, _valve_step,
# _bracket_at, compiled from their Python source) and finds the root by SciPy's algorithm
# (scipy/optimize/Zeros/brentq.c, written out in _balance_root: the same iterates), so every
# value is the one the Python loop gave, to the bit (tests/test_dampers.py compares them).

_BALANCE_OK, _BALANCE_SIGN, _BALANCE_NAN, _BALANCE_NO_CONVERGENCE = range(4)
_compiled_loop: Any = None
# Set by _simulate_kernel() before it compiles the loop that calls them.
_flows_jit: Any = None
_total_jit: Any = None
_valve_step_jit: Any = None
_bracket_jit: Any = None
_balance_jit: Any = None
_root_jit: Any = None


def _balance(x: float, c: Any, v3: Any, v4: Any, lifts: Any, dt: float, q: float) -> float:
    """Net flow at ``Δp = x`` minus the piston's: the valves advanced from ``lifts`` (u3, w3,
    u4, w4) over ``dt`` at that ``Δp`` (``dt = 0``: held at u3, u4), m³/s."""
    if dt > 0.0:
        a3 = _valve_step_jit(v3, lifts[0], lifts[1], x, dt)[0]
        a4 = _valve_step_jit(v4, lifts[2], lifts[3], x, dt)[0]
    else:
        a3, a4 = lifts[0], lifts[2]
    return _total_jit(_flows_jit(c, x, a3, a4)) - q


def _balance_root(
    c: Any, v3: Any, v4: Any, lifts: Any, dt: float, q: float, xtol: float, rtol: float,
    maxiter: int, two: float,
) -> tuple[float, int]:  # fmt: skip
    """The root of :func:`_balance` in the bracket :func:`_bracket_at`, by SciPy's brentq
    (its C code, statement for statement); returns (Δp, outcome)."""
    if q == 0.0:
        return 0.0, _BALANCE_OK
    xpre, xcur = _bracket_jit(c, q, two)
    xblk = 0.0
    fblk = 0.0
    spre = 0.0
    scur = 0.0
    fpre = _balance_jit(xpre, c, v3, v4, lifts, dt, q)
    if fpre != fpre:
        return xpre, _BALANCE_NAN
    fcur = _balance_jit(xcur, c, v3, v4, lifts, dt, q)
    if fcur != fcur:
        return xcur, _BALANCE_NAN
    if fpre == 0.0:
        return xpre, _BALANCE_OK
    if fcur == 0.0:
        return xcur, _BALANCE_OK
    # signbit() of C: neither value is zero or NaN here, nor in the loop's test below.
    if (fpre < 0.0) == (fcur < 0.0):
        return 0.0, _BALANCE_SIGN
    for _ in range(maxiter):
        if fpre != 0.0 and fcur != 0.0 and (fpre < 0.0) != (fcur < 0.0):
            xblk = xpre
            fblk = fpre
            spre = scur = xcur - xpre
        if abs(fblk) < abs(fcur):
            xpre = xcur
            xcur = xblk
            xblk = xpre
            fpre = fcur
            fcur = fblk
            fblk = fpre
        delta = (xtol + rtol * abs(xcur)) / 2
        sbis = (xblk - xcur) / 2
        if fcur == 0.0 or abs(sbis) < delta:
            return xcur, _BALANCE_OK
        if abs(spre) > delta and abs(fcur) < abs(fpre):
            if xpre == xblk:
                stry = -fcur * (xcur - xpre) / (fcur - fpre)  # interpolate
            else:
                dpre = (fpre - fcur) / (xpre - xcur)  # extrapolate
                dblk = (fblk - fcur) / (xblk - xcur)
                stry = -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            if 2 * abs(stry) < min(abs(spre), 3 * abs(sbis) - delta):
                spre = scur  # a good short step
                scur = stry
            else:
                spre = sbis  # bisect
                scur = sbis
        else:
            spre = sbis  # bisect
            scur = sbis
        xpre = xcur
        fpre = fcur
        if abs(scur) > delta:
            xcur += scur
        else:
            xcur += delta if sbis > 0 else -delta
        fcur = _balance_jit(xcur, c, v3, v4, lifts, dt, q)
        if fcur != fcur:
            return xcur, _BALANCE_NAN
    return xcur, _BALANCE_NO_CONVERGENCE


def _simulate_loop(
    c: Any, v3: Any, v4: Any, area: float, t: np.ndarray, zdot: np.ndarray, start: Any,
    xtol: float, rtol: float, two: float,
) -> tuple[np.ndarray, int, int]:  # fmt: skip
    """The time loop of :func:`simulate`: rows Δp, u3, u4, v3, v4, Q1 … Q4, Q_leak; the
    outcome and the step of the first failed root (else -1)."""
    n = t.size
    out = np.zeros((10, n))
    u3, w3, u4, w4 = start
    for i in range(n):
        q = zdot[i] * area
        dt = t[i] - t[i - 1] if i > 0 else 0.0  # the first step holds the valves at u0
        old = (u3, w3, u4, w4)
        dp, outcome = _root_jit(c, v3, v4, old, dt, q, xtol, rtol, 200, two)
        if i > 0:
            u3, w3 = _valve_step_jit(v3, old[0], old[1], dp, dt)
            u4, w4 = _valve_step_jit(v4, old[2], old[3], dp, dt)
        if outcome != _BALANCE_OK:
            return out, outcome, i
        q1, q2, q3, q4, ql = _flows_jit(c, dp, u3, u4)
        out[0, i] = dp
        out[1, i] = u3
        out[2, i] = u4
        out[3, i] = w3
        out[4, i] = w4
        out[5, i] = q1
        out[6, i] = q2
        out[7, i] = q3
        out[8, i] = q4
        out[9, i] = ql
    return out, _BALANCE_OK, -1


def _simulate_kernel() -> Any:
    """:func:`_simulate_loop` compiled (numba, cached on disk; at the first simulation)."""
    global _compiled_loop, _flows_jit, _total_jit, _valve_step_jit, _bracket_jit
    global _balance_jit, _root_jit
    if _compiled_loop is None:
        import numba

        jit = numba.njit(cache=True)
        _flows_jit, _total_jit = jit(_flows_at), jit(_total)
        _valve_step_jit, _bracket_jit = jit(_valve_step), jit(_bracket_at)
        _balance_jit = jit(_balance)
        _root_jit = jit(_balance_root)
        _compiled_loop = jit(_simulate_loop)
    return _compiled_loop


def simulate(
    p: ShockParams,
    t: ArrayLike,
    z: ArrayLike,
    zdot: ArrayLike,
    u0: tuple[float, float] = (0.0, 0.0),
    v0: tuple[float, float] = (0.0, 0.0),
) -> ShockSimulation:
    """Integrate the valve dynamics along a prescribed stroke ``z(t)``, ``ż(t)``.

    The states are the lifts and velocities of valves 3 and 4 (eqs. 2.31, 2.35). Each step
    advances the valves by backward Euler over ``t[n] → t[n+1]`` and solves the flow balance
    (eq. 2.26) for ``Δp`` at ``t[n+1]`` by ``brentq`` with the valve lifts of that step, which
    depend monotonically on ``Δp``; the force follows from eq. 2.25.

    Parameters
    ----------
    p : ShockParams
    t, z, zdot : array_like
        Increasing times (s), displacement (m) and velocity (m/s) of the driven end.
    u0, v0 : tuple of float, optional
        Initial lifts (m) and velocities (m/s) of valves 3 and 4; seated at rest by default.

    Returns
    -------
    ShockSimulation

    Examples
    --------
    >>> import numpy as np
    >>> from suspension_lib.dampers.shock import ShockParams, simulate
    >>> p = ShockParams.load()
    >>> t = np.linspace(0.0, 0.01, 101)
    >>> sim = simulate(p, t, p.rig_mean_position_m + 0.3 * t, np.full_like(t, 0.3))
    >>> round(float(sim.force[-1]), 1), round(float(sim.dp[-1]) / 1e5, 2)
    (303.2, 1.93)
    """
    t = np.asarray(t, dtype=float)
    z = np.asarray(z, dtype=float)
    zdot = np.asarray(zdot, dtype=float)
    n = t.size
    if z.shape != t.shape or zdot.shape != t.shape:
        raise ValueError("t, z and zdot must have the same shape")
    if n > 1 and np.any(np.diff(t) <= 0):
        raise ValueError("t must be strictly increasing")
    valves = (_valve_dynamics(p.valve(3)), _valve_dynamics(p.valve(4)))
    area = p.annulus_area_m2
    start = (float(u0[0]), float(v0[0]), float(u0[1]), float(v0[1]))
    out, outcome, at = _simulate_kernel()(
        _constants(p), *valves, area, t, zdot, start, BALANCE_XTOL_PA, BALANCE_RTOL, 2.0
    )
    if outcome != _BALANCE_OK:
        why = {
            _BALANCE_SIGN: "f(a) and f(b) must have different signs",
            _BALANCE_NAN: "the flow balance is NaN; solver cannot continue",
            _BALANCE_NO_CONVERGENCE: "Failed to converge after 200 iterations",
        }[outcome]
        error = RuntimeError if outcome == _BALANCE_NO_CONVERGENCE else ValueError
        raise error(f"shock flow balance at step {at} (t = {t[at]:.6g} s): {why}")
    names = ("dp", "u3", "u4", "v3", "v4", "Q1", "Q2", "Q3", "Q4", "Q_leak")
    cols = {name: out[k] for k, name in enumerate(names)}
    fk = np.asarray(gas_force(p, z), dtype=float) * np.ones(n)
    force = cols["dp"] * area + fk
    return ShockSimulation(
        t=t, z=z, zdot=zdot, force=force, gas_force=fk, Q_piston=zdot * area, **cols
    )
