"""Creep of the nonlocal granular fluidity below yield: ``granular-validate study creep OUT``.

Two measurements of the cooperative length of the nonlocal granular fluidity (NGF:
Kamrin & Koval PRL 2012; Henann & Kamrin PNAS 2013; the dynamic form of Kamrin &
Henann, Soft Matter 2015), issue 14, items 5 to 7:

- **Planar shear creep** (:func:`fit_creep`, the test case
  ``validation/tests/foam_cases/planarShearCreep``): a layer h = 20 d at a uniform friction
  mu = tau/P < mus (next to no gravity, so the stress is uniform), a rough base where
  g = 0 and a top wall moving at Uw whose fluidity is held at gw (the edge of a sheared
  zone). Linearised about g = 0 the steady fluidity equation is
  ``xi^2 g'' = g``, so ``g(z) = gw sinh(z/xi)/sinh(h/xi)`` with
  ``xi = A d/sqrt(mus - mu)`` (:func:`ngf_cooperative_length`), mu measured
  as the wall shear stress over P. ln g is fitted by ``ln C + ln sinh(z/xi)``.
- **Heap-flow tail** (:func:`fit_tail`, the SSH tutorial with ``rheology
  nonlocalFluidity``): the side walls carry ``muW p y/W`` so that
  ``mu(y) = tan(theta) - muW y/W`` falls through mus at ``y0 = hc``; below it the
  linearised equation is Airy's, ``g ∝ Ai((y - y0)/l)``, ``l = (A^2 d^2 W/muW)^(1/3)``
  (:func:`ngf_airy_length`), with ``Bi`` added to meet g = 0 at the bed. ln g
  is fitted from ``y0 + l`` (where the g^2 term is a tenth of the linear sink) down to
  where the velocity is still ten times the wall-friction regularisation ``uSlip`` (the
  side walls carry their Coulomb value within 0.5 %). The origin y0 is where the
  measured mu(y) crosses mus (the primary fit: C and l free); a second fit leaves y0
  free too.
- **Mesh independence** of the tail length: SSH with nz = 20, 40, 80, 160 (dx = 2 d,
  d, d/2, d/4).

``main`` runs the studies one solver at a time (the machine is shared) and writes
``creep.csv``, ``tail.csv``, ``creep.png``, ``sshTail.png`` and ``creep.md`` in OUT;
``--doc`` also writes ``doc/nonlocal-creep.png``, ``doc/nonlocal-sshTail.png`` (and
PDFs) and ``doc/nonlocal-tail.csv``. A complete case already in OUT is reused.
"""

from __future__ import annotations

import argparse
import math
import shutil
import time
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.optimize import brentq, least_squares

from ..cases.ssh import (TAIL_SLIP_FACTOR, TAIL_TOLERANCE, HeapParameters, TailFit,
                         airy_tail, fit_tail, heap_profile, tail_fits)
from ..core import foamio, paths
from ..core.caseinfo import read_case_settings
from ..core.run import prepare, run_solver
from ..physics.ngf import ngf_cooperative_length

SSH_TUTORIAL = paths.TUTORIALS_DIR / "SSH"
CREEP_CASE = paths.TEST_CASES_DIR / "planarShearCreep"

#: Acceptance: creep length within 3 % of A d/sqrt(mus - mu), the heap tail's length
#: within 2 % from dx = 2 d to d/4 (issue 14; the tail within TAIL_TOLERANCE of the formula:
#: cases.ssh)
CREEP_TOLERANCE = 0.03
MESH_TOLERANCE = 0.02

#: Creep fit: cells whose fluidity is this many times the floor pGrain/etaMax
CREEP_FLOOR_FACTOR = 100.0

#: Studies: mus - mu of the creep runs (nz = 80, dz = d/4), the creep mesh (at 0.05),
#: the SSH meshes (H = 40 d: dx = 2 d, d, d/2, d/4)
CREEP_UNDERLOADS = (0.01, 0.02, 0.05, 0.1, 0.2)
CREEP_NZ = 80
CREEP_MESH_NZ = (20, 40, 80, 160)
CREEP_END_TIME = 8.0
SSH_MESH_NZ = (20, 40, 80, 160)
#: NGF heap flows are steady (1e-8) by 15 s; the local one's toe settles slowly
SSH_END_TIME = 20.0
SSH_LOCAL_END_TIME = 100.0


def _float(settings: dict[str, float | str], key: str) -> float:
    return float(settings[key])


