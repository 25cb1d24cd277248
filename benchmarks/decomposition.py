"""Domain decomposition: hierarchical against scotch on 2 ranks, and an estimate of a
2-million-cell chute on 64 ranks.

Usage (source etc/bashrc first; the script takes the CPU lock itself, run by run, so do
not wrap it in flock)::

    .venv/bin/python benchmarks/decomposition.py [--repeats 3] [--estimate-only]

Writes ``benchmarks/results/decomposition.csv`` (the 2-rank table),
``decomposition_pieces.csv`` (decomposePar only, 2 to 64 pieces),
``decomposition_estimate_inputs.csv`` and ``decomposition_estimate.csv`` (the 64-rank
model), and ``decomposition.md`` (all of them, the model and its assumptions). These are
measurements, not tests.

2-rank table: the chute (holyoakeChute38) on its default mesh (25 600 cells) and on the
fine one of benchmarks/run (204 800 cells), and the silo (8 000 cells); each serial, and on
2 ranks cut by hierarchical (n (2 1 1), the tutorials' advice) and by scotch (OpenFOAM's
scotchDecomp on Debian's libscotch, scripts/install-dependencies). Cells per rank,
processor faces, and the wall time per step of a fixed-step run (the median of
``--repeats`` interleaved runs, each under the CPU lock; time per step as in
benchmarks/run: the solver's ExecutionTime from the end of the first step to the end of the
last).

64-rank estimate: the chute refined to about 2 million cells (CHUTE_2M, the tutorial's
mesh made finer in every direction as benchmarks/run makes its fine mesh), decomposed by
scotch into 64 (decomposePar only: its halo sizes), its serial cost per step (a short
fixed-step serial run), the 2-rank overhead and the MPI traffic per step (counted by a
PMPI interposer, mpi_counts.c) of the fine and default chutes, and assumed networks:
see MODEL below and decomposition.md. ``--estimate-only`` re-measures every input of the
model that the solver's code changes (the serial costs, the 2-rank runs, the MPI counts,
the 2M serial run), keeps the 64-way decomposition (the mesh's, in
decomposition_pieces.csv) and the 2-rank table, and rewrites the estimate.
"""

from __future__ import annotations

import argparse
import contextlib
import fcntl
import json
import math
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import TypeVar

import pandas as pd

from benchmark_cases import (CHUTE_MESHES, PROFILING, RESULTS, TUTORIALS, WORK, Run, Variant,
                             chute_cells, machine, profiling, run_variant)
from granular_validation.core import foamio, report
from granular_validation.core.caseinfo import set_entry
from granular_validation.core.decomposition import Decomposition, decompose
from granular_validation.core.run import RUN_OUTPUTS, prepare

T = TypeVar("T")

WORK = WORK / "decomposition"
RESULTS = RESULTS
MD = RESULTS / "decomposition.md"
TABLE_CSV = RESULTS / "decomposition.csv"
PIECES_CSV = RESULTS / "decomposition_pieces.csv"
INPUTS_CSV = RESULTS / "decomposition_estimate_inputs.csv"
ESTIMATE_CSV = RESULTS / "decomposition_estimate.csv"
COUNTER_SOURCE = Path(__file__).resolve().parent / "mpi_counts.c"

#: The machine's shared CPU lock (flock): every timed or 2-rank run holds it
DEFAULT_LOCK = "/tmp/granular-cpu.lock"


@dataclass(frozen=True)
class Case:
    """One benchmark case: a tutorial with caseSettings, its fixed step and run length."""

    name: str
    tutorial: str
    settings: dict[str, str]
    dt: float
    steps: int
    #: hierarchical's n on 2 ranks: across the flow's length (the tutorials' advice)
    hierarchical: tuple[int, int, int] = (2, 1, 1)
    #: pieces of the decomposePar-only table
    pieces: tuple[int, ...] = (2, 4, 8, 16, 64)
    edits: tuple[tuple[str, str, str], ...] = field(default=())

    @property
    def cells(self) -> int:
        if self.tutorial == "holyoakeChute38":
            return chute_cells(_variant(self, "serial"))
        return 8000  # the silo's 50 x 160 at dx = d = 1 mm (half domain)


def _chute_settings(mesh: tuple[int, int, int, int]) -> dict[str, str]:
    return dict(zip(("nx", "ny", "nzIn", "nzAir"), map(str, mesh)))


#: The fixed steps are those of benchmarks/run (its _chute_dt): stable from the initial
#: state, halved with the mesh spacing. The silo's: Courant number below 0.3 over its
#: first 0.05 s
CASES = [
    Case("chute-default", "holyoakeChute38", _chute_settings(CHUTE_MESHES["default"]),
         2.5e-4, 20),
    Case("chute-fine", "holyoakeChute38", _chute_settings(CHUTE_MESHES["fine"]),
         1.25e-4, 20),
    Case("silo", "silo", {}, 5e-4, 100),
]

#: The 2-million-cell chute: the tutorial's (100, 16, 10, 6) times 4.3 in every direction
#: (rounded to whole cells): 430 x 69 x (43 + 26) = 2 047 230 cells
CHUTE_2M = (430, 69, 43, 26)
RANKS_2M = 64
#: Steps of the 2M serial run (the first one excluded from the time per step)
STEPS_2M = 6
#: hierarchical's n tried on the 2M mesh besides scotch (decomposePar only)
HIERARCHICAL_2M = ((64, 1, 1), (16, 2, 2))

