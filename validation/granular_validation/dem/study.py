"""The DEM calibration study: plane shear over a range of I, inclined planes over the
flowing range and layers that stop at one angle, on both cores; then the fits of mu(I)
and phi(I), and the continuum predictions of the inclined planes (``analyse``).

``granular-validate study dem run OUT [--jobs 2] [--reduced]`` runs every
case as a copy of ``tutorials/dem/<case>`` under ``OUT/cases`` (a killed study resumes:
each case restarts from its latest chunk, finished cases are only reduced again);
``granular-validate study dem analyse OUT`` fits, predicts and plots
(``OUT/*.csv``, ``OUT/*.png|pdf``).  ``--reduced`` is the test suite's version: a few
hundred grains, short runs, every step of the pipeline (the plans:
:mod:`granular_validation.dem.plan`).
"""

from __future__ import annotations

import time
from pathlib import Path
from collections.abc import Callable, Sequence

import pandas as pd

from . import runs as dem
from .analysis import analyse
from .plan import FULL, REDUCED, StudyPlan, Task


def _run_task(task: Task, root: str, plan: StudyPlan) -> dict[str, object]:
    """Run one case; a failure is reported in its row, not raised, so that the other
    cases and the table are not lost."""
    try:
        return _run_case(task, root, plan)
    except dem.DemError as exc:
        return {"name": task.name, "kind": task.kind, "state": "failed", "error": str(exc),
                **task.overrides}


def _run_case(task: Task, root: str, plan: StudyPlan) -> dict[str, object]:
    start = time.monotonic()
    template = dem.DEM_TUTORIALS / ("planeShear" if task.kind == "shear" else "inclinedPlane")
    path = dem.copy_case(template, Path(root) / "cases" / task.name)
    case = dem.DemCase(path, task.overrides)
    quiet = lambda msg: None  # noqa: E731
    if task.kind == "shear":
        window = plan.shear_window_of(float(task.overrides["I"]))
        steady, strain = dem.run_plane_shear(case, window, max(plan.shear_minimum, window),
                                             max(plan.shear_max, 4 * window), progress=quiet)
        state = "steady" if steady else "unsteady"
        result: dict[str, object] = {"strain": strain}
    else:
        state = dem.run_inclined_plane(case, plan.incline_window, plan.incline_minimum,
                                       plan.incline_max, progress=quiet,
                                       resolution=plan.incline_resolution)
        result = {}
    s = dem.read_series(case)
    return {"name": task.name, "kind": task.kind, "state": state,
            "wall_time": time.monotonic() - start, "cpu_time": dem.loop_time(case),
            "steps": int(s["step"].iloc[-1]),
            **task.overrides, **result}


def run(out: Path, plan: StudyPlan, jobs: int = 2,
        progress: Callable[[str], object] = print) -> pd.DataFrame:
    """Run every case of ``plan`` with ``jobs`` serial LIGGGHTS processes at a time."""
    return dem.run_tasks(_run_task, plan.tasks(), out, plan, jobs, progress)


def main(argv: Sequence[str] | None = None) -> int:
    """``run|analyse|all OUT [--jobs N] [--reduced]``: run the study's cases, analyse
    them, or both."""
    return dem.study_main("granular-validate study dem", FULL, REDUCED, run, analyse, argv)