def _field(case: Path, time_name: str, name: str) -> np.ndarray:
    return foamio.read_internal_field(case / time_name / name)


# ------------------------------------------------------------------- planar shear creep


def creep_length(mu: float, settings: dict[str, float | str]) -> float:
    """xi = A d/sqrt(mus - mu) for a case's settings."""
    return float(ngf_cooperative_length(mu, A=_float(settings, "A"),
                                        d=_float(settings, "d"),
                                        mus=_float(settings, "mus")))


def creep_wall_velocity(mu: float, settings: dict[str, float | str]) -> float:
    """Top-wall velocity of the linearised steady creep at friction mu: the integral of
    gammaDot = mu g with g = gw sinh(z/xi)/sinh(h/xi), ``Uw = mu gw xi tanh(h/(2 xi))``."""
    xi, h = creep_length(mu, settings), _float(settings, "h")
    return mu * _float(settings, "gw") * xi * math.tanh(h / (2.0 * xi))


def creep_friction(settings: dict[str, float | str]) -> float:
    """The friction mu that the linearised model predicts for the case's Uw (inverse of
    :func:`creep_wall_velocity`)."""
    mus, uw = _float(settings, "mus"), _float(settings, "Uw")
    return float(brentq(lambda m: creep_wall_velocity(m, settings) - uw, 1e-6 * mus,
                        mus * (1.0 - 1e-12), xtol=1e-14))


def creep_profile(case: Path, time_name: str | None = None) -> pd.DataFrame:
    """Cell profile of a planar-shear case: z, fluidity g, u, muI, pGrain, the floor."""
    s = read_case_settings(case)
    t = time_name or foamio.latest_time(case)
    g = _field(case, t, "fluidity")
    nz = g.size
    if nz != int(_float(s, "nz")) * int(_float(s, "nx")):
        raise foamio.FoamOutputError(f"{case}: {nz} cells, expected nz*nx")
    p = _field(case, t, "pGrain")
    return pd.DataFrame({"z": (np.arange(nz) + 0.5) * _float(s, "h") / nz, "g": g,
                         "u": _field(case, t, "U")[:, 0], "mu": _field(case, t, "muI"),
                         "p": p, "floor": p / _float(s, "etaMax")})


def wall_friction(case: Path, time_name: str) -> tuple[float, float]:
    """|tau| / P at the base and at the top wall (the solver's wallShearStress)."""
    s = read_case_settings(case)
    path = case / time_name / "wallShearStress"

    def friction(patch: str) -> float:
        tau = foamio.read_patch_field(path, patch, size=1)
        return float(np.linalg.norm(tau, axis=-1).mean()) / _float(s, "P")

    return friction("base"), friction("top")


@dataclass(frozen=True)
class CreepFit:
    """The fitted creep length of one planar-shear run against A d/sqrt(mus - mu)."""

    nz: int
    dz_over_d: float
    Uw: float
    mu: float                  # wall shear stress / P (mean of base and top)
    mu_imbalance: float        # |tau_base - tau_top| / tau: 0 at steady state
    mu_cells: float            # mean muI over the fitted cells
    mu_predicted: float        # mu of the linearised model for Uw
    underload: float           # mus - mu
    xi_over_d: float           # fitted
    xi_formula_over_d: float   # A/sqrt(mus - mu)
    xi_discrete_over_d: float  # decay length of the 3-point discrete equation
    error: float               # xi_fit/xi_formula - 1
    change_last_write: float   # relative change of xi_fit since the previous write
    rms_ln_g: float
    n_fit: int


def fit_sinh(z: np.ndarray, g: np.ndarray, xi0: float) -> tuple[float, float, float]:
    """ln g = ln C + ln sinh(z/xi): (C, xi, rms of the residual in ln g)."""
    def residual(q: np.ndarray) -> np.ndarray:
        return q[0] + np.log(np.sinh(z / q[1])) - np.log(g)
    fit = least_squares(residual, [math.log(float(g.max())), xi0], x_scale=[1.0, xi0],
                        bounds=([-np.inf, 1e-3 * xi0], [np.inf, np.inf]))
    return math.exp(fit.x[0]), float(fit.x[1]), float(np.sqrt(np.mean(fit.fun ** 2)))


