"""Mesh convergence with the Jop–Pouliquen and Barker–Gray laws:
``scripts/law-convergence-study OUT [--cases ...] [--laws ...]`` (``granular-validate
study law_convergence``).

The Jop–Pouliquen μ(I) law is ill posed outside a bounded interval of I (Barker et al.,
JFM 2015), and there the answers need not converge with the mesh; Barker & Gray's
partially regularised law (JFM 2017) is well posed over a wider one. This study runs
copies of two tutorials with either law on successive meshes, one serial solver at a
time (:func:`granular_validation.core.run.run_variants` with one process), and measures:

- ``holyoakeChute38`` (:mod:`granular_validation.cases.chute`, averaged over
  averageStart–endTime): the outflow [kg/s], the effective friction μ_stress averaged
  over x/L = 0.6–0.9 (the chute study's reach), the centreline surface velocity and the
  depth-averaged velocity at 0.9 L, the depth at 0.9 L;
- ``columnCollapse`` at a = 6.26 (:mod:`granular_validation.cases.collapse`): the run-out
  (L_inf − L0)/L0 (the pile's front, thicker than 2 d, at the end) and the film-free one
  of the collapse study (thicker than 2 d and 1.5 cells), the final height at the axis
  H_inf/L0, and two arrest times t* = t sqrt(g/H0): the first profile time from which
  the front stays within :data:`ARREST_TOLERANCE` of its final value, and the last time
  the granular kinetic energy exceeds :data:`KE_ARREST` of its peak;
- ``silo`` (the tutorial as it is; :mod:`granular_validation.cases.silo`): the
  discharge rate Q over its steady window.

For every run, the shares of the granular cells that are not capped and whose I lies
below, and above, the law's well-posed interval (the last two columns of granularDiagnostics.dat, whose
header states the interval): their time average (weighted by the step) over the flowing
phase and their maximum, and whether the log holds the solver's one-time warning
("lie outside"). The flowing phase: the chute's averaging window, the collapse from the
start until its kinetic energy falls below KE_ARREST of its peak for good, the silo's
steady window.

Runs are made in ``OUT/<tutorial>/<law>_<mesh>`` in increasing cost; a case that has
finished already is evaluated, not run again. ``--budget-minutes`` skips a run whose cost,
estimated from the finished runs of the same tutorial and law (wall time times the ratio
of cells times that of the resolution, the steps' count), would exceed what is left.
Writes ``OUT/law_convergence.csv``, ``OUT/law_convergence_changes.csv`` (the relative
change of each answer between successive meshes) and ``OUT/law_convergence.md``.
"""

from __future__ import annotations

import argparse
import math
import re
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from ..cases import chute, collapse, silo
from ..core import foamio, paths, report
from ..core.caseinfo import read_case_settings
from ..core.run import Variant, run_variants
from . import chute_study

#: The laws of the study: the caseSettings entries each sets (Barker & Gray 2017's muInf
#: and alpha for the regularised law)
LAWS: dict[str, dict[str, str]] = {
    "JP": {"frictionLaw": "JopPouliquen"},
    "BG": {"frictionLaw": "BarkerGray", "muInf": "0.05", "alphaBG": "1.9"},
}

#: The chute's meshes (nx, ny, nzIn, nzAir): the tutorial's is 100 16 10 6
CHUTE_MESHES: tuple[tuple[int, int, int, int], ...] = ((50, 8, 5, 3), (70, 11, 7, 4),
                                                       (100, 16, 10, 6))

#: The collapse's meshes, as cells across L0 (the tutorial's: L0/31)
COLLAPSE_CELLS_PER_L0: tuple[int, ...] = (16, 22, 31)

#: The collapse's aspect ratio (the tutorial's default)
COLLAPSE_A = 6.26

#: The front within this fraction of its final value: arrested (collapse.ARREST_TOLERANCE)
ARREST_TOLERANCE = collapse.ARREST_TOLERANCE

#: The kinetic energy below this fraction of its peak: the collapse has stopped flowing
KE_ARREST = 0.01

#: The solver's one-time warning of ill-posed cells
WARNING = "lie outside"

SOLVER = "granularInterFoam"


@dataclass(frozen=True)
class Run:
    """One run of the study: its tutorial, law, mesh label and size, and its variant."""

    tutorial: str
    law: str
    mesh: str
    cells: int
    #: Cells along the length that sets the step (chute nx, collapse cells per L0)
    resolution: float
    variant: Variant = field(compare=False)


