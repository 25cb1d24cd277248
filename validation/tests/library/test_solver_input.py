"""granularInterFoam and granularCheckCase refuse bad input before the first time step.

Each bad value below once crashed the solver (a floating-point exception),
stopped it with a message that named no keyword, or was silently ignored
(issues 15 and 18). Now each is a FatalIOError that names the file and the
keyword, raised before "Starting time loop".
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import pytest

from conftest import TUTORIALS, copy_case, run, set_entry
from granular_validation.core.caseinfo import set_case_setting

pytestmark = pytest.mark.needs_build

TUTORIAL_NAMES = ("inclinedPlane", "SSH", "SSH3D", "columnCollapse", "holyoakeChute38")


def replace_entry(case: Path, file: str, keyword: str, value: str) -> None:
    """Write ``keyword value;`` over the first line that sets keyword in a case file, as typed.

    foamDictionary rewrites the values it sets (1e-300 becomes 0): the values
    here must reach the solver as a user would write them.
    """
    path = case / file
    text, count = re.subn(rf"^(\s*){re.escape(keyword)}\s+[^;]*;", rf"\g<1>{keyword} {value};",
                          path.read_text(), count=1, flags=re.M)
    assert count == 1, f"{keyword} not found in {path}"
    path.write_text(text)


def rename_keyword(case: Path, file: str, keyword: str, new: str) -> None:
    """Misspell a keyword of a case file (at the start of its line)."""
    path = case / file
    text, count = re.subn(rf"^(\s*){re.escape(keyword)}\b", rf"\g<1>{new}", path.read_text(),
                          count=1, flags=re.M)
    assert count == 1, f"{keyword} not found in {path}"
    path.write_text(text)


def assert_refused(case: Path, *expected: str) -> str:
    """granularInterFoam stops with a FatalIOError containing every expected text, before stepping."""
    proc = run(["granularInterFoam"], cwd=case, check=False, timeout=300)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 1, f"exit {proc.returncode}, expected 1 (a FatalIOError):\n{out[-3000:]}"
    assert "FOAM FATAL IO ERROR" in out, out[-3000:]
    assert "Starting time loop" not in out, "refused only after the time loop started"
    assert "sigFpe" not in out and "printStack" not in out, out[-3000:]
    message = out[out.index("FOAM FATAL IO ERROR"):]
    for text in expected:
        assert text in message, f"{text!r} not in the message:\n{message[:2000]}"
    return message


# Entries of OpenFOAM's own dictionaries that crashed or stopped unclearly
# (issue 18): file, entry (dotted for sub-dictionaries), value, keyword named
STANDARD_ENTRIES = [
    ("system/controlDict", "maxDeltaT", "0", "maxDeltaT"),
    ("system/controlDict", "maxDeltaT", "1e-300", "maxDeltaT"),
    ("system/controlDict", "writePrecision", "0", "writePrecision"),
    ("system/controlDict", "libs", "-1", "libs"),
    ("system/controlDict", "purgeWrite", "1", "purgeWrite"),
    ("system/fvSolution", "cAlpha", "1e300", "cAlpha"),
    ("system/fvSolution", "nLimiterIter", "0", "nLimiterIter"),
    ("system/fvSolution", "tolerance", "-1e-6", "tolerance"),
    ("constant/transportProperties", "air.nu", "1e300", "nu"),
    ("constant/transportProperties", "sigma", "1e300", "sigma"),
    ("constant/turbulenceProperties", "simulationType", "RAS", "simulationType"),
]


@pytest.mark.parametrize("file,entry,value,keyword", STANDARD_ENTRIES,
                         ids=[f"{e[1]}={e[2]}" for e in STANDARD_ENTRIES])
def test_standard_entry_refused(tutorial, file: str, entry: str, value: str, keyword: str) -> None:
    """Each value is refused at start-up naming its file and keyword (once a sigFpe or an unnamed stop)."""
    case = tutorial("columnCollapse")
    if "." in entry:
        set_entry(case, file, entry, value)
    else:
        replace_entry(case, file, entry, value)
    assert_refused(case, file, f"'{keyword}'")


@pytest.mark.parametrize("typo,keyword", [("slopeDrivng", "slopeDriving"),
                                          ("viscosityInterpolaton", "viscosityInterpolation")])
def test_misspelt_keyword_refused(tutorial, typo: str, keyword: str) -> None:
    """A misspelt granularProperties keyword is refused naming the closest known one."""
    case = tutorial("inclinedPlane")
    rename_keyword(case, "constant/granularProperties", keyword, typo)
    assert_refused(case, "constant/granularProperties", f"'{typo}'", f"did you mean '{keyword}'")


def test_unknown_word_option_refused(tutorial) -> None:
    """viscosityInterpolation outside face, linear, harmonic is refused listing them."""
    case = tutorial("inclinedPlane")
    replace_entry(case, "constant/granularProperties", "viscosityInterpolation", "cubic")
    assert_refused(case, "'viscosityInterpolation'", "face, linear, harmonic", "cubic")


def test_missing_granular_properties_refused(tutorial) -> None:
    """granularProperties is mandatory: without it the layer would silently not be driven."""
    case = tutorial("inclinedPlane")
    (case / "constant" / "granularProperties").unlink()
    assert_refused(case, "constant/granularProperties")


def test_periodic_layer_without_driving_refused(tutorial) -> None:
    """A cyclic pair along the slope and no slopeDriving: refused, naming the patches and what to add."""
    case = tutorial("inclinedPlane")
    run(["foamDictionary", "-entry", "slopeDriving", "-remove", "constant/granularProperties"], cwd=case)
    message = assert_refused(case, "granularProperties", "no slopeDriving", "upslope", "downslope")
    # The entry to add, with the along-slope direction of the mesh
    assert re.search(r"slopeDriving\s*\{\s*direction\s+\(1 0 0\);\s*\}", message), message


def test_slope_direction_off_the_periodic_axis_refused(tutorial) -> None:
    """SSH with direction (1 2 3): once a continuity error after the start, now refused at start-up."""
    case = tutorial("SSH")
    replace_entry(case, "constant/granularProperties", "direction", "(1 2 3)")
    assert_refused(case, "constant/granularProperties", "'direction'", "periodic direction",
                   "direction (1 0 0);")


def test_slope_driving_without_periodic_mesh_refused(tutorial) -> None:
    """slopeDriving in the (closed) collapse box: refused, the mesh has no cyclic pair."""
    case = tutorial("columnCollapse")
    path = case / "constant" / "granularProperties"
    path.write_text(path.read_text() + "\nslopeDriving\n{\n    direction (1 0 0);\n}\n")
    assert_refused(case, "'slopeDriving'", "no translational cyclic patch pair")


@pytest.mark.parametrize("name", TUTORIAL_NAMES)
def test_check_case_accepts_tutorial(tmp_path: Path, name: str) -> None:
    """granularCheckCase passes every unmodified tutorial, without a mesh or a Time."""
    case = copy_case(TUTORIALS / name, tmp_path / name)
    assert not (case / "constant" / "polyMesh").exists()
    proc = run(["granularCheckCase", "-case", str(case)], cwd=case, check=False)
    assert proc.returncode == 0, (proc.stdout + proc.stderr)[-3000:]
    assert "pass the checks of granularInterFoam" in proc.stdout


@pytest.mark.parametrize("file,keyword,value", [
    ("system/controlDict", "writePrecision", "0"),
    ("system/controlDict", "libs", "-1"),
    ("system/fvSolution", "nLimiterIter", "0"),
    ("constant/granularProperties", "stressImplicitFactor", "0.5"),
    ("constant/g", "value", "(0 0 1e300)"),
])
def test_check_case_refuses_bad_entry(tmp_path: Path, file: str, keyword: str, value: str) -> None:
    """granularCheckCase exits non-zero before any mesh exists, naming the file and keyword."""
    case = copy_case(TUTORIALS / "columnCollapse", tmp_path / "columnCollapse")
    replace_entry(case, file, keyword, value)
    proc = run(["granularCheckCase", "-case", str(case)], cwd=case, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 1, out[-3000:]
    message = out[out.index("FOAM FATAL IO ERROR"):]
    assert f"'{keyword}'" in message and file in message, message[:2000]


@pytest.mark.parametrize("entry,value", [
    ("functions.runOut.writeInterval", "-1"), ("functions.runOut.writeInterval", "0"),
    ("functions.runOut.writeInterval", "nan"), ("functions.runOut.executeInterval", "-2"),
])
def test_check_case_refuses_bad_function_interval(tmp_path: Path, entry: str, value: str) -> None:
    """A function object's interval: a time > 0 for the run-time controls (-1 once stopped
    the solver with a floating-point exception), whole steps >= 0 for timeStep."""
    case = copy_case(TUTORIALS / "columnCollapse", tmp_path / "columnCollapse")
    set_entry(case, "system/controlDict", entry, value)
    returncode, out = check_case(case)
    assert returncode == 1, out[-3000:]
    message = out[out.index("FOAM FATAL IO ERROR"):]
    assert f"'{entry.split('.')[-1]}'" in message and "controlDict" in message, message[:2000]


def test_check_case_names_case_settings(tmp_path: Path) -> None:
    """A bad value that a dictionary takes from system/caseSettings ($maxDeltaT) names caseSettings."""
    case = copy_case(TUTORIALS / "columnCollapse", tmp_path / "columnCollapse")
    assert re.search(r"^maxDeltaT\s+\$maxDeltaT;", (case / "system" / "controlDict").read_text(), re.M)
    replace_entry(case, "system/caseSettings", "maxDeltaT", "0")
    proc = run(["granularCheckCase", "-case", str(case)], cwd=case, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 1, out[-3000:]
    message = out[out.index("FOAM FATAL IO ERROR"):]
    assert "'maxDeltaT'" in message and "system/caseSettings" in message, message[:2000]


def substitute(case: Path, file: str, old: str, new: str) -> None:
    """Replace the one occurrence of the regular expression ``old`` in a case file by ``new``."""
    path = case / file
    text, count = re.subn(old, new, path.read_text(), flags=re.M)
    assert count == 1, f"{old!r} found {count} times in {path}"
    path.write_text(text)


def check_case(case: Path) -> tuple[int, str]:
    """granularCheckCase's exit status and output on a case."""
    proc = run(["granularCheckCase", "-case", str(case)], cwd=case, check=False)
    return proc.returncode, proc.stdout + proc.stderr


