"""The physical suspension model (issue 13): parameters, static equilibrium (sag), NumPy views.

The listing model (:mod:`suspension_lib.model.forces`, eq. 2.50 as the listing codes it) has
no gravity, subtracts the air spring's preload and has no travel stops. The physical model
adds, beside it (the listing is unchanged):

* gravity on the sprung mass, ``g`` = 9.80665 m/s²;
* the air spring with its charge pressure at full extension, eq. 2.50 as printed,
  ``A (MRT/(V0 − A z) − p_at)`` (:func:`~suspension_lib.model.forces.charged_air_force`),
  and the helical spring ``k z`` (no preload);
* the travel stops at ``z = 0`` (top-out) and ``z = max_travel_m`` (bottom-out), Hunt-Crossley
  contacts :func:`~suspension_lib.model.forces.stop_force` (parameters in
  ``data/physical/stops.yaml``);
* exact Coulomb stick-slip of the seal (the ``karnopp`` machinery, no band; the rig's guide
  friction is not part of a motorcycle and must be 0);
* the hydraulic stop and the damping as in the listing;
* with ``model="physical-2dof"``, an unsprung mass ``m_u`` on a tyre (``k_t``, ``c_t``) on the
  road, the fork between the two masses (``data/physical/front_wheel_1980s.yaml``); the tyre
  is a unilateral contact (:func:`~suspension_lib.model.forces.tyre_force`,
  ``max(0, k_t u + c_t u̇)``), so the wheel can leave the ground: the results report the
  time off the ground (``airborne_fraction``, ``airborne_time_s``, ``lift_off``) and warn.

The static equilibrium (sag) z_s solves ``m g = k z + A (MRT/(V0 − A z) − p_at)``
(:func:`static_sag_m`); when the preload alone exceeds ``m g`` the leg is topped out
(z_s = 0). The responses start there; they are reported about it and as absolute travel from
full extension.

The stops are integrated smoothly, not as events: their force is zero at contact, and a step
in which z leaves ``[0, max_travel_m]`` is taken again in sub-steps of
``0.05 (μ/k_s)^(1/2)`` (:data:`~suspension_lib.model._engine.CONTACT_STEP_FRACTION`), so the
contact (period ≈ 4 ms with the listing mass) is resolved with ~125 sub-steps per period
while the steps that do not touch a stop keep the listing's step.

Speed (``benchmarks/bench_physical.py``, ``benchmarks/results/physical.json``; the optf
16 × 40 surface, medians of 9 in one run on 2 shared cores): listing 123 ms, listing with
``karnopp`` 148 ms, physical 173 ms (1.40× the listing; the issue's goal is 1.5×), two
masses 638 ms (1.0 ms a point: the wheel leaves the ground in 356 of the 640 cases, and 80
of them, at 14.5 Hz and more with 14 mm and more, hop with twice the road's period and
run to ``max_periods``). The force evaluations of the physical and the listing surface are
the same in number (6.6 million against 6.5 million); the physical model's evaluation used
to cost more because of numba's reference counting: an array read after the inlined fork
kernel in ``_engine._phys_acc`` kept five NRT incref/decref calls (atomic operations) in
every evaluation (counted in the compiled code; none in the listing's). Reading every
parameter before the kernel removed them, with bit-identical results (1.9× before, in
the same conditions).
"""

from __future__ import annotations

import functools
import os
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from suspension_lib._resources import DATA_DIR_ENV, data_dir, load_yaml
from suspension_lib._roots import brentq_python
from suspension_lib.model import MODELS
from suspension_lib.model.forces import (
    N_Q,
    Q_BETA,
    Q_CT,
    Q_G,
    Q_KS,
    Q_KT,
    Q_MU,
    Q_TWO,
    static_spring_force,
    stop_force,
)
from suspension_lib.params import SystemParams

#: Files of ``data/physical/`` whose parameters make up :class:`PhysicalParams`.
PHYSICAL_FILES: tuple[str, ...] = ("stops", "front_wheel_1980s")


