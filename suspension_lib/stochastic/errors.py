"""Error measures of Tables 7.1 and 7.2 and the comparison of method rankings.

The linearization programs (Appendix III) compare their spectra with SM50's line by line::

    E2M  = Σ_i |SO_true,i − SO_lin,i| / 40        (mean absolute error, ms acceleration)
    E2MD = Σ_i |Z_true,i − Z_lin,i| / 40          (mean absolute error, rms displacement)

(``E2M=E2/40.``, ``E2MD=E2D/40.`` in SHL50/SL50; ``ERMN``, ``E2MD`` in the others). The
tables print them without units; they are probably the programs' units, (ft/s²)² and ft
(reading notes §1). Both are given here: SI and the listings' US units.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass

import numpy as np
import pandas as pd

from suspension_lib import units
from suspension_lib.stochastic.linearization import METHODS, LinearizationResult
from suspension_lib.stochastic.sm50 import TrueResponse

QUANTITIES: tuple[str, ...] = ("acceleration", "displacement")
"""The two columns of each case in Tables 7.1/7.2."""


@dataclass(frozen=True)
class ErrorMeasures:
    """E2M and E2MD of one method against the true response.

    Attributes
    ----------
    method, case, spectrum_name : str
        What was compared.
    is_reconstruction : bool
        Whether the input spectrum is the reconstructed field spectrum.
    ms_acceleration_m2_per_s4 : float
        E2M, mean over lines of ``|true − lin|`` ms acceleration, (m/s²)².
    displacement_m : float
        E2MD, mean over lines of ``|true − lin|`` rms relative displacement, m.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.stochastic import spectra
    >>> from suspension_lib.stochastic.errors import error_measures
    >>> from suspension_lib.stochastic.linearization import linearize
    >>> from suspension_lib.stochastic.sm50 import true_response
    >>> system, field = params.load("stochastic").system, spectra.load("field")
    >>> e = error_measures(true_response(system, field), linearize(system, field, "DHLFM"))
    >>> e.method, e.case, e.is_reconstruction
    ('DHLFM', 'all', True)
    >>> round(e.ms_acceleration_m2_per_s4, 4), round(e.ms_acceleration_ft2_per_s4, 4)
    (0.0468, 0.5037)
    """

    method: str
    case: str
    spectrum_name: str
    is_reconstruction: bool
    ms_acceleration_m2_per_s4: float
    displacement_m: float

    @property
    def ms_acceleration_ft2_per_s4(self) -> float:
        """E2M in the listings' (ft/s²)² (the probable unit of Tables 7.1/7.2)."""
        return self.ms_acceleration_m2_per_s4 / units.FT_TO_M**2

    @property
    def displacement_ft(self) -> float:
        """E2MD in the listings' ft."""
        return self.displacement_m / units.FT_TO_M


def error_measures(truth: TrueResponse, result: LinearizationResult) -> ErrorMeasures:
    """E2M and E2MD of a linearization against the true response (same lines).

    Raises
    ------
    ValueError
        If the two were computed on different lines.

    Examples
    --------
    >>> import numpy as np
    >>> from suspension_lib import params
    >>> from suspension_lib.stochastic import spectra
    >>> from suspension_lib.stochastic.errors import error_measures
    >>> from suspension_lib.stochastic.linearization import linearize
    >>> from suspension_lib.stochastic.sm50 import true_response
    >>> system, field = params.load("stochastic").system, spectra.load("field")
    >>> truth = true_response(system, field)
    >>> e = error_measures(truth, linearize(system, field, "HLEM"))
    >>> round(e.ms_acceleration_m2_per_s4, 4), round(e.displacement_m * 1e3, 3)  # (m/s²)², mm
    (0.1776, 0.655)
    >>> other_lines = spectra.white(frequencies_hz=np.array([1.0, 2.0]))
    >>> error_measures(truth, linearize(system, other_lines, "HLEM"))
    Traceback (most recent call last):
        ...
    ValueError: truth and result must share the spectral lines
    """
    if not np.array_equal(truth.frequencies_hz, result.frequencies_hz):
        raise ValueError("truth and result must share the spectral lines")
    return ErrorMeasures(
        method=result.method,
        case=result.case,
        spectrum_name=result.spectrum_name,
        is_reconstruction=result.is_reconstruction,
        ms_acceleration_m2_per_s4=float(
            np.mean(np.abs(truth.ms_acceleration - result.ms_acceleration))
        ),
        displacement_m=float(np.mean(np.abs(truth.rms_displacement_m - result.rms_displacement_m))),
    )


