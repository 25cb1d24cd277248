"""caseSettings: set_case_setting keeps the file's text, the schema refuses every bad entry."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import PROJECT_DIR, TUTORIALS, copy_case, run
from granular_validation.core import case_schema
from granular_validation.core.caseinfo import (CaseSettingsError, check_settings,
                                               read_case_settings, read_raw_settings,
                                               set_case_setting, settings_path)

KINDS = sorted(case_schema.SCHEMAS)


def test_every_tutorial_has_a_schema() -> None:
    tutorials = sorted(p.name for p in TUTORIALS.iterdir() if (p / "Allrun").is_file())
    assert tutorials == KINDS


@pytest.mark.parametrize("kind", KINDS)
def test_tutorial_settings_pass_their_schema(kind: str) -> None:
    """Each tutorial's defaults pass, and its schema names every entry it has."""
    check_settings(TUTORIALS / kind, kind)
    assert set(read_raw_settings(TUTORIALS / kind)) == set(case_schema.SCHEMAS[kind].entries)


def test_set_keeps_comments_and_other_lines(tmp_path: Path) -> None:
    case = copy_case(TUTORIALS / "inclinedPlane", tmp_path / "inclinedPlane")
    before = settings_path(case).read_text()
    set_case_setting(case, "theta", "27.5")
    set_case_setting(case, "frictionLaw", "BarkerGray")
    set_case_setting(case, "nz", 16)
    after = settings_path(case).read_text()
    s = read_case_settings(case)
    assert (s["theta"], s["frictionLaw"], s["nz"]) == (27.5, "BarkerGray", 16.0)
    # Every other line is kept as written, comments included
    changed = ("theta ", "frictionLaw ", "nz ")
    kept = [line for line in before.splitlines() if line.strip() and not line.startswith(changed)]
    assert [line for line in after.splitlines()
            if line.strip() and not line.startswith(changed)] == kept
    assert "// slope angle [deg], (0, 90)" in after
    assert "mus             0.3818628674187188;" in after


def test_set_writes_bad_values_as_given(tmp_path: Path) -> None:
    """Values the schema then refuses are written as OpenFOAM would read them."""
    case = copy_case(TUTORIALS / "inclinedPlane", tmp_path / "inclinedPlane")
    for key, value in (("h", "nan"), ("rhoS", "(1 2 3)"), ("g0", ""), ("nuAir", "banana"),
                       ("pMin", "1 2"), ("d", "-inf")):
        set_case_setting(case, key, value)
    raw = read_raw_settings(case)
    assert math.isnan(raw["h"]) and raw["rhoS"] == [1, 2, 3] and raw["g0"] is None
    assert raw["nuAir"] == "banana" and raw["pMin"] == (1, 2) and raw["d"] == -math.inf


def test_missing_entry_is_an_error(tmp_path: Path) -> None:
    case = copy_case(TUTORIALS / "inclinedPlane", tmp_path / "inclinedPlane")
    with pytest.raises(CaseSettingsError, match="'thetta'"):
        set_case_setting(case, "thetta", 25)


def test_derived_entry_is_refused(tmp_path: Path) -> None:
    """An #eval in caseSettings: a clear error naming the file, not a parser trace."""
    case = copy_case(TUTORIALS / "inclinedPlane", tmp_path / "inclinedPlane")
    path = settings_path(case)
    path.write_text(path.read_text().replace("h               0.01;", "h  #eval{ 20*$d };"))
    with pytest.raises(CaseSettingsError, match=r"caseSettings: cannot be read.*line \d+"):
        read_case_settings(case)


def _problems(kind: str, **changes: object) -> list[str]:
    settings = read_raw_settings(TUTORIALS / kind)
    for key, value in changes.items():
        if value is KeyError:
            del settings[key]
        else:
            settings[key] = value
    return case_schema.check(settings, case_schema.SCHEMAS[kind])


