"""Steady-state detection for time series (e.g. the surface velocity of a layer from rest)."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]


def _series(times: npt.ArrayLike, values: npt.ArrayLike) -> tuple[FloatArray, FloatArray]:
    t = np.asarray(times, dtype=float).ravel()
    v = np.asarray(values, dtype=float).ravel()
    if t.size != v.size:
        raise ValueError(f"{t.size} times but {v.size} values")
    if t.size < 2:
        raise ValueError("need at least two samples")
    if not (np.isfinite(t).all() and np.isfinite(v).all()):
        raise ValueError("times or values contain NaN or inf")
    if (np.diff(t) <= 0).any():
        raise ValueError("times must be strictly increasing")
    return t, v


def _relative_deviation(v: FloatArray, reference: float) -> FloatArray:
    """``|v - v_ref| / |v_ref|``."""
    if reference == 0.0:
        raise ValueError("reference value is zero: relative deviation undefined")
    return np.abs(v - reference) / abs(reference)


def is_steady(times: npt.ArrayLike, values: npt.ArrayLike, window: float, rel_tol: float) -> bool:
    """True when over the last ``window`` of time every sample lies within ``rel_tol`` of the last.

    Criterion: ``max_{t >= t_end - window} |v - v_end| / |v_end| < rel_tol``.  False when the
    record is shorter than ``window`` (steadiness cannot be judged yet).
    """
    if window <= 0 or rel_tol <= 0:
        raise ValueError("window and rel_tol must be > 0")
    t, v = _series(times, values)
    if t[-1] - t[0] < window:
        return False
    recent = t >= t[-1] - window
    return bool(_relative_deviation(v[recent], float(v[-1])).max() < rel_tol)


def time_to_steady(times: npt.ArrayLike, values: npt.ArrayLike,
                   final_value: float | None = None, rel_tol: float = 1e-3) -> float | None:
    """First sample time after which ``|v - v_final| / |v_final|`` stays below ``rel_tol``.

    ``final_value`` defaults to the last value (pass the exact steady value, e.g. the
    Bagnold surface velocity, to measure convergence to it).  Returns None when the last
    sample is still outside the tolerance.  Resolution is the sampling interval.
    """
    t, v = _series(times, values)
    reference = float(v[-1]) if final_value is None else float(final_value)
    outside = np.nonzero(_relative_deviation(v, reference) >= rel_tol)[0]
    if outside.size == 0:
        return float(t[0])
    last = int(outside[-1])
    return None if last == t.size - 1 else float(t[last + 1])
