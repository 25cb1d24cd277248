"""The benchmarks' cases and how one is run and measured, shared by ``run_benchmarks.py``,
``profile_steps.py`` and ``decomposition.py`` (each a script: ``benchmarks/run``,
``benchmarks/profile``, ``benchmarks/decomposition.py``, importing this module beside it).

A :class:`Variant` is one solver set-up on one tutorial (settings, transport, other
edits, ranks); :func:`prepare_variant` copies and sets it up for a fixed number of fixed
steps with OpenFOAM's profiling, :func:`run_variant` runs it and measures the time per
step, the linear solves' share, the iterations and the peak memory (:class:`Run`).
:func:`solve` runs a prepared case to its end, timed (``amr_collapse.py``,
``collapse_levels.py``). :func:`variants` are the column-collapse set-ups, :func:`chute_variants` the chute's, each
with its ``-before`` twin (:func:`before`: the settings before the speed work of issue 16).
"""

from __future__ import annotations

import dataclasses
import os
import platform
import re
import shutil
import subprocess
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from granular_validation.core import paths, report
from granular_validation.core.caseinfo import set_entry
from granular_validation.core.run import prepare


if TYPE_CHECKING:
    import pandas as pd

PROJECT = paths.PROJECT_DIR
TUTORIALS = paths.TUTORIALS_DIR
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
    #: (file, entry, value) edits of other case files, after setFields
    edits: tuple[tuple[str, str, str], ...] = ()


def prepare_variant(v: Variant, steps: int, dt: float, tag: str) -> Path:
    case = WORK / f"{v.name}-{tag}"
    if case.exists():
        shutil.rmtree(case)  # benchmark cases are our own scratch copies
    prepare(TUTORIALS / v.tutorial, case, v.settings)
    for entry, value in (("adjustTimeStep", "no"), ("deltaT", f"{dt:g}"),
                         ("endTime", f"{steps * dt:.10g}"), ("writeInterval", f"{steps * dt:.10g}")):
        set_entry(case, "system/controlDict", entry, value)
    set_entry(case, "system/controlDict", "functions", "{}")
    set_entry(case, "system/controlDict", "profiling", PROFILING)
    for entry, value in v.transport.items():
        set_entry(case, "constant/transportProperties", entry, value)
    for file, entry, value in v.edits:
        set_entry(case, file, entry, value)
    if v.ranks > 1:
        subprocess.run(["decomposePar", "-force"], cwd=case, check=True, capture_output=True)
    return case


#: ESI OpenFOAM's own profiling: the time of the time loop and of every linear solve in it
PROFILING = "{ active true; cpuInfo false; memInfo false; sysInfo false; }"


#: The tutorials' settings before the speed work (issue 16, from
#: commit 5b08afe): "-before" variants put them back, so that each table shows the change
#: side by side. U to an absolute 1e-12 of the momentum residual, p_rgh by conjugate
#: gradients, every cell held to maxCo, two pressure correctors (the chute now runs four),
#: the non-orthogonal corrections computed (the chute's box mesh now drops them).
#: The exact keywords UFinal and p_rghFinal take precedence over the tutorials' "U.*" and
#: $p_rgh.
BEFORE: tuple[tuple[str, str, str], ...] = (
    ("system/fvSolution", "solvers.U",
     "{ solver PBiCGStab; preconditioner DILU; tolerance 1e-12; relTol 0; }"),
    ("system/fvSolution", "solvers.UFinal",
     "{ solver PBiCGStab; preconditioner DILU; tolerance 1e-12; relTol 0; }"),
    ("system/fvSolution", "solvers.p_rgh",
     "{ solver PCG; preconditioner DIC; tolerance 1e-10; relTol 0.01; }"),
    ("system/fvSolution", "solvers.p_rghFinal",
     "{ solver PCG; preconditioner DIC; tolerance 1e-10; relTol 0; }"),
    ("constant/granularProperties", "courantCells", "all"),
    ("constant/granularProperties", "momentumResidual", "equation"),
    ("system/fvSolution", "PIMPLE.nCorrectors", "2"),
    ("system/fvSchemes", "laplacianSchemes.default", "Gauss linear corrected"),
    ("system/fvSchemes", "snGradSchemes.default", "corrected"),
)


def before(v: Variant) -> Variant:
    """The variant with the settings before the speed work."""
    return dataclasses.replace(v, name=f"{v.name}-before", edits=v.edits + BEFORE)


@dataclass
class Run:
    """One run of a variant: time loop and linear solves per step, iterations per step."""

    per_step: float
    solvers_per_step: float
    #: linear-solver iterations per step: U (all components) and p_rgh
    u_iterations: float
    p_iterations: float
    #: peak resident memory [MiB]; NaN for MPI runs
    rss: float