#: MPI counting runs: steps of the short and the long run, differenced
COUNT_STEPS = (5, 15)

#: Assumed networks: (name, one-way MPI latency [s], bandwidth per link [B/s]). The link
#: rates are the nominal ones (InfiniBand HDR 4x: 200 Gb/s; 25 Gigabit Ethernet: 25 Gb/s),
#: taken at 80 %; the latencies are assumptions (RDMA on InfiniBand, TCP on Ethernet)
NETWORKS = [
    ("InfiniBand HDR (200 Gb/s)", 2e-6, 0.8 * 200e9 / 8),
    ("25 GbE, TCP", 25e-6, 0.8 * 25e9 / 8),
]

MODEL = """\
Per time step, on the slowest rank (the largest piece, with the most halo):

    T(P) = T_compute + T_sync + T_halo + T_collectives
    T_compute     = T1 / P * (1 + imbalance) * s_mem
    T_sync        = (H + C) * t_event
    T_halo        = H * (k_max * L + b * f_max / B)
    T_collectives = C * ceil(log2 P) * L

- T1: the serial wall time per step of the 2M mesh (measured, fixed dt scaled with the
  mesh spacing from benchmarks/run's fine-mesh step); imbalance, k_max (processor
  patches) and f_max (processor faces) of the most loaded of the 64 scotch pieces
  (decomposePar).
- s_mem: how much slower a serial run gets when another runs beside it on this machine
  (shared memory bandwidth and caches; fine chute, measured): the ranks of one node
  share their memory the same way.
- H: halo exchanges per step (MPI_Isend per rank and neighbour), C: collectives per step
  (MPI_Allreduce, MPI_Alltoall(v), MPI_Gatherv, MPI_Scatterv, MPI_Bcast, MPI_Reduce and
  the blocking sends of gathers and scatters), b: bytes per
  processor face per exchange; counted on the 2-rank runs of the default and fine chutes
  and extrapolated to the 2M mesh linearly in the linear-solver iterations per step (H
  and C grow with them: each iteration exchanges a halo and reduces).
- Linear-solver iterations per step on 64 ranks: those of the 2M serial run times the
  ratio of the fine chute's 2-rank to serial iterations (processor-local
  preconditioners); more ranks may need more.
- t_event: the 2-rank overhead of the fine chute, T2 - s_mem T1/2, divided by its H + C:
  what one exchange or collective costs beyond computing (software, waiting) on shared
  memory, where the latency is below a microsecond.
- L, B: network latency and bandwidth (assumed, below); every exchange and collective
  pays the full network latency (as if every neighbour were on another node), a
  collective ceil(log2 P) of them (recursive doubling or a tree).
- Simulated time: dt of the 2M mesh = the fine chute's mean adaptive step
  (benchmarks/results/chute_wall_time.csv, maxCo 0.5) times the ratio of the mesh
  spacings, as a Courant limit does.
"""


# --------------------------------------------------------------------------------------
# Running
# --------------------------------------------------------------------------------------

LOCK: str | None = DEFAULT_LOCK


@contextlib.contextmanager
def cpu_lock() -> Iterator[None]:
    """Hold the machine's shared CPU lock (flock) for one run."""
    if LOCK is None:
        yield
        return
    with open(LOCK, "a") as handle:
        fcntl.flock(handle, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)


def _fixed_step(case: Path, dt: float, steps: int) -> None:
    """A run of ``steps`` fixed steps of ``dt``, written at its end, profiled, without
    function objects."""
    end = f"{steps * dt:.10g}"
    for entry, value in (("adjustTimeStep", "no"), ("deltaT", f"{dt:.10g}"), ("endTime", end),
                         ("writeInterval", end), ("functions", "{}"),
                         ("profiling", PROFILING)):
        set_entry(case, "system/controlDict", entry, value)


def base_case(c: Case) -> Path:
    """The case meshed and initialised once (WORK/<name>-base), set to c's fixed steps."""
    base = WORK / f"{c.name}-base"
    if base.exists():
        shutil.rmtree(base)  # our own scratch copy
    prepare(TUTORIALS / c.tutorial, base, c.settings)
    _fixed_step(base, c.dt, c.steps)
    for file, entry, value in c.edits:
        set_entry(base, file, entry, value)
    return base


def _copy(base: Path, name: str) -> Path:
    case = WORK / name
    if case.exists():
        shutil.rmtree(case)
    shutil.copytree(base, case, ignore=shutil.ignore_patterns("processor*", "log.*"))
    return case


def _variant(c: Case, method: str) -> Variant:
    return Variant(f"{c.name}-{method}", c.tutorial, "granularInterFoam", c.settings,
                   ranks=1 if method == "serial" else 2)


def _decompose(c: Case, case: Path, method: str, pieces: int = 2) -> Decomposition:
    n = (pieces, 1, 1) if pieces != 2 else c.hierarchical
    return decompose(case, pieces, method, n if method == "hierarchical" else None)


def _iterations(log: str) -> dict[str, float]:
    """Linear-solver iterations of a log, by field (U's components together)."""
    out: dict[str, float] = {}
    for name, n in re.findall(r"Solving for (\S+), .*No Iterations (\d+)", log):
        key = "U" if name in ("Ux", "Uy", "Uz") else name
        out[key] = out.get(key, 0) + int(n)
    return out