@dataclass(frozen=True)
class PhysicalParams:
    """Parameters the physical model adds to a :class:`SystemParams` (per fork leg, SI).

    Attributes
    ----------
    gravity_m_per_s2 : float
        g.
    stop_stiffness_N_per_m, stop_damping_s_per_m : float
        Stop law ``k_s δ (1 + β δ̇)``.
    unsprung_mass_kg, tyre_stiffness_N_per_m, tyre_damping_N_s_per_m : float
        m_u, k_t, c_t of the two-mass variant.
    sources : dict
        Key → the source text of the data file.

    Examples
    --------
    >>> from suspension_lib.model import physical
    >>> phys = physical.load_physical()
    >>> phys.gravity_m_per_s2, phys.unsprung_mass_kg
    (9.80665, 6.5)
    """

    gravity_m_per_s2: float
    stop_stiffness_N_per_m: float
    stop_damping_s_per_m: float
    unsprung_mass_kg: float
    tyre_stiffness_N_per_m: float
    tyre_damping_N_s_per_m: float
    sources: dict[str, str] = field(default_factory=dict, compare=False, repr=False)

    def replace(self, **changes: float) -> PhysicalParams:
        """A copy with some values changed (e.g. stops or tyre off for a verification)."""
        from dataclasses import replace

        return replace(self, **changes)


def load_physical() -> PhysicalParams:
    """Load the bundled physical parameters (``data/physical/*.yaml``).

    Examples
    --------
    >>> from suspension_lib.model.physical import load_physical
    >>> load_physical().stop_stiffness_N_per_m
    100000000.0
    """
    values, sources = _load_parameters(PHYSICAL_FILES)
    return PhysicalParams(**values, sources=sources)


def _load_parameters(names: Sequence[str]) -> tuple[dict[str, float], dict[str, str]]:
    """Values and sources of the ``parameters`` of some ``data/physical/NAME.yaml`` files."""
    values: dict[str, float] = {}
    sources: dict[str, str] = {}
    folder = os.environ.get(DATA_DIR_ENV)
    for name in names:
        path = _parameter_file(folder, name)
        stat = os.stat(path)
        file_values, file_sources = _read_parameters(path, stat.st_mtime_ns, stat.st_size)
        values.update(file_values)
        sources.update(file_sources)
    return values, sources


@functools.lru_cache(maxsize=32)
def _parameter_file(data_dir_env: str | None, name: str) -> str:
    """Path of ``data/physical/NAME.yaml`` under the data folder :data:`DATA_DIR_ENV` names
    (its value is part of the key; the paths are built once, not at every evaluation)."""
    return str(data_dir() / "physical" / f"{name}.yaml")


@functools.lru_cache(maxsize=32)
def _read_parameters(
    path: str, mtime_ns: int, size: int
) -> tuple[dict[str, float], dict[str, str]]:
    """One file's values and sources, parsed once per version of the file (its modification
    time and size are part of the key). The objectives of the physical design problems load
    the parameters at every evaluation: without the cache, chapter 8 parsed the YAML files
    some 15 000 times (issue #15). Callers copy the dicts (:func:`_load_parameters`)."""
    values: dict[str, float] = {}
    sources: dict[str, str] = {}
    doc = load_yaml(Path(path).read_text(encoding="utf-8"))
    for key, entry in doc["parameters"].items():
        values[key] = float(entry["value"])
        sources[key] = " ".join(str(entry.get("source", "")).split())
    return values, sources


@dataclass(frozen=True)
class RideHeightBand:
    """The static-sag band of the physical design problems (``data/physical/ride_height.yaml``).

    Attributes
    ----------
    sag_min_percent, sag_max_percent : float
        The band of the static sag with the rider, % of ``max_travel_m``.
    sources : dict
        Key → the source text of the data file.

    Examples
    --------
    >>> from suspension_lib.model.physical import load_ride_height
    >>> band = load_ride_height()
    >>> band.sag_min_percent, band.sag_max_percent
    (25.0, 35.0)
    """

    sag_min_percent: float
    sag_max_percent: float
    sources: dict[str, str] = field(default_factory=dict, compare=False, repr=False)


def load_ride_height() -> RideHeightBand:
    """Load the bundled sag band (``data/physical/ride_height.yaml``; Thede & Parks 2010).

    Examples
    --------
    >>> from suspension_lib.model.physical import load_ride_height
    >>> "Thede" in load_ride_height().sources["sag_min_percent"]
    True
    """
    values, sources = _load_parameters(("ride_height",))
    return RideHeightBand(**values, sources=sources)


def sag_margins_percent(
    system: SystemParams,
    band: RideHeightBand | None = None,
    phys: PhysicalParams | None = None,
) -> dict[str, float]:
    """The ride-height constraint on the static sag, as margins ``g ≥ 0`` (% of the travel).

    Returns ``sag_percent``, ``sag_min_margin_percent`` (sag % − band minimum) and
    ``sag_max_margin_percent`` (band maximum − sag %); both margins are ≥ 0 inside the band.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model.physical import sag_margins_percent
    >>> m = sag_margins_percent(params.load("optf").system)  # 44.5 % sag: too soft
    >>> round(m["sag_min_margin_percent"], 1), round(m["sag_max_margin_percent"], 1)
    (19.5, -9.5)
    """
    band = band or load_ride_height()
    pct = sag_percent(system, phys)
    return {
        "sag_percent": pct,
        "sag_min_margin_percent": pct - band.sag_min_percent,
        "sag_max_margin_percent": band.sag_max_percent - pct,
    }


