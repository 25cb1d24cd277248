"""Reliability report: ``granular-validate report [OPTIONS] [OUT]``.

Runs the reliability tests of the suite (every bad input, restart, 2-rank equivalence,
hydrostatic start, the solver smoke case) with pytest, reads their outcomes and
durations from pytest's junit XML and writes ``OUT`` (default
``validation/RELIABILITY.md``): the machine, a table of every bad input tried (file,
keyword, change, result), the tolerance each other test asserts and what it measured
(from the test's docstring, so no figure is copied here), and the durations. Then (unless
``--no-tutorials``) every tutorial's ``Allrun`` on its default settings, each in a scratch
copy: whether it reached its endTime, its wall time and the last line it printed.
Then (unless ``--no-mutations``) the seeded mutation test of the tutorials
(:mod:`granular_validation.qa.mutation`, ``--mutations N`` runs, default 300, ``--seed S``):
its counts (refused, ran, crashed, unclear) per tutorial and per file, and every crashed
or unclear run with its message. Then (unless ``--no-faults``) the seeded fault injection
of restarts (:mod:`granular_validation.qa.faults`, ``--kills N`` kills that land, default
120, ``--fault-seed S``): kills tried, landed, resumed, trials identical to the
uninterrupted run, per configuration and per kind, and every failure with its seed. The
report is written even when a test fails; the exit status is then 1, as it is when a
tutorial stops early, a mutation run crashes or is unclear, or a resume fails.
"""

from __future__ import annotations

import ast
import math
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile
import argparse
import time
import xml.etree.ElementTree as ET
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from ..core import paths, report
from . import faults, mutation

VALIDATION_DIR = paths.VALIDATION_DIR
DEFAULT_OUTPUT = VALIDATION_DIR / "RELIABILITY.md"

#: The tests run, relative to ``validation/`` (of the Coulomb wall only its bad input,
#: of the chute its restart and its balances)
TESTS = (
    "tests/library/test_bad_input.py",
    "tests/library/test_coulomb_wall.py::test_bad_wall_friction_stops_before_first_step",
    "tests/library/test_reliability.py",
    "tests/library/test_solver_smoke.py",
    "tests/library/test_stress_cases.py",
    "tests/cases/test_chute.py::test_chute_restart_continues_run_and_averages",
    "tests/cases/test_chute.py::test_coarse_chute_balances_mass_and_momentum",
    "tests/library/test_faults.py",
)

#: Command that regenerates the report, from the repository root
COMMAND = "scripts/reliability-report"

FAILED = ("FAIL", "ERROR")

#: Column of the tolerance table
ASSERTS = "asserts (tolerance, measured value: the test's docstring)"


@dataclass(frozen=True)
class CaseResult:
    """One ``testcase`` of a junit XML report."""

    module: str          #: test module, e.g. ``test_bad_input`` (empty for collection errors)
    function: str        #: test function
    param: str | None    #: parametrize id, None when the test is not parametrized
    outcome: str         #: ``pass``, ``FAIL``, ``ERROR`` or ``skip``
    duration: float      #: setup, call and teardown [s]
    message: str = ""    #: first line of the failure, error or skip message

    @property
    def test_id(self) -> str:
        """``function[param]``, as pytest names the test."""
        return self.function if self.param is None else f"{self.function}[{self.param}]"

    @property
    def failed(self) -> bool:
        return self.outcome in FAILED


@dataclass(frozen=True)
class BadInput:
    """What a bad-input test changes: the file (``<case>/<path>``), the keyword its error
    message must name, and the change itself."""

    file: str
    keyword: str
    change: str


def parse_junit(xml_text: str) -> list[CaseResult]:
    """The test cases of a pytest junit XML report, in the order they ran."""
    results = []
    for case in ET.fromstring(xml_text).iter("testcase"):
        function, bracket, param = case.get("name", "").partition("[")
        outcome, message = "pass", ""
        for tag, word in (("failure", "FAIL"), ("error", "ERROR"), ("skipped", "skip")):
            child = case.find(tag)
            if child is not None:
                outcome = word
                message = (child.get("message") or child.text or "").strip().split("\n")[0]
                break
        results.append(CaseResult(module=case.get("classname", "").rpartition(".")[2],
                                  function=function,
                                  param=param.removesuffix("]") if bracket else None,
                                  outcome=outcome, duration=float(case.get("time", "0")),
                                  message=message))
    return results