def _creep_xi(case: Path, time_name: str) -> tuple[float, float, float, pd.DataFrame, np.ndarray]:
    s = read_case_settings(case)
    prof = creep_profile(case, time_name)
    sel = (prof["g"] > CREEP_FLOOR_FACTOR * prof["floor"]).to_numpy()
    if sel.sum() < 4:
        raise foamio.FoamOutputError(f"{case}: fewer than 4 cells above the fluidity floor")
    mu = float(np.mean(wall_friction(case, time_name)))
    c, xi, rms = fit_sinh(prof["z"].to_numpy()[sel], prof["g"].to_numpy()[sel],
                          creep_length(mu, s))
    return c, xi, rms, prof, sel


def fit_creep(case: str | Path, time_name: str | None = None) -> CreepFit:
    """Fit the steady fluidity of a planar-shear creep run (latest time by default)."""
    case = Path(case)
    s = read_case_settings(case)
    t = time_name or foamio.latest_time(case)
    d, h, nz = _float(s, "d"), _float(s, "h"), int(_float(s, "nz"))
    _, xi, rms, prof, sel = _creep_xi(case, t)
    base, top = wall_friction(case, t)
    mu = 0.5 * (base + top)
    xi_formula = creep_length(mu, s)
    dz = h / nz
    # The 3-point equation (g[i+1] - 2 g[i] + g[i-1])/dz^2 = g[i]/xi^2 decays as
    # exp(-k z) with 2 (cosh(k dz) - 1) = (dz/xi)^2
    xi_discrete = dz / (2.0 * math.asinh(dz / (2.0 * xi_formula)))
    previous = foamio.previous_time(case, t)
    change = (xi / _creep_xi(case, previous)[1] - 1.0) if previous else math.nan
    return CreepFit(
        nz=nz, dz_over_d=dz / d, Uw=_float(s, "Uw"), mu=mu,
        mu_imbalance=abs(base - top) / mu, mu_cells=float(prof["mu"].to_numpy()[sel].mean()),
        mu_predicted=creep_friction(s), underload=_float(s, "mus") - mu, xi_over_d=xi / d,
        xi_formula_over_d=xi_formula / d, xi_discrete_over_d=xi_discrete / d,
        error=xi / xi_formula - 1.0, change_last_write=change, rms_ln_g=rms,
        n_fit=int(sel.sum()))


def mesh_changes(l_over_d: Sequence[float]) -> np.ndarray:
    """Relative change of each tail length from the finest (last) one."""
    values = np.asarray(l_over_d, dtype=float)
    return values / values[-1] - 1.0


# ------------------------------------------------------------------------------ plots


