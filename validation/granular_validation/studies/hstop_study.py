"""h_stop of the nonlocal granular fluidity on the rough inclined plane.

``granular-validate study hstop OUT`` (``scripts/hstop-study``) bisects the depth
h at which a layer of the inclinedPlane tutorial with ``rheology nonlocalFluidity``
stops, at four slope angles (22, 24, 25, 28 deg, nz cells across the layer with dx <= d/4
at h_stop), over the mesh (nz = 2 to 22 at 25 deg: dx = 1.6 d to d/8) and over the
fluidity's relaxation time t0 (1e-4 to 1e-2 s), and compares it with the marginal
stability of the fluidity equation linearised about g = 0 with mu = tan(theta) (Kamrin &
Henann, Soft Matter 2015): h_stop = (pi/2) A d / sqrt(tan(theta) - mus)
(ngf_h_stop), and with Pouliquen's glass-bead form (Phys. Fluids 1999).  It
writes ``hstop.csv``, ``runs.csv``, ``hstop.md`` and ``hstop.png``/``.pdf``; run again, it
keeps the bisections its runs.csv completed.  ``--replot OUT`` rebuilds the table and
figure from runs.csv.

Every run starts flowing: the local steady state of the linear law (mu = mus + b I, the
fluidity's homogeneous state), the Bagnold profile u(z) with I = (tan(theta) - mus)/b and
g = gammaDot/tan(theta), is written into 0/U and 0/fluidity after setFields
(:func:`granular_validation.cases.hstop.write_flowing_start`).  A run is

* ``stopped`` when its surface velocity has fallen to the viscosity cap's creep,
  u <= 2 u_creep (cap_creep_surface_velocity with etaMax), or below 1e-4 of its
  start and is still falling;
* ``flowing`` when, above 1e-4 of its start, it settles (changes by less than 1 % over the
  last chunk of the run) or grows;

and is continued chunk by chunk (restarts from the latest time; a chunk is 30 t0/(tan
theta - mus), at least 0.5 s) until one of these holds, up to 12 chunks, after which the
trend of the last chunk decides (reported in the reason).  The flowing layers near h_stop
settle at u(surface) ~ h - h_stop (the flowing branch of a supercritical bifurcation):
:func:`extrapolated` takes the two flowing runs nearest the threshold to where that
velocity vanishes, a finer estimate than the bracket.

The study raises etaMax from the tutorial's 50 Pa s to 1e6 Pa s: the fluidity's floor
pGrain/etaMax is otherwise (0.3 1/s at the base of a 2.6 d layer at 25 deg) as large as
the fluidity of a layer flowing 1 % above h_stop, and blurs the threshold.  The time step
is t0/4: at dt = t0 and 5 t0 the runs near h_stop depend on dt.
"""

from __future__ import annotations

import math
import shutil
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from ..cases.hstop import (classify, creep, formula, relaxation_time, settings_with_depth,
                           surface_history, write_flowing_start)
from ..core import paths, report
from ..core.caseinfo import read_case_settings, set_case_setting
from ..core.run import prepare, run_solver
from ..physics.pouliquen import hstop

TUTORIAL = paths.TUTORIALS_DIR / "inclinedPlane"

#: Pouliquen's (Phys. Fluids 1999) glass-bead h_stop form, for comparison only
THETA1, THETA2, L_OVER_D = math.radians(20.9), math.radians(32.76), 1.65

#: The study's settings that differ from the tutorial's
STUDY_SETTINGS: dict[str, str] = {"rheology": "nonlocalFluidity", "etaMax": "1e6",
                                  "nzAir": "4"}

#: The time step resolves t0: at dt = t0 and 5 t0 the runs near h_stop depend on dt
#: (the layer at 1.01 h_stop stops at dt = t0, flows at t0/4)
DT_OVER_T0 = 0.25


@dataclass(frozen=True)
class Outcome:
    """What one run did."""

    state: str              # "stopped" or "flowing"
    reason: str
    u_start: float          # surface velocity at the first step [m/s]
    u_end: float            # at the last step [m/s]
    u_creep: float          # the cap's creep at this depth [m/s]
    end_time: float         # simulated time [s]


def pouliquen(theta_deg: float, d: float) -> float:
    """Pouliquen's glass-bead h_stop form (theta1 = 20.9 deg, theta2 = 32.76 deg, L = 1.65 d)."""
    return float(hstop(math.radians(theta_deg), THETA1, THETA2, L_OVER_D * d))


