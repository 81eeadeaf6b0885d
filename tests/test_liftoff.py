"""Tyre lift-off in the two-mass physical model (issue 13): the tyre pushes, never pulls.

Checked against solutions written here independently of the library: the static
equilibrium of both masses in closed form, a scipy event-driven integration of a linear
fork on a unilateral tyre, and the energy of an undamped drop onto the road.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from test_physical_model import G, _linear, closed_form_sag  # the same fork, g, sag

from suspension_lib.model import _engine as engine
from suspension_lib.model import forces, harmonic, physical, transient
from suspension_lib.model.checks import lift_off_warnings
from suspension_lib.params import ParameterSet, SystemParams

# The two-mass model's parameters (the bundled 1980s front wheel) and the optf fork.
PHYS = physical.load_physical()
OPTF = ParameterSet.load("optf").system


@pytest.fixture(scope="module")
def optf() -> SystemParams:
    return OPTF


@pytest.fixture(scope="module")
def phys() -> physical.PhysicalParams:
    return PHYS


def test_tyre_force_is_never_negative(phys):
    q = physical.physical_vector(phys, two_dof=True)
    for u in np.linspace(-0.02, 0.03, 11):
        for ud in np.linspace(-5.0, 5.0, 11):
            f = forces.tyre_force(q, u, ud)
            assert f >= 0.0
            contact = forces.tyre_in_contact(q, u, ud)
            assert contact == (u > 0.0 and f > 0.0)


# --- static equilibrium of both masses ----------------------------------------------------------


@pytest.mark.parametrize("name", ["optf", "optt", "stochastic"])
@pytest.mark.parametrize("seal", [None, 0.0])
def test_static_equilibrium_of_both_masses(name, seal, phys):
    """At ``z_s`` (the root of ``m g = k z + A (MRT/(V0 − A z) − p_at)``, in closed form) and
    ``u_s = (m + m_u) g / k_t`` both masses are at rest: the engine's accelerations vanish and
    a 0.3 s free response from there does not move."""
    s = ParameterSet.load(name).system
    if seal is not None:
        s = s.replace(seal_friction_N=seal)
    m = s.mass_kg
    z_exact = closed_form_sag(s)  # the quadratic formula, written independently
    u_exact = (m + phys.unsprung_mass_kg) * G / phys.tyre_stiffness_N_per_m
    z_s = physical.static_sag_m(s, phys)
    u_s = physical.static_tyre_deflection_m(s, phys)
    assert z_s == pytest.approx(z_exact, rel=1e-10)
    assert u_s == pytest.approx(u_exact, rel=1e-14)
    p = s.as_array()
    q = physical.physical_vector(phys, two_dof=True)
    st = engine._phys_initial(p, q, (0.0, 0.0, 0.0), z_s, 0.0, u_s, 0.0, 0.0)
    assert not st[9]  # the wheel on the ground
    assert abs(st[4]) <= 1e-9 * G and abs(st[5]) <= 1e-9 * G  # z̈ and ü
    n = 3001
    rec = np.zeros((engine.PSREC_UD + 1, n + 2))
    out = engine.physical_step_case(p, q, z_s, 0.0, u_s, 0.0, 1e-4, 0.3, False, True, rec)
    ns = out[5]
    assert np.max(np.abs(rec[engine.SREC_Z, :ns] - z_s)) <= 1e-9 * z_s
    assert np.max(np.abs(rec[engine.PSREC_U, :ns] - u_s)) <= 1e-9 * u_s
    assert np.max(np.abs(rec[engine.SREC_FORCE, :ns] - m * G)) <= 1e-7 * m * G
    assert out[6] == 0.0  # never off the ground


# --- lift-off at the wheel-hop frequency ----------------------------------------------------------


def test_lift_off_at_wheel_hop(optf, phys):
    """25.4 mm at the wheel-hop frequency lifts the wheel; 0.1 mm does not."""
    f_hop = physical.wheel_hop_frequency_hz(optf, phys)
    big = harmonic.steady_state(optf, 0.0254, f_hop, model="physical-2dof", physical=phys)
    assert big.converged
    assert big.lift_off and 0.05 < big.airborne_fraction < 0.95
    # The events are located: at the ends of the pieces in contact k_t u + c_t u̇ ≥ 0 up to
    # the RK4 error at a located lift-off (the force applied is clamped at 0).
    weight = (optf.mass_kg + phys.unsprung_mass_kg) * G
    assert big.min_tyre_force_N >= -1e-4 * weight
    assert any(w.startswith("lift-off") for w in big.warnings)
    small = harmonic.steady_state(optf, 0.0001, f_hop, model="physical-2dof", physical=phys)
    assert small.lift_off is False and small.airborne_fraction == 0.0
    assert small.min_tyre_force_N > 0.5 * weight
    assert not any(w.startswith("lift-off") for w in small.warnings)
    one = harmonic.steady_state(optf, 0.0254, f_hop, model="physical", physical=phys)
    assert one.lift_off is None and one.airborne_fraction is None


def _reference_unilateral(m, k, c, mu, kt, ct, z_s, u_s, amp, f, periods):
    """scipy's DOP853 on the linear fork over a unilateral tyre, contact changes as events.

    Absolute positions down (x_s, x_u), road ``y = Y sin ωt``, ``u = x_u − y``, fork
    ``F = k z + c ż`` with ``z = x_s − x_u``: ``m ẍ_s = m g − F``, ``m_u ẍ_u = F + m_u g −
    F_t``, ``F_t = k_t u + c_t u̇`` while ``min(u, k_t u + c_t u̇) > 0``, else 0. Starts at the
    static equilibrium with the masses at rest (as the engine). Returns the TR
    ``max|ẋ_s|/(Yω)`` and the fraction of the last period off the ground.
    """
    w = 2 * math.pi * f

    def rhs(t, y, contact):
        xs, vs, xu, vu = y
        u = xu - amp * math.sin(w * t)
        ud = vu - amp * w * math.cos(w * t)
        fork = k * (xs - xu) + c * (vs - vu)
        ft = kt * u + ct * ud if contact else 0.0
        return [vs, G - fork / m, vu, (fork + mu * G - ft) / mu]

    def gap(t, y, contact):
        u = y[2] - amp * math.sin(w * t)
        ud = y[3] - amp * w * math.cos(w * t)
        return min(u, kt * u + ct * ud)

    gap.terminal = True
    y = np.array([z_s + u_s, 0.0, u_s, 0.0])
    contact = True
    t = 0.0
    t_end = periods / f
    t_last = (periods - 1) / f
    air = 0.0
    vmax = 0.0
    while t < t_end:
        gap.direction = -1.0 if contact else 1.0
        sol = solve_ivp(
            rhs,
            (t, t_end),
            y,
            method="DOP853",
            rtol=1e-11,
            atol=1e-13,
            events=gap,
            args=(contact,),
            dense_output=True,
            max_step=0.02 / f,
        )
        t1 = sol.t[-1]
        if t1 > t_last:
            a = max(t, t_last)
            if not contact:
                air += t1 - a
            tt = np.linspace(a, t1, 400)
            vmax = max(vmax, float(np.max(np.abs(sol.sol(tt)[1]))))
        y = sol.y[:, -1]
        t = t1
        if sol.status == 1:
            contact = not contact
    return vmax / (amp * w), air * f


def test_lift_off_against_an_event_driven_reference(optf, phys):
    """A linear fork (ζ = 0.2) on the tyre, 10 mm at 13 Hz: TR and the time off the ground
    agree with scipy's event-driven DOP853 (rtol 1e-11)."""
    m, k = optf.mass_kg, optf.spring_rate_N_per_m
    c = 2 * 0.2 * math.sqrt(k * m)
    p = _linear(optf, laminar_damping_N_s_per_m=c)
    amp, f = 0.010, 13.0
    r = harmonic.steady_state(
        p, amp, f, model="physical-2dof", physical=phys, tolerance=1e-10, max_periods=3000
    )
    assert r.converged and r.lift_off
    mu, kt, ct = (
        phys.unsprung_mass_kg,
        phys.tyre_stiffness_N_per_m,
        phys.tyre_damping_N_s_per_m,
    )
    z_s = physical.static_sag_m(p, phys)
    u_s = physical.static_tyre_deflection_m(p, phys)
    tr, air = _reference_unilateral(m, k, c, mu, kt, ct, z_s, u_s, amp, f, r.periods)
    assert 0.05 < air < 0.95
    assert r.airborne_fraction == pytest.approx(air, abs=1e-5)
    assert r.transmissibility == pytest.approx(tr, rel=1e-4)