def set_word(case: Path, file: str, keyword: str, old: str, new: str) -> None:
    """Replace the value ``old`` of the one line ``keyword old;`` of a case file by ``new``."""
    substitute(case, file, rf"^(\s*{re.escape(keyword)}\s+){re.escape(old)};", rf"\g<1>{new};")


# Names OpenFOAM looks up in a run-time selection table or an Enum only when it constructs
# the object (a set writer at the first write, a linear solver at the first solve), with a
# message that names the word but not the keyword, or not at all (an unknown timeFormat,
# writeFormat or writeCompression falls back to a default with a warning, an unknown
# function object type is dropped with a warning; the Allrun stops on application banana
# with "banana: not found"). Tutorial, file, keyword, its value there, the value written,
# a valid name the message must list.
SELECTIONS = [
    ("columnCollapse", "system/fvSolution", "solver", "PBiCGStab", "banana", "PBiCG"),
    ("columnCollapse", "system/fvSolution", "preconditioner", "DILU", "banana", "DILU"),
    ("holyoakeChute38", "system/fvSolution", "solver", "PCG", "banana", "PCG"),
    ("holyoakeChute38", "system/fvSolution", "preconditioner", "DIC", "banana", "FDIC"),
    ("columnCollapse", "system/fvSolution", "solver", "GAMG", "banana", "GAMG"),
    ("columnCollapse", "system/fvSolution", "smoother", "symGaussSeidel", "banana",
     "GaussSeidel"),
    # PCG solves symmetric matrices only: U's is not
    ("columnCollapse", "system/fvSolution", "solver", "PBiCGStab", "PCG", "PBiCGStab"),
    ("inclinedPlane", "system/controlDict", "writeControl", "adjustableRunTime", "banana",
     "adjustableRunTime"),
    ("columnCollapse", "system/controlDict", "startFrom", "latestTime", "banana", "firstTime"),
    ("columnCollapse", "system/controlDict", "stopAt", "endTime", "banana", "nextWrite"),
    ("columnCollapse", "system/controlDict", "timeFormat", "general", "banana", "scientific"),
    ("columnCollapse", "system/controlDict", "writeFormat", "binary", "banana", "ascii"),
    ("columnCollapse", "system/controlDict", "writeCompression", "off", "banana", "on/off"),
    ("columnCollapse", "system/controlDict", "application", "granularInterFoam", "banana",
     "granularInterFoam"),
    # A function object's executeControl and type
    ("columnCollapse", "system/controlDict", "executeControl", "timeStep", "banana", "writeTime"),
    ("columnCollapse", "system/controlDict", "type", "depositProfile", "banana", "depositProfile"),
    ("inclinedPlane", "system/controlDict", "setFormat", "csv", "banana", "csv"),
    # A phase's viscosity model (OpenFOAM's message names neither keyword nor file)
    ("columnCollapse", "constant/transportProperties", "transportModel", "muI", "banana",
     "Newtonian"),
    ("inclinedPlane", "system/controlDict", "interpolationScheme", "cell", "banana",
     "cellPoint"),
]


