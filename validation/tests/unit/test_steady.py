"""Unit tests of granular_validation.core.steady."""

from __future__ import annotations

import math

import numpy as np
import pytest

from granular_validation.core.steady import is_steady, time_to_steady

TAU = 0.61  # e-folding time of a Bagnold layer from rest (θ 25°, h 20 d)
DT = 0.01


def relaxing(t_end: float = 8.0):
    t = np.arange(0.0, t_end + DT / 2, DT)
    return t, 2.0 * (1 - np.exp(-t / TAU))


def test_time_to_steady_exponential():
    t, v = relaxing()
    for tol in (1e-2, 1e-3):
        exact = -TAU * math.log(tol)  # |v - 2|/2 = exp(-t/tau)
        got = time_to_steady(t, v, final_value=2.0, rel_tol=tol)
        assert exact <= got <= exact + DT + 1e-12
    assert time_to_steady(t, v, final_value=2.0, rel_tol=1e-3) == pytest.approx(4.22, abs=DT)
    assert time_to_steady(t, v, final_value=2.0, rel_tol=1e-6) is None  # not there yet
    assert time_to_steady(t, np.full_like(t, 3.0), rel_tol=1e-3) == 0.0


def test_is_steady():
    t, v = relaxing()
    assert is_steady(t, v, window=1.0, rel_tol=1e-3)             # last second within 0.1%
    assert not is_steady(t[:300], v[:300], window=1.0, rel_tol=1e-3)  # t <= 3 s
    assert not is_steady(t[:50], v[:50], window=1.0, rel_tol=0.5)  # record shorter than window


def test_steady_input_checks():
    t, v = relaxing(1.0)
    with pytest.raises(ValueError, match="NaN"):
        time_to_steady(t, np.where(t > 0.5, np.nan, v))
    with pytest.raises(ValueError, match="increasing"):
        is_steady(t[::-1], v, 0.5, 1e-3)
    with pytest.raises(ValueError, match="times but"):
        time_to_steady(t, v[:-1])
    with pytest.raises(ValueError, match="zero"):
        time_to_steady(t, v, final_value=0.0)
    with pytest.raises(ValueError, match="> 0"):
        is_steady(t, v, 0.0, 1e-3)
