"""h_stop of the nonlocal granular fluidity on the rough inclined plane.

``python -m granular_validation.hstop OUT`` (``scripts/hstop-study``) bisects the depth
h at which a layer of the inclinedPlane tutorial with ``rheology nonlocalFluidity``
stops, at four slope angles (22, 24, 25, 28 deg, nz cells across the layer with dx <= d/4
at h_stop), over the mesh (nz = 2 to 22 at 25 deg: dx = 1.6 d to d/8) and over the
fluidity's relaxation time t0 (1e-4 to 1e-2 s), and compares it with the marginal
stability of the fluidity equation linearised about g = 0 with mu = tan(theta) (Kamrin &
Henann, Soft Matter 2015): h_stop = (pi/2) A d / sqrt(tan(theta) - mus)
(analytic.ngf_h_stop), and with Pouliquen's glass-bead form (Phys. Fluids 1999).  It
writes ``hstop.csv``, ``runs.csv``, ``hstop.md`` and ``hstop.png``/``.pdf``; run again, it
keeps the bisections its runs.csv completed.  ``--replot OUT`` rebuilds the table and
figure from runs.csv.

``python -m granular_validation.hstop --check CASE`` classifies the two layers of the
nonlocalHstop tutorial as stopped or flowing, prints it and exits 1 when a layer does
not do what its depth predicts; ``--layer CASE below|above`` makes a layer's sub-case and
``--flowing-start CASE`` writes a case's flowing start (the tutorial's Allrun).

Every run starts flowing: the local steady state of the linear law (mu = mus + b I, the
fluidity's homogeneous state), the Bagnold profile u(z) with I = (tan(theta) - mus)/b and
g = gammaDot/tan(theta), is written into 0/U and 0/fluidity after setFields
(:func:`write_flowing_start`).  A run is

* ``stopped`` when its surface velocity has fallen to the viscosity cap's creep,
  u <= 2 u_creep (analytic.cap_creep_surface_velocity with etaMax), or below 1e-4 of its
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
import re
import shutil
import subprocess
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from . import analytic, foamio
from .caseinfo import read_case_settings, set_case_setting
from .study import prepare

TUTORIAL = Path(__file__).resolve().parents[2] / "tutorials" / "granularInterFoam" / "inclinedPlane"

#: Pouliquen's (Phys. Fluids 1999) glass-bead h_stop form, for comparison only
THETA1, THETA2, L_OVER_D = math.radians(20.9), math.radians(32.76), 1.65

#: The study's settings that differ from the tutorial's
STUDY_SETTINGS: dict[str, str] = {"rheology": "nonlocalFluidity", "etaMax": "1e6",
                                  "nzAir": "4"}

#: The time step resolves t0: at dt = t0 and 5 t0 the runs near h_stop depend on dt
#: (the layer at 1.01 h_stop stops at dt = t0, flows at t0/4)
DT_OVER_T0 = 0.25

#: Stopped: the surface velocity at most this many times the cap's creep
STOPPED_CREEP = 2.0
#: Stopped: decayed below this fraction of the initial surface velocity, still falling;
#: flowing: settled (or growing) above it
STOPPED_DECAY = 1e-4
#: Flowing: settled to this relative change over the last chunk
FLOWING_SETTLED = 1e-2


@dataclass(frozen=True)
class Outcome:
    """What one run did."""

    state: str              # "stopped" or "flowing"
    reason: str
    u_start: float          # surface velocity at the first step [m/s]
    u_end: float            # at the last step [m/s]
    u_creep: float          # the cap's creep at this depth [m/s]
    end_time: float         # simulated time [s]


def formula(settings: dict[str, float | str], theta_deg: float | None = None) -> float:
    """analytic.ngf_h_stop (kappa = pi/2) for a case's settings [m]."""
    theta = float(settings["theta"]) if theta_deg is None else theta_deg
    return float(analytic.ngf_h_stop(math.radians(theta), A=float(settings["A"]),
                                     d=float(settings["d"]), mus=float(settings["mus"])))


