"""The single-degree-of-freedom suspension system, per fork leg (thesis §2.3, §4.3).

Model (thesis Fig. 2.10, eqs. 2.38-2.50, 4.2-4.3; Appendix II, PROGRAMS OPTF and OPTT,
subroutine DIFFUN). A mass ``m`` (absolute displacement ``x``) rides on a fork leg whose
lower end follows the base displacement ``y(t)``. The relative displacement is

    z = x - y,        z > 0 compresses the leg (and the air column),

and ``ż > 0`` is the compression stroke. Newton's law for the mass is

    m ẍ = -F(z, ż, ẋ),                                                      (2.50, 4.3)

with the suspension force ``F`` (positive when it resists compression) the sum of

* quadratic (turbulent) damping, eqs. 2.42/2.43: ``T_c ż|ż|`` while ``ż > 0``, ``T_e ż|ż|``
  otherwise (``T = T_p + T_or``; the listing's ``ASACT`` switch);
* laminar damping, eq. 2.4: ``L ż`` (0 in the thesis sets);
* the hydraulic stop, eq. 2.47: ``T_hyd ż|ż|`` while ``z ≥ Z_c``;
* the helical spring: ``k z``;
* the air spring, eqs. 2.44-2.46 as the listing codes it,
  ``F_air = A (MRT/(V0 - A z) - MRT/V0)``, referred to its value at ``z = 0`` (the listing
  subtracts the static preload, so ``p_at`` cancels and there is no gravity term);
* seal friction on the relative velocity, eq. 2.49, with its velocity band ``ε``;
* guidance-bearing friction of the test rig on the absolute velocity ``ẋ``, eq. 4.3.

The functions decorated with :func:`~suspension_lib.model._cache.kernel` are the compiled
kernels the engine (:mod:`suspension_lib.model._engine`) integrates, one per equation, each
citing it; they take the parameter vector ``p`` of :meth:`SystemParams.as_array` (order of
:data:`SYSTEM_KEYS`). :func:`forces`, :func:`air_spring_force_N` and
:func:`break_frequency_hz` are NumPy-facing views that evaluate the very same kernels, so a
test of a component tests the code the engine runs.

Two stick models are offered (see :data:`STICK_MODELS`):

``"thesis"``
    The listing's rule (OPTF, IPERF: ``IF(ABS(Y2DOT).LE.COPT(4)*FCOUL/M) GO TO 54``): the
    whole run is stuck, ``x = y`` and ``TR = 1``, when the base-acceleration amplitude
    ``Y ω²`` does not exceed the breakaway friction over the mass (eq. 4.1; with the guide
    friction added, eq. 4.2). Otherwise both frictions follow the band law of eq. 2.49/4.3
    and there is no sticking mode (OPTT has no sticking mode at all).
``"karnopp"``
    Physical stick-slip of the seal: while the mass moves with the base (``ż = 0``) the
    seal holds it as long as the force it must supply stays within the breakaway force
    ``F_coul1``; while slipping the seal friction is exactly ``F_coul1 sgn ż``. The
    transitions are located inside the integration step (see the engine). The guide
    bearing acts between the mass and the inertial frame, so while the mass moves with
    the (moving) base the guide slides: its force keeps the band law of eq. 4.3 on ``ẋ``
    and enters the force the seal must hold.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from suspension_lib.model._cache import kernel
from suspension_lib.params import SYSTEM_KEYS, SystemParams

STICK_MODELS: tuple[str, ...] = ("thesis", "karnopp")
"""Names of the stick models: the listing's whole-run rule and physical stick-slip."""

# Positions of the keys in the parameter vector (SystemParams.as_array); plain ints so that
# numba freezes them as compile-time constants.
_INDEX = {key: i for i, key in enumerate(SYSTEM_KEYS)}
I_MASS: int = _INDEX["mass_kg"]
I_K: int = _INDEX["spring_rate_N_per_m"]
I_SEAL: int = _INDEX["seal_friction_N"]
I_GUIDE: int = _INDEX["guide_friction_N"]
I_BAND: int = _INDEX["friction_band_m_per_s"]
I_LAM: int = _INDEX["laminar_damping_N_s_per_m"]
I_TC: int = _INDEX["quadratic_damping_compression_kg_per_m"]
I_TE: int = _INDEX["quadratic_damping_extension_kg_per_m"]
I_THYD: int = _INDEX["hydraulic_stop_damping_kg_per_m"]
I_ZC: int = _INDEX["hydraulic_stop_travel_m"]
I_MRT: int = _INDEX["air_gas_constant_J"]
I_V0: int = _INDEX["air_volume_m3"]
I_AREA: int = _INDEX["air_area_m2"]
I_PAT: int = _INDEX["atmospheric_pressure_Pa"]
I_ZMAX: int = _INDEX["max_travel_m"]
N_KEYS: int = len(SYSTEM_KEYS)

