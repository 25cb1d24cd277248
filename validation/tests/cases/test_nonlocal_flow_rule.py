"""Nonlocal fluidity on the inclined plane (issue 14, validation 4): thick layers tend to
the local (Bagnold) solution, and the flow-rule study's helpers.

Coarse runs at 25° (h = 20 d with cells of d, h = 50 d with cells of 2 d, twice the local
layer's settling time): the surface velocity of the nonlocal model lies below that of its
local limit (localMuI for ``localFluidity JopPouliquen``, the Bagnold solution of the linear
law mu = mus + b I for ``localFluidity linear``) and moves towards it as h grows, the
deficit falling about as h_stop/h.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from conftest import run
from granular_validation.core.run import prepare
from granular_validation.physics import bagnold, friction, ngf
from granular_validation.studies import flow_rule

pytestmark = pytest.mark.needs_build

#: (h/d, cell size / d, endTime [s]) of the coarse runs at 25°
COARSE = ((20.0, 1.0, 8.0), (50.0, 2.0, 25.0))


@pytest.fixture(scope="module")
def thick_layers(tmp_path_factory: pytest.TempPathFactory, _foam_build: None) -> pd.DataFrame:
    """localMuI and both nonlocal variants at each depth of COARSE: flow_rule.bagnold_table."""
    root = tmp_path_factory.mktemp("nonlocal_flow_rule")
    _, d, law = flow_rule.base_settings()
    cases = []
    for hd, dz, end in COARSE:
        for rheology, lf in flow_rule.BAGNOLD_RUNS:
            v = flow_rule.nonlocal_variant(25.0, hd, d, law, rheology=rheology,
                                           local_fluidity=lf, dz_over_d=dz, end_time=end)
            case = prepare(flow_rule.TUTORIAL, root / v.name, v.settings)
            run(["granularInterFoam"], cwd=case)
            cases.append(case)
    return flow_rule.bagnold_table(cases)


def _ratios(table: pd.DataFrame, local_fluidity: str, column: str) -> np.ndarray:
    rows = table[(table["rheology"] == "nonlocalFluidity")
                 & (table["localFluidity"] == local_fluidity)].sort_values("h/d")
    assert rows[flow_rule.STEADY_COLUMN].all(), rows
    return rows[column].to_numpy(dtype=float)


def test_local_runs_are_bagnold(thick_layers: pd.DataFrame) -> None:
    """The reference runs (localMuI) are steady and on the Bagnold solution within 0.3 %
    at the top cell (measured: +0.06 % at 20 d, +0.04 % at 50 d on these coarse meshes)."""
    local = thick_layers[thick_layers["rheology"] == "localMuI"]
    assert local[flow_rule.STEADY_COLUMN].all()
    assert np.allclose(local["u top/Bagnold own law"], 1.0, atol=3e-3), local


@pytest.mark.parametrize(("local_fluidity", "column", "band20", "band50"), [
    ("JopPouliquen", "u top/u top localMuI", (0.81, 0.86), (0.915, 0.95)),
    ("linear", "u top/Bagnold own law", (0.81, 0.86), (0.915, 0.95)),
], ids=["JopPouliquen-vs-localMuI", "linear-vs-linear-Bagnold"])
def test_surface_velocity_tends_to_the_local_one(
        thick_layers: pd.DataFrame, local_fluidity: str, column: str,
        band20: tuple[float, float], band50: tuple[float, float]) -> None:
    """u_s(NGF)/u_s(local) below 1 and rising with h: in band20 at 20 d, band50 at 50 d.

    Measured (these coarse meshes): JopPouliquen 0.8349 and 0.9363, linear 0.8355 and
    0.9369; the study (cells d/2 at 20 d, d at 50 d) gives 0.8365 and 0.9344, and the
    mesh series at 20 d (cells 2 d to d/8) 0.8340 to 0.8374."""
    r20, r50 = _ratios(thick_layers, local_fluidity, column)
    assert band20[0] < r20 < band20[1]
    assert band50[0] < r50 < band50[1]
    assert r20 < r50 < 1.0


@pytest.mark.parametrize("local_fluidity", ["JopPouliquen", "linear"])
def test_deficit_falls_like_h_stop_over_h(thick_layers: pd.DataFrame,
                                          local_fluidity: str) -> None:
    """The deficit 1 - u_s/u_s,local falls as (h_stop/h)^n with n within 0.8-1.2 between
    20 d and 50 d: first order in h_stop/h (the base's boundary layer of the fluidity, of
    thickness ξ ~ h_stop), not (h_stop/h)^2. Measured n = 1.040 (JopPouliquen) and 1.046
    here; 1.011 and 1.014 over 20-200 d in the study."""
    column = "u top/u top localMuI" if local_fluidity == "JopPouliquen" else \
        "u top/Bagnold own law"
    rows = thick_layers[(thick_layers["rheology"] == "nonlocalFluidity")
                        & (thick_layers["localFluidity"] == local_fluidity)]
    _, n = flow_rule.deficit_fit(rows, column)
    assert 0.8 < n < 1.2, n


def test_deficit_near_the_boundary_layer_estimate(thick_layers: pd.DataFrame) -> None:
    """The deficit lies within 8 % of its leading order (3/π)(3 − √3) h_stop/h
    (physics.ngf.ngf_thick_layer_deficit), from above. Measured on these meshes: +5.1 % at
    20 d, +1.4 % at 50 d (JopPouliquen)."""
    rows = thick_layers[(thick_layers["rheology"] == "nonlocalFluidity")
                        & (thick_layers["localFluidity"] == "JopPouliquen")]
    excess = (1 - rows["u top/u top localMuI"]) / rows["deficit, boundary layer"] - 1
    assert ((excess > -0.02) & (excess < 0.08)).all(), excess


def test_linear_law_references() -> None:
    """The linear law's I_theta and Bagnold velocity: (tan θ - mus)/b, b = (mu2 - mus)/I0,
    and the JopPouliquen branch is the analytic one."""
    mus, mu2, I0 = 0.3818628674187188, 0.6434683848584607, 0.279
    theta = math.radians(25.0)
    b = (mu2 - mus) / I0
    assert ngf.linear_inertial_number(theta, mus, mu2, I0) == pytest.approx(
        (math.tan(theta) - mus) / b, rel=1e-14)
    settings = {"theta": 25.0, "h": 0.01, "d": 5e-4, "rhoS": 2450.0, "phi": 0.6,
                "g0": 9.81, "rhoAir": 1.0, "mus": mus, "mu2": mu2, "I0": I0}
    u_lin = ngf.bagnold_velocity_of_law(0.01, settings, "linear")
    u_jop = ngf.bagnold_velocity_of_law(0.01, settings, "JopPouliquen")
    I_jop = bagnold.inertial_number_on_slope(theta, friction.JopLaw(mus, mu2, I0))
    assert u_lin / u_jop == pytest.approx(
        ngf.linear_inertial_number(theta, mus, mu2, I0) / I_jop, rel=1e-12)
    with pytest.raises(ValueError):
        ngf.linear_inertial_number(math.radians(20.0), mus, mu2, I0)


def test_flow_rule_fits() -> None:
    """Both fits recover exact lines: Fr = 0.2 x through 0, Fr = 0.3 x - 0.1 affine."""
    x = np.array([1.5, 3.0, 6.0, 15.0])
    assert flow_rule.fit_flow_rule(x, 0.2 * x)["beta0"] == pytest.approx(0.2, rel=1e-12)
    fit = flow_rule.fit_flow_rule(x, 0.3 * x - 0.1)
    assert fit["beta"] == pytest.approx(0.3, rel=1e-10)
    assert fit["c"] == pytest.approx(-0.1, rel=1e-9)


def test_deficit_fit_recovers_a_power_law() -> None:
    x = np.array([0.13, 0.052, 0.026, 0.013])
    table = pd.DataFrame({"h_stop/h": x, "r": 1 - 1.3 * x ** 1.1})
    c, n = flow_rule.deficit_fit(table, "r")
    assert (c, n) == pytest.approx((1.3, 1.1), rel=1e-10)


def test_nonlocal_outputs_replot(tmp_path: Path) -> None:
    """The report and both figures are written from a table such as the study writes."""
    rows = []
    for hd, r in ((20.0, 0.83), (50.0, 0.93), (100.0, 0.965)):
        for rheology, lf, ratio in (("localMuI", "", 1.0), ("nonlocalFluidity", "JopPouliquen", r),
                                    ("nonlocalFluidity", "linear", r)):
            rows.append({"study": "bagnold", "rheology": rheology, "localFluidity": lf,
                         "theta [deg]": 25.0, "h/d": hd, "nz": 40, "h_stop/h": 2.6 / hd,
                         "u top [m/s]": ratio, "u Bagnold own law [m/s]": 1.0,
                         "u top/u top localMuI": ratio, "u mean/u mean localMuI": ratio,
                         "u top/Bagnold own law": ratio, flow_rule.STEADY_COLUMN: True,
                         "still to come (Aitken)": 0.0, "endTime [s]": 8.0})
    for theta in (22.0, 26.0):
        for x in (1.5, 3.0, 6.0):
            rows.append({"study": "flowRule", "rheology": "nonlocalFluidity",
                         "localFluidity": "linear", "theta [deg]": theta, "h/d": 3 * x,
                         "nz": 16, "h/h_stop NGF": x, "h/h_stop Pouliquen": x / 2,
                         "Fr simulated": 0.1 * (x - 1), "Fr Bagnold own law": 0.1 * x,
                         "Fr Pouliquen": 0.068 * x, flow_rule.STEADY_COLUMN: x < 6,
                         "still to come (Aitken)": 0.0, "endTime [s]": 5.0})
    table = pd.DataFrame(rows)
    table.to_csv(tmp_path / flow_rule.CSV_NAME, index=False)
    assert flow_rule.main(["--rheology", "nonlocalFluidity", "--replot", str(tmp_path)]) == 0
    for stem in ("nonlocal-bagnold", "nonlocal-flowRule"):
        assert (tmp_path / f"{stem}.png").stat().st_size > 0
        assert (tmp_path / f"{stem}.pdf").stat().st_size > 0
    text = (tmp_path / "nonlocal-flowRule.md").read_text()
    assert "β" in text and "deficit" in text