#: A timed run counts when the machine's other processes used at most this many cores
#: meanwhile (the lock keeps out the runs of those who take it, not compilers or
#: editors). Before taking the lock the script waits, up to QUIET_WAIT seconds per run,
#: for QUIET_SAMPLE seconds in which the others stay below the limit; a run above it is
#: made again; after QUIET_WAIT its result is kept with its load in the table
MAX_FOREIGN_LOAD = 0.1
QUIET_SAMPLE = 5.0
QUIET_WAIT = 600.0


def _busy_seconds() -> float:
    """CPU seconds the whole machine has spent busy since boot (/proc/stat)."""
    fields = [int(x) for x in Path("/proc/stat").read_text().split("\n", 1)[0].split()[1:9]]
    user, nice, system, _idle, _iowait, irq, softirq, steal = fields
    return (user + nice + system + irq + softirq + steal) / os.sysconf("SC_CLK_TCK")


def _children_seconds() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def _foreign_load(seconds: float) -> float:
    """Cores the machine's other processes use, over ``seconds``."""
    busy, start = _busy_seconds(), time.time()
    time.sleep(seconds)
    return (_busy_seconds() - busy) / (time.time() - start)


def _quiet(measure: Callable[[], T], what: str) -> tuple[T, float]:
    """measure() under the lock on a quiet machine: waits for the other processes to stay
    below MAX_FOREIGN_LOAD cores, runs, and runs again when they did not meanwhile (up to
    QUIET_WAIT seconds); (its result, the other processes' load during it, in cores)."""
    deadline = time.time() + QUIET_WAIT
    while True:
        while time.time() < deadline and _foreign_load(QUIET_SAMPLE) > MAX_FOREIGN_LOAD:
            time.sleep(25)
        with cpu_lock():
            busy, own, start = _busy_seconds(), _children_seconds(), time.time()
            result = measure()
            foreign = ((_busy_seconds() - busy) - (_children_seconds() - own)) \
                / (time.time() - start)
        if foreign <= MAX_FOREIGN_LOAD or time.time() >= deadline:
            return result, max(foreign, 0.0)
        print(f"{what}: other processes used {foreign:.2f} cores meanwhile: again", flush=True)


@dataclass
class Timed:
    """The runs of one method of a case, with the other processes' load during each."""

    runs: list[Run] = field(default_factory=list)
    foreign: list[float] = field(default_factory=list)

    @property
    def per_step(self) -> float:
        return statistics.median(r.per_step for r in self.runs)


def timed_runs(c: Case, base: Path, repeats: int,
               methods: tuple[str, ...] = ("serial", "hierarchical", "scotch")) -> tuple[
        dict[str, Timed], dict[str, Decomposition]]:
    """Runs of c by method (serial, or 2 ranks on a decomposition), interleaved, each
    under the lock on a quiet machine (_quiet)."""
    runs = {m: Timed() for m in methods}
    pieces: dict[str, Decomposition] = {}
    for repeat in range(repeats):
        for method in methods:
            (run, d), foreign = _quiet(lambda: _run_decomposed(c, base, method, repeat),
                                       f"{c.name} {method}")
            if d is not None:
                pieces[method] = d
            runs[method].runs.append(run)
            runs[method].foreign.append(foreign)
            print(f"{c.name} {method} repeat {repeat}: {run.per_step:.4g} s/step "
                  f"(others {foreign:.2f} cores)", flush=True)
    return runs, pieces


def _run_decomposed(c: Case, base: Path, method: str,
                    repeat: int) -> tuple[Run, Decomposition | None]:
    """A fresh copy of base, decomposed by method unless serial (decomposePar takes a
    second or two of the locked time, outside the time per step), run and removed."""
    case = _copy(base, f"{c.name}-{method}-r{repeat}")
    try:
        d = None if method == "serial" else _decompose(c, case, method)
        return run_variant(_variant(c, method), case, c.steps), d
    finally:
        shutil.rmtree(case)


def two_at_once(c: Case, base: Path, repeats: int) -> float:
    """How much slower a serial run is with a second one beside it (median over repeats):
    the memory-bandwidth share of a 2-rank run's slow-down (run_benchmarks'
    throughput_ceiling, on this script's cases)."""
    v = _variant(c, "serial")
    ratios = []

    def measure(repeat: int) -> float:
        alone = _copy(base, f"{c.name}-alone-r{repeat}")
        pair = [_copy(base, f"{c.name}-pair{i}-r{repeat}") for i in range(2)]
        try:
            one = run_variant(v, alone, c.steps).per_step
            with ThreadPoolExecutor(2) as pool:
                both = list(pool.map(lambda case: run_variant(v, case, c.steps).per_step, pair))
            return sum(both) / 2 / one
        finally:
            for case in (alone, *pair):
                shutil.rmtree(case)

    for repeat in range(repeats):
        ratio, foreign = _quiet(lambda: measure(repeat), f"{c.name} two at once")
        ratios.append(ratio)
        print(f"{c.name} two at once, repeat {repeat}: x{ratio:.3f} (others {foreign:.2f} "
              "cores)", flush=True)
    return statistics.median(ratios)


def _counter_library() -> Path:
    lib = WORK / "libmpicounts.so"
    if not lib.exists() or lib.stat().st_mtime < COUNTER_SOURCE.stat().st_mtime:
        subprocess.run(["mpicc", "-shared", "-fPIC", "-O2", "-o", str(lib), str(COUNTER_SOURCE)],
                       check=True)
    return lib


