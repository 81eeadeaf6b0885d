"""What the models can be trusted with: plausible parameter ranges, hard numerical limits and
the largest grid a command runs without being asked.

Three kinds of limit, with different consequences:

* **Plausible ranges** (``data/limits/plausible_ranges.yaml``, each with its source): a value
  outside is accepted, but :func:`plausibility_warnings` names it, and every command prints
  the warning and carries it in its JSON. They catch unit slips (grams typed as kilograms).
* **Hard limits** (:func:`check_excitation`): an input where the numerics break is refused
  with one line: a base amplitude beyond the travel, a frequency above
  :data:`MAX_FREQUENCY_HZ`.
* **Grid caps** (:func:`check_grid_size`): a surface or sweep of more than
  :data:`MAX_CASES` cases is refused unless the caller raises the cap (``--max-cases``).

Examples
--------
>>> from suspension_lib import params
>>> from suspension_lib.params.limits import plausibility_warnings
>>> plausibility_warnings(params.load("optf").system)
()
>>> heavy = params.load("optf").system.replace(mass_kg=28800.0)
>>> print(plausibility_warnings(heavy)[0])  # doctest: +ELLIPSIS
mass_kg = 28800 kg is outside the plausible range 5-100 kg ... (grams typed as kg?) (...)
"""

from __future__ import annotations

import math
from functools import cache
from typing import Any

from suspension_lib._resources import data_dir, load_yaml
from suspension_lib.params._input import ParameterError
from suspension_lib.params.sets import SYSTEM_KEYS, SystemParams

MAX_FREQUENCY_HZ: float = 200.0
"""Highest excitation frequency accepted, Hz. The thesis works below 20 Hz; above a few
hundred hertz the rigid-mass, quasi-static damper model has no meaning, and the transient of
the lightly damped system lasts more periods than the steady-state search allows."""

MIN_AMPLITUDE_M: float = 1e-9
"""Smallest base amplitude accepted, m (1 nm): the steady-state test compares the state
change with ``Y`` and ``Y ω``, which underflow for vanishing amplitudes."""

MIN_FREQUENCY_HZ: float = 1e-3
"""Lowest excitation frequency accepted, Hz: one period lasts 1000 s, beyond any ride."""

MAX_CASES: int = 100_000
"""Most cases (amplitude × frequency, or designs) a command runs unless ``--max-cases`` raises
it: about a minute of engine time for the listing model on two cores."""


@cache
def plausible_ranges() -> dict[str, dict[str, Any]]:
    """The ranges file: key → ``{"range": (lo, hi), "source": text, "reason": text}``.

    Examples
    --------
    >>> plausible_ranges()["max_travel_m"]["range"]
    (0.03, 0.5)
    """
    doc = load_yaml((data_dir() / "limits" / "plausible_ranges.yaml").read_text("utf-8"))
    sources = doc.get("sources", {})
    out: dict[str, dict[str, Any]] = {}
    for key, entry in doc["ranges"].items():
        if key not in SYSTEM_KEYS:
            raise ValueError(f"plausible_ranges.yaml: unknown key {key}")
        lo, hi = (float(v) for v in entry["range"])
        out[key] = {
            "range": (lo, hi),
            "source": sources.get(entry["source"], entry["source"]),
            "reason": str(entry.get("reason", "")),
        }
    return out


def _fmt(value: float) -> str:
    return f"{value:.6g}"


def plausibility_warnings(system: SystemParams) -> tuple[str, ...]:
    """One warning per value outside its plausible range (see the module docstring).

    Parameters
    ----------
    system : SystemParams
        The system, SI.

    Returns
    -------
    tuple of str
        Empty when every value is plausible.

    Examples
    --------
    >>> from suspension_lib import params
    >>> s = params.load("optt").system.replace(hydraulic_stop_travel_m=213.0)
    >>> print(plausibility_warnings(s)[0])  # doctest: +ELLIPSIS
    hydraulic_stop_travel_m = 213 m is outside the plausible range 0-0.5 m ... (mm typed as m?) ...
    """
    out = []
    for key, entry in plausible_ranges().items():
        value = getattr(system, key)
        lo, hi = entry["range"]
        if lo <= value <= hi:
            continue
        unit = SYSTEM_KEYS[key].unit
        hint = ""
        if unit in ("kg", "m") and value > hi:
            hint = " (grams typed as kg?)" if unit == "kg" else " (mm typed as m?)"
        out.append(
            f"{key} = {_fmt(value)} {unit} is outside the plausible range {_fmt(lo)}-{_fmt(hi)} "
            f"{unit} for one fork leg{hint} (data/limits/plausible_ranges.yaml)"
        )
    return tuple(out)


def check_excitation(system: SystemParams, amplitude_m: float, frequency_hz: float) -> None:
    """Refuse a harmonic excitation the numerics cannot handle.

    Raises
    ------
    ParameterError
        A non-finite or non-positive value, an amplitude below :data:`MIN_AMPLITUDE_M` or
        beyond the travel ``max_travel_m``, or a frequency outside
        [:data:`MIN_FREQUENCY_HZ`, :data:`MAX_FREQUENCY_HZ`].

    Examples
    --------
    >>> from suspension_lib import params
    >>> s = params.load("optf").system
    >>> check_excitation(s, 0.0127, 1.5)
    >>> check_excitation(s, 12.7, 1.5)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    suspension_lib...ParameterError: amplitude_m: 12.7 m is beyond the travel ... (mm typed as m?)
    """
    for name, value in (("amplitude_m", amplitude_m), ("frequency_hz", frequency_hz)):
        if not (math.isfinite(value) and value > 0.0):
            raise ParameterError(f"{name}: must be a finite number > 0 (got {value})")
    if amplitude_m < MIN_AMPLITUDE_M:
        raise ParameterError(
            f"amplitude_m: {_fmt(amplitude_m)} m is below {MIN_AMPLITUDE_M:g} m, where the "
            "steady-state test underflows"
        )
    if frequency_hz < MIN_FREQUENCY_HZ:
        raise ParameterError(
            f"frequency_hz: {_fmt(frequency_hz)} Hz is below {MIN_FREQUENCY_HZ:g} Hz (a period "
            "of more than 1000 s)"
        )
    if amplitude_m > system.max_travel_m:
        raise ParameterError(
            f"amplitude_m: {_fmt(amplitude_m)} m is beyond the travel max_travel_m = "
            f"{_fmt(system.max_travel_m)} m (mm typed as m?)"
        )
    if frequency_hz > MAX_FREQUENCY_HZ:
        raise ParameterError(
            f"frequency_hz: {_fmt(frequency_hz)} Hz is above {MAX_FREQUENCY_HZ:g} Hz, beyond what "
            "the model and the steady-state search resolve"
        )


def check_grid_size(n_cases: int, max_cases: int = MAX_CASES, what: str = "grid") -> None:
    """Refuse a grid larger than ``max_cases`` (``--max-cases`` raises the cap).

    Examples
    --------
    >>> check_grid_size(640)
    >>> check_grid_size(10**9)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    suspension_lib...ParameterError: grid: 1000000000 cases is more than 100000; ...
    """
    if n_cases > max_cases:
        raise ParameterError(
            f"{what}: {n_cases} cases is more than {max_cases}; pass --max-cases {n_cases} "
            "to run it anyway"
        )