def profiling(case: Path) -> tuple[float, float]:
    """Seconds of the time loop and of the linear solves inside it, from the last time's
    uniform/profiling (the master's, in parallel)."""
    roots = [case / "processor0", case]
    files = sorted((f for root in roots for f in root.glob("*/uniform/profiling")),
                   key=lambda f: float(f.parts[-3]))
    if not files:
        raise RuntimeError(f"no uniform/profiling written in {case}")
    triggers = re.findall(r"id\s+(\d+);\s*(?:parentId\s+(\d+);)?\s*description\s+\"([^\"]*)\";"
                          r"\s*calls\s+\d+;\s*totalTime\s+([\d.e+-]+);", files[-1].read_text())
    parent = {i: p for i, p, _, _ in triggers}
    loop = next(i for i, _, d, _ in triggers if d.startswith("time.run()"))

    def in_loop(i: str) -> bool:
        while i:
            if i == loop:
                return True
            i = parent.get(i, "")
        return False

    total = next(float(t) for i, _, _, t in triggers if i == loop)
    solves = sum(float(t) for i, _, d, t in triggers
                 if d.startswith("fvMatrix::solve.") and in_loop(parent[i]))
    return total, solves


def iterations(log: str, pattern: str) -> int:
    """Linear-solver iterations of the fields matching ``pattern`` over a solver log."""
    return sum(int(n) for n in re.findall(
        rf"Solving for {pattern}, .*No Iterations (\d+)", log))


def run_variant(v: Variant, case: Path, steps: int) -> Run:
    """Run one prepared case (steps fixed steps) and measure it."""
    cmd = [v.solver] if v.ranks == 1 else ["mpirun", "-np", str(v.ranks), v.solver, "-parallel"]
    proc = subprocess.run(["/usr/bin/time", "-f", "MAXRSS %M"] + cmd, cwd=case,
                          capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"{v.name} failed in {case}:\n{proc.stdout[-1500:]}{proc.stderr[-1500:]}")
    rss = float(re.search(r"MAXRSS (\d+)", proc.stderr).group(1)) / 1024
    # From the end of the first step to the end of the last: the first step carries
    # one-off work (the mesh's demand-driven geometry, Open MPI's connections), which
    # made a 20-step 2-rank run of the small chute 15 % slower per step
    clocks = [float(t) for t in re.findall(r"ExecutionTime = ([\d.e+-]+) s", proc.stdout)]
    per_step = (clocks[-1] - clocks[0]) / (len(clocks) - 1)
    # The linear solves' share of the time loop, from OpenFOAM's profiling
    loop, solves = profiling(case)
    return Run(per_step, per_step * solves / loop,
               iterations(proc.stdout, "U[xyz]") / steps, iterations(proc.stdout, "p_rgh") / steps,
               rss if v.ranks == 1 else float("nan"))


def solve(case: Path, ranks: int, solver: str = "granularInterFoam") -> tuple[str, float]:
    """Run ``solver`` in a prepared ``case`` to its end on ``ranks`` ranks (decomposePar
    first, the pieces cut along x: numberOfSubdomains and coeffs n set to ``ranks``) and
    return its log and wall time [s], the decomposition left out."""
    set_entry(case, "system/decomposeParDict", "numberOfSubdomains", str(ranks))
    if ranks > 1:
        set_entry(case, "system/decomposeParDict", "coeffs.n", f"({ranks} 1 1)")
        subprocess.run(["decomposePar"], cwd=case, check=True, capture_output=True)
        command = ["mpirun", "-np", str(ranks), solver, "-parallel"]
    else:
        command = [solver]
    start = time.monotonic()
    log = subprocess.run(command, cwd=case, check=True, capture_output=True, text=True).stdout
    return log, time.monotonic() - start


def work_folder(keep: Path | None, prefix: str) -> Path:
    """Where a benchmark's cases run: ``keep`` (made if absent), or a fresh scratch
    folder named from ``prefix``."""
    work = keep or Path(tempfile.mkdtemp(prefix=prefix))
    work.mkdir(parents=True, exist_ok=True)
    return work


def write_results(stem: str, title: str, caption: str, table: "pd.DataFrame",
                  notes: list[str]) -> None:
    """A one-table benchmark's results: ``results/<stem>.csv`` and ``results/<stem>.md``
    (the table under ``caption``, then ``notes``)."""
    RESULTS.mkdir(exist_ok=True)
    table.to_csv(RESULTS / f"{stem}.csv", index=False)
    report.write_markdown_report(RESULTS / f"{stem}.md", title, tables=[(caption, table)],
                                 notes=notes)


