"""granularInterFoam benchmarks: cost per step against stock interFoam, MPI speed-up, memory.

Usage: ``benchmarks/run [--repeats N] [--steps N] [--no-chute]`` (from anywhere). Writes
``benchmarks/RESULTS.md`` and ``benchmarks/results/*.csv``. These are measurements, not
tests: nothing here passes or fails.

Method: every variant runs the same case with a fixed time step for the same number of
steps and the same linear-solver settings; the variants are interleaved and repeated, and
the median wall time per step is reported, split by OpenFOAM's profiling into the linear
solves and the rest, with the linear-solver iterations and the peak resident memory (GNU
time). Wall times on this machine vary by 10-20 % from run to run, so the same variants'
instructions per step (callgrind, start-up differenced out) are reported too, and the
ceiling that two cores give two independent serial runs.

The 3D case is the holyoakeChute38 tutorial on its default mesh (25 600 cells) and on a
finer one (204 800 cells, twice as fine in every direction), on 1 and 2 ranks: cost per
step at a fixed step (speed-up, memory per million cells), and the wall time per simulated
second of an adaptive-step run (maxCo 0.5) over its first CHUTE_WINDOW seconds, on 2
ranks.
"""

from __future__ import annotations

import argparse
import dataclasses
import re
import shutil
import statistics
import subprocess
import sys
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pandas as pd

import profile_steps
from benchmark_cases import (PROJECT, RESULTS, TUTORIALS, WORK, Run, Variant, before,
                             chute_cells, chute_variants, iterations, machine, prepare_variant,
                             run_variant, variants)
from granular_validation.core import report
from granular_validation.core.caseinfo import set_entry
from granular_validation.core.run import prepare


def reference_of(name: str, stock: str) -> str:
    """The stock interFoam run a variant is compared with: the one of the same settings."""
    return f"{stock}-before" if name.endswith("-before") else stock


def _interleaved(vs: list[Variant], repeats: int, steps: int,
                 dt: Callable[[Variant], float]) -> dict[str, list[Run]]:
    """Every repeat runs every variant once, so that a slow spell of the machine spreads
    over all variants instead of biasing one."""
    runs: dict[str, list[Run]] = {v.name: [] for v in vs}
    for repeat in range(repeats):
        for v in vs:
            case = prepare_variant(v, steps, dt(v), f"r{repeat}")
            runs[v.name].append(run_variant(v, case, steps))
            shutil.rmtree(case)
    return runs


def throughput_ceiling(v: Variant, repeats: int, steps: int, dt: float) -> dict[str, object]:
    """What two cores give to two independent serial runs of the same case: the ceiling of
    a 2-rank speed-up on this machine that no decomposition can pass (shared memory
    bandwidth and caches, or two virtual cores on one physical core)."""
    alone, together = [], []
    for repeat in range(repeats):
        case = prepare_variant(v, steps, dt, f"ceiling{repeat}-0")
        alone.append(run_variant(v, case, steps).per_step)
        shutil.rmtree(case)
        cases = [prepare_variant(v, steps, dt, f"ceiling{repeat}-{i}") for i in range(2)]
        with ThreadPoolExecutor(2) as pool:
            both = list(pool.map(lambda c: run_variant(v, c, steps).per_step, cases))
        together.append(sum(both) / 2)
        for case in cases:
            shutil.rmtree(case)
    one, two = statistics.median(alone), statistics.median(together)
    return {"case": v.name, "alone s/step": one, "two at once s/step": two,
            "slow-down": two / one, "speed-up ceiling": 2 * one / two}


def _cost_row(v: Variant, runs: list[Run], reference: list[Run] | None,
              serial: list[Run] | None) -> dict[str, object]:
    """The table row of one variant: medians over its repeats."""
    per_step = statistics.median(r.per_step for r in runs)
    solvers = statistics.median(r.solvers_per_step for r in runs)
    rest = statistics.median(r.per_step - r.solvers_per_step for r in runs)
    row: dict[str, object] = {
        "variant": v.name, "ranks": v.ranks,
        "median s/step": per_step,
        "min s/step": min(r.per_step for r in runs), "max s/step": max(r.per_step for r in runs),
        "linear solvers s/step": solvers, "other s/step": rest,
        "U iterations/step": statistics.median(r.u_iterations for r in runs),
        "p_rgh iterations/step": statistics.median(r.p_iterations for r in runs),
    }
    if reference is not None:
        row["ratio"] = per_step / statistics.median(r.per_step for r in reference)
        row["ratio of other"] = rest / statistics.median(
            r.per_step - r.solvers_per_step for r in reference)
    if serial is not None:
        speed_up = statistics.median(r.per_step for r in serial) / per_step
        row["speed-up vs 1 rank"] = speed_up
        row["efficiency"] = speed_up / v.ranks
    row["peak RSS [MiB]"] = max(r.rss for r in runs)
    return row