@pytest.mark.parametrize("value,got", [
    ("banana", "the word 'banana'"), ([1, 2, 3], "a list (1 2 3)"), (math.nan, "nan"),
    (math.inf, "inf"), (-math.inf, "-inf"), (None, "an empty value"), ((1, 2), "2 values (1 2)"),
    ("$d", "'$d'"), (True, "the switch yes"), (0, "0"), (1e300, "1e+300"),
    (1e-300, "1e-300 (which OpenFOAM reads as 0)"),
])
def test_bad_number_is_refused(value: object, got: str) -> None:
    (problem,) = _problems("SSH", nuAir=value)
    assert problem.startswith("keyword 'nuAir' must be a finite number in (0, 1] m2/s, got "
                              + got), problem


@pytest.mark.parametrize("kind,key,value,interval", [
    ("inclinedPlane", "theta", 90, "(0, 90)"), ("inclinedPlane", "h", 1001, "[1e-6, 1e3]"),
    ("inclinedPlane", "h", 1e-300, "[1e-6, 1e3]"), ("inclinedPlane", "theta", 1e-300, "(0, 90)"),
    ("inclinedPlane", "maxDeltaT", 1e-300, "[1e-9, 1e3]"), ("inclinedPlane", "maxCo", 2.5, "(0, 2]"),
    ("SSH", "alphaBG", 2, "(0, 2)"), ("SSH", "muInf", -0.1, "[0, 10]"), ("SSH", "uSlip", 0, "(0, 1]"),
    ("SSH", "muW", 0, "(0, 10]"), ("holyoakeChute38", "muW", -0.35, "[0, 10]"),
    ("holyoakeChute38", "averageStart", -1, "[0, 1e6)"), ("holyoakeChute38", "q", 2e4, "(0, 1e4]"),
    ("columnCollapse", "a", 51, "[0.05, 50]"), ("columnCollapse", "headroom", 0, "(0, 100]"),
    ("columnCollapse", "boxLength", 1, "(1, 1e3]"), ("columnCollapse", "dx", 0, "[1e-6, 1e3]"),
    ("columnCollapse", "pMin", -1e-3, "[0, 1e6]"), ("columnCollapse", "etaMax", 1e13, "(0, 1e12]"),
])
def test_out_of_range_is_refused(kind: str, key: str, value: float, interval: str) -> None:
    (problem,) = _problems(kind, **{key: value})
    assert problem.startswith(f"keyword '{key}' must be a finite number in {interval}"), problem


@pytest.mark.parametrize("value", [0, 10001, 12.5, 16.0, "16", None])
def test_bad_cell_count_is_refused(value: object) -> None:
    (problem,) = _problems("inclinedPlane", nz=value)
    assert problem.startswith("keyword 'nz' must be an integer in [1, 10000], got"), problem


def test_bad_word_is_refused() -> None:
    (problem,) = _problems("inclinedPlane", frictionLaw="Jop")
    assert problem == ("keyword 'frictionLaw' must be one of BarkerGray, JopPouliquen, got the "
                       "word 'Jop'")
    (problem,) = _problems("SSH3D", regularisation=1)
    assert problem.startswith("keyword 'regularisation' must be one of ChauchatMedale, cap")


def test_unknown_and_missing_entries() -> None:
    problems = _problems("inclinedPlane", endTme=8, endTime=KeyError)
    assert problems[0].startswith("keyword 'endTme' is not an entry of this case: did you mean "
                                  "'endTime'? (known: theta, h, "), problems
    assert problems[1] == "keyword 'endTime' is missing (it must be a finite number in (0, 1e6] s)"
    (problem,) = _problems("SSH", colour="red")
    assert "keyword 'colour' is not an entry of this case (known:" in problem