def _read_counts(prefix: Path, ranks: int) -> list[dict[str, tuple[int, int]]]:
    out = []
    for rank in range(ranks):
        rows = Path(f"{prefix}.{rank}").read_text().split("\n")
        out.append({kind: (int(n), int(b)) for kind, n, b in
                    (row.split() for row in rows if row.strip())})
    return out


def mpi_counts(c: Case, base: Path) -> dict[str, float]:
    """MPI traffic per step of a 2-rank scotch run of c, and its linear-solver iterations
    per step: runs of COUNT_STEPS steps with the PMPI counter, differenced."""
    lib = _counter_library()
    results = []
    for steps in COUNT_STEPS:
        case = _copy(base, f"{c.name}-counts{steps}")
        _fixed_step(case, c.dt, steps)
        pieces = _decompose(c, case, "scotch")
        prefix = case / "mpiCounts"
        with cpu_lock():
            proc = subprocess.run(["mpirun", "-np", "2", "-x", f"LD_PRELOAD={lib}", "-x",
                                   f"MPI_COUNTS_PREFIX={prefix}", "granularInterFoam",
                                   "-parallel"], cwd=case, capture_output=True, text=True)
        if proc.returncode != 0:
            raise RuntimeError(f"{case}: counted run failed:\n{proc.stdout[-2000:]}")
        results.append((_read_counts(prefix, 2), _iterations(proc.stdout), pieces))
        shutil.rmtree(case)
    (short, its_short, pieces), (long, its_long, _) = results
    n = COUNT_STEPS[1] - COUNT_STEPS[0]

    def per_step(kind: str, rank: int, what: int = 0) -> float:
        return (long[rank][kind][what] - short[rank][kind][what]) / n

    halo = per_step("Isend", 0)
    halo_bytes = per_step("Isend", 0, 1)
    # Collectives and the blocking point-to-point calls of gathers and scatters (both
    # ranks' sends: the master's and the other's)
    gathers = sum(per_step(kind, rank) for kind in ("Send", "Bsend", "Ssend")
                  for rank in (0, 1))
    vector = sum(per_step(kind, 0) for kind in ("Alltoallv", "Allgather", "Allgatherv",
                                                "Gatherv", "Scatterv", "Bcast", "Reduce"))
    collectives = per_step("Allreduce", 0) + per_step("Alltoall", 0) + vector + gathers
    iterations = {k: (its_long.get(k, 0) - its_short.get(k, 0)) / n
                  for k in set(its_long) | set(its_short)}
    return {"halo exchanges/step": halo, "halo bytes/step": halo_bytes,
            "bytes per face per exchange": halo_bytes / halo / pieces.processor_faces[0],
            "collectives/step": collectives, "Allreduce/step": per_step("Allreduce", 0),
            "Alltoall/step": per_step("Alltoall", 0),
            "gather-scatter sends/step": gathers, "other collectives/step": vector,
            "iterations/step": sum(iterations.values()),
            **{f"{k} iterations/step": v for k, v in sorted(iterations.items())}}


def _gnu_time(cmd: list[str], cwd: Path, timeout: float = 3600) -> tuple[str, float, float]:
    """Run cmd; (output, wall seconds, peak RSS MiB); raise when it failed."""
    start = time.time()
    proc = subprocess.run(["/usr/bin/time", "-f", "MAXRSS %M"] + cmd, cwd=cwd,
                          capture_output=True, text=True, timeout=timeout)
    wall = time.time() - start
    (cwd / f"log.{Path(cmd[0]).name}").write_text(proc.stdout + proc.stderr)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed in {cwd}:\n{(proc.stdout + proc.stderr)[-2000:]}")
    rss = float(re.findall(r"MAXRSS (\d+)", proc.stderr)[-1]) / 1024
    return proc.stdout, wall, rss


# --------------------------------------------------------------------------------------
# The 2-million-cell chute
# --------------------------------------------------------------------------------------

def chute_2m_cells() -> int:
    return chute_cells(Variant("chute-2M", "holyoakeChute38", "granularInterFoam",
                               _chute_settings(CHUTE_2M)))


def chute_2m_case() -> tuple[Path, dict[str, float]]:
    """The 2M chute meshed and initialised in WORK/chute-2M (kept: made again only when
    its mesh is missing), in binary; with the wall time and peak memory of each step."""
    case = WORK / "chute-2M"
    record = case / "meshInfo.json"
    if record.is_file() and (case / "constant" / "polyMesh" / "owner").is_file():
        return case, json.loads(record.read_text())
    info: dict[str, float] = {}
    if case.exists():
        shutil.rmtree(case)
    shutil.copytree(TUTORIALS / "holyoakeChute38", case, ignore=RUN_OUTPUTS)
    shutil.copytree(case / "0.orig", case / "0")
    for key, value in _chute_settings(CHUTE_2M).items():
        set_entry(case, "system/caseSettings", key, value)
    set_entry(case, "system/controlDict", "writeFormat", "binary")
    for cmd in (["./Allmesh"], ["setFields"]):
        with cpu_lock():
            _, wall, rss = _gnu_time(cmd, case)
        info[f"{cmd[0].lstrip('./')} wall [s]"] = wall
        info[f"{cmd[0].lstrip('./')} peak RSS [MiB]"] = rss
        print(f"2M chute: {cmd[0]} {wall:.0f} s, {rss:.0f} MiB", flush=True)
    (case / "constant" / "chute.msh").unlink(missing_ok=True)
    record.write_text(json.dumps(info))
    return case, info


