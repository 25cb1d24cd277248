"""granularInterFoam's progress line and PyFoam's plots of its log (etc/customRegexp).

The solver logs ``Progress: t = T of END s (P %), wall W s, about L s left`` every
progressInterval seconds of wall time (constant/granularProperties; 0: every step), and
the granular diagnostics every step. etc/customRegexp turns both into PyFoam plots
(``pyFoamPlotRunner.py --regexp-file=$GRANULAR_PROJECT_DIR/etc/customRegexp
granularInterFoam``); here PyFoam's own watcher reads it and the log of a short column
collapse, and its values must be those of postProcessing/granularDiagnostics.
"""

from __future__ import annotations

import math
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from conftest import PROJECT_DIR, TUTORIALS, run, set_entry
from granular_validation.cases import collapse
from granular_validation.core.run import prepare

pytestmark = pytest.mark.needs_build

CUSTOM_REGEXP = PROJECT_DIR / "etc" / "customRegexp"

#: A progress line: t, end time, percent, wall time, time left (None: "unknown")
PROGRESS = re.compile(r"^Progress: t = (\S+) of (\S+) s \((\S+) %\), wall (\S+) s, "
                      r"(?:about (\S+) s left|time left unknown)$", re.M)

#: Columns of granularDiagnostics.dat
DAT_COLUMNS = ("time", "volume", "kineticEnergy", "maxMagU", "yieldedFraction", "capFraction",
               "pMinFraction", "maxI", "deltaT", "illPosedLowFraction", "illPosedHighFraction")

#: The .dat file prints the diagnostics with 12 significant digits (the log with the
#: tutorial's writePrecision, 17): equal to those digits
DIGITS_TOL = 1e-11

#: The log's time names have timePrecision 8 digits
TIME_TOL = 1e-7


def run_collapse(root: Path, name: str, progress_interval: str) -> Path:
    """The column collapse tutorial meshed, initialised and run with progressInterval set."""
    case = prepare(TUTORIALS / "columnCollapse", root / name, collapse.SMALL_SETTINGS)
    # 0.1 s of the suite's collapse, written at 0.05 s (caseSettings' times are in units
    # of sqrt(H0/g), and adjustableRunTime ends on a write time)
    set_entry(case, "system/controlDict", "endTime", "0.1")
    set_entry(case, "system/controlDict", "writeInterval", "0.05")
    path = case / "constant" / "granularProperties"
    path.write_text(path.read_text() + f"\nprogressInterval {progress_interval};\n")
    run(["granularInterFoam"], cwd=case, timeout=600)
    return case