@dataclass(frozen=True)
class SuiteModule:
    """A module of ``validation/tests`` as its source says, read with ast (not imported:
    a test module imports pytest's conftest, which only pytest puts on the path)."""

    path: Path
    tree: ast.Module

    @classmethod
    def named(cls, name: str) -> SuiteModule:
        """The test module ``name`` (``test_bad_input``), in whichever folder of the tests."""
        found = sorted(paths.TESTS_DIR.rglob(f"{name}.py"))
        if not found:
            raise KeyError(f"no test module {name!r} in {paths.TESTS_DIR}")
        return cls(found[0], ast.parse(found[0].read_text(), filename=str(found[0])))

    def constant(self, name: str) -> Any:
        """The value of a top-level assignment (a parametrize table, a path): its
        expression evaluated, without builtins, over the module's constants assigned
        before it (a table's f-strings name them)."""
        known: dict[str, Any] = {}
        for node in self.tree.body:
            if not (isinstance(node, ast.Assign) and len(node.targets) == 1
                    and isinstance(node.targets[0], ast.Name)):
                continue
            try:
                value = eval(compile(ast.Expression(node.value), str(self.path), "eval"),
                             {"__builtins__": {}}, dict(known))
            except Exception:  # noqa: BLE001 (not a constant: a call, an import's name)
                continue
            known[node.targets[0].id] = value
            if node.targets[0].id == name:
                return value
        raise KeyError(f"{self.path}: no constant {name}")

    def docstring(self, function: str) -> str | None:
        """The docstring of a top-level function, indentation cleaned (None without one,
        or without the function)."""
        for node in self.tree.body:
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and node.name == function:
                return ast.get_docstring(node)
        return None


def _row(table: Sequence[tuple], test_id: str) -> tuple:
    """The row of a parametrize table whose first item (its pytest id) is ``test_id``."""
    rows = {row[0]: row for row in table}
    if test_id not in rows:
        raise KeyError(f"{test_id!r} is not in the test's parametrize table")
    return rows[test_id]


def _split_id(test_id: str, n: int) -> list[str]:
    """The ``n`` values of an inline parametrization from its pytest id ``v1-v2-...``.

    Only the last value may contain ``-`` (a negative number: ``h--0.01``)."""
    values = test_id.split("-", n - 1)
    if len(values) != n:
        raise ValueError(f"test id {test_id!r} does not have {n} values")
    return values


def _change(entry: str, value: str | None) -> str:
    return f"{entry} removed" if value is None else f"{entry} = {value}"


def _bad_rheology(test_id: str) -> BadInput:
    module = SuiteModule.named("test_bad_input")
    _, entries, keyword = _row(module.constant("BAD_RHEOLOGY"), test_id)
    return BadInput(f"rheologyTest/{module.constant('DICT')}", keyword.strip("'"),
                    ", ".join(_change(f"rheology.{k}", v) for k, v in entries.items()))


def _bad_solver_input(test_id: str) -> BadInput:
    # The keyword changed (the last part of the entry's scoped name); the test's own
    # keyword column is a fragment of the message it expects ("did you mean 'rho'?")
    _, case, file, entry, value, _ = _row(
        SuiteModule.named("test_bad_input").constant("BAD_SOLVER_INPUT"), test_id)
    return BadInput(f"{case}/{file}", entry.rsplit(".", 1)[-1], _change(entry, value))


def _bad_case_settings(test_id: str) -> BadInput:
    case, entry, value = _split_id(test_id, 3)
    return BadInput(f"{case}/system/caseSettings", entry, _change(entry, value))


def _bad_wall_friction(test_id: str) -> BadInput:
    entry, value = _split_id(test_id, 2)
    # pytest writes the value None (entry removed) as "None"; "none" is a word for a number
    return BadInput("coulombPlug/0/U", entry,
                    _change(f"boundaryField.sideWalls.{entry}", None if value == "None" else value))