def chute_run(law: str, mesh: tuple[int, int, int, int]) -> Run:
    nx, ny, nz_in, nz_air = mesh
    settings = {"nx": str(nx), "ny": str(ny), "nzIn": str(nz_in), "nzAir": str(nz_air),
                **LAWS[law]}
    label = f"{nx}x{ny}x{nz_in}+{nz_air}"
    return Run("holyoakeChute38", law, label, nx * ny * (nz_in + nz_air), float(nx),
               Variant(f"{law}_{label}", settings))


def collapse_cells(cells_per_L0: int) -> int:
    """The cells of the tutorial's box at dx = L0/cells_per_L0 (as its Allmesh rounds)."""
    s = read_case_settings(paths.TUTORIALS_DIR / "columnCollapse")
    n = float(cells_per_L0)
    return round(float(s["boxLength"]) * n) * round((COLLAPSE_A + float(s["headroom"])) * n)


def collapse_run(law: str, cells_per_L0: int) -> Run:
    L0 = float(read_case_settings(paths.TUTORIALS_DIR / "columnCollapse")["L0"])
    settings = {"a": f"{COLLAPSE_A:g}", "dx": repr(L0 / cells_per_L0), **LAWS[law]}
    label = f"L0over{cells_per_L0}"
    return Run("columnCollapse", law, label, collapse_cells(cells_per_L0), float(cells_per_L0),
               Variant(f"{law}_{label}", settings))


def silo_run() -> Run:
    s = read_case_settings(paths.TUTORIALS_DIR / "silo")
    law = "JP" if s["frictionLaw"] == "JopPouliquen" else "BG"
    return Run("silo", law, "tutorial", 0, 1.0 / float(s["dx"]), Variant("default", {}))


# --------------------------------------------------------------------------------------
# Running
# --------------------------------------------------------------------------------------


def case_dir(out: Path, run: Run) -> Path:
    return out / run.tutorial / run.variant.name


def solver_log(case: Path) -> Path | None:
    """The solver's log of a case run by the runner (PyFoam's ``log.<solver>.logfile``)."""
    logs = sorted(case.glob(f"log.{SOLVER}.logfile*"))
    return logs[-1] if logs else None


def finished(case: Path) -> bool:
    log = solver_log(case)
    return log is not None and "\nEnd" in log.read_text(errors="replace")


def wall_time(case: Path) -> float:
    """The solver's last ClockTime [s] in its log (NaN without one)."""
    log = solver_log(case)
    if log is None:
        return math.nan
    times = re.findall(r"ClockTime = ([0-9.eE+-]+) s", log.read_text(errors="replace"))
    return float(times[-1]) if times else math.nan


def estimated_cost(run: Run, done: Sequence[tuple[Run, float]]) -> float:
    """The wall time [s] of ``run`` from the largest finished run of its tutorial and law
    (wall x cells ratio x resolution ratio); 0 when there is none."""
    same = [(r, w) for r, w in done if r.tutorial == run.tutorial and r.law == run.law
            and math.isfinite(w)]
    if not same:
        same = [(r, w) for r, w in done if r.tutorial == run.tutorial and math.isfinite(w)]
    if not same or run.cells == 0:
        return 0.0
    ref, wall = max(same, key=lambda rw: rw[0].cells)
    return wall * (run.cells / ref.cells) * (run.resolution / ref.resolution)


def run_all(out: Path, runs: Sequence[Run], budget: float | None,
            log: Callable[[str], None] = print) -> list[Run]:
    """Run (in order) the runs not finished yet, one serial solver at a time; skip one
    whose estimated cost exceeds what is left of ``budget`` [s]. The runs with a case."""
    start = time.monotonic()
    done: list[tuple[Run, float]] = []
    kept: list[Run] = []
    for run in runs:
        case = case_dir(out, run)
        if not finished(case):
            if case.exists():
                raise FileExistsError(f"{case} exists but its run did not finish: remove it")
            if budget is not None:
                left = budget - (time.monotonic() - start)
                cost = estimated_cost(run, done)
                if cost > left:
                    log(f"skip {run.tutorial}/{run.variant.name}: about {cost:.0f} s, "
                        f"{left:.0f} s left of the budget")
                    continue
            log(f"run {run.tutorial}/{run.variant.name} ({run.cells} cells), est. "
                f"{estimated_cost(run, done):.0f} s")
            run_variants(paths.TUTORIALS_DIR / run.tutorial, out / run.tutorial,
                         [run.variant], processes=1)
        wall = wall_time(case)
        log(f"  {run.tutorial}/{run.variant.name}: solver wall {wall:.0f} s")
        done.append((run, wall))
        kept.append(run)
    return kept


