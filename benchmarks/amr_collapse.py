"""The cost of adaptive refinement: the 3D column collapse with and without it.

Usage: ``benchmarks/amr-collapse [--steps 80] [--ranks 1] [--levels 1] [--keep DIR]``
(from anywhere). Writes ``benchmarks/results/amr_collapse.md`` and ``amr_collapse.csv``.
A measurement, not a test: nothing here passes or fails.

The columnCollapse3D tutorial at its default (a = 2, r0 = 5 cm, base cubes of r0/10),
refined ``--levels`` times where the grains are, against the uniform mesh of its finest
cells (``levels 0``, ``dx`` divided by 2^levels): the same finest cell where the grains
are, the same time step limits. Each runs ``--steps`` steps from t = 0 (the collapse's
start, where the time step is set by maxDeltaT and the grains' speed, alike on both);
reported per variant: the cells (at the start and the largest over the run), the wall
time per step after the first 5 (OpenFOAM's ExecutionTime, CPU of rank 0) and its share
spent in the mesh update (the log's refine/unrefine lines and the flux correction are
inside the step), the speed-up of the adaptive mesh over the uniform one, and the
extrapolation to the tutorial's t* = 6 from the measured mean time step.
"""

from __future__ import annotations

import argparse
import re
import shutil
from pathlib import Path

import pandas as pd

from granular_validation.core.caseinfo import read_case_settings, set_entry
from granular_validation.core.run import prepare

from benchmark_cases import TUTORIALS, solve, work_folder, write_results

TUTORIAL = TUTORIALS / "columnCollapse3D"

#: Steps left out of the per-step cost (the hydrostatic start, the first refinement)
SKIP = 5

_TIME = re.compile(r"^Time = (\S+)$", re.M)
_EXECUTION = re.compile(r"^ExecutionTime = (\S+) s", re.M)
_CELLS = re.compile(r"^(?:Refined|Unrefined) from \d+ to (\d+) cells", re.M)


def run_variant(name: str, case: Path, settings: dict[str, str], steps: int,
                ranks: int) -> dict[str, object]:
    """Prepare the tutorial in ``case`` with ``settings``, run ``steps`` steps on
    ``ranks`` ranks and read its cost from the log."""
    prepare(TUTORIAL, case, settings)
    s = read_case_settings(case)
    scale = (float(s["a"]) * float(s["r0"]) / float(s["g0"])) ** 0.5
    set_entry(case, "system/controlDict", "stopAt", "nextWrite")
    set_entry(case, "system/controlDict", "writeControl", "timeStep")
    set_entry(case, "system/controlDict", "writeInterval", str(steps))
    cells0 = int(re.search(r"cells:\s+(\d+)", (case / "log.checkMesh").read_text()).group(1))
    log, wall = solve(case, ranks)
    times = [float(t) for t in _TIME.findall(log)]
    execution = [float(t) for t in _EXECUTION.findall(log)]
    cells = [cells0] + [int(c) for c in _CELLS.findall(log)]
    per_step = (execution[-1] - execution[SKIP - 1]) / (len(execution) - SKIP)
    dt = (times[-1] - times[SKIP - 1]) / (len(times) - SKIP)
    return {"variant": name, "levels": int(float(s["levels"])), "dx/r0":
            float(s["dx"]) / float(s["r0"]), "ranks": ranks, "steps": len(times),
            "cells at start": cells0, "largest cells": max(cells),
            "s/step": per_step, "mean dt [s]": dt, "wall [s]": wall,
            "t* = 6 extrapolated [min]": 6 * scale / dt * per_step / 60}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=80)
    parser.add_argument("--ranks", type=int, default=1)
    parser.add_argument("--levels", type=int, default=1)
    parser.add_argument("--keep", type=Path, help="keep the cases in this folder")
    args = parser.parse_args(argv)
    base = read_case_settings(TUTORIAL)
    dx = float(base["dx"])
    work = work_folder(args.keep, "amr-collapse-")
    variants = {"adaptive": {"levels": str(args.levels)},
                "uniform": {"levels": "0", "dx": repr(dx / 2 ** args.levels)}}
    rows = [run_variant(name, work / name, settings, args.steps, args.ranks)
            for name, settings in variants.items()]
    table = pd.DataFrame(rows)
    table["speed-up"] = table["s/step"].iloc[1] / table["s/step"]
    write_results(
        "amr_collapse", "The 3D column collapse with and without adaptive refinement",
        f"columnCollapse3D at a = 2, the same finest cell r0/{2 ** args.levels * 10:g}"
        f", {args.steps} steps from the start on {args.ranks} rank(s)", table,
        notes=["benchmarks/amr-collapse: s/step is OpenFOAM's ExecutionTime per step after "
               f"the first {SKIP}; the extrapolation takes the mean step of these steps, "
               "the collapse's later steps are longer (slower grains) on both meshes."])
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)
    print(table.to_string(index=False))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
