"""Stress case at maxCo 0.5: a slope changed abruptly (the tall column released at once is
test_collapse's, and the tutorial's a = 6.26 collapse)."""

from __future__ import annotations

import math

import numpy as np

from conftest import run, set_entry
from granular_validation.cases import inclined_plane
from granular_validation.core import foamio
from granular_validation.core.caseinfo import read_case_settings


def test_abrupt_slope_changes(tutorial) -> None:
    """The steady layer at 25° tilted at once to 28° (restart with the new angle) reaches
    the new Bagnold profile, 2.8 times faster; dropped at once to 19°, below atan μs =
    20.9°, it stops and creeps at the cap's Newtonian rate. maxCo 0.5, no blow-up.

    Measured: at 28° L2 2.1e-4 (1.6e-4 at 25°), u(h) 1.134 m/s against 1.137; at 19° the
    creep is within 4e-6 of the formula.
    """
    case = tutorial("inclinedPlane", endTime=8, writeInterval=8)
    run(["granularInterFoam"], cwd=case)
    set_entry(case, "system/caseSettings", "theta", "28")
    set_entry(case, "system/caseSettings", "endTime", "32")
    set_entry(case, "system/caseSettings", "writeInterval", "24")
    run(["granularInterFoam"], cwd=case)
    steep, _ = inclined_plane.evaluate(case, "32")
    assert steep.u_l2 < 2e-3, steep
    assert steep.u_surface > 2.5 * inclined_plane.evaluate(case, "8")[0].u_surface

    set_entry(case, "system/caseSettings", "theta", "19")
    set_entry(case, "system/caseSettings", "endTime", "40")
    run(["granularInterFoam"], cwd=case)
    creep = inclined_plane.cap_creep(read_case_settings(case))   # at 19°
    history = foamio.read_time_series(case, "granularDiagnostics", "granularDiagnostics.dat")
    late = history["maxMagU"].to_numpy()
    assert abs(late[-1] - creep) < 1e-4 * creep, (late[-1], creep)
    assert late[-1] < 0.05 * steep.u_surface