def plot_creep(cases: Sequence[Path], fits: Sequence[CreepFit], mesh_fits: Sequence[CreepFit],
               path: Path) -> Path:
    """Fluidity and velocity profiles (log scale) of the creep runs against the sinh
    solution, and xi/d against mus - mu with A/sqrt(mus - mu)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from ..plots import style

    fig, axes = plt.subplots(1, 3, figsize=(13.5, 4.6), constrained_layout=True)
    for k, (case, fit) in enumerate(zip(cases, fits)):
        s = read_case_settings(case)
        d, h, gw = _float(s, "d"), _float(s, "h"), _float(s, "gw")
        prof = creep_profile(case)
        colour = f"C{k}"
        zd = prof["z"].to_numpy() / d
        xi = fit.xi_formula_over_d * d
        zz = np.linspace(0.0, h, 400)
        g_th = gw * np.sinh(zz / xi) / math.sinh(h / xi)
        u_th = fit.mu * gw * xi * (np.cosh(zz / xi) - 1.0) / math.sinh(h / xi)
        axes[0].plot(prof["g"] / gw, zd, "o", ms=2.5, color=colour)
        axes[0].plot(g_th / gw, zz / d, "-", lw=0.9, color=colour)
        axes[1].plot(prof["u"] / fit.Uw, zd, "o", ms=2.5, color=colour)
        axes[1].plot(u_th / fit.Uw, zz / d, "-", lw=0.9, color=colour)
        axes[2].plot([fit.underload], [fit.xi_over_d], "o", color=colour,
                     label=f"μs − μ = {fit.underload:.3g}: ξ fitted {fit.error:+.2%}")
    axes[0].plot([], [], "ko", ms=2.5, label=f"cells, dz = d/{round(1 / fits[0].dz_over_d)}")
    axes[0].plot([], [], "k-", lw=0.9, label="g_w sinh(z/ξ)/sinh(h/ξ), ξ = A d/√(μs − μ)")
    axes[1].plot([], [], "ko", ms=2.5, label="cells")
    axes[1].plot([], [], "k-", lw=0.9, label="μ g_w ξ (cosh(z/ξ) − 1)/sinh(h/ξ)")
    for ax, name in zip(axes[:2], ("fluidity g/g_w", "velocity u/U_w")):
        ax.set_xscale("log")
        ax.set_xlim(1e-4, 2.0)
        ax.set_xlabel(name + ", log scale")
        ax.set_ylabel("height above the base z/d")
        ax.grid(alpha=0.3)
        ax.legend(fontsize="x-small", loc="upper left")
    ax = axes[2]
    x = np.array([f.underload for f in fits])
    xs = np.geomspace(x.min() / 1.5, x.max() * 1.5, 100)
    A = float(read_case_settings(cases[0])["A"])
    ax.plot(xs, A / np.sqrt(xs), "k-", label="ξ/d = A/√(μs − μ), A = %g" % A)
    ax.plot([f.underload for f in mesh_fits], [f.xi_over_d for f in mesh_fits], "x",
            color="C3", ms=7, label="dz = " + ", ".join(
                f"{f.dz_over_d:g}" for f in mesh_fits) + " d")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("μs − μ (μ = wall shear stress / P)")
    ax.set_ylabel("creep length ξ/d")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize="x-small")
    worst = max(abs(f.error) for f in list(fits) + list(mesh_fits))
    style.note(ax, f"largest |ξ_fit/ξ − 1| = {worst:.2%} (tolerance "
               f"{CREEP_TOLERANCE:.0%})", width=40)
    fig.suptitle("Planar shear below yield, h = 20 d, nonlocal fluidity: creep decays as "
                 "exp(−z/ξ)", fontsize="medium")
    return style.save(fig, path)


def plot_tail(ngf_case: Path, local_case: Path, tail: pd.DataFrame, path: Path) -> Path:
    """Heap flow: u(y) of NGF against the local model on a log scale, the fluidity with
    its Airy fit, and the tail length against the mesh."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from ..plots import style

    s = read_case_settings(ngf_case)
    d = _float(s, "d")
    ngf, local = heap_profile(ngf_case), heap_profile(local_case)
    f = tail_fits(ngf_case, foamio.latest_time(ngf_case))
    prm = HeapParameters.from_settings(read_case_settings(local_case))
    ys = np.linspace(0.0, prm.H, 800)
    fig, axes = plt.subplots(1, 3, figsize=(13.5, 4.8), constrained_layout=True)
    ax = axes[0]
    ax.plot(ngf["u"], ngf["y"] / d, "o", ms=2.5, color="C0",
            label=f"nonlocal fluidity, nz = {f['nz']}")
    ax.plot(local["u"], local["y"] / d, "s", ms=2.5, color="C1",
            label=f"local μ(I), nz = {int(_float(read_case_settings(local_case), 'nz'))}")
    u_ex = prm.velocity(ys)
    ax.plot(u_ex[u_ex > 0], ys[u_ex > 0] / d, "k-", lw=0.9, label="semi-analytic local μ(I)")
    ax.set_xscale("log")
    ax.set_xlabel("u [m/s], log scale")
    ax.set_xlim(1e-8, 1.0)
    ax2 = axes[1]
    ax2.plot(ngf["g"], ngf["y"] / d, "o", ms=2.5, color="C0", label="fluidity g")
    ax2.plot(ngf["floor"], ngf["y"] / d, ":", color="C0", lw=0.9, label="floor p/ηmax")
    yt = np.linspace(f["y0"], prm.H, 400)
    g_fit = np.exp(f["lnC"]) * np.abs(airy_tail(yt, f["y0"], f["l_fit"], prm.H))
    keep = g_fit > 1e-4
    ax2.plot(g_fit[keep], yt[keep] / d,
             "k-", lw=0.9, label=f"Airy fit, ℓ = {f['l_fit'] / d:.3f} d")
    ax2.axhspan(f["y_min"] / d, f["y_max"] / d, color="C2", alpha=0.12, label="fit window")
    ax2.set_xscale("log")
    ax2.set_xlim(1e-4, 1e6)
    ax2.set_xlabel("g [1/s], log scale")
    for a in axes[:2]:
        a.axhline(f["hc"] / d, color="k", ls="--", lw=0.8,
                  label=f"$h_c$ = W(tanθ − μs)/μw = {f['hc'] / d:.2f} d" if a is ax else None)
        a.set_ylim(prm.H / d, 0.0)
        a.set_ylabel("depth below the surface y/d")
        a.grid(alpha=0.3)
        a.legend(fontsize="x-small", loc="upper left")
    ax3 = axes[2]
    ax3.plot(tail["dx/d"], tail["l fit/d"], "o-", color="C0", label="ℓ fitted, y0 where μ = μs")
    ax3.plot(tail["dx/d"], tail["l free/d"], "s--", color="C1", label="ℓ fitted, y0 free")
    ax3.axhline(f["l"] / d, color="k", lw=0.9,
                label=f"ℓ = (A²d²W/μw)^(1/3) = {f['l'] / d:.3f} d")
    ax3.set_xscale("log", base=2)
    ax3.set_xlabel("cell size dx/d")
    ax3.set_ylabel("tail length ℓ/d")
    ax3.grid(alpha=0.3)
    ax3.legend(fontsize="x-small")
    fig.suptitle(f"Heap flow (SSH, quasi-2D), θ = {_float(s, 'theta'):g}°, W = "
                 f"{_float(s, 'W') / d:g} d: the nonlocal tail below $h_c$", fontsize="medium")
    return style.save(fig, path)