def about_equilibrium(system: SystemParams, phys: PhysicalParams | None = None) -> SystemParams:
    """The one-mass physical model about its sag, as a listing-form system (small motions).

    About the static equilibrium z_s the weight balances the static forces, and the air
    spring's increment is ``A MRT (1/(V0 − A z_s − A u) − 1/(V0 − A z_s))``: the listing's
    form (eq. 2.50 as the listing codes it) with the volume ``V0 − A z_s``. The helical
    spring is linear and the damping and the Coulomb friction do not depend on z, so this
    system is the physical model in the coordinate ``u = z − z_s`` as long as the motion
    stays off the stops (``−z_s < u < max_travel_m − z_s``) and off the hydraulic stop.
    ``max_travel_m`` becomes the compression travel left, ``max_travel_m − z_s``.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model.physical import about_equilibrium, static_sag_m
    >>> s = params.load("stochastic").system
    >>> e = about_equilibrium(s)
    >>> bool(e.air_volume_m3 < s.air_volume_m3)
    True
    >>> bool(abs(e.max_travel_m + static_sag_m(s) - s.max_travel_m) < 1e-12)
    True
    """
    sag = static_sag_m(system, phys)
    return system.replace(
        air_volume_m3=system.air_volume_m3 - system.air_area_m2 * sag,
        max_travel_m=system.max_travel_m - sag,
        hydraulic_stop_travel_m=max(system.hydraulic_stop_travel_m - sag, 0.0),
    )


def check_model(model: str) -> str:
    """Validate a model name (:data:`MODELS`).

    Examples
    --------
    >>> from suspension_lib.model.physical import check_model
    >>> check_model("physical")
    'physical'
    """
    if model not in MODELS:
        raise ValueError(f"model: must be one of {', '.join(MODELS)} (got {model!r})")
    return model


def physical_vector(phys: PhysicalParams, two_dof: bool = False) -> np.ndarray:
    """The engine's physical parameter vector ``q`` (order ``forces.Q_*``).

    Examples
    --------
    >>> from suspension_lib.model import physical
    >>> physical.physical_vector(physical.load_physical(), two_dof=True)[-1]
    np.float64(1.0)
    """
    q = np.zeros(N_Q)
    q[Q_G] = phys.gravity_m_per_s2
    q[Q_MU] = phys.unsprung_mass_kg
    q[Q_KT] = phys.tyre_stiffness_N_per_m
    q[Q_CT] = phys.tyre_damping_N_s_per_m
    q[Q_KS] = phys.stop_stiffness_N_per_m
    q[Q_BETA] = phys.stop_damping_s_per_m
    q[Q_TWO] = 1.0 if two_dof else 0.0
    return q


def check_system(system: SystemParams) -> None:
    """Refuse what the physical model does not model: the test rig's guide friction."""
    if system.guide_friction_N != 0.0:
        raise ValueError(
            "guide_friction_N: the physical model is the motorcycle's fork, without the test "
            f"rig's guidance bearing; set it to 0 (got {system.guide_friction_N})"
        )


def static_sag_m(system: SystemParams, phys: PhysicalParams | None = None) -> float:
    """Static equilibrium z_s of the fork under ``m g`` (sag), m, from full extension.

    Solves ``m g = k z + A (MRT/(V0 − A z) − p_at)`` (eq. 2.50 as printed, with gravity) on
    the compiled kernel :func:`~suspension_lib.model.forces.static_spring_force` (Brent's
    method, to 1e-13 m). Topped out (0) when the preload at full extension carries the
    weight; past ``max_travel_m`` the bottom-out stop carries the rest.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model.physical import static_sag_m
    >>> round(static_sag_m(params.load("optf").system) * 1000, 1)  # mm
    147.9
    """
    phys = phys or load_physical()
    p = system.as_array()
    q = physical_vector(phys)
    weight = system.mass_kg * phys.gravity_m_per_s2
    key = (p.tobytes(), q.tobytes(), weight, system.max_travel_m)
    if key not in _SAGS:
        if len(_SAGS) >= _SAGS_KEPT:
            _SAGS.clear()
        _SAGS[key] = _solve_sag(p, q, weight, system.max_travel_m)
    return _SAGS[key]