# --- energy of an undamped drop -------------------------------------------------------------------


def test_energy_of_an_undamped_drop(optf, phys):
    """The two masses, every damper and friction off, dropped from 50 mm onto the road.

    Conservative: the unilateral tyre ``k_t u⁺`` (c_t = 0), the fork spring ``k z`` and the
    top-out stop ``k_s (−z)⁺`` (β = 0). ``½ m ẋ_s² + ½ m_u ẋ_u² + ½ k z² + ½ k_t (u⁺)² +
    ½ k_s ((−z)⁺)² − m g x_s − m_u g x_u`` (down positive, x_s = z + u, x_u = u) must stay
    constant through the bounces (the wheel leaves the ground again).
    """
    p0 = _linear(optf)
    ph = phys.replace(tyre_damping_N_s_per_m=0.0, stop_damping_s_per_m=0.0)
    p = p0.as_array()
    q = physical.physical_vector(ph, two_dof=True)
    z_s = physical.static_sag_m(p0, ph)
    h, t_max = 5e-5, 0.5
    n = int(math.ceil(t_max / h))
    rec = np.zeros((engine.PSREC_UD + 1, n + 2))
    out = engine.physical_step_case(p, q, z_s, 0.0, -0.05, 0.0, h, t_max, False, True, rec)
    ns = out[5]
    z, zd = rec[engine.SREC_Z, :ns], rec[engine.SREC_ZD, :ns]
    u, ud = rec[engine.PSREC_U, :ns], rec[engine.PSREC_UD, :ns]
    m, mu, k = p0.mass_kg, ph.unsprung_mass_kg, p0.spring_rate_N_per_m
    kt, ks = ph.tyre_stiffness_N_per_m, ph.stop_stiffness_N_per_m
    energy = (
        0.5 * m * (zd + ud) ** 2
        + 0.5 * mu * ud**2
        + 0.5 * k * z**2
        + 0.5 * kt * np.maximum(u, 0.0) ** 2
        + 0.5 * ks * np.maximum(-z, 0.0) ** 2
        - m * G * (z + u)
        - mu * G * u
    )
    scale = (m + mu) * G * 0.05  # the drop's energy
    assert out[6] > 0.05  # off the ground at the start and again after bouncing
    assert u.max() > 0.0 and np.sum(np.diff(np.sign(u)) != 0) >= 3  # landed, left, landed
    assert np.max(np.abs(energy - energy[0])) <= 1e-10 * scale