def error_table(
    truths: Mapping[str, TrueResponse],
    results: Mapping[str, Mapping[str, LinearizationResult]],
    us_units: bool = True,
) -> pd.DataFrame:
    """Errors in the long format of ``thesis.load_table("7.1")``.

    Parameters
    ----------
    truths : mapping case → TrueResponse
    results : mapping case → (mapping method → LinearizationResult)
    us_units : bool
        Values in (ft/s²)² and ft (the thesis tables' probable units) if ``True``, else SI.

    Returns
    -------
    pandas.DataFrame
        Columns ``method``, ``case``, ``quantity`` (``acceleration`` | ``displacement``),
        ``value``, ``unit``, ``spectrum``, ``is_reconstruction``.

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.stochastic import spectra
    >>> from suspension_lib.stochastic.errors import error_table
    >>> from suspension_lib.stochastic.linearization import linearize_all
    >>> from suspension_lib.stochastic.sm50 import true_response
    >>> system, field = params.load("stochastic").system, spectra.load("field")
    >>> truths = {"all": true_response(system, field)}
    >>> results = {"all": linearize_all(system, field, methods=("HLEM", "DHLFM"))}
    >>> table = error_table(truths, results)
    >>> table[["method", "quantity", "unit"]]
      method      quantity        unit
    0   HLEM  acceleration  (ft/s^2)^2
    1   HLEM  displacement          ft
    2  DHLFM  acceleration  (ft/s^2)^2
    3  DHLFM  displacement          ft
    """
    rows = []
    for case, truth in truths.items():
        for method, res in results[case].items():
            e = error_measures(truth, res)
            acc = e.ms_acceleration_ft2_per_s4 if us_units else e.ms_acceleration_m2_per_s4
            disp = e.displacement_ft if us_units else e.displacement_m
            for quantity, value, unit in (
                ("acceleration", acc, "(ft/s^2)^2" if us_units else "(m/s^2)^2"),
                ("displacement", disp, "ft" if us_units else "m"),
            ):
                rows.append(
                    {
                        "method": method,
                        "case": case,
                        "quantity": quantity,
                        "value": value,
                        "unit": unit,
                        "spectrum": e.spectrum_name,
                        "is_reconstruction": e.is_reconstruction,
                    }
                )
    return pd.DataFrame(rows)


def _kendall_tau(a: Iterable[float], b: Iterable[float]) -> float:
    from scipy.stats import kendalltau

    tau = kendalltau(list(a), list(b)).statistic
    return float(tau) if np.isfinite(tau) else float("nan")


def rank_comparison(ours: pd.DataFrame, thesis: pd.DataFrame) -> pd.DataFrame:
    """Compare the method rankings per table column (case × quantity) with the thesis.

    Parameters
    ----------
    ours : DataFrame
        From :func:`error_table` (any units: rankings do not depend on them).
    thesis : DataFrame
        ``thesis.load_table("7.1")`` or ``("7.2")`` (columns method, case, quantity, value).

    Returns
    -------
    pandas.DataFrame
        One row per column: ``case``, ``quantity``, ``best_ours``, ``best_thesis``,
        ``best_agrees``, ``kendall_tau`` (over the methods both have a value for),
        ``n_methods``, ``ranking_ours``, ``ranking_thesis`` (best first).

    Examples
    --------
    >>> import pandas as pd
    >>> from suspension_lib.stochastic.errors import rank_comparison
    >>> ours = pd.DataFrame({"method": ["HLEM", "DHLFM"], "case": "all",
    ...                      "quantity": "acceleration", "value": [2.0, 1.0]})
    >>> thesis = ours.assign(value=[3.0, 0.5])
    >>> r = rank_comparison(ours, thesis)
    >>> r[["best_ours", "best_thesis", "best_agrees", "kendall_tau"]]
      best_ours best_thesis  best_agrees  kendall_tau
    0     DHLFM       DHLFM         True          1.0
    """
    rows = []
    for (case, quantity), group in thesis.groupby(["case", "quantity"], sort=False):
        th = group.set_index("method")["value"].dropna()
        mine = ours[(ours["case"] == case) & (ours["quantity"] == quantity)]
        mine = mine.set_index("method")["value"]
        common = [m for m in METHODS if m in th.index and m in mine.index]
        if not common:
            continue
        rank_ours = sorted(mine.index, key=lambda m: mine[m])
        rank_thesis = sorted(th.index, key=lambda m: th[m])
        rows.append(
            {
                "case": case,
                "quantity": quantity,
                "best_ours": rank_ours[0],
                "best_thesis": rank_thesis[0],
                "best_agrees": rank_ours[0] == rank_thesis[0],
                "kendall_tau": _kendall_tau([mine[m] for m in common], [th[m] for m in common]),
                "n_methods": len(common),
                "ranking_ours": " < ".join(rank_ours),
                "ranking_thesis": " < ".join(rank_thesis),
            }
        )
    return pd.DataFrame(rows)