#: Sags already solved, by the parameter vectors, the weight and the travel (the physical
#: objectives ask for the same design's sag three or four times: the ride height, the steady
#: states, the velocity steps; issue #15). A pure function of the key, so bit-identical.
_SAGS: dict[tuple[bytes, bytes, float, float], float] = {}
_SAGS_KEPT = 4096


def _solve_sag(p: np.ndarray, q: np.ndarray, weight: float, max_travel_m: float) -> float:
    """The root of :func:`static_sag_m` (Brent, to 1e-13 m)."""

    def residual(z: float) -> float:
        return float(static_spring_force(p, z) + stop_force(p, q, z, 0.0)) - weight

    if residual(0.0) >= 0.0:
        return 0.0
    hi = max_travel_m
    while residual(hi) < 0.0:
        hi = hi + 0.01 * max_travel_m
    # SciPy's Brent iterates without importing scipy.optimize (one root per design: a
    # one-point command would spend 0.4 s importing it).
    return brentq_python(residual, 0.0, hi, xtol=1e-13, rtol=4 * np.finfo(float).eps)


def static_tyre_deflection_m(system: SystemParams, phys: PhysicalParams | None = None) -> float:
    """Static tyre deflection ``(m + m_u) g / k_t`` of the two-mass variant, m.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model.physical import static_tyre_deflection_m
    >>> round(static_tyre_deflection_m(params.load("optf").system) * 1000, 2)
    11.98
    """
    phys = phys or load_physical()
    return (
        (system.mass_kg + phys.unsprung_mass_kg)
        * phys.gravity_m_per_s2
        / phys.tyre_stiffness_N_per_m
    )


def sag_percent(system: SystemParams, phys: PhysicalParams | None = None) -> float:
    """The sag as a percentage of ``max_travel_m``.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model.physical import sag_percent
    >>> round(sag_percent(params.load("optf").system), 1)
    44.5
    """
    return 100.0 * static_sag_m(system, phys) / system.max_travel_m


def wheel_hop_frequency_hz(
    system: SystemParams, phys: PhysicalParams | None = None, z_m: float | None = None
) -> float:
    """Undamped wheel-hop frequency of the two-mass variant, Hz.

    The unsprung mass between the tyre and the fork's tangent stiffness at the sag (the
    sprung mass held fixed): ``(k_t + k_fork)^(1/2) / (2π m_u^(1/2))``, with ``k_fork = k +
    MRT A²/(V0 − A z_s)²``. Friction can lock the fork (then only the tyre acts).

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model.physical import wheel_hop_frequency_hz
    >>> round(wheel_hop_frequency_hz(params.load("optf").system), 2)
    12.95
    """
    from suspension_lib.model.forces import air_spring_stiffness_N_per_m

    phys = phys or load_physical()
    z = static_sag_m(system, phys) if z_m is None else z_m
    k_fork = system.spring_rate_N_per_m + air_spring_stiffness_N_per_m(system, z)
    return float(
        np.sqrt((phys.tyre_stiffness_N_per_m + k_fork) / phys.unsprung_mass_kg) / (2 * np.pi)
    )


def stop_warnings(
    system: SystemParams,
    min_z_m: Sequence[float] | np.ndarray,
    max_z_m: Sequence[float] | np.ndarray,
) -> tuple[str, ...]:
    """Notes for the physical model: a travel stop was reached (top-out or bottom-out).

    The physical model's stops keep z within ``[0, max_travel_m]`` up to the stop's
    penetration; a run that reaches them says so (with the largest penetration).

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.model.physical import stop_warnings
    >>> s = params.load("optt").system
    >>> stop_warnings(s, [0.01], [0.2])
    ()
    >>> stop_warnings(s, [-0.001], [0.2])  # doctest: +ELLIPSIS
    ('top-out: the fork reached full extension (z = 0) in 1 of 1 cases, penetration 1.0 mm ...',)
    """
    lo = np.asarray(min_z_m, dtype=float).ravel()
    hi = np.asarray(max_z_m, dtype=float).ravel()
    out = []
    if lo.size and np.nanmin(lo) < 0.0:
        out.append(
            f"top-out: the fork reached full extension (z = 0) in {int((lo < 0).sum())} of "
            f"{lo.size} cases, penetration {-1e3 * float(np.nanmin(lo)):.1f} mm into the stop"
        )
    if hi.size and np.nanmax(hi) > system.max_travel_m:
        out.append(
            f"bottom-out: the fork reached max_travel_m = {1e3 * system.max_travel_m:.1f} mm in "
            f"{int((hi > system.max_travel_m).sum())} of {hi.size} cases, penetration "
            f"{1e3 * (float(np.nanmax(hi)) - system.max_travel_m):.1f} mm into the stop"
        )
    return tuple(out)