#: The bad-input tests and how to read, from a test id, what each one changes
BAD_INPUT_TESTS: dict[str, Callable[[str], BadInput]] = {
    "test_bad_rheology_entry": _bad_rheology,
    "test_solver_stops_before_first_step": _bad_solver_input,
    "test_bad_case_settings": _bad_case_settings,
    "test_bad_wall_friction_stops_before_first_step": _bad_wall_friction,
}


def is_bad_input(result: CaseResult) -> bool:
    return result.function in BAD_INPUT_TESTS and result.param is not None


def _qualified(result: CaseResult, name: str) -> str:
    """``module.py::name`` (just ``name`` for a collection error, which has no module)."""
    return f"{result.module}.py::{name}" if result.module else name


def docstring(module: str, function: str) -> str:
    """The docstring of a test function on one line, or its name in words without one."""
    doc = SuiteModule.named(module).docstring(function) if module else None
    return " ".join(doc.split()) if doc else function.removeprefix("test_").replace("_", " ")


def bad_input_table(results: Sequence[CaseResult]) -> pd.DataFrame:
    """One row per bad input tried: test id, file, keyword, change, result, duration."""
    rows = []
    for r in filter(is_bad_input, results):
        bad = BAD_INPUT_TESTS[r.function](r.param)
        rows.append({"test id": r.test_id, "file": bad.file, "keyword": bad.keyword,
                     "change": bad.change, "result": r.outcome, "time [s]": r.duration})
    return pd.DataFrame(rows, columns=["test id", "file", "keyword", "change", "result",
                                       "time [s]"])


def tolerance_table(results: Sequence[CaseResult]) -> pd.DataFrame:
    """The other tests: what each asserts and measured (its docstring), result, duration."""
    rows = [{"test": _qualified(r, r.test_id), ASSERTS: docstring(r.module, r.function),
             "result": r.outcome, "time [s]": r.duration}
            for r in results if not is_bad_input(r)]
    return pd.DataFrame(rows, columns=["test", ASSERTS, "result", "time [s]"])


def duration_table(results: Sequence[CaseResult]) -> pd.DataFrame:
    """Per test function (its parametrizations together): runs, failures, total and
    longest duration, and a last row ``all``."""
    frame = pd.DataFrame({"test": [_qualified(r, r.function) for r in results],
                          "failed": [int(r.failed) for r in results],
                          "time": [r.duration for r in results]})
    table = frame.groupby("test", sort=False).agg(
        runs=("time", "size"), failed=("failed", "sum"),
        **{"total [s]": ("time", "sum"), "longest [s]": ("time", "max")})
    table.loc["all"] = [len(frame), frame["failed"].sum(), frame["time"].sum(),
                        frame["time"].max() if len(frame) else 0.0]
    return table.astype({"runs": int, "failed": int})


def cpu_model() -> str:
    """The CPU's ``model name`` in /proc/cpuinfo (else what ``platform`` knows)."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            key, _, value = line.partition(":")
            if key.strip() == "model name":
                return value.strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def openfoam_version() -> str:
    """``foamVersion`` when it is on PATH, else ``WM_PROJECT_VERSION``."""
    if shutil.which("foamVersion"):
        proc = subprocess.run(["foamVersion"], capture_output=True, text=True)
        if proc.returncode == 0 and proc.stdout.strip():
            return proc.stdout.strip()
    version = os.environ.get("WM_PROJECT_VERSION")
    return f"OpenFOAM {version} (WM_PROJECT_VERSION)" if version else "unknown (not sourced)"


def git_commit() -> str:
    """Short commit of the project, with a mark when the working tree has changes.

    "unknown" outside a git clone (a source archive) or without git installed.
    """
    if shutil.which("git") is None:
        return "unknown (git not installed)"

    def git(*args: str) -> str:
        proc = subprocess.run(["git", "-C", str(paths.PROJECT_DIR), *args],
                              capture_output=True, text=True)
        return proc.stdout.strip() if proc.returncode == 0 else ""
    commit = git("rev-parse", "--short", "HEAD")
    if not commit:
        return "unknown"
    return commit + (" with uncommitted changes" if git("status", "--porcelain") else "")


def machine_info() -> dict[str, str]:
    """The date and the machine: CPU, cores, OpenFOAM, Python and pytest versions, commit."""
    import pytest

    return {"date": datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z"),
            "CPU": cpu_model(), "cores": str(os.cpu_count()),
            "OpenFOAM": openfoam_version(), "Python": platform.python_version(),
            "pytest": pytest.__version__, "granularInterFoam commit": git_commit()}


def pytest_command(junit: Path) -> list[str]:
    return [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
            f"--junitxml={junit}", *TESTS]


def run_tests(junit: Path) -> tuple[int, float]:
    """Run :data:`TESTS` in ``validation/`` (output to the terminal), writing the junit
    XML to ``junit``; returns pytest's exit status and the wall time [s]."""
    start = time.monotonic()
    proc = subprocess.run(pytest_command(junit), cwd=VALIDATION_DIR)
    return proc.returncode, time.monotonic() - start


