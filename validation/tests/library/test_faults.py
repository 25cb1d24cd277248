"""A run killed at any moment resumes as if it had never stopped (issue 27).

Each case runs through the tutorial's own ``./Allrun`` (validation skipped), in a copy
with binary writes of 17 digits (granular_validation.qa.faults.prepare), and is compared
with an uninterrupted run of the same copy: every file of the final time folders byte
for byte, and every time series of postProcessing joined over the restarts line for
line (faults.compare_fields, faults.compare_series).
"""

from __future__ import annotations

import dataclasses
import os
import re
import shutil
import signal
import subprocess
import time
from pathlib import Path

import pandas as pd
import pytest

from conftest import set_entry
from granular_validation.core import foamio
from granular_validation.qa import faults

#: The suite's seeded campaign: kills that land, and the configurations they go to
SUITE_KILLS = 15
SUITE_CONFIGS = ("inclinedPlane", "columnCollapse-2", "holyoakeChute38-2")


def _config(name: str, **settings: str) -> faults.Config:
    config = faults.CONFIGS[name]
    return dataclasses.replace(config, settings={**config.settings, **settings})


def _reference(config: faults.Config, root: Path) -> Path:
    case = faults.prepare(config, root / "reference")
    rc, out, _ = faults.run_allrun(case)
    assert rc == 0, out[-3000:]
    return case


def _allrun(case: Path, **kwargs: object) -> tuple[int, str]:
    rc, out, _ = faults.run_allrun(case, **kwargs)
    return rc, out


def _run_to(config: faults.Config, case: Path, end_time: str) -> Path:
    """A fresh copy of ``config`` in ``case`` run to ``end_time`` (its caseSettings),
    then set back to the configuration's endTime, to be run on."""
    faults.prepare(config, case)
    set_entry(case, "system/caseSettings", "endTime", end_time)
    rc, out = _allrun(case)
    assert rc == 0, out[-2000:]
    set_entry(case, "system/caseSettings", "endTime", config.settings["endTime"])
    return case


def _identical(reference: Path, case: Path) -> None:
    differences = faults.compare_fields(reference, case) + faults.compare_series(reference, case)
    assert not differences, differences


def _signal_solver(case: Path, sig: signal.Signals, after: float = 0.0) -> tuple[int, str]:
    """Run the case's Allrun, send ``sig`` to its solver ``after`` seconds after it
    started, and wait for the Allrun's end: (exit status, output)."""
    run = faults.Allrun(case)
    deadline = time.monotonic() + 120
    while not faults.solver_processes(run.sid) and time.monotonic() < deadline:
        time.sleep(0.01)
    time.sleep(after)
    os.kill(faults.solver_processes(run.sid)[0], sig)
    return run.wait()


def _latest(folder: Path) -> Path:
    return faults.time_folders(folder)[-1]


def _cut(path: Path, fraction: float = 0.5) -> None:
    data = path.read_bytes()
    path.write_bytes(data[:int(len(data) * fraction)])


# --------------------------------------------------------------------------------------
# Incomplete times
# --------------------------------------------------------------------------------------


@pytest.mark.needs_build
def test_incomplete_latest_time_is_moved_aside(tmp_path: Path) -> None:
    """The issue's case: the inclined plane run to 4 s, then time 4 left as a run killed
    while it wrote it (half of 4/U, no 4/p_rgh), endTime raised to 6 and Allrun run
    again: it says what is wrong, moves 4 aside (kept, not deleted) and resumes from 3,
    and 6 is the uninterrupted run's to the bit; each run's solver log is kept."""
    config = _config("inclinedPlane", nz="16", nzAir="4", endTime="6", writeInterval="1")
    reference = _reference(config, tmp_path)

    case = _run_to(config, tmp_path / "killed", "4")
    u_size = (case / "4" / "U").stat().st_size
    _cut(case / "4" / "U")
    (case / "4" / "p_rgh").unlink()

    rc, out = _allrun(case)
    assert rc == 0, out[-2000:]
    assert ("Restart: time 4 is incomplete (p_rgh missing, U truncated): moved to "
            "4.incomplete") in out, out[-2000:]
    assert "Restart: resuming from 3" in out
    aside = case / "4.incomplete"
    assert aside.is_dir() and (aside / "U").stat().st_size == u_size // 2
    assert not (aside / "p_rgh").exists() and (aside / "alpha.grains").is_file()
    first = re.search(r"^Time = (\S+)$", (case / "log.granularInterFoam").read_text(), re.M)
    assert first and 3 < float(first.group(1)) < 3.1
    assert "Starting time loop" in (case / "log.granularInterFoam.1").read_text()
    _identical(reference, case)