#: Smallest air volume, as a fraction of V0, used when the air column would be exhausted
#: (z ≥ V0/A, outside the validated travel); keeps the kernel finite.
AIR_VOLUME_FLOOR: float = 1e-6

#: 4π², computed once in Python so that numba compiles in the very double the NumPy views use.
FOUR_PI_SQUARED: float = 4.0 * math.pi**2


# --- kernels (numba) ----------------------------------------------------------------------


@kernel
def stop_engaged(p: np.ndarray, z: float) -> bool:
    """Whether the hydraulic stop acts, eq. 2.47: ``z ≥ Z_c``.

    This is OPTT's rule (``IF(Y(1).LT..70)BBCONE=0.``): the stop acts in compression only.
    OPTF tests ``|z|`` (``IF(ABS(Y(1)-YIN).LT..70)``), i.e. in both directions; its
    frequency runs never come near ``Z_c``, so the two rules give the same results there.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model import forces
    >>> p = params.load("optf").system.as_array()
    >>> bool(forces.stop_engaged(p, 0.1)), bool(forces.stop_engaged(p, 0.25))
    (False, True)
    """
    return z >= p[I_ZC]


@kernel
def quadratic_damping_coefficient(p: np.ndarray, zd: float) -> float:
    """Turbulent damping coefficient T of the stroke, eqs. 2.42/2.43, kg/m.

    Orifice flow gives a pressure drop ∝ Q|Q| with Q ∝ ż, so the force is ``T ż|ż|`` with T
    the compression coefficient ``T_c`` (both piston paths A1 + A2 open, the listing's
    ``ASACT = AS``) while ``ż > 0``, the extension one ``T_e`` (path 2 closed, ``ASACT = 0``)
    otherwise. ``ż|ż|`` vanishes with its slope at ``ż = 0``, so the switch leaves the force
    continuously differentiable.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model import forces
    >>> p = params.load("optf").system.as_array()
    >>> float(forces.quadratic_damping_coefficient(p, 1.0))  # T_c, compression
    59.12368
    >>> float(forces.quadratic_damping_coefficient(p, -1.0))  # T_e, extension
    253.6358
    """
    return p[I_TC] if zd > 0.0 else p[I_TE]


@kernel
def hydraulic_stop_coefficient(p: np.ndarray, stop: bool) -> float:
    """Turbulent coefficient the hydraulic stop adds, eq. 2.47, kg/m: ``T_hyd`` or 0.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model import forces
    >>> p = params.load("optf").system.as_array()
    >>> float(forces.hydraulic_stop_coefficient(p, True))
    94.17398
    >>> float(forces.hydraulic_stop_coefficient(p, False))
    0.0
    """
    return p[I_THYD] if stop else 0.0


@kernel
def orifice_force(t: float, zd: float) -> float:
    """Turbulent (orifice) damping force ``T ż|ż|`` of eq. 2.42 for a coefficient T, N.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model import forces
    >>> p = params.load("optf").system.as_array()
    >>> float(forces.orifice_force(2.0, -3.0))
    -18.0
    """
    return t * zd * abs(zd)


@kernel
def laminar_damping_force(p: np.ndarray, zd: float) -> float:
    """Laminar damping force ``L ż``, eq. 2.4, N (L = 0 in the thesis sets).

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model import forces
    >>> p = params.load("optf").system.as_array()
    >>> float(forces.laminar_damping_force(p, 1.5))  # L = 0 in the thesis sets
    0.0
    """
    return p[I_LAM] * zd


@kernel
def damper_force(p: np.ndarray, zd: float, stop: bool) -> float:
    """Damping force of the leg, N: quadratic + hydraulic stop + laminar (eqs. 2.4, 2.42-2.47).

    The stop's coefficient is added to the stroke's before the orifice law is applied
    (``(T + T_hyd) ż|ż|``, one product as in the listing's DIFFUN).

    Parameters
    ----------
    p : ndarray
        Parameter vector (order of :data:`SYSTEM_KEYS`, SI).
    zd : float
        Relative velocity ż, m/s (> 0 compresses).
    stop : bool
        Whether the hydraulic stop acts (:func:`stop_engaged`).

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model import forces
    >>> p = params.load("optf").system.as_array()
    >>> round(float(forces.damper_force(p, 1.0, False)), 5)  # T_c · 1 m/s · 1 m/s
    59.12368
    >>> round(float(forces.damper_force(p, 1.0, True)), 5)  # (T_c + T_hyd) · 1 m²/s²
    153.29766
    """
    t = quadratic_damping_coefficient(p, zd) + hydraulic_stop_coefficient(p, stop)
    return orifice_force(t, zd) + laminar_damping_force(p, zd)