# ------------------------------------------------------------------------------ studies


def _complete(case: Path, end_time: float) -> bool:
    times = foamio.time_dirs(case) if case.is_dir() else []
    return bool(times) and abs(float(times[-1]) - end_time) < 1e-9 * max(1.0, end_time)


#: The cases :func:`run_case` found complete and did not run again
REUSED: list[Path] = []


def run_case(source: Path, case: Path, settings: dict[str, str]) -> Path:
    """Copy, mesh and run ``source`` in ``case`` with ``settings``; a complete case (its
    latest time is the endTime asked for) is reused, an incomplete one is an error."""
    end_time = float(settings["endTime"])
    if _complete(case, end_time):
        REUSED.append(case)
        return case
    run_solver(prepare(source, case, settings))
    if not _complete(case, end_time):
        # PyFoam reports a solver that did not start (no executable) as a success
        log = case / "log.granularInterFoam.logfile"
        tail = log.read_text(errors="replace")[-1500:] if log.is_file() else ""
        raise foamio.FoamOutputError(f"{case}: the run did not reach endTime "
                                     f"{end_time:g}:\n{tail}")
    return case


def creep_settings(underload: float, nz: int) -> dict[str, str]:
    """Settings of a creep run whose linearised model gives mus - mu = underload."""
    s = read_case_settings(CREEP_CASE)
    mu = _float(s, "mus") - underload
    return {"nz": str(nz), "Uw": f"{creep_wall_velocity(mu, s):.8g}",
            "endTime": f"{CREEP_END_TIME:g}", "writeInterval": f"{CREEP_END_TIME / 4:g}"}