@pytest.mark.needs_build
def test_time_incomplete_on_one_rank_is_moved_aside_on_every_rank(tmp_path: Path) -> None:
    """The collapse on 2 ranks with rank 1's latest time half written (U cut, p_rgh
    missing): the restart names processor1 and its problems, moves that time aside in
    both processor folders and resumes from the time before, complete on both; the
    final fields of both ranks and of the reconstructed case are the uninterrupted
    run's."""
    config = _config("columnCollapse-2", endTime="1", writeInterval="0.25")
    reference = _reference(config, tmp_path)

    case = _run_to(config, tmp_path / "killed", "0.5")
    latest = _latest(case / "processor1")
    before = faults.time_folders(case / "processor1")[-2].name
    _cut(latest / "U")
    (latest / "p_rgh").unlink()
    shutil.rmtree(case / latest.name)       # not yet reconstructed when it was killed

    rc, out = _allrun(case)
    assert rc == 0, out[-2000:]
    assert (f"Restart: time {latest.name} is incomplete (processor1: p_rgh missing, U "
            f"truncated): moved to processor*/{latest.name}.incomplete") in out, out[-2000:]
    assert f"Restart: resuming from {before}" in out
    for rank in ("processor0", "processor1"):
        assert (case / rank / f"{latest.name}.incomplete").is_dir()
    _identical(reference, case)


@pytest.mark.needs_build
def test_incomplete_reconstructed_time_is_made_again(tmp_path: Path) -> None:
    """A reconstructPar killed while it wrote the case's latest time (its U cut, no
    record): the next Allrun's solver moves that time of the case folder aside (the
    processor folders are complete), and reconstructPar -newTimes makes it again."""
    config = _config("columnCollapse-2", endTime="0.5", writeInterval="0.25")
    reference = _reference(config, tmp_path)
    case = faults.prepare(config, tmp_path / "killed")
    rc, out = _allrun(case)
    assert rc == 0, out[-2000:]
    latest = _latest(case)
    _cut(latest / "U")
    (latest / "uniform" / "writeComplete").unlink()

    rc, out = _allrun(case)
    assert rc == 0, out[-2000:]
    assert (f"Restart: the reconstructed time {latest.name} of the case folder is "
            f"incomplete") in out and f"moved to {latest.name}.incomplete" in out, out[-2000:]
    _identical(reference, case)


@pytest.mark.needs_build
def test_incomplete_start_time_asked_for_stops(tmp_path: Path) -> None:
    """startFrom startTime naming an incomplete time: the solver stops, naming the time,
    what is wrong and what to do; nothing is moved (the user asked for that time)."""
    config = _config("inclinedPlane", nz="8", nzAir="2", endTime="2", writeInterval="1")
    case = faults.prepare(config, tmp_path / "case")
    rc, out = _allrun(case)
    assert rc == 0, out[-2000:]
    (case / "1" / "U").unlink()
    set_entry(case, "system/controlDict", "startFrom", "startTime")
    set_entry(case, "system/controlDict", "startTime", "1")
    proc = subprocess.run(["granularInterFoam"], cwd=case, capture_output=True, text=True,
                          timeout=300)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "The start time 1 (startFrom startTime" in out and "U missing" in out, out[-2000:]
    assert "latestTime" in out
    assert (case / "1").is_dir() and not (case / "1.incomplete").exists()


# --------------------------------------------------------------------------------------
# Logs and series
# --------------------------------------------------------------------------------------