@kernel
def air_force(p: np.ndarray, z: float) -> float:
    """Air-spring force, N, as the listing codes it: ``A (MRT/(V0 - A z) - MRT/V0)``.

    Isothermal gas (eq. 2.15), volume ``V0 - A z`` (eq. 2.44), gauge force on the area A
    (eq. 2.46) minus its value at ``z = 0`` (DIFFUN subtracts the static preload, so the
    atmospheric pressure cancels). Zero at ``z = 0``; ``A = 0`` switches it off.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model import forces
    >>> p = params.load("optf").system.as_array()
    >>> float(forces.air_force(p, 0.0))
    0.0
    >>> bool(forces.air_force(p, 0.1) > forces.air_force(p, 0.05) > 0.0)
    True
    """
    area = p[I_AREA]
    if area == 0.0:
        return 0.0
    v0 = p[I_V0]
    # Gas volume left; outside the validated travel the column could be exhausted, floor it.
    vol = v0 - area * z
    floor = AIR_VOLUME_FLOOR * v0
    if vol < floor:
        vol = floor
    return area * (p[I_MRT] / vol - p[I_MRT] / v0)


@kernel
def air_exhaustion_travel(p: np.ndarray) -> float:
    """Travel where the gas volume ``V0 − A z`` (eq. 2.44) falls to its floor, m.

    ``z = (1 − AIR_VOLUME_FLOOR) V0/A``, the air column used up to
    :data:`AIR_VOLUME_FLOOR` of its volume (∞ without air, ``A = 0``). The engine stops a
    run there (status ``air_exhausted``) rather than integrate on the floored volume.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model import forces
    >>> p = params.load("optf").system.as_array()
    >>> round(float(forces.air_exhaustion_travel(p)), 7)
    0.3809996
    """
    area = p[I_AREA]
    if area <= 0.0:
        return np.inf
    return (p[I_V0] - AIR_VOLUME_FLOOR * p[I_V0]) / area


@kernel
def helical_spring_force(p: np.ndarray, z: float) -> float:
    """Helical (coil) spring force ``k z``, N (the linear term of eq. 2.50).

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model import forces
    >>> p = params.load("optf").system.as_array()
    >>> round(float(forces.helical_spring_force(p, 0.1)), 4)
    206.6497
    """
    return p[I_K] * z


@kernel
def spring_force(p: np.ndarray, z: float) -> float:
    """Elastic force, N: :func:`helical_spring_force` plus the air spring :func:`air_force`.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model import forces
    >>> p = params.load("optf").system.as_array()
    >>> f = forces.spring_force(p, 0.1)
    >>> bool(f == forces.helical_spring_force(p, 0.1) + forces.air_force(p, 0.1))
    True
    """
    return helical_spring_force(p, z) + air_force(p, z)


@kernel
def band_friction(f_coul: float, band: float, v: float) -> float:
    """Coulomb friction with a linear band, eq. 2.49 (and 4.3), N.

    ``F sgn v`` for ``|v| > ε`` and ``F v/ε`` for ``|v| ≤ ε`` (the listing's FRIC).

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model import forces
    >>> p = params.load("optf").system.as_array()
    >>> float(forces.band_friction(10.0, 0.5, 2.0)), float(forces.band_friction(10.0, 0.5, -0.25))
    (10.0, -5.0)
    """
    if abs(v) > band:
        return f_coul if v > 0.0 else -f_coul
    return f_coul * v / band


@kernel
def seal_friction(p: np.ndarray, zd: float) -> float:
    """Seal friction on the relative velocity ż, eq. 2.49, N (band law).

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model import forces
    >>> p = params.load("optf").system.as_array()
    >>> float(forces.seal_friction(p, 1.0))  # F_coul1, outside the band
    24.46522
    """
    return band_friction(p[I_SEAL], p[I_BAND], zd)


@kernel
def guide_friction(p: np.ndarray, xd: float) -> float:
    """Guidance-bearing friction of the test rig on the absolute velocity ẋ, eq. 4.3, N.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model import forces
    >>> p = params.load("optf").system.as_array()
    >>> float(forces.guide_friction(p, 1.0))  # no guide friction in the listing sets
    0.0
    """
    if p[I_GUIDE] == 0.0:
        return 0.0
    return band_friction(p[I_GUIDE], p[I_BAND], xd)


