"""Seeded fault injection of runs and restarts: ``granular-validate faults``.

A tutorial, shortened (:data:`CONFIGS`: the inclined plane serial, the column collapse
and the chute serial and on 2 ranks), runs once uninterrupted (the reference); then, in
fresh copies (trials), its own ``./Allrun`` is killed at seeded random moments and run
again, as a user resumes a killed run, until it completes. Each trial is then compared
with the reference:

* every file of the final time folder (of each processor folder and of the
  reconstructed case in parallel) byte for byte (``cmp``): the fields are written in
  binary with 17 digits and a restart takes the steps of the run it resumes, so that any
  difference is a defect;
* every time series of ``postProcessing`` (a function object's or the solver's ``.dat``
  files), joined over the restarts by :func:`granular_validation.core.foamio.read_time_series`,
  row for row; and the outputs written at write times (sets) file by file.

The kinds of kill (:data:`KILLS`), drawn with the moments from the seed:

* ``job``: SIGKILL to the whole Allrun (its process group: a job cancelled, a node
  lost), at a random moment of its run (meshing, checks, decomposition, the solver);
* ``solver-term``: SIGTERM to the solver (to mpirun in parallel, which forwards it and
  kills the ranks within a second) at a random moment of its run;
* ``rank``: SIGKILL to one rank of a parallel run (mpirun then stops the others);
* ``write``: SIGKILL to the whole Allrun a few milliseconds after a new time folder
  appears, while the solver writes it;
* ``writer``: SIGKILL to the whole Allrun at a random moment of the solver's run, then
  the latest time's files left as a killed writer leaves them (of one rank in parallel):
  a file cut at a random byte, a file removed, the record of the complete write
  (``uniform/writeComplete``) removed, or uniform/time cut.

A kill "lands" when the run was still going when the signal came. A resume fails when
an Allrun after a kill exits with an error that no kill of this module caused; a trial
is identical when its final fields and series are the reference's.

Usage::

    granular-validate faults [--kills 120] [--seed 27] [--configs NAME ...]
        [--csv kills.csv] [--keep DIR]

prints every kill and every trial, and the counts; exit status 1 when a resume failed or
a trial differs from its reference.
"""

from __future__ import annotations

import argparse
import filecmp
import os
import random
import re
import shutil
import signal
import subprocess
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path

import pandas as pd

from ..cases import collapse
from ..core import foamio, paths
from ..core.caseinfo import set_entry
from ..core.run import RUN_OUTPUTS

TUTORIALS_DIR = paths.TUTORIALS_DIR

#: Environment variable that makes a tutorial's Allrun skip its validation step
SKIP_VALIDATION = "GRANULAR_SKIP_VALIDATION"

#: Seed of the report's campaign and of the suite's
DEFAULT_SEED = 27

#: The kinds of kill
KILLS = ("job", "solver-term", "rank", "write", "writer")

#: The kinds of damage a killed writer leaves (``writer`` kills)
DAMAGES = ("truncate", "remove", "unrecord", "time")

#: Wall-clock limit of one Allrun [s]
ALLRUN_TIMEOUT = 600.0


@dataclass(frozen=True)
class Config:
    """A tutorial shortened for kills: its caseSettings and its number of ranks."""

    name: str
    tutorial: str
    ranks: int
    settings: dict[str, str] = field(default_factory=dict)


#: The configurations: a few dozen writes in a few seconds each
CONFIGS: dict[str, Config] = {c.name: c for c in (
    Config("inclinedPlane", "inclinedPlane", 1,
           {"nz": "64", "nzAir": "16", "endTime": "12", "writeInterval": "0.2"}),
    Config("columnCollapse", "columnCollapse", 1,
           {**collapse.SMALL_SETTINGS, "dx": "0.001", "endTime": "2",
            "writeInterval": "0.1", "profileInterval": "0.05"}),
    Config("columnCollapse-2", "columnCollapse", 2,
           {**collapse.SMALL_SETTINGS, "dx": "0.001", "endTime": "2",
            "writeInterval": "0.1", "profileInterval": "0.05"}),
    Config("holyoakeChute38", "holyoakeChute38", 1,
           {"nx": "40", "ny": "8", "nzIn": "6", "nzAir": "4", "endTime": "1",
            "writeInterval": "0.05", "averageStart": "0"}),
    Config("holyoakeChute38-2", "holyoakeChute38", 2,
           {"nx": "40", "ny": "8", "nzIn": "6", "nzAir": "4", "endTime": "1",
            "writeInterval": "0.05", "averageStart": "0"}),
)}


