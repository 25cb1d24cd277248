"""The calibration fits recover known laws from synthetic DEM-like data (no solver)."""

from __future__ import annotations

import numpy as np
import pytest

from granular_validation.dem import calibration
from granular_validation.physics import friction

#: Glass beads of Jop, Forterre & Pouliquen (2006)
TRUE = {"mus": 0.3819, "mu2": 0.6435, "I0": 0.279}
I_POINTS = np.geomspace(1e-3, 0.5, 16)


def _noisy(values: np.ndarray, sigma: float, seed: int) -> np.ndarray:
    return values + np.random.default_rng(seed).normal(0.0, sigma, values.size)


def test_exact_points_give_the_law() -> None:
    """Exact Jop-Pouliquen points: mus, mu2, I0 to 1e-6 relative."""
    mu = np.asarray(friction.mu_jop(I_POINTS, TRUE["mus"], TRUE["mu2"], TRUE["I0"]))
    fit = calibration.fit_jop_pouliquen(I_POINTS, mu)
    for key, value in TRUE.items():
        assert fit.params[key] == pytest.approx(value, rel=1e-6), key


@pytest.mark.parametrize("seed", range(5))
def test_noisy_points_recover_the_law_within_the_error_bars(seed: int) -> None:
    """Points with noise 0.005 (the scatter of DEM bulk averages) and that error bar: every
    parameter within 4 of its standard errors of the true value, mus within 0.01, and the
    reduced chi-square within [0.2, 3]."""
    mu = _noisy(np.asarray(friction.mu_jop(I_POINTS, **TRUE)), 0.005, seed)
    fit = calibration.fit_jop_pouliquen(I_POINTS, mu, np.full(I_POINTS.size, 0.005))
    for key, value in TRUE.items():
        assert abs(fit.params[key] - value) <= 4 * fit.errors[key], (key, fit)
    assert abs(fit.params["mus"] - TRUE["mus"]) < 0.01
    assert 0.2 <= fit.reduced_chi2 <= 3.0


def test_high_inertial_numbers_ask_for_mu_inf() -> None:
    """Points of the three-term law with mu_inf = 0.05 up to I = 3: the extended fit recovers
    mu_inf within 0.005 and fits within the noise; the Jop-Pouliquen fit misses them
    (reduced chi-square above 5)."""
    I = np.geomspace(1e-3, 3.0, 20)
    exact = np.asarray(friction.mu_extended(I, **TRUE, mu_inf=0.05))
    mu = _noisy(exact, 0.003, 7)
    sigma = np.full(I.size, 0.003)
    extended = calibration.fit_extended(I, mu, sigma)
    jop = calibration.fit_jop_pouliquen(I, mu, sigma)
    assert extended.params["mu_inf"] == pytest.approx(0.05, abs=0.005)
    assert extended.reduced_chi2 < 2.0
    assert jop.reduced_chi2 > 5.0


def test_linear_dilatancy_is_recovered() -> None:
    """phi = 0.60 - 0.15 I with noise 0.002: phi_max within 0.002, phi_min within 0.01."""
    phi = _noisy(0.60 - 0.15 * I_POINTS, 0.002, 3)
    fit = calibration.fit_solid_fraction(I_POINTS, phi, np.full(I_POINTS.size, 0.002))
    assert fit.params["phi_max"] == pytest.approx(0.60, abs=0.002)
    assert fit.params["phi_min"] == pytest.approx(0.45, abs=0.01)
    assert np.allclose(fit(I_POINTS), fit.params["phi_max"]
                       - (fit.params["phi_max"] - fit.params["phi_min"]) * I_POINTS)


def test_block_average_of_correlated_noise() -> None:
    """An AR(1) series (correlation 0.9, 2e5 samples): the block standard error within 30 %
    of the exact one, sigma sqrt((1 + a)/(1 - a)/n), while the naive one is 4 times smaller."""
    a, n, sigma = 0.9, 200_000, 1.0
    rng = np.random.default_rng(11)
    noise = rng.normal(0.0, sigma * np.sqrt(1 - a * a), n)
    x = np.empty(n)
    x[0] = 0.0
    for k in range(1, n):
        x[k] = a * x[k - 1] + noise[k]
    mean, error = calibration.block_average(x + 2.0, n_blocks=20)
    exact = sigma * np.sqrt((1 + a) / (1 - a) / n)
    assert error == pytest.approx(exact, rel=0.3)
    assert abs(mean - 2.0) < 5 * exact
    assert x.std() / np.sqrt(n) < exact / 4


@pytest.mark.parametrize(
    "I,mu,sigma,message",
    [([0.1, 0.2], [0.4], None, "differ in length"),
     ([0.0, 0.1, 0.2, 0.3], [0.38, 0.4, 0.42, 0.44], None, "> 0"),
     ([0.1, 0.2, 0.3, 0.4], [0.4, np.nan, 0.42, 0.44], None, "finite"),
     ([0.1, 0.2, 0.3, 0.4], [0.4, 0.41, 0.42, 0.44], [0.01, 0, 0.01, 0.01], "errors"),
     ([0.1, 0.2, 0.3], [0.4, 0.41, 0.42], None, "cannot fix")],
    ids=["lengths", "I zero", "NaN", "zero error", "too few"])
def test_bad_points_are_refused(I: list[float], mu: list[float], sigma: list[float] | None,
                                message: str) -> None:
    with pytest.raises(ValueError, match=message):
        calibration.fit_jop_pouliquen(I, mu, sigma)
