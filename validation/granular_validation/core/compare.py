"""Error metrics between numerical and exact solutions, and observed convergence orders.

All functions raise ``ValueError`` on NaN/inf, empty input or length mismatch: a NaN
never compares silently as "no error".
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]


def _finite_1d(x: npt.ArrayLike, name: str) -> FloatArray:
    a = np.asarray(x, dtype=float).ravel()
    if a.size == 0:
        raise ValueError(f"{name} is empty")
    if not np.isfinite(a).all():
        raise ValueError(f"{name} contains NaN or inf")
    return a


def _pair(numeric: npt.ArrayLike, exact: npt.ArrayLike) -> tuple[FloatArray, FloatArray]:
    n, e = _finite_1d(numeric, "numeric"), _finite_1d(exact, "exact")
    if n.shape != e.shape:
        raise ValueError(f"numeric has {n.size} values, exact {e.size}")
    return n, e


def relative_l2(numeric: npt.ArrayLike, exact: npt.ArrayLike) -> float:
    """Discrete relative L2 error on the sample points: ``||n - e||_2 / ||e||_2``."""
    n, e = _pair(numeric, exact)
    norm = float(np.linalg.norm(e))
    if norm == 0.0:
        raise ValueError("exact solution is identically zero: relative error undefined")
    return float(np.linalg.norm(n - e)) / norm


def max_relative_error(numeric: npt.ArrayLike, exact: npt.ArrayLike) -> float:
    """Relative maximum error ``max|n - e| / max|e|``.

    Normalised by the largest exact value rather than pointwise, so that points where the
    exact solution vanishes (no-slip wall, free surface pressure) stay meaningful.
    """
    n, e = _pair(numeric, exact)
    scale = float(np.abs(e).max())
    if scale == 0.0:
        raise ValueError("exact solution is identically zero: relative error undefined")
    return float(np.abs(n - e).max()) / scale


@dataclass(frozen=True)
class ConvergenceOrder:
    """Observed order ``p`` of ``error ~ C N^-p``.

    ``fitted``: least-squares slope of ``-log(error)`` against ``log(N)`` over all points;
    ``pairwise``: ``log(e_k / e_{k+1}) / log(N_{k+1} / N_k)`` for consecutive resolutions;
    ``constant``: the fitted ``C``.
    """

    fitted: float
    pairwise: tuple[float, ...]
    constant: float


def observed_order(resolutions: npt.ArrayLike, errors: npt.ArrayLike) -> ConvergenceOrder:
    """Observed convergence order from errors at several resolutions N (cells across the layer).

    Resolutions must be positive and distinct, errors positive; at least two of each.
    """
    N = _finite_1d(resolutions, "resolutions")
    err = _finite_1d(errors, "errors")
    if N.size != err.size:
        raise ValueError(f"{N.size} resolutions but {err.size} errors")
    if N.size < 2:
        raise ValueError("need at least two resolutions")
    if (N <= 0).any() or (err <= 0).any():
        raise ValueError("resolutions and errors must be > 0")
    if np.unique(N).size != N.size:
        raise ValueError("resolutions must be distinct")
    order = np.argsort(N)
    x, y = np.log(N[order]), np.log(err[order])
    slope, intercept = np.polyfit(x, y, 1)
    pairwise = tuple(float(-(y[k + 1] - y[k]) / (x[k + 1] - x[k])) for k in range(x.size - 1))
    return ConvergenceOrder(fitted=float(-slope), pairwise=pairwise, constant=math.exp(intercept))
