"""Coarse inclined plane (nz = 16, 6 s from rest) against the Bagnold solution."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import run
from granular_validation.cases import inclined_plane
from granular_validation.core import foamio

pytestmark = pytest.mark.needs_build

COARSE = dict(nz=16, nzAir=4, endTime=6, writeInterval=6)


@pytest.mark.parametrize(
    "settings",
    [
        {"theta": 25},
        {"theta": 27, "endTime": 10, "writeInterval": 10},
        {"theta": 25, "frictionLaw": "BarkerGray", "muInf": 0.05, "alphaBG": 1.9},
        {"theta": 25, "regularisation": "ChauchatMedale", "lambda": 1e-3},
    ],
    ids=["JopPouliquen-25deg", "JopPouliquen-27deg", "BarkerGray", "ChauchatMedale"],
)
def test_bagnold_profile_coarse(tutorial, settings: dict) -> None:
    """Relative L2 error of u(z) below 2e-3, p(z) below 1e-4.

    Measured with the face viscosity (the default): 3.9e-4 (25°), 6.1e-4 (27°, 10 s),
    5.3e-4 (Barker-Gray, muInf 0.05), 3.9e-4 (Chauchat-Medale, lambda 1e-3 1/s); with
    interpolated cell viscosities (linear) they were 4.6e-3 to 5.1e-3.
    """
    case = tutorial("inclinedPlane", **{**COARSE, **settings})
    run(["granularInterFoam"], cwd=case)
    result, _ = inclined_plane.evaluate(case)
    assert result.u_l2 < 2e-3, result
    assert result.p_l2 < 1e-4, result


def test_bagnold_profile_with_cells_along_the_slope(tutorial) -> None:
    """Four cells along the slope, nz = 32, at the Courant-limited step: the steady profile
    within 2e-3 (L2).

    Measured 1.05e-4 in 1741 steps with the SIMPLEC corrector (the tutorial's default).
    With the PISO corrector this case goes unstable (error 110 %, u(h) 0.85 m/s), and so
    did it with the earlier SIMPLEC, whose 1/(A - H1) was clipped at 10/A (21 % at the
    Courant-limited step, 1.0e-3 only with steps of 2e-3 s).
    """
    case = tutorial("inclinedPlane", nz=32, nzAir=8, endTime=6, writeInterval=6, nx=4)
    run(["granularInterFoam"], cwd=case)
    result, _ = inclined_plane.evaluate(case)
    assert result.u_l2 < 2e-3, result


def test_static_layer_with_cells_along_the_slope(tutorial) -> None:
    """Below atan(mus) (20°), three cells along the slope of aspect ratio 10: the layer
    holds, creeping at the cap's Newtonian rate (phi rhoS - rhoAir) g sin(theta) h^2 /
    (2 etaMax) within 1 % (measured 2.4644e-7 m/s for 2.4644e-7, 49 steps to 1 s). With
    the earlier SIMPLEC clip it crept at 4 cm/s after 1 s.
    """
    from granular_validation.core.caseinfo import read_case_settings

    case = tutorial("inclinedPlane", nz=16, nzAir=4, nx=3, L=0.01875, theta=20, etaMax=1e6,
                    endTime=1, writeInterval=1)
    run(["granularInterFoam"], cwd=case)
    history = foamio.read_time_series(case, "granularDiagnostics", "granularDiagnostics.dat")
    creep = inclined_plane.cap_creep(read_case_settings(case))
    assert abs(history["maxMagU"].to_numpy()[-1] - creep) < 1e-2 * creep


def test_steady_profile_independent_of_stress_implicit_factor(tutorial) -> None:
    """stressImplicitFactor 2 (twice the viscosity implicit, the excess taken back
    explicitly) settles, more slowly, on the Bagnold profile: within 2e-3 (L2) at 12 s and
    within 1 % of u(h) of the factor-1 run. Without the explicit part the layer would
    settle at half the velocity.

    Measured: L2 7.2e-4 for factor 2 (the same at 24 s; 2.5e-3 at 6 s, still settling),
    u(h) 0.4075 against 0.4094; the factor-1 run's steady L2 is 3.9e-4. The two steady
    states differ slightly because the SIMPLEC face flux depends on 1/A, which the
    implicit share changes.
    """
    profiles = []
    for factor in (1, 2):
        case = tutorial("inclinedPlane", **{**COARSE, "endTime": 12, "writeInterval": 12})
        case = case.rename(case.parent / f"factor{factor}")
        properties = case / "constant" / "granularProperties"
        text = properties.read_text()
        assert "stressImplicitFactor    1;" in text
        properties.write_text(text.replace("stressImplicitFactor    1;",
                                           f"stressImplicitFactor    {factor};"))
        run(["granularInterFoam"], cwd=case)
        result, _ = inclined_plane.evaluate(case)
        assert result.u_l2 < 2e-3, (factor, result)
        profiles.append(foamio.read_sets(case, "profile")["U_0"].to_numpy())
    one, two = profiles
    assert np.max(np.abs(one - two)) < 1e-2 * np.max(np.abs(one))


def test_steady_profile_independent_of_etaMax(tutorial) -> None:
    """etaMax 50 -> 5000 Pa s changes the steady u(z) by less than 1e-3 of u(h)."""
    profiles = []
    for eta_max in (50, 5000):
        case = tutorial("inclinedPlane", **COARSE, etaMax=eta_max)
        case = case.rename(case.parent / f"etaMax{eta_max}")
        run(["granularInterFoam"], cwd=case)
        profiles.append(foamio.read_sets(case, "profile")["U_0"].to_numpy())
    low, high = profiles
    assert np.max(np.abs(low - high)) < 1e-3 * np.max(np.abs(low))


def test_accelerates_above_mu2(tutorial) -> None:
    """tan(theta) > mu2 (35 deg): no steady state, the mean velocity keeps growing."""
    case = tutorial("inclinedPlane", nz=16, nzAir=4, theta=35, endTime=2, writeInterval=1)
    run(["granularInterFoam"], cwd=case)
    history = foamio.read_time_series(case, "granularDiagnostics", "granularDiagnostics.dat")
    t = history["Time"].to_numpy()
    energy = history["kineticEnergy"].to_numpy()
    at = lambda time: energy[np.searchsorted(t, time)]  # noqa: E731
    assert at(1.0) > 1.5 * at(0.5) and at(1.95) > 1.5 * at(1.0)
    assert np.all(np.isfinite(energy))


def test_arrested_below_mus(tutorial) -> None:
    """tan(theta) < mus (20 deg): the layer stops; only the cap's Newtonian creep is left.

    With etaMax = 1e6 Pa s the whole layer is capped and creeps as a Newtonian film,
    u(h) = (phi rhoS - rhoAir) g sin(theta) h^2 / (2 etaMax) = 2.46e-7 m/s: max |U|
    decays below 1e-6 m/s and equals that to 1 % (measured 2.4644e-7).
    """
    from granular_validation.core.caseinfo import read_case_settings

    case = tutorial("inclinedPlane", nz=16, nzAir=4, theta=20, etaMax=1e6, endTime=3,
                    writeInterval=3)
    run(["granularInterFoam"], cwd=case)
    history = foamio.read_time_series(case, "granularDiagnostics", "granularDiagnostics.dat")
    creep = inclined_plane.cap_creep(read_case_settings(case))
    late = history["maxMagU"].to_numpy()[history["Time"].to_numpy() > 1.0]
    assert np.all(late < 1e-6)
    assert abs(late[-1] - creep) < 1e-2 * creep, (late[-1], creep)
    assert history["capFraction"].to_numpy()[-1] == 1.0
