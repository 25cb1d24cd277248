"""Unit tests of granular_validation.qa.reliability on a synthetic junit XML (no OpenFOAM run)."""

from __future__ import annotations

from pathlib import Path

import pytest

from granular_validation.qa import faults, mutation, reliability

JUNIT = """<?xml version="1.0" encoding="utf-8"?>
<testsuites name="pytest tests"><testsuite name="pytest" errors="1" failures="1" skipped="0"
 tests="7" time="6.1">
<testcase classname="tests.test_bad_input" name="test_valid_input_is_read" time="0.700" />
<testcase classname="tests.test_bad_input" name="test_bad_rheology_entry[missing d]" time="0.250" />
<testcase classname="tests.test_bad_input"
 name="test_solver_stops_before_first_step[side-wall width missing]" time="1.250">
 <failure message="AssertionError: side-wall width missing: solver ran&#10;assert 0 != 0">trace</failure>
</testcase>
<testcase classname="tests.test_bad_input" name="test_bad_case_settings[inclinedPlane-h--0.01]"
 time="0.300" />
<testcase classname="tests.test_coulomb_wall"
 name="test_bad_wall_friction_stops_before_first_step[muW-None]" time="0.400" />
<testcase classname="tests.test_reliability" name="test_restart_from_latest_time" time="2.000" />
<testcase classname="tests.test_reliability" name="test_parallel_equals_serial" time="1.200">
 <error message="failed on setup with &quot;mpirun not found&quot;">trace</error>
</testcase>
</testsuite></testsuites>
"""


@pytest.fixture
def results() -> list[reliability.CaseResult]:
    return reliability.parse_junit(JUNIT)


def test_parse_junit(results: list[reliability.CaseResult]) -> None:
    assert [r.outcome for r in results] == ["pass", "pass", "FAIL", "pass", "pass", "pass", "ERROR"]
    failure = results[2]
    assert (failure.module, failure.function, failure.param) == (
        "test_bad_input", "test_solver_stops_before_first_step", "side-wall width missing")
    assert failure.test_id == "test_solver_stops_before_first_step[side-wall width missing]"
    assert failure.duration == 1.25 and failure.failed
    assert failure.message == "AssertionError: side-wall width missing: solver ran"
    assert results[0].param is None and results[0].test_id == "test_valid_input_is_read"
    assert results[6].message == 'failed on setup with "mpirun not found"'


def test_bad_input_table(results: list[reliability.CaseResult]) -> None:
    table = reliability.bad_input_table(results)
    assert list(table["file"]) == ["rheologyTest/constant/rheologyTest",
                                   "SSH/constant/fvOptions",
                                   "inclinedPlane/system/caseSettings", "coulombPlug/0/U"]
    assert list(table["keyword"]) == ["d", "W", "h", "muW"]
    assert list(table["change"]) == ["rheology.d removed",
                                     "sidewallFriction.sidewallFrictionCoeffs.W removed",
                                     "h = -0.01", "boundaryField.sideWalls.muW removed"]
    assert list(table["result"]) == ["pass", "FAIL", "pass", "pass"]
    assert table["time [s]"].sum() == pytest.approx(2.2)


def test_every_parametrized_bad_input_is_described() -> None:
    module = reliability.SuiteModule.named("test_bad_input")
    rheology, solver = module.constant("BAD_RHEOLOGY"), module.constant("BAD_SOLVER_INPUT")
    ids = {"test_bad_rheology_entry": [row[0] for row in rheology],
           "test_solver_stops_before_first_step": [row[0] for row in solver]}
    results = [reliability.CaseResult("test_bad_input", f, i, "pass", 0.1)
               for f, table in ids.items() for i in table]
    table = reliability.bad_input_table(results)
    assert len(table) == len(rheology) + len(solver)
    assert table["keyword"].str.len().min() > 0 and not table["keyword"].str.contains("'").any()
    with pytest.raises(KeyError, match="not in the test's parametrize table"):
        reliability.bad_input_table([reliability.CaseResult(
            "test_bad_input", "test_bad_rheology_entry", "no such row", "pass", 0.1)])