# --------------------------------------------------------------------------------------
# Measuring
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class IllPosedShares:
    """The shares of the granular cells that are not capped and outside the well-posed
    interval."""

    interval: tuple[float, float]
    low_mean: float     # time average over the flowing phase
    high_mean: float
    low_max: float      # largest over the flowing phase
    high_max: float
    total_max_time: float   # when low + high is largest over the flowing phase [s]
    total_max_run: float    # largest low + high over the whole run
    warned: bool
    warning: str        # the warning up to its range (empty without one)


def well_posed_interval(case: Path) -> tuple[float, float]:
    """The interval of the header of granularDiagnostics.dat (``(0, 0)`` for a law well
    posed at no I: the header says ``no I``)."""
    files = foamio.restart_files(case / "postProcessing" / "granularDiagnostics",
                                 "granularDiagnostics.dat")
    for path in files:
        for line in path.read_text().splitlines()[:5]:
            found = re.search(r"well-posed range (\S+) < I < (\S+)", line)
            if found:
                return float(found.group(1)), float(found.group(2))
            if re.search(r"well-posed range no I\b", line):
                return 0.0, 0.0
    raise foamio.FoamOutputError(f"{case}: no well-posed range in granularDiagnostics.dat")


def ill_posed_shares(case: Path, window: tuple[float, float]) -> IllPosedShares:
    diag = foamio.read_time_series(case, "granularDiagnostics", "granularDiagnostics.dat")
    for column in ("illPosedLowFraction", "illPosedHighFraction"):
        if column not in diag.columns:
            raise foamio.FoamOutputError(f"{case}: granularDiagnostics.dat has no {column}")
    t = diag["Time"].to_numpy(dtype=float)
    dt = diag["deltaT"].to_numpy(dtype=float)
    low = diag["illPosedLowFraction"].to_numpy(dtype=float)
    high = diag["illPosedHighFraction"].to_numpy(dtype=float)
    inside = (t > window[0]) & (t <= window[1] * (1 + 1e-12))
    if not inside.any():
        raise foamio.FoamOutputError(f"{case}: no step of granularDiagnostics.dat in the "
                                     f"flowing phase {window[0]:g}-{window[1]:g} s")
    w = dt[inside]
    log = solver_log(case)
    text = log.read_text(errors="replace") if log is not None else ""
    lines = [line.strip() for line in text.splitlines() if WARNING in line]
    return IllPosedShares(
        interval=well_posed_interval(case),
        low_mean=float(np.average(low[inside], weights=w)),
        high_mean=float(np.average(high[inside], weights=w)),
        low_max=float(low[inside].max()), high_max=float(high[inside].max()),
        total_max_time=float(t[inside][np.argmax((low + high)[inside])]),
        total_max_run=float((low + high).max()), warned=bool(lines),
        warning=lines[0].split(" lie outside")[0] if lines else "")


def share_columns(shares: IllPosedShares) -> dict[str, float | str | bool]:
    lo, hi = shares.interval
    return {"well-posed I": f"{lo:.4g} < I < {hi:.4g}" if hi > lo else f"none ({lo:g} < I < {hi:g})",
            "ill low mean": shares.low_mean, "ill high mean": shares.high_mean,
            "ill total mean": shares.low_mean + shares.high_mean,
            "ill low max": shares.low_max, "ill high max": shares.high_max,
            "ill total max at [s]": shares.total_max_time,
            "ill total max (whole run)": shares.total_max_run,
            "warned": shares.warned, "warning": shares.warning}


def measure_chute(case: Path) -> dict[str, float | str | bool]:
    result, tables = chute.evaluate(case)
    along = tables["along"]
    L = float(read_case_settings(case)["L"])
    x = along["x"].to_numpy()
    reach = (x > chute_study.REACH[0] * L) & (x < chute_study.REACH[1] * L)
    at = chute_study.REACH[1] * L
    shares = ill_posed_shares(case, result.window)
    return {"outflow [kg/s]": result.mass_out, "outflow/inflow - 1": result.flux_imbalance,
            "mu_stress (0.6-0.9 L)": float(along["mu_stress"][reach].mean()),
            "u_s at 0.9 L [m/s]": float(np.interp(at, x, along["u_surface_centre"])),
            "u_mean at 0.9 L [m/s]": float(np.interp(at, x, along["u_depth_mean"])),
            "depth at 0.9 L [mm]": 1e3 * float(np.interp(at, x, along["depth_centre"])),
            "flowing phase [s]": f"{result.window[0]:g}-{result.window[1]:g}",
            **share_columns(shares)}