def test_cross_checks() -> None:
    (problem,) = _problems("SSH", mu2=0.3818628674187188)
    assert problem.startswith("keyword 'mu2' must be above mus"), problem
    (problem,) = _problems("holyoakeChute38", averageStart=5)
    assert problem == "keyword 'averageStart' must be in [0, endTime) = [0, 5), got 5"
    (problem,) = _problems("SSH3D", nx=10000, ny=100)
    assert problem == ("keywords 'nx', 'ny', 'nz', 'nzAir' give a mesh of 4.8e7 cells, at most "
                       "1e7")
    assert _problems("holyoakeChute38", nx=10000, ny=10, nzIn=50, nzAir=50) == []  # 1e7 exactly
    (problem,) = _problems("columnCollapse", L0=500, a=1, dx=50, boxLength=4)
    assert problem.startswith("keyword 'boxLength' gives a box side 'boxLength' L0 = 2000 m"), problem
    (problem,) = _problems("columnCollapse", a=0.1, dx=0.01)     # 2.7 cells across H0
    assert problem == ("keyword 'dx' must resolve the column, at most min(L0/8, a L0/4) = "
                       "0.0027 m, got 0.01"), problem
    (problem,) = _problems("columnCollapse", L0=0.1, dx=1e-5)
    assert problem.startswith("keywords 'boxLength', 'L0', 'dx', 'a', 'headroom' give a mesh "
                              "of 9.") and problem.endswith("cells, at most 1e7"), problem


def _main(case: Path, *kind: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "granular_validation", "settings", str(case), *kind],
                          capture_output=True, text=True, cwd=PROJECT_DIR / "validation")


def test_command_line(tmp_path: Path) -> None:
    """Exit 0 on the defaults, 1 listing every bad keyword with the file, 2 on a bad kind."""
    case = copy_case(TUTORIALS / "SSH", tmp_path / "SSH")
    assert _main(case, "SSH").returncode == 0
    set_case_setting(case, "W", "0")
    set_case_setting(case, "nz", "forty")
    proc = _main(case, "SSH")
    assert proc.returncode == 1
    lines = proc.stderr.strip().splitlines()
    path = case / "system" / "caseSettings"
    assert lines == [f"Error: {path}: keyword 'W' must be a finite number in [1e-6, 1e3] m, got 0",
                     f"{path}: keyword 'nz' must be an integer in [1, 10000], got the word 'forty'"]
    assert _main(case, "heap").returncode == 2
    assert _main(case).returncode == 2


@pytest.mark.needs_build
def test_collapse_allrun_refuses_zero_cells(tmp_path: Path) -> None:
    """A cell size of 0 in the collapse (no cells: a segmentation fault in blockMesh once):
    Allrun stops before meshing, naming caseSettings and dx."""
    case = copy_case(TUTORIALS / "columnCollapse", tmp_path / "columnCollapse")
    set_case_setting(case, "dx", "0")
    proc = run(["./Allrun"], cwd=case, check=False)
    assert proc.returncode == 1
    assert "caseSettings: keyword 'dx' must be a finite number in [1e-6, 1e3] m, got 0" \
        in proc.stderr
    assert not (case / "constant" / "polyMesh").exists()


@pytest.mark.needs_build
def test_set_entry_of_any_case_file(tmp_path: Path) -> None:
    """caseinfo.set_entry is the one way to set an entry: caseSettings keeps its comments
    (foamlib), another file takes a scoped entry (foamDictionary); a missing file or
    caseSettings keyword raises naming it."""
    from granular_validation.core.caseinfo import CaseEntryError, set_entry

    case = copy_case(TUTORIALS / "inclinedPlane", tmp_path / "inclinedPlane")
    set_entry(case, "system/caseSettings", "theta", "27")
    assert read_case_settings(case)["theta"] == 27
    assert "// slope angle" in (case / "system" / "caseSettings").read_text()
    set_entry(case, "system/fvSolution", "PIMPLE.nCorrectors", "3")
    proc = run(["foamDictionary", "-entry", "PIMPLE.nCorrectors", "-value", "system/fvSolution"],
               cwd=case)
    assert proc.stdout.strip().splitlines()[-1] == "3"
    with pytest.raises(CaseEntryError, match="noSuchFile"):
        set_entry(case, "system/noSuchFile", "a", "1")
    with pytest.raises(CaseSettingsError, match="notAKeyword"):
        set_entry(case, "system/caseSettings", "notAKeyword", "1")