@pytest.mark.parametrize("name,file,keyword,old,new,listed", SELECTIONS,
                         ids=[f"{s[0]}-{s[2]}-{s[4]}" for s in SELECTIONS])
def test_check_case_refuses_unknown_selection(tmp_path: Path, name: str, file: str, keyword: str,
                                              old: str, new: str, listed: str) -> None:
    """An unknown name is refused before meshing, naming the file, the keyword and the valid names."""
    case = copy_case(TUTORIALS / name, tmp_path / name)
    set_word(case, file, keyword, old, new)
    returncode, out = check_case(case)
    assert returncode == 1, out[-3000:]
    message = out[out.index("FOAM FATAL IO ERROR"):]
    assert f"'{keyword}'" in message and file in message, message[:2000]
    assert listed in message, f"{listed!r} not listed:\n{message[:2000]}"
    assert f"got {new}" in message, message[:2000]


# Valid alternatives to the tutorials' choices the checks must accept: the file and its
# substitutions (regular expression, replacement)
ACCEPTED = {
    # PCG for the pressure (the tutorial's GAMG), with its preconditioner
    "PCG": ("system/fvSolution", [(r"solver\s+GAMG;\s+smoother\s+DIC;",
                                   "solver PCG; preconditioner DIC;")]),
    # GAMG with another smoother
    "GAMG-smoother": ("system/fvSolution", [(r"smoother\s+DIC;", "smoother GaussSeidel;")]),
    # GAMG as the pressure solver's preconditioner: a sub-dictionary with its smoother
    "GAMG-preconditioner": ("system/fvSolution", [
        (r"solver\s+GAMG;\s+smoother\s+DIC;",
         "solver PCG; preconditioner { preconditioner GAMG; smoother DICGaussSeidel; }")]),
    # PCG (symmetric only) for U when the momentum predictor is off: U is not solved
    "no-predictor-PCG": ("system/fvSolution", [(r"momentumPredictor\s+yes;",
                                                "momentumPredictor no;"),
                                               (r"PBiCGStab", "PCG")]),
    # Another program on PATH
    "application": ("system/controlDict", [(r"(?<=application)(\s+)granularInterFoam;",
                                            r"\1blockMesh;")]),
    "writeTime": ("system/controlDict", [(r"(?<=executeControl)(\s+)timeStep;",
                                          r"\1writeTime;")]),
    # An absolute tolerance of 0 (as in many of OpenFOAM's tutorials) with a relTol > 0
    "tolerance-0": ("system/fvSolution", [(r"tolerance\s+1e-6;\s+relTol\s+0;",
                                           "tolerance 0; relTol 0.01;")]),
    # The explicit MULES limiter defaults to 3 iterations (the semi-implicit one has none)
    "no-nLimiterIter": ("system/fvSolution", [(r"MULESCorr\s+yes;", "MULESCorr no;"),
                                              (r"\n\s*nLimiterIter\s+10;", "")]),
    # OpenFOAM reads writeInterval as a number and writes every label(writeInterval) steps
    "writeInterval-10.0": ("system/controlDict", [
        (r"^writeControl(\s+)adjustableRunTime;", r"writeControl\1timeStep;"),
        (r"^writeInterval(\s+)#eval\{[^}]*\};", r"writeInterval\g<1>10.0;")]),
}