def test_tolerance_table_takes_the_docstrings(results: list[reliability.CaseResult]) -> None:
    table = reliability.tolerance_table(results)
    assert list(table["test"]) == ["test_bad_input.py::test_valid_input_is_read",
                                   "test_reliability.py::test_restart_from_latest_time",
                                   "test_reliability.py::test_parallel_equals_serial"]
    asserts = list(table[reliability.ASSERTS])
    assert asserts[0] == "valid input is read"  # no docstring: the name in words
    assert asserts[1] == reliability.docstring("test_reliability", "test_restart_from_latest_time")
    assert "1e-8" in asserts[1] and "\n" not in asserts[1]
    assert list(table["result"]) == ["pass", "pass", "ERROR"]


def test_duration_table(results: list[reliability.CaseResult]) -> None:
    table = reliability.duration_table(results)
    assert table.loc["test_reliability.py::test_restart_from_latest_time", "runs"] == 1
    assert table.loc["all", "runs"] == 7 and table.loc["all", "failed"] == 2
    assert table.loc["all", "total [s]"] == pytest.approx(6.1)
    assert table.loc["all", "longest [s]"] == 2.0


def test_write_report(tmp_path: Path, results: list[reliability.CaseResult]) -> None:
    machine = {"date": "2024-01-01 12:00 UTC", "CPU": "Test CPU", "cores": "2"}
    out = reliability.write_report(tmp_path / "RELIABILITY.md", results, machine,
                                   wall_time=6.5, returncode=1)
    text = out.read_text()
    assert text.startswith("# granularInterFoam: reliability\n")
    assert "| CPU | Test CPU |" in text and "| wall time of the run [s] | 6.5 |" in text
    assert "FAIL: 2 failed, pytest exit status 1" in text
    assert "**Bad inputs: 4 tried, 3 stopped as required**" in text
    assert "| test_bad_case_settings[inclinedPlane-h--0.01] | inclinedPlane/system/caseSettings" in text
    assert "`scripts/reliability-report`" in text
    assert "- FAIL `test_solver_stops_before_first_step[side-wall width missing]`" in text