#: Simulated seconds of the adaptive-step chute runs
CHUTE_WINDOW = 0.1


def _chute_dt(v: Variant) -> float:
    # Fixed steps from the initial state: at 1 ms the default mesh blew up in 9 steps
    # (Courant number 0.16 to 10); the adaptive run starts at 0.1 ms and grows the step
    return {"default": 2.5e-4, "fine": 1.25e-4}[v.name.split("-")[1]]


def _limiting_cells(case: Path) -> dict[str, object]:
    """Which kind of cell set the time step (granularCourant's courant.dat): the share of
    the steps set by each, and the median position of the cell with the largest Courant
    number of the kind that set most steps."""
    path = next((case / "postProcessing" / "granularDiagnostics").glob("*/courant.dat"), None)
    if path is None:
        return {}
    header = next(line for line in path.read_text().splitlines() if line.startswith("# Time"))
    table = pd.read_csv(path, sep="\t", comment="#", header=None, names=header[1:].split())
    shares = table["limitedBy"].value_counts(normalize=True)
    row: dict[str, object] = {f"set by {kind} [%]": 100 * shares.get(kind, 0.0)
                              for kind in ("grains", "interface", "ambient", "maxDeltaT")}
    cells = [k for k in ("grains", "interface", "ambient") if k in shares.index]
    if cells:
        kind = max(cells, key=lambda k: shares[k])
        chosen = table[table["limitedBy"] == kind]
        row["where (median, of the most limiting kind)"] = (
            f"{kind} at ({chosen[f'{kind}X'].median():.3g}, {chosen[f'{kind}Y'].median():.3g}, "
            f"{chosen[f'{kind}Z'].median():.3g}) m")
    return row


def adaptive_run(v: Variant, end_time: float, simulated: float,
                 evaluate: Callable[[Path], dict[str, object]] | None = None) -> dict[str, object]:
    """One adaptive-step run of a tutorial from its start (its own Courant limits, fields
    written at the end only): wall time, steps, iterations and which cells set the step.
    end_time in the tutorial's units of endTime, simulated in seconds. Without evaluate
    the function objects are off; with it they run, the fields are reconstructed and
    evaluate(case) adds its columns (the answers of the run)."""
    case = WORK / f"{v.name}-adaptive"
    if case.exists():
        shutil.rmtree(case)
    prepare(TUTORIALS / v.tutorial, case, {**v.settings, "endTime": f"{end_time:g}",
                                           "writeInterval": f"{end_time:g}"})
    if evaluate is None:
        set_entry(case, "system/controlDict", "functions", "{}")
    for file, entry, value in v.edits:
        set_entry(case, file, entry, value)
    cmd = [v.solver]
    if v.ranks > 1:
        subprocess.run(["decomposePar", "-force"], cwd=case, check=True, capture_output=True)
        cmd = ["mpirun", "-np", str(v.ranks), v.solver, "-parallel"]
    proc = subprocess.run(cmd, cwd=case, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"{v.name} failed in {case}:\n{proc.stdout[-1500:]}")
    clocks = re.findall(r"ExecutionTime = ([\d.e+-]+) s", proc.stdout)
    n_steps = len(re.findall(r"^Time = ", proc.stdout, re.MULTILINE))
    # From the end of the first step, as the fixed-step runs (the first step carries
    # one-off work)
    wall = float(clocks[-1]) - float(clocks[0])
    cells = int(re.search(r"nCells:\s*(\d+)",
                          (case / "constant" / "polyMesh" / "owner").read_text(errors="replace")[:2000])[1])
    row = {"settings": "before" if v.name.endswith("-before") else "now",
           "cells": cells, "ranks": v.ranks, "simulated [s]": simulated, "steps": n_steps,
           "mean dt [s]": simulated / n_steps, "wall [s]": wall,
           "wall per simulated second [s]": wall / simulated,
           "U iterations/step": iterations(proc.stdout, "U[xyz]") / n_steps,
           "p_rgh iterations/step": iterations(proc.stdout, "p_rgh") / n_steps,
           **_limiting_cells(case)}
    if evaluate is not None:
        if v.ranks > 1:
            subprocess.run(["reconstructPar", "-latestTime"], cwd=case, check=True,
                           capture_output=True)
        row.update(evaluate(case))
    shutil.rmtree(case)
    return row