@pytest.mark.parametrize("variant", ACCEPTED)
def test_check_case_accepts_valid_selection(tmp_path: Path, variant: str) -> None:
    """The checks of the selections refuse no valid name."""
    case = copy_case(TUTORIALS / "columnCollapse", tmp_path / "columnCollapse")
    file, substitutions = ACCEPTED[variant]
    for old, new in substitutions:
        substitute(case, file, old, new)
    returncode, out = check_case(case)
    assert returncode == 0, out[-3000:]


def test_solver_refuses_unknown_set_writer(tutorial) -> None:
    """granularInterFoam runs the same checks: setFormat banana once stopped it at the first write."""
    case = tutorial("inclinedPlane")
    set_word(case, "system/controlDict", "setFormat", "csv", "banana")
    assert_refused(case, "system/controlDict", "'setFormat'", "csv")


@pytest.mark.parametrize("value", ["-1", "1e300", "banana", "nan"])
def test_check_case_refuses_bad_progress_interval(tmp_path: Path, value: str) -> None:
    """progressInterval of granularProperties is range checked: [0, 1e6] s of wall time."""
    case = copy_case(TUTORIALS / "columnCollapse", tmp_path / "columnCollapse")
    path = case / "constant" / "granularProperties"
    path.write_text(path.read_text() + f"\nprogressInterval {value};\n")
    returncode, out = check_case(case)
    assert returncode == 1, out[-3000:]
    message = out[out.index("FOAM FATAL IO ERROR"):]
    assert "'progressInterval'" in message and "[0, 1e+06]" in message, message[:2000]