@pytest.mark.needs_build
def test_logs_and_series_are_kept_across_three_restarts(tmp_path: Path) -> None:
    """The collapse run in four segments (three restarts: endTime raised twice, and once a
    run from a time already started from, which writes its series as <name>_<time>.dat
    beside the first): each segment's solver log is kept (log.granularInterFoam.1 to .3
    and log.granularInterFoam), and every series joined over the restarts
    (foamio.read_time_series) is the uninterrupted run's row for row, with no time twice
    and none missing."""
    config = _config("columnCollapse", endTime="1.5", writeInterval="0.25",
                     profileInterval="0.125")
    reference = _reference(config, tmp_path)
    case = faults.prepare(dataclasses.replace(config, settings={**config.settings,
                                                                "endTime": "0.5"}),
                          tmp_path / "segments")
    for end in ("0.5", "1", "1", "1.5"):
        set_entry(case, "system/caseSettings", "endTime", end)
        rc, out = _allrun(case)
        assert rc == 0, out[-2000:]
    logs = foamio.solver_logs(case)
    assert [p.name for p in logs] == ["log.granularInterFoam.1", "log.granularInterFoam.2",
                                      "log.granularInterFoam.3", "log.granularInterFoam"]
    assert all("Starting time loop" in p.read_text() for p in logs)

    # the third segment started where the second ended: two files in that start folder
    second_start = faults.time_folders(case / "postProcessing" / "granularDiagnostics")[-1]
    assert {p.name for p in second_start.iterdir()} >= {"granularDiagnostics.dat",
                                                        f"granularDiagnostics_{second_start.name}.dat"}
    steps = sum(len(re.findall(r"^Time = ", p.read_text(), re.M)) for p in logs)
    for fo, name in (("granularDiagnostics", "granularDiagnostics.dat"),
                     ("granularDiagnostics", "courant.dat"), ("runOut", "depositProfile.dat")):
        joined = foamio.read_time_series(case, fo, name)
        expected = foamio.read_time_series(reference, fo, name)
        assert joined.equals(expected), (fo, name, len(joined), len(expected))
        assert not joined.iloc[:, 0].duplicated().any()
    assert len(foamio.read_time_series(case, "granularDiagnostics", "courant.dat")) == steps
    _identical(reference, case)


@pytest.mark.needs_build
def test_restart_from_every_write_is_bit_for_bit(tmp_path: Path) -> None:
    """The collapse resumed from each of its first five written times (a copy with the
    later times removed, ./Allrun again) ends with the uninterrupted run's fields and
    series, byte for byte. From its second write (0.0090304 s) the outlet has inflow:
    there a restart differed from 1e-16 at its first step to 7e-4 in U at the end,
    until the solver evaluated the velocity's conditions at a restart (the outlet's
    inflow fraction is not written)."""
    config = faults.CONFIGS["columnCollapse"]
    reference = _reference(config, tmp_path)
    written = faults.time_folders(reference)[1:6]
    assert len(written) == 5
    for start in written:
        case = tmp_path / f"from{start.name}"
        shutil.copytree(reference, case, symlinks=True)
        for later in faults.time_folders(case):
            if float(later.name) > float(start.name):
                shutil.rmtree(later)
        rc, out = _allrun(case)
        assert rc == 0, out[-2000:]
        assert f"Create mesh for time = {start.name}" in foamio.solver_logs(case)[-1].read_text()
        differences = faults.compare_fields(reference, case)
        assert not differences, (start.name, differences)


def test_join_restarts_drops_the_overlap_and_a_cut_last_line(tmp_path: Path) -> None:
    """A run killed at t = 0.35 while it wrote a row, resumed from 0.2: the joined series
    keeps the first run's rows before 0.2 and the second's from it, and leaves out the
    first run's cut last line; a row being written at the end of the last file (no
    newline yet) is left out too, not read as a number cut short."""
    first = tmp_path / "postProcessing" / "diag" / "0"
    second = tmp_path / "postProcessing" / "diag" / "0.2"
    first.mkdir(parents=True)
    second.mkdir(parents=True)
    (first / "d.dat").write_text("# Time\tv\n0.1\t1\n0.2\t2\n0.3\t3\n0.35\t3.")
    (second / "d.dat").write_text("# Time\tv\n0.3\t30\n0.4\t40\n")
    joined = foamio.read_time_series(tmp_path, "diag", "d.dat")
    assert joined["Time"].tolist() == [0.1, 0.2, 0.3, 0.4]
    assert joined["v"].tolist() == [1, 2, 30, 40]
    (second / "d.dat").write_text("# Time\tv\n0.3\t30\n0.4\t4")   # 40 being written
    joined = foamio.read_time_series(tmp_path, "diag", "d.dat")
    assert joined["Time"].tolist() == [0.1, 0.2, 0.3] and joined["v"].tolist() == [1, 2, 30]