def run_layer(root: Path, name: str, settings: dict[str, str], chunks: int = 12,
              tutorial: Path = TUTORIAL) -> Outcome:
    """Prepare, start flowing and run one layer in ``root/name`` chunk by chunk until
    :func:`classify` decides (at most ``chunks`` chunks)."""
    case = prepare(tutorial, root / name, {**STUDY_SETTINGS, **settings})
    write_flowing_start(case)
    return continue_layer(case, chunks)


def continue_layer(case: Path, chunks: int = 12) -> Outcome:
    """Run a prepared case in chunks of 30 relaxation times (at least 0.5 s) until
    :func:`classify` decides."""
    s = settings_with_depth(case)
    chunk = max(0.5, 30.0 * relaxation_time(s))
    u_creep = creep(s)
    decision = None
    end = 0.0
    for k in range(chunks):
        end = (k + 1) * chunk
        set_case_setting(case, "endTime", f"{end:.6g}")
        set_case_setting(case, "writeInterval", f"{end:.6g}")
        run_solver(case)
        t, u = surface_history(case)
        decision = classify(t, u, u_creep, chunk, final=k == chunks - 1)
        if decision is not None:
            break
    assert decision is not None
    return Outcome(decision[0], decision[1], float(u[0]), float(u[-1]), u_creep, float(t[-1]))


def layer_settings(theta_deg: float, h: float, nz: int, extra: dict[str, str] | None = None
                   ) -> dict[str, str]:
    """caseSettings of one layer: depth h over nz cells (L = h: the flow is 1D)."""
    return {"theta": f"{theta_deg:g}", "h": f"{h:.10g}", "L": f"{h:.10g}", "nz": str(nz),
            **(extra or {})}


@dataclass(frozen=True)
class Run:
    """One run of a bisection: its inputs and outcome."""

    series: str
    theta: float            # [deg]
    nz: int
    t0: float               # [s]
    h_over_formula: float
    h_over_d: float
    dx_over_d: float
    state: str
    reason: str
    u_start: float
    u_end: float
    u_creep: float
    end_time: float
    wall_time: float


def bisect(root: Path, series: str, theta_deg: float, nz: int, t0: float = 1e-3,
           low: float = 0.8, high: float = 1.25, rel_width: float = 0.01,
           runs: list[Run] | None = None) -> tuple[float, float, list[Run]]:
    """Bracket of h_stop/h_stop,formula at ``theta_deg`` with ``nz`` cells across the layer:
    ``low`` must stop and ``high`` flow (both run first; the bracket widens by 1.25 when
    they do not), then bisection (geometric) until high/low - 1 < ``rel_width``.
    Returns (low, high, the runs)."""
    base = read_case_settings(TUTORIAL)
    d = float(base["d"])
    hs = formula({**base, "theta": theta_deg})
    runs = [] if runs is None else runs

    def one(f: float) -> str:
        start = time.time()
        name = f"{series}_theta{theta_deg:g}_nz{nz}_t0{t0:g}_h{f:.5f}"
        out = run_layer(root, name, layer_settings(
            theta_deg, f * hs, nz, {"t0": f"{t0:g}", "maxDeltaT": f"{DT_OVER_T0 * t0:g}"}))
        runs.append(Run(series, theta_deg, nz, t0, f, f * hs / d, f * hs / nz / d,
                        out.state, out.reason, out.u_start, out.u_end, out.u_creep,
                        out.end_time, time.time() - start))
        print(f"  {series}: theta {theta_deg:g}, nz {nz}, t0 {t0:g}, h = {f:.4f} h_stop,formula: "
              f"{out.state} ({out.reason}; {out.end_time:g} s, {time.time() - start:.1f} s wall)",
              file=sys.stderr, flush=True)
        return out.state

    # The bracket widens by 1.25 (at most 3 times) when an end does not do what it
    # should: a coarse mesh moves h_stop by more than the formula's 0.8 and 1.25
    states: dict[float, str] = {}

    def state(f: float) -> str:
        if f not in states:
            states[f] = one(f)
        return states[f]

    for _ in range(4):
        if state(low) == "stopped":
            break
        high, low = low, low / 1.25
    else:
        raise RuntimeError(f"theta {theta_deg}: no depth down to {low} h_stop stops")
    for _ in range(4):
        if state(high) == "flowing":
            break
        low, high = high, high * 1.25
    else:
        raise RuntimeError(f"theta {theta_deg}: no depth up to {high} h_stop flows")
    while high / low - 1 >= rel_width:
        mid = math.sqrt(low * high)
        if state(mid) == "stopped":
            low = mid
        else:
            high = mid
    return low, high, runs


