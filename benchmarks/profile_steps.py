"""Instruction profile per time step of granularInterFoam against stock interFoam.

Usage: ``benchmarks/profile [--cells NX NZ] [--steps N1 N2]`` (valgrind's callgrind).
Writes ``benchmarks/results/profile.md`` and ``benchmarks/results/profile_per_step.csv``.
Where ``benchmarks/results/profile_baseline.csv`` (``profile_baseline_chute.csv`` for the
chute) exists, a ``profile_per_step.csv`` of an earlier commit (BASELINE_COMMIT, made with
that commit's ``benchmarks/profile``), granularInterFoam's counts then are shown too.

Method: each solver runs the column collapse (the benchmark's case and variants) twice
under callgrind, N1 and N2 fixed steps of 1e-4 s. The difference of the two runs'
inclusive instruction counts, divided by N2 - N1, is the cost of one step with the
start-up (libraries, mesh, fields, the first flux correction) and the final write taken
out exactly. Instruction counts do not depend on the machine's load, unlike wall times,
so a change to the solver shows up even when it is a few per cent.
"""

from __future__ import annotations

import argparse
import dataclasses
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd

from benchmark_cases import (CHUTE_MESHES, PROJECT, RESULTS, Variant, chute_variants,
                             iterations, prepare_variant, variants)
from granular_validation.core import report
from granular_validation.core.caseinfo import set_entry

#: The commit that profile_baseline.csv (the collapse) and profile_baseline_chute.csv
#: were measured on, with that commit's benchmarks/profile: before the speed work of the
#: momentum solve, the pressure solver and the time step (issue 16)
BASELINE_COMMIT = "5b08afe"
BASELINE = {"collapse": RESULTS / "profile_baseline.csv",
            "chute": RESULTS / "profile_baseline_chute.csv"}

#: The solvers compared, by benchmark variant name
SOLVERS = ("granularInterFoam-Jop-cap", "interFoam-Newtonian")

#: Functions reported by name (the rest is in the csv): what both solvers do, and the
#: rheology's own work
REPORTED = (
    r"^Foam::PCG::scalarSolve",
    r"^Foam::GAMGSolver::solve\(",
    r"^Foam::PBiCGStab::scalarSolve",
    r"^Foam::fvMatrix<double>::solveSegregated\(",
    r"^Foam::fvMatrix<Foam::Vector<double> >::solveSegregated\(",
    r"^Foam::MULES::",
    r"Foam::fvc::reconstruct<double>\(Foam::GeometricField",
    r"^Foam::fluxReconstruction::reconstruct\(Foam::GeometricField",
    r"^Foam::fv::gaussGrad<Foam::Vector<double> >::calcGrad",
    r"^Foam::fv::gaussGrad<double>::calcGrad",
    r"^Foam::fv::correctedSnGrad<Foam::Vector<double> >::correction",
    r"^Foam::fv::correctedSnGrad<double>::correction",
    r"^Foam::fv::gaussLaplacianScheme<Foam::Vector<double>, double>::fvmLaplacian",
    r"^Foam::fv::gaussLaplacianScheme<Foam::Vector<double>, double>::fvcLaplacian",
    r"^Foam::fvMatrix<Foam::Vector<double> >::H1\(",
    r"^Foam::fvMatrix<Foam::Vector<double> >::H\(",
    r"^Foam::incompressibleTwoPhaseMixture::calcNu",
    r"^Foam::interfaceProperties::correct",
    r"^Foam::granularRheology::correct\(\)",
    r"^Foam::granularRheology::update\(",
    r"^Foam::granularRheology::etaFace",
    r"^Foam::granularRheology::evaluate",
    r"^Foam::granularRheology::updateStatistics",
)


def _function(line: str) -> tuple[str, int] | None:
    """(function, inclusive instructions) of one callgrind_annotate line."""
    m = re.match(r"\s*([\d,]+) \([\s\d.]+%\)\s+(\S.*)$", line)
    if not m:
        return None
    where = m.group(2)
    if re.search(r"\([\d,]+x\)(\s\[[^\]]*\])?$", where):
        return None  # callgrind_annotate's per-context duplicate of a function
    # "file:function [object]": keep the function; inlined code is attributed to
    # "file:main", which is kept with its file
    where = re.sub(r"\s\[[^\]]*\]$", "", where)
    file, _, func = where.partition(":")
    name = func if func and func != "main" else where
    return name, int(m.group(1).replace(",", ""))