@kernel
def non_friction_force(p: np.ndarray, z: float, zd: float, stop: bool) -> float:
    """Suspension force without the frictions, N: damping + springs.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model import forces
    >>> p = params.load("optf").system.as_array()
    >>> f = forces.non_friction_force(p, 0.1, 1.0, False)
    >>> bool(f == forces.damper_force(p, 1.0, False) + forces.spring_force(p, 0.1))
    True
    """
    return damper_force(p, zd, stop) + spring_force(p, z)


@kernel
def suspension_force(p: np.ndarray, z: float, zd: float, xd: float, stop: bool) -> float:
    """Total suspension force F of eq. 2.50/4.3 with band-law frictions, N (``m ẍ = -F``).

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model import forces
    >>> p = params.load("optf").system.as_array()
    >>> f = forces.suspension_force(p, 0.1, 1.0, 0.5, False)
    >>> round(float(f - forces.non_friction_force(p, 0.1, 1.0, False)), 5)  # + seal friction
    24.46522
    """
    return non_friction_force(p, z, zd, stop) + seal_friction(p, zd) + guide_friction(p, xd)


@kernel
def held_seal_force(p: np.ndarray, z: float, ydd: float, yd: float, stop: bool) -> float:
    """Seal force needed to keep the mass moving with the base (``ż = 0``), N.

    From ``m ẍ = -F`` with ``ẍ = ÿ`` and ``ż = 0``: the seal must supply
    ``F_s = -m ÿ - F_nf(z, 0) - F_guide(ẏ)``. The mass stays stuck while
    ``|F_s| ≤ F_coul1`` (eq. 2.48 in its physical form); when it breaks away it slips in the
    direction ``sgn F_s``.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model import forces
    >>> p = params.load("optf").system.as_array()
    >>> m = params.load("optf").system.mass_kg
    >>> round(float(forces.held_seal_force(p, 0.0, -0.5, 0.0, False) / m), 12)  # -m ÿ / m
    0.5
    """
    return -p[I_MASS] * ydd - non_friction_force(p, z, 0.0, stop) - guide_friction(p, yd)


@kernel
def break_frequency(p: np.ndarray, amplitude: float) -> float:
    """Break frequency of the stiction plateau, eq. 4.1 with the guide friction of eq. 4.2, Hz.

    ``f = [(F_coul1 + F_coul2) / (4π² m Y)]^(1/2)``: the frequency at which the base
    acceleration amplitude ``Y ω²`` equals the breakaway friction over the mass.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model import forces
    >>> p = params.load("optf").system.as_array()
    >>> round(float(forces.break_frequency(p, 0.0127)), 3)
    1.073
    """
    return math.sqrt((p[I_SEAL] + p[I_GUIDE]) / (FOUR_PI_SQUARED * p[I_MASS] * amplitude))


@kernel
def thesis_whole_run_stuck(p: np.ndarray, amplitude: float, frequency: float) -> bool:
    """The listing's whole-run stick test: at or below the break frequency of eq. 4.1/4.2.

    OPTF tests ``ABS(Y2DOT).LE.COPT(4)*FCOUL/M`` with ``Y2DOT = -AMP ω²``, i.e.
    ``Y ω² ≤ F_coul1/m``; solved for the frequency that is ``f ≤`` :func:`break_frequency`
    (the guidance friction of eq. 4.2 is included; it is 0 in the listing sets).

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model import forces
    >>> p = params.load("optf").system.as_array()
    >>> fb = forces.break_frequency(p, 0.0127)
    >>> bool(forces.thesis_whole_run_stuck(p, 0.0127, 0.99 * fb))
    True
    >>> bool(forces.thesis_whole_run_stuck(p, 0.0127, 1.01 * fb))
    False
    """
    return frequency <= break_frequency(p, amplitude)


# --- NumPy-facing view ----------------------------------------------------------------------


@dataclass(frozen=True)
class ForceComponents:
    """The parts of the suspension force, N (arrays broadcast from the inputs).

    Attributes
    ----------
    quadratic_N, laminar_N, stop_N : ndarray
        Quadratic damping (eqs. 2.42/2.43), laminar damping (eq. 2.4), hydraulic stop
        (eq. 2.47).
    spring_N, air_N : ndarray
        Helical spring ``k z`` and air spring (eq. 2.46 as the listing codes it).
    seal_N, guide_N : ndarray
        Seal friction on ż (eq. 2.49) and guide friction on ẋ (eq. 4.3), band law.
    total_N : ndarray
        The sum ``F``; the mass obeys ``m ẍ = -F``.
    """

    quadratic_N: np.ndarray
    laminar_N: np.ndarray
    stop_N: np.ndarray
    spring_N: np.ndarray
    air_N: np.ndarray
    seal_N: np.ndarray
    guide_N: np.ndarray
    total_N: np.ndarray


