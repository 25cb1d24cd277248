"""The short-wave dispersion relation (granular_validation.physics.well_posedness) against an
independent linearisation: the tensorial law tau = mu(I) p D/|D| differentiated by finite
differences, the wave's pressure from the balance along k, its growth from the balance
across it (doc/theory.md, "Well-posedness")."""

from __future__ import annotations

import math

import numpy as np
import pytest

from granular_validation.physics import friction
from granular_validation.physics import well_posedness as wp

JOP = friction.JopLaw(math.tan(math.radians(20.9)), math.tan(math.radians(32.76)), 0.279)
BG = friction.BarkerGrayLaw(0.342, 0.557, 0.069, 0.05, 1.9)      # Barker & Gray (JFM 2017)
D_GRAIN, RHO_S = 5e-4, 2450.0


def stress(law, D: np.ndarray, p: float) -> np.ndarray:
    """mu(I) p D/|D|, |D| = sqrt(D:D/2), I = 2 |D| d/sqrt(p/rho_s)."""
    magD = math.sqrt(0.5 * float(np.sum(D * D)))
    I = 2 * magD * D_GRAIN / math.sqrt(p / RHO_S)
    return float(law.mu(I)) * p * D / magD


def numerical_factor(law, I: float, w: float, rotation: float = 0.0) -> float:
    """F(w) of a shear of inertial number I by finite differences of :func:`stress`, in a
    frame rotated by ``rotation`` (the answer must not depend on it)."""
    c, s = math.cos(rotation), math.sin(rotation)
    R = np.array([[c, -s], [s, c]])
    p0 = 100.0
    gamma = I * math.sqrt(p0 / RHO_S) / D_GRAIN
    D0 = R @ (0.5 * gamma * np.array([[0.0, 1.0], [1.0, 0.0]])) @ R.T
    n = R @ np.array([math.cos(w), math.sin(w)])
    t = np.array([-n[1], n[0]])
    M = 0.5 * (np.outer(n, t) + np.outer(t, n))       # D' of a unit wave (i k A factored)
    eps = 1e-7
    tau0 = stress(law, D0, p0)
    J_D = (stress(law, D0 + eps * gamma * M, p0) - stress(law, D0 - eps * gamma * M, p0)) / (2 * eps * gamma)
    J_p = (stress(law, D0, p0 * (1 + eps)) - stress(law, D0, p0 * (1 - eps))) / (2 * eps * p0)
    # the balance along n: p' = n.tau'.n, tau' = J_D + J_p p'
    p1 = float(n @ J_D @ n) / (1.0 - float(n @ J_p @ n))
    tau1 = J_D + J_p * p1
    eta = float(law.mu(I)) * p0 / gamma
    assert np.allclose(tau0, tau0.T)
    return float(t @ tau1 @ n) / eta


@pytest.mark.parametrize("law", [JOP, BG], ids=["Jop", "BarkerGray"])
@pytest.mark.parametrize("I", [1e-3, 5e-3, 0.05, 0.3, 1.5])
@pytest.mark.parametrize("w_deg", [3.0, 20.0, 45.0, 84.0])
def test_dispersion_factor_is_the_linearised_tensor_law(law, I, w_deg):
    w = math.radians(w_deg)
    expected = numerical_factor(law, I, w)
    assert float(wp.dispersion_factor(wp.local_response(law, I), w)) == pytest.approx(expected, abs=2e-6)
    # frame indifference: the same wave in a rotated frame
    assert numerical_factor(law, I, w, rotation=0.7) == pytest.approx(expected, abs=2e-6)


@pytest.mark.parametrize("I", np.geomspace(1e-4, 20.0, 40))
def test_growth_exactly_where_the_criterion_is_positive(I):
    assert wp.criterion_agrees(JOP, float(I))
    if I < 14.0:   # Barker-Gray's upper branch leaves mu b <= 2 a near I = 15
        assert wp.criterion_agrees(BG, float(I))


def test_the_sign_of_F_changes_at_the_criterion_roots():
    """min_w F changes sign within 1e-6 of each end of the Jop law's well-posed range;
    at Barker & Gray's upper root (I = 17, mu = 1.4) the fastest direction has left the
    quadrant (mu b > 2 a), where the equivalence is not claimed."""
    lo, hi = friction.well_posed_range(JOP.mu, JOP.dmu)
    for end, sign in ((lo, -1), (hi, 1)):
        below = wp.least_stable_direction(wp.local_response(JOP, end * (1 - 1e-6)))[1]
        above = wp.least_stable_direction(wp.local_response(JOP, end * (1 + 1e-6)))[1]
        assert (below < 0, above < 0) == ((sign < 0), (sign > 0))
    _, hi_bg = friction.well_posed_range(BG.mu, BG.dmu)
    r = wp.local_response(BG, hi_bg)
    assert r.m > 2 * r.a


def test_jop_ill_posed_at_low_and_high_inertial_numbers():
    lo, hi = friction.well_posed_range(JOP.mu, JOP.dmu)
    for I, unstable in ((0.5 * lo, True), (math.sqrt(lo * hi), False), (2 * hi, True)):
        _, f_min = wp.least_stable_direction(wp.local_response(JOP, I))
        assert (f_min < 0) == unstable
    # as I -> 0 (nu -> 0): F = s (s - mu)/(1 - mu s), least at sin 2w = (1 - sqrt(1 - mu^2))/mu
    mu = JOP.mus
    s = (1 - math.sqrt(1 - mu**2)) / mu
    w, f_min = wp.least_stable_direction(wp.local_response(JOP, 1e-9))
    assert f_min == pytest.approx(s * (s - mu) / (1 - mu * s), rel=1e-6)
    assert math.sin(2 * w) == pytest.approx(s, rel=1e-5)


def test_barker_gray_low_branch_damps_every_direction():
    for I in np.geomspace(1e-8, 0.9 * BG.I1N, 12):
        _, f_min = wp.least_stable_direction(wp.local_response(BG, float(I)))
        assert f_min > 0


def test_nonlocal_short_waves_are_newtonian():
    r = wp.nonlocal_response(0.4)
    w = np.linspace(0.01, 1.5, 30)
    np.testing.assert_allclose(wp.dispersion_factor(r, w), 1.0, rtol=1e-14)


def test_bagnold_growth_rate_scales_as_k_squared_and_root_pressure():
    r = wp.local_response(JOP, 0.005)
    w, f = wp.least_stable_direction(r)
    kw = dict(w=w, h=0.01, theta=math.atan(float(JOP.mu(0.005))), d=D_GRAIN, rho_s=RHO_S,
              phi=0.6, g=9.81, I=0.005)
    s1 = wp.bagnold_growth_rate(r, k=1000.0, z=0.0, **kw)
    assert wp.bagnold_growth_rate(r, k=2000.0, z=0.0, **kw) == pytest.approx(4 * s1, rel=1e-12)
    assert wp.bagnold_growth_rate(r, k=1000.0, z=0.0075, **kw) == pytest.approx(0.5 * s1, rel=1e-12)
    assert s1 > 0