def test_join_restarts_keeps_a_later_run_that_started_earlier(tmp_path: Path) -> None:
    """A run from 0.3 killed at 0.4 whose start time was then found damaged, so that the
    next run resumed from 0.2 and ran to the end (the 2-rank collapse of the fault
    campaign): the folders in time order are 0, 0.2, 0.3, yet the series is complete:
    the run from 0.3 replaces rows only over its own range, and the rows of the run from
    0.2 beyond it stay (the join that dropped every row after the killed run lost the
    last rows of the run)."""
    base = tmp_path / "postProcessing" / "diag"
    for start, text in (("0", "0.1\t1\n0.2\t2\n0.3\t3\n0.4\t4\n0.5\t5\n"),
                        ("0.3", "0.4\t40\n"),
                        ("0.2", "0.3\t300\n0.4\t400\n0.5\t500\n0.6\t600\n")):
        (base / start).mkdir(parents=True)
        (base / start / "d.dat").write_text("# Time\tv\n" + text)
    joined = foamio.read_time_series(tmp_path, "diag", "d.dat")
    assert joined["Time"].tolist() == [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]
    assert joined["v"].tolist() == [1, 2, 300, 40, 500, 600]
    # Two runs from the same time: the second (d_0.2.dat) is the later one
    (base / "0.2" / "d_0.2.dat").write_text("# Time\tv\n0.3\t3000\n")
    joined = foamio.read_time_series(tmp_path, "diag", "d.dat")
    assert joined["v"].tolist() == [1, 2, 3000, 40, 500, 600]


def test_solver_logs_in_the_order_they_ran(tmp_path: Path) -> None:
    """runApplication keeps log.APP.1, log.APP.2 (failed: log.APP.2.failed)...; the
    latest is log.APP: foamio.solver_logs gives them in that order, numbers as numbers."""
    for name in ("log.granularInterFoam", "log.granularInterFoam.10",
                 "log.granularInterFoam.2.failed", "log.granularInterFoam.1",
                 "log.granularInterFoam.analyzed", "log.blockMesh"):
        (tmp_path / name).write_text("")
    assert [p.name for p in foamio.solver_logs(tmp_path)] == [
        "log.granularInterFoam.1", "log.granularInterFoam.2.failed",
        "log.granularInterFoam.10", "log.granularInterFoam"]


# --------------------------------------------------------------------------------------
# Pre-processing killed
# --------------------------------------------------------------------------------------


@pytest.mark.needs_build
def test_killed_setfields_and_decomposepar_are_run_again(tmp_path: Path) -> None:
    """A setFields killed while it wrote 0 (its log without its end, 0/alpha.grains cut)
    and a decomposePar killed while it wrote processor1 (likewise): the next Allrun says
    so, makes 0 afresh from 0.orig and decomposes again (-force), and the run is the
    uninterrupted one."""
    config = _config("columnCollapse-2", endTime="0.5", writeInterval="0.25")
    reference = _reference(config, tmp_path)
    case = faults.prepare(config, tmp_path / "killed")
    # Mesh, fields and decomposition as Allrun makes them, then the run stopped
    set_entry(case, "system/caseSettings", "endTime", "0.5")
    rc, out = _allrun(case)
    assert rc == 0, out[-2000:]
    for time_folder in faults.time_folders(case)[1:]:
        shutil.rmtree(time_folder)
    for rank in ("processor0", "processor1"):
        shutil.rmtree(case / rank)
    shutil.rmtree(case / "postProcessing")
    # setFields killed
    log = case / "log.setFields"
    log.write_text(log.read_text().split("End")[0])
    _cut(case / "0" / "alpha.grains")
    rc, out = _allrun(case)
    assert rc == 0, out[-2000:]
    assert "setFields did not complete" in out and "0 made afresh from 0.orig" in out
    _identical(reference, case)

    # decomposePar killed while it wrote processor1, on a fresh run of the same case
    for time_folder in faults.time_folders(case)[1:]:
        shutil.rmtree(time_folder)
    shutil.rmtree(case / "postProcessing")
    log = case / "log.decomposePar"
    log.write_text(log.read_text().split("End")[0])
    for rank in ("processor0", "processor1"):
        for p in faults.time_folders(case / rank)[1:]:
            shutil.rmtree(p)
    _cut(case / "processor1" / "0" / "U")
    rc, out = _allrun(case)
    assert rc == 0, out[-2000:]
    assert "decomposePar did not complete" in out
    _identical(reference, case)