def pouliquen(theta_deg: float, d: float) -> float:
    """Pouliquen's glass-bead h_stop form (theta1 = 20.9 deg, theta2 = 32.76 deg, L = 1.65 d)."""
    return float(analytic.hstop(math.radians(theta_deg), THETA1, THETA2, L_OVER_D * d))


def creep(settings: dict[str, float | str]) -> float:
    """The cap's creep surface velocity of the layer [m/s]."""
    return analytic.cap_creep_surface_velocity(
        theta=math.radians(float(settings["theta"])), h=float(settings["h"]),
        rho_s=float(settings["rhoS"]), phi=float(settings["phi"]), g=float(settings["g0"]),
        eta_max=float(settings["etaMax"]), rho_ambient=float(settings["rhoAir"]))


def relaxation_time(settings: dict[str, float | str]) -> float:
    """t0/(tan(theta) - mus): the time scale of the fluidity's growth or decay [s];
    a layer at h = h_stop (1 + delta) grows or decays at about 2 delta over it."""
    return float(settings["t0"]) / (math.tan(math.radians(float(settings["theta"])))
                                    - float(settings["mus"]))


def write_flowing_start(case: Path) -> None:
    """Write the linear law's local steady state into ``case/0``: the Bagnold velocity
    with I = (tan(theta) - mus)/b in the layer (the surface velocity in the air above)
    and g = gammaDot/tan(theta) (0 in the air), on the tutorial's uniform 1D mesh."""
    s = settings_with_depth(case)
    theta, h, d = math.radians(float(s["theta"])), float(s["h"]), float(s["d"])
    nz, n_air, nx = int(s["nz"]), int(s["nzAir"]), int(s["nx"])
    mus, b = float(s["mus"]), analytic.ngf_b(float(s["mus"]), float(s["mu2"]), float(s["I0"]))
    I = (math.tan(theta) - mus) / b
    prm = dict(h=h, theta=theta, d=d, rho_s=float(s["rhoS"]), phi=float(s["phi"]),
               g=float(s["g0"]), I_theta=I, rho_ambient=float(s["rhoAir"]))
    dz = h / nz
    z = (np.arange(nz) + 0.5) * dz
    u_layer = np.asarray(analytic.bagnold_velocity(z, **prm), dtype=float)
    gamma = np.asarray(analytic.bagnold_shear_rate(z, **prm), dtype=float)
    u_top = float(analytic.bagnold_surface_velocity(h, **{k: v for k, v in prm.items()
                                                          if k != "h"}))
    u = np.concatenate([u_layer, np.full(n_air, u_top)])
    g = np.concatenate([gamma / math.tan(theta), np.zeros(n_air)])
    # blockMesh numbers the cells of each block with x fastest: nx per layer
    ux = np.repeat(u, nx)
    write_internal_field(case / "0" / "U", "List<vector> " + f"{ux.size}("
                         + " ".join(f"({float(x)!r} 0 0)" for x in ux) + ")")
    gg = np.repeat(g, nx)
    write_internal_field(case / "0" / "fluidity", "List<scalar> " + f"{gg.size}("
                         + " ".join(repr(float(x)) for x in gg) + ")")


def write_internal_field(path: Path, values: str) -> None:
    """Replace the ``internalField`` entry of a field file by ``nonuniform values``
    (written as text: foamlib takes a list of 3 or 6 scalars for one vector or tensor)."""
    text, n = re.subn(r"^internalField\s+[^;]*;", f"internalField   nonuniform {values};",
                      path.read_text(), count=1, flags=re.MULTILINE)
    if n != 1:
        raise foamio.FoamOutputError(f"{path}: no internalField entry to replace")
    path.write_text(text)