def forces(
    params: SystemParams,
    z_m: float | np.ndarray,
    zdot_m_per_s: float | np.ndarray,
    xdot_m_per_s: float | np.ndarray = 0.0,
) -> ForceComponents:
    """Evaluate the suspension force and its parts, eqs. 2.42-2.50 and 4.3.

    Parameters
    ----------
    params : SystemParams
        The system, SI.
    z_m : float or array_like
        Relative displacement z = x - y, m (> 0 compresses).
    zdot_m_per_s : float or array_like
        Relative velocity ż, m/s.
    xdot_m_per_s : float or array_like, optional
        Absolute velocity of the mass ẋ, m/s (only the guide friction uses it).

    Returns
    -------
    ForceComponents
        The parts and the total, N, broadcast to a common shape. The frictions follow the
        band law (the smooth model the ``thesis`` stick model integrates). Every part is
        the compiled kernel the engine integrates, evaluated point by point; ``total_N`` is
        :func:`suspension_force` itself (not the sum of the parts, which may differ from
        it in the last bit: the engine adds the stop's coefficient to the stroke's first).

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model.forces import forces
    >>> system = params.load("optf").system
    >>> f = forces(system, [0.0, 0.05], [1.0, -1.0])
    >>> f.total_N.shape
    (2,)
    >>> bool(f.quadratic_N[0] > 0.0 > f.quadratic_N[1])
    True
    >>> bool(np.allclose(f.total_N, f.quadratic_N + f.laminar_N + f.stop_N + f.spring_N
    ...                  + f.air_N + f.seal_N + f.guide_N))
    True
    """
    p = params.as_array()
    z, zd, xd = np.broadcast_arrays(
        np.asarray(z_m, float), np.asarray(zdot_m_per_s, float), np.asarray(xdot_m_per_s, float)
    )
    out = np.zeros((8, *z.shape))
    for idx in np.ndindex(z.shape):
        zi, zdi, xdi = float(z[idx]), float(zd[idx]), float(xd[idx])
        stop = bool(stop_engaged(p, zi))
        out[(0, *idx)] = orifice_force(quadratic_damping_coefficient(p, zdi), zdi)
        out[(1, *idx)] = laminar_damping_force(p, zdi)
        out[(2, *idx)] = orifice_force(hydraulic_stop_coefficient(p, stop), zdi)
        out[(3, *idx)] = helical_spring_force(p, zi)
        out[(4, *idx)] = air_force(p, zi)
        out[(5, *idx)] = seal_friction(p, zdi)
        out[(6, *idx)] = guide_friction(p, xdi)
        out[(7, *idx)] = suspension_force(p, zi, zdi, xdi, stop)
    return ForceComponents(*out)


def _pointwise(func, p: np.ndarray, x: float | np.ndarray) -> float | np.ndarray:
    """Apply the kernel ``func(p, x)`` to every element of x (a float for a scalar x)."""
    arr = np.asarray(x, dtype=float)
    out = np.array([func(p, float(xi)) for xi in arr.ravel()]).reshape(arr.shape)
    return float(out) if out.ndim == 0 else out


def break_frequency_hz(params: SystemParams, amplitude_m: float | np.ndarray) -> float | np.ndarray:
    """Break frequency of the stiction plateau, eq. 4.1 with the guide friction of eq. 4.2.

    ``f = [(F_coul1 + F_coul2) / (4π² m Y)]^(1/2)``, Hz: the frequency at which the base
    acceleration amplitude ``Y ω²`` equals the breakaway friction over the mass. This is
    the NumPy view of the kernel :func:`break_frequency`, which the engine's ``thesis``
    whole-run stick test (:func:`thesis_whole_run_stuck`) uses.

    Parameters
    ----------
    params : SystemParams
        The system (SI).
    amplitude_m : float or ndarray
        Base amplitude Y, m.

    Returns
    -------
    float or ndarray
        Break frequency, Hz.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model.forces import break_frequency_hz
    >>> system = params.load("optf").system
    >>> f1, f4 = break_frequency_hz(system, [0.01, 0.04])
    >>> round(float(f1 / f4), 12)  # f ∝ Y^(-1/2)
    2.0
    """
    return _pointwise(break_frequency, params.as_array(), amplitude_m)