# --------------------------------------------------------------------------------------
# A full disk
# --------------------------------------------------------------------------------------


def _limited(limit_bytes: int):
    import resource

    def set_limit() -> None:
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit_bytes, limit_bytes))
    return set_limit


@pytest.mark.needs_build
def test_file_size_limit_stops_the_run_clearly_and_it_resumes(tmp_path: Path) -> None:
    """The chute (serial, written in ascii: U 290 kB, the log of a write interval 50 kB)
    under a file-size limit of 160 KiB (ulimit -f) from its second write on: the run
    stops (exit 1, not a kill by SIGXFSZ) with the solver's message naming the time, the
    file cut (the first over the limit), the disk and the limit, and the Allrun's naming
    the limit; that time has no record. With the limit lifted, Allrun resumes from the
    latest complete time and ends as the uninterrupted run."""
    config = _config("holyoakeChute38", endTime="0.15", writeInterval="0.05")
    reference = faults.prepare(config, tmp_path / "reference")
    faults.set_write_format(reference, "ascii")
    rc, out = _allrun(reference)
    assert rc == 0, out[-2000:]
    # the mesh and the first write without the limit
    case = faults.prepare(config, tmp_path / "limited")
    faults.set_write_format(case, "ascii")
    set_entry(case, "system/caseSettings", "endTime", "0.05")
    rc, out = _allrun(case)
    assert rc == 0, out[-2000:]
    set_entry(case, "system/caseSettings", "endTime", "0.15")
    limit = 160 * 1024
    assert (case / "0.05" / "U").stat().st_size > limit

    proc = subprocess.run(["./Allrun"], cwd=case, env=faults.environment(), text=True,
                          capture_output=True, preexec_fn=_limited(limit), timeout=600)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 1, out[-3000:]
    assert "Could not write time 0.1" in out and re.search(r"\S+ truncated", out), out[-3000:]
    assert re.search(r"disk \S+ mounted on \S+: \d+ MiB free of \d+ MiB", out), out[-3000:]
    assert "file-size limit (ulimit -f) 160 KiB" in out
    assert "A file-size limit is set (ulimit -f" in out
    assert not (case / "0.1" / "uniform" / "writeComplete").exists()

    rc, out = _allrun(case)
    assert rc == 0, out[-2000:]
    assert "Restart: time 0.1 is incomplete" in out and "Restart: resuming from 0.05" in out
    _identical(reference, case)


def _unshare_works() -> bool:
    if shutil.which("unshare") is None:
        return False
    proc = subprocess.run(["unshare", "--user", "--map-root-user", "--mount", "sh", "-c",
                           "mount -t tmpfs -o size=1m tmpfs /tmp"],
                          capture_output=True, timeout=30)
    return proc.returncode == 0


