"""SciPy's Brent root finder, without its per-evaluation NaN wrapper.

:func:`scipy.optimize.brentq` wraps the function in a closure that tests every value with
``np.isnan``, a NumPy ufunc call of about a microsecond on a Python float. The physical
dampers' flow balances and the shock's valve steps solve nested roots millions of times
(chapter 3, the damper tests: that wrapper was about a third of their time; issue #15).
:func:`brentq` here calls the same compiled routine (``scipy.optimize._zeros._brentq``) with a
wrapper that tests ``fx != fx``: the same iterates, so the same root to the bit, and the same
``ValueError`` when the function returns NaN. Where SciPy has no such routine (a future
release that renames it), the public :func:`scipy.optimize.brentq` is used.

SciPy is imported at the first call, not at import (it costs 0.3 s of a command's start).

:func:`brentq_python` is the same routine written out in Python (``scipy/optimize/Zeros/
brentq.c``, statement for statement: the same iterates, so the same root to the bit). It is
for a caller that solves a handful of roots where importing ``scipy.optimize`` (0.3–0.4 s:
it loads ``scipy.linalg`` and the whole optimizer package) would cost more than the solves,
such as the static sag of a one-point ``simulate --model physical``. In loops of many roots
its arithmetic in Python is slower than SciPy's C; those use :func:`brentq`. (Compiled code
cannot call either: the shock's valve balance has the same routine in numba,
:func:`suspension_lib.dampers.shock._balance_root`. The tests hold all three to SciPy's
iterates.)
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

#: SciPy's defaults (``scipy.optimize._zeros_py``): the smallest ``rtol`` it accepts.
_RTOL_MIN = 4 * 2.220446049250313e-16

_compiled: Any = None


def _routine() -> Any:
    """SciPy's compiled Brent routine, or ``None`` where it is not there."""
    global _compiled
    if _compiled is None:
        try:
            from scipy.optimize import _zeros

            _compiled = _zeros._brentq
        except (ImportError, AttributeError):  # pragma: no cover - a future SciPy
            _compiled = False
    return _compiled or None


def brentq(
    f: Callable[[float], float],
    a: float,
    b: float,
    xtol: float = 2e-12,
    rtol: float = _RTOL_MIN,
    maxiter: int = 100,
) -> float:
    """Root of ``f`` in ``[a, b]`` (``f(a)``, ``f(b)`` of opposite signs), as SciPy's brentq.

    Parameters
    ----------
    f : callable
        The function, of one float.
    a, b : float
        The bracket.
    xtol, rtol : float
        The root is within ``xtol + rtol·|x|`` (``xtol > 0``, ``rtol ≥ 4 eps``), as in
        :func:`scipy.optimize.brentq`.
    maxiter : int
        Iterations before a ``RuntimeError``.

    Returns
    -------
    float
        The root, the one :func:`scipy.optimize.brentq` returns, to the bit.

    Raises
    ------
    ValueError
        ``f(a)`` and ``f(b)`` of the same sign, a bad tolerance, or ``f`` returned NaN.
    RuntimeError
        Not converged in ``maxiter`` iterations.

    Examples
    --------
    >>> from suspension_lib._roots import brentq
    >>> round(brentq(lambda x: x * x - 2.0, 0.0, 2.0), 10)
    1.4142135624
    """
    routine = _routine()
    if routine is None:  # pragma: no cover - a future SciPy
        from scipy.optimize import brentq as public

        return float(public(f, a, b, xtol=xtol, rtol=rtol, maxiter=maxiter))
    _check_tolerances(xtol, rtol)
    return float(routine(_nan_checked(f), a, b, xtol, rtol, int(maxiter), (), False, True))


def _check_tolerances(xtol: float, rtol: float) -> None:
    """SciPy's checks of the tolerances (its messages)."""
    if not xtol > 0:
        raise ValueError(f"xtol too small ({xtol:g} <= 0)")
    if rtol < _RTOL_MIN:
        raise ValueError(f"rtol too small ({rtol:g} < {_RTOL_MIN:g})")


def _nan_checked(f: Callable[[float], float]) -> Callable[[float], float]:
    """``f`` raising SciPy's ValueError where it returns NaN."""

    def checked(x: float) -> float:
        fx = f(x)
        if fx != fx:
            raise ValueError(f"The function value at x={x} is NaN; solver cannot continue.")
        return fx

    return checked


def brentq_python(
    f: Callable[[float], float],
    a: float,
    b: float,
    xtol: float = 2e-12,
    rtol: float = _RTOL_MIN,
    maxiter: int = 100,
) -> float:
    """:func:`brentq` without SciPy: its C routine written out in Python (module docstring).

    Parameters, return value and errors are those of :func:`brentq`.

    Examples
    --------
    >>> from suspension_lib._roots import brentq, brentq_python
    >>> brentq_python(lambda x: x * x - 2.0, 0.0, 2.0) == brentq(lambda x: x * x - 2.0, 0.0, 2.0)
    True
    """
    _check_tolerances(xtol, rtol)
    f = _nan_checked(f)
    xpre, xcur = float(a), float(b)
    xblk = fblk = spre = scur = 0.0
    fpre = f(xpre)
    fcur = f(xcur)
    if fpre == 0:
        return xpre
    if fcur == 0:
        return xcur
    if math.copysign(1.0, fpre) == math.copysign(1.0, fcur):
        raise ValueError("f(a) and f(b) must have different signs")
    for _ in range(int(maxiter)):
        if fpre != 0 and fcur != 0 and math.copysign(1.0, fpre) != math.copysign(1.0, fcur):
            xblk = xpre
            fblk = fpre
            spre = scur = xcur - xpre
        if abs(fblk) < abs(fcur):
            xpre, xcur, xblk = xcur, xblk, xcur
            fpre, fcur, fblk = fcur, fblk, fcur
        delta = (xtol + rtol * abs(xcur)) / 2
        sbis = (xblk - xcur) / 2
        if fcur == 0 or abs(sbis) < delta:
            return xcur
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
                spre = scur = sbis  # bisect
        else:
            spre = scur = sbis  # bisect
        xpre = xcur
        fpre = fcur
        if abs(scur) > delta:
            xcur += scur
        else:
            xcur += delta if sbis > 0 else -delta
        fcur = f(xcur)
    raise RuntimeError(f"Failed to converge after {int(maxiter)} iterations, value is {xcur}.")