TUTORIALS_DIR = paths.TUTORIALS_DIR


#: The solver's logs of a case (runApplication's, and those of its restarts)
SOLVER_LOGS = "log.granularInterFoam*"

#: Round-off of the log's printed times against endTime
END_TIME_TOLERANCE = 1e-9


def _solver_cases(case: Path) -> list[Path]:
    """The folders of a run tutorial in which the solver ran: the case itself, or its
    sub-cases that hold a solver log (nonlocalHstop's below/ and above/)."""
    if any(case.glob(SOLVER_LOGS)):
        return [case]
    return sorted({log.parent for log in case.glob(f"*/{SOLVER_LOGS}")})


def _end_time(case: Path) -> float:
    """endTime of case's controlDict as the solver reads it (foamDictionary -expand: the
    collapse's is its caseSettings' endTime in t* times the time scale, by #eval)."""
    proc = subprocess.run(["foamDictionary", "-expand", "system/controlDict"], cwd=case,
                          capture_output=True, text=True)
    found = re.search(r"^endTime\s+([^;\s]+);", proc.stdout, re.MULTILINE)
    if proc.returncode != 0 or found is None:
        raise RuntimeError(f"{case / 'system/controlDict'}: no endTime read by "
                           f"foamDictionary -expand:\n{proc.stderr[-500:]}")
    return float(found.group(1))


def end_time_reached(case: Path) -> tuple[float, float, bool]:
    """(last time step, endTime, reached) of a run tutorial: the last "Time =" of the
    solver's logs against the endTime of its controlDict, reached as OpenFOAM's time loop
    decides it (it stops within half a step of endTime); of sub-cases, one that did not
    reach it, else the one that got least far; NaN when the solver left no log. Fields
    are written every writeInterval only, so the written times do not tell whether the
    last step was reached (the silo's endTime is not a multiple of its writeInterval)."""
    runs = []
    for folder in _solver_cases(case):
        times = sorted(float(t) for log in folder.glob(SOLVER_LOGS)
                       for t in re.findall(r"^Time = (\S+)$", log.read_text(errors="replace"),
                                           re.MULTILINE))
        end = _end_time(folder)
        if not times:
            runs.append((float("nan"), end, False))
            continue
        step = times[-1] - times[-2] if len(times) > 1 else 0.0
        runs.append((times[-1], end,
                     times[-1] >= end - 0.5 * step - END_TIME_TOLERANCE * end))
    if not runs:
        return float("nan"), float("nan"), False
    return min(runs, key=lambda run: (run[2], run[0] / run[1] if run[0] == run[0]
                                      else -math.inf))


def conservation(case: Path) -> dict[str, float]:
    """Granular volume error over a run (closed domain: the largest |V/V0 - 1|; with open
    patches carrying grains: the volume balance with the fluxes, chute.volume_balance)
    and the extreme phase fractions of the log; of the sub-cases, the largest error and
    the extreme phase fractions over all."""
    folders = _solver_cases(case)
    if not folders:
        return {"volume error": float("nan"), "min alpha": float("nan"),
                "max alpha - 1": float("nan")}
    each = [_conservation(folder) for folder in folders]
    errors = [e["volume error"] for e in each]
    return {"volume error": max(errors, key=lambda e: abs(e) if e == e else -1.0),
            "min alpha": float(np.nanmin([e["min alpha"] for e in each])),
            "max alpha - 1": float(np.nanmax([e["max alpha - 1"] for e in each]))}