@pytest.fixture(scope="module")
def every_step(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The collapse with a progress line every time step."""
    return run_collapse(tmp_path_factory.mktemp("progress"), "everyStep", "0")


def progress_lines(case: Path) -> list[tuple[float, float, float, float, float | None]]:
    """The progress lines of the case's solver log, as numbers."""
    log = (case / "log.granularInterFoam").read_text()
    return [(float(t), float(end), float(pct), float(wall), None if left == "" else float(left))
            for t, end, pct, wall, left in PROGRESS.findall(log)]


def time_steps(case: Path) -> int:
    """The number of time steps of the case's solver log."""
    return len(re.findall(r"^Time = ", (case / "log.granularInterFoam").read_text(), re.M))


def diagnostics(case: Path) -> np.ndarray:
    """postProcessing/granularDiagnostics/0/granularDiagnostics.dat, one row per step."""
    data = np.loadtxt(case / "postProcessing" / "granularDiagnostics" / "0"
                      / "granularDiagnostics.dat", ndmin=2)
    assert data.shape[1] == len(DAT_COLUMNS)
    return data


def test_progress_every_step(every_step: Path) -> None:
    """progressInterval 0: one line at the start ("unknown"), then one per step up to 100 %."""
    lines = progress_lines(every_step)
    steps = time_steps(every_step)
    assert steps > 100, f"{steps} time steps"
    assert len(lines) == steps + 1

    t, end, pct, wall, left = zip(*lines)
    assert lines[0][:3] == (0.0, 0.1, 0.0) and left[0] is None
    assert all(value is not None and value >= 0 for value in left[1:])
    assert all(b > a for a, b in zip(t, t[1:])), "t does not increase"
    assert all(b >= a for a, b in zip(wall, wall[1:])), "the wall time decreases"
    assert set(end) == {0.1}
    # The share of the simulated time, rounded down to a tenth (t is printed with 8 digits)
    assert all(-1e-6 <= 100*ti/0.1 - p < 0.1 + 1e-6 for ti, p in zip(t, pct))
    assert all(p < 100 for p in pct[:-1])
    assert t[-1] == 0.1 and pct[-1] == 100.0 and left[-1] == 0.0


def test_progress_interval_changes_no_field(every_step: Path, tmp_path: Path) -> None:
    """A long interval logs the first and the last line only, and the fields are the same bytes."""
    case = run_collapse(tmp_path, "longInterval", "1e6")
    lines = progress_lines(case)
    assert len(lines) == 2, lines
    assert lines[0][4] is None and lines[-1][:3] == (0.1, 0.1, 100.0)

    times = sorted((p.name for p in every_step.iterdir() if re.fullmatch(r"[0-9.e+-]+", p.name)
                    and p.name != "0"), key=float)
    assert times and times == sorted((p.name for p in case.iterdir()
                                      if re.fullmatch(r"[0-9.e+-]+", p.name) and p.name != "0"),
                                     key=float)
    for time in times:
        files = sorted(p.relative_to(every_step) for p in (every_step / time).rglob("*")
                       if p.is_file())
        assert files
        for file in files:
            assert (every_step / file).read_bytes() == (case / file).read_bytes(), file


def watch(case: Path) -> dict[str, np.ndarray]:
    """PyFoam's plot watcher over the solver log with etc/customRegexp: the data of each plot."""
    script = Path(sys.executable).parent / "pyFoamPlotWatcher.py"
    if not script.is_file():
        found = shutil.which("pyFoamPlotWatcher.py")
        assert found, "PyFoam's pyFoamPlotWatcher.py not found (pip install PyFoam)"
        script = Path(found)
    log = case / "log.granularInterFoam"
    proc = subprocess.run([sys.executable, str(script), "--solver-not-running-anymore",
                           "--implementation=dummy", "--silent", "--write-files", "--no-default",
                           "--no-auto-customRegexp", f"--regexp-file={CUSTOM_REGEXP}", str(log)],
                          cwd=case, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, (proc.stdout + proc.stderr)[-3000:]
    analyzed = case / "log.granularInterFoam.analyzed"
    data = {}
    for name in ("granularvolume", "granularmotion", "granularrheology",
                 "granularwellposedness", "granularprogress"):
        files = list(analyzed.glob(f"custom*_{name}"))
        assert len(files) == 1, f"PyFoam wrote no data of {name}: {sorted(analyzed.iterdir())}"
        data[name] = np.loadtxt(files[0], ndmin=2)
    return data


def test_custom_regexp_extracts_diagnostics(every_step: Path) -> None:
    """PyFoam reads etc/customRegexp and extracts from the log the values of granularDiagnostics.dat."""
    plots = watch(every_step)
    dat = diagnostics(every_step)
    column = {name: dat[:, i] for i, name in enumerate(DAT_COLUMNS)}
    steps = time_steps(every_step)
    assert len(dat) == steps

    expected = {"granularvolume": ["volume"],
                "granularmotion": ["kineticEnergy", "maxMagU"],
                "granularrheology": ["yieldedFraction", "capFraction", "pMinFraction", "maxI"],
                "granularwellposedness": ["illPosedLowFraction", "illPosedHighFraction"]}
    for plot, names in expected.items():
        values = plots[plot]
        assert values.shape[0] == steps, plot
        np.testing.assert_allclose(values[:, 0], column["time"], rtol=TIME_TOL, atol=0)
        for i, name in enumerate(names, start=1):
            np.testing.assert_allclose(values[:, i], column[name], rtol=DIGITS_TOL, atol=0,
                                       err_msg=name)

    # The relative change since the start: its change from the first step is that of the
    # volume (each volume rounded to 12 digits: 1e-11 of it)
    volume, change = plots["granularvolume"][:, 1], plots["granularvolume"][:, 2]
    np.testing.assert_allclose(change - change[0], volume/volume[0] - 1, rtol=0, atol=2e-11)

    # The progress plot: the percentages, wall times and times left of the log's lines
    lines = progress_lines(every_step)[1:]
    progress = plots["granularprogress"]
    assert progress.shape == (steps, 4)
    np.testing.assert_array_equal(progress[:, 1:], [line[2:] for line in lines])
    np.testing.assert_allclose(progress[:, 0], [line[0] for line in lines], rtol=TIME_TOL, atol=0)
    assert math.isclose(progress[-1, 1], 100.0)
