"""The numerical helpers of the analytic solutions: float arrays that refuse NaN, a numpy
scalar for a scalar input, and the bisection every root of :mod:`granular_validation.physics`
is found with (no scipy)."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
#: A float or an array of floats (the functions accept anything numpy converts).
FloatOrArray = float | FloatArray
ScalarFunction = Callable[[FloatOrArray], FloatOrArray]


def as_array(x: npt.ArrayLike, name: str = "value") -> FloatArray:
    """Return ``x`` as a float array, raising on NaN (never compare NaNs silently)."""
    a = np.asarray(x, dtype=float)
    if np.isnan(a).any():
        raise ValueError(f"{name} contains NaN")
    return a


def nonnegative(x: npt.ArrayLike, name: str) -> FloatArray:
    a = as_array(x, name)
    if (a < 0).any():
        raise ValueError(f"{name} must be >= 0, got min {a.min()!r}")
    return a


def scalar_or_array(a: FloatArray) -> FloatOrArray:
    """Numpy scalar for 0-d results, the array otherwise."""
    return a[()] if a.ndim == 0 else a


def bisect(
    f: Callable[[float], float],
    a: float,
    b: float,
    *,
    rtol: float = 4e-16,
    atol: float = 0.0,
    maxiter: int = 400,
) -> float:
    """Root of ``f`` in ``[a, b]`` by bisection.

    ``f(a)`` and ``f(b)`` must have opposite signs (or one of them be zero).  Stops when
    the bracket is narrower than ``atol + rtol * |x|``; with the defaults this is
    machine precision, reached in about 60 halvings for roots of order 1.

    Raises ``ValueError`` if the root is not bracketed or ``f`` returns NaN.
    """
    fa, fb = float(f(a)), float(f(b))
    if math.isnan(fa) or math.isnan(fb):
        raise ValueError(f"bisect: f is NaN at a bracket end ({a}, {b})")
    if fa == 0.0:
        return a
    if fb == 0.0:
        return b
    if (fa > 0) == (fb > 0):
        raise ValueError(f"bisect: root not bracketed, f({a})={fa}, f({b})={fb}")
    for _ in range(maxiter):
        m = 0.5 * (a + b)
        if abs(b - a) <= atol + rtol * abs(m) or m in (a, b):
            return m
        fm = float(f(m))
        if math.isnan(fm):
            raise ValueError(f"bisect: f is NaN at {m}")
        if fm == 0.0:
            return m
        if (fm > 0) == (fa > 0):
            a, fa = m, fm
        else:
            b = m
    return 0.5 * (a + b)


def log_bisect(f: Callable[[float], float], a: float, b: float) -> float:
    """Bisection in ``log x`` for positive roots spanning decades (inertial numbers)."""
    return math.exp(bisect(lambda s: f(math.exp(s)), math.log(a), math.log(b), rtol=0.0,
                           atol=1e-15))

