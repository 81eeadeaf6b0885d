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
"""

from __future__ import annotations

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
    if not xtol > 0:
        raise ValueError(f"xtol too small ({xtol:g} <= 0)")
    if rtol < _RTOL_MIN:
        raise ValueError(f"rtol too small ({rtol:g} < {_RTOL_MIN:g})")

    def checked(x: float) -> float:
        fx = f(x)
        if fx != fx:
            raise ValueError(f"The function value at x={x} is NaN; solver cannot continue.")
        return fx

    return float(routine(checked, a, b, xtol, rtol, int(maxiter), (), False, True))