def test_check_case_refuses_tolerance_0_with_relTol_0(tmp_path: Path) -> None:
    """tolerance 0 and relTol 0 give the linear solver no residual to stop at.

    The collapsing column then stopped in its first step with a floating-point
    exception in PBiCGStab (U's solver), which divided 0 by 0 at an exactly zero
    residual; tolerance 0 with a relTol > 0 is accepted (test above).
    """
    case = copy_case(TUTORIALS / "columnCollapse", tmp_path / "columnCollapse")
    substitute(case, "system/fvSolution", r"tolerance\s+1e-6;", "tolerance 0;")
    returncode, out = check_case(case)
    assert returncode == 1, out[-3000:]
    message = out[out.index("FOAM FATAL IO ERROR"):]
    assert "'tolerance'" in message and "relTol" in message and "system/fvSolution" in message, \
        message[:2000]


def test_solver_runs_entries_openfoam_defaults_or_ignores(tutorial) -> None:
    """The solver itself takes what OpenFOAM takes: a few steps run and write.

    No nLimiterIter with the explicit MULES (default 3), writeInterval 10.0 with
    writeControl timeStep, U's tolerance 0 with relTol 0.01, and an application
    that is no program (the solver never uses the entry; granularCheckCase
    checks it for the tutorials' Allrun).
    """
    case = tutorial("columnCollapse", endTime="0.05", writeInterval="0.05")
    substitute(case, "system/fvSolution", r"MULESCorr\s+yes;", "MULESCorr no;")
    substitute(case, "system/fvSolution", r"\n\s*nLimiterIter\s+10;", "")
    substitute(case, "system/fvSolution", r"tolerance\s+1e-6;\s+relTol\s+0;",
               "tolerance 0; relTol 0.01;")
    substitute(case, "system/controlDict", r"^writeControl(\s+)adjustableRunTime;",
               r"writeControl\1timeStep;")
    substitute(case, "system/controlDict", r"^writeInterval(\s+)#eval\{[^}]*\};",
               r"writeInterval\g<1>10.0;")
    set_word(case, "system/controlDict", "application", "granularInterFoam", "banana")
    proc = run(["granularInterFoam"], cwd=case, check=False, timeout=600)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out[-3000:]
    steps = re.findall(r"^Time = (\S+)$", proc.stdout, re.M)
    assert len(steps) >= 10, f"{len(steps)} steps"
    # Every 10th step written (label(10.0) = 10), the initial time not counted
    written = sorted((d for d in case.iterdir() if d.is_dir() and d.name in steps),
                     key=lambda d: float(d.name))
    assert [steps.index(d.name) + 1 for d in written][:1] == [10], [d.name for d in written]