def decompose_2m(case: Path) -> list[dict[str, object]]:
    """decomposePar of the 2M chute into RANKS_2M by scotch (kept in processor*/) and by
    hierarchical (HIERARCHICAL_2M, then removed): rows of the pieces table."""
    rows = []
    for method, n in [("hierarchical", n) for n in HIERARCHICAL_2M] + [("scotch", None)]:
        with cpu_lock():
            start = time.time()
            d = decompose(case, RANKS_2M, method, n)
            wall = time.time() - start
        rows.append(_pieces_row("chute-2M", chute_2m_cells(), method, n, d,
                                {"decomposePar wall [s]": wall}))
        print(f"2M chute: {method} {n or ''} into {RANKS_2M}: {wall:.0f} s, "
              f"{d.total_processor_faces} processor faces", flush=True)
    # decomposePar's memory: the scotch decomposition once more under GNU time
    with cpu_lock():
        _, wall, rss = _gnu_time(["decomposePar", "-force"], case)
    rows[-1]["decomposePar peak RSS [MiB]"] = rss
    return rows


def serial_2m(case: Path, fine: Case) -> dict[str, float]:
    """A short serial fixed-step run of the 2M chute: its time per step (as _run: from
    the end of the first step to the end of the last), linear-solver iterations per step
    (steps 2 to the last) and peak memory. The step is the fine chute's, scaled with the
    mesh spacing."""
    dt = fine.dt * spacing_ratio(fine)
    _fixed_step(case, dt, STEPS_2M)
    def measure() -> tuple[str, float, float]:
        for t in foamio.time_dirs(case):
            if float(t) > 0:
                shutil.rmtree(case / t)
        return _gnu_time(["granularInterFoam"], case)

    (log, wall, rss), foreign = _quiet(measure, "2M chute serial")
    clocks = [float(t) for t in re.findall(r"ExecutionTime = ([\d.e+-]+) s", log)]
    per_step = (clocks[-1] - clocks[0]) / (len(clocks) - 1)
    loop, solves = profiling(case)
    # Iterations of the steps after the first (the first starts from the initial state)
    steps = re.split(r"^Time = ", log, flags=re.MULTILINE)[2:]
    its = [_iterations(step) for step in steps]
    keys = sorted({k for i in its for k in i})
    mean = {k: statistics.mean(i.get(k, 0) for i in its) for k in keys}
    for t in foamio.time_dirs(case):
        if float(t) > 0:
            shutil.rmtree(case / t)
    out = {"2M serial s/step": per_step, "2M serial linear solvers s/step": per_step * solves / loop,
           "2M serial run wall [s]": wall, "2M fixed dt [s]": dt,
           "2M serial peak RSS [MiB]": rss, "2M serial run: load of other processes [cores]": foreign,
           "2M iterations/step": sum(mean.values()),
           **{f"2M {k} iterations/step": v for k, v in mean.items()}}
    print(f"2M chute serial: {per_step:.3g} s/step, {rss:.0f} MiB", flush=True)
    return out


def spacing_ratio(fine: Case) -> float:
    """h(2M)/h(fine): the cube root of the cell counts' ratio (both refine every direction
    alike)."""
    return (fine.cells / chute_2m_cells()) ** (1 / 3)


# --------------------------------------------------------------------------------------
# Tables
# --------------------------------------------------------------------------------------

def _pieces_row(case: str, cells: int, method: str, n: tuple[int, int, int] | None,
                d: Decomposition, extra: dict[str, float] | None = None) -> dict[str, object]:
    return {"case": case, "cells": cells, "method": method,
            "n": "" if n is None else f"({n[0]} {n[1]} {n[2]})", "pieces": d.pieces,
            "min cells": min(d.cells), "max cells": max(d.cells),
            "imbalance [%]": 100 * d.imbalance,
            "processor faces": d.total_processor_faces,
            "max processor faces per rank": d.max_processor_faces,
            "mean processor faces per rank": sum(d.processor_faces) / d.pieces,
            "max neighbours": max(d.neighbours),
            "halo/cells of the largest piece [%]": 100 * max(
                f / c for f, c in zip(d.processor_faces, d.cells)),
            **(extra or {})}


def pieces_table(bases: dict[str, Path]) -> list[dict[str, object]]:
    rows = []
    for c in CASES:
        for pieces in c.pieces:
            for method in ("hierarchical", "scotch"):
                case = _copy(bases[c.name], f"{c.name}-pieces")
                n = c.hierarchical if pieces == 2 else (pieces, 1, 1)
                d = decompose(case, pieces, method, n if method == "hierarchical" else None)
                rows.append(_pieces_row(c.name, c.cells, method,
                                        n if method == "hierarchical" else None, d))
                shutil.rmtree(case)
    return rows


def table_rows(c: Case, runs: dict[str, Timed],
               pieces: dict[str, Decomposition]) -> list[dict[str, object]]:
    median = {m: t.per_step for m, t in runs.items()}
    rows = []
    for method, timed in runs.items():
        rs = timed.runs
        d = pieces.get(method)
        row: dict[str, object] = {
            "case": c.name, "cells": c.cells, "method": method,
            "ranks": 1 if d is None else d.pieces,
            "min cells": c.cells if d is None else min(d.cells),
            "max cells": c.cells if d is None else max(d.cells),
            "imbalance [%]": 0.0 if d is None else 100 * d.imbalance,
            "processor faces": 0 if d is None else d.total_processor_faces,
            "max processor faces per rank": 0 if d is None else d.max_processor_faces,
            "fixed dt [s]": c.dt, "steps": c.steps,
            "median s/step": median[method],
            "min s/step": min(r.per_step for r in rs), "max s/step": max(r.per_step for r in rs),
            "speed-up vs serial": median["serial"] / median[method],
            "speed-up vs hierarchical": median["hierarchical"] / median[method],
            "U iterations/step": statistics.median(r.u_iterations for r in rs),
            "p_rgh iterations/step": statistics.median(r.p_iterations for r in rs),
            "max load of other processes [cores]": max(timed.foreign),
        }
        rows.append(row)
    return rows


