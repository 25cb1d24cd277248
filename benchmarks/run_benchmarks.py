"""granularInterFoam benchmarks: cost per step against stock interFoam, MPI speed-up, memory.

Usage: ``benchmarks/run [--repeats N] [--steps N]`` (from anywhere). Writes
``benchmarks/RESULTS.md`` and ``benchmarks/results/*.csv``. These are measurements, not
tests: nothing here passes or fails.

Method: every variant runs the same case with a fixed time step for the same number of
steps and the same linear-solver settings; the variants are interleaved and repeated, and
the median wall time per step is reported, with the peak resident memory (GNU time).
"""

from __future__ import annotations

import argparse
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

PROJECT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(PROJECT / "validation"))
from granular_validation import report  # noqa: E402
from granular_validation.study import prepare  # noqa: E402

TUTORIALS = PROJECT / "tutorials" / "granularInterFoam"
WORK = Path(os.environ.get("FOAM_RUN", PROJECT / "run")) / "benchmarks"
RESULTS = PROJECT / "benchmarks" / "results"


@dataclass(frozen=True)
class Variant:
    """One solver set-up on one case."""

    name: str
    tutorial: str
    solver: str
    settings: dict[str, str]
    transport: dict[str, str] = field(default_factory=dict)
    ranks: int = 1


def _foam_set(case: Path, file: str, entry: str, value: str) -> None:
    subprocess.run(["foamDictionary", "-entry", entry, "-set", value, file], cwd=case,
                   check=True, capture_output=True)


def _prepare(v: Variant, steps: int, dt: float, tag: str) -> Path:
    case = WORK / f"{v.name}-{tag}"
    if case.exists():
        shutil.rmtree(case)  # benchmark cases are our own scratch copies
    prepare(TUTORIALS / v.tutorial, case, v.settings)
    for entry, value in (("adjustTimeStep", "no"), ("deltaT", f"{dt:g}"),
                         ("endTime", f"{steps * dt:.10g}"), ("writeInterval", f"{steps * dt:.10g}")):
        _foam_set(case, "system/controlDict", entry, value)
    _foam_set(case, "system/controlDict", "functions", "{}")
    for entry, value in v.transport.items():
        _foam_set(case, "constant/transportProperties", entry, value)
    if v.ranks > 1:
        subprocess.run(["decomposePar", "-force"], cwd=case, check=True, capture_output=True)
    return case


def _run(v: Variant, case: Path) -> tuple[float, float]:
    """Wall seconds of the time loop and peak resident memory [MiB] of one run."""
    cmd = [v.solver] if v.ranks == 1 else ["mpirun", "-np", str(v.ranks), v.solver, "-parallel"]
    proc = subprocess.run(["/usr/bin/time", "-f", "MAXRSS %M"] + cmd, cwd=case,
                          capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"{v.name} failed in {case}:\n{proc.stdout[-1500:]}{proc.stderr[-1500:]}")
    rss = float(re.search(r"MAXRSS (\d+)", proc.stderr).group(1)) / 1024
    # The solver's own clock of the time loop, without start-up
    clocks = re.findall(r"ExecutionTime = ([\d.e+-]+) s", proc.stdout)
    first = float(clocks[0]) if clocks else 0.0
    last = float(clocks[-1]) if clocks else 0.0
    return last - first, (rss if v.ranks == 1 else float("nan"))