def air_spring_force_N(params: SystemParams, z_m: float | np.ndarray) -> float | np.ndarray:
    """Air-spring force as the listing codes it, eqs. 2.44–2.46, N (the engine's kernel).

    ``F_air(z) = A (MRT/(V0 − A z) − MRT/V0)``: zero at full extension, stiffening as the air
    column is compressed; :func:`air_force` is the compiled kernel the engine integrates,
    this is its NumPy view.

    Parameters
    ----------
    params : SystemParams
        The system, SI.
    z_m : float or array_like
        Relative displacement z, m (> 0 compresses).

    Returns
    -------
    float or ndarray
        Force, N (a float for a scalar ``z_m``).

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model.forces import air_spring_force_N
    >>> system = params.load("optf").system
    >>> air_spring_force_N(system, 0.0)
    0.0
    >>> bool(air_spring_force_N(system, 0.1) > 0.0)
    True
    """
    return _pointwise(air_force, params.as_array(), z_m)


def air_spring_stiffness_N_per_m(
    params: SystemParams, z_m: float | np.ndarray = 0.0
) -> float | np.ndarray:
    """Tangent stiffness of the air spring, ``dF_air/dz = MRT A²/(V0 − A z)²``, N/m.

    The derivative of eq. 2.46 (as the listing codes it, :func:`air_force`) with the
    isothermal gas of eq. 2.15. At ``z = 0`` it is ``MRT A²/V0²``, the small-amplitude
    stiffness of the air column. ``A = 0`` switches it off.

    Parameters
    ----------
    params : SystemParams
        The system, SI.
    z_m : float or array_like, optional
        Relative displacement z, m (default full extension).

    Returns
    -------
    float or ndarray
        Stiffness, N/m (a float for a scalar ``z_m``).

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model.forces import air_spring_stiffness_N_per_m
    >>> system = params.load("optf").system
    >>> k0 = air_spring_stiffness_N_per_m(system)
    >>> bool(air_spring_stiffness_N_per_m(system, 0.1) > k0 > 0.0)
    True
    """
    area = params.air_area_m2
    mrt = params.air_gas_constant_J
    vol = params.air_volume_m3 - area * np.asarray(z_m, dtype=float)
    k = mrt * area**2 / vol**2 if area > 0.0 else np.zeros_like(vol)
    return float(k) if np.ndim(k) == 0 else k


#: The static characteristics :func:`plot_characteristic` draws: force part, x quantity,
#: axis labels and the equation in the title.
CHARACTERISTICS: dict[str, tuple[str, str, str, str, str]] = {
    "air": (
        "air_N",
        "z",
        "travel z [mm]",
        "air-spring force [N]",
        "Air spring (eq. 2.46, as coded)",
    ),
    "quadratic": (
        "quadratic_N",
        "zdot",
        "relative velocity ż [m/s] (> 0: compression)",
        "damping force [N]",
        "Quadratic damping (eqs. 2.42, 2.43)",
    ),
    "seal": (
        "seal_N",
        "zdot",
        "relative velocity ż [m/s]",
        "seal friction [N]",
        "Friction law (eq. 2.49)",
    ),
}


def plot_characteristic(
    systems: dict[str, SystemParams], part: str, x: np.ndarray, ax: Any = None
) -> Any:
    """Draw one static characteristic of several systems: a force part against z or ż.

    The curves are :func:`forces` of each system, so the figure shows the kernels the engine
    runs. ``"air"`` is against the travel z (drawn in mm), ``"quadratic"`` and ``"seal"``
    against the relative velocity ż (the seal curve's label gives the friction band ε).

    Parameters
    ----------
    systems : dict of str to SystemParams
        Label → system.
    part : {"air", "quadratic", "seal"}
        The characteristic (:data:`CHARACTERISTICS`).
    x : ndarray
        Travel z, m, for ``"air"``; relative velocity ż, m/s, otherwise.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new book-style figure if ``None``.

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> import numpy as np
    >>> from suspension_lib import params
    >>> from suspension_lib.model.forces import plot_characteristic
    >>> systems = {"optf": params.load("optf").system}
    >>> ax = plot_characteristic(systems, "air", np.linspace(0.0, 0.3, 31))
    >>> ax.get_xlabel(), ax.get_legend_handles_labels()[1]
    ('travel z [mm]', ['optf: air'])
    """
    from suspension_lib import plotting

    if part not in CHARACTERISTICS:
        raise ValueError(f"part: must be one of {', '.join(CHARACTERISTICS)} (got {part!r})")
    field, variable, xlabel, ylabel, title = CHARACTERISTICS[part]
    if ax is None:
        _, ax = plotting.figure()
    x = np.asarray(x, dtype=float)
    for name, system in systems.items():
        if variable == "z":
            comp = forces(system, x, 0.0)
            ax.plot(1000 * x, getattr(comp, field), label=f"{name}: air")
        else:
            comp = forces(system, 0.0, x)
            label = name
            if part == "seal":
                label = f"{name}: ε = {1000 * system.friction_band_m_per_s:.3g} mm/s"
            ax.plot(x, getattr(comp, field), label=label)
    plotting.label(ax, xlabel, ylabel, title)
    return ax