#: The column collapse tutorial (a = 6.26, cells of 0.7 d) on 2 ranks from its start to
#: t* = COLLAPSE_END (the fall and the spreading; --collapse-end 6 for the whole run), now
#: and with the settings before: its own section of RESULTS.md, which the other
#: benchmarks keep (benchmarks/run --collapse-only rewrites it alone)
COLLAPSE_END = 2.0
COLLAPSE_SECTION = ("<!-- collapse tutorial: benchmarks/run --collapse-only rewrites this "
                    "section -->", "<!-- end of collapse tutorial -->")


def _collapse_answers(case: Path) -> dict[str, object]:
    """The front and the height at the axis at the end of a collapse run (the run-out and
    the final height when it ran to t* = 6)."""
    from granular_validation.cases import collapse

    result = collapse.evaluate(collapse.read_run(case))
    return {"front/L0": result.runout, "height at the axis/L0": result.height,
            "granular volume change": result.volume_change}


def collapse_tutorial(end: float) -> pd.DataFrame:
    """The tutorial collapse from its start to t* = end on 2 ranks, now and before; its
    front ('L_inf/L0' at the end: the run-out at t* = 6) and height at the axis."""
    import math
    from granular_validation.core.caseinfo import read_case_settings

    settings = read_case_settings(TUTORIALS / "columnCollapse")
    time_scale = math.sqrt(float(settings["a"]) * float(settings["L0"]) / float(settings["g0"]))
    v = Variant("collapse-tutorial-2ranks", "columnCollapse", "granularInterFoam", {}, ranks=2)
    rows = [{"t* end": end, **adaptive_run(w, end, end * time_scale, _collapse_answers)}
            for w in (v, before(v))]
    table = pd.DataFrame(rows)
    table["speed-up"] = table["wall [s]"].iloc[1] / table["wall [s]"]
    return table


def write_section(markers: tuple[str, str], text: str) -> None:
    """Put a section into RESULTS.md between its markers, replacing its previous version
    (or appending it)."""
    path = PROJECT / "benchmarks" / "RESULTS.md"
    old = path.read_text() if path.exists() else ""
    start, end = markers
    if start in old and end in old:
        head, rest = old.split(start, 1)
        new = head + text + rest.split(end, 1)[1]
    else:
        new = old.rstrip("\n") + "\n\n" + text + "\n"
    path.write_text(new)


def kept_section(markers: tuple[str, str]) -> str | None:
    """A section of RESULTS.md as it is, markers included (None if absent)."""
    path = PROJECT / "benchmarks" / "RESULTS.md"
    old = path.read_text() if path.exists() else ""
    start, end = markers
    if start not in old or end not in old:
        return None
    return start + old.split(start, 1)[1].split(end, 1)[0] + end


def collapse_section(table: pd.DataFrame) -> str:
    return "\n".join([
        COLLAPSE_SECTION[0], "",
        "**Column collapse tutorial (a = 6.26, "
        f"{table['cells'].iloc[0]} cells), adaptive step, from its start to t* = "
        f"{table['t* end'].iloc[0]:g} on 2 ranks: now and with the settings before "
        "(U to 1e-12, p_rgh by PCG, every cell held to maxCo); 'speed-up' against "
        "before**", "",
        report.markdown_table(table, "{:.4g}"), "",
        COLLAPSE_SECTION[1]])


