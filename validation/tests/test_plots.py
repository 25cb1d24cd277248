"""Smoke tests of granular_validation.plots: each function writes a valid PNG."""

from __future__ import annotations

import math

import numpy as np
import pytest

from granular_validation import analytic as an
from granular_validation import plots

PNG = b"\x89PNG\r\n\x1a\n"


def assert_png(path):
    data = path.read_bytes()
    assert data[:8] == PNG and len(data) > 5000


def test_plot_profiles(tmp_path):
    h, th, d = 0.01, math.radians(25), 5e-4
    law = an.JopLaw(math.tan(math.radians(20.9)), math.tan(math.radians(32.76)), 0.279)
    I = an.inertial_number_on_slope(th, law)
    z = (np.arange(16) + 0.5) / 16 * h
    exact_u = lambda zz: an.bagnold_velocity(zz, h, th, d, 2500.0, 0.6, 9.81, I)
    p_bed = 0.6 * 2500 * 9.81 * math.cos(th) * h
    numeric = {"u": exact_u(z) * 1.01, "I": np.full_like(z, I),
               "p": an.bagnold_pressure(z, h, th, 2500.0, 0.6, 9.81)}
    # the three accepted forms of an exact profile: callable, values at z, (z, values)
    exact = {"u": exact_u, "I": np.full_like(z, I), "p": (np.array([0, h]), np.array([p_bed, 0]))}
    assert_png(plots.plot_profiles(z, numeric, exact, tmp_path / "fig" / "profiles.png", "Bagnold"))
    with pytest.raises(ValueError):
        plots.plot_profiles(z, {}, {"u": np.ones(3)}, tmp_path / "bad.png")


def test_plot_convergence(tmp_path):
    N = np.array([16, 32, 64])
    gerris = ([8, 16, 32, 64], [3.6e-2, 1.2e-2, 3.3e-3, 8.7e-4])
    out = plots.plot_convergence(N, [5.1e-3, 1.29e-3, 3.2e-4], tmp_path / "conv.png",
                                 extra_series={"Gerris": gerris}, title="Bagnold")
    assert_png(out)


def test_plot_flow_rule_and_time_series(tmp_path):
    x = np.array([1.5, 3.0, 6.0])
    assert_png(plots.plot_flow_rule(x, 0.136 * x * 1.05, tmp_path / "rule.png",
                                    bagnold=(np.linspace(1, 7, 10), 0.136 * np.linspace(1, 7, 10))))
    t = np.linspace(0, 6, 200)
    assert_png(plots.plot_time_series(t, {"u(h)": 1 - np.exp(-t / 0.61)}, tmp_path / "ts.png",
                                      ylabel="u", vlines={"0.1%": 4.2}))
    assert_png(plots.plot_time_series(t, {"|u-u_end|": np.exp(-t / 0.61)}, tmp_path / "log.png",
                                      logy=True))


def test_plot_chute_and_study(tmp_path):
    import pandas as pd

    x = np.linspace(0.015, 2.985, 100)
    u = 1.9 + 0.6 * x
    mu = {"stresses": 0.66 + 0 * x, "momentum": 0.66 + 0.01 * np.sin(x)}
    across = (np.linspace(0.00625, 0.19375, 16), {"0.5 L": 3 - (np.linspace(-1, 1, 16) ** 8)})
    out = plots.plot_chute(x, {"centre": u, "wall": 0.95 * u}, mu, across,
                           {"centre": 0.03 - 0.003 * x}, 3.0, 0.2, math.tan(math.radians(38)),
                           (0.54, 0.68), (0.2, 0.1), tmp_path / "chute.png", title="chute")
    assert_png(out)
    table = pd.DataFrame({"theta [deg]": [34.0, 38.0], "q [kg/s]": [17.8, 17.8],
                          "mu_base": [0.6, 0.64], "mu_stress": [0.66, 0.67],
                          "regime": ["developing", "accelerating"]})
    along = pd.DataFrame({"x": x, "u_surface_centre": u})
    assert_png(plots.plot_chute_study(table, {"a": along, "b": along}, 0.02, tmp_path / "s.png"))
