"""Unit tests of granular_validation.core.compare."""

from __future__ import annotations

import math

import numpy as np
import pytest

from granular_validation.core.compare import max_relative_error, observed_order, relative_l2

GERRIS_N = [8, 16, 32, 64]
GERRIS_ERR = [3.6e-2, 1.2e-2, 3.3e-3, 8.7e-4]  # Gerris test "bagnold", Popinet's Gerris test suite


def test_relative_l2_and_max():
    exact = np.array([0.0, 1.0, 2.0, 2.0])
    numeric = exact + np.array([0.0, 0.1, -0.1, 0.2])
    assert relative_l2(numeric, exact) == pytest.approx(math.sqrt(0.06) / 3.0, rel=1e-15)
    assert max_relative_error(numeric, exact) == pytest.approx(0.1, rel=1e-15)
    assert relative_l2(exact, exact) == 0.0


@pytest.mark.parametrize("f", [relative_l2, max_relative_error])
def test_metrics_refuse_bad_input(f):
    with pytest.raises(ValueError, match="NaN"):
        f([1.0, np.nan], [1.0, 1.0])
    with pytest.raises(ValueError, match="NaN"):
        f([1.0, 1.0], [np.inf, 1.0])
    with pytest.raises(ValueError, match="3 values"):
        f([1.0, 2.0, 3.0], [1.0, 2.0])
    with pytest.raises(ValueError, match="empty"):
        f([], [])
    with pytest.raises(ValueError, match="zero"):
        f([1.0, 1.0], [0.0, 0.0])


def test_observed_order_exact_power_law():
    N = np.array([16, 32, 64, 128])
    order = observed_order(N, 0.7 * N**-2.0)
    assert order.fitted == pytest.approx(2.0, rel=1e-12)
    assert order.pairwise == pytest.approx((2.0, 2.0, 2.0), rel=1e-12)
    assert order.constant == pytest.approx(0.7, rel=1e-12)
    # input order does not matter
    assert observed_order(N[::-1], (0.7 * N**-2.0)[::-1]).pairwise == pytest.approx(order.pairwise)


def test_observed_order_gerris_reference():
    order = observed_order(GERRIS_N, GERRIS_ERR)
    expected_pairs = [math.log(a / b) / math.log(2) for a, b in zip(GERRIS_ERR, GERRIS_ERR[1:])]
    assert order.pairwise == pytest.approx(expected_pairs, rel=1e-12)
    assert order.pairwise == pytest.approx((1.585, 1.862, 1.923), abs=1e-3)
    x, y = np.log(GERRIS_N), np.log(GERRIS_ERR)
    slope = ((x - x.mean()) * (y - y.mean())).sum() / ((x - x.mean()) ** 2).sum()
    assert order.fitted == pytest.approx(-slope, rel=1e-12)
    assert order.fitted == pytest.approx(1.7975, abs=1e-4)


def test_observed_order_errors():
    with pytest.raises(ValueError, match="NaN"):
        observed_order([8, 16], [1e-2, np.nan])
    with pytest.raises(ValueError, match="2 resolutions but 3"):
        observed_order([8, 16], [1, 2, 3])
    with pytest.raises(ValueError, match="at least two"):
        observed_order([8], [1e-2])
    with pytest.raises(ValueError, match="> 0"):
        observed_order([8, 16], [1e-2, 0.0])
    with pytest.raises(ValueError, match="distinct"):
        observed_order([8, 8], [1e-2, 2e-2])