@dataclass
class Kill:
    """One kill of a trial and what followed it."""

    config: str
    trial: int
    kind: str
    delay: float          #: [s] after the Allrun started (after the write, for write)
    landed: bool          #: the run was still going when the signal came
    during: str           #: what ran when it landed (the application, or "checks")
    damage: str           #: what a writer kill left, else ""
    resumed: bool = True  #: the next Allrun did not fail on its own


@dataclass
class Trial:
    """One trial: its kills, its Allruns, and its comparison with the reference."""

    config: str
    trial: int
    seed: int
    kills: int = 0
    landed: int = 0
    segments: int = 0
    completed: bool = False
    identical: bool = False       #: fields and series the reference's (averages: see below)
    bitwise: bool = False         #: every file of the final times byte for byte
    largest_average_difference: float = 0.0   #: of fieldAverage's averages (MEAN_TOLERANCE)
    differences: list[str] = field(default_factory=list)
    message: str = ""


# --------------------------------------------------------------------------------------
# Cases
# --------------------------------------------------------------------------------------


def prepare(config: Config, case: Path) -> Path:
    """A fresh copy of the configuration's tutorial in ``case``: its settings, its ranks
    and binary writes of 17 digits."""
    shutil.copytree(TUTORIALS_DIR / config.tutorial, case, ignore=RUN_OUTPUTS)
    for key, value in config.settings.items():
        set_entry(case, "system/caseSettings", key, value)
    set_entry(case, "system/decomposeParDict", "numberOfSubdomains", str(config.ranks))
    set_write_format(case, "binary")
    return case


def set_write_format(case: Path, fmt: str) -> None:
    """controlDict's writeFormat, with writePrecision 17. Edited as text, as the one
    exception to caseinfo.set_entry: foamDictionary -set would freeze the caseSettings
    values controlDict takes (endTime...), which the restarts change."""
    path = case / "system" / "controlDict"
    text = path.read_text()
    for key, value in (("writeFormat", fmt), ("writePrecision", "17")):
        text, n = re.subn(rf"^{key}\s+\S+;", f"{key} {value};", text, flags=re.M)
        if n != 1:
            raise ValueError(f"{path}: no single '{key} ...;' line to set")
    path.write_text(text)


def environment() -> dict[str, str]:
    """The Allrun's environment: no validation step, mpirun allowed as root."""
    return {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
            **os.environ, SKIP_VALIDATION: "1"}


class Allrun:
    """``./Allrun`` of a case started in a session of its own, its output in a file (a
    pipe nobody reads while a kill waits could fill and block it)."""

    def __init__(self, case: Path, **popen: object) -> None:
        self.case = case
        self._out = tempfile.TemporaryFile(mode="w+", errors="replace")
        self.start = time.monotonic()
        self.proc = subprocess.Popen(["./Allrun"], cwd=case, env=environment(),
                                     stdout=self._out, stderr=subprocess.STDOUT, text=True,
                                     start_new_session=True, **popen)

    @property
    def sid(self) -> int:
        return self.proc.pid

    def poll(self) -> int | None:
        return self.proc.poll()

    def wait(self, timeout: float = ALLRUN_TIMEOUT) -> tuple[int, str]:
        """Wait for its end (its whole session killed at ``timeout``): (exit status,
        output)."""
        try:
            rc = self.proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            kill_session(self.sid)
            rc = self.proc.wait()
            self._out.write(f"\n(killed after {timeout:g} s)\n")
        kill_session(self.sid)      # what it left running (mpirun's ranks)
        self._out.seek(0)
        output = self._out.read()
        self._out.close()
        return rc, output


def run_allrun(case: Path, timeout: float = ALLRUN_TIMEOUT, **popen: object
               ) -> tuple[int, str, float]:
    """Run ``./Allrun`` in ``case`` to its end: (exit status, output, wall time)."""
    run = Allrun(case, **popen)
    rc, output = run.wait(timeout)
    return rc, output, time.monotonic() - run.start


def time_folders(folder: Path) -> list[Path]:
    """The time folders of ``folder`` (numeric names), by time."""
    return [folder / name for name in foamio.time_dirs(folder)] if folder.is_dir() else []