# --- results and warnings ------------------------------------------------------------------------


def test_steps_report_the_time_off_the_ground(optt_system, phys):
    r = transient.velocity_steps(optt_system, [1.0, 6.0], model="physical-2dof")
    assert r.airborne_time_s is not None and r.airborne_time_s.shape == (2,)
    assert np.all(r.airborne_time_s >= 0.0)
    assert r.lift_off.dtype == bool
    one = transient.velocity_steps(optt_system, [1.0], model="physical")
    assert one.airborne_time_s is None
    st = transient.velocity_step(optt_system, 4.0, model="physical-2dof", duration_s=0.5)
    assert st.tyre_compression_m is not None and st.tyre_compression_m.shape == st.z_m.shape
    assert st.lift_off == (st.airborne_time_s > 0.0)
    assert st.lift_off == any(w.startswith("lift-off") for w in st.warnings)


@pytest.fixture(scope="module")
def optt_system() -> SystemParams:
    return ParameterSet.load("optt").system


def test_lift_off_warning_text():
    assert lift_off_warnings([0.0]) == ()
    (w,) = lift_off_warnings([0.0, 0.25, 0.5])
    assert "2 of 3 cases" in w and "50.0 %" in w
    with pytest.raises(ValueError):
        lift_off_warnings([0.1], unit="ms")