def chute_benchmarks(repeats: int, steps: int) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Cost per step at a fixed step (1 and 2 ranks, both meshes), and the wall time per
    simulated second of adaptive 2-rank runs."""
    vs = chute_variants()
    runs = _interleaved(vs, repeats, steps, _chute_dt)
    rows = []
    for v in vs:
        stock = runs[reference_of(v.name, "chute-fine-noSlipWalls-interFoam-Newtonian")] \
            if "noSlipWalls" in v.name else None
        serial = runs[v.name.replace("2ranks", "1rank")] if v.ranks > 1 else None
        row = _cost_row(v, runs[v.name], stock, serial)
        cells = chute_cells(v)
        row = {"variant": v.name, "cells": cells, "fixed dt [s]": _chute_dt(v), **row}
        if v.ranks == 1:
            row["RSS per million cells [MiB]"] = row["peak RSS [MiB]"] / cells * 1e6
        rows.append(row)
    cost = pd.DataFrame(rows)

    rows = []
    for v in vs:
        if v.ranks != 2 or "noSlipWalls" in v.name:
            continue
        for w in (v, before(v)):
            rows.append({"mesh": v.name.split("-")[1], **adaptive_run(w, CHUTE_WINDOW, CHUTE_WINDOW)})
    return cost, pd.DataFrame(rows)


#: Time to solution: the inclined plane at nz = 64 from rest to the Bagnold profile
TTS_NZ = 64
TTS_TOLERANCE = 1e-3

#: (name, caseSettings entries, (file, entry, value) edits of the other dictionaries)
TTS_VARIANTS: list[tuple[str, dict[str, str], list[tuple[str, str, str]]]] = [
    ("default (maxCo 0.5, PCG)", {}, []),
    ("maxCo 1", {"maxCo": "1"}, []),
    ("maxCo 2", {"maxCo": "2"}, []),
    ("maxCo 5", {"maxCo": "5"}, []),
    ("2 outer correctors", {}, [("system/fvSolution", "PIMPLE.nOuterCorrectors", "2")]),
    ("no momentum predictor", {}, [("system/fvSolution", "PIMPLE.momentumPredictor", "no")]),
    # Both entries: foamDictionary expands p_rghFinal's $p_rgh when it reads the file
    ("GAMG pressure", {}, [("system/fvSolution", "solvers.p_rgh",
                            "{ solver GAMG; smoother DIC; tolerance 1e-10; relTol 0.01; }"),
                           ("system/fvSolution", "solvers.p_rghFinal",
                            "{ solver GAMG; smoother DIC; tolerance 1e-10; relTol 0; }")]),
]


def time_to_solution(repeats: int) -> pd.DataFrame:
    """Simulated and wall time for the inclined plane (nz = TTS_NZ, from rest) to come
    within TTS_TOLERANCE (relative L2 of u) of the Bagnold profile and stay there."""
    from granular_validation.core import foamio
    from granular_validation.cases import inclined_plane

    rows = []
    walls: dict[str, list[float]] = {name: [] for name, _, _ in TTS_VARIANTS}
    reached: dict[str, tuple[float, int, float]] = {}
    failed: set[str] = set()
    for repeat in range(repeats):
        for name, settings, edits in TTS_VARIANTS:
            case = WORK / f"tts-{len(walls[name])}-{re.sub(r'[^A-Za-z0-9]+', '_', name)}"
            if case.exists():
                shutil.rmtree(case)
            prepare(TUTORIALS / "inclinedPlane", case,
                    {"nz": str(TTS_NZ), "nzAir": str(TTS_NZ // 4), "endTime": "8",
                     "writeInterval": "0.1", **settings})
            for file, entry, value in edits:
                set_entry(case, file, entry, value)
            proc = subprocess.run(["granularInterFoam"], cwd=case, capture_output=True, text=True)
            if proc.returncode != 0:
                failed.add(name)
                shutil.rmtree(case)
                continue
            # (simulated time, step number, wall clock) of every step
            steps = [(float(t), i + 1, float(w)) for i, (t, w) in enumerate(re.findall(
                r"^Time = ([\d.e+-]+)$.*?ExecutionTime = ([\d.e+-]+) s", proc.stdout,
                re.MULTILINE | re.DOTALL))]
            times = foamio.time_dirs(case / "postProcessing" / "profile")
            errors = [(float(t), inclined_plane.evaluate(case, t)[0].u_l2) for t in times]
            above = [t for t, e in errors if e >= TTS_TOLERANCE]
            first = next((t for t, e in errors if e < TTS_TOLERANCE and t > max(above, default=-1)),
                         float("nan"))
            at = next((step for step in steps if step[0] >= first - 1e-9), (float("nan"), -1, float("nan")))
            walls[name].append(at[2])
            reached[name] = (first, at[1], errors[-1][1])
            shutil.rmtree(case)
    for name, _, _ in TTS_VARIANTS:
        if name not in reached:
            rows.append({"variant": name, "simulated [s]": float("nan"), "steps": -1,
                         "wall [s]": float("nan"), "final L2(u)": float("nan"),
                         "note": "failed"})
            continue
        first, n_steps, final = reached[name]
        rows.append({"variant": name, "simulated [s]": first, "steps": n_steps,
                     "wall [s]": statistics.median(walls[name]), "final L2(u)": final,
                     "note": "failed in a repeat" if name in failed else
                     ("never within the tolerance" if first != first else "")})
    return pd.DataFrame(rows)


#: The momentum (U) linear solve in callgrind's function names
U_SOLVE = "Foam::fvMatrix<Foam::Vector<double> >::solveSegregated(Foam::dictionary const&)"


def instruction_counts() -> pd.DataFrame:
    """Instructions per step (callgrind, start-up excluded) of every column-collapse variant
    and of the chute against stock interFoam: what the wall times measure, without this
    machine's 10-20 % noise."""

    collapse = {v.name: v for v in variants((100, 50))}
    names = ["interFoam-Newtonian", "interFoam-Newtonian-before", "interFoam-muI",
             "granularInterFoam-Jop-cap", "granularInterFoam-Jop-cap-before",
             "granularInterFoam-Jop-ChauchatMedale", "granularInterFoam-BarkerGray-cap"]
    # The momentum matrix's stiffness is set by the viscosity cap: the collapse's etaMax
    # (50 Pa s) a tenth and ten times
    jop = collapse["granularInterFoam-Jop-cap"]
    stiffness = [dataclasses.replace(jop, name=f"granularInterFoam-Jop-cap-etaMax{eta_max}",
                                     settings={**jop.settings, "etaMax": eta_max})
                 for eta_max in ("5", "500")]
    chute, chute_dt = profile_steps.profile_variants("chute", None)
    chute = chute + [before(v) for v in chute]
    tables = [("column collapse 100 x 50", profile_steps.per_step(
                  [collapse[n] for n in names] + stiffness, 1e-4, (5, 15)),
               "interFoam-Newtonian"),
              ("3D chute 25 600 cells, no-slip walls", profile_steps.per_step(
                  chute, chute_dt, (3, 8)), chute[1].name)]
    rows = []
    for case, table, reference in tables:
        def split(name: str) -> tuple[float, float, float]:
            total = table.loc["PROGRAM TOTALS", name]
            u = table.loc[U_SOLVE, name] if U_SOLVE in table.index else 0.0
            return total, u, total - u
        for name in table.columns:
            ref_total, _, ref_rest = split(reference_of(name, reference))
            total, u, rest = split(name)
            u_its = table.loc["U iterations", name] if "U iterations" in table.index else float("nan")
            rows.append({"case": case, "variant": name, "M instr/step": total / 1e6,
                         "U iterations/step": u_its,
                         "U solve M/step": u / 1e6, "other M/step": rest / 1e6,
                         "ratio": total / ref_total, "ratio without the U solve": rest / ref_rest})
    return pd.DataFrame(rows)