def variants(collapse_cells: tuple[int, int]) -> list[Variant]:
    nx, nz = collapse_cells
    collapse = {"nx": str(nx), "nz": str(nz)}
    newtonian = {"grains.transportModel": "Newtonian", "grains.nu": "1e-4"}
    bg = {"grains.muICoeffs.frictionLaw": "BarkerGray", "grains.muICoeffs.muInf": "0.05",
          "grains.muICoeffs.alpha": "1.9"}
    cm = {"grains.muICoeffs.regularisation": "ChauchatMedale", "grains.muICoeffs.lambda": "1e-3"}
    return [
        Variant("interFoam-Newtonian", "columnCollapse", "interFoam", collapse, newtonian),
        Variant("interFoam-muI", "columnCollapse", "interFoam", collapse),
        Variant("granularInterFoam-Jop-cap", "columnCollapse", "granularInterFoam", collapse),
        Variant("granularInterFoam-Jop-ChauchatMedale", "columnCollapse", "granularInterFoam",
                collapse, cm),
        Variant("granularInterFoam-BarkerGray-cap", "columnCollapse", "granularInterFoam",
                collapse, bg),
        Variant("granularInterFoam-Jop-cap-2ranks", "columnCollapse", "granularInterFoam",
                collapse, ranks=2),
    ]


def machine() -> str:
    cpu = next((line.split(":", 1)[1].strip() for line in Path("/proc/cpuinfo").read_text().splitlines()
                if line.startswith("model name")), platform.processor())
    mem = next((line.split()[1] for line in Path("/proc/meminfo").read_text().splitlines()
                if line.startswith("MemTotal")), "?")
    return (f"{cpu}, {os.cpu_count()} cores, {int(mem) // 1024 // 1024} GiB; "
            f"{platform.platform()}; OpenFOAM {os.environ.get('WM_PROJECT_VERSION', '?')}")


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--steps", type=int, default=100)
    parser.add_argument("--cells", type=int, nargs=2, default=(200, 100),
                        help="column-collapse mesh nx nz")
    parser.add_argument("--dt", type=float, default=1e-4)
    args = parser.parse_args(argv)

    WORK.mkdir(parents=True, exist_ok=True)
    RESULTS.mkdir(parents=True, exist_ok=True)
    vs = variants(tuple(args.cells))
    times: dict[str, list[float]] = {v.name: [] for v in vs}
    memory: dict[str, float] = {}
    for repeat in range(args.repeats):
        for v in vs:  # interleaved: every repeat runs every variant once
            case = _prepare(v, args.steps, args.dt, f"r{repeat}")
            seconds, rss = _run(v, case)
            times[v.name].append(seconds / args.steps)
            if rss == rss:  # not NaN: serial runs only
                memory[v.name] = max(memory.get(v.name, 0.0), rss)
            shutil.rmtree(case)

    reference = statistics.median(times["interFoam-Newtonian"])
    serial = statistics.median(times["granularInterFoam-Jop-cap"])
    cells = args.cells[0] * args.cells[1]
    rows = []
    for v in vs:
        per_step = statistics.median(times[v.name])
        rows.append({
            "variant": v.name, "ranks": v.ranks, "cells": cells,
            "median s/step": per_step,
            "min s/step": min(times[v.name]), "max s/step": max(times[v.name]),
            "ratio to interFoam-Newtonian": per_step / reference,
            "speed-up vs 1 rank": serial / per_step if v.ranks > 1 else float("nan"),
            "peak RSS [MiB]": memory.get(v.name, float("nan")),
        })
    table = pd.DataFrame(rows)
    table.to_csv(RESULTS / "cost_per_step.csv", index=False)
    report.write_markdown_report(
        PROJECT / "benchmarks" / "RESULTS.md", "granularInterFoam benchmarks",
        tables=[(f"Column collapse, {args.cells[0]} x {args.cells[1]} cells, fixed dt "
                 f"{args.dt:g} s, {args.steps} steps, median of {args.repeats} interleaved runs", table)],
        notes=[f"Machine: {machine()}.",
               "Wall time per step from the solver's ExecutionTime over the time loop (start-up "
               "excluded), serial and MPI alike; peak RSS of serial runs (GNU time).",
               "interFoam-Newtonian: stock interFoam with a Newtonian grain phase (nu 1e-4 m2/s: larger values blow up its PISO corrector at this dt); "
               "interFoam-muI: stock interFoam with this library's muI viscosityModel.",
               "Regenerate: benchmarks/run (options --repeats, --steps, --cells, --dt)."])
    print(table.to_string(index=False))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
