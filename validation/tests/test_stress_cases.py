"""Stress cases at maxCo 0.5: a tall column released suddenly, a slope changed abruptly."""

from __future__ import annotations

import math

import numpy as np

from conftest import run, set_entry
from granular_validation import foamio, inclined_plane
from granular_validation.caseinfo import read_case_settings


def test_tall_column_collapse(tutorial) -> None:
    """A column of aspect ratio 6 (6 cm × 1 cm, 2 mm cells) released at once, maxCo 0.5:
    no blow-up, the granular volume kept, α within MULES's bounds, speeds below free
    fall from the column's top, and a deposit at rest whose run-out is that of
    Lajeunesse et al. (2005) within the 30 % this local model overshoots it by.

    Measured (632 steps, 9 s): volume drift 2.2e-8; α in [-4e-24, 1 + 8e-11] (with
    nLimiterIter 3, -3.7e-4); max |U| 0.66 m/s against free fall 1.08; 1.9 mm/s at
    0.6 s; run-out 7.7 against Lajeunesse's 1.9 a^(2/3) = 6.3.
    """
    w0, a = 0.01, 6
    case = tutorial("columnCollapse", a=a, boxLength=16, boxHeight=1.5, nx=80, nz=45,
                    maxCo=0.5, maxDeltaT=1e-3, endTime=0.6, writeInterval=0.6)
    proc = run(["granularInterFoam"], cwd=case)
    history = foamio.read_time_series(case, "granularDiagnostics", "granularDiagnostics.dat")
    volume = history["volume"].to_numpy()
    assert np.max(np.abs(volume / volume[0] - 1)) < 1e-7, np.max(np.abs(volume / volume[0] - 1))
    low, high = foamio.alpha_extremes(proc.stdout)
    assert low > -1e-6 and high < 1 + 1e-6, (low, high)
    free_fall = math.sqrt(2 * 9.81 * a * w0)
    assert 0.3 * free_fall < history["maxMagU"].max() < free_fall, history["maxMagU"].max()
    assert history["maxMagU"].to_numpy()[-1] < 0.005 * free_fall         # at rest
    # Run-out: the farthest bottom cell holding at least a cell's worth of grains
    run(["postProcess", "-func", "writeCellCentres", "-time", "0.6"], cwd=case)
    C = foamio.read_internal_field(case / "0.6" / "C")
    alpha = foamio.read_internal_field(case / "0.6" / "alpha.grains")
    bottom = C[:, 2] < C[:, 2].min() + 1e-9
    x_front = C[bottom & (alpha > 0.5), 0].max()
    run_out = (x_front - w0) / w0
    lajeunesse = 1.9 * a ** (2 / 3)
    assert 0.8 * lajeunesse < run_out < 1.5 * lajeunesse, run_out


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