def check_stick(stick: str) -> int:
    """Code of a stick model name for the engine (0 = ``thesis``, 1 = ``karnopp``).

    Raises
    ------
    ValueError
        If ``stick`` is not one of :data:`STICK_MODELS`.

    Examples
    --------
    >>> from suspension_lib.model.forces import check_stick
    >>> check_stick("thesis"), check_stick("karnopp")
    (0, 1)
    """
    if stick not in STICK_MODELS:
        raise ValueError(f"stick: must be one of {', '.join(STICK_MODELS)} (got {stick!r})")
    return STICK_MODELS.index(stick)


# --- the physical model (issue 13): gravity, the charged air spring, travel stops, tyre -----
#
# The physical model adds a second parameter vector ``q`` (order below; built by
# :func:`suspension_lib.model.physical.physical_vector`) to the listing's ``p``. The listing
# kernels above are unchanged; the ones below are used by the engine's physical entry points
# only.

Q_G: int = 0
"""Position of the gravitational acceleration g (m/s²) in the physical vector ``q``."""
Q_MU: int = 1
"""Unsprung mass per leg m_u (kg) in ``q``."""
Q_KT: int = 2
"""Tyre vertical stiffness per leg k_t (N/m) in ``q``."""
Q_CT: int = 3
"""Tyre vertical damping per leg c_t (N·s/m) in ``q``."""
Q_KS: int = 4
"""Stop stiffness k_s (N/m) in ``q``."""
Q_BETA: int = 5
"""Stop damping β (s/m, Hunt-Crossley) in ``q``."""
Q_TWO: int = 6
"""1.0 for the two-mass variant, 0.0 for one mass, in ``q``."""
N_Q: int = 7
"""Length of the physical vector ``q``."""


@kernel
def charged_air_force(p: np.ndarray, z: float) -> float:
    """Air-spring force with its charge, eq. 2.50 as printed: ``A (MRT/(V0 − A z) − p_at)``, N.

    Isothermal gas (eq. 2.15) in the volume ``V0 − A z`` (eq. 2.44), the gauge pressure on
    the area A (eq. 2.46). Unlike :func:`air_force` (the listing) the preload at full
    extension, ``A (MRT/V0 − p_at)``, is kept: it carries part of the weight. Computed as
    :func:`air_force` (the one home of eq. 2.46, volume floor included) plus that preload;
    ``A = 0`` switches it off.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model import forces
    >>> p = params.load("optf").system.as_array()
    >>> round(float(forces.charged_air_force(p, 0.0)), 3)  # the preload, N
    22.593
    >>> bool(forces.charged_air_force(p, 0.1) - forces.air_force(p, 0.1)
    ...      == forces.charged_air_force(p, 0.0))
    False
    """
    area = p[I_AREA]
    if area == 0.0:
        return 0.0
    # The listing's kernel (eq. 2.46 referred to z = 0) plus the preload it subtracts.
    return air_force(p, z) + area * (p[I_MRT] / p[I_V0] - p[I_PAT])


@kernel
def static_spring_force(p: np.ndarray, z: float) -> float:
    """Elastic force that carries the weight: ``k z + A (MRT/(V0 − A z) − p_at)``, N (eq. 2.50).

    The static equilibrium (sag) z_s solves ``m g = static_spring_force(z_s)``
    (:func:`suspension_lib.model.physical.static_sag_m`).

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model import forces
    >>> p = params.load("optf").system.as_array()
    >>> round(float(forces.static_spring_force(p, 0.1)), 2)
    278.16
    """
    return helical_spring_force(p, z) + charged_air_force(p, z)