def _short(name: str) -> str:
    """The function without a leading return type (``Foam::tmp<...> Foam::fvc::f(...)``)."""
    if name.startswith(("Foam::tmp<", "void ")) and "(" in name:
        head, _, args = name.partition("(")
        return head.rsplit(" ", 1)[-1] + "(" + args
    return name


def _callgrind(solver: str, case: Path) -> dict[str, int]:
    """Inclusive instructions of every function of one run, and its U iterations."""
    out = case / "callgrind.out"
    log = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", solver],
                         cwd=case, check=True, capture_output=True, text=True).stdout
    text = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--threshold=100",
                           str(out)], check=True, capture_output=True, text=True).stdout
    counts: dict[str, int] = {"U iterations": iterations(log, "U[xyz]")}
    for line in text.splitlines():
        if "PROGRAM TOTALS" in line:
            counts["PROGRAM TOTALS"] = int(line.split()[0].replace(",", ""))
            continue
        parsed = _function(line)
        if parsed:
            name, ir = parsed
            counts[name] = counts.get(name, 0) + ir
    return counts


def profile_variants(case: str, cells: tuple[int, ...] | None) -> tuple[list[Variant], float]:
    """The two solvers' variants on the column collapse or the 3D chute, and the step."""
    if case == "collapse":
        by_name = {v.name: v for v in variants(cells or (100, 50))}
        return [by_name[name] for name in SOLVERS], 1e-4
    # The chute with no-slip side walls (stock interFoam cannot run the Coulomb walls)
    mesh = dict(zip(("nx", "ny", "nzIn", "nzAir"), map(str, cells or CHUTE_MESHES["default"])))
    chute = {v.name: v for v in chute_variants()}
    return [dataclasses.replace(chute[f"chute-fine-noSlipWalls-{name}"], settings=mesh,
                                name=f"chute-noSlipWalls-{name}")
            for name in ("granularInterFoam", "interFoam-Newtonian")], 2.5e-4