def variants(collapse_cells: tuple[int, int]) -> list[Variant]:
    """The column-collapse set-ups on ``collapse_cells`` (nx, nz) cells, stock interFoam's
    and granularInterFoam's, with the ``-before`` twins."""
    nx, nz = collapse_cells
    # The tutorial's collapse at a = 1 in a box 4 L0 long: nx x nz cells of L0/(nx/4)
    L0 = 0.02
    dx = 4 * L0 / nx
    collapse = {"a": "1", "L0": f"{L0:g}", "d": "0.0005", "boxLength": "4", "dx": repr(dx),
                "headroom": repr(nz * dx / L0 - 1)}
    newtonian = {"grains.transportModel": "Newtonian", "grains.nu": "1e-4"}
    bg = {"grains.muICoeffs.frictionLaw": "BarkerGray", "grains.muICoeffs.muInf": "0.05",
          "grains.muICoeffs.alpha": "1.9"}
    cm = {"grains.muICoeffs.regularisation": "ChauchatMedale", "grains.muICoeffs.lambda": "1e-3"}
    stock = Variant("interFoam-Newtonian", "columnCollapse", "interFoam", collapse, newtonian)
    granular = Variant("granularInterFoam-Jop-cap", "columnCollapse", "granularInterFoam", collapse)
    return [
        stock,
        before(stock),
        Variant("interFoam-muI", "columnCollapse", "interFoam", collapse),
        granular,
        before(granular),
        Variant("granularInterFoam-Jop-ChauchatMedale", "columnCollapse", "granularInterFoam",
                collapse, cm),
        Variant("granularInterFoam-BarkerGray-cap", "columnCollapse", "granularInterFoam",
                collapse, bg),
        Variant("granularInterFoam-Jop-cap-2ranks", "columnCollapse", "granularInterFoam",
                collapse, ranks=2),
    ]


#: The chute meshes: (nx, ny, nzIn, nzAir)
CHUTE_MESHES = {"default": (100, 16, 10, 6), "fine": (200, 32, 20, 12)}


#: Stock interFoam cannot run the Coulomb walls (their wall viscosity is the rheology's
#: correctWallViscosity, which granularInterFoam calls): for the comparison both solvers
#: get no-slip side walls
NO_SLIP_WALLS = (("0/U", "boundaryField.sideWalls", "{ type noSlip; }"),)


def chute_variants() -> list[Variant]:
    """The chute on both meshes and 1 and 2 ranks, and the no-slip comparison with stock
    interFoam on the fine mesh, with the ``-before`` twins."""
    out = []
    for mesh, (nx, ny, nz_in, nz_air) in CHUTE_MESHES.items():
        settings = {"nx": str(nx), "ny": str(ny), "nzIn": str(nz_in), "nzAir": str(nz_air)}
        for ranks in (1, 2):
            out.append(Variant(f"chute-{mesh}-{ranks}rank{'s' if ranks > 1 else ''}",
                               "holyoakeChute38", "granularInterFoam", settings, ranks=ranks))
    fine = dict(zip(("nx", "ny", "nzIn", "nzAir"), map(str, CHUTE_MESHES["fine"])))
    newtonian = {"grains.transportModel": "Newtonian", "grains.nu": "1e-4"}
    stock = Variant("chute-fine-noSlipWalls-interFoam-Newtonian", "holyoakeChute38",
                    "interFoam", fine, newtonian, edits=NO_SLIP_WALLS)
    granular = Variant("chute-fine-noSlipWalls-granularInterFoam", "holyoakeChute38",
                       "granularInterFoam", fine, edits=NO_SLIP_WALLS)
    out += [stock, before(stock), granular, before(granular)]
    return out


def chute_cells(v: Variant) -> int:
    """Cells of a chute variant's structured mesh: nx ny (nzIn + nzAir)."""
    nx, ny, nz_in, nz_air = (int(v.settings[k]) for k in ("nx", "ny", "nzIn", "nzAir"))
    return nx * ny * (nz_in + nz_air)


def machine() -> str:
    """The machine the benchmarks ran on: CPU, cores, memory, OS, OpenFOAM."""
    cpu = next((line.split(":", 1)[1].strip() for line in Path("/proc/cpuinfo").read_text().splitlines()
                if line.startswith("model name")), platform.processor())
    mem = next((line.split()[1] for line in Path("/proc/meminfo").read_text().splitlines()
                if line.startswith("MemTotal")), "?")
    return (f"{cpu}, {os.cpu_count()} cores, {int(mem) // 1024 // 1024} GiB; "
            f"{platform.platform()}; OpenFOAM {os.environ.get('WM_PROJECT_VERSION', '?')}")
