"""Chapter parameters small enough for a test (``-p`` values, as text), shared by the tests
that run a whole chapter for its plumbing rather than its numbers (user sets, the wheel)."""

from __future__ import annotations

#: Chapter 4 with a few frequencies, amplitudes and velocity steps (about 5 s instead of 12).
CH4: dict[str, str] = {
    "fig41_frequencies_hz": "[0.2, 6.0, 12]",
    "surface_amplitudes_mm": "[6.35, 25.4, 3]",
    "surface_frequencies_hz": "[0.2, 6.0, 5]",
    "velocity_steps_m_per_s": "[1.0, 6.0]",
    "surface_velocities_m_per_s": "[1.0, 6.0, 3]",
    "rig_amplitudes_mm": "[12.7]",
    "displacement_duration_s": "0.5",
}
