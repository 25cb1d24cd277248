"""The 3D Coulomb wall condition (coulombWallFriction) on a plug between two side walls.

A granular layer of depth H on a frictionless (slip) bed, periodic along a slope of
15° (below atan(mus), so the grains do not yield inside), between two walls W = H
apart with wall friction muW: the walls hold it above muW* = W tan(theta)/H = 0.268,
below it the mean velocity accelerates at g (rho'/rho)(sin(theta) - muW cos(theta) H/W)
(heap.coulomb_plug_acceleration). Mesh 1 x 8 x (8 + 2 air), SIMPLEC, two outer
correctors (the slip fraction is lagged), 60 steps of 5 ms.
"""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import numpy as np
import pytest

from conftest import TEST_CASES, copy_case, run, set_entry
from granular_validation.core import foamio
from granular_validation.core.caseinfo import read_case_settings
from granular_validation.physics import heap

pytestmark = pytest.mark.needs_build


def _plug(tmp_path: Path, **settings: str) -> Path:
    case = copy_case(TEST_CASES / "coulombPlug", tmp_path / "coulombPlug")
    for key, value in settings.items():
        set_entry(case, "system/caseSettings", key, value)
    run(["blockMesh"], cwd=case)
    run(["setFields"], cwd=case)
    return case


def _mean_velocity(case: Path) -> tuple[np.ndarray, np.ndarray]:
    history = foamio.read_time_series(case, "grainsMeanU", "volFieldValue.dat")
    columns = [c for c in history.columns if c != "Time"]
    return history["Time"].to_numpy(), history[columns].to_numpy()


def _acceleration(case: Path) -> tuple[float, float]:
    s = read_case_settings(case)
    exact = heap.coulomb_plug_acceleration(
        theta=math.radians(float(s["theta"])), H=float(s["H"]), W=float(s["W"]),
        muw=float(s["muW"]), rho_s=float(s["rhoS"]), phi=float(s["phi"]), g=float(s["g0"]),
        rho_ambient=float(s["rhoAir"]))
    t, u = _mean_velocity(case)
    fit = t >= 0.1
    return float(np.polyfit(t[fit], u[fit, 0], 1)[0]), exact


@pytest.mark.parametrize("muw,tolerance", [("0", 2e-3), ("0.1", 2e-3), ("0.2", 1e-2)])
def test_sliding_plug_accelerates_as_the_momentum_balance_says(tmp_path: Path, muw: str,
                                                               tolerance: float) -> None:
    """Mean acceleration within 2e-3 of the formula (measured 1.6e-4 at muW = 0, 4.1e-4
    at 0.1: the floor is the air dragged along, 1.7e-4 of the mass), 1e-2 at 0.2, nearer
    the critical 0.268 (measured 6.5e-3: the slip fraction lags the velocity by one outer
    corrector, an error of order a dt/U); no spurious cross-flow."""
    case = _plug(tmp_path, muW=muw)
    run(["granularInterFoam"], cwd=case)
    a, exact = _acceleration(case)
    assert exact > 0
    assert abs(a / exact - 1) < tolerance, (a, exact)
    _, u = _mean_velocity(case)
    assert np.abs(u[:, 1:]).max() < 1e-8 * np.abs(u[:, 0]).max()


def test_plug_sticks_above_the_critical_wall_friction(tmp_path: Path) -> None:
    """muW = 0.3 > muW* = 0.268 (and < mus, so the wall, not the grains, gives way):
    only the viscosity cap's creep is left, while muW = 0.25 < muW* slides at 0.17 m/s2
    (reaching 5 cm/s in 0.3 s)."""
    case = _plug(tmp_path, muW="0.3")
    s = read_case_settings(case)
    assert float(s["muW"]) > heap.coulomb_plug_critical_friction(
        float(s["W"]), float(s["H"]), math.radians(float(s["theta"])))
    run(["granularInterFoam"], cwd=case)
    t, u = _mean_velocity(case)
    assert np.abs(u[:, 0]).max() < 2e-4, np.abs(u[:, 0]).max()
    diagnostics = foamio.read_time_series(case, "granularDiagnostics", "granularDiagnostics.dat")
    assert diagnostics["maxMagU"].to_numpy()[-1] < 1e-3


@pytest.mark.parametrize("entry,value", [("muW", "-0.1"), ("muW", "none"), ("muW", None)])
def test_bad_wall_friction_stops_before_first_step(tmp_path: Path, entry: str,
                                                   value: str | None) -> None:
    case = _plug(tmp_path)
    key = f"boundaryField.sideWalls.{entry}"
    if value is None:
        run(["foamDictionary", "-entry", key, "-remove", "0/U"], cwd=case)
    else:
        set_entry(case, "0/U", key, value)
    proc = run(["granularInterFoam"], cwd=case, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "FOAM FATAL IO ERROR" in out and "muW" in out and "0/U" in out, out[-1500:]
    assert "Starting time loop" not in out