#: The nonlocal rheology's cost is measured against localMuI on the same case: the
#: column collapse (100 x 50, dt 1e-4 s) and the inclined plane (nz 64, dt 1e-3 s)
NONLOCAL = {"rheology": "nonlocalFluidity"}
NONLOCAL_TARGET = 1.25
NONLOCAL_SECTION = ("<!-- nonlocal cost: benchmarks/run --nonlocal-only rewrites this section -->",
                    "<!-- end of nonlocal cost -->")


def nonlocal_variants() -> list[tuple[Variant, float]]:
    """(variant, fixed step) pairs: each case with localMuI, then with nonlocalFluidity."""
    collapse = next(v for v in variants((100, 50)) if v.name == "granularInterFoam-Jop-cap")
    cases = ((collapse, "columnCollapse", 1e-4),
             (Variant("", "inclinedPlane", "granularInterFoam", {"nz": "64", "nzAir": "16"}),
              "inclinedPlane", 1e-3))
    out = []
    for v, name, dt in cases:
        out += [(dataclasses.replace(v, name=f"{name}-localMuI"), dt),
                (dataclasses.replace(v, name=f"{name}-nonlocalFluidity",
                                     settings={**v.settings, **NONLOCAL}), dt)]
    return out


def nonlocal_cost(repeats: int, steps: int, instructions: bool) -> pd.DataFrame:
    """Cost per step of nonlocalFluidity against localMuI on each case: the median wall time
    of interleaved runs and, with valgrind, the instructions per step (callgrind, runs of 15
    and 5 steps differenced), which this machine's load does not change."""
    pairs = nonlocal_variants()
    dts = {v.name: dt for v, dt in pairs}
    vs = [v for v, _ in pairs]
    runs = _interleaved(vs, repeats, steps, lambda v: dts[v.name])
    rows = []
    for local, nonlocal_ in zip(vs[::2], vs[1::2]):
        counts = {}
        if instructions:
            table = profile_steps.per_step([local, nonlocal_], dts[local.name], (5, 15))
            counts = {name: table.loc["PROGRAM TOTALS", name] for name in table.columns}
        for v in (local, nonlocal_):
            row = _cost_row(v, runs[v.name], runs[local.name], None)
            row["cells"] = _cells(v)
            if counts:
                row["M instr/step"] = counts[v.name] / 1e6
                row["instruction ratio"] = counts[v.name] / counts[local.name]
            rows.append(row)
    return pd.DataFrame(rows)