def ssh_settings(nz: int, rheology: str = "nonlocalFluidity") -> dict[str, str]:
    end = SSH_END_TIME if rheology == "nonlocalFluidity" else SSH_LOCAL_END_TIME
    return {"rheology": rheology, "nz": str(nz), "nzAir": str(max(nz // 5, 4)),
            "endTime": f"{end:g}", "writeInterval": f"{end / 4:g}"}


def tail_table(fits: Sequence[TailFit]) -> pd.DataFrame:
    rows = [{"nz": f.nz, "dx/d": f.dx_over_d, "hc/d": f.hc_over_d,
             "l formula/d": f.l_formula_over_d, "y0/d (mu = mus)": f.y0_over_d,
             "mu slope / (muW/W)": f.mu_slope_ratio, "l fit/d": f.l_over_d,
             "l fit/l - 1": f.error, "y0 free/d": f.y0_free_over_d, "l free/d": f.l_free_over_d,
             "l free/l - 1": f.error_free, "rms ln g": f.rms_ln_g, "cells fitted": f.n_fit,
             "window y/d from": f.y_min_over_d, "window y/d to": f.y_max_over_d,
             "change since previous write": f.change_last_write} for f in fits]
    table = pd.DataFrame(rows)
    table["l fit change from finest"] = mesh_changes(table["l fit/d"])
    table["l free change from finest"] = mesh_changes(table["l free/d"])
    return table


def write_report(out: Path, creep: pd.DataFrame, tail: pd.DataFrame, figures: Sequence[Path],
                 wall_time: float | None) -> Path:
    from ..core import report

    notes = [
        "Creep: μ is the wall shear stress over P (base and top agree: 'mu imbalance'); "
        "the fit is ln g = ln C + ln sinh(z/ξ) over the cells whose fluidity is at least "
        f"{CREEP_FLOOR_FACTOR:g} times the floor pGrain/ηmax. 'xi discrete' is the decay "
        "length of the 3-point discrete equation, dz/(2 asinh(dz/(2ξ))): the fit follows it.",
        "Tail: fit window from y0 + ℓ (the g² term of the sink is then ~10 % of the linear "
        f"one) down to u ≥ {TAIL_SLIP_FACTOR:g} uSlip (the side walls carry their Coulomb "
        "friction within 0.5 %; deeper, μ rises above tanθ − μw y/W).",
        f"Tolerances: creep {CREEP_TOLERANCE:.0%}, tail {TAIL_TOLERANCE:.0%}, mesh "
        f"{MESH_TOLERANCE:.0%} (issue 14).",
    ]
    if wall_time is not None:
        notes.append(f"Wall time: {wall_time:.0f} s, one solver at a time"
                     + (f" (complete cases reused, not run again: {len(REUSED)})."
                        if REUSED else "."))
    return report.write_markdown_report(
        out / "creep.md", "Nonlocal fluidity: creep length and heap-flow tail",
        tables=[("Planar shear creep", creep), ("Heap-flow tail against the mesh", tail)],
        figures=[(p.stem, p.name) for p in figures], notes=notes)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", type=Path)
    parser.add_argument("--doc", action="store_true",
                        help="also write doc/nonlocal-creep.png, nonlocal-sshTail.png, "
                        "nonlocal-tail.csv")
    args = parser.parse_args(argv)
    out: Path = args.out
    out.mkdir(parents=True, exist_ok=True)
    start = time.time()

    creep_cases = [run_case(CREEP_CASE, out / "creep" / f"under{x:g}-nz{CREEP_NZ}",
                            creep_settings(x, CREEP_NZ)) for x in CREEP_UNDERLOADS]
    mesh_cases = [run_case(CREEP_CASE, out / "creep" / f"under0.05-nz{n}",
                           creep_settings(0.05, n)) for n in CREEP_MESH_NZ]
    creep_fits = [fit_creep(c) for c in creep_cases]
    mesh_fits = [fit_creep(c) for c in mesh_cases]
    creep = pd.DataFrame([asdict(f) for f in creep_fits + mesh_fits])
    creep.insert(0, "run", [c.name for c in creep_cases + mesh_cases])
    creep.to_csv(out / "creep.csv", index=False)

    ssh_cases = [run_case(SSH_TUTORIAL, out / "ssh" / f"ngf-nz{n}", ssh_settings(n))
                 for n in SSH_MESH_NZ]
    local_case = run_case(SSH_TUTORIAL, out / "ssh" / "local-nz80", ssh_settings(80, "localMuI"))
    tail = tail_table([fit_tail(c) for c in ssh_cases])
    tail.to_csv(out / "tail.csv", index=False)

    figures = [plot_creep(creep_cases, creep_fits, mesh_fits, out / "creep.png"),
               plot_tail(ssh_cases[-1], local_case, tail, out / "sshTail.png")]
    write_report(out, creep, tail, figures, time.time() - start)
    if args.doc:
        for name in ("creep", "sshTail"):
            for ext in (".png", ".pdf"):
                shutil.copyfile(out / f"{name}{ext}", paths.DOC_DIR / f"nonlocal-{name}{ext}")
        shutil.copyfile(out / "tail.csv", paths.DOC_DIR / "nonlocal-tail.csv")
    with pd.option_context("display.width", 200, "display.max_columns", 40):
        print(creep.to_string(index=False))
        print(tail.to_string(index=False))
    worst_creep = float(creep["error"].abs().max())
    worst_tail = float(tail["l fit/l - 1"].abs().max())
    worst_mesh = float(tail["l fit change from finest"].abs().max())
    print(f"creep: max |xi/xi_formula - 1| = {worst_creep:.4f} (tolerance {CREEP_TOLERANCE})")
    print(f"tail: max |l/l_formula - 1| = {worst_tail:.4f} (tolerance {TAIL_TOLERANCE})")
    print(f"tail mesh: max change from dx = d/4 = {worst_mesh:.4f} (tolerance {MESH_TOLERANCE})")
    ok = (worst_creep <= CREEP_TOLERANCE and worst_tail <= TAIL_TOLERANCE
          and worst_mesh <= MESH_TOLERANCE)
    return 0 if ok else 1