# --------------------------------------------------------------------------------------
# The study: four angles, the mesh, t0
# --------------------------------------------------------------------------------------

#: Slope angles [deg] and the cells across the layer at each: dx = h/nz <= d/4 near h_stop
ANGLES: dict[float, int] = {25.0: 11, 28.0: 8, 24.0: 12, 22.0: 21}
#: The mesh and t0 series at 25 deg (h_stop = 2.59 d): nz = 2, 3, 5, 11 (the angle series), 22:
#: dx = 1.6 d, 0.9 d, 0.54 d, 0.24 d, 0.12 d at h_stop
MESH_ANGLE, MESH_NZ = 25.0, (2, 3, 5, 22)
T0S = (1e-4, 1e-2)
#: Bisection until high/low - 1 is below this
REL_WIDTH = 0.03


def extrapolated(runs: list[Run]) -> float:
    """h/h_stop,formula where the steady surface velocity of the two flowing runs nearest
    the threshold, extrapolated linearly in h, vanishes (the flowing branch of the
    supercritical bifurcation: u(surface) ~ h - h_stop near it); nan without two."""
    flowing = sorted((r for r in runs if r.state == "flowing"), key=lambda r: r.h_over_formula)
    if len(flowing) < 2:
        return math.nan
    a, b = flowing[0], flowing[1]
    slope = (b.u_end - a.u_end) / (b.h_over_formula - a.h_over_formula)
    return a.h_over_formula - a.u_end / slope if slope > 0 else math.nan


def summary_row(series: str, theta: float, nz: int, t0: float, low: float, high: float,
                d: float, runs: list[Run] | None = None) -> dict[str, float | str | int]:
    """One row of hstop.csv: the bracket and its geometric middle against the formula,
    and the flowing branch's extrapolation (:func:`extrapolated`) of ``runs``."""
    base = read_case_settings(TUTORIAL)
    hs = formula({**base, "theta": theta})
    mid = math.sqrt(low * high)
    return {"series": series, "theta [deg]": theta, "nz": nz, "t0 [s]": t0,
            "dx/d at h_stop": mid * hs / nz / d,
            "h_stop formula/d": hs / d, "h_stop simulated/d": mid * hs / d,
            "bracket low/d": low * hs / d, "bracket high/d": high * hs / d,
            "simulated/formula - 1": mid - 1, "half width": math.sqrt(high / low) - 1,
            "extrapolated/formula - 1": extrapolated(runs or []) - 1,
            "Pouliquen h_stop/d": pouliquen(theta, d) / d}


def _bracket(runs: list[Run]) -> tuple[float, float]:
    """Largest depth that stopped, smallest that flowed (h/h_stop,formula)."""
    return (max(r.h_over_formula for r in runs if r.state == "stopped"),
            min(r.h_over_formula for r in runs if r.state == "flowing"))


def table_from_runs(runs: pd.DataFrame) -> pd.DataFrame:
    """hstop.csv rebuilt from runs.csv: per bisection, the largest depth that stopped and
    the smallest that flowed."""
    base = read_case_settings(TUTORIAL)
    d = float(base["d"])
    rows = []
    keys = ["series", "theta", "nz", "t0"]
    for (series, theta, nz, t0), group in runs.groupby(keys, sort=False):
        stopped = group.loc[group["state"] == "stopped", "h_over_formula"]
        flowing = group.loc[group["state"] == "flowing", "h_over_formula"]
        if stopped.empty or flowing.empty:
            continue
        mine = [Run(**{k: v for k, v in r.items()}) for r in group.to_dict("records")]
        rows.append(summary_row(str(series), float(theta), int(nz), float(t0),
                                float(stopped.max()), float(flowing.min()), d, mine))
    return pd.DataFrame(rows)