def run_solver(case: Path, solver: str = "granularInterFoam") -> None:
    """Run (or restart) the solver in ``case``, its output appended to log.<solver>;
    raise FoamOutputError with the log's tail when it fails."""
    log = case / f"log.{solver}"
    with open(log, "a") as out:
        proc = subprocess.run([solver, "-case", str(case)], stdout=out, stderr=subprocess.STDOUT)
    if proc.returncode != 0:
        raise foamio.FoamOutputError(f"{solver} failed in {case} (exit {proc.returncode}):\n"
                                     + log.read_text()[-2000:])


def settings_with_depth(case: Path) -> dict[str, float | str]:
    """A case's caseSettings with its depth h: a layer of the nonlocalHstop tutorial has
    none, its system/layer names the entry (hBelow or hAbove, in units of h_stop)."""
    s = read_case_settings(case)
    if "h" not in s:
        match = re.search(r"^hOverHstop\s+\$(\w+)\s*;", (case / "system" / "layer").read_text(),
                          re.MULTILINE)
        if match is None:
            raise foamio.FoamOutputError(f"{case / 'system' / 'layer'}: no 'hOverHstop $KEY;'")
        s["h"] = layer_depth(s, match.group(1))
    return s


def surface_history(case: Path) -> tuple[np.ndarray, np.ndarray]:
    """Time and along-slope velocity of the top granular cell (the surfaceVelocity probe),
    its restarts joined as every series is (foamio.join_restarts)."""
    base = case / "postProcessing" / "surfaceVelocity"
    paths = foamio.restart_files(base, "U")
    frames = []
    for path in paths:
        times, speeds = [], []
        text = path.read_text()
        lines = text.splitlines()
        if not text.endswith("\n"):
            lines = lines[:-1]      # a row being written (or cut by a killed run)
        for line in lines:
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            time_, vector = line.split("(", 1)
            times.append(float(time_))
            speeds.append(float(vector.split()[0]))
        frames.append((path, pd.DataFrame({"Time": times, "u": speeds})))
    if not frames or all(f.empty for _, f in frames):
        raise foamio.FoamOutputError(f"{base}: no surface-velocity samples")
    joined = foamio.join_restarts(frames)
    return joined["Time"].to_numpy(), joined["u"].to_numpy()


def classify(t: np.ndarray, u: np.ndarray, u_creep: float, chunk: float,
             final: bool = False) -> tuple[str, str] | None:
    """("stopped"|"flowing", reason) from a surface-velocity history, or None when the
    run must go on; ``final``: decide by the last chunk's trend if nothing else holds."""
    u_end, u0 = float(u[-1]), float(u[0])
    earlier = float(np.interp(t[-1] - chunk, t, u))
    falling = u_end < earlier
    if u_end <= STOPPED_CREEP * u_creep:
        return "stopped", f"u = {u_end / u_creep:.3g} u_creep"
    if falling and u_end <= STOPPED_DECAY * u0:
        return "stopped", f"decayed to {u_end / u0:.2e} u(0), falling"
    if u_end > STOPPED_DECAY * u0:
        change = abs(u_end - earlier) / u_end
        if change < FLOWING_SETTLED:
            return "flowing", f"settled at {u_end:.4g} m/s ({u_end / u0:.2e} u(0))"
        if not falling:
            return "flowing", f"growing, {u_end:.4g} m/s ({u_end / u0:.2e} u(0))"
    if final:
        return (("stopped", f"still falling at the end, {u_end / u0:.2e} u(0)")
                if falling else
                ("flowing", f"not falling at the end, {u_end / u0:.2e} u(0)"))
    return None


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

    from .plots import _figure, _save

    base = read_case_settings(TUTORIAL)
    d, mus = float(base["d"]), float(base["mus"])
    fig, (ax, ax_mesh, ax_t0) = _figure(3, width=4.4, height=4.0)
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
    return _save(fig, path)


def write_outputs(out: Path, table: pd.DataFrame, runs: pd.DataFrame) -> Path:
    """hstop.csv, runs.csv, hstop.md and hstop.png/.pdf in ``out``."""
    from . import report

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


