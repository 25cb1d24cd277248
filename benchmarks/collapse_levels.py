"""The planar column collapse on a uniform mesh and on a two-level one.

Usage: ``benchmarks/collapse-levels [--end 6] [--ranks 2] [--keep DIR]`` (from anywhere).
Writes ``benchmarks/results/collapse_levels.md`` and ``collapse_levels.csv``. A
measurement, not a test: nothing here passes or fails.

The columnCollapse tutorial at its default (a = 6.26, cells of 0.7 d, 87 668 cells)
against the same case on cells twice as large refined once, by OpenFOAM's ``refineMesh``
(2D: each quadrilateral into four, the coarse neighbours' faces split), where the grains
go: x < :data:`FINE_LENGTH` L0 at every height and z < :data:`FINE_HEIGHT` L0 at every x
(the region the tutorial's grains fill at some time, with a margin). The finest cells,
and so the time step, are the tutorial's; the two-level mesh has fewer cells in the air
over the deposit. Both run to t* = ``--end`` on ``--ranks`` ranks; reported per mesh: the
cells, the steps, the solver's wall time, and the deposit (L_inf/L0, H_inf/L0 of
:mod:`granular_validation.cases.collapse`). The issue it answers compared the tutorial
with Gerris's adaptive quadtree (123 s on one core against the tutorial's 398 s on two,
the same machine minutes apart): v1912's dynamicRefineFvMesh refines in 3D only, so a
static two-level mesh is what OpenFOAM offers the planar case.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
from pathlib import Path

import pandas as pd

from granular_validation.cases import collapse
from granular_validation.core.caseinfo import read_case_settings
from granular_validation.core.run import prepare

from benchmark_cases import TUTORIALS, solve, work_folder, write_results

TUTORIAL = TUTORIALS / "columnCollapse"

#: The fine region of the two-level mesh, in L0: every height below x = FINE_LENGTH, and
#: every x below z = FINE_HEIGHT
FINE_LENGTH = 5.0
FINE_HEIGHT = 3.0

_TIME = re.compile(r"^Time = (\S+)$", re.M)
_CELLS = re.compile(r"^\s*cells:\s+(\d+)", re.M)

_HEADER = "FoamFile { version 2.0; format ascii; class dictionary; object %s; }\n"


def two_level(case: Path, L0: float) -> None:
    """Refine the coarse mesh of ``case`` once in the fine region, then set the column
    again on the refined mesh (the 0 fields of the coarse one are replaced)."""
    (case / "system" / "topoSetDict").write_text(
        _HEADER % "topoSetDict" + "actions\n(\n"
        f"    {{ name fine; type cellSet; action new; source boxToCell; "
        f"box (-1 -1 -1) ({FINE_LENGTH * L0!r} 1e3 1e3); }}\n"
        f"    {{ name fine; type cellSet; action add; source boxToCell; "
        f"box (-1 -1 -1) (1e3 1e3 {FINE_HEIGHT * L0!r}); }}\n);\n")
    (case / "system" / "refineMeshDict").write_text(
        _HEADER % "refineMeshDict" + "set fine;\ncoordinateSystem global;\n"
        "globalCoeffs { tan1 (1 0 0); tan2 (0 0 1); }\ndirections (tan1 tan2);\n"
        "useHexTopology yes;\ngeometricCut no;\nwriteMesh no;\n")
    for app in (["topoSet"], ["refineMesh", "-dict", "system/refineMeshDict", "-overwrite"],
                ["checkMesh"]):
        with open(case / f"log.{app[0]}", "w") as log:
            subprocess.run(app, cwd=case, check=True, stdout=log, stderr=subprocess.STDOUT)
    shutil.rmtree(case / "0")
    shutil.copytree(case / "0.orig", case / "0")
    with open(case / "log.setFields", "w") as log:
        subprocess.run(["setFields"], cwd=case, check=True, stdout=log,
                       stderr=subprocess.STDOUT)


def run_variant(name: str, case: Path, end: float, ranks: int) -> dict[str, object]:
    """Prepare ``case`` (the tutorial, or its two-level mesh), run it to t* = ``end`` on
    ``ranks`` ranks, and read its cost and deposit."""
    dx = float(read_case_settings(TUTORIAL)["dx"])
    settings = {"endTime": f"{end:g}"}
    if name == "two-level":
        settings["dx"] = repr(2 * dx)
    prepare(TUTORIAL, case, settings)
    s = read_case_settings(case)
    if name == "two-level":
        two_level(case, float(s["L0"]))
    else:
        with open(case / "log.checkMesh", "w") as log:
            subprocess.run(["checkMesh"], cwd=case, check=True, stdout=log,
                           stderr=subprocess.STDOUT)
    cells = int(_CELLS.findall((case / "log.checkMesh").read_text())[0])
    log, wall = solve(case, ranks)
    (case / "log.granularInterFoam").write_text(log)
    if ranks > 1:
        subprocess.run(["reconstructPar", "-latestTime"], cwd=case, check=True,
                       capture_output=True)
    result = collapse.evaluate(collapse.read_run(case))
    return {"mesh": name, "cells": cells, "ranks": ranks, "t* end": result.end,
            "steps": len(_TIME.findall(log)), "solver wall [s]": wall,
            "L_inf/L0": result.runout, "H_inf/L0": result.height,
            "volume change": result.volume_change}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--end", type=float, default=6.0, help="t* of the end (default 6)")
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--keep", type=Path, help="keep the cases in this folder")
    args = parser.parse_args(argv)
    os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    work = work_folder(args.keep, "collapse-levels-")
    rows = [run_variant(name, work / name, args.end, args.ranks)
            for name in ("uniform", "two-level")]
    table = pd.DataFrame(rows)
    table["speed-up"] = table["solver wall [s]"].iloc[0] / table["solver wall [s]"]
    table["deposit change"] = table["L_inf/L0"] / table["L_inf/L0"].iloc[0] - 1
    write_results(
        "collapse_levels", "The planar column collapse on a uniform and on a two-level mesh",
        f"columnCollapse (a = 6.26, finest cells 0.7 d) to t* = {args.end:g} on "
        f"{args.ranks} rank(s)", table,
        notes=["benchmarks/collapse-levels: the two-level mesh is the tutorial's box on "
               f"cells of 1.4 d refined once (refineMesh) where x < {FINE_LENGTH:g} L0 or "
               f"z < {FINE_HEIGHT:g} L0; solver wall is the solver's run, meshing and "
               "decomposition left out.",
               "Gerris's adaptive quadtree took 123 s on one core for the tutorial's "
               "a = 6.26 collapse to t* = 6 on the day the tutorial took 398 s on two "
               "ranks (cells of 0.68 d): a target of 1.5 times Gerris's wall time."])
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)
    print(table.to_string(index=False))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