def test_main_writes_the_report_and_fails_with_a_failed_test(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    def fake_run(junit: Path) -> tuple[int, float]:
        junit.write_text(JUNIT)
        return 1, 6.5

    monkeypatch.setattr(reliability, "run_tests", fake_run)
    out = tmp_path / "RELIABILITY.md"
    assert reliability.main(["--no-tutorials", "--no-mutations", "--no-faults", str(out)]) == 1
    assert "| result | FAIL: 2 failed, pytest exit status 1 |" in out.read_text()
    assert "Allrun on its defaults" not in out.read_text()


def test_main_fails_when_a_tutorial_stops_early(tmp_path: Path,
                                                monkeypatch: pytest.MonkeyPatch) -> None:
    """All tests pass, but one tutorial's Allrun stopped before its endTime: exit 1, and
    the report's tutorial table says which."""
    import pandas as pd

    def fake_run(junit: Path) -> tuple[int, float]:
        junit.write_text('<testsuites><testsuite><testcase classname="tests.test_steady" '
                         'name="test_is_steady" time="0.1"/></testsuite></testsuites>')
        return 0, 0.1

    def fake_tutorials(scratch: Path) -> pd.DataFrame:
        return pd.DataFrame([
            {"tutorial": "good", "Allrun exit status": 0, "endTime [s]": 8.0,
             "last time step [s]": 8.0, "reached endTime": True, "wall time [s]": 1.0,
             "volume error": 2.2e-9, "min alpha": -4e-18, "max alpha - 1": 1.2e-6,
             "last line": "ok"},
            {"tutorial": "stopped", "Allrun exit status": 1, "endTime [s]": 5.0,
             "last time step [s]": 2.5, "reached endTime": False, "wall time [s]": 3.0,
             "last line": "granularInterFoam failed"}])

    monkeypatch.setattr(reliability, "run_tests", fake_run)
    monkeypatch.setattr(reliability, "run_tutorials", fake_tutorials)
    out = tmp_path / "RELIABILITY.md"
    assert reliability.main(["--no-mutations", "--no-faults", str(out)]) == 1
    text = out.read_text()
    assert "Allrun on its defaults: 1 of 2 reached their endTime" in text
    assert "| stopped | 1 |" in text
    assert "| 2.2e-09 | -4.0e-18 | 1.2e-06 |" in text     # small numbers kept


def _mutation_batch() -> mutation.Batch:
    """Four runs, one of each outcome."""
    def result(entry: str, value: str, outcome: mutation.Outcome, reason: str,
               returncode: int | None, message: str) -> mutation.Result:
        return mutation.Result("SSH", "system/caseSettings", entry, value, outcome, reason,
                               returncode, 1.5, message)

    return mutation.Batch(seed=7, jobs=2, wall_time=3.0, results=(
        result("nz", "-1", "refused", "exit status 1, names nz", 1,
               "Error: system/caseSettings: keyword 'nz' must be an integer"),
        result("theta", "1e-300", "ran", "exit 0, fields finite", 0,
               "latest time written: 0.0005"),
        result("pMin", "1e-300", "crashed", "exit status 136", 136,
               "#0  Foam::error::printStack(Foam::Ostream&) | #1  Foam::sigFpe::sigHandler(int)"),
        result("nuAir", "banana", "unclear", "exit status 1, does not name nuAir", 1,
               "FOAM FATAL IO ERROR: | Bad entry 'nu' in dictionary transportProperties.air")))


def test_write_report_lists_the_crashed_and_unclear_mutations(
        tmp_path: Path, results: list[reliability.CaseResult]) -> None:
    out = reliability.write_report(tmp_path / "RELIABILITY.md", results, {"CPU": "Test"},
                                   wall_time=1.0, returncode=0, mutations=_mutation_batch())
    text = out.read_text()
    assert ("**Seeded mutations of the tutorials: 4 runs (seed 7): 1 refused, 1 ran, "
            "1 crashed, 1 unclear**") in text
    assert "| SSH | 1 | 1 | 1 | 1 | 4 |" in text and "| all | 1 | 1 | 1 | 1 | 4 |" in text
    assert "| system/caseSettings | 1 | 1 | 1 | 1 | 4 |" in text
    assert "**Crashed and unclear mutation runs (2)**" in text
    crashed = [line for line in text.splitlines() if line.startswith("| SSH | system/caseSettings | pMin")]
    assert len(crashed) == 1 and "crashed" in crashed[0] and "sigFpe" in crashed[0]
    assert "| SSH | system/caseSettings | nuAir | banana | unclear |" in text
    assert "| SSH | system/caseSettings | nz |" not in text     # refused runs are not listed
    assert "--runs 4 --seed 7 --jobs 2" in text


def test_main_fails_when_a_mutation_crashes(tmp_path: Path,
                                            monkeypatch: pytest.MonkeyPatch) -> None:
    def fake_run(junit: Path) -> tuple[int, float]:
        junit.write_text('<testsuites><testsuite><testcase classname="tests.test_steady" '
                         'name="test_is_steady" time="0.1"/></testsuite></testsuites>')
        return 0, 0.1

    drawn: list[tuple[int, int]] = []

    def fake_mutations(runs: int, seed: int) -> mutation.Batch:
        drawn.append((runs, seed))
        return _mutation_batch()

    monkeypatch.setattr(reliability, "run_tests", fake_run)
    monkeypatch.setattr(reliability, "run_mutations", fake_mutations)
    out = tmp_path / "RELIABILITY.md"
    assert reliability.main(["--no-tutorials", "--no-faults", "--mutations", "4", "--seed", "7",
                             str(out)]) == 1
    assert drawn == [(4, 7)]
    assert "1 crashed, 1 unclear" in out.read_text()
    assert reliability.main(["--no-tutorials", "--no-faults", str(out)]) == 1
    assert drawn[-1] == (reliability.MUTATION_RUNS, mutation.DEFAULT_SEED)
    assert reliability.MUTATION_RUNS >= 300


def test_commit_without_git(monkeypatch: pytest.MonkeyPatch) -> None:
    """A machine without git (a fresh Debian) still gets a report: the commit is unknown."""
    monkeypatch.setattr(reliability.shutil, "which", lambda name: None)
    assert reliability.git_commit() == "unknown (git not installed)"


def _solver_run(folder: Path, end_time: str, times: list[float]) -> None:
    """A folder with a controlDict of end_time and a solver log of those steps."""
    (folder / "system").mkdir(parents=True)
    (folder / "system" / "controlDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }\n"
        f"application granularInterFoam;\nendTime {end_time};\n")
    (folder / "log.granularInterFoam").write_text(
        "".join(f"deltaT = 0.00047\nTime = {t:.10g}\n\nExecutionTime = 1 s\n" for t in times))


@pytest.mark.needs_build
def test_end_time_reached_as_openfoam_stops(tmp_path: Path) -> None:
    """The time loop stops within half a step of endTime, here the silo's 0.45 s that its
    writeInterval of 0.1 s does not divide: reached, though 0.4 s is the last time
    written; a run that stopped two steps short is not. endTime as the solver reads it
    (an #eval, as the collapse's t* times its time scale). Of two sub-cases (nonlocalHstop)
    the one that fell short is reported."""
    _solver_run(tmp_path / "silo", "0.45", [0.44898, 0.44945, 0.44992479])
    assert reliability.end_time_reached(tmp_path / "silo") == (0.44992479, 0.45, True)
    _solver_run(tmp_path / "short", "0.45", [0.44851, 0.44898])
    assert reliability.end_time_reached(tmp_path / "short")[2] is False
    _solver_run(tmp_path / "collapse", "#eval{ 6*0.26252 }", [1.57, 1.57512])
    assert reliability.end_time_reached(tmp_path / "collapse") == (1.57512, 1.57512, True)
    _solver_run(tmp_path / "layers" / "above", "1.5", [1.499, 1.5])
    _solver_run(tmp_path / "layers" / "below", "1.5", [0.7, 0.8])
    assert reliability.end_time_reached(tmp_path / "layers") == (0.8, 1.5, False)


def test_saved_campaign_reports_as_it_ran(tmp_path: Path) -> None:
    """A campaign saved by scripts/fault-injection --csv reads back as it was (kills,
    trials with their differences, seed, wall time), so that the report of
    --faults-csv counts and lists what the campaign found: a failed resume and a
    differing trial with its seed."""
    campaign = faults.Campaign(seed=27, wall_time=12.5)
    campaign.kills += [
        faults.Kill("inclinedPlane", 1, "job", 1.5, True, "granularInterFoam", ""),
        faults.Kill("chute2", 2, "writer", 0.5, True, "granularInterFoam",
                    "4/U cut at byte 10", resumed=False)]
    campaign.trials += [
        faults.Trial("inclinedPlane", 1, 123, 1, 1, 2, True, True, True),
        faults.Trial("chute2", 2, 456, 1, 1, 2, True, False, False, 1e-13,
                     ["4/U differs", "4/p_rgh differs"], "boom")]
    path = tmp_path / "kills.csv"
    campaign.to_csv(path)
    again = faults.Campaign.read_csv(path)
    assert again == campaign
    tables, notes = faults.campaign_tables(again)
    assert "1 failed resumes" in tables[0][0] and "1 identical" in tables[0][0]
    failures = dict(tables)["Failed resumes and differing trials (each with its trial's seed)"]
    assert failures["seed"].tolist() == [456]
    assert any("12 s" in note for note in notes)