# --------------------------------------------------------------------------------------
# The 64-rank estimate
# --------------------------------------------------------------------------------------

def fine_mean_dt() -> float:
    """The fine chute's mean adaptive step (maxCo 0.5) from benchmarks/run's results."""
    path = RESULTS / "chute_wall_time.csv"
    if not path.is_file():
        raise FileNotFoundError(f"{path}: run benchmarks/run (its chute benchmark) first")
    table = pd.read_csv(path)
    rows = table[(table["mesh"] == "fine") & (table["settings"] == "now")] \
        if "settings" in table else table.iloc[0:0]
    if rows.empty:
        raise ValueError(f"{path}: no fine-mesh row of today's settings: run benchmarks/run")
    return float(rows["mean dt [s]"].iloc[0])


def measure_inputs(bases: dict[str, Path], repeats: int,
                   runs: dict[str, dict[str, Timed]] | None,
                   case_2m: Path) -> dict[str, float]:
    """Every measured input of the model (see MODEL)."""
    fine = next(c for c in CASES if c.name == "chute-fine")
    default = next(c for c in CASES if c.name == "chute-default")
    inputs: dict[str, float] = {}
    for c in (default, fine):
        if runs is None or c.name not in runs:
            r, _ = timed_runs(c, bases[c.name], repeats, ("serial", "scotch"))
        else:
            r = runs[c.name]
        inputs[f"{c.name} T1 s/step"] = r["serial"].per_step
        inputs[f"{c.name} T2 scotch s/step"] = r["scotch"].per_step
        inputs[f"{c.name} serial iterations/step"] = statistics.median(
            x.u_iterations + x.p_iterations for x in r["serial"].runs)
        inputs[f"{c.name} 2-rank iterations/step"] = statistics.median(
            x.u_iterations + x.p_iterations for x in r["scotch"].runs)
        inputs[f"{c.name} s_mem"] = two_at_once(c, bases[c.name], repeats)
        for key, value in mpi_counts(c, bases[c.name]).items():
            inputs[f"{c.name} {key}"] = value
    inputs.update(serial_2m(case_2m, fine))
    inputs["fine mean adaptive dt [s]"] = fine_mean_dt()
    inputs["spacing ratio 2M/fine"] = spacing_ratio(fine)
    return inputs


def _linear(x: tuple[float, float], y: tuple[float, float], at: float) -> float:
    """The straight line through (x0, y0), (x1, y1), at ``at``."""
    slope = (y[1] - y[0]) / (x[1] - x[0])
    return y[0] + slope * (at - x[0])


def estimate(inputs: dict[str, float], decompositions: list[dict[str, object]]) -> tuple[
        pd.DataFrame, dict[str, float]]:
    """The model (MODEL) for the 2M chute on RANKS_2M ranks, for each decomposition (rows
    of the pieces table) and network."""
    P = RANKS_2M
    fine, default = "chute-fine", "chute-default"
    s_mem = inputs[f"{fine} s_mem"]
    T1_fine, T2_fine = inputs[f"{fine} T1 s/step"], inputs[f"{fine} T2 scotch s/step"]
    events_fine = inputs[f"{fine} halo exchanges/step"] + inputs[f"{fine} collectives/step"]
    t_event = max(T2_fine - s_mem * T1_fine / 2, 0.0) / events_fine
    # Iterations on 64 ranks (every linear solve: U, p_rgh, alpha): the 2M serial run's,
    # times the fine chute's 2-rank/serial ratio (U and p_rgh of the timed runs)
    it_ratio = inputs[f"{fine} 2-rank iterations/step"] / inputs[f"{fine} serial iterations/step"]
    it_2m = inputs["2M iterations/step"] * it_ratio
    # H and C on the line through the counted 2-rank runs' (iterations, count)
    its = (inputs[f"{default} iterations/step"], inputs[f"{fine} iterations/step"])
    H = _linear(its, (inputs[f"{default} halo exchanges/step"],
                      inputs[f"{fine} halo exchanges/step"]), it_2m)
    C = _linear(its, (inputs[f"{default} collectives/step"],
                      inputs[f"{fine} collectives/step"]), it_2m)
    b = inputs[f"{fine} bytes per face per exchange"]
    T1 = inputs["2M serial s/step"]
    dt = inputs["fine mean adaptive dt [s]"] * inputs["spacing ratio 2M/fine"]
    sync = (H + C) * t_event
    # The model's check: the default chute's 2-rank time from its own serial time, s_mem
    # and counts, and the fine chute's t_event
    T1_d = inputs[f"{default} T1 s/step"]
    events_d = inputs[f"{default} halo exchanges/step"] + inputs[f"{default} collectives/step"]
    derived = {"t_event [s]": t_event, "2-rank/serial iterations (fine)": it_ratio,
               "iterations/step, 2M on 64 ranks": it_2m, "H: halo exchanges/step": H,
               "C: collectives/step": C, "b: bytes per face per exchange": b,
               "dt of the 2M mesh [s]": dt, "T_sync [s]": sync,
               "check: default chute T2 predicted [s]":
                   T1_d / 2 * inputs[f"{default} s_mem"] + events_d * t_event,
               "check: default chute T2 measured [s]": inputs[f"{default} T2 scotch s/step"]}
    rows = []
    for d in decompositions:
        imbalance = float(d["imbalance [%]"]) / 100
        f_max = float(d["max processor faces per rank"])
        k_max = float(d["max neighbours"])
        compute = T1 / P * (1 + imbalance) * s_mem
        label = f"{d['method']} {d['n']}".strip()
        for name, latency, bandwidth in NETWORKS:
            halo = H * (k_max * latency + b * f_max / bandwidth)
            coll = C * math.ceil(math.log2(P)) * latency
            total = compute + sync + halo + coll
            rows.append({"decomposition": label, "network": name,
                         "latency [us]": latency * 1e6, "bandwidth [GB/s]": bandwidth / 1e9,
                         "imbalance [%]": 100 * imbalance, "f_max": f_max, "k_max": k_max,
                         "compute s/step": compute, "sync s/step": sync,
                         "halo s/step": halo, "collectives s/step": coll,
                         "total s/step": total, "speed-up vs serial": T1 / total,
                         "parallel efficiency": T1 / P / total,
                         "s per simulated second": total / dt,
                         "h per 5 simulated s": 5 * total / dt / 3600})
    return pd.DataFrame(rows), derived