@pytest.mark.needs_build
def test_full_filesystem_stops_the_run_clearly_and_it_resumes(tmp_path: Path) -> None:
    """The case on a filesystem with 1 MiB to spare (a tmpfs in a user and mount
    namespace), which fills while the solver writes: the run stops with exit 1, the Allrun naming the full
    disk (tmpfs, its mount point); copied to a disk with room, Allrun resumes from the
    latest complete time and ends as the uninterrupted run."""
    if not _unshare_works():
        pytest.skip("unshare --user --mount with a tmpfs is not permitted here")
    config = _config("inclinedPlane", nz="64", nzAir="16", nx="8", endTime="1",
                     writeInterval="0.05")
    reference = _reference(config, tmp_path)
    case = _run_to(config, tmp_path / "full", "0.05")     # mesh and the first write
    mount = tmp_path / "small"
    mount.mkdir()
    back = tmp_path / "back"
    size_kib = int(subprocess.run(["du", "-sk", str(case)], capture_output=True, text=True,
                                  check=True).stdout.split()[0]) + 1024
    script = (f"mount -t tmpfs -o size={size_kib}k tmpfs {mount} && cp -a {case} {mount}/case && "
              f"(cd {mount}/case && ./Allrun > {tmp_path}/full.out 2>&1; echo $? > {tmp_path}/rc); "
              f"cp -a {mount}/case {back}")
    proc = subprocess.run(["unshare", "--user", "--map-root-user", "--mount", "sh", "-c", script],
                          env=faults.environment(), capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    out = (tmp_path / "full.out").read_text()
    assert (tmp_path / "rc").read_text().strip() == "1", out[-3000:]
    assert re.search(r"The disk holding \S+ is full: tmpfs mounted on \S+", out), out[-3000:]

    rc, out = _allrun(back)
    assert rc == 0, out[-2000:]
    assert "Restart: time" in out and "is incomplete" in out
    _identical(reference, back)


# --------------------------------------------------------------------------------------
# Kills
# --------------------------------------------------------------------------------------


@pytest.mark.needs_build
def test_killed_solver_reports_the_signal(tmp_path: Path) -> None:
    """A solver killed by SIGKILL: the Allrun says it was killed and how to resume."""
    case = faults.prepare(_config("inclinedPlane"), tmp_path / "case")
    rc, out = _signal_solver(case, signal.SIGKILL)
    assert rc == 137, out[-2000:]
    assert "was killed (SIGKILL" in out and "Run ./Allrun again" in out, out[-2000:]
    assert (case / "log.granularInterFoam.failed").is_file()


@pytest.mark.needs_build
def test_stop_at_write_now_signal_stops_and_resumes(tmp_path: Path) -> None:
    """OpenFOAM's stopAtWriteNowSignal (SIGUSR1 here, as a batch system's warning): the
    solver writes the current time and stops with exit 0; the Allrun says the run
    stopped on a signal before its end time and exits 1; run again, it resumes from
    that time (complete, recorded) and runs to the end time, OpenFOAM's writes then
    counted from the time it resumed from (doc/restarts.md)."""
    config = _config("inclinedPlane", nz="64", nzAir="16", endTime="60", writeInterval="20")
    case = faults.prepare(config, tmp_path / "case")
    path = case / "system" / "controlDict"
    path.write_text(path.read_text() + "\nOptimisationSwitches { stopAtWriteNowSignal 10; }\n")
    rc, out = _signal_solver(case, signal.SIGUSR1, after=0.3)
    assert rc == 1, out[-2000:]
    assert "stopped on a signal (stopAtWriteNowSignal) before its end time" in out, out[-2000:]
    stopped = _latest(case)
    assert 0 < float(stopped.name) < 20 and (stopped / "uniform" / "writeComplete").is_file()

    rc, out = _allrun(case)
    assert rc == 0, out[-2000:]
    assert "Restart:" not in out
    log = (case / "log.granularInterFoam").read_text()
    steps = [float(t) for t in re.findall(r"^Time = (\S+)$", log, re.M)]
    assert steps and float(stopped.name) < steps[0] < float(stopped.name) + 0.1
    assert abs(steps[-1] - 60) < 0.1
    written = [float(p.name) for p in faults.time_folders(case)]
    assert any(abs(t - (float(stopped.name) + 20)) < 1e-6 for t in written), written


@pytest.mark.needs_build
def test_seeded_kills_resume_bit_for_bit(tmp_path: Path) -> None:
    """The suite's share of the seeded fault injection (scripts/fault-injection runs at
    least 100 kills, validation/RELIABILITY.md): at least 15 kills that land (SIGKILL to
    the job, SIGTERM to the solver or mpirun, SIGKILL to a rank, kills timed on a write,
    and writes left cut or removed) on the inclined plane, the collapse and the chute on
    2 ranks, seed 27. No resume fails, every trial ends with the uninterrupted run's
    fields and series (fieldAverage's averages within faults.MEAN_TOLERANCE, 1e-12)."""
    campaign = faults.run_campaign([faults.CONFIGS[c] for c in SUITE_CONFIGS], SUITE_KILLS,
                                   seed=faults.DEFAULT_SEED, scratch=tmp_path)
    counts = campaign.counts()
    table = campaign.trial_table().to_string() if campaign.trials else ""
    assert counts["kills landed"] >= SUITE_KILLS, counts
    assert counts["failed resumes"] == 0, (counts, table)
    assert counts["identical"] == counts["trials"], (counts, table)
    kinds = set(pd.DataFrame([dataclasses.asdict(k) for k in campaign.kills])["kind"])
    assert kinds >= {"job", "write"}, kinds
