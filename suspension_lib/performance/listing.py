"""The listings' grids and fixed frequencies (OPTF, OPTT): what the indices are computed on.

Every grid and constant is read from ``data/procedures/listing_indices.yaml`` (with its
listing line); the library holds none of them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import numpy as np

from suspension_lib import units
from suspension_lib._resources import data_dir, load_yaml
from suspension_lib.params import SystemParams


@lru_cache(maxsize=4)
def _load(path: str) -> dict[str, Any]:
    with open(path, encoding="utf-8") as fh:
        return load_yaml(fh)


def load_listing_procedure() -> dict[str, Any]:
    """The listing's index procedures, ``data/procedures/listing_indices.yaml``, as a dict.

    Examples
    --------
    >>> from suspension_lib.performance.listing import load_listing_procedure
    >>> sorted(load_listing_procedure())
    ['description', 'frequency_domain', 'name', 'time_domain', 'title']
    """
    return _load(str(data_dir() / "procedures" / "listing_indices.yaml"))


def listing_amplitudes() -> tuple[np.ndarray, np.ndarray]:
    """OPTF's amplitude grid: (XPP peak-to-peak in inches, Y = XPP/2 in m).

    Examples
    --------
    >>> from suspension_lib.performance.listing import listing_amplitudes
    >>> xpp_in, y_m = listing_amplitudes()
    >>> xpp_in[:3], y_m.size
    (array([0.5, 0.6, 0.7]), 16)
    >>> round(float(y_m[0]), 6)
    0.00635
    """
    grid = load_listing_procedure()["frequency_domain"]["amplitude_grid"]
    xpp = float(grid["start_in_peak_to_peak"]) + float(grid["step_in_peak_to_peak"]) * np.arange(
        int(grid["count"])
    )
    return xpp, xpp / 2.0 * units.IN_TO_M


def listing_velocities() -> np.ndarray:
    """OPTT's velocity grid, m/s.

    Examples
    --------
    >>> from suspension_lib.performance.listing import listing_velocities
    >>> v = listing_velocities()
    >>> v.size, v[:3].round(2), round(float(v[-1]), 2)
    (26, array([1. , 1.2, 1.4]), 6.0)
    """
    grid = load_listing_procedure()["time_domain"]["velocity_grid"]
    return float(grid["start_m_per_s"]) + float(grid["step_m_per_s"]) * np.arange(
        int(grid["count"])
    )


@dataclass(frozen=True)
class ListingFrequencies:
    """OPTF's two excitation frequencies.

    Attributes
    ----------
    fundamental_hz : float
        FREQ(1), the listing's fixed estimate of the natural frequency (TR_p is taken there).
    high_hz : float
        FREQ(2) = 8·FREQ(1) (TR_h).

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.performance.listing import listing_frequencies_hz
    >>> f = listing_frequencies_hz(params.load("optf").system)
    >>> round(f.fundamental_hz, 4), round(f.high_hz / f.fundamental_hz, 6)
    (1.3837, 8.0)
    """

    fundamental_hz: float
    high_hz: float


def listing_frequencies_hz(params_unscaled: SystemParams) -> ListingFrequencies:
    """OPTF's FREQ(1) and FREQ(2), from the unscaled parameter set.

    ``FREQ(1) = sqrt((k + (MRT/(V0 - A·d) - p_at)·A/d)/m) / 6.28`` with ``d = 0.1 ft`` and
    ``FREQ(2) = 8·FREQ(1)`` (constants in ``data/procedures/listing_indices.yaml``). The
    listing's quirks are kept: the air secant over ``d`` is referred to ``p_at`` rather than
    to ``P0`` (so it contains the static preload divided by ``d``), and 2π is coded as 6.28.
    The listing computes both from the unscaled K, VO and MRTA, so they stay fixed while the
    optimizer scales the design.

    Parameters
    ----------
    params_unscaled : SystemParams
        The unscaled (existing-design) set.

    Returns
    -------
    ListingFrequencies

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.performance.listing import listing_frequencies_hz
    >>> f = listing_frequencies_hz(params.load("optf").system)
    >>> round(f.fundamental_hz, 4), round(f.high_hz, 4)
    (1.3837, 11.0697)
    """
    spec = load_listing_procedure()["frequency_domain"]
    fund = spec["fundamental_frequency"]
    d = float(fund["secant_offset_ft"]) * units.FT_TO_M
    two_pi = float(fund["two_pi_as_coded"])
    p = params_unscaled
    air = p.air_gas_constant_J / (p.air_volume_m3 - p.air_area_m2 * d) - p.atmospheric_pressure_Pa
    stiffness = p.spring_rate_N_per_m + air * p.air_area_m2 / d
    f1 = math.sqrt(stiffness / p.mass_kg) / two_pi
    return ListingFrequencies(f1, float(spec["high_frequency_factor"]["value"]) * f1)