def result_folders(case: Path) -> list[Path]:
    """The folders that hold a run's times: the case, and its processor folders."""
    return [case, *sorted(case.glob("processor[0-9]*"))]


# --------------------------------------------------------------------------------------
# Processes
# --------------------------------------------------------------------------------------


def session_processes(sid: int) -> list[tuple[int, list[str]]]:
    """(pid, command line) of the live processes of a session: an Allrun started in a
    session of its own, and everything it started (mpirun's ranks, which mpirun puts in
    process groups of their own, included)."""
    found = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
            fields = stat[stat.rindex(")") + 2:].split()
            if fields[0] == "Z" or int(fields[3]) != sid:
                continue
            argv = (entry / "cmdline").read_bytes().split(b"\0")
        except (OSError, ValueError, IndexError):
            continue
        found.append((int(entry.name), [a.decode(errors="replace") for a in argv if a]))
    return found


def kill_session(sid: int) -> None:
    """SIGKILL to every process of a session (a job killed as a batch system kills
    one): the leader's process group at once, then the rest (mpirun's ranks, processes
    forked meanwhile) until none is left."""
    if not session_processes(sid):
        return
    try:
        os.killpg(sid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    for _ in range(100):
        left = session_processes(sid)
        if not left:
            return
        for pid, _argv in left:
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        time.sleep(0.01)


def _program(argv: list[str]) -> str:
    return Path(argv[0]).name if argv else ""


def solver_processes(sid: int, solver: str = "granularInterFoam") -> list[int]:
    """The solver's processes of a session (its ranks in parallel)."""
    return sorted(pid for pid, argv in session_processes(sid) if _program(argv) == solver)


def activity(sid: int) -> str:
    """What a session runs: an OpenFOAM application, mpirun, or 'checks' (the Allrun's
    Python checks and shell)."""
    programs = {_program(argv) for _, argv in session_processes(sid)}
    for name in ("granularInterFoam", "reconstructPar", "decomposePar", "setFields",
                 "blockMesh", "gmshToFoam", "gmsh", "changeDictionary", "granularCheckCase",
                 "foamDictionary", "mpirun"):
        if name in programs:
            return name
    return "checks"


# --------------------------------------------------------------------------------------
# Damage left by a killed writer
# --------------------------------------------------------------------------------------


def damage_latest(case: Path, rng: random.Random) -> str:
    """Leave the latest time folder after the initial one (of a random processor folder
    in parallel) as a killed writer leaves it: one of :data:`DAMAGES`; what was done, or
    "" when there is no such folder."""
    folders = [f for f in result_folders(case)[1:] or [case] if len(time_folders(f)) > 1]
    if not folders:
        return ""
    folder = rng.choice(folders)
    latest = time_folders(folder)[-1]
    files = sorted(p for p in latest.rglob("*") if p.is_file())
    if not files:
        return ""
    kind = rng.choice(DAMAGES)
    where = latest.relative_to(case)
    if kind == "unrecord":
        record = latest / "uniform" / "writeComplete"
        if record.is_file():
            record.unlink()
            return f"{where}/uniform/writeComplete removed"
        kind = "remove"
    if kind == "time":
        target = latest / "uniform" / "time"
        if target.is_file():
            target.write_bytes(target.read_bytes()[:rng.randrange(max(target.stat().st_size, 1))])
            return f"{where}/uniform/time cut"
        kind = "truncate"
    target = rng.choice(files)
    if kind == "remove":
        target.unlink()
        return f"{target.relative_to(case)} removed"
    size = target.stat().st_size
    cut = rng.randrange(max(size, 1))
    with open(target, "r+b") as stream:
        stream.truncate(cut)
    return f"{target.relative_to(case)} cut at {cut} of {size} bytes"


# --------------------------------------------------------------------------------------
# A trial
# --------------------------------------------------------------------------------------


def new_time_folder(folder: Path, known: set[str]) -> bool:
    """Whether a time folder not in ``known`` appeared in ``folder`` (added to it)."""
    try:
        names = {e.name for e in os.scandir(folder) if e.is_dir()}
    except OSError:
        return False
    new = {n for n in names - known if foamio.time_value(n) is not None}
    known |= names
    return bool(new)


def _sleep_unless_done(proc: subprocess.Popen, seconds: float) -> float:
    """Sleep ``seconds``, or until ``proc`` ends: the time slept."""
    start = time.monotonic()
    end = start + seconds
    while time.monotonic() < end and proc.poll() is None:
        time.sleep(min(0.005, max(end - time.monotonic(), 0.0)))
    return time.monotonic() - start


def _kill(run: Allrun, kind: str, delay: float, rng: random.Random
          ) -> tuple[bool, str, float]:
    """Send the kill of ``kind`` to the running Allrun ``run``: (landed, what ran when
    it landed, the delay)."""
    proc, case = run.proc, run.case
    pgid = run.sid
    if kind == "job":
        waited = _sleep_unless_done(proc, delay)
        during = activity(pgid)
        if proc.poll() is not None:
            return False, "", waited
        kill_session(pgid)
        return True, during, waited

    # The others wait for the solver (its ranks) to run
    deadline = time.monotonic() + ALLRUN_TIMEOUT
    while not solver_processes(pgid):
        if proc.poll() is not None or time.monotonic() > deadline:
            return False, "", 0.0
        time.sleep(0.002)

    if kind == "writer":
        waited = _sleep_unless_done(proc, delay)
        if proc.poll() is not None:
            return False, "", waited
        kill_session(pgid)
        return True, "granularInterFoam", waited

    if kind == "write":
        folder = case / "processor0" if (case / "processor0").is_dir() else case
        known: set[str] = set()
        new_time_folder(folder, known)
        while not new_time_folder(folder, known):
            if proc.poll() is not None or time.monotonic() > deadline:
                return False, "", 0.0
            time.sleep(0.0002)
        time.sleep(delay)
        if proc.poll() is not None:
            return False, "", delay
        kill_session(pgid)
        return True, "granularInterFoam (writing)", delay

    waited = _sleep_unless_done(proc, delay)
    ranks = solver_processes(pgid)
    mpirun = [pid for pid, argv in session_processes(pgid)
              if _program(argv) in ("mpirun", "orterun")]
    if proc.poll() is not None or not ranks:
        return False, "", waited
    try:
        if kind == "solver-term":
            os.kill((mpirun or ranks)[0], signal.SIGTERM)
        else:  # rank
            os.kill(rng.choice(ranks), signal.SIGKILL)
    except ProcessLookupError:
        return False, "", waited
    return True, "granularInterFoam", waited


def run_trial(config: Config, case: Path, seed: int, n_kills: int, reference_wall: float,
              solver_wall: float, trial: int = 0,
              report: Callable[[Kill], None] | None = None) -> tuple[Trial, list[Kill]]:
    """A fresh copy of ``config`` in ``case``, its Allrun killed ``n_kills`` times (seeded
    kinds and moments) and run again each time, then to its end."""
    rng = random.Random(seed)
    kinds = [k for k in KILLS if config.ranks > 1 or k != "rank"]
    plan = [rng.choice(kinds) for _ in range(n_kills)]
    prepare(config, case)
    result = Trial(config.name, trial, seed)
    kills: list[Kill] = []
    pending: Kill | None = None   # the last kill, until an Allrun after it tells

    def settle(kill: Kill | None, resumed: bool) -> None:
        if kill is not None:
            kill.resumed = resumed
            if report:
                report(kill)

    while result.segments < n_kills + 5:
        result.segments += 1
        run = Allrun(case)
        if len(kills) < len(plan):
            kind = plan[len(kills)]
            if kind == "write":
                delay = rng.uniform(0.0, 0.003)
            elif kind == "job":
                delay = rng.uniform(0.0, reference_wall)
            else:
                delay = rng.uniform(0.0, solver_wall)
            landed, during, used = _kill(run, kind, delay, rng)
            returncode, output = run.wait()
            damage = damage_latest(case, rng) if landed and kind == "writer" else ""
            kill = Kill(config.name, trial, kind, round(used, 4), landed, during, damage)
            kills.append(kill)
            result.kills += 1
            # The Allrun after the last kill ran until this kill or to its end
            settle(pending, landed or returncode == 0)
            pending = None
            if landed:
                pending = kill
                continue
            settle(kill, returncode == 0)
        else:
            returncode, output = run.wait()
            settle(pending, returncode == 0)
            pending = None
        if returncode != 0:
            result.message = output[-3000:]
            for log in sorted(case.glob("log.*.failed")):
                result.message += (f"\n--- {log.name}\n"
                                   + log.read_text(errors="replace")[-2000:])
            break
        result.completed = True
        break
    settle(pending, result.completed)
    result.landed = sum(k.landed for k in kills)
    return result, kills


# --------------------------------------------------------------------------------------
# Comparison with the reference
# --------------------------------------------------------------------------------------


#: The relative difference allowed in the time averages of OpenFOAM's fieldAverage
#: (``<field>Mean``, ``<field>Prime2Mean``) after a restart: fieldAverage keeps its
#: averaging time in uniform/functionObjects/functionObjectProperties with fewer digits
#: than the run has it (0.15 where the run had summed its steps to
#: 0.15000000000000002), so the first average after a restart weighs the step at
#: 1e-16 from the run that was stopped; the solver's own fields stay identical
MEAN_TOLERANCE = 1e-12


def _is_average(name: str) -> bool:
    return name.endswith("Mean")


def average_difference(a: Path, b: Path) -> float:
    """The largest difference of two fields' values (cells and patches) over the largest
    value."""
    import numpy as np
    from foamlib import FoamFieldFile

    def values(path: Path) -> list[np.ndarray]:
        field = FoamFieldFile(path)
        arrays = [np.asarray(field.internal_field, dtype=float)]
        for patch in field.boundary_field.values():
            if isinstance(patch, dict) and "value" in patch:
                arrays.append(np.asarray(patch["value"], dtype=float))
        return arrays

    x, y = values(a), values(b)
    if [v.shape for v in x] != [v.shape for v in y]:
        return float("inf")
    scale = max(float(np.max(np.abs(v))) if v.size else 0.0 for v in x) or 1.0
    return max(float(np.max(np.abs(u - v))) if u.size else 0.0 for u, v in zip(x, y)) / scale


def compare_fields(reference: Path, case: Path,
                   averages: list[tuple[str, float]] | None = None) -> list[str]:
    """The files of the final time folders (the case's and each processor folder's) that
    are not the reference's byte for byte, or are missing on either side; a time average
    (:data:`MEAN_TOLERANCE`) that differs within its tolerance goes to ``averages``
    (name, relative difference) instead."""
    differences = []
    for ref_folder in result_folders(reference):
        folder = case / ref_folder.relative_to(reference)
        ref_times = time_folders(ref_folder)
        if not ref_times:
            continue
        times = time_folders(folder)
        if not times or times[-1].name != ref_times[-1].name:
            differences.append(f"{folder.relative_to(case)}: latest time "
                               f"{times[-1].name if times else 'none'}, reference "
                               f"{ref_times[-1].name}")
            continue
        ref_files = {p.relative_to(ref_times[-1]) for p in ref_times[-1].rglob("*") if p.is_file()}
        files = {p.relative_to(times[-1]) for p in times[-1].rglob("*") if p.is_file()}
        for name in sorted(ref_files | files):
            a, b = ref_times[-1] / name, times[-1] / name
            if a.is_file() and b.is_file() and filecmp.cmp(a, b, shallow=False):
                continue
            where = str(b.relative_to(case))
            if a.is_file() and b.is_file() and _is_average(name.name):
                diff = average_difference(a, b)
                if diff <= MEAN_TOLERANCE:
                    if averages is not None:
                        averages.append((where, diff))
                    continue
                where += f" (relative difference {diff:.2e})"
            differences.append(where)
    return differences


def _series_files(reference: Path) -> tuple[list[tuple[str, str]], list[Path]]:
    """The time series of the reference's postProcessing (function object, file), and its
    files written at write times (relative to the case)."""
    series, at_times = [], []
    base = reference / "postProcessing"
    for fo in sorted(p for p in base.iterdir() if p.is_dir()) if base.is_dir() else []:
        times = time_folders(fo)
        if len(times) == 1 and times[0].name == foamio.time_dirs(reference)[0]:
            series += [(fo.name, p.name) for p in sorted(times[0].iterdir()) if p.is_file()]
        else:
            at_times += [p.relative_to(reference) for t in times for p in sorted(t.rglob("*"))
                         if p.is_file()]
    return series, at_times


def compare_series(reference: Path, case: Path) -> list[str]:
    """The series of postProcessing joined over the restarts that are not the reference's
    line for line, and the files written at write times that differ."""
    differences = []
    series, at_times = _series_files(reference)
    for fo, name in series:
        try:
            a = read_series_lines(reference, fo, name)
            b = read_series_lines(case, fo, name)
        except foamio.FoamOutputError as err:
            differences.append(f"postProcessing/{fo}/*/{name}: {err}")
            continue
        if not a.equals(b):
            differences.append(f"postProcessing/{fo}/*/{name}: {len(b)} rows against "
                               f"{len(a)} of the reference, or other values")
    for path in at_times:
        if not ((case / path).is_file() and filecmp.cmp(reference / path, case / path,
                                                        shallow=False)):
            differences.append(str(path))
    return differences


def read_series_lines(case: Path, fo: str, name: str) -> pd.DataFrame:
    """A time series of any layout (a ``.dat`` file, probes, depositProfile's profiles)
    as (time, the rest of the line as written), joined over its restarts as the readers
    join theirs (:func:`granular_validation.core.foamio.join_restarts`)."""
    paths = foamio.restart_files(case / "postProcessing" / fo, name)
    if not paths:
        raise foamio.FoamOutputError(f"no {name} in {case / 'postProcessing' / fo}")
    frames = []
    for path in paths:
        text = path.read_text()
        lines = text.splitlines()
        if not text.endswith("\n"):
            lines = lines[:-1]     # a row being written
        rows = [line.split(None, 1) for line in lines
                if line.strip() and not line.lstrip().startswith("#")]
        frames.append((path, pd.DataFrame({"Time": [float(r[0]) for r in rows],
                                           "row": [r[1] if len(r) > 1 else "" for r in rows]})))
    return foamio.join_restarts(frames)


# --------------------------------------------------------------------------------------
# A campaign
# --------------------------------------------------------------------------------------


@dataclass
class Campaign:
    """The kills and trials of a campaign."""

    seed: int = DEFAULT_SEED
    kills: list[Kill] = field(default_factory=list)
    trials: list[Trial] = field(default_factory=list)
    wall_time: float = 0.0   #: [s]

    def counts(self) -> dict[str, int]:
        return {
            "kills tried": len(self.kills),
            "kills landed": sum(k.landed for k in self.kills),
            "resumed": sum(k.resumed for k in self.kills if k.landed),
            "failed resumes": sum(not k.resumed for k in self.kills if k.landed),
            "trials": len(self.trials),
            "identical": sum(t.identical for t in self.trials),
            "bit for bit": sum(t.bitwise for t in self.trials),
            "differing": sum(t.completed and not t.identical for t in self.trials),
            "not completed": sum(not t.completed for t in self.trials),
        }

    def ok(self) -> bool:
        c = self.counts()
        return c["failed resumes"] == 0 and c["identical"] == c["trials"]

    def kill_table(self) -> pd.DataFrame:
        return pd.DataFrame([asdict(k) for k in self.kills])

    def trial_table(self) -> pd.DataFrame:
        rows = [{**asdict(t), "differences": "; ".join(t.differences[:5]),
                 "message": t.message[-300:]} for t in self.trials]
        return pd.DataFrame(rows)

    def to_csv(self, path: Path) -> None:
        """The kills to ``path``, the trials to <stem>-trials.csv beside it, the seed and
        the wall time to <stem>-campaign.csv."""
        self.kill_table().to_csv(path, index=False)
        self.trial_table().to_csv(_beside(path, "trials"), index=False)
        pd.DataFrame([{"seed": self.seed, "wall_time": self.wall_time}]).to_csv(
            _beside(path, "campaign"), index=False)

    @classmethod
    def read_csv(cls, path: Path) -> Campaign:
        """The campaign :meth:`to_csv` wrote (differences and messages as it shortened
        them)."""
        summary = pd.read_csv(_beside(path, "campaign")).iloc[0]
        kills = pd.read_csv(path, keep_default_na=False)
        trials = pd.read_csv(_beside(path, "trials"), keep_default_na=False)
        names = {f.name for f in fields(Kill)}
        campaign = cls(seed=int(summary["seed"]), wall_time=float(summary["wall_time"]))
        campaign.kills = [Kill(**{k: v for k, v in row.items() if k in names})
                          for row in kills.to_dict("records")]
        for row in trials.to_dict("records"):
            differences = str(row.pop("differences"))
            row = {k: v for k, v in row.items() if k in {f.name for f in fields(Trial)}}
            campaign.trials.append(Trial(**{**row, "message": str(row["message"]),
                                            "differences": [d for d in
                                                            differences.split("; ") if d]}))
        return campaign


def _beside(path: Path, part: str) -> Path:
    return path.with_name(f"{path.stem}-{part}.csv")


def run_campaign(configs: Sequence[Config], kills: int, seed: int = DEFAULT_SEED,
                 kills_per_trial: tuple[int, int] = (3, 6), scratch: Path | None = None,
                 keep: bool = False, progress: Callable[[str], None] | None = None) -> Campaign:
    """At least ``kills`` kills that land, spread evenly over ``configs``, in trials of a
    seeded number of kills each (``kills_per_trial``; a trial ends early when its run
    completes before a kill lands), each trial compared with its configuration's
    reference run."""
    rng = random.Random(seed)
    campaign = Campaign(seed)
    started = time.monotonic()
    say = progress or (lambda line: None)
    per_config = -(-kills // len(configs))
    with tempfile.TemporaryDirectory(prefix="faults.", dir=scratch) as tmp:
        root = Path(tmp) if not keep or scratch is None else scratch
        for config in configs:
            reference = prepare(config, root / config.name / "reference")
            rc, out, wall = run_allrun(reference)
            if rc != 0:
                raise RuntimeError(f"the reference run of {config.name} failed:\n{out[-3000:]}")
            solver_wall = _solver_wall(reference)
            say(f"{config.name}: reference in {wall:.1f} s (solver {solver_wall:.1f} s)")
            done = 0
            trial = 0
            while done < per_config and trial < 3 * per_config:
                n = min(rng.randint(*kills_per_trial), per_config - done)
                trial_seed = rng.randrange(2**31)
                case = root / config.name / f"trial{trial}"
                result, trial_kills = run_trial(
                    config, case, trial_seed, n, wall, solver_wall, trial,
                    report=lambda k: say(f"  kill {k.kind:12s} after {k.delay:7.3f} s: "
                                         f"{'landed during ' + k.during if k.landed else 'missed'}"
                                         f"{', ' + k.damage if k.damage else ''}"
                                         f"{'' if k.resumed else ', RESUME FAILED'}"))
                if result.completed:
                    averages: list[tuple[str, float]] = []
                    result.differences = (compare_fields(reference, case, averages)
                                          + compare_series(reference, case))
                    result.identical = not result.differences
                    result.bitwise = result.identical and not averages
                    result.largest_average_difference = max((d for _, d in averages),
                                                            default=0.0)
                say(f"{config.name} trial {trial} (seed {trial_seed}): {result.kills} kills, "
                    f"{result.landed} landed, {result.segments} Allruns: "
                    + (("identical" if result.bitwise else "identical, averages within "
                        f"{result.largest_average_difference:.1e}") if result.identical else
                       "DIFFERS: " + "; ".join(result.differences[:5]) if result.completed
                       else "NOT COMPLETED: " + result.message[-500:]))
                campaign.trials.append(result)
                campaign.kills.extend(trial_kills)
                done += result.landed
                trial += 1
                if not keep:
                    shutil.rmtree(case, ignore_errors=True)
    campaign.wall_time = time.monotonic() - started
    return campaign


def campaign_tables(campaign: Campaign) -> tuple[list[tuple[str, pd.DataFrame]], list[str]]:
    """The reliability report's tables of a campaign (per configuration, per kind of
    kill, every failure with its seed) and its notes."""
    kills = campaign.kill_table()
    trials = campaign.trial_table()
    c = campaign.counts()
    rows = []
    for name, config in CONFIGS.items():
        k = kills[kills["config"] == name] if len(kills) else kills
        t = trials[trials["config"] == name] if len(trials) else trials
        if not len(t):
            continue
        landed = k[k["landed"]]
        rows.append({"configuration": name, "ranks": config.ranks, "kills tried": len(k),
                     "landed": len(landed), "resumed": int(landed["resumed"].sum()),
                     "failed resumes": int((~landed["resumed"]).sum()), "trials": len(t),
                     "identical": int(t["identical"].sum()),
                     "bit for bit": int(t["bitwise"].sum()),
                     "largest average difference": f"{t['largest_average_difference'].max():.1e}"})
    per_kind = []
    for kind in KILLS:
        k = kills[kills["kind"] == kind] if len(kills) else kills
        if not len(k):
            continue
        landed = k[k["landed"]]
        during = landed["during"].value_counts()
        per_kind.append({"kind": kind, "tried": len(k), "landed": len(landed),
                         "resumed": int(landed["resumed"].sum()),
                         "landed during": ", ".join(f"{n} {d}" for d, n in during.items())})
    tables = [(f"Seeded kills and restarts: {c['kills tried']} kills (seed {campaign.seed}), "
               f"{c['kills landed']} landed, {c['resumed']} resumed, {c['failed resumes']} "
               f"failed resumes; {c['trials']} trials, {c['identical']} identical to the "
               f"uninterrupted run ({c['bit for bit']} bit for bit)", pd.DataFrame(rows)),
              ("Seeded kills per kind", pd.DataFrame(per_kind))]
    failed_kills = kills[kills["landed"] & ~kills["resumed"]] if len(kills) else kills
    bad_trials = trials[~trials["identical"]] if len(trials) else trials
    if len(failed_kills) or len(bad_trials):
        tables.append(("Failed resumes and differing trials (each with its trial's seed)",
                       bad_trials[["config", "trial", "seed", "kills", "completed",
                                   "differences", "message"]]))
    damages = kills[kills["damage"] != ""]["damage"] if len(kills) else []
    notes = [
        "Restarts: each configuration (faults.CONFIGS: a tutorial shortened, binary "
        "writes of 17 digits) runs once through its `./Allrun` uninterrupted; then, in "
        "fresh copies (trials of 3 to 6 kills), its Allrun is killed at seeded random "
        "moments and run again until it ends. Kinds: job (SIGKILL to every process of the "
        "Allrun), solver-term (SIGTERM to the solver, or to mpirun, which forwards it and "
        "kills the ranks), rank (SIGKILL to one rank), write (SIGKILL to the job a few "
        "milliseconds after a new time folder appears, while it is written), writer "
        "(SIGKILL to the job, then the latest time's files left as a killed writer leaves "
        "them: a file cut at a random byte, removed, the record of the complete write "
        "removed, or uniform/time cut). A kill lands when the run was still going; a "
        "resume fails when the next Allrun stops with an error no kill caused. A trial is "
        "identical when every file of its final time folders (of each rank and of the "
        "reconstructed case) is the reference's byte for byte and every postProcessing "
        "series joined over its restarts is the reference's line for line; OpenFOAM's "
        f"fieldAverage averages may differ by at most {MEAN_TOLERANCE:g} (faults."
        "MEAN_TOLERANCE: it stores its averaging time with fewer digits than the run).",
        f"Restarts: {len(damages)} writer kills left, e.g. "
        + "; ".join(list(damages)[:4]) + "." if len(damages) else
        "Restarts: no writer kill landed.",
        f"Restarts: {c['kills tried']} kills in {campaign.wall_time:.0f} s; repeat them "
        f"from `validation/` with `python -m granular_validation faults --kills "
        f"{c['kills landed']} --seed {campaign.seed}` (`--keep DIR` keeps the cases, "
        "`--csv FILE` every kill and trial)."]
    return tables, notes


def _solver_wall(case: Path) -> float:
    """The solver's ExecutionTime in its log (the last one printed) [s]."""

    logs = foamio.solver_logs(case)
    found = re.findall(r"ExecutionTime = (\S+) s", logs[-1].read_text()) if logs else []
    return float(found[-1]) if found else 1.0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="granular-validate faults",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("--kills", type=int, default=120, help="kills in all (default 120)")
    parser.add_argument("--seed", type=int, default=DEFAULT_SEED)
    parser.add_argument("--configs", nargs="+", choices=sorted(CONFIGS), default=list(CONFIGS))
    parser.add_argument("--csv", type=Path, help="write the kills to this file (and the "
                        "trials and the campaign's seed and wall time beside it, "
                        "<stem>-trials.csv, <stem>-campaign.csv: the reliability report "
                        "takes them with --faults-csv)")
    parser.add_argument("--keep", type=Path, help="keep the cases in this folder")
    args = parser.parse_args(argv)
    if args.keep:
        args.keep.mkdir(parents=True, exist_ok=True)
    campaign = run_campaign([CONFIGS[c] for c in args.configs], args.kills, args.seed,
                            scratch=args.keep, keep=args.keep is not None,
                            progress=lambda line: print(line, flush=True))
    if args.csv:
        campaign.to_csv(args.csv)
    for key, value in campaign.counts().items():
        print(f"{key}: {value}")
    return 0 if campaign.ok() else 1