def plot(table: pd.DataFrame, path: Path) -> Path:
    """h_stop(theta)/d: the bisection brackets (angle series), the flowing branch's
    extrapolation, the NGF formula and Pouliquen's glass-bead form; beside it the mesh
    and the t0 series at 25 deg against the formula."""
    from matplotlib.ticker import NullFormatter, ScalarFormatter

    from ..plots import style

    base = read_case_settings(TUTORIAL)
    d, mus = float(base["d"]), float(base["mus"])
    fig, (ax, ax_mesh, ax_t0) = style.figure(3, width=4.4, height=4.0)
    theta = np.linspace(math.degrees(math.atan(mus)) + 0.35, 30.0, 200)
    ax.plot(theta, [formula(base, t) / d for t in theta], "-", color="k",
            label=r"NGF: $(\pi/2) A d/\sqrt{\tan\theta - \mu_s}$")
    tp = theta[(theta > 20.9 + 0.2) & (theta < 32.76)]
    ax.plot(tp, [pouliquen(t, d) / d for t in tp], "--", color="0.5",
            label="Pouliquen's form, glass beads:\n"
                  r"$\theta_1$ = 20.9°, $\theta_2$ = 32.76°, L = 1.65 d")
    angles = table[table["series"] == "angle"].sort_values("theta [deg]")
    y = angles["h_stop simulated/d"].to_numpy()
    err = np.vstack([y - angles["bracket low/d"].to_numpy(),
                     angles["bracket high/d"].to_numpy() - y])
    ax.errorbar(angles["theta [deg]"], y, yerr=err, fmt="o", color="C0", capsize=3,
                label="granularInterFoam: bisection\nbracket (dx ≤ d/4)")
    ax.plot(angles["theta [deg]"], (1 + angles["extrapolated/formula - 1"])
            * angles["h_stop formula/d"], "x", color="C1", ms=7,
            label="flowing branch extrapolated")
    ax.set_xlabel(r"slope angle $\theta$ [deg]")
    ax.set_ylabel(r"$h_{stop}/d$")
    ax.set_ylim(0, 12)
    for axis, series, key, xlabel in ((ax_mesh, "mesh", "dx/d at h_stop", "dx/d at h_stop"),
                                      (ax_t0, "t0", "t0 [s]", "t0 [s]")):
        rows = table[(table["theta [deg]"] == MESH_ANGLE)
                     & ((table["series"] == series) | ((table["series"] == "angle")))]
        rows = rows.sort_values(key)
        mid = 1 + rows["simulated/formula - 1"].to_numpy()
        half = rows["half width"].to_numpy()
        axis.errorbar(rows[key], mid, yerr=half * mid, fmt="o", color="C0", capsize=3,
                      label="bisection bracket")
        axis.plot(rows[key], 1 + rows["extrapolated/formula - 1"], "x-", color="C1", ms=7,
                  label="flowing branch extrapolated")
        axis.axhline(1.0, color="k", lw=1, label="formula")
        axis.set_xscale("log")
        axis.xaxis.set_major_formatter(ScalarFormatter())
        axis.xaxis.set_minor_formatter(NullFormatter())
        axis.set_xticks(rows[key].to_numpy())
        axis.set_xlabel(xlabel)
        axis.set_ylabel(r"$h_{stop}$ simulated / formula, 25°")
        axis.set_ylim(0.96, 1.3 if series == "mesh" else 1.06)
    for axis in (ax, ax_mesh, ax_t0):
        axis.grid(alpha=0.3)
        axis.legend(fontsize="x-small")
    fig.suptitle("Nonlocal fluidity: h_stop on the rough incline (A = 0.48, glass beads)",
                 fontsize="medium")
    return style.save(fig, path)


