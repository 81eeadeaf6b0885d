"""Physically consistent damper laws beside the thesis's (issue 14).

The thesis's laws (:mod:`.fork`, :mod:`.shock`) stay for the reproduction. The laws here keep
their geometry (they subclass the thesis's parameter classes and call their helpers) and change
only what is not physical:

Fork (:class:`PhysicalForkParams`, :func:`fork_damping_force`)
    The thesis switches from the laminar law ``L ż`` (eq. 2.4) to the turbulent ``T ż|ż|``
    (eq. 2.10) at a fitted critical Reynolds number; the force then *falls* by up to 70 %. Here
    the flow splits over parallel paths that all carry flow at every speed, and each path's
    pressure drop is continuous and strictly increasing in its flow:

    * each piston-ring annulus (path 1; path 2 in compression only): friction in the gap plus
      the entrance/exit loss, in series,
      ``Δp = R_f(Q) + ρ Q² / (2 C_d² A_i²)``; ``R_f(Q) = R_lam Q`` (``R_lam = 8 μ ℓ / (π G)``,
      ``G`` the bracket of eq. 2.1, :func:`.fork.annulus_conductance`) up to the annulus's
      critical Reynolds number and ``R_lam Q_c (Q/Q_c)^{7/4}`` (Blasius) above it, continuous
      at ``Q_c``;
    * the damper-rod orifices (the same position regions and series areas as eqs. 2.11–2.14,
      :func:`.fork.turbulent_flow_area`): a sharp orifice whose discharge coefficient grows as
      ``C_d √(Re/Re_o)`` below the orifice's critical Reynolds number ``Re_o`` (the laminar
      orifice law ``C_d = δ √Re``) and is ``C_d`` above it.

    The pressure drop solves ``Σ Q_i(Δp) = A_p |ż|`` (eq. 2.3), every ``Q_i`` increasing, by
    :func:`scipy.optimize.brentq`; the damping force is ``Δp A_p``. A seal friction
    ``F_s sat(ż / v_b)`` (Coulomb with the thesis's viscous band near ``ż = 0``, §2.3 [84])
    is added to the total force.

Shock (:class:`PhysicalShockParams`, :func:`stroke_shock`)
    The thesis's orifices, check valve and ball relief valves with their dynamics
    (:func:`.shock.simulate`, unchanged) plus the seal friction the thesis names as the cause
    of its 13 % errors at 1–2 Hz (§3.2.2), ``F_s sat(ż / v_b)``.

The two critical Reynolds numbers and the discharge coefficient are bounded by the literature
ranges given in ``data/dampers/*_physical.yaml`` (:data:`LITERATURE_RANGES`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from suspension_lib._roots import brentq
from suspension_lib.dampers import fork as fork_model
from suspension_lib.dampers import rig
from suspension_lib.dampers import shock as shock_model
from suspension_lib.dampers.fork import COMPRESSION, EXTENSION, ForkDamperParams
from suspension_lib.dampers.shock import ShockParams
from suspension_lib.params import ParameterError
from suspension_lib.params.dampers import spec

__all__ = [
    "LITERATURE_RANGES",
    "PhysicalForkParams",
    "PhysicalShockParams",
    "annulus_pressure_drop",
    "fork_damping_force",
    "fork_delta_force",
    "fork_force",
    "fork_pressure_drop",
    "orifice_pressure_drop",
    "seal_friction_force",
    "shock_damping_force",
    "stroke_fork",
    "stroke_shock",
]

LITERATURE_RANGES: dict[str, tuple[float, float]] = {
    "annulus_reynolds_critical": (2000.0, 3000.0),
    "orifice_reynolds_critical": (5.0, 20.0),
    "discharge_coefficient": (0.6, 0.85),
}
"""Ranges of the literature the physical laws stay within (sources in the YAML ``source:``).