@kernel
def stop_force(p: np.ndarray, q: np.ndarray, z: float, zd: float) -> float:
    """Force of the travel stops, N (> 0 resists compression): Hunt-Crossley contacts.

    Top-out at ``z = 0`` and bottom-out at ``z = max_travel_m``: with the penetration δ past
    the stop and its rate δ̇, ``k_s δ (1 + β δ̇)``, clamped at ≥ 0 (a stop pushes, never
    pulls); Hunt & Crossley (1975). The force is continuous at contact (δ = 0), so no event
    is needed; the engine sub-steps while in contact (see :mod:`suspension_lib.model._engine`).

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model import forces, physical
    >>> p = params.load("optf").system.as_array()
    >>> q = physical.physical_vector(physical.load_physical())
    >>> float(forces.stop_force(p, q, 0.1, 1.0))
    0.0
    >>> round(float(forces.stop_force(p, q, -0.001, 0.0)))  # top-out pushes back in
    -100000
    """
    # Branch-free (max as a select): the stops are almost never touched, and a branch on
    # them in every force evaluation cost the engine more than the arithmetic.
    top = max(-z, 0.0) * q[Q_KS]
    bottom = max(z - p[I_ZMAX], 0.0) * q[Q_KS]
    beta_zd = q[Q_BETA] * zd
    return max(bottom * (1.0 + beta_zd), 0.0) - max(top * (1.0 - beta_zd), 0.0)


@kernel
def in_stop_contact(p: np.ndarray, z: float) -> bool:
    """Whether z is past a travel stop (``z < 0`` or ``z > max_travel_m``).

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model import forces
    >>> p = params.load("optf").system.as_array()
    >>> bool(forces.in_stop_contact(p, -1e-6)), bool(forces.in_stop_contact(p, 0.1))
    (True, False)
    """
    return z < 0.0 or z > p[I_ZMAX]


@kernel
def physical_non_friction_force(
    p: np.ndarray, q: np.ndarray, z: float, zd: float, stop: bool
) -> float:
    """Fork force of the physical model without the seal friction, N.

    The listing's damping (:func:`damper_force`, eqs. 2.4, 2.42-2.47, the hydraulic stop
    included), the helical spring and the charged air spring (:func:`static_spring_force`,
    eq. 2.50 as printed) and the travel stops (:func:`stop_force`).

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model import forces, physical
    >>> p = params.load("optf").system.as_array()
    >>> q = physical.physical_vector(physical.load_physical())
    >>> f = forces.physical_non_friction_force(p, q, 0.1, 1.0, False)
    >>> bool(f == forces.damper_force(p, 1.0, False) + forces.static_spring_force(p, 0.1))
    True
    """
    return damper_force(p, zd, stop) + static_spring_force(p, z) + stop_force(p, q, z, zd)


@kernel
def tyre_force(q: np.ndarray, u: float, ud: float) -> float:
    """Tyre force on the unsprung mass in contact, N (> 0 pushes it up): ``max(0, k_t u + c_t u̇)``.

    ``u`` is the tyre's compression, m: the wheel's position minus the road's (> 0 down),
    measured from the unloaded tyre, so that under the static load (sprung and unsprung
    weight) it is ``u_s = (m + m_u) g / k_t``
    (:func:`~suspension_lib.model.physical.static_tyre_deflection_m`); ``u̇`` its rate, m/s.
    The tyre is a unilateral contact: it pushes the wheel but never pulls it, so the force
    is clamped at 0. The wheel is in contact while ``u > 0`` and ``k_t u + c_t u̇ > 0``
    (:func:`tyre_in_contact`); the engine locates the lift-off and the touch-down as events
    and applies no tyre force while the wheel is off the ground.

    Examples
    --------
    >>> from suspension_lib.model import forces, physical
    >>> q = physical.physical_vector(physical.load_physical())
    >>> float(forces.tyre_force(q, 0.001, 0.0))
    40.0
    >>> float(forces.tyre_force(q, 0.001, -1.0))  # unloading faster than the tyre recovers
    0.0
    """
    return max(q[Q_KT] * u + q[Q_CT] * ud, 0.0)


@kernel
def tyre_in_contact(q: np.ndarray, u: float, ud: float) -> bool:
    """Whether the tyre touches the road and pushes: ``u > 0`` and ``k_t u + c_t u̇ > 0``.

    ``u`` the tyre's compression from the unloaded tyre, m, ``u̇`` its rate, m/s (see
    :func:`tyre_force`). A wheel above the road (``u ≤ 0``) or one that unloads faster than
    the tyre can recover (``k_t u + c_t u̇ ≤ 0``) is off the ground.

    Examples
    --------
    >>> from suspension_lib.model import forces, physical
    >>> q = physical.physical_vector(physical.load_physical())
    >>> bool(forces.tyre_in_contact(q, 0.001, 0.0)), bool(forces.tyre_in_contact(q, -0.001, 1.0))
    (True, False)
    """
    return u > 0.0 and q[Q_KT] * u + q[Q_CT] * ud > 0.0