def _cells(v: Variant) -> int:
    if v.tutorial == "inclinedPlane":
        return int(v.settings["nz"]) + int(v.settings["nzAir"])
    return 100 * 50


def nonlocal_section(table: pd.DataFrame, repeats: int, steps: int) -> str:
    """The RESULTS.md section of the nonlocal cost, between its markers."""
    return "\n".join([
        NONLOCAL_SECTION[0], "",
        f"**Nonlocal fluidity (rheology nonlocalFluidity) against localMuI: cost per step, "
        f"fixed dt, {steps} steps, median of {repeats} interleaved runs; 'ratio' and "
        f"'instruction ratio' are against the localMuI run of the same case (target at most "
        f"{NONLOCAL_TARGET:g})**", "",
        report.markdown_table(table, "{:.4g}"), "",
        NONLOCAL_SECTION[1]])


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--steps", type=int, default=100)
    parser.add_argument("--cells", type=int, nargs=2, default=(200, 100),
                        help="column-collapse mesh nx nz")
    parser.add_argument("--dt", type=float, default=1e-4)
    parser.add_argument("--chute-steps", type=int, default=20)
    parser.add_argument("--no-chute", action="store_true", help="no 3D chute benchmark")
    parser.add_argument("--collapse-end", type=float, default=COLLAPSE_END,
                        help="t* at which the collapse tutorial's runs stop (6: the whole run)")
    parser.add_argument("--no-collapse", action="store_true",
                        help="keep RESULTS.md's section of the collapse tutorial's whole run")
    parser.add_argument("--collapse-only", action="store_true",
                        help="only the collapse tutorial's whole run, now and before (rewrites "
                             "its section of RESULTS.md, keeps the rest)")
    parser.add_argument("--no-tts", action="store_true", help="no time-to-solution study")
    parser.add_argument("--no-instructions", action="store_true",
                        help="no callgrind instruction counts (needs valgrind)")
    parser.add_argument("--nonlocal-only", action="store_true",
                        help="only the nonlocal rheology's cost against localMuI (rewrites "
                             "its section of RESULTS.md, keeps the rest)")
    args = parser.parse_args(argv)

    WORK.mkdir(parents=True, exist_ok=True)
    RESULTS.mkdir(parents=True, exist_ok=True)
    with_instructions = not args.no_instructions and shutil.which("valgrind") is not None
    collapse_text = kept_section(COLLAPSE_SECTION)
    if not (args.no_collapse or args.nonlocal_only):
        collapse_table = collapse_tutorial(args.collapse_end)
        collapse_table.to_csv(RESULTS / "collapse_tutorial.csv", index=False)
        print(collapse_table.to_string(index=False))
        collapse_text = collapse_section(collapse_table)
        if args.collapse_only:
            write_section(COLLAPSE_SECTION, collapse_text)
            return 0
    nonlocal_table = nonlocal_cost(args.repeats, args.steps, with_instructions)
    nonlocal_table.to_csv(RESULTS / "nonlocal_cost.csv", index=False)
    print(nonlocal_table.to_string(index=False))
    if args.nonlocal_only:
        write_section(NONLOCAL_SECTION, nonlocal_section(nonlocal_table, args.repeats, args.steps))
        return 0
    vs = variants(tuple(args.cells))
    runs = _interleaved(vs, args.repeats, args.steps, lambda v: args.dt)
    cells = args.cells[0] * args.cells[1]
    rows = []
    for v in vs:
        row = _cost_row(v, runs[v.name], runs[reference_of(v.name, "interFoam-Newtonian")],
                        runs["granularInterFoam-Jop-cap"] if v.ranks > 1 else None)
        rows.append({"variant": v.name, "cells": cells, **row})
    table = pd.DataFrame(rows)
    table.to_csv(RESULTS / "cost_per_step.csv", index=False)
    memory_note = ""
    ceilings = [throughput_ceiling(next(v for v in vs if v.name == "granularInterFoam-Jop-cap"),
                                   args.repeats, args.steps, args.dt)]
    tables = [(f"Column collapse, {args.cells[0]} x {args.cells[1]} cells, fixed dt "
               f"{args.dt:g} s, {args.steps} steps, median of {args.repeats} interleaved runs", table)]
    if not args.no_chute:
        cost, wall = chute_benchmarks(args.repeats, args.chute_steps)
        cost.to_csv(RESULTS / "chute_cost_per_step.csv", index=False)
        wall.to_csv(RESULTS / "chute_wall_time.csv", index=False)
        tables += [(f"3D chute (holyoakeChute38), fixed dt, {args.chute_steps} steps, median "
                    f"of {args.repeats} interleaved runs", cost),
                   (f"3D chute, adaptive step (maxCo 0.5), first {CHUTE_WINDOW:g} s from the "
                    "tutorial's start, 2 ranks", wall)]
        print(cost.to_string(index=False))
        print(wall.to_string(index=False))
        serial = cost[cost["ranks"] == 1].set_index("variant")
        small, large = serial.loc["chute-default-1rank"], serial.loc["chute-fine-1rank"]
        marginal = (large["peak RSS [MiB]"] - small["peak RSS [MiB]"]) \
            / (large["cells"] - small["cells"]) * 1e6
        fine = next(v for v in chute_variants() if v.name == "chute-fine-1rank")
        ceilings.append(throughput_ceiling(fine, args.repeats, args.chute_steps, _chute_dt(fine)))
        memory_note = (f"Memory: {marginal:.0f} MiB per million cells beyond a fixed "
                       f"{small['peak RSS [MiB]'] - marginal * small['cells'] / 1e6:.0f} MiB "
                       "(peak RSS of the serial chute runs on the two meshes; 3D hexahedra, "
                       "two phases, the rheology's fields).")
    if not args.no_instructions and shutil.which("valgrind"):
        instructions = instruction_counts()
        instructions.to_csv(RESULTS / "instructions_per_step.csv", index=False)
        tables.insert(1, ("Instructions per step (callgrind; runs of 15 and 5 steps, 8 and 3 for "
                          "the chute, differenced), against stock interFoam", instructions))
        print(instructions.to_string(index=False))
    ceiling = pd.DataFrame(ceilings)
    ceiling.to_csv(RESULTS / "throughput_ceiling.csv", index=False)
    tables.append(("The machine's ceiling for 2 ranks: two independent serial runs at once "
                   f"against one alone, median of {args.repeats}", ceiling))
    print(ceiling.to_string(index=False))
    if not args.no_tts:
        tts = time_to_solution(args.repeats)
        tts.to_csv(RESULTS / "time_to_solution.csv", index=False)
        tables.append((f"Time to solution: inclined plane, nz = {TTS_NZ}, from rest to within "
                       f"{TTS_TOLERANCE:g} (relative L2 of u) of the Bagnold profile, serial, "
                       f"wall time median of {args.repeats}", tts))
        print(tts.to_string(index=False))
    report.write_markdown_report(
        PROJECT / "benchmarks" / "RESULTS.md", "granularInterFoam benchmarks",
        tables=tables,
        notes=[f"Machine: {machine()}.",
               "Time per step: the solver's ExecutionTime from the end of the first step to "
               "the end of the last (start-up and the first step's one-off work excluded; "
               "the master's CPU time, which is the wall time: serial runs do not wait and "
               "Open MPI's ranks busy-poll), divided by the steps; 'linear solvers' is the "
               "share of OpenFOAM's profiling (controlDict profiling) spent inside "
               "fvMatrix::solve (U, p_rgh and the alpha predictor), 'other' the rest: "
               "assembly, the rheology, MULES, diagnostics. 'ratio' compares the whole step with the stock interFoam run of "
               "the same settings ('-before' with '-before'), 'ratio of other' the part outside "
               "the linear solvers. Peak RSS of serial runs (GNU time).",
               "Settings: 'now' the tutorials' (the collapse's p_rgh by GAMG, the chute's "
               "p_rgh by PCG to 1e-12 with four pressure correctors, and its Laplacians and "
               "surface-normal gradients uncorrected (box mesh); U by PBiCGStab to 1e-6 with "
               "momentumResidual velocity: the residual a velocity correction); '-before' "
               "rows those of commit 5b08afe (p_rgh by PCG to 1e-10, two pressure correctors, "
               "U to an absolute 1e-12 of the momentum residual, courantCells all, the "
               "non-orthogonal corrections computed). Both "
               "solvers read the same fvSolution; "
               "stock interFoam has no momentumResidual, so its U stops at 1e-6 of the "
               "momentum residual. The granular viscosity (up to etaMax) makes the momentum "
               "matrix far stiffer than the Newtonian grains' nu 1e-4 m2/s.",
               "Ceiling for 2 ranks: two copies of a serial run started together share the "
               "2 cores; 2 x (time alone)/(time together) bounds any 2-rank speed-up here.",
               "interFoam-Newtonian: stock interFoam with a Newtonian grain phase (nu 1e-4 m2/s: larger values blow up its PISO corrector at this dt); "
               "interFoam-muI: stock interFoam with this library's muI viscosityModel.",
               "Time to solution: the first written time (every 0.1 s) from which the error stays "
               "below the tolerance; the solver's ExecutionTime at that step, start-up (mesh "
               "and fields read) included. maxCo 2 and 5 give the same run: maxDeltaT "
               "(0.05 s) caps both.",
               "3D chute against stock interFoam: both with no-slip side walls (the Coulomb "
               "walls need granularInterFoam's wall viscosity), stock interFoam's grains Newtonian "
               "(nu 1e-4 m2/s), its PISO corrector; granularInterFoam with its tutorial "
               "settings (mu(I), face viscosity, SIMPLEC).",
               "3D chute: hierarchical decomposition (2 1 1), cut across the chute's length; "
               "the wall time per simulated second of the whole tutorial run is in its README.",
               "Regenerate: benchmarks/run (options --repeats, --steps, --cells, --dt, "
               "--chute-steps, --no-chute, --no-tts, --no-instructions, --nonlocal-only, "
               "--collapse-only, --collapse-end, --no-collapse); the per-function "
               "instruction profile: benchmarks/profile (results/profile.md).",
               "Instructions per step: 'U solve' is fvMatrix<vector>::solveSegregated (the "
               "momentum solve), 'other' everything else in the step; with the same settings "
               "the U solve differs by its iterations (and, now, granularInterFoam's row "
               "scaling).",
               "3D chute and collapse, adaptive step: 'set by' the share of the steps each "
               "kind of cell set (granularCourant's courant.dat; 'growth' steps, whose rise "
               "was damped, are in no column), 'where' the median position of the limiting "
               "cell of the kind that set most."] + ([memory_note] if memory_note else []))
    write_section(NONLOCAL_SECTION, nonlocal_section(nonlocal_table, args.repeats, args.steps))
    if collapse_text:
        write_section(COLLAPSE_SECTION, collapse_text)
    print(table.to_string(index=False))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