def write_outputs(out: Path, table: pd.DataFrame, runs: pd.DataFrame) -> Path:
    """hstop.csv, runs.csv, hstop.md and hstop.png/.pdf in ``out``."""
    out.mkdir(parents=True, exist_ok=True)
    table.to_csv(out / "hstop.csv", index=False)
    runs.to_csv(out / "runs.csv", index=False)
    png = plot(table, out / "hstop.png")
    notes = [
        "Bisection of h with nz fixed (dx = h/nz), from a flowing start (the linear law's "
        "Bagnold profile and g = gammaDot/tan(theta)); stopped: u(surface) below 1e-4 of "
        "its start and falling, or at the cap's creep; flowing: settled (1 % over a chunk of "
        "30 t0/(tan(theta) - mus)) or growing; etaMax 1e6 Pa s, dt <= t0/4.",
        "h_stop simulated is the geometric middle of the final bracket; 'half width' its "
        "uncertainty.",
        "Pouliquen's form is the measured deposit thickness of glass beads; the NGF formula "
        "with A = 0.48 is the model's: they differ. Both diverge at atan(mus) = 20.9 deg, the "
        "NGF h_stop as (tan(theta) - mus)^(-1/2), Pouliquen's as (tan(theta) - tan(theta1))^(-1) "
        "and vanishing at theta2 = 32.76 deg: the NGF h_stop is the smaller below 26 deg "
        "(5.1 d against 17.8 d at 22 deg), the larger above (1.95 d against 1.23 d at 28 deg).",
    ]
    if not runs.empty:
        notes.append(f"{len(runs)} runs, {runs['wall_time'].sum():.0f} s wall in all, one "
                     "solver at a time (2 cores shared with other jobs).")
    report.write_markdown_report(out / "hstop.md", "Nonlocal fluidity: h_stop",
                                 tables=[("h_stop", table)],
                                 figures=[("h_stop(theta)/d", png.name)], notes=notes)
    return png


def study(out: Path) -> int:
    """The whole study in ``out``: the angle series first, then the mesh and t0 series
    at 25 deg (outputs rewritten after each bisection)."""
    base = read_case_settings(TUTORIAL)
    d = float(base["d"])
    out.mkdir(parents=True, exist_ok=True)
    start = time.time()
    rows: list[dict[str, float | str | int]] = []
    runs: list[Run] = []
    plan = ([("angle", theta, nz, 1e-3) for theta, nz in ANGLES.items()]
            + [("mesh", MESH_ANGLE, nz, 1e-3) for nz in MESH_NZ]
            + [("t0", MESH_ANGLE, ANGLES[MESH_ANGLE], t0) for t0 in T0S])
    # A study run again keeps the bisections its runs.csv completed and redoes the others
    done = table_from_runs(pd.read_csv(out / "runs.csv")) if (out / "runs.csv").is_file() \
        else pd.DataFrame()
    old_runs = pd.read_csv(out / "runs.csv") if (out / "runs.csv").is_file() else pd.DataFrame()
    for series, theta, nz, t0 in plan:
        key = (series, theta, nz, t0)
        if not done.empty:
            match = done[(done["series"] == series) & (done["theta [deg]"] == theta)
                         & (done["nz"] == nz) & (done["t0 [s]"] == t0)]
            if not match.empty and float(match["half width"].iloc[0]) < REL_WIDTH / 2:
                kept = old_runs[(old_runs["series"] == series) & (old_runs["theta"] == theta)
                                & (old_runs["nz"] == nz) & (old_runs["t0"] == t0)]
                mine = [Run(**r) for r in kept.to_dict("records")]
                runs += mine
                rows.append(summary_row(series, theta, nz, t0, *_bracket(mine), d, mine))
                print(f"  {key}: kept from {out / 'runs.csv'}", file=sys.stderr)
                continue
        for old in (out / "cases").glob(f"{series}_theta{theta:g}_nz{nz}_t0{t0:g}_h*"):
            shutil.rmtree(old)
        mine = []
        low, high, _ = bisect(out / "cases", series, theta, nz, t0, rel_width=REL_WIDTH,
                              runs=mine)
        runs += mine
        rows.append(summary_row(series, theta, nz, t0, low, high, d, mine))
        write_outputs(out, pd.DataFrame(rows), pd.DataFrame([asdict(r) for r in runs]))
        print(pd.DataFrame(rows).to_string(index=False), flush=True)
    write_outputs(out, pd.DataFrame(rows), pd.DataFrame([asdict(r) for r in runs]))
    print(f"{time.time() - start:.0f} s wall", file=sys.stderr)
    return 0


def main(argv: list[str]) -> int:
    usage = "usage: granular-validate study hstop OUT | --replot OUT"
    if len(argv) == 1 and not argv[0].startswith("-"):
        return study(Path(argv[0]))
    if len(argv) == 2 and argv[0] == "--replot":
        out = Path(argv[1])
        runs = pd.read_csv(out / "runs.csv")
        table = table_from_runs(runs)
        write_outputs(out, table, runs)
        print(table.to_string(index=False))
        return 0
    print(usage, file=sys.stderr)
    return 2