def _conservation(case: Path) -> dict[str, float]:
    """conservation of one case in which the solver ran."""
    from ..cases import chute
    from ..core import foamio

    out = {"volume error": float("nan"), "min alpha": float("nan"),
           "max alpha - 1": float("nan")}
    try:
        try:
            fluxes, diag = chute.read_histories(case)
            is_open = bool((fluxes.drop(columns="Time").abs().to_numpy() > 0).any())
        except foamio.FoamOutputError:   # a closed domain writes no patchFluxes.dat
            diag, is_open = foamio.read_time_series(case, "granularDiagnostics",
                                                    "granularDiagnostics.dat"), False
        volume = diag["volume"].to_numpy()
        out["volume error"] = chute.volume_balance(fluxes, diag) if is_open \
            else float(abs(volume / volume[0] - 1).max())
    except foamio.FoamOutputError:
        pass
    logs = sorted(case.glob(SOLVER_LOGS))
    try:
        low, high = foamio.alpha_extremes("".join(p.read_text(errors="replace") for p in logs))
        out["min alpha"], out["max alpha - 1"] = low, high - 1
    except foamio.FoamOutputError:
        pass
    return out


def run_tutorials(scratch: Path) -> pd.DataFrame:
    """Every tutorial's Allrun on its defaults, in a copy under ``scratch``."""
    from ..core.run import RUN_OUTPUTS

    rows = []
    for tutorial in sorted(p for p in TUTORIALS_DIR.iterdir() if (p / "Allrun").is_file()):
        case = scratch / tutorial.name
        shutil.copytree(tutorial, case, ignore=RUN_OUTPUTS)
        start = time.monotonic()
        proc = subprocess.run(["./Allrun"], cwd=case, capture_output=True, text=True)
        wall = time.monotonic() - start
        last, end, reached = end_time_reached(case)
        lines = [line for line in (proc.stdout + proc.stderr).splitlines() if line.strip()]
        rows.append({"tutorial": tutorial.name, "Allrun exit status": proc.returncode,
                     "endTime [s]": end, "last time step [s]": last,
                     "reached endTime": proc.returncode == 0 and reached,
                     "wall time [s]": wall, **conservation(case),
                     "last line": lines[-1][:160] if lines else ""})
    return pd.DataFrame(rows)


#: Runs of the seeded mutation test in the report (at least 300: issue 18)
MUTATION_RUNS = 300

#: Kills that land in the report's seeded fault injection (at least 100: issue 27)
FAULT_KILLS = 120


def run_faults(kills: int, seed: int) -> faults.Campaign:
    """The seeded fault injection of every configuration (progress on stderr)."""
    return faults.run_campaign(list(faults.CONFIGS.values()), kills, seed,
                               progress=lambda line: print(line, file=sys.stderr, flush=True))


def run_mutations(runs: int, seed: int) -> mutation.Batch:
    """The seeded mutation test of every tutorial, two runs at a time (progress on stderr)."""
    def progress(k: int, r: mutation.Result) -> None:
        print(f"mutation {k + 1}/{runs}: {r.outcome} {r.tutorial}/{r.file} {r.entry} = "
              f"'{r.value}' ({r.wall_time:.1f} s)", file=sys.stderr, flush=True)

    return mutation.run_batch(runs, seed, jobs=2, progress=progress)


def mutation_tables(batch: mutation.Batch) -> tuple[list[tuple[str, pd.DataFrame]], list[str]]:
    """The report's tables of a mutation batch (counts per tutorial and per file, the
    crashed and unclear runs) and its notes."""
    results = list(batch.results)
    n = mutation.counts(results)
    tables = [(f"Seeded mutations of the tutorials: {len(results)} runs (seed {batch.seed}): "
               f"{n['refused']} refused, {n['ran']} ran, {n['crashed']} crashed, "
               f"{n['unclear']} unclear", mutation.counts_table(results)),
              ("Seeded mutations per file", mutation.file_counts(results))]
    bad = mutation.failures(results)
    if len(bad):
        tables.append((f"Crashed and unclear mutation runs ({len(bad)})", bad))
    values = ", ".join(f"`{v}`" if v else "nothing" for v in mutation.VALUES)
    mean = batch.wall_time * batch.jobs / len(results) if results else float("nan")
    notes = [f"Mutations: one entry of one file of a tutorial (caseSettings, controlDict, "
             f"fvSolution, constant/*, sub-dictionaries included) replaced by one of "
             f"{values}; the tutorial's `./Allrun` then runs in a fresh copy shortened to "
             f"{mutation.SHORT_STEPS} initial time steps (endTime and writeInterval set "
             "before the mutation, the chute on a coarse mesh), without its validation "
             f"step, with a {mutation.DEFAULT_TIMEOUT:g} s wall-clock limit. Refused: a "
             "non-zero exit whose error message (FOAM FATAL, Error:) names the mutated "
             "keyword; ran: exit 0 and every field of every time folder finite; crashed: "
             "a signal or a stack trace; unclear: anything else (a message that does not "
             "name the keyword, a timeout, a non-finite field). The goal is 0 crashed and "
             "0 unclear.",
             f"Mutations: {len(results)} runs in {batch.wall_time:.0f} s, {batch.jobs} at a "
             f"time ({mean:.1f} s per run); repeat them from `validation/` with "
             f"`{batch.command()}` (`--keep DIR` keeps the cases, `--csv FILE` every run)."]
    if not len(bad):
        notes.append("Mutations: no run crashed and none was unclear.")
    return tables, notes


