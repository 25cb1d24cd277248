"""The one way the harness prepares, runs and varies a case: copies of a tutorial with
changed caseSettings, run through PyFoam, in parallel.

The building block of the parameter studies (:mod:`granular_validation.studies`), the DEM
analysis' continuum runs and the benchmarks: each variant is a fresh copy of the tutorial
(never the tracked folder), meshed and initialised (:func:`prepare`), and run with
PyFoam's BasicRunner (:func:`run_solver`, which also continues a run: the tutorials start
from their latest time); a failed solver run raises with its log.
"""

from __future__ import annotations

import math
import shutil
import subprocess
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

from .caseinfo import read_case_settings, set_entry
from .foamio import FoamOutputError

#: What a copy of a case leaves out: the outputs of runs made in the source folder
RUN_OUTPUTS = shutil.ignore_patterns("0", "[1-9]*", "0.[0-9]*", "processor*", "postProcessing",
                                     "log.*", "validation", "images", "polyMesh", "*.msh", "*.foam")


@dataclass(frozen=True)
class Variant:
    """One run: a name and the caseSettings entries it changes."""

    name: str
    settings: dict[str, str] = field(default_factory=dict)


def prepare(tutorial: Path, case: Path, settings: dict[str, str]) -> Path:
    """Copy ``tutorial`` to ``case`` (which must not exist), set entries, mesh, initialise."""
    if case.exists():
        raise FileExistsError(f"{case} exists: studies never overwrite a case")
    shutil.copytree(tutorial, case, ignore=RUN_OUTPUTS)
    if (case / "0.orig").is_dir():
        shutil.copytree(case / "0.orig", case / "0")
    for key, value in settings.items():
        set_entry(case, "system/caseSettings", key, value)
    # A case meshed otherwise than by blockMesh (gmsh) has its own Allmesh script
    mesher = ["./Allmesh"] if (case / "Allmesh").is_file() else ["blockMesh"]
    for app in (mesher, ["setFields"]):
        if app == ["setFields"] and not (case / "system" / "setFieldsDict").is_file():
            continue
        with open(case / f"log.{Path(app[0]).name}", "w") as log:
            subprocess.run(app, cwd=case, check=True, stdout=log, stderr=subprocess.STDOUT)
    return case


def run_solver(case: Path, solver: str = "granularInterFoam") -> Path:
    """Run ``solver`` in ``case`` with PyFoam's BasicRunner; raise if it failed.

    A case run before continues from its latest time (the tutorials' controlDicts start
    from ``latestTime``), its log written beside the earlier ones (PyFoam's
    ``log.<solver>.logfile.restartNN``). A run that did not reach OpenFOAM's closing
    ``End`` failed too: PyFoam reports an executable that could not start (being
    relinked, say) as a run without error."""
    from PyFoam.Execution.BasicRunner import BasicRunner

    runner = BasicRunner(argv=[solver, "-case", str(case)], silent=True, logname=f"log.{solver}",
                         echoCommandLine=False)
    runner.start()
    log = Path(runner.logFile)
    text = log.read_text() if log.is_file() else ""
    if not runner.runOK() or runner.fatalError or "\nEnd" not in text:
        raise FoamOutputError(f"{solver} failed in {case}:\n{text[-2000:]}")
    return case


def _run_one(args: tuple[Path, Path, Variant, str]) -> Path:
    """Prepare and run one variant (a worker of :func:`run_variants`)."""
    tutorial, root, variant, solver = args
    return run_solver(prepare(tutorial, root / variant.name, variant.settings), solver)


def run_variants(tutorial: Path, root: Path, variants: list[Variant], processes: int = 2,
                 solver: str = "granularInterFoam") -> list[Path]:
    """Run every variant in ``root/<name>`` on ``processes`` cores; cases in variant order."""
    root.mkdir(parents=True, exist_ok=True)
    # PyFoam makes its log folder (~/.pyFoam/log) at its first run without exist_ok:
    # two workers starting together on a machine where it is absent race, and one fails
    # with FileExistsError. Made here, once, before the workers start
    from PyFoam.Infrastructure.Hardcoded import assertDirectory, logDirectory

    assertDirectory(logDirectory())
    with ProcessPoolExecutor(max_workers=processes) as pool:
        return list(pool.map(_run_one, [(tutorial, root, v, solver) for v in variants]))


def study_cases(tutorial: Path, out: Path, variants: list[Variant], processes: int,
                resummarise: bool = False) -> tuple[list[Path], float | None]:
    """A study's cases and its wall time [s]: ``variants`` run in ``out``
    (:func:`run_variants`), or with ``resummarise`` the cases an earlier study left
    there, not run again (wall time None)."""
    if resummarise:
        return sorted(p for p in out.iterdir() if (p / "system" / "caseSettings").is_file()), None
    start = time.monotonic()
    cases = run_variants(tutorial, out, variants, processes=processes)
    return cases, time.monotonic() - start


def reusable(case: Path, variant: Variant, application: str = "granularInterFoam") -> bool:
    """Whether a case an earlier study left at ``case`` ran to its end with the settings of
    ``variant`` (each equal as text or as a number to 1e-9); a case that did not is
    removed, to be run again."""
    if not case.exists():
        return False
    log = case / f"log.{application}.logfile"
    try:
        s = read_case_settings(case)
        same = all(str(s[k]) == v or _close(s[k], v) for k, v in variant.settings.items())
    except (OSError, KeyError, ValueError):
        same = False
    if same and log.is_file() and "\nEnd" in log.read_text(errors="replace"):
        return True
    shutil.rmtree(case)
    return False


def _close(a: object, b: str) -> bool:
    try:
        return math.isclose(float(a), float(b), rel_tol=1e-9)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        return False


def run_missing(tutorial: Path, root: Path, variants: list[Variant], processes: int = 2) -> None:
    """Run the variants that have no reusable case under ``root`` (:func:`reusable`)."""
    todo = [v for v in variants if not reusable(root / v.name, v)]
    if todo:
        run_variants(tutorial, root, todo, processes)