def band_errors(
    truth: TrueResponse,
    results: Mapping[str, LinearizationResult],
    low_hz: float,
    high_hz: float,
) -> pd.DataFrame:
    """E2M and E2MD restricted to the lines ``low_hz < f ≤ high_hz`` (Figs. 7.10-7.13).

    The thesis reads Figs. 7.10-7.13 by range ("the low frequency range (0 to 4 Hz)", "the
    high frequency range (4 to 20 Hz)"); this is the error measure of Tables 7.1/7.2 over the
    lines of one range, in SI, and the same divided by the mean true response of the range
    (a relative error).

    Returns
    -------
    pandas.DataFrame
        Index ``method``; columns ``acceleration`` ((m/s²)²), ``displacement`` (m),
        ``acceleration_relative`` and ``displacement_relative`` (dimensionless).

    Examples
    --------
    >>> from suspension_lib import params
    >>> from suspension_lib.stochastic import errors, linearization, sm50, spectra
    >>> system, field = params.load("stochastic").system, spectra.load("field")
    >>> truth = sm50.true_response(system, field, "coulomb")
    >>> runs = linearization.linearize_all(system, field, "coulomb", methods=("DHLFM", "SLFM"))
    >>> tab = errors.band_errors(truth, runs, 4.0, 20.0)
    >>> list(tab.index), bool(tab.loc["DHLFM", "acceleration"] < tab.loc["SLFM", "acceleration"])
    (['DHLFM', 'SLFM'], True)
    """
    f = truth.frequencies_hz
    band = (f > low_hz) & (f <= high_hz)
    rows = {}
    for method, r in results.items():
        if not np.array_equal(f, r.frequencies_hz):
            raise ValueError("truth and result must share the spectral lines")
        acc = float(np.mean(np.abs(truth.ms_acceleration[band] - r.ms_acceleration[band])))
        disp = float(np.mean(np.abs(truth.rms_displacement_m[band] - r.rms_displacement_m[band])))
        rows[method] = {
            "acceleration": acc,
            "displacement": disp,
            "acceleration_relative": acc / float(np.mean(truth.ms_acceleration[band])),
            "displacement_relative": disp / float(np.mean(truth.rms_displacement_m[band])),
        }
    return pd.DataFrame.from_dict(rows, orient="index").rename_axis("method")


def spectrum_step_hz(
    frequencies_hz: np.ndarray, ms_acceleration: np.ndarray, above_hz: float = 0.0
) -> float:
    """The line before the largest drop of a ms acceleration spectrum above ``above_hz``, Hz.

    "The change at 12.5 Hz" of Figs. 7.10 and 7.12: the last line at which the excitation
    still breaks the seal friction away, after which the ms acceleration falls by orders of
    magnitude. The drop is measured on the logarithm, from one line to the next.

    Examples
    --------
    >>> import numpy as np
    >>> from suspension_lib.stochastic.errors import spectrum_step_hz
    >>> f = np.arange(1, 9) * 0.5
    >>> spectrum_step_hz(f, np.array([1.0, 2, 3, 3, 3, 0.01, 0.01, 0.01]))
    2.5
    """
    f = np.asarray(frequencies_hz, float)
    a = np.log(np.maximum(np.asarray(ms_acceleration, float), np.finfo(float).tiny))
    drop = np.where(f[1:] > above_hz, np.diff(a), 0.0)
    return float(f[int(np.argmin(drop))])


__all__ = [
    "ErrorMeasures",
    "QUANTITIES",
    "band_errors",
    "error_measures",
    "error_table",
    "rank_comparison",
    "spectrum_step_hz",
]