def per_step(variants: list[Variant], dt: float, steps: tuple[int, int]) -> pd.DataFrame:
    """Instructions per step of every function, one column per variant."""
    columns = {}
    for v in variants:
        runs = []
        for n in steps:
            case_dir = prepare_variant(v, n, dt, f"profile{n}")
            # No write at the end: the two runs' writes differ in content, not per step
            set_entry(case_dir, "system/controlDict", "writeInterval", "1e6")
            runs.append(_callgrind(v.solver, case_dir))
            shutil.rmtree(case_dir)  # a scratch copy, with its callgrind output
        first, second = runs
        columns[v.name] = {f: (second[f] - first.get(f, 0)) / (steps[1] - steps[0])
                           for f in second}
    table = pd.DataFrame(columns).fillna(0.0)
    table.index.name = "function"
    return table


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--case", choices=("collapse", "chute"), default="collapse",
                        help="the column collapse (default) or the 3D chute, no-slip walls")
    parser.add_argument("--cells", type=int, nargs="+",
                        help="nx nz (collapse, default 100 50) or nx ny nzIn nzAir (chute, "
                        "default: the tutorial's)")
    parser.add_argument("--steps", type=int, nargs=2, default=(5, 15))
    args = parser.parse_args(argv)
    variants, dt = profile_variants(args.case, tuple(args.cells) if args.cells else None)
    table = per_step(variants, dt, tuple(args.steps))
    RESULTS.mkdir(parents=True, exist_ok=True)
    suffix = "" if args.case == "collapse" else f"_{args.case}"
    granular, stock = table.columns[:2]
    # Functions above 0.05 % of a step in either solver: the thousands below are noise
    # for this purpose and made the csv 3.5 MB
    shown = (table.abs().max(axis=1) >= 5e-4 * table.loc["PROGRAM TOTALS"].max()) \
        | table.index.isin(["PROGRAM TOTALS", "U iterations"])
    table = table[shown]
    table.sort_values(granular, ascending=False).to_csv(RESULTS / f"profile_per_step{suffix}.csv")

    # The baseline was measured at the default mesh and steps only
    baseline = BASELINE[args.case].exists() and not args.cells and tuple(args.steps) == (
        (5, 15) if args.case == "collapse" else (3, 8))
    if baseline:
        before = pd.read_csv(BASELINE[args.case], index_col=0)
        # The union: functions no longer called show 0 now, new ones 0 before
        table = table.reindex(table.index.union(before.index)).fillna(0.0)
        for position, name in ((1, granular), (3, stock)):
            table.insert(position, f"{name} at {BASELINE_COMMIT}",
                         before[name].reindex(table.index).fillna(0.0))
    total = table.loc["PROGRAM TOTALS"]
    iterations = table.loc["U iterations"]
    rows = []
    for pattern in ("^PROGRAM TOTALS$",) + REPORTED:
        for name in table.index[table.index.str.contains(pattern, regex=True)]:
            label = "one time step" if name == "PROGRAM TOTALS" else f"`{_short(name)[:110]}`"
            rows.append({"function": label, **{
                f"{c} [M instr/step]": table.loc[name, c] / 1e6 for c in table.columns}})
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=PROJECT,
                            capture_output=True, text=True).stdout.strip()
    lines = [
        "# Instructions per time step: granularInterFoam against stock interFoam",
        "",
        f"{'Column collapse' if args.case == 'collapse' else '3D chute, no-slip side walls'} "
        f"({', '.join(f'{k} {n}' for k, n in variants[0].settings.items())}), fixed dt {dt:g} s; "
        f"difference of runs of {args.steps[1]} and {args.steps[0]} steps under callgrind, "
        f"per step (start-up excluded, no write). Commit {commit}; regenerate with "
        "`benchmarks/profile`. Inclusive counts: a function includes what it calls. "
        "granularInterFoam's grains follow mu(I) (the tutorial's law); stock interFoam's are "
        "Newtonian (nu 1e-4 m2/s). Stock interFoam's binary has no symbols: the templates compiled into "
        "it (fvMatrix::H, fvc::reconstruct, MULES) count in its total only, shown here as 0."
        + (f" The columns 'at {BASELINE_COMMIT}' are that commit's own benchmarks/profile of "
           "the same case, with that commit's tutorial settings (p_rgh by PCG, U to an "
           "absolute 1e-12): the reference of the speed work; the commits since also "
           "brought the rheology family and the processor-patch viscosity."
           if baseline else ""),
        "",
        report.markdown_table(pd.DataFrame(rows), "{:.2f}"),
        "",
        "Ratio of the totals per step, granularInterFoam to stock interFoam (both with the "
        "tutorial's linear solvers, correctors and schemes of the commit): "
        f"{total[granular] / total[stock]:.3f}"
        + (f" ({total.iloc[1] / total.iloc[3]:.3f} at {BASELINE_COMMIT}); granularInterFoam "
           f"now against itself at {BASELINE_COMMIT}: {total[granular] / total.iloc[1]:.3f}."
           if baseline else "."),
        "",
        "U iterations per step (all components, same fvSolution): "
        + ", ".join(f"{iterations[c]:g} {c}" for c in table.columns) + ".",
        "",
    ]
    # What the chute tutorial changed since BASELINE_COMMIT (5b08afe): to be rewritten
    # when the baseline moves
    if args.case == "chute" and baseline:
        lines += [
            f"The chute tutorial's settings since {BASELINE_COMMIT} (the columns 'at "
            f"{BASELINE_COMMIT}' run those of then): four pressure correctors a step (two "
            "then), so a step here does twice the pressure work (the PCG row), while in the "
            "adaptive tutorial run the steps are about twice as long; the pressure to 1e-12 "
            "(1e-10 then); on its box mesh uncorrected Laplacians and surface-normal "
            "gradients (corrected then: hence the correctedSnGrad rows, zero now). "
            "benchmarks/RESULTS.md and doc/validation.md (\"Speed\") give the runs.",
            "",
        ]
    (RESULTS / f"profile{suffix}.md").write_text("\n".join(lines))
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