def collapse_arrest(run: collapse.CollapseRun) -> tuple[float, float]:
    """The arrest t* from the front (within ARREST_TOLERANCE of its final value from then
    on) and from the kinetic energy (last above KE_ARREST of its peak)."""
    times = np.array(sorted(run.profiles))
    fronts = np.array([collapse.pile_front(run.profiles[t]["x"].to_numpy(),
                                           run.profiles[t]["h"].to_numpy(), 2 * run.d / run.L0)
                       for t in times])
    off = np.abs(fronts / fronts[-1] - 1) > ARREST_TOLERANCE
    front_arrest = times[np.nonzero(off)[0][-1] + 1] if off.any() else times[0]
    diag = foamio.read_time_series(run.case, "granularDiagnostics", "granularDiagnostics.dat")
    t = diag["Time"].to_numpy(dtype=float)
    ke = diag["kineticEnergy"].to_numpy(dtype=float)
    above = np.nonzero(ke > KE_ARREST * ke.max())[0]
    ke_arrest = t[above[-1]] if above.size else t[0]
    return float(front_arrest) / run.time_scale, float(ke_arrest) / run.time_scale


def measure_collapse(case: Path) -> dict[str, float | str | bool]:
    run = collapse.read_run(case)
    result = collapse.evaluate(run)
    settings = read_case_settings(case)
    thickness = collapse.film_free_thickness(run.d, float(settings["dx"])) / run.L0
    final = run.profiles[max(run.profiles)]
    film_free = collapse.pile_front(final["x"].to_numpy(), final["h"].to_numpy(), thickness)
    front_arrest, ke_arrest = collapse_arrest(run)
    shares = ill_posed_shares(case, (0.0, ke_arrest * run.time_scale))
    return {"dx/d": result.dx_over_d, "t* end": result.end,
            "(L_inf-L0)/L0": result.runout - 1.0,
            "(L_inf-L0)/L0 film-free": film_free - 1.0, "H_inf/L0": result.height,
            "arrest t* (front)": front_arrest, "arrest t* (KE)": ke_arrest,
            "median speed [sqrt(g L0)]": result.fields.median_speed,
            "volume change": result.volume_change,
            "flowing phase [s]": f"0-{ke_arrest * run.time_scale:.3g}",
            **share_columns(shares)}


def measure_silo(case: Path) -> dict[str, float | str | bool]:
    result = silo.evaluate(silo.read_run(case))
    shares = ill_posed_shares(case, result.window)
    return {"Q [kg/(s m)]": result.Q, "Q/(rho sqrt(g) D^1.5)": result.Q_normalised,
            "flowing phase [s]": f"{result.window[0]:.3g}-{result.window[1]:.3g}",
            **share_columns(shares)}


MEASURES: dict[str, Callable[[Path], dict[str, float | str | bool]]] = {
    "holyoakeChute38": measure_chute, "columnCollapse": measure_collapse, "silo": measure_silo}

#: The answers whose mesh convergence is judged, per tutorial
ANSWERS: dict[str, tuple[str, ...]] = {
    "holyoakeChute38": ("outflow [kg/s]", "mu_stress (0.6-0.9 L)", "u_s at 0.9 L [m/s]",
                        "u_mean at 0.9 L [m/s]", "depth at 0.9 L [mm]"),
    "columnCollapse": ("(L_inf-L0)/L0", "(L_inf-L0)/L0 film-free", "H_inf/L0",
                       "arrest t* (front)", "arrest t* (KE)"),
}


def mesh_cells(case: Path) -> int:
    """The cells of a case's mesh (the note of constant/polyMesh/owner)."""
    head = (case / "constant" / "polyMesh" / "owner").read_bytes()[:2000].decode("latin-1")
    found = re.search(r"nCells:\s*(\d+)", head)
    if not found:
        raise foamio.FoamOutputError(f"{case}: no nCells in constant/polyMesh/owner")
    return int(found.group(1))


def summarise(out: Path, runs: Sequence[Run]) -> pd.DataFrame:
    rows = []
    for run in runs:
        case = case_dir(out, run)
        rows.append({"tutorial": run.tutorial, "law": run.law, "mesh": run.mesh,
                     "cells": mesh_cells(case), "wall [s]": wall_time(case),
                     **MEASURES[run.tutorial](case)})
    return pd.DataFrame(rows)