# --------------------------------------------------------------------------------------
# The nonlocalHstop tutorial: two layers
# --------------------------------------------------------------------------------------

#: The tutorial's layers: sub-case folder and the caseSettings entry of its depth
LAYERS = {"below": "hBelow", "above": "hAbove"}


def layer_depth(settings: dict[str, float | str], key: str) -> float:
    """Depth [m] of a layer given in units of the formula's h_stop."""
    return float(settings[key]) * formula(settings)


def make_layer(case: Path, layer: str) -> Path:
    """The sub-case ``case/layer``: a copy of 0.orig, constant and system whose
    system/layer names the layer's depth (hBelow or hAbove of caseSettings), and whose
    system/caseSettings is a link to the case's (one set of settings for both layers)."""
    sub = case / layer
    sub.mkdir()
    for folder in ("0.orig", "constant", "system"):
        shutil.copytree(case / folder, sub / folder)
    settings = sub / "system" / "caseSettings"
    settings.unlink()
    settings.symlink_to(Path("..") / ".." / "system" / "caseSettings")
    path = sub / "system" / "layer"
    text, n = re.subn(r"^hOverHstop\s+\$\w+\s*;", f"hOverHstop      ${LAYERS[layer]};",
                      path.read_text(), flags=re.MULTILINE)
    if n != 1:
        raise foamio.FoamOutputError(f"{case / 'system' / 'layer'}: no 'hOverHstop $KEY;' line")
    path.write_text(text)
    return sub


def check_tutorial(case: Path) -> int:
    """Print stopped/flowing for each layer of a nonlocalHstop case; 1 if a layer does
    not do what its depth predicts (below h_stop stops, above it flows)."""
    s = read_case_settings(case)
    hs = formula(s)
    failed = 0
    print(f"h_stop = (pi/2) A d/sqrt(tan(theta) - mus) = {hs * 1e3:.4g} mm = "
          f"{hs / float(s['d']):.3g} d at theta = {float(s['theta']):g} deg")
    for layer, key in LAYERS.items():
        sub = case / layer
        h = layer_depth(s, key)
        t, u = surface_history(sub)
        u_creep = creep({**s, "h": h})
        chunk = max(0.5, 30.0 * relaxation_time(s))
        decision = classify(t, u, u_creep, min(chunk, 0.5 * t[-1]), final=True)
        assert decision is not None
        expected = "stopped" if float(s[key]) < 1 else "flowing"
        ok = decision[0] == expected
        failed += not ok
        print(f"{layer}: h = {float(s[key]):g} h_stop = {h * 1e3:.4g} mm: {decision[0]} "
              f"({decision[1]}; u(surface) {u[0]:.3g} -> {u[-1]:.3g} m/s in {t[-1]:g} s, "
              f"creep {u_creep:.2g} m/s){'' if ok else f': expected {expected}'}")
    return 1 if failed else 0


def main(argv: list[str]) -> int:
    usage = ("usage: python -m granular_validation.hstop OUT | --replot OUT | "
             "--check CASE | --layer CASE LAYER | --flowing-start CASE")
    if len(argv) == 1 and not argv[0].startswith("-"):
        return study(Path(argv[0]))
    if len(argv) == 2 and argv[0] == "--replot":
        out = Path(argv[1])
        runs = pd.read_csv(out / "runs.csv")
        table = table_from_runs(runs)
        write_outputs(out, table, runs)
        print(table.to_string(index=False))
        return 0
    if len(argv) == 2 and argv[0] == "--check":
        return check_tutorial(Path(argv[1]))
    if len(argv) == 3 and argv[0] == "--layer" and argv[2] in LAYERS:
        make_layer(Path(argv[1]), argv[2])
        return 0
    if len(argv) == 2 and argv[0] == "--flowing-start":
        write_flowing_start(Path(argv[1]))
        return 0
    print(usage, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
