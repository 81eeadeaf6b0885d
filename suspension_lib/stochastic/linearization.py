"""The six equivalent-linearization methods of chapter 7 (§7.5, Appendix III).

Each method replaces the nonlinear suspension (Coulomb seal friction, quadratic damping, the
isothermal air spring) by a linear spring-damper ``(k_eq, c_eq)`` and then obtains the
response spectra of the equivalent linear system directly (§7.5)::

    S_a(ω) = |H_a(jω)|² S_i(ω),          |H_a|² = (k² + c²ω²) / D,          (7.1)
    S_z(ω) = |H_r(jω)/ω²|² S_i(ω),       |H_r|² = (mω²)² / D,               (7.2)
    D = (k − mω²)² + (cω)²,

``S_a`` the mean-square absolute acceleration per line (the listings' ``SO`` / ``ACC²``) and
``√S_z = |H_r|·Y/√2`` the rms relative displacement per line (the listings' ``Z = .70711 ·
amplitude`` / ``DISP``), with ``Y = √(2 S_i)/ω²`` (``AMP``).

Methods (program names of Appendix III in brackets)
---------------------------------------------------

========  ===========  =========================================================
method    program      equivalent coefficients
========  ===========  =========================================================
SLEM      SHL50        one (c, k) for the spectrum: least squares, over the 40
                       lines, of the energy per cycle (damping) and the energy
                       stored over two quarter cycles (stiffness)
HLEM      HL50         one (c, k): energy balance at one line (the spectrum peak,
                       or the natural frequency for a flat spectrum)
DHLEM     EHL50        the HLEM balance at every line: (c_j, k_j)
SLFM      SL50         as SLEM with force residuals at the rms velocity/travel
HLFM      PFL50        force balance at one line
DHLFM     ESL50        the HLFM balance at every line
========  ===========  =========================================================

Equivalent coefficients (reading notes §5.5, in SI; ``Z`` the relative displacement
amplitude, ``Ż = ωZ`` its velocity amplitude, ``T`` the quadratic coefficient, ``F`` the
seal friction, ``L`` a laminar coefficient (kept exactly), ``MRT, V0, A`` the air spring,
``k_s`` the helical spring):

* energy damping (HL50/EHL50 ``C2``; SHL50's residual): ``c = L + 8TωZ/(3π) + 4F/(πωZ)``
  (Jacobsen's equivalent viscous damping of a quadratic and of a Coulomb damper);
* force damping (PFL50/ESL50 ``C2``; SL50's residual): ``c = L + T ż_r + F/ż_r`` with the
  rms velocity ``ż_r = ωZ/√2``;
* energy stiffness (HL50/EHL50, SHL50): ``k = k_s − MRT ln(1 − (AZ/V0)²)/Z²`` (the listing
  writes ``ln((V0+AZ)/V0) + ln((V0−AZ)/V0)``: the isothermal work of the air over a
  compression and an extension quarter cycle, equated to ``k Z²``);
* force stiffness (PFL50/ESL50, SL50): ``k = k_s + ½A[MRT/(V0 − Az_r) − MRT/(V0 + Az_r)]/z_r
  = k_s + MRT A²/(V0² − A²z_r²)`` with ``z_r = Z/√2`` (mean of the compression and
  extension secants at the rms travel).

Iteration and exit rules (as the listings, restated in SI)
----------------------------------------------------------

*HL line*: HLEM/HLFM linearize at the spectrum's peak line (7.5 Hz for the field
spectrum); for a flat spectrum at the natural frequency (tangent stiffness) truncated to a
line, as the listing's integer ``LIM = FREQ*2`` (§7.5.1(b)); or at a given frequency.

*HL and DHL* (HL50, EHL50, PFL50, ESL50): start ``c = 1 lbf·s/ft``, ``k = k_s``. Repeat:
``D``, ``Z = mω²Y/√D``, ``C2`` from the formula, ``c ← |C2 + (c − C2)/2|`` (the mean of
the old value and the formula). Exit to "stuck" when ``c`` exceeds its cap (1e5 lbf·s/ft
in HL50/PFL50, 1e7 in EHL50/ESL50), when ``Z`` falls below ``DELTA/1000 = 5e-5 ft``, or
(EHL50, PFL50, ESL50) when ``D ≥ 1e12 (lbf/ft)²``. When ``|c − C2|/C2 ≤`` the damping
tolerance (the listing's ``DELTA = 0.05``, already relative) and the air spring is on,
update ``k`` from the formula and go round again until ``|Δk|`` meets the stiffness test
(the listing's ``10·DELTA = 0.5 lbf/ft``, absolute: 7.30 N/m). ``Z ≥ V0/A`` (1.25 ft, the
air column exhausted) is the end stop: ``k = 1e5 lbf/ft``. The caps are converted to SI.
The default tolerances here are tight (:data:`DEFAULT_TOLERANCES`): HL/DHL reproduce a
linear system to rounding, SL to about 1e-7 relative; :data:`LISTING_TOLERANCES` restores
the listing's values.

*SL* (SHL50, SL50): alternate a damping search (``k`` fixed) and a stiffness search
(``c`` fixed) until both change by less than the outer tolerance (listing:
``|Δk|/10 ≤ DELTA`` and ``|Δc|/10 ≤ DELTA``, i.e. 0.5 lbf/ft and 0.5 lbf·s/ft). Each
search minimises its objective with the response of the trial system recomputed at every
trial, by the listings' pattern search: step in one direction while the objective
decreases; on failure step back 2.1 steps and divide the step by 10. The damping search
goes down from a start value the listing asks the user for (``TYPE IN CEQ``); here the
start is the grid point just above the first interior minimum of the objective on a
logarithmic grid from 1e-4 to 1e2 times the critical damping (the SHL50 objective also
tends to 0 as ``c → ∞``, where the response vanishes, so a start far above the minimum
would run away; when the interior minimum disappears the shoulder of the objective is
used and the result is flagged ``no interior minimum``). The stiffness search goes up
from ``k − 2·INCK`` with ``INCK = 10 lbf/ft`` as in the listing. The listing stops a search
when two successive objective values differ by ``DELTA = 0.05`` in its own (lbf·ft)²
units; that absolute test has no SI meaning, so the search here stops when its step has
been refined below ``sl_xtol·|x|``.

Deviations from the printed listings (evident bugs; the intended method is implemented)
----------------------------------------------------------------------------------------

1. SHL50/SL50 ``H2(W)=((M*W)**2.)**2./DENOM(W)`` is ``M⁴ω⁴/D``; the relative
   transmissibility is ``(Mω²)²/D`` (eq. 7.2), which is used.
2. SHL50 loop 70 weights every line's energy residual with the ``W`` left over from loop
   60 (the last line, 20 Hz); each line's own ω is used.
3. HL50/PFL50 output ``DISP(J)=M*AMP*W**2./SQRT(2.*D)`` for every line J uses the ``AMP`` of
   the linearization line (it is not recomputed in loop 45); each line's own amplitude is
   used. ``listing_stale_amplitude=True`` reproduces the listing (the cause, probably, of the
   large HL displacement errors of Table 7.1).
4. The listings code π as 3.14 and 2π as 6.28 (OCR also shows 4.28); exact π is used.
5. EHL50 reports ``DISP = .70711·Z`` and ESL50 ``M·AMP·ω²/√(2D)`` with the ``Z``/``D`` of
   the last pass, computed before the final ``c`` update; here every output is computed
   from the final ``(c, k)`` (identical at convergence).
6. HL50/EHL50's unreachable labels 30/32 (rigid and isolated outputs) and the unused
   ``ZFRC`` are not reproduced.
7. SHL50's stiffness residual is garbled in the OCR; it is read as
   ``½Z²[k − (k_s + |MRT ln((V0+AZ)/V0) + MRT ln((V0−AZ)/V0)|/Z²)]`` (reading notes §5.5),
   the per-line form of the HLEM energy stiffness.

The model linearized is the Appendix III one: one quadratic coefficient (the mean of the
compression and extension coefficients of the parameter set), the seal friction, the air
spring as the engine codes it (preload subtracted) and an optional laminar term. The
guidance friction and the hydraulic stop are not linearized (both are 0 in the
``stochastic`` set).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from suspension_lib import units
from suspension_lib._roots import brentq
from suspension_lib.model import forces
from suspension_lib.params import ParameterError, SystemParams
from suspension_lib.stochastic.spectra import Spectrum

METHODS: tuple[str, ...] = ("SLEM", "HLEM", "DHLEM", "SLFM", "HLFM", "DHLFM")
"""The six methods, in the row order of Tables 7.1 and 7.2."""
PROGRAMS: dict[str, str] = {
    "SLEM": "SHL50",
    "HLEM": "HL50",
    "DHLEM": "EHL50",
    "SLFM": "SL50",
    "HLFM": "PFL50",
    "DHLFM": "ESL50",
}
"""Appendix III program of each method."""
CASES: dict[str, tuple[float, float, float]] = {
    "coulomb": (0.0, 0.0, 1.0),
    "quadratic": (1.0, 0.0, 0.0),
    "coulomb_quadratic": (1.0, 0.0, 1.0),
    "all": (1.0, 1.0, 1.0),
}
"""Nonlinearity cases of Tables 7.1/7.2 → the listings' switches (X(1) VEL2, X(2) SPRING,
X(3) FCOUL): quadratic damping, air spring, Coulomb friction."""

RMS_FACTOR = 1.0 / math.sqrt(2.0)
"""rms of a harmonic over its amplitude (the listings' .70711)."""


# --- nonlinearity switches --------------------------------------------------------------


def case_switches(case: str | Sequence[float]) -> tuple[float, float, float]:
    """The switches ``(X(1) VEL2, X(2) SPRING, X(3) FCOUL)`` of a case name or a triple.

    Raises
    ------
    ParameterError
        On an unknown case name or a malformed triple.

    Examples
    --------
    >>> from suspension_lib.stochastic.linearization import case_switches
    >>> case_switches("coulomb"), case_switches([0.5, 1, 1])
    ((0.0, 0.0, 1.0), (0.5, 1.0, 1.0))
    >>> case_switches("none")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    suspension_lib...ParameterError: case: must be one of coulomb, quadratic, ...
    """
    if isinstance(case, str):
        if case not in CASES:
            raise ParameterError(f"case: must be one of {', '.join(CASES)} (got {case!r})")
        return CASES[case]
    values = tuple(float(v) for v in case)
    if len(values) != 3 or not all(math.isfinite(v) and v >= 0.0 for v in values):
        raise ParameterError("case: a triple of three finite scale factors >= 0 is needed")
    return values  # type: ignore[return-value]


def case_name(case: str | Sequence[float]) -> str:
    """A display name of a case (the name itself, or ``X=(x1,x2,x3)``).

    Examples
    --------
    >>> from suspension_lib.stochastic.linearization import case_name
    >>> case_name((1, 0, 1)), case_name((0.5, 1, 1))
    ('coulomb_quadratic', 'X=(0.5,1,1)')
    """
    if isinstance(case, str):
        case_switches(case)
        return case
    x = case_switches(case)
    for name, sw in CASES.items():
        if sw == x:
            return name
    return "X=(" + ",".join(f"{v:g}" for v in x) + ")"


def apply_case(params: SystemParams, case: str | Sequence[float]) -> SystemParams:
    """Apply the listings' nonlinearity switches to a parameter set.

    ``X(1)`` scales the quadratic damping (both directions), ``X(2)`` the air-spring area
    (SHL50, SL50 and SM50 scale ``AC``; HL50/EHL50/PFL50/ESL50 scale ``MRT`` instead, the
    same for the 0/1 switches of the tables), ``X(3)`` the seal friction.

    Parameters
    ----------
    params : SystemParams
        The parameter set (e.g. ``ParameterSet.load("stochastic").system``).
    case : str or triple
        ``"coulomb"``, ``"quadratic"``, ``"coulomb_quadratic"``, ``"all"`` (:data:`CASES`),
        or the three scale factors.

    Returns
    -------
    SystemParams
        A validated copy (via :meth:`SystemParams.replace`).

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.stochastic.linearization import apply_case
    >>> system = apply_case(params.load("stochastic").system, "coulomb")
    >>> system.air_area_m2, system.quadratic_damping_compression_kg_per_m
    (0.0, 0.0)
    >>> system.seal_friction_N > 0
    True
    """
    x1, x2, x3 = case_switches(case)
    return params.replace(
        quadratic_damping_compression_kg_per_m=params.quadratic_damping_compression_kg_per_m * x1,
        quadratic_damping_extension_kg_per_m=params.quadratic_damping_extension_kg_per_m * x1,
        air_area_m2=params.air_area_m2 * x2,
        seal_friction_N=params.seal_friction_N * x3,
    )


# --- the model to linearize -------------------------------------------------------------


@dataclass(frozen=True)
class NonlinearTerms:
    """The Appendix III model in SI: what the methods linearize.

    Attributes
    ----------
    mass_kg, spring_rate_N_per_m : float
        m and the helical spring k_s.
    laminar_N_s_per_m : float
        A laminar (linear) damping coefficient L, kept exactly.
    quadratic_kg_per_m : float
        T (mean of the compression and extension coefficients).
    coulomb_N : float
        Seal friction F.
    gas_constant_J, air_volume_m3, air_area_m2 : float
        MRT, V0 and A of the air spring (A = 0 or MRT = 0: off).
    air_stiffness_N_per_m : float
        Tangent stiffness of the air spring at full extension, ``MRT A²/V0²``
        (:func:`suspension_lib.model.forces.air_spring_stiffness_N_per_m`).

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.stochastic.linearization import NonlinearTerms
    >>> terms = NonlinearTerms.from_params(params.load("stochastic").system)
    >>> terms.air_on, round(terms.tangent_stiffness_N_per_m, 1)
    (True, 2614.1)
    >>> round(terms.natural_frequency_hz, 3)
    1.251
    """

    mass_kg: float
    spring_rate_N_per_m: float
    laminar_N_s_per_m: float
    quadratic_kg_per_m: float
    coulomb_N: float
    gas_constant_J: float
    air_volume_m3: float
    air_area_m2: float
    air_stiffness_N_per_m: float

    @classmethod
    def from_params(cls, params: SystemParams) -> NonlinearTerms:
        """Take the linearized terms from a parameter set (see the module docstring)."""
        return cls(
            mass_kg=params.mass_kg,
            spring_rate_N_per_m=params.spring_rate_N_per_m,
            laminar_N_s_per_m=params.laminar_damping_N_s_per_m,
            quadratic_kg_per_m=0.5
            * (
                params.quadratic_damping_compression_kg_per_m
                + params.quadratic_damping_extension_kg_per_m
            ),
            coulomb_N=params.seal_friction_N,
            gas_constant_J=params.air_gas_constant_J,
            air_volume_m3=params.air_volume_m3,
            air_area_m2=params.air_area_m2,
            air_stiffness_N_per_m=forces.air_spring_stiffness_N_per_m(params),
        )

    @property
    def air_on(self) -> bool:
        """Whether the air spring acts (``A > 0`` and ``MRT > 0``)."""
        return self.air_area_m2 > 0.0 and self.gas_constant_J > 0.0

    @property
    def exhaustion_travel_m(self) -> float:
        """Travel at which the air column is exhausted, ``V0/A`` (the listings' 1.25 ft)."""
        return self.air_volume_m3 / self.air_area_m2 if self.air_on else math.inf

    @property
    def tangent_stiffness_N_per_m(self) -> float:
        """Small-amplitude stiffness ``k_s + MRT A²/V0²``, N/m."""
        return self.spring_rate_N_per_m + (self.air_stiffness_N_per_m if self.air_on else 0.0)

    @property
    def natural_frequency_hz(self) -> float:
        """``√(k_tangent/m)/2π``, Hz (where HLEM/HLFM linearize for a flat spectrum)."""
        return math.sqrt(self.tangent_stiffness_N_per_m / self.mass_kg) / (2.0 * math.pi)


# --- equivalent coefficients (Appendix III formulas) ------------------------------------

# The damping laws below take arrays or plain Python floats. The harmonic iterations call
# them millions of times with one line's floats (chapter 7's optimizations: 8 million calls):
# for floats the law is evaluated in Python floats, the same IEEE-754 double operations in the
# same order as NumPy's, so the result is bit-identical, without NumPy's per-call cost of
# asarray and errstate (issue #15: 80 % of chapter 7's time). A division by zero, which Python
# floats raise and NumPy turns into ±inf, takes the array path.


def _plain(a: object, b: object) -> bool:
    """Whether both values are plain Python floats (the iterations' scalar path)."""
    return type(a) is float and type(b) is float


def energy_damping(
    omega: float | np.ndarray,
    amplitude_m: float | np.ndarray,
    quadratic_kg_per_m: float = 0.0,
    coulomb_N: float = 0.0,
    laminar_N_s_per_m: float = 0.0,
) -> float | np.ndarray:
    """Harmonic (energy) equivalent damping, ``L + 8TωZ/(3π) + 4F/(πωZ)``, N·s/m.

    HL50/EHL50 ``C2=8.*C(1)*T*W*Z/(3.*3.14)+4.*FCOUL*Z/(3.14*W*Z**2.)``: the energy a
    quadratic (``T ż|ż|``) and a Coulomb (``F sgn ż``) damper dissipate per cycle of
    ``z = Z sin ωt``, equated to ``π c ω Z²`` (Jacobsen/Den Hartog).

    A float for float arguments, else an array.

    Examples
    --------
    >>> import math
    >>> from suspension_lib.stochastic.linearization import energy_damping
    >>> w = 2 * math.pi * 2.0
    >>> round(float(energy_damping(w, 0.02, quadratic_kg_per_m=500.0, coulomb_N=20.0)), 2)
    207.99
    """
    q, f, lam = quadratic_kg_per_m, coulomb_N, laminar_N_s_per_m
    if _plain(omega, amplitude_m) and math.pi * omega * amplitude_m != 0.0:
        return _energy_law(omega, amplitude_m, q, f, lam)
    with np.errstate(divide="ignore"):
        return _energy_law(np.asarray(omega, float), np.asarray(amplitude_m, float), q, f, lam)


def _energy_law(w: Any, z: Any, quadratic: float, coulomb: float, laminar: float) -> Any:
    """The law of :func:`energy_damping` (floats or arrays)."""
    return laminar + 8.0 * quadratic * w * z / (3.0 * math.pi) + 4.0 * coulomb / (math.pi * w * z)


def force_damping(
    omega: float | np.ndarray,
    amplitude_m: float | np.ndarray,
    quadratic_kg_per_m: float = 0.0,
    coulomb_N: float = 0.0,
    laminar_N_s_per_m: float = 0.0,
) -> float | np.ndarray:
    """Harmonic (force) equivalent damping, ``L + T ż_r + F/ż_r``, ``ż_r = ωZ/√2``, N·s/m.

    PFL50/ESL50 ``C2=(C(1)*T*(W*Z*.70711)**2.+FCOUL)/(Z*W*.70711)``: the damper force at
    the rms relative velocity divided by that velocity.

    A float for float arguments, else an array.

    Examples
    --------
    >>> import math
    >>> from suspension_lib.stochastic.linearization import force_damping
    >>> w = 2 * math.pi * 2.0
    >>> round(float(force_damping(w, 0.02, quadratic_kg_per_m=500.0, coulomb_N=20.0)), 2)
    201.4
    """
    q, f, lam = quadratic_kg_per_m, coulomb_N, laminar_N_s_per_m
    if _plain(omega, amplitude_m):
        v = RMS_FACTOR * omega * amplitude_m
        if v != 0.0:
            return _force_law(v, q, f, lam)
    with np.errstate(divide="ignore"):
        return _force_law(RMS_FACTOR * np.asarray(omega, float) * np.asarray(amplitude_m, float),
                          q, f, lam)  # fmt: skip


# NumPy's own loops for the transcendental functions (log1p, log10, power of a non-square
# exponent ...) take AVX-512 code on a processor that has it, and that code differs from the
# C library's by one unit in the last place in a few per cent of the arguments (on an AMD EPYC
# with AVX-512: log1p in 6 %, exp in 4.5 %); without AVX-512 NumPy calls the C library. The
# least-squares searches of SLEM and SLFM turn such a unit into a change in the eighth digit
# of the book's errors (Table 7.1 SLEM quadratic 0.57150928 against 0.57150927). Where the
# methods need them they take the C library's functions element by element (``_libm``), as
# numba's compiled loops do, so that the results are the same bits on every processor. Their
# arrays are the spectrum's 40 lines (a few microseconds each).
def _libm(function: Callable[[float], float], x: Any) -> np.ndarray:
    """``function`` (the C library's, from :mod:`math`) at every element of ``x``, as floats."""
    a = np.asarray(x, float)
    return np.fromiter(map(function, a.ravel().tolist()), float, a.size).reshape(a.shape)


def _log1p(x: float) -> float:
    """The C library's ``log1p``, with NumPy's ``-inf`` at -1 and NaN below it."""
    return math.log1p(x) if x > -1.0 else (-math.inf if x == -1.0 else math.nan)


def _cube(x: float) -> float:
    """The C library's ``pow(x, 3.0)`` (NumPy's ``x ** 3`` without AVX-512)."""
    return x**3.0


def _geomspace(lo: float, hi: float, n: int) -> np.ndarray:
    """``np.geomspace(lo, hi, n)`` for 0 < lo < hi with the C library's ``log10`` and ``pow``."""
    grid = _libm(lambda e: 10.0**e, np.linspace(math.log10(lo), math.log10(hi), n))
    grid[0], grid[-1] = lo, hi
    return grid


def _force_law(v: Any, quadratic: float, coulomb: float, laminar: float) -> Any:
    """The law of :func:`force_damping` at the rms relative velocity ``v`` (floats or arrays)."""
    return laminar + quadratic * v + coulomb / v


def energy_stiffness(amplitude_m: float | np.ndarray, terms: NonlinearTerms) -> np.ndarray:
    """Harmonic (energy) equivalent stiffness ``k_s − MRT ln(1 − (AZ/V0)²)/Z²``, N/m.

    HL50/EHL50 ``K=RK-(MRT*LOG((VO+AC*Z)/VO)+MRT*LOG((VO-AC*Z)/VO))/Z**2.``. Equals the
    tangent stiffness at ``Z → 0``; infinite at the exhaustion travel ``Z = V0/A``.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.stochastic.linearization import NonlinearTerms, energy_stiffness
    >>> terms = NonlinearTerms.from_params(params.load("stochastic").system)
    >>> energy_stiffness([0.0, 0.05, 0.1], terms).round(1)
    array([2614.1, 2618.9, 2633.9])
    """
    z = np.asarray(amplitude_m, float)
    if not terms.air_on:
        return np.full(z.shape, terms.spring_rate_N_per_m)
    u2 = (terms.air_area_m2 * z / terms.air_volume_m3) ** 2
    tangent = terms.air_stiffness_N_per_m
    with np.errstate(divide="ignore", invalid="ignore"):
        air = np.where(z > 0.0, -terms.gas_constant_J * _libm(_log1p, -u2) / z**2, tangent)
    return terms.spring_rate_N_per_m + np.where(u2 < 1.0, air, np.inf)


def force_stiffness(amplitude_m: float | np.ndarray, terms: NonlinearTerms) -> np.ndarray:
    """Harmonic (force) equivalent stiffness at the rms travel ``z_r = Z/√2``, N/m.

    PFL50/ESL50 ``K=RK+((MRT/(VO-AC*Z*.70711)-PA)-(MRT/(VO+AC*Z*.70711)-PA))*.5*AC/
    (Z*.70711)`` = ``k_s + MRT A²/(V0² − A² z_r²)``.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.stochastic.linearization import NonlinearTerms, force_stiffness
    >>> terms = NonlinearTerms.from_params(params.load("stochastic").system)
    >>> force_stiffness([0.0, 0.05, 0.1], terms).round(1)
    array([2614.1, 2618.9, 2633.6])
    """
    z = RMS_FACTOR * np.asarray(amplitude_m, float)
    if not terms.air_on:
        return np.full(z.shape, terms.spring_rate_N_per_m)
    a, v0 = terms.air_area_m2, terms.air_volume_m3
    denom = v0**2 - (a * z) ** 2
    with np.errstate(divide="ignore"):
        air = np.where(denom > 0.0, terms.gas_constant_J * a**2 / denom, np.inf)
    return terms.spring_rate_N_per_m + air


# --- classical Gaussian statistical linearization (for reference and tests) -------------


def gaussian_equivalent_damping(
    force: Callable[[np.ndarray], np.ndarray], sigma_m_per_s: float
) -> float:
    """Gaussian statistical-linearization coefficient ``E[ż f(ż)]/E[ż²]``, N·s/m.

    The classical equivalent damping of a force law ``f(ż)`` for a zero-mean Gaussian
    velocity of standard deviation σ (Caughey; Roberts & Spanos), by adaptive quadrature on
    each half line (so a jump of ``f`` at ż = 0, as Coulomb friction, is handled). The
    listings do *not* use it (§7.5.1: "the usual procedure ... of assuming Gaussian
    distributed dynamic quantities is forgone"); it is given for comparison. Closed forms:
    ``T√(8/π)σ`` for ``T ż|ż|``, ``F√(2/π)/σ`` for ``F sgn ż``, ``3aσ²`` for ``a ż³``.

    Parameters
    ----------
    force : callable
        Vectorised force law f(ż), N.
    sigma_m_per_s : float
        Standard deviation of ż, m/s (> 0).

    Examples
    --------
    >>> import math
    >>> import numpy as np
    >>> from suspension_lib.stochastic.linearization import gaussian_equivalent_damping
    >>> c = gaussian_equivalent_damping(lambda v: 500.0 * v * np.abs(v), sigma_m_per_s=0.3)
    >>> round(c, 4), round(500.0 * math.sqrt(8 / math.pi) * 0.3, 4)
    (239.3654, 239.3654)
    """
    from scipy.integrate import quad

    if not sigma_m_per_s > 0.0:
        raise ValueError("sigma_m_per_s: must be > 0")
    sigma = float(sigma_m_per_s)

    def integrand(v: float) -> float:
        density = math.exp(-0.5 * (v / sigma) ** 2) / (sigma * math.sqrt(2.0 * math.pi))
        return v * float(np.asarray(force(np.array([v])))[0]) * density

    upper = quad(integrand, 0.0, np.inf, epsabs=0.0, epsrel=1e-11, limit=200)[0]
    lower = quad(integrand, -np.inf, 0.0, epsabs=0.0, epsrel=1e-11, limit=200)[0]
    return (upper + lower) / sigma**2


# --- tolerances -------------------------------------------------------------------------


@dataclass(frozen=True)
class Tolerances:
    """Convergence tests and caps of the iterations (see the module docstring).

    Attributes
    ----------
    damping_rtol : float
        HL/DHL: ``|c − C2|/C2`` test (listing: DELTA = 0.05).
    stiffness_atol_N_per_m, stiffness_rtol : float
        HL/DHL: ``|Δk| ≤ atol + rtol·|k|`` (listing: 10·DELTA = 0.5 lbf/ft, absolute).
    sl_xtol : float
        SL: a search stops when its step falls below ``sl_xtol·|x|``.
    sl_outer_rtol : float
        SL: alternation stops when ``|Δc| ≤ rtol·c`` and ``|Δk| ≤ rtol·k``.
    min_amplitude_m : float
        HL/DHL "stuck" exit, ``Z ≤`` this (listing: DELTA/1000 ft).
    max_iterations : int
        Safeguard on every loop (the listings have none).
    sl_max_outer : int
        SL: most damping/stiffness alternations.

    Examples
    --------
    >>> from suspension_lib.stochastic.linearization import DEFAULT_TOLERANCES, LISTING_TOLERANCES
    >>> DEFAULT_TOLERANCES.damping_rtol, LISTING_TOLERANCES.damping_rtol
    (1e-12, 0.05)
    """

    damping_rtol: float = 1e-12
    stiffness_atol_N_per_m: float = 0.0
    stiffness_rtol: float = 1e-12
    sl_xtol: float = 1e-10
    sl_outer_rtol: float = 1e-7
    min_amplitude_m: float = 0.05 / 1000.0 * units.FT_TO_M
    max_iterations: int = 20000
    sl_max_outer: int = 200


DEFAULT_TOLERANCES = Tolerances()
"""Tight tolerances: HL/DHL return a linear system to rounding; SL to ~1e-7 relative (the
minimum of a least-squares objective is only located to about √ε)."""
LISTING_TOLERANCES = Tolerances(
    damping_rtol=0.05,
    stiffness_atol_N_per_m=0.5 * units.LBF_PER_FT_TO_N_PER_M,
    stiffness_rtol=0.0,
    sl_xtol=1e-4,
    sl_outer_rtol=0.5 * units.LBF_PER_FT_TO_N_PER_M / (141.6 * units.LBF_PER_FT_TO_N_PER_M),
)
"""The listings' DELTA = 0.05 rules (SL ones restated relative to the listing's k_s)."""

#: Caps of the HL iterations (listing values converted to SI). ``None``: no such test.
_DAMPING_CAP = {
    "HLEM": 1e5 * units.LBF_S_PER_FT_TO_N_S_PER_M,
    "DHLEM": 1e7 * units.LBF_S_PER_FT_TO_N_S_PER_M,
    "HLFM": 1e5 * units.LBF_S_PER_FT_TO_N_S_PER_M,
    "DHLFM": 1e7 * units.LBF_S_PER_FT_TO_N_S_PER_M,
}
_DENOMINATOR_CAP: dict[str, float | None] = {
    "HLEM": None,
    "DHLEM": 1e12 * units.LBF_PER_FT_TO_N_PER_M**2,
    "HLFM": 1e12 * units.LBF_PER_FT_TO_N_PER_M**2,
    "DHLFM": 1e12 * units.LBF_PER_FT_TO_N_PER_M**2,
}
START_DAMPING_N_S_PER_M = 1.0 * units.LBF_S_PER_FT_TO_N_S_PER_M
"""HL/DHL start ``C1=1.`` (lbf·s/ft)."""
END_STOP_STIFFNESS_N_PER_M = 1e5 * units.LBF_PER_FT_TO_N_PER_M
"""HL/DHL end stop ``K=10E4`` (lbf/ft) when ``Z ≥ V0/A``."""
SL_STIFFNESS_STEP_N_PER_M = 10.0 * units.LBF_PER_FT_TO_N_PER_M
"""SL stiffness search step ``INCK=10.`` (lbf/ft)."""
SL_CLIP = {"SLEM": 0.9, "SLFM": 1.0}
"""SL amplitude clip as a fraction of V0/A (SHL50 ``ZMAX=.9*VO/AC``, SL50 ``ZMAX=VO/AC``)."""


# --- linear response --------------------------------------------------------------------


def linear_response(
    mass_kg: float,
    damping: float | np.ndarray,
    stiffness: float | np.ndarray,
    spectrum: Spectrum,
) -> tuple[np.ndarray, np.ndarray]:
    """Response spectra of a linear system, eqs. 7.1 and 7.2.

    Parameters
    ----------
    mass_kg : float
        m.
    damping, stiffness : float or ndarray
        c (N·s/m) and k (N/m), one value or one per line.
    spectrum : Spectrum
        The input spectrum S_i.

    Returns
    -------
    ms_acceleration : ndarray
        ``|H_a|² S_i``, (m/s²)² per line (eq. 7.1).
    rms_displacement_m : ndarray
        ``√(|H_r/ω²|² S_i) = |H_r| Y/√2``, m per line (eq. 7.2).

    Examples
    --------
    >>> from suspension_lib.stochastic import spectra
    >>> from suspension_lib.stochastic.linearization import linear_response
    >>> acc, disp = linear_response(30.0, 300.0, 3000.0, spectra.white(1.0))
    >>> acc.shape, round(float(acc[0]), 4), round(float(disp.max()), 5)
    ((40,), 1.206, 0.01146)
    """
    w = spectrum.omega_rad_per_s
    c = np.broadcast_to(np.asarray(damping, float), w.shape)
    k = np.broadcast_to(np.asarray(stiffness, float), w.shape)
    s = spectrum.ms_acceleration_m2_per_s4
    acc = np.empty_like(w)
    disp = np.empty_like(w)
    for i in range(w.size):  # scalar loop: infinite c or k (stuck, end stop) handled exactly
        ha2, hr2 = _transmissibilities(mass_kg, float(c[i]), float(k[i]), float(w[i]))
        acc[i] = ha2 * s[i]
        disp[i] = math.sqrt(hr2 * s[i]) / w[i] ** 2
    return acc, disp


def _transmissibilities(m: float, c: float, k: float, w: float) -> tuple[float, float]:
    """``|H_a|²`` and ``|H_r|²`` of eqs. 7.1/7.2, with the rigid limits for c or k → ∞."""
    if math.isinf(c) or math.isinf(k):
        return 1.0, 0.0
    d = (k - m * w * w) ** 2 + (c * w) ** 2
    if d == 0.0:
        return math.inf, math.inf
    return (k * k + (c * w) ** 2) / d, (m * w * w) ** 2 / d


# --- results ----------------------------------------------------------------------------


@dataclass(frozen=True)
class LinearizationResult:
    """Response spectra and equivalent coefficients of one method.

    Attributes
    ----------
    method : str
        One of :data:`METHODS`.
    case : str
        Nonlinearity case (:data:`CASES`) or ``"custom"``.
    spectrum_name : str
        Input spectrum name; ``is_reconstruction`` says whether it is the reconstruction.
    is_reconstruction : bool
        Whether the input spectrum is the reconstructed field spectrum.
    frequencies_hz, input_ms_acceleration : ndarray
        The lines and their S_i, (m/s²)².
    ms_acceleration : ndarray
        Mean-square absolute acceleration per line (eq. 7.1), (m/s²)².
    rms_displacement_m : ndarray
        Rms relative displacement per line (eq. 7.2), m.
    equivalent_damping_N_s_per_m, equivalent_stiffness_N_per_m : ndarray
        c_eq, k_eq per line (the global value broadcast for SL and HL methods).
    linearization_frequency_hz : float or None
        The line where HLEM/HLFM linearize (None for the others).
    iterations : ndarray
        Iterations used (per line for DHL; one value broadcast otherwise).
    exit_reason : tuple of str
        Per line: ``converged``, ``damping cap``, ``amplitude floor``, ``denominator cap``,
        ``end stop``, ``no excitation``, ``max iterations`` or (SL) ``no interior minimum``.
    notes : tuple of str
        Listing deviations and assumptions that apply to this result.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.stochastic import spectra
    >>> from suspension_lib.stochastic.linearization import linearize
    >>> r = linearize(params.load("stochastic").system, spectra.load("field"), "HLFM")
    >>> r.label, r.frequencies_hz.size, r.is_reconstruction
    ('HLFM (all, field (reconstruction))', 40, True)
    >>> set(r.exit_reason)
    {'converged'}
    """

    method: str
    case: str
    spectrum_name: str
    is_reconstruction: bool
    frequencies_hz: np.ndarray
    input_ms_acceleration: np.ndarray
    ms_acceleration: np.ndarray
    rms_displacement_m: np.ndarray
    equivalent_damping_N_s_per_m: np.ndarray
    equivalent_stiffness_N_per_m: np.ndarray
    linearization_frequency_hz: float | None = None
    iterations: np.ndarray = field(default_factory=lambda: np.zeros(0, int))
    exit_reason: tuple[str, ...] = ()
    notes: tuple[str, ...] = ()

    @property
    def label(self) -> str:
        """``METHOD (case, spectrum[ reconstruction])`` for legends."""
        spec = self.spectrum_name + (" (reconstruction)" if self.is_reconstruction else "")
        return f"{self.method} ({self.case}, {spec})"

    def plot(self, axes: Any = None, truth: Any = None, **kwargs: Any) -> Any:
        """Plot the ms acceleration and rms displacement spectra (Figs. 7.10-7.13 style).

        Parameters
        ----------
        axes : pair of Axes, optional
            Where to draw; a new two-panel figure if ``None``.
        truth : TrueResponse, optional
            Drawn beside the method (black).
        **kwargs
            Passed to ``Axes.plot`` for the method's curves.
        """
        kwargs.setdefault("label", self.method)
        kwargs.setdefault("marker", ".")
        axes = plot_response_spectra(self, axes, **kwargs)
        if truth is not None:
            plot_response_spectra(truth, axes, color="black", linewidth=1.2, label="true (SM50)")
        return axes


def plot_spectrum(
    result: Any,
    quantity: str = "acceleration",
    ax: Any = None,
    title: str | None = None,
    **kwargs: Any,
) -> Any:
    """Draw one response spectrum of a result against frequency (Figs. 7.10-7.17).

    Parameters
    ----------
    result : LinearizationResult, TrueResponse or MonteCarloResult
        Anything with ``frequencies_hz``, ``ms_acceleration`` and ``rms_displacement_m``.
    quantity : {"acceleration", "displacement"}
        The ms acceleration per line, (m/s²)², or the rms relative displacement per line, mm.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new book-style figure if ``None``.
    title : str, optional
        Axes title.
    **kwargs
        Passed to ``Axes.plot``.

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> import numpy as np
    >>> from suspension_lib import params
    >>> from suspension_lib.stochastic import linearization, spectra
    >>> sp = spectra.white(0.1, np.array([2.0, 6.0]))
    >>> res = linearization.linearize(params.load("stochastic").system, sp, "DHLFM")
    >>> linearization.plot_spectrum(res, "displacement").get_ylabel()
    'rms relative displacement [mm]'
    """
    from suspension_lib import plotting

    if quantity == "acceleration":
        y, ylabel = result.ms_acceleration, "ms acceleration [(m/s²)²]"
    elif quantity == "displacement":
        y, ylabel = result.rms_displacement_m * 1e3, "rms relative displacement [mm]"
    else:
        raise ValueError(f"quantity must be 'acceleration' or 'displacement' (got {quantity!r})")
    if ax is None:
        _, ax = plotting.figure()
    ax.plot(result.frequencies_hz, y, **kwargs)
    plotting.label(ax, "frequency f [Hz]", ylabel, title)
    return ax


def plot_response_spectra(result: Any, axes: Any = None, **kwargs: Any) -> Any:
    """Draw a result's ms acceleration and rms displacement spectra on two panels.

    ``result`` has ``frequencies_hz``, ``ms_acceleration``, ``rms_displacement_m``,
    ``spectrum_name``, ``is_reconstruction`` and ``case`` (a linearization or the true
    response); ``kwargs`` go to ``Axes.plot`` (:func:`plot_spectrum` draws each panel).
    """
    from suspension_lib import plotting

    if axes is None:
        _, axes = plotting.figure(ncols=2)
    spec = result.spectrum_name + (" (reconstruction)" if result.is_reconstruction else "")
    plot_spectrum(result, "acceleration", axes[0], title=spec, **kwargs)
    plot_spectrum(result, "displacement", axes[1], title=result.case, **kwargs)
    for ax in axes:
        ax.legend()
    return axes


# --- pattern search of SHL50/SL50 -------------------------------------------------------


def _pattern_search(
    objective: Callable[[float], float],
    start: float,
    step: float,
    direction: float,
    xtol: float,
    max_evaluations: int,
) -> tuple[float, int]:
    """The listings' one-directional search with back-off (SHL50/SL50 loops 20 and 80).

    From ``start`` take steps ``direction·step`` while the objective decreases and x stays
    > 0. On failure go back 2.1 steps and divide the step by 10 (``CEQ1=CEQ1+(21./10.)*INC;
    INC=INC/10.``; the search then restarts from there, re-bracketing the best point).
    Stops when ``step < xtol·|best|``. Returns the best point and the evaluations used.
    """
    x = start
    previous = math.inf
    best_x, best_f = start, objective(start)
    evaluations = 1
    while evaluations < max_evaluations:
        trial = x + direction * step
        value = objective(trial) if trial > 0.0 else math.inf
        evaluations += 1
        if value < best_f:
            best_x, best_f = trial, value
        if value < previous and trial > 0.0:
            previous = value
            x = trial
            continue
        if step <= xtol * max(abs(best_x), 1e-300):
            break
        x = trial - direction * 2.1 * step
        step /= 10.0
        previous = math.inf
    return best_x, evaluations


def _grid_start(
    objective: Callable[[float], float], lo: float, hi: float, n: int
) -> tuple[float, float, bool]:
    """Start for the damping search: the grid point above the first interior minimum.

    Returns ``(start, step, found)``: the search then descends from ``start`` in steps
    ``step``. Without an interior minimum (the objective falls all the way to the top of the
    grid, the response vanishing as c grows) the start is the shoulder of the objective, the
    point of least slope in ``log c``, and ``found`` is ``False``.
    """
    grid = _geomspace(lo, hi, n)
    values = np.array([objective(float(c)) for c in grid])
    interior = [
        i for i in range(1, n - 1) if values[i] <= values[i - 1] and values[i] <= values[i + 1]
    ]
    found = bool(interior)
    if found:
        i = interior[0]
    else:
        slope = np.abs(np.diff(values))
        i = int(np.argmin(slope[:-1]))
    return float(grid[i + 1]), float(grid[i + 1] - grid[i]), found


# --- the methods ------------------------------------------------------------------------


def _sl_method(
    method: str, terms: NonlinearTerms, spectrum: Spectrum, tol: Tolerances
) -> tuple[float, float, int, str]:
    """SHL50 (energy) or SL50 (force): one (c, k) for the whole spectrum."""
    m = terms.mass_kg
    w = spectrum.omega_rad_per_s
    s = spectrum.ms_acceleration_m2_per_s4
    amp_in = spectrum.amplitudes_m()
    t_q, f_c, lam = terms.quadratic_kg_per_m, terms.coulomb_N, terms.laminar_N_s_per_m
    energy = method == "SLEM"
    clip = SL_CLIP[method] * terms.exhaustion_travel_m

    def rel_amplitude(c: float, k: float) -> np.ndarray:
        # Z_j = |H_r| Y_j (deviation 1: (Mω²)²/D, not M⁴ω⁴/D)
        d = (k - m * w * w) ** 2 + (c * w) ** 2
        return m * w * w * amp_in / np.sqrt(d)

    def damping_objective(c: float, k: float) -> float:
        zdot = w * rel_amplitude(c, k)  # ZDOT(J) = SQRT(H2*2*SI)/W, velocity amplitude
        if energy:
            # SHL50 loop 70, each line with its own ω (deviation 2):
            # [(Ż²/ω)(c − L − 8TŻ/(3π) − 4F/(πŻ))]², written without dividing by Ż
            r = (zdot**2 * (c - lam) - 8.0 * t_q * _libm(_cube, zdot) / (3.0 * math.pi)) / w
            r -= 4.0 * f_c * zdot / (math.pi * w)
        else:
            # SL50 loop 70: [c ż_r − (L ż_r + T ż_r² + F)]², ż_r = .70711 Ż
            v = RMS_FACTOR * zdot
            r = (c - lam) * v - t_q * v**2 - np.where(s > 0.0, f_c, 0.0)
        return float(np.sum(r**2))

    def stiffness_objective(k: float, c: float) -> float:
        z = np.minimum(rel_amplitude(c, k), clip)  # IF(Z/.70711 .GT. ZMAX) clip
        if energy:
            # SHL50 loop 75 (deviation 7): ½Z²(k − k_s) − ½|MRT ln(1 − (AZ/V0)²)|
            air = 0.0
            if terms.air_on:
                u2 = (terms.air_area_m2 * z / terms.air_volume_m3) ** 2
                air = np.abs(terms.gas_constant_J * _libm(_log1p, -u2))
            r = 0.5 * z**2 * (k - terms.spring_rate_N_per_m) - 0.5 * air
        else:
            # SL50 loop 75: k z_r − (k_s z_r + |MRT/(V0 − A z_r) − MRT/(V0 + A z_r)|·½A)
            zr = RMS_FACTOR * z
            air = 0.0
            if terms.air_on:
                a, v0, mrt = terms.air_area_m2, terms.air_volume_m3, terms.gas_constant_J
                air = np.abs(mrt / (v0 - a * zr) - mrt / (v0 + a * zr)) * 0.5 * a
            r = (k - terms.spring_rate_N_per_m) * zr - air
        return float(np.sum(r**2))

    k = terms.spring_rate_N_per_m
    c_crit = 2.0 * math.sqrt(terms.tangent_stiffness_N_per_m * m)
    c = math.nan
    iterations = 0
    budget = tol.max_iterations
    found = True
    for iterations in range(1, tol.sl_max_outer + 1):  # noqa: B007 (reported)
        c_last, k_last = c, k
        start, step, found = _grid_start(
            lambda cc, kk=k: damping_objective(cc, kk), 1e-4 * c_crit, 1e2 * c_crit, 121
        )
        c, _ = _pattern_search(
            lambda cc, kk=k: damping_objective(cc, kk), start, step, -1.0, tol.sl_xtol, budget
        )
        k_start = max(k - 2.0 * SL_STIFFNESS_STEP_N_PER_M, 1e-9 * terms.spring_rate_N_per_m)
        k, _ = _pattern_search(
            lambda kk, cc=c: stiffness_objective(kk, cc),
            k_start,
            SL_STIFFNESS_STEP_N_PER_M,
            +1.0,
            tol.sl_xtol,
            budget,
        )
        if (
            math.isfinite(c_last)
            and abs(c - c_last) <= tol.sl_outer_rtol * abs(c)
            and abs(k - k_last) <= tol.sl_outer_rtol * abs(k)
        ):
            return c, k, iterations, "converged" if found else "no interior minimum"
    return c, k, iterations, "max iterations"


# The damping fixed point of the harmonic iterations, compiled (issue #15: the iterations made
# 7 million law evaluations in chapter 8 and as many in chapter 7, each a few microseconds of
# Python). The compiled loop does the same IEEE-754 double operations in the same order as
# the Python loop did, so every result is bit-identical: the laws are the same functions
# (_force_law, _energy_law) compiled, a division by zero gives ±inf or NaN as NumPy's array
# path gave (error_model="numpy"), and Python's ``x ** 2``, which is the C library's
# ``pow(x, 2.0)`` (it differs from ``x * x`` in about 1 of 1200 doubles), is ``x ** two``
# with ``two = 2.0`` passed at run time: compiled, that is the same ``pow`` (a constant
# exponent would be folded by LLVM into ``x * x``).
# The stiffness updates between the fixed points are compiled too (_stiffness_update, in
# _harmonic_loop): there were as many of them as fixed points (158 000 in chapter 8, 128 000
# in chapter 7), each some 20 microseconds of NumPy on one number. They are NumPy's
# operations on a double: its ``x ** 2`` of a scalar is ``pow(x, 2.0)`` (passed as ``two``,
# as above), of a 0-d array ``x * x``, and the log1p of energy_stiffness is the C library's
# (_libm), as numba's.
# Numba is imported, and the loops compiled or loaded from numba's cache, at the first
# iteration, not at import.
_FIXED_POINT_CONVERGED, _DAMPING_CAPPED, _AMPLITUDE_FLOOR, _DENOMINATOR_CAPPED, _NO_FIXED_POINT = (
    range(5)
)
_fixed_point_kernel: Any = None
_harmonic_kernel: Any = None
# Set by _fixed_point() before it compiles the loops that call them.
_force_law_compiled: Any = None
_energy_law_compiled: Any = None
_stiffness_compiled: Any = None
# Outcomes of _harmonic_loop beyond the fixed point's caps, and what _harmonic_iteration says.
_H_CONVERGED, _H_END_STOP, _H_MAX_ITERATIONS = range(5, 8)
_HARMONIC_REASONS = {
    _DAMPING_CAPPED: "damping cap",
    _AMPLITUDE_FLOOR: "amplitude floor",
    _DENOMINATOR_CAPPED: "denominator cap",
    _H_CONVERGED: "converged",
    _H_END_STOP: "end stop",
    _H_MAX_ITERATIONS: "max iterations",
}


def _damping_fixed_point(
    energy: bool,
    omega: float,
    c: float,
    k: float,
    mw2: float,
    mw2y: float,
    laws: tuple[float, float, float],
    rtol: float,
    floor: float,
    c_cap: float,
    has_d_cap: bool,
    d_cap: float,
    it: int,
    max_it: int,
    two: float,
) -> tuple[int, float, float, int]:
    """Iterations ``it`` … ``max_it`` of HL50/EHL50/PFL50/ESL50 loop 20 at a fixed ``k``,
    until the damping meets its tolerance or a cap (compiled by :func:`_fixed_point`).

    ``laws`` is (T, F, L); ``two`` is 2.0 (see the comment above). Returns (outcome, c, the
    amplitude z of the last iteration, the iteration it ended at).
    """
    q, f, lam = laws
    z = 0.0
    while it <= max_it:
        d = (k - mw2) ** two + (omega * c) ** two
        z = mw2y / math.sqrt(d)
        if energy:
            c2 = _energy_law_compiled(omega, z, q, f, lam)
        else:
            c2 = _force_law_compiled(RMS_FACTOR * omega * z, q, f, lam)
        err = c - c2
        converged_c = abs(err) <= rtol * abs(c2) if math.isfinite(c2) else False
        c = abs(c2 + err / 2.0)
        if c >= c_cap or not math.isfinite(c):
            return _DAMPING_CAPPED, c, z, it
        if abs(z) <= floor:
            return _AMPLITUDE_FLOOR, c, z, it
        if has_d_cap and d >= d_cap:
            return _DENOMINATOR_CAPPED, c, z, it
        if converged_c:
            return _FIXED_POINT_CONVERGED, c, z, it
        it += 1
    return _NO_FIXED_POINT, c, z, max_it


def _stiffness_update(
    energy: bool,
    z: float,
    spring: float,
    gas: float,
    area: float,
    volume: float,
    tangent: float,
    two: float,
) -> float:
    """:func:`energy_stiffness` (``energy``) or :func:`force_stiffness` at one amplitude z, m,
    with the air on, as NumPy computes them (compiled in :func:`_fixed_point`; ``two`` = 2.0,
    see the comment above); N/m."""
    if energy:
        u2 = (area * z / volume) ** two
        if not u2 < 1.0:
            return spring + math.inf
        if z > 0.0:
            return spring + -gas * math.log1p(-u2) / (z * z)
        return spring + tangent
    zr = RMS_FACTOR * z
    denom = volume**two - (area * zr) ** two
    if denom > 0.0:
        return spring + gas * area**two / denom
    return spring + math.inf


def _harmonic_loop(
    energy: bool,
    omega: float,
    mass_terms: tuple[float, float],
    damping_rules: tuple[tuple[float, float, float], float, float, float, bool, float],
    max_it: int,
    two: float,
    air: tuple[float, float, float, float, float],
    air_on: bool,
    exhaustion_m: float,
    k_rules: tuple[float, float],
    c_start: float,
    k_end_stop: float,
) -> tuple[int, float, float, int]:
    """HL50/EHL50/PFL50/ESL50 loop 20 at one line (compiled by :func:`_fixed_point`): the
    damping's fixed point at each k (:func:`_damping_fixed_point`), then the stiffness at its
    amplitude (:func:`_stiffness_update`), until k settles (``k_rules``: |Δk| ≤ atol +
    rtol·|k|), a cap, the end stop or ``max_it``. ``mass_terms`` is (mω², mω²Y),
    ``damping_rules`` the fixed point's (laws, rtol, floor, c_cap, has_d_cap, d_cap), ``air``
    (k_s, MRT, A, V0, MRT A²/V0²). Returns (outcome, c, k, the iteration it ended at); a
    cap's c is inf."""
    mw2, mw2y = mass_terms
    laws, rtol, floor, c_cap, has_d_cap, d_cap = damping_rules
    k_atol, k_rtol = k_rules
    c = c_start
    k = air[0]
    it = 1
    while it <= max_it:
        outcome, c, z, it = _fixed_point_kernel(
            energy, omega, c, k, mw2, mw2y, laws, rtol, floor, c_cap, has_d_cap, d_cap, it,
            max_it, two,
        )  # fmt: skip
        if (
            outcome == _DAMPING_CAPPED
            or outcome == _AMPLITUDE_FLOOR
            or outcome == _DENOMINATOR_CAPPED
        ):
            return outcome, math.inf, k, it
        if outcome == _NO_FIXED_POINT:
            break
        if not air_on:
            return _H_CONVERGED, c, k, it
        if z >= exhaustion_m:
            return _H_END_STOP, c, k_end_stop, it
        k_old = k
        k = _stiffness_compiled(energy, z, air[0], air[1], air[2], air[3], air[4], two)
        if abs(k_old - k) <= k_atol + k_rtol * abs(k):
            return _H_CONVERGED, c, k, it
        it += 1
    return _H_MAX_ITERATIONS, c, k, max_it


def _fixed_point() -> Any:
    """:func:`_damping_fixed_point` compiled (numba, cached on disk; at the first call), and
    :func:`_harmonic_loop` with it."""
    global _fixed_point_kernel, _harmonic_kernel
    global _force_law_compiled, _energy_law_compiled, _stiffness_compiled
    if _fixed_point_kernel is None:
        import numba

        options = {"cache": True, "error_model": "numpy"}
        _force_law_compiled = numba.njit(**options)(_force_law)
        _energy_law_compiled = numba.njit(**options)(_energy_law)
        _stiffness_compiled = numba.njit(**options)(_stiffness_update)
        _fixed_point_kernel = numba.njit(**options)(_damping_fixed_point)
        _harmonic_kernel = numba.njit(**options)(_harmonic_loop)
    return _fixed_point_kernel


def _harmonic_iteration(
    method: str, terms: NonlinearTerms, omega: float, amplitude: float, tol: Tolerances
) -> tuple[float, float, int, str]:
    """HL50/EHL50/PFL50/ESL50 loop 20: (c, k) at one line; see the module docstring.

    The loop is :func:`_harmonic_loop` (compiled): the damping's fixed point at each ``k``
    (:func:`_damping_fixed_point`), the stiffness update between them
    (:func:`energy_stiffness`, :func:`force_stiffness` as :func:`_stiffness_update`).
    """
    if amplitude <= 0.0:
        return math.nan, math.nan, 0, "no excitation"
    m = terms.mass_kg
    d_cap = _DENOMINATOR_CAP[method]
    mw2 = m * omega * omega
    _fixed_point()
    air = (
        terms.spring_rate_N_per_m,
        terms.gas_constant_J,
        terms.air_area_m2,
        terms.air_volume_m3,
        terms.air_stiffness_N_per_m,
    )
    damping_rules = (
        (terms.quadratic_kg_per_m, terms.coulomb_N, terms.laminar_N_s_per_m),
        tol.damping_rtol,
        tol.min_amplitude_m,
        _DAMPING_CAP[method],
        d_cap is not None,
        0.0 if d_cap is None else d_cap,
    )
    outcome, c, k, it = _harmonic_kernel(
        method in ("HLEM", "DHLEM"), omega, (mw2, mw2 * amplitude), damping_rules,
        tol.max_iterations, 2.0, air, terms.air_on, terms.exhaustion_travel_m,
        (tol.stiffness_atol_N_per_m, tol.stiffness_rtol), START_DAMPING_N_S_PER_M,
        END_STOP_STIFFNESS_N_PER_M,
    )  # fmt: skip
    return c, k, it, _HARMONIC_REASONS[outcome]


def _linearization_line(
    spectrum: Spectrum, terms: NonlinearTerms, frequency_hz: float | None
) -> int:
    """Index of the HLEM/HLFM line (§7.5.1(b); HL50 ``TYPE IN FREQ*2``, ``READ*,LIM``).

    A given frequency: the nearest line. Otherwise the peak line of the spectrum; for a flat
    spectrum the natural frequency f_n (tangent stiffness), truncated to a line as the
    listing's integer ``LIM = FREQ*2`` would be (the largest line ≤ f_n, else the first):
    1.11 Hz (spring only) and 1.25 Hz (with the air) both give the 1.0 Hz line.
    """
    f = spectrum.frequencies_hz
    if frequency_hz is not None:
        return int(np.argmin(np.abs(f - frequency_hz)))
    s = spectrum.ms_acceleration_m2_per_s4
    if not np.allclose(s, s[0], rtol=1e-9, atol=0.0):
        return int(np.argmax(s))
    below = np.nonzero(f <= terms.natural_frequency_hz * (1.0 + 1e-12))[0]
    return int(below[-1]) if below.size else 0


_NOTES = {
    "SLEM": (
        "SHL50: H2 = (Mω²)²/D used for the printed M⁴ω⁴/D",
        "SHL50: each line's own ω in the energy residual (listing: stale W of loop 60)",
        "SHL50: stiffness residual read as ½Z²[k − k_s − |MRT ln(1−(AZ/V0)²)|/Z²] (OCR garbled)",
        "SHL50: start of the damping search from a log grid (listing: typed-in CEQ)",
    ),
    "SLFM": (
        "SL50: H2 = (Mω²)²/D used for the printed M⁴ω⁴/D",
        "SL50: start of the damping search from a log grid (listing: typed-in CEQ)",
    ),
    "HLEM": ("HL50: each line's own AMP in DISP (listing: the AMP of the linearization line)",),
    "HLFM": ("PFL50: each line's own AMP in DISP (listing: the AMP of the linearization line)",),
    "DHLEM": (),
    "DHLFM": (),
}


def linearize(
    params: SystemParams,
    spectrum: Spectrum,
    method: str,
    case: str | Sequence[float] = "all",
    linearization_frequency_hz: float | None = None,
    tolerances: Tolerances = DEFAULT_TOLERANCES,
    listing_stale_amplitude: bool = False,
) -> LinearizationResult:
    """Equivalent linearization of the suspension and its response spectra (§7.5).

    Parameters
    ----------
    params : SystemParams
        The parameter set before the switches (``ParameterSet.load("stochastic").system``
        is the Appendix III set).
    spectrum : Spectrum
        Input spectrum (``spectra.load("white" | "field" | path)``).
    method : str
        One of :data:`METHODS`.
    case : str or triple
        Nonlinearity case applied with :func:`apply_case` (default ``"all"``).
    linearization_frequency_hz : float, optional
        HLEM/HLFM: the line to linearize at (nearest line used). Default: the peak line of
        the spectrum, or for a flat one the natural frequency truncated to a line
        (§7.5.1(b); the listing asks for it, ``TYPE IN FREQ*2``).
    tolerances : Tolerances
        Convergence rules (:data:`DEFAULT_TOLERANCES` or :data:`LISTING_TOLERANCES`).
    listing_stale_amplitude : bool
        HLEM/HLFM: reproduce the listing's DISP with the linearization line's AMP.

    Returns
    -------
    LinearizationResult

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.stochastic import spectra
    >>> from suspension_lib.stochastic.linearization import linearize
    >>> system = params.load("stochastic").system
    >>> r = linearize(system, spectra.load("field"), "DHLFM")
    >>> round(float(r.ms_acceleration.sum()), 3), round(float(r.rms_displacement_m.max()), 5)
    (12.008, 0.01474)
    >>> r = linearize(system, spectra.load("white"), "SLEM", case="coulomb")
    >>> r.method, r.case, round(float(r.equivalent_damping_N_s_per_m[0]), 1)
    ('SLEM', 'coulomb', 11.9)
    """
    if method not in METHODS:
        raise ParameterError(f"method: must be one of {', '.join(METHODS)} (got {method!r})")
    system = apply_case(params, case)
    terms = NonlinearTerms.from_params(system)
    n = spectrum.frequencies_hz.size
    w = spectrum.omega_rad_per_s
    amp = spectrum.amplitudes_m()
    notes = list(_NOTES[method])
    if spectrum.is_reconstruction:
        notes.insert(0, "input spectrum is a RECONSTRUCTION (LBSPC2.DAT was never published)")
    lin_f: float | None = None

    if method in ("SLEM", "SLFM"):
        c, k, it, why = _sl_method(method, terms, spectrum, tolerances)
        cc, kk = np.full(n, c), np.full(n, k)
        iterations, reasons = np.full(n, it), (why,) * n
    elif method in ("HLEM", "HLFM"):
        j = _linearization_line(spectrum, terms, linearization_frequency_hz)
        lin_f = float(spectrum.frequencies_hz[j])
        c, k, it, why = _harmonic_iteration(method, terms, float(w[j]), float(amp[j]), tolerances)
        cc, kk = np.full(n, c), np.full(n, k)
        iterations, reasons = np.full(n, it), (why,) * n
    else:
        out = [
            _harmonic_iteration(method, terms, float(w[j]), float(amp[j]), tolerances)
            for j in range(n)
        ]
        cc = np.array([o[0] for o in out])
        kk = np.array([o[1] for o in out])
        iterations = np.array([o[2] for o in out])
        reasons = tuple(o[3] for o in out)

    acc, disp = linear_response(terms.mass_kg, np.where(np.isnan(cc), 0.0, cc), kk, spectrum)
    acc = np.where(np.isnan(cc), 0.0, acc)
    disp = np.where(np.isnan(cc), 0.0, disp)
    if method in ("HLEM", "HLFM") and listing_stale_amplitude:
        j = int(np.argmin(np.abs(spectrum.frequencies_hz - (lin_f or 0.0))))
        stale = amp[j] / np.where(amp > 0.0, amp, np.inf)
        disp = disp * np.where(amp > 0.0, stale, 0.0)
        notes = [x for x in notes if "own AMP" not in x]
        notes.append("listing's stale AMP reproduced in DISP (listing_stale_amplitude=True)")
    return LinearizationResult(
        method=method,
        case=case_name(case),
        spectrum_name=spectrum.name,
        is_reconstruction=spectrum.is_reconstruction,
        frequencies_hz=spectrum.frequencies_hz.copy(),
        input_ms_acceleration=spectrum.ms_acceleration_m2_per_s4.copy(),
        ms_acceleration=acc,
        rms_displacement_m=disp,
        equivalent_damping_N_s_per_m=cc,
        equivalent_stiffness_N_per_m=kk,
        linearization_frequency_hz=lin_f,
        iterations=np.asarray(iterations, int),
        exit_reason=tuple(reasons),
        notes=tuple(notes),
    )


def linearize_all(
    params: SystemParams,
    spectrum: Spectrum,
    case: str | Sequence[float] = "all",
    methods: Sequence[str] = METHODS,
    **options: Any,
) -> dict[str, LinearizationResult]:
    """:func:`linearize` for several methods; returns method → result (table row order).

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.stochastic import spectra
    >>> from suspension_lib.stochastic.linearization import linearize_all
    >>> runs = linearize_all(params.load("stochastic").system, spectra.load("field"))
    >>> list(runs)
    ['SLEM', 'HLEM', 'DHLEM', 'SLFM', 'HLFM', 'DHLFM']
    """
    return {m: linearize(params, spectrum, m, case, **options) for m in methods}


# --- the laboratory model: guidance stiction on the absolute velocity (§7.6.1, Fig. 7.14) ---


def _guided_line(
    terms: NonlinearTerms,
    guide_N: float,
    omega: float,
    amplitude: float,
    tol: Tolerances,
) -> tuple[complex, complex, float, float, float, int, str]:
    """DHLFM at one line with a guidance friction ``F_g sgn ẋ`` on the absolute velocity.

    The linear system is ``m ẍ + c ż + k z + c_g ẋ = 0``, ``z = x − y``. With ``D = k − mω²
    + iω(c + c_g)``: ``X/Y = (k + iωc)/D`` and ``Z/Y = (mω² − iωc_g)/D``. The seal, quadratic
    and air terms are linearized as DHLFM does (:func:`force_damping`, :func:`force_stiffness`
    at the relative amplitude Z); the guide friction the same way at the absolute amplitude
    X (``c_g = F_g/(ωX/√2)``). Both are relaxed as the listing relaxes ``c``
    (``c ← (c + C2)/2``), from the listing's start. Returns ``X/Y``, ``Z/Y``, ``c``, ``c_g``,
    ``k``, iterations, exit.

    The relaxation of ``c_g`` can converge very slowly: where the guide friction is about the
    seal friction, ``c_g``'s own map has a slope near 1 (with ``F_g = F_seal``, 23 of the 40
    field-spectrum lines were still drifting after 20000 relaxations, their spectrum up to
    3.7 times off). A line not converged after :data:`GUIDE_RELAXATION_LIMIT` relaxations
    goes on from where the relaxation has got to (:func:`_guided_root`): the fixed point
    it is heading for, found as a root in ``c_g``.
    """
    if amplitude <= 0.0:
        return 0j, 0j, math.nan, math.nan, math.nan, 0, "no excitation"
    cg = START_DAMPING_N_S_PER_M if guide_N > 0 else 0.0
    start = (START_DAMPING_N_S_PER_M, cg, terms.spring_rate_N_per_m)
    return _guided_relaxation(terms, guide_N, omega, amplitude, tol, start, hold_guide=False)


GUIDE_RELAXATION_LIMIT = 1000
"""Relaxations of the laboratory DHLFM (:func:`_guided_line`) after which a line not yet
converged is solved as a root in the guide damping (:func:`_guided_root`). Lines that meet
the rule sooner are the relaxation's own result; the fixed point is the same either way."""
GUIDE_BRACKET_STEPS = 200
"""Doubling steps of ``c_g`` at most while :func:`_guided_root` brackets its root."""


def _guided_root(
    terms: NonlinearTerms,
    guide_N: float,
    omega: float,
    amplitude: float,
    tol: Tolerances,
    state: tuple[float, float, float],
    used: int,
) -> tuple[complex, complex, float, float, float, int, str]:
    """The fixed point the laboratory DHLFM's relaxation is heading for, as a root in ``c_g``.

    With ``c_g`` held, ``c`` and ``k`` are relaxed as before, starting from the relaxation's
    state ``(c, k)`` (so on its branch: a stuck seal can be a second, self-consistent
    solution): :func:`_guided_relaxation`. The guide's law then gives ``φ(c_g) = F_g/(ωX/√2)``
    and the line's fixed point is a root of ``e(s) = ln φ − s``, ``s = ln c_g``. The root is
    bracketed from the relaxation's ``c_g`` outward (doubling steps toward the sign of ``e``)
    and found with Brent's method to ``damping_rtol`` in ``c_g``. A bracket that reaches the
    damping cap with ``e ≥ 0`` is a mass held by the guide (``held (guide)``, as the
    relaxation reports it). ``used`` relaxations were spent before; the total is returned.
    """
    cap = _DAMPING_CAP["DHLFM"]
    rms_omega = RMS_FACTOR * omega
    c, cg, k = state  # every relaxation at a held c_g starts from the relaxation's c and k

    def at(log_cg: float) -> tuple[complex, complex, float, float, float, int, str]:
        nonlocal used
        out = _guided_relaxation(
            terms, guide_N, omega, amplitude, tol, (c, math.exp(log_cg), k), hold_guide=True
        )
        used += out[5]
        return out

    def excess(log_cg: float) -> float:
        x = abs(at(log_cg)[0]) * amplitude
        return math.log(guide_N / (rms_omega * x)) - log_cg if x > 0.0 else math.inf

    top = math.log(cap)
    a = math.log(cg)
    ea = excess(a)
    step = math.log(2.0) if ea > 0.0 else -math.log(2.0)
    b, eb = a, ea
    # e → +∞ as c_g → 0 (X tends to the free fork's), so a search downward ends; upward it
    # ends at the cap. The bound on the steps only guards against a non-finite e.
    for _ in range(GUIDE_BRACKET_STEPS):
        if eb == 0.0 or (eb > 0.0) != (ea > 0.0):
            break
        a, ea = b, eb
        b = min(a + step, top)
        eb = excess(b)
        if b >= top and eb > 0.0:
            return 0j, -1.0 + 0j, c, math.inf, k, used, "held (guide)"
    else:
        return *at(b)[:5], used, "max iterations"
    try:
        root = brentq(
            excess, min(a, b), max(a, b), xtol=tol.damping_rtol, maxiter=tol.max_iterations
        )
    except RuntimeError:  # Brent did not converge within max_iterations
        return *at(b)[:5], used, "max iterations"
    x_ratio, z_ratio, c, cg, k, _, reason = at(root)
    return x_ratio, z_ratio, c, cg, k, used, reason


def _guided_relaxation(
    terms: NonlinearTerms,
    guide_N: float,
    omega: float,
    amplitude: float,
    tol: Tolerances,
    state: tuple[float, float, float],
    hold_guide: bool,
) -> tuple[complex, complex, float, float, float, int, str]:
    """The listing's relaxation of the laboratory DHLFM at one line, from ``(c, c_g, k)``.

    ``c`` (and ``c_g`` unless ``hold_guide``) relax as ``c ← (c + C2)/2``, ``k`` is updated
    once ``c`` has converged; the system and the returned values are those of
    :func:`_guided_line`. With ``hold_guide`` the guide damping stays ``c_g`` (what
    :func:`_guided_root` solves for); otherwise a line not converged after
    :data:`GUIDE_RELAXATION_LIMIT` relaxations goes on in :func:`_guided_root`.
    """
    m = terms.mass_kg
    cap = _DAMPING_CAP["DHLFM"]
    c, cg, k = state
    x_ratio, z_ratio = 0j, 0j
    for it in range(1, tol.max_iterations + 1):
        d = complex(k - m * omega * omega, omega * (c + cg))
        x_ratio = complex(k, omega * c) / d
        z_ratio = complex(m * omega * omega, -omega * cg) / d
        z = abs(z_ratio) * amplitude
        c2 = float(
            force_damping(
                omega, z, terms.quadratic_kg_per_m, terms.coulomb_N, terms.laminar_N_s_per_m
            )
        )
        ok_c = math.isfinite(c2) and abs(c - c2) <= tol.damping_rtol * abs(c2)
        ok_g = True
        if not hold_guide:
            x = abs(x_ratio) * amplitude
            cg2 = float(force_damping(omega, x, coulomb_N=guide_N)) if guide_N > 0 else 0.0
            ok_g = guide_N <= 0 or (math.isfinite(cg2) and abs(cg - cg2) <= tol.damping_rtol * cg2)
            cg = 0.5 * (cg + cg2)
        c = 0.5 * (c + c2)
        if not math.isfinite(c) or c >= cap or z <= tol.min_amplitude_m:
            return 1.0 + 0j, 0j, math.inf, cg, k, it, "stuck (seal)"
        if not hold_guide and (not math.isfinite(cg) or cg >= cap):
            return 0j, -1.0 + 0j, c, math.inf, k, it, "held (guide)"
        if not (ok_c and ok_g):
            if not hold_guide and guide_N > 0 and it == GUIDE_RELAXATION_LIMIT:
                return _guided_root(terms, guide_N, omega, amplitude, tol, (c, cg, k), it)
            continue
        if not terms.air_on:
            return x_ratio, z_ratio, c, cg, k, it, "converged"
        k_old = k
        k = float(force_stiffness(z, terms))
        if abs(k_old - k) <= tol.stiffness_atol_N_per_m + tol.stiffness_rtol * abs(k):
            return x_ratio, z_ratio, c, cg, k, it, "converged"
    return x_ratio, z_ratio, c, cg, k, tol.max_iterations, "max iterations"


def laboratory_dhlfm(
    params: SystemParams,
    spectrum: Spectrum,
    guide_friction_N: float | None = None,
    tolerances: Tolerances = DEFAULT_TOLERANCES,
) -> LinearizationResult:
    """DHLFM of the laboratory model with guidance stiction (§7.6.1, Fig. 7.14).

    The thesis applied the DHLFM "to the laboratory suspension model which included the
    guidance stiction (equations 4.2 and 4.3)" under the field spectrum. The guidance
    friction acts on the absolute velocity ẋ (eq. 4.3), so it is a damper to ground in the
    linear system; see :func:`_guided_line`. With ``guide_friction_N = 0`` this is
    :func:`linearize` with ``"DHLFM"`` and case ``"all"``.

    Parameters
    ----------
    params : SystemParams
        The system (all three nonlinearities act).
    spectrum : Spectrum
        Input spectrum (the thesis used the field spectrum, Fig. 7.6).
    guide_friction_N : float, optional
        Guidance friction F_g, N (default: ``params.guide_friction_N``). The thesis never
        prints it.
    tolerances : Tolerances
        Convergence rules.

    Returns
    -------
    LinearizationResult
        ``method`` ``"DHLFM"``, ``case`` ``"laboratory"``; ``equivalent_damping_N_s_per_m``
        is the relative (seal and damper) c per line. ``exit_reason`` per line:
        ``converged``, ``stuck (seal)`` (z = 0, the mass moves with the base), ``held
        (guide)`` (x = 0), ``no excitation`` or ``max iterations`` (not converged; see
        :func:`_guided_line`).

    Examples
    --------
    >>> import numpy as np
    >>> from suspension_lib import params
    >>> from suspension_lib.stochastic import spectra
    >>> from suspension_lib.stochastic.linearization import laboratory_dhlfm, linearize
    >>> system, field = params.load("stochastic").system, spectra.load("field")
    >>> free = laboratory_dhlfm(system, field, guide_friction_N=0.0)
    >>> bool(np.allclose(free.ms_acceleration, linearize(system, field, "DHLFM").ms_acceleration))
    True
    >>> lab = laboratory_dhlfm(system, field, guide_friction_N=system.seal_friction_N)
    >>> lab.case, bool(lab.ms_acceleration.sum() < free.ms_acceleration.sum())
    ('laboratory', True)
    """
    guide = params.guide_friction_N if guide_friction_N is None else float(guide_friction_N)
    if not (math.isfinite(guide) and guide >= 0.0):
        raise ParameterError(f"guide_friction_N: must be finite and >= 0 (got {guide})")
    terms = NonlinearTerms.from_params(params)
    w = spectrum.omega_rad_per_s
    amp = spectrum.amplitudes_m()
    s = spectrum.ms_acceleration_m2_per_s4
    out = [
        _guided_line(terms, guide, float(w[j]), float(amp[j]), tolerances) for j in range(w.size)
    ]
    acc = np.array([abs(o[0]) ** 2 for o in out]) * s
    disp = np.array([abs(o[1]) for o in out]) * amp * RMS_FACTOR
    notes = [
        "laboratory model: guidance stiction on ẋ (eq. 4.3) linearized as a damper to ground, "
        f"F_g = {guide:g} N (not printed in the thesis)"
    ]
    if spectrum.is_reconstruction:
        notes.insert(0, "input spectrum is a RECONSTRUCTION (LBSPC2.DAT was never published)")
    return LinearizationResult(
        method="DHLFM",
        case="laboratory",
        spectrum_name=spectrum.name,
        is_reconstruction=spectrum.is_reconstruction,
        frequencies_hz=spectrum.frequencies_hz.copy(),
        input_ms_acceleration=s.copy(),
        ms_acceleration=acc,
        rms_displacement_m=disp,
        equivalent_damping_N_s_per_m=np.array([o[2] for o in out]),
        equivalent_stiffness_N_per_m=np.array([o[4] for o in out]),
        iterations=np.array([o[5] for o in out], int),
        exit_reason=tuple(o[6] for o in out),
        notes=tuple(notes),
    )


def damping_parts(result: LinearizationResult, params: SystemParams) -> dict[str, np.ndarray]:
    """The equivalent damping of a DHL result split into its Coulomb and quadratic parts.

    Each part is the method's own formula (:func:`force_damping` for the force methods,
    :func:`energy_damping` for the energy ones) with only that term, at the line's relative
    amplitude ``Z = √2 z_rms``; used to say which term dominates where (§7.6.1: "in the 3 to
    10 Hz range, the dominant damping characteristic is due to coulomb friction").

    Returns
    -------
    dict
        ``coulomb_N_s_per_m`` and ``quadratic_N_s_per_m`` per line (NaN where stuck).

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.stochastic import spectra
    >>> from suspension_lib.stochastic.linearization import damping_parts, linearize
    >>> system = params.load("stochastic").system
    >>> parts = damping_parts(linearize(system, spectra.load("field"), "DHLFM"), system)
    >>> sorted(parts), parts["coulomb_N_s_per_m"].shape
    (['coulomb_N_s_per_m', 'quadratic_N_s_per_m'], (40,))
    """
    terms = NonlinearTerms.from_params(params)
    rule = energy_damping if result.method.endswith("EM") else force_damping
    w = 2.0 * math.pi * result.frequencies_hz
    z = result.rms_displacement_m / RMS_FACTOR
    moving = z > 0.0
    zz = np.where(moving, z, 1.0)
    coulomb = np.where(moving, rule(w, zz, coulomb_N=terms.coulomb_N), np.nan)
    quadratic = np.where(moving, rule(w, zz, quadratic_kg_per_m=terms.quadratic_kg_per_m), np.nan)
    return {"coulomb_N_s_per_m": coulomb, "quadratic_N_s_per_m": quadratic}


def energy_residual(result: LinearizationResult, params: SystemParams) -> np.ndarray:
    """Per line, ``|c − c_E(Z)|/c_E(Z)`` of a DHLEM result (§7.5.1: "the error (based on energy
    difference) is reduced to zero").

    ``c_E`` is :func:`energy_damping` at the line's own relative amplitude ``Z = √2 z_rms``:
    zero means the linear damper dissipates per cycle exactly the energy of the nonlinear
    one. NaN at lines that do not move (stuck).

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.stochastic import spectra
    >>> from suspension_lib.stochastic.linearization import energy_residual, linearize
    >>> system = params.load("stochastic").system
    >>> r = energy_residual(linearize(system, spectra.load("field"), "DHLEM"), system)
    >>> bool(np.nanmax(r) < 1e-9)
    True
    """
    terms = NonlinearTerms.from_params(apply_case(params, result.case))
    w = 2.0 * math.pi * result.frequencies_hz
    z = result.rms_displacement_m / RMS_FACTOR
    c = result.equivalent_damping_N_s_per_m
    ok = (z > 0.0) & np.isfinite(c)
    zz = np.where(ok, z, 1.0)
    ce = energy_damping(w, zz, terms.quadratic_kg_per_m, terms.coulomb_N, terms.laminar_N_s_per_m)
    return np.where(ok, np.abs(c - ce) / ce, np.nan)


def with_tolerances(tol: Tolerances, **changes: Any) -> Tolerances:
    """A copy of ``tol`` with some fields changed.

    Examples
    --------
    >>> from suspension_lib.stochastic.linearization import DEFAULT_TOLERANCES, with_tolerances
    >>> with_tolerances(DEFAULT_TOLERANCES, damping_rtol=0.05).damping_rtol
    0.05
    """
    return replace(tol, **changes)


__all__ = [
    "CASES",
    "DEFAULT_TOLERANCES",
    "LISTING_TOLERANCES",
    "METHODS",
    "PROGRAMS",
    "LinearizationResult",
    "NonlinearTerms",
    "Tolerances",
    "apply_case",
    "case_name",
    "case_switches",
    "damping_parts",
    "energy_residual",
    "energy_damping",
    "energy_stiffness",
    "force_damping",
    "force_stiffness",
    "gaussian_equivalent_damping",
    "laboratory_dhlfm",
    "linear_response",
    "linearize",
    "linearize_all",
    "with_tolerances",
]
