"""The time step: which cells set it, and the granular Courant limit.

granularInterFoam's granularCourant writes, every step, the largest Courant number of the
grains, the interface and the ambient fluid, and which of them set the next step
(postProcessing/granularDiagnostics/<t>/courant.dat, and the log). ``courantCells
granular`` (constant/granularProperties) holds the grains and the interface to maxCo and
the ambient fluid to maxAmbientCo. The suite's column collapse (a = 1) is run both ways;
the coarse chute with a large maxAmbientCo and two or the tutorial's four pressure
correctors.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from conftest import COARSE_CHUTE_MESH, TUTORIALS, run
from granular_validation.cases import collapse
from granular_validation.core.caseinfo import read_case_settings, set_entry
from granular_validation.core.run import prepare

KINDS = ("grains", "interface", "ambient")

#: The suite's collapse, to t* = 1: the column falls and spreads, the air over it moves.
#: maxCo 0.1: on its coarse cells the Courant limit then sets the steps, not maxDeltaT
SETTINGS = {**collapse.SMALL_SETTINGS, "endTime": "1", "writeInterval": "1",
            "profileInterval": "0.25", "maxCo": "0.1"}

MAX_AMBIENT_CO = 2.0


def read_courant(case: Path) -> pd.DataFrame:
    """courant.dat of the run (one row a step)."""
    path = case / "postProcessing" / "granularDiagnostics" / "0" / "courant.dat"
    header = [line for line in path.read_text().splitlines() if line.startswith("# Time")][0]
    names = header[1:].split()
    return pd.read_csv(path, sep="\t", comment="#", header=None, names=names)


#: The coarse mesh of tests/cases/test_chute.py for 2 s: the layer drains and refills the chute
#: and roll waves reach the outlet (averages, unused here, from 0.5 s: within the run)
CHUTE_SETTINGS = {**COARSE_CHUTE_MESH, "endTime": "2", "averageStart": "0.5",
                  "writeInterval": "2"}

#: The air's bound in the chute runs: large enough that the air, not its bound, shows
#: how fast it moves
CHUTE_AMBIENT_CO = 8.0


def _set_courant_cells(case: Path, courant_cells: str, max_ambient_co: float) -> None:
    properties = case / "constant" / "granularProperties"
    text = re.sub(r"^courantCells\s+\w+;\s*$", "", properties.read_text(), flags=re.M)
    text = re.sub(r"^maxAmbientCo\s+[^;]+;\s*$", "", text, flags=re.M)
    properties.write_text(text + f"\ncourantCells {courant_cells};\n"
                          f"maxAmbientCo {max_ambient_co:g};\n")


def _run(root: Path, name: str, courant_cells: str) -> Path:
    case = prepare(TUTORIALS / "columnCollapse", root / name, SETTINGS)
    _set_courant_cells(case, courant_cells, MAX_AMBIENT_CO)
    run(["granularInterFoam"], cwd=case)
    return case


@pytest.fixture(scope="module")
def runs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    root = tmp_path_factory.mktemp("timeStep")
    return {cells: _run(root, cells, cells) for cells in ("all", "granular")}


def _max_co(case: Path) -> float:
    return float(read_case_settings(case)["maxCo"])


@pytest.mark.needs_build
def test_the_log_and_courant_dat_name_the_cells_that_set_the_step(runs) -> None:
    """courantCells all (interFoam's rule): each step's largest Courant number over the
    three kinds of cells is interFoam's 'Courant Number max' on the log, the kind named as
    setting the step holds that largest number and the step asked for is exactly maxCo/Co
    times the last one, and where the rise was damped ('growth') it is 1 + 0.1 maxCo/Co or
    1.2 times the last, below what the limit allows."""
    case = runs["all"]
    table = read_courant(case)
    max_co = _max_co(case)
    co = table[[f"{k}Co" for k in KINDS]].to_numpy()
    log = (case / "log.granularInterFoam").read_text()
    logged = [float(x) for x in re.findall(r"^Courant Number mean: \S+ max: (\S+)$", log, re.M)]
    # The first line is setInitialDeltaT's, before the time loop
    np.testing.assert_allclose(co.max(axis=1), logged[1:len(table) + 1], rtol=1e-9, atol=1e-15)

    set_by_cells = table["limitedBy"].isin(KINDS).to_numpy()
    growth = (table["limitedBy"] == "growth").to_numpy()
    assert set_by_cells.sum() > 0.5 * len(table), table["limitedBy"].value_counts()
    limiting = np.array([KINDS.index(k) if k in KINDS else -1 for k in table["limitedBy"]])
    rows = np.flatnonzero(set_by_cells)
    assert (co[rows, limiting[rows]] == co[rows].max(axis=1)).all()

    # A kind of cells set the step: the step is maxCo/Co times the last, shrinking or not
    ratio = (table["requestedDeltaT"] / table["deltaT"]).to_numpy()
    allowed = max_co / (co.max(axis=1) + 1e-300)
    assert (ratio[rows] < 1).any()
    np.testing.assert_allclose(ratio[rows], allowed[rows], rtol=1e-9)
    # The damped rise: 1 + 0.1 maxCo/Co or 1.2, less than the limit allows
    assert growth.any()
    np.testing.assert_allclose(ratio[growth], np.minimum(1 + 0.1 * allowed[growth], 1.2),
                               rtol=1e-9)
    assert (ratio[growth] < allowed[growth]).all()


@pytest.mark.needs_build
def test_granular_courant_limit_keeps_the_answers(runs) -> None:
    """courantCells granular: the air, which set a fifth of the steps with every cell held to
    maxCo, sets none and runs above maxCo; the grains and the interface stay within 30 % of
    maxCo (measured 27 %: a step's Courant number overshoots the limit set from the last
    step's velocities where air cells, which ran faster, join the interface, and by the
    factor write times stretch a step beyond the one asked, OpenFOAM's adjustableRunTime),
    far below maxAmbientCo = 20 maxCo; fewer steps; the
    collapse's front and height at t* = 1 within 1 % of that run's, the granular volume
    kept to 1e-8."""
    granular, every = read_courant(runs["granular"]), read_courant(runs["all"])
    max_co = _max_co(runs["granular"])
    assert (every["limitedBy"] == "ambient").mean() > 0.2, every["limitedBy"].value_counts()
    assert not (granular["limitedBy"] == "ambient").any()
    assert granular["ambientCo"].max() > max_co
    assert granular["ambientCo"].max() < MAX_AMBIENT_CO
    stretched = (granular["nextDeltaT"] / granular["requestedDeltaT"]).shift(1).fillna(1.0)
    co = granular[["grainsCo", "interfaceCo"]].max(axis=1)
    assert (co <= 1.3 * max_co * stretched.clip(lower=1.0)).all(), \
        granular.loc[co > 1.3 * max_co, ["Time", "grainsCo", "interfaceCo"]]
    assert len(granular) < len(every), (len(granular), len(every))

    results = {name: collapse.evaluate(collapse.read_run(case)) for name, case in runs.items()}
    assert results["granular"].runout == pytest.approx(results["all"].runout, rel=0.01)
    assert results["granular"].height == pytest.approx(results["all"].height, rel=0.01)
    assert results["granular"].volume_change < 1e-8


def _chute_run(root: Path, n_correctors: int | None) -> pd.DataFrame:
    """courant.dat of the coarse chute with courantCells granular and maxAmbientCo 8, with
    ``n_correctors`` pressure correctors (None: the tutorial's)."""
    case = prepare(TUTORIALS / "holyoakeChute38",
                   root / f"chute-{n_correctors or 'tutorial'}", CHUTE_SETTINGS)
    _set_courant_cells(case, "granular", CHUTE_AMBIENT_CO)
    if n_correctors is not None:
        set_entry(case, "system/fvSolution", "PIMPLE.nCorrectors", str(n_correctors))
    run(["granularInterFoam"], cwd=case)
    return read_courant(case)


@pytest.mark.needs_build
def test_chute_air_stays_bounded_with_enough_pressure_correctors(tmp_path: Path) -> None:
    """The air over a chute's surface, allowed a Courant number of 8 (courantCells
    granular), is dragged by the surface: with the tutorial's four pressure correctors its
    largest Courant number stays near the grains' (median ratio over the steps from 0.5 s
    below 3; measured 2.1), never reaches its bound (largest 3.3) and so sets no step.
    With two, the pressure-velocity coupling of a phase 1560 times lighter than the grains
    does not converge at such Courant numbers and the air runs away with the step: the
    median ratio exceeds 6 (measured 11.8), the air's Courant number passes its bound
    (it reached 2e4) and the air sets more than 20 steps (134 of 964, against 442 steps
    in all with four correctors; one run each; with the schemes corrected 2.0 and 10.8,
    the air reaching 394 and setting 91 of 776 steps: the two-corrector run is near a
    blow-up). The ratio of the same step's two Courant numbers is a ratio of velocities
    over cell sizes, free of the step itself."""
    tutorial_correctors = _chute_run(tmp_path, None)
    two_correctors = _chute_run(tmp_path, 2)
    ratios = {}
    for name, table in (("tutorial", tutorial_correctors), ("two", two_correctors)):
        flowing = table[table["Time"] >= 0.5]
        assert len(flowing) > 100, len(flowing)
        ratios[name] = float((flowing["ambientCo"] / flowing["grainsCo"]).median())
    assert ratios["tutorial"] < 3, ratios
    assert tutorial_correctors["ambientCo"].max() < CHUTE_AMBIENT_CO
    assert not (tutorial_correctors["limitedBy"] == "ambient").any()
    assert ratios["two"] > 6, ratios
    assert two_correctors["ambientCo"].max() > CHUTE_AMBIENT_CO
    assert (two_correctors["limitedBy"] == "ambient").sum() > 20