Annular gaps: laminar–turbulent transition at ``Re = ρ u D_h / μ`` of about 2000–3000
(concentric annuli: Dou, Khoo & Tsai 2010, reference verified, values not read; Hanks &
Bonner 1971, not verified; the annulus range itself not verified). Pipes: about 2000–2300
(Reynolds 1883, verified). Sharp orifices: the laminar law ``C_d = δ √Re`` (δ ≈ 0.2) meets
the turbulent ``C_d ≈ 0.6`` at ``Re ≈ (0.61/0.2)² ≈ 9`` (Merritt 1967, after Wuest 1954;
checked). Discharge coefficient: sharp-edged about 0.61 (verified), short orifices up to
about 0.8 (Lichtarowicz, Duggins & Markland 1965; reference verified, the value not).
"""

_BLASIUS_EXPONENT = 1.75


def _check_range(name: str, value: float) -> None:
    lo, hi = LITERATURE_RANGES[name]
    if not lo <= value <= hi:
        raise ParameterError(
            f"{name}: must lie in the literature range {lo:g}–{hi:g} (got {value:g})"
        )


def seal_friction_force(
    friction_N: float, band_m_per_s: float, zdot: ArrayLike
) -> NDArray[np.float64]:
    """Seal friction ``F_s sat(ż / v_b)``, N: Coulomb with a viscous band (§2.3, ref. [84]).

    Continuous and non-decreasing in ``ż``; equal to ``±F_s`` for ``|ż| ≥ v_b``.

    Examples
    --------
    >>> seal_friction_force(30.0, 0.01, [-1.0, -0.005, 0.0, 0.02]).tolist()
    [-30.0, -15.0, 0.0, 30.0]
    """
    v = np.asarray(zdot, dtype=float)
    return friction_N * np.clip(v / band_m_per_s, -1.0, 1.0)


# --- fork ------------------------------------------------------------------------------------


@dataclass(frozen=True)
class PhysicalForkParams(ForkDamperParams):
    """The fork's geometry (:class:`.fork.ForkDamperParams`) plus the physical law's data.

    ``reynolds_critical`` (the thesis's switch) is kept in the file for completeness but not
    used by the physical law. Bundled set: ``betor_fork_physical``.

    Examples
    --------
    >>> p = PhysicalForkParams.load()
    >>> p.DEFAULT_SET, p.piston_area_m2 > 0
    ('betor_fork_physical', True)
    """

    DEFAULT_SET = "betor_fork_physical"

    annulus_reynolds_critical: float = field(
        metadata=spec("1", "Critical Reynolds number of the ring annuli (Blasius friction above).")
    )
    orifice_reynolds_critical: float = field(
        metadata=spec("1", "Critical Reynolds number of the rod orifices (C_d ∝ √Re below).")
    )
    seal_friction_N: float = field(
        metadata=spec("N", "Coulomb seal friction of the fork leg on the rig.", strict=False)
    )
    friction_band_m_per_s: float = field(
        metadata=spec("m/s", "Viscous band of the seal friction near ż = 0 (§2.3, [84]).")
    )

    def _check(self) -> None:
        super()._check()
        for name in LITERATURE_RANGES:
            _check_range(name, getattr(self, name))


def _hydraulic_diameter_annulus(a: float, b: float) -> float:
    return 2.0 * (a - b)


def annulus_pressure_drop(a: float, b: float, q: float, p: PhysicalForkParams) -> float:
    """Pressure drop of one piston-ring annulus at flow ``q ≥ 0``, Pa.

    ``R_lam q`` (eq. 2.1 inverted: ``R_lam = 8 μ ℓ / (π G)``) up to the critical flow
    ``Q_c`` of ``Re = ρ (Q/A) D_h / μ = Re_c`` (``D_h = 2 (a − b)``), Blasius
    ``R_lam Q_c (q/Q_c)^{7/4}`` above, plus the entrance/exit loss ``ρ q² / (2 C_d² A²)``.

    Examples
    --------
    >>> p = PhysicalForkParams.load()
    >>> a, b = p.path1_outer_radius_m, p.path1_inner_radius_m
    >>> round(annulus_pressure_drop(a, b, 1e-6, p) / 1e3, 1)  # kPa at 1 cm³/s
    1.4
    """
    return _annulus_drop(_annulus_constants(a, b, p), q, p.density_kg_per_m3)


def _annulus_constants(a: float, b: float, p: PhysicalForkParams) -> tuple[float, float, float]:
    """``R_lam`` (Pa·s/m³), ``Q_c`` (m³/s) and ``2 C_d² A²`` (m⁴) of an annulus: what
    :func:`annulus_pressure_drop` needs besides the flow (computed once per path by the
    solvers, which evaluate the drop millions of times)."""
    g = fork_model.annulus_conductance(a, b)
    area = math.pi * (a * a - b * b)
    r_lam = 8.0 * p.viscosity_Pa_s * p.ring_length_m / (math.pi * g)
    q_c = (
        p.annulus_reynolds_critical
        * p.viscosity_Pa_s
        * area
        / (p.density_kg_per_m3 * _hydraulic_diameter_annulus(a, b))
    )
    return r_lam, q_c, 2.0 * p.discharge_coefficient**2 * area**2


def _annulus_drop(constants: tuple[float, float, float], q: float, density: float) -> float:
    """:func:`annulus_pressure_drop` from :func:`_annulus_constants`, Pa."""
    r_lam, q_c, loss = constants
    friction = r_lam * q if q <= q_c else r_lam * q_c * (q / q_c) ** _BLASIUS_EXPONENT
    return friction + density * q * q / loss


def orifice_pressure_drop(area: float, q: float, p: PhysicalForkParams) -> float:
    """Pressure drop of a sharp orifice of area ``area`` at flow ``q ≥ 0``, Pa.

    ``ρ q² / (2 C_eff² A²)`` with ``C_eff = C_d min(1, √(Re/Re_o))``,
    ``Re = ρ (q/A) d / μ``, ``d = √(4A/π)``: ``ρ q max(q, Q_c) / (2 C_d² A²)``, linear
    (laminar) below the flow ``Q_c`` of ``Re = Re_o``, quadratic (eq. 2.6) above.

    Examples
    --------
    >>> p = PhysicalForkParams.load()
    >>> round(orifice_pressure_drop(2e-6, 1e-5, p) / 1e3)  # kPa at 10 cm³/s through 2 mm²
    22
    """
    return _orifice_drop(_orifice_constants(area, p), q, p.density_kg_per_m3)


def _orifice_constants(area: float, p: PhysicalForkParams) -> tuple[float, float]:
    """``Q_c`` (m³/s) and ``2 C_d² A²`` (m⁴) of an orifice (:func:`orifice_pressure_drop`)."""
    d = math.sqrt(4.0 * area / math.pi)
    q_c = p.orifice_reynolds_critical * p.viscosity_Pa_s * area / (p.density_kg_per_m3 * d)
    return q_c, 2.0 * p.discharge_coefficient**2 * area**2


def _orifice_drop(constants: tuple[float, float], q: float, density: float) -> float:
    """:func:`orifice_pressure_drop` from :func:`_orifice_constants`, Pa."""
    q_c, loss = constants
    return density * q * max(q, q_c) / loss


def _invert(drop: Any, dp: float, q_hi: float) -> float:
    """Flow at which the increasing ``drop(q)`` equals ``dp`` (``drop(0) = 0``)."""
    if dp <= 0.0:
        return 0.0
    hi = q_hi
    while drop(hi) < dp:
        hi *= 2.0
    return float(brentq(lambda q: drop(q) - dp, 0.0, hi, xtol=1e-16, rtol=1e-13, maxiter=200))


def _paths(p: PhysicalForkParams, z: float, direction: str) -> list[Any]:
    """The open paths' pressure drops ``Δp_i(q)``, with their constants computed once."""
    rho = p.density_kg_per_m3
    c1 = _annulus_constants(p.path1_outer_radius_m, p.path1_inner_radius_m, p)
    paths = [lambda q: _annulus_drop(c1, q, rho)]
    if direction == COMPRESSION and p.path2_area_m2 > 0:
        c2 = _annulus_constants(p.path2_outer_radius_m, p.path2_inner_radius_m, p)
        paths.append(lambda q: _annulus_drop(c2, q, rho))
    ring = p.path1_area_m2 + (p.path2_area_m2 if direction == COMPRESSION else 0.0)
    rod = fork_model.turbulent_flow_area(p, z, direction) - ring
    if rod > 1e-15:
        c3 = _orifice_constants(rod, p)
        paths.append(lambda q: _orifice_drop(c3, q, rho))
    return paths


def fork_pressure_drop(p: PhysicalForkParams, z: float, zdot: float) -> float:
    """Pressure drop across the piston, Pa, from ``Σ Q_i(Δp) = A_p |ż|`` over the open paths.

    Signed like ``ż`` (positive in compression). Each path's flow ``Q_i(Δp)`` inverts its
    increasing pressure drop (:func:`annulus_pressure_drop`, :func:`orifice_pressure_drop`),
    so the sum is increasing and the root (``brentq``) unique.

    Examples
    --------
    >>> p = PhysicalForkParams.load()
    >>> round(fork_pressure_drop(p, p.rig_mean_position_m, 0.2) / 1e3)  # kPa
    57
    """
    if zdot == 0.0:
        return 0.0
    direction = COMPRESSION if zdot > 0 else EXTENSION
    q = abs(zdot) * p.piston_area_m2
    paths = _paths(p, z, direction)

    def balance(dp: float) -> float:
        return sum(_invert(d, dp, q) for d in paths) - q

    hi = paths[0](q)  # path 1 alone carrying all the flow bounds the drop
    dp = float(brentq(balance, 0.0, hi * (1 + 1e-9), xtol=1e-9, rtol=1e-12, maxiter=200))
    return math.copysign(dp, zdot)


def fork_damping_force(p: PhysicalForkParams, z: ArrayLike, zdot: ArrayLike) -> NDArray[np.float64]:
    """Hydraulic damping force ``Δp A_p`` of the physical fork law, N (compression positive).

    Continuous and strictly increasing in ``ż`` at every ``z`` (the thesis's
    :func:`.fork.damping_force` is neither).

    Examples
    --------
    >>> p = PhysicalForkParams.load()
    >>> f = fork_damping_force(p, p.rig_mean_position_m, [-0.2, -0.1, 0.1, 0.2])
    >>> bool(np.all(np.diff(f) > 0))
    True
    """
    zb, vb = np.broadcast_arrays(np.asarray(z, dtype=float), np.asarray(zdot, dtype=float))
    out = np.empty(zb.shape)
    for idx in np.ndindex(zb.shape):
        out[idx] = fork_pressure_drop(p, float(zb[idx]), float(vb[idx])) * p.piston_area_m2
    return out


def fork_force(p: PhysicalForkParams, z: ArrayLike, zdot: ArrayLike) -> NDArray[np.float64]:
    """Total physical fork force: damping + seal friction + air column (eq. 2.18), N.

    Examples
    --------
    >>> p = PhysicalForkParams.load()
    >>> z = p.rig_mean_position_m
    >>> bool(fork_force(p, z, 0.0) == fork_model.air_force(p, z))
    True"""
    return (
        fork_damping_force(p, z, zdot)
        + seal_friction_force(p.seal_friction_N, p.friction_band_m_per_s, zdot)
        + fork_model.air_force(p, z)
    )


def fork_delta_force(p: PhysicalForkParams, half_stroke_m: float, frequency_hz: float) -> float:
    """ΔF (N) at mid-stroke, ``ż = ±Z ω``: damping both ways plus twice the seal friction.

    Equal to :attr:`~suspension_lib.dampers.rig.RigResult.delta_force_N` of :func:`stroke_fork`.

    Examples
    --------
    >>> p = PhysicalForkParams.load()
    >>> round(fork_delta_force(p, 0.0127, 3.0))  # Table 3.1 row 4: experiment 322.9 N
    346
    """
    v = 2.0 * math.pi * frequency_hz * half_stroke_m
    z = p.rig_mean_position_m
    f = fork_force(p, [z, z], [v, -v])
    return float(f[0] - f[1])


def stroke_fork(
    p: PhysicalForkParams,
    amplitude_m: float,
    frequency_hz: float,
    mean_position_m: float | None = None,
    points_per_cycle: int = 400,
) -> rig.RigResult:
    """One cycle of the rig (:mod:`suspension_lib.dampers.rig`'s drive) with the physical fork law.

    Parameters as :func:`~suspension_lib.dampers.rig.stroke_fork`; fewer points by default
    (each sample solves the flow split).

    Examples
    --------
    >>> p = PhysicalForkParams.load()
    >>> round(stroke_fork(p, 0.0127, 3.0).delta_force_N, 1)  # = fork_delta_force
    346.2
    """
    mean = p.rig_mean_position_m if mean_position_m is None else mean_position_m
    n = 4 * max(1, math.ceil(points_per_cycle / 4))
    t, z, zdot = rig._drive(amplitude_m, frequency_hz, mean, n)
    fk = fork_model.air_force(p, z)
    return rig.RigResult(
        "fork", amplitude_m, frequency_hz, mean, t, z, zdot, fork_force(p, z, zdot), fk
    )


# --- shock -----------------------------------------------------------------------------------


@dataclass(frozen=True)
class PhysicalShockParams(ShockParams):
    """The shock of :class:`.shock.ShockParams` plus its seal friction (§3.2.2).

    Bundled set: ``works_shock_physical``.

    Examples
    --------
    >>> p = PhysicalShockParams.load()
    >>> p.DEFAULT_SET, p.seal_friction_N >= 0.0
    ('works_shock_physical', True)
    """

    DEFAULT_SET = "works_shock_physical"

    seal_friction_N: float = field(
        metadata=spec("N", "Coulomb seal friction of the shock on the rig.", strict=False)
    )
    friction_band_m_per_s: float = field(
        metadata=spec("m/s", "Viscous band of the seal friction near ż = 0 (§2.3, [84]).")
    )

    def _check(self) -> None:
        super()._check()
        _check_range("discharge_coefficient", self.discharge_coefficient)


def shock_damping_force(p: ShockParams, zdot: float) -> float:
    """Quasi-static hydraulic force ``Δp (A_p − A_r)`` at ``ż`` (valves at their steady lift), N.

    The gas force is left out (:func:`.shock.quasi_static_force` minus :func:`.shock.gas_force`
    at the same ``z``); continuous and non-decreasing in ``ż``.

    Examples
    --------
    >>> p = PhysicalShockParams.load()
    >>> [round(shock_damping_force(p, v)) > 0 for v in (0.05, 0.2)]
    [True, True]
    """
    _, dp, _, _ = shock_model.quasi_static_force(p, p.rig_mean_position_m, zdot)
    return dp * p.annulus_area_m2


def stroke_shock(
    p: PhysicalShockParams, amplitude_m: float, frequency_hz: float, **kwargs: Any
) -> rig.RigResult:
    """One rig cycle: the thesis's valve dynamics plus seal friction.

    The valve dynamics are those of :func:`~suspension_lib.dampers.rig.stroke_shock`.

    Keyword arguments go to :func:`~suspension_lib.dampers.rig.stroke_shock`.

    Examples
    --------
    >>> p = PhysicalShockParams.load()
    >>> round(stroke_shock(p, 0.0127, 3.0, max_step_s=1e-4).delta_force_N)  # Table 3.2: 1031.9
    1046
    """
    r = rig.stroke_shock(p, amplitude_m, frequency_hz, **kwargs)
    r.force = r.force + seal_friction_force(p.seal_friction_N, p.friction_band_m_per_s, r.zdot)
    return r