def _run_parallel(case: Path, n: str) -> subprocess.CompletedProcess[str]:
    """Decompose case with method simple into n (a vector, e.g. "(2 1 1)") and run 2 ranks."""
    set_entry(case, "system/decomposeParDict", "coeffs.n", n)
    run(["decomposePar", "-force"], cwd=case)
    return run(["mpirun", "-np", "2", "granularInterFoam", "-parallel"], cwd=case, check=False,
               timeout=600)


def test_parallel_split_along_the_periodic_direction(tutorial) -> None:
    """inclinedPlane on 2 ranks split along its cyclic direction runs with its slopeDriving.

    Every cyclic face is then on a processorCyclic patch and the cyclic patches have
    none: the check of slopeDriving against the periodic direction found no cyclic
    pair and refused the case. nx odd: the reference point of p (x = L/2) is then
    inside a cell, not on the faces between the two processors.
    """
    case = tutorial("inclinedPlane", nx=3, nz=8, nzAir=2, endTime="0.002",
                    writeInterval="0.002")
    proc = _run_parallel(case, "(2 1 1)")
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out[-3000:]
    assert "no translational cyclic patch pair" not in out
    boundary = (case / "processor0" / "constant" / "polyMesh" / "boundary").read_text()
    assert "processorCyclic" in boundary, "not split along the cyclic direction"
    assert re.search(r"^Time = 0\.002$", proc.stdout, re.M), out[-3000:]


def test_parallel_bad_value_names_case_settings(tutorial) -> None:
    """On 2 ranks, a bad value taken from system/caseSettings still names caseSettings.

    Each processor names its dictionaries after processorN/constant, where the file
    is not (OpenFOAM reads it from the case folder): the note on caseSettings was lost.
    """
    case = tutorial("inclinedPlane", nz=8, nzAir=2)
    # Allrun checks caseSettings before anything runs: set it after meshing, as a user
    # editing it between runs would, and run the solver directly
    set_case_setting(case, "etaMax", "-1")
    proc = _run_parallel(case, "(1 1 2)")
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0, out[-3000:]
    assert "FOAM FATAL IO ERROR" in out and "Starting time loop" not in out, out[-3000:]
    message = out[out.index("FOAM FATAL IO ERROR"):]
    assert "'etaMax'" in message, message[:2000]
    assert f"this value comes from $etaMax of {case / 'system' / 'caseSettings'}" in message, \
        message[:2000]