def write_report(path: Path, results: Sequence[CaseResult], machine: dict[str, str],
                 wall_time: float, returncode: int,
                 tutorials: pd.DataFrame | None = None,
                 mutations: mutation.Batch | None = None,
                 campaign: faults.Campaign | None = None) -> Path:
    """Write the reliability report of ``results`` (and of the tutorials' runs, the
    mutation batch and the fault-injection campaign, if given) to ``path``; returns the
    path."""
    bad = bad_input_table(results)
    n_failed = sum(r.failed for r in results)
    run = {**machine,
           "tests run": str(len(results)),
           "result": "all pass" if n_failed == 0 and returncode == 0
                     else f"FAIL: {n_failed} failed, pytest exit status {returncode}",
           "wall time of the run [s]": f"{wall_time:.1f}",
           "sum of the test durations [s]": f"{sum(r.duration for r in results):.1f}"}
    n_rejected = int((bad["result"] == "pass").sum())
    notes = [f"Regenerate with `{COMMAND}` from the repository root (options "
             "`--no-tutorials`, `--no-mutations`, `--mutations N`, `--seed S`, "
             "`--no-faults`, `--kills N`, `--fault-seed S`, `--faults-csv FILE`; optional "
             "argument: the output file, default `validation/RELIABILITY.md`). It runs "
             f"`python -m pytest -q -p no:cacheprovider --junitxml=<tmp> {' '.join(TESTS)}` "
             "in `validation/` and reads the junit XML; it writes the report even when a "
             "test fails, and then exits with status 1.",
             "A bad input passes when the run stops with an error naming the file and the "
             "keyword: the solver and the test application with a FatalIOError before "
             "their first time step, a tutorial's Allrun (caseSettings) before meshing. "
             "Files are `<case>/<path>`: the cases are the tutorials "
             "(`tutorials/granularInterFoam/`) and the test cases (`validation/tests/foam_cases/`).",
             "Durations are pytest's (setup, run and teardown of each test): the first test "
             "of a module also pays for its shared fixtures, e.g. the mesh of the bad "
             "rheology inputs."]
    notes += [f"{r.outcome} `{r.test_id}`: {r.message}" for r in results
              if r.outcome != "pass"]
    tables = [("Machine and run", pd.DataFrame(run.items(), columns=["item", "value"])),
              (f"Bad inputs: {len(bad)} tried, {n_rejected} stopped as required", bad),
              ("Tolerances asserted and values measured", tolerance_table(results)),
              ("Durations per test function (its parametrizations together)",
               duration_table(results))]
    if tutorials is not None:
        n_ok = int(tutorials["reached endTime"].sum())
        tutorials = tutorials.copy()
        for column in ("volume error", "min alpha", "max alpha - 1"):
            if column in tutorials:   # small numbers: the table's fixed format would hide them
                tutorials[column] = [f"{v:.1e}" for v in tutorials[column]]
        tables.append((f"Every tutorial's Allrun on its defaults: {n_ok} of {len(tutorials)} "
                       "reached their endTime", tutorials))
        notes.append("Tutorials: each `./Allrun` runs in a scratch copy of the tutorial "
                     "(mesh, run, its validation); the last line is its summary. endTime: "
                     "the controlDict's as the solver reads it (the collapse's in seconds, "
                     "its caseSettings giving t*), against the last time step of the "
                     "solver's log; with sub-cases (nonlocalHstop's two layers) the one "
                     "furthest from its endTime, the largest volume error and the extreme "
                     "alpha over both. Volume "
                     "error: the largest |V/V0 − 1| of the granular volume over the run, or, "
                     "where grains flow in and out (the chute), V_end − V_first + ∫ outflow "
                     "dt relative to V_first. Min/max alpha: over every MULES solution "
                     "the log reports.")
    if mutations is not None:
        more_tables, more_notes = mutation_tables(mutations)
        tables += more_tables
        notes += more_notes
    if campaign is not None:
        more_tables, more_notes = faults.campaign_tables(campaign)
        tables += more_tables
        notes += more_notes
    return report.write_markdown_report(
        path, "granularInterFoam: reliability", tables=tables,
        notes=notes, float_format="{:.2f}")


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="granular-validate report",
                                     description="Write validation/RELIABILITY.md.")
    parser.add_argument("out", nargs="?", type=Path, default=DEFAULT_OUTPUT)
    parser.add_argument("--no-tutorials", action="store_true",
                        help="do not run every tutorial's Allrun on its defaults")
    parser.add_argument("--no-mutations", action="store_true",
                        help="do not run the seeded mutation test")
    parser.add_argument("--mutations", type=int, default=MUTATION_RUNS, metavar="N",
                        help=f"runs of the mutation test (default {MUTATION_RUNS})")
    parser.add_argument("--seed", type=int, default=mutation.DEFAULT_SEED,
                        help=f"seed of the mutation test (default {mutation.DEFAULT_SEED})")
    parser.add_argument("--no-faults", action="store_true",
                        help="do not run the seeded fault injection of restarts")
    parser.add_argument("--kills", type=int, default=FAULT_KILLS, metavar="N",
                        help=f"kills that land in the fault injection (default {FAULT_KILLS})")
    parser.add_argument("--fault-seed", type=int, default=faults.DEFAULT_SEED,
                        help=f"seed of the fault injection (default {faults.DEFAULT_SEED})")
    parser.add_argument("--faults-csv", type=Path, metavar="FILE",
                        help="report the campaign scripts/fault-injection --csv FILE ran "
                             "instead of running one")
    args = parser.parse_args(argv)
    out: Path = args.out
    machine = machine_info()
    with tempfile.TemporaryDirectory() as tmp:
        junit = Path(tmp) / "junit.xml"
        returncode, wall_time = run_tests(junit)
        if not junit.is_file():
            print(f"pytest (exit status {returncode}) wrote no junit XML: no report",
                  file=sys.stderr)
            return 1
        results = parse_junit(junit.read_text())
        tutorials = None if args.no_tutorials else run_tutorials(Path(tmp))
    batch = None if args.no_mutations else run_mutations(args.mutations, args.seed)
    if args.no_faults:
        campaign = None
    elif args.faults_csv:
        campaign = faults.Campaign.read_csv(args.faults_csv)
    else:
        campaign = run_faults(args.kills, args.fault_seed)
    write_report(out, results, machine, wall_time, returncode, tutorials, batch, campaign)
    status = 0
    if campaign is not None:
        print(f"{out}: restarts {campaign.counts()}")
        if not campaign.ok():
            print(f"{out}: a resume failed or a trial differs", file=sys.stderr)
            status = 1
    if tutorials is not None and not tutorials["reached endTime"].all():
        print(f"{out}: a tutorial did not reach its endTime", file=sys.stderr)
        status = 1
    if batch is not None:
        n = mutation.counts(list(batch.results))
        print(f"{out}: mutations {n}")
        if n["crashed"] or n["unclear"]:
            print(f"{out}: {n['crashed']} mutation runs crashed, {n['unclear']} unclear",
                  file=sys.stderr)
            status = 1
    failed = [r.test_id for r in results if r.failed]
    print(f"{out}: {len(results)} tests, {len(bad_input_table(results))} bad inputs, "
          f"{len(failed)} failed, {wall_time:.1f} s")
    return 1 if status or failed or returncode != 0 else 0
