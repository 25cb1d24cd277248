"""The tensorial mu(I) in flows sheared in two directions at once: DEM channels between flat
side walls and a heap flow over a static zone, their cross-sections against the one mu(I)
of the plane-shear calibration, and granularInterFoam on the same sections.

``granular-validate study dem_tensor run OUT [--jobs 2] [--reduced]`` runs every channel of
the plan (:mod:`granular_validation.dem.tensor_plan`) as a copy of ``tutorials/dem/channel``
under ``OUT/cases`` (a killed study resumes: each case restarts from its latest chunk) and
reduces each to its time-averaged cross-section (``OUT/<name>_section.csv``);
``... analyse OUT`` measures the sections (:mod:`granular_validation.dem.tensor_analysis`),
runs the continuum and writes the tables, figures and ``OUT/dem-tensor.md``.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from pathlib import Path

import pandas as pd

from . import cross_section, runs as dem
from .tensor_analysis import analyse
from .tensor_plan import FULL, REDUCED, ChannelTask, TensorPlan, case_of, section_path


def _run_task(task: ChannelTask, root: str, plan: TensorPlan) -> dict[str, object]:
    """Run and reduce one channel; a failure is reported in its row, not raised, so that
    the other runs and the table are not lost."""
    try:
        return _run_case(task, Path(root), plan)
    except dem.DemError as exc:
        return {"name": task.name, "kind": task.kind, "state": "failed", "error": str(exc),
                **task.overrides}


def _run_case(task: ChannelTask, root: Path, plan: TensorPlan) -> dict[str, object]:
    start = time.monotonic()
    case = case_of(root, task)
    state = dem.run_inclined_plane(case, plan.window, plan.minimum, plan.max_time,
                                   progress=lambda msg: None, resolution=plan.resolution)
    row: dict[str, object] = {"name": task.name, "kind": task.kind, "state": state}
    if state in plan.states:
        sec = dem.channel_section(case, plan.window)
        cross_section.write_section(sec, section_path(root, task))
        mw, mw_err = dem.wall_friction(case, plan.window)
        solid = dem.channel_solid_height(case)
        phi = dem.interior_solid_fraction(sec)
        row.update({"depth": solid / phi, "solid_height": solid, "phi_interior": phi,
                    "mu_wall": mw, "mu_wall_err": mw_err})
    s = dem.incline_series(case)
    row.update({"wall_time": time.monotonic() - start, "cpu_time": dem.loop_time(case),
                "steps": int(s["step"].iloc[-1]), "t_end": float(s["t_star"].iloc[-1]),
                **task.overrides})
    return row


def run(out: Path, plan: TensorPlan, jobs: int = 2,
        progress: Callable[[str], object] = print) -> pd.DataFrame:
    """Run every channel of ``plan``, ``jobs`` serial LIGGGHTS processes at a time;
    ``OUT/runs.csv`` has one row a channel (state, depth, wall friction, cost)."""
    return dem.run_tasks(_run_task, plan.ordered(), out, plan, jobs, progress)


def main(argv: Sequence[str] | None = None) -> int:
    """``run|analyse|all OUT [--jobs N] [--reduced]``: run the study's cases, analyse
    them, or both."""
    return dem.study_main("granular-validate study dem_tensor", FULL, REDUCED, run, analyse, argv)