def mesh_changes(table: pd.DataFrame) -> pd.DataFrame:
    """The relative change of each answer between successive meshes of a tutorial and law."""
    rows = []
    for (tutorial, law), runs in table.groupby(["tutorial", "law"], sort=False):
        if tutorial not in ANSWERS:
            continue
        runs = runs.sort_values("cells")
        for (_, coarse), (_, fine) in zip(runs.iterrows(), runs.iloc[1:].iterrows()):
            rows.append({"tutorial": tutorial, "law": law,
                         "meshes": f"{coarse['mesh']} -> {fine['mesh']}",
                         **{answer: fine[answer] / coarse[answer] - 1
                            for answer in ANSWERS[tutorial]}})
    return pd.DataFrame(rows)


def planned_runs(cases: Sequence[str], laws: Sequence[str],
                 chute_meshes: Sequence[tuple[int, int, int, int]],
                 collapse_meshes: Sequence[int]) -> list[Run]:
    """The runs in increasing cost: the silo, the chutes, the collapses, coarse first."""
    runs: list[Run] = []
    if "silo" in cases:
        runs.append(silo_run())
    if "chute" in cases:
        runs += [chute_run(law, m) for m in sorted(chute_meshes) for law in laws]
    if "collapse" in cases:
        runs += [collapse_run(law, n) for n in sorted(collapse_meshes) for law in laws]
    return runs


def chute_mesh(text: str) -> tuple[int, int, int, int]:
    """``NXxNYxNZINxNZAIR``, e.g. 100x16x10x6."""
    parts = [int(p) for p in text.lower().split("x")]
    if len(parts) != 4:
        raise argparse.ArgumentTypeError(f"'{text}': a chute mesh is NXxNYxNZINxNZAIR")
    return parts[0], parts[1], parts[2], parts[3]


def write_summary(out: Path, table: pd.DataFrame, changes: pd.DataFrame) -> None:
    table.to_csv(out / "law_convergence.csv", index=False)
    changes.to_csv(out / "law_convergence_changes.csv", index=False)
    tables = []
    for tutorial, runs in table.groupby("tutorial", sort=False):
        tables.append((f"{tutorial}: answers and ill-posed shares",
                       runs.drop(columns=["tutorial", "warning"]).dropna(axis=1, how="all")))
    for tutorial, rows in (changes.groupby("tutorial", sort=False) if len(changes) else ()):
        tables.append((f"{tutorial}: relative change between successive meshes",
                       rows.drop(columns="tutorial").dropna(axis=1, how="all")))
    report.write_markdown_report(
        out / "law_convergence.md", "Mesh convergence with the Jop-Pouliquen and "
        "Barker-Gray laws", tables=tables,
        notes=["ill low/high: shares of the granular cells (alpha >= 0.5) that are not "
               "capped and whose I is below/above the law's well-posed interval "
               "(granularDiagnostics.dat); mean: time average over the flowing phase; max: over it, and the total's "
               "over the whole run.",
               "wall: the solver's ClockTime, serial, one run at a time."])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="law-convergence-study",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("out", type=Path)
    parser.add_argument("--cases", nargs="+", default=["silo", "chute", "collapse"],
                        choices=["silo", "chute", "collapse"])
    parser.add_argument("--laws", nargs="+", default=list(LAWS), choices=list(LAWS))
    parser.add_argument("--chute-meshes", nargs="+", type=chute_mesh,
                        default=list(CHUTE_MESHES), metavar="NXxNYxNZINxNZAIR")
    parser.add_argument("--collapse-cells-per-L0", nargs="+", type=int,
                        default=list(COLLAPSE_CELLS_PER_L0), metavar="N")
    parser.add_argument("--budget-minutes", type=float, default=None,
                        help="skip a run whose estimated cost exceeds what is left")
    parser.add_argument("--resummarise", action="store_true",
                        help="evaluate the finished cases in OUT without running")
    args = parser.parse_args(argv)
    out: Path = args.out
    out.mkdir(parents=True, exist_ok=True)
    runs = planned_runs(args.cases, args.laws, args.chute_meshes, args.collapse_cells_per_L0)
    if args.resummarise:
        runs = [r for r in runs if finished(case_dir(out, r))]
    else:
        budget = None if args.budget_minutes is None else 60.0 * args.budget_minutes
        runs = run_all(out, runs, budget, log=lambda m: print(m, flush=True))
    table = summarise(out, runs)
    changes = mesh_changes(table)
    write_summary(out, table, changes)
    with pd.option_context("display.width", 250, "display.max_columns", 40):
        print(table.drop(columns="warning").to_string(index=False))
        if len(changes):
            print(changes.to_string(index=False))
    return 0