# --------------------------------------------------------------------------------------
# Report
# --------------------------------------------------------------------------------------

TIMING_COLUMNS = ["case", "cells", "method", "ranks", "max cells", "imbalance [%]",
                  "processor faces", "max processor faces per rank", "median s/step",
                  "min s/step", "max s/step", "speed-up vs serial", "speed-up vs hierarchical",
                  "U iterations/step", "p_rgh iterations/step",
                  "max load of other processes [cores]"]
PIECES_COLUMNS = ["case", "cells", "method", "n", "pieces", "min cells", "max cells",
                  "imbalance [%]", "processor faces", "max processor faces per rank",
                  "max neighbours", "halo/cells of the largest piece [%]"]
ESTIMATE_COLUMNS = ["decomposition", "network", "compute s/step", "sync s/step",
                    "halo s/step", "collectives s/step", "total s/step", "speed-up vs serial",
                    "parallel efficiency", "s per simulated second", "h per 5 simulated s"]


def write_markdown(table: pd.DataFrame, pieces: pd.DataFrame, inputs: pd.DataFrame,
                   est: pd.DataFrame, repeats: int) -> None:
    """decomposition.md: the tables, the model, its inputs and assumptions."""
    derived = inputs[inputs["kind"] == "derived"][["input", "value"]]
    measured = inputs[inputs["kind"] == "measured"][["input", "value"]]
    mesh = pieces[pieces["case"] == "chute-2M"]
    memory = []
    for column, what in (("Allmesh peak RSS [MiB]", "gmsh and gmshToFoam"),
                         ("setFields peak RSS [MiB]", "setFields"),
                         ("decomposePar peak RSS [MiB]", "decomposePar (scotch, 64)")):
        if column in mesh and mesh[column].notna().any():
            memory.append(f"{what} {float(mesh[column].dropna().iloc[0]):.0f} MiB")
    networks = "; ".join(f"{name}: latency {latency * 1e6:g} us, {bandwidth / 1e9:g} GB/s"
                         for name, latency, bandwidth in NETWORKS)
    cells = f"{chute_2m_cells():,}".replace(",", " ")
    text = [
        "# Domain decomposition: hierarchical against scotch, and 64 ranks", "",
        f"Machine: {machine()}. Written by `benchmarks/decomposition.py` (source "
        "etc/bashrc; `--estimate-only` re-measures the model's inputs and rewrites the "
        "estimate, keeping the two decomposition tables).", "",
        "scotch is OpenFOAM v1912's own scotchDecomp built against Debian's libscotch 7.0.3 "
        "by scripts/install-dependencies (Debian's libscotchDecomp.so is a stub). Every "
        "decomposition here is single-threaded scotch (`SCOTCH_PTHREAD_NUMBER=1`): scotch "
        "7's threaded partitioning differs from run to run (the default chute in 4 pieces: "
        "768 to 832 processor faces over 8 runs), one thread gives the same pieces every "
        "time.", "",
        "## 2 ranks: cells, halo and time per step", "",
        f"**Fixed dt, median of {repeats} interleaved runs, each under the CPU lock; "
        "hierarchical n (2 1 1), cut across the length (the tutorials' advice); speed-ups "
        "are the serial or hierarchical median over this row's**", "",
        report.markdown_table(table[TIMING_COLUMNS], "{:.4g}"), "",
        "## decomposePar alone: 2 to 64 pieces", "",
        "**hierarchical n (N 1 1) (cut along the length only) and, on the 2M chute, "
        "(16 2 2), against scotch; processor faces counted once; per rank: the piece with "
        "the most**", "",
        report.markdown_table(pieces[PIECES_COLUMNS], "{:.4g}"), "",
        f"## Estimate: the chute on {cells} cells and {RANKS_2M} ranks", "",
        f"The mesh: the tutorial's chute with (nx, ny, nzIn, nzAir) = {CHUTE_2M}, 4.3 times "
        "the default in every direction (the fine mesh of benchmarks/run is 2 times), made "
        f"and decomposed into {RANKS_2M} here (decomposePar only, no {RANKS_2M}-rank run). "
        "Peak memory: " + (", ".join(memory) or "not measured") + "; the serial run in "
        "the inputs. The other inputs are measured on this machine; the networks are "
        f"assumed ({networks}: the nominal link rates at 80 %, latencies assumed, typical "
        "of RDMA and of TCP).", "",
        "```", MODEL.rstrip(), "```", "",
        "**Estimate per decomposition and network**", "",
        report.markdown_table(est[ESTIMATE_COLUMNS], "{:.4g}"), "",
        "**Measured inputs** (chute-default and chute-fine: the 2-rank scotch runs and "
        "their serial runs; counts per step and per rank)", "",
        report.markdown_table(measured.reset_index(drop=True), "{:.4g}"), "",
        "**Derived**", "",
        report.markdown_table(derived.reset_index(drop=True), "{:.4g}"), "",
        "## Notes", "",
        "- Time per step: as benchmarks/run (the master's ExecutionTime from the end of the "
        "first step to the end of the last, divided by the steps), fixed steps from the "
        "tutorial's initial state; the silo's 100 steps of 5e-4 s are its first 0.05 s.",
        "- Processor faces: decomposePar's count, each face between two pieces once; per "
        "rank, a piece's faces on all its processor patches.",
        "- A 2-rank speed-up here is bounded by what two cores of this machine give two "
        "runs: s_mem in the inputs (a serial run beside another against alone).",
        "- MPI counts: benchmarks/mpi_counts.c, a PMPI interposer (LD_PRELOAD) that counts "
        "every send and collective and the bytes sent, on runs of "
        f"{COUNT_STEPS[0]} and {COUNT_STEPS[1]} steps, differenced (start-up and the last "
        "write are out).",
        "- Left out of the estimate: iterations growing with the ranks beyond the 2-rank "
        "ratio, network contention, faster links between the ranks of one node (every "
        "message pays the network's latency), writing fields (the tutorial writes every "
        "0.5 s), decomposePar and reconstructPar; the 2M step from the fine chute's first "
        "0.1 s (chute_wall_time.csv), while the flow is still filling the chute.",
    ]
    MD.write_text("\n".join(text).rstrip() + "\n")


def main(argv: list[str]) -> int:
    global LOCK
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--estimate-only", action="store_true",
                        help="re-measure the model's inputs and rewrite the estimate; keep "
                             "the 2-rank table and the decomposePar table")
    parser.add_argument("--lock", default=DEFAULT_LOCK,
                        help=f"the shared CPU lock file (default {DEFAULT_LOCK})")
    parser.add_argument("--no-lock", action="store_true", help="take no lock")
    args = parser.parse_args(argv)
    LOCK = None if args.no_lock else args.lock
    for exe in ("decomposePar", "granularInterFoam", "mpirun", "mpicc", "gmsh"):
        if shutil.which(exe) is None:
            sys.exit(f"{exe} not found: source etc/bashrc (and scripts/install-dependencies, "
                     "./Allwmake) first")
    # One scotch thread: the same decomposition at every run (see the markdown)
    os.environ.setdefault("SCOTCH_PTHREAD_NUMBER", "1")
    WORK.mkdir(parents=True, exist_ok=True)
    RESULTS.mkdir(parents=True, exist_ok=True)

    wanted = CASES if not args.estimate_only else [c for c in CASES if c.name.startswith("chute")]
    bases = {c.name: base_case(c) for c in wanted}
    runs: dict[str, dict[str, Timed]] = {}
    case_2m, mesh_info = chute_2m_case()
    if args.estimate_only:
        table = pd.read_csv(TABLE_CSV)
        pieces = pd.read_csv(PIECES_CSV)
        if not (pieces["case"] == "chute-2M").any() or not (case_2m / "processor0").is_dir():
            pieces = pd.concat([pieces[pieces["case"] != "chute-2M"],
                                pd.DataFrame(decompose_2m(case_2m))], ignore_index=True)
    else:
        rows = []
        for c in CASES:
            r, p = timed_runs(c, bases[c.name], args.repeats)
            runs[c.name] = r
            rows += table_rows(c, r, p)
        table = pd.DataFrame(rows)
        table.to_csv(TABLE_CSV, index=False)
        print(table.to_string(index=False))
        pieces = pd.DataFrame(pieces_table(bases) + decompose_2m(case_2m))
    for key, value in mesh_info.items():
        pieces.loc[pieces["case"] == "chute-2M", key] = value
    pieces["n"] = pieces["n"].fillna("")
    pieces.to_csv(PIECES_CSV, index=False)
    print(pieces.to_string(index=False))

    inputs = measure_inputs(bases, args.repeats, runs or None, case_2m)
    at_64 = pieces[(pieces["case"] == "chute-2M") & (pieces["pieces"] == RANKS_2M)
                   & ((pieces["method"] == "scotch") | (pieces["n"] == "(16 2 2)"))]
    est, derived = estimate(inputs, at_64.to_dict("records"))
    inputs_table = pd.DataFrame(
        [{"input": k, "value": v, "kind": "measured"} for k, v in inputs.items()]
        + [{"input": k, "value": v, "kind": "derived"} for k, v in derived.items()])
    inputs_table.to_csv(INPUTS_CSV, index=False)
    est.to_csv(ESTIMATE_CSV, index=False)
    print(inputs_table.to_string(index=False))
    print(est.to_string(index=False))
    write_markdown(table, pieces, inputs_table, est, args.repeats)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
