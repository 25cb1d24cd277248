"""Analysis of the DEM calibration study (:mod:`granular_validation.dem.study`).

From the runs under ``OUT/cases``:

1. **Plane shear** -> bulk points (I, mu, phi) with block-averaged standard errors
   (:func:`granular_validation.dem.runs.plane_shear_point`); fits of Jop-Pouliquen's
   ``mu(I) = mus + (mu2 - mus)/(I0/I + 1)``, of the extended law with Barker & Gray's
   ``mu_inf`` (kept only if it lowers the reduced chi-square by more than its extra
   parameter's worth, an F-test at 95 %), and of ``phi(I) = phi_max - (phi_max - phi_min) I``
   (:mod:`granular_validation.dem.calibration`);
2. **Inclined planes** -> the coarse-grained mu = tau/P against I in slabs of two
   diameters, flagged "base" (within 3 d of the base), "surface" (within 3 d of the
   surface) or "bulk", and whether each bulk slab falls on the plane-shear fit within
   two standard errors (its own and the fit's);
3. **Continuum prediction**: granularInterFoam on the same inclined planes (the
   ``inclinedPlane`` tutorial, 1D) with the fitted mus, mu2, I0, the solid fraction of
   the fitted phi(I) at the layer's mean I, the DEM's layer depth, with the local rheology
   and with the nonlocal fluidity (A = 0.48, Henann & Kamrin's glass-bead value, not
   calibrated here); the surface velocity and the relative L2 difference of u(z) in the
   bulk against the DEM's, and the differences near the base and the surface;
4. **h_stop**: the DEM layers at one angle, stopped or flowing after being brought from
   a steeper angle, against the nonlocal model's h_stop = (pi/2) A d/sqrt(tan theta - mus)
   with the fitted mus; the local rheology has none (a layer of any depth flows when
   tan theta > mus), shown by a local run of the thinnest layer the DEM stopped.

Outputs: ``shear_points.csv``, ``fits.json``, ``incline_points.csv``,
``continuum.csv``, ``hstop.csv``, ``hstop_local.json``, figures ``dem-muI``, ``dem-phiI``, ``dem-profiles``,
``dem-loop`` (PNG and PDF), and ``dem-calibration.md``.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from ..core import foamio, paths, report, steady
from ..core.caseinfo import read_case_settings
from ..core.run import Variant, run_missing
from ..physics.friction import JopLaw, mu_jop
from ..physics.ngf import ngf_h_stop
from ..studies.flow_rule import settling_time
from . import calibration, runs as dem
from .plan import StudyPlan

if TYPE_CHECKING:
    from matplotlib.axes import Axes


#: The continuum tutorial the predictions copy
CONTINUUM_TUTORIAL = paths.TUTORIALS_DIR / "inclinedPlane"

#: Nonlocal amplitude of the prediction (Henann & Kamrin, PNAS 2013, glass beads)
A_NONLOCAL = 0.48

#: Published references drawn on the mu(I) figure: (label, mus, mu2, I0)
PUBLISHED = (("Jop, Forterre & Pouliquen 2006 (glass beads, experiment)",
              math.tan(math.radians(20.9)), math.tan(math.radians(32.76)), 0.279),)

#: Slabs of the inclined-plane points [d]; margins that mark base and surface slabs [d]
SLAB, MARGIN = 2.0, 3.0


# ---------------------------------------------------------------------------------------
# 1. Plane shear and fits
# ---------------------------------------------------------------------------------------

def _case(out: Path, name: str, overrides: dict[str, str]) -> dem.DemCase:
    return dem.DemCase(out / "cases" / name, overrides)


def shear_points(out: Path, plan: StudyPlan) -> pd.DataFrame:
    """One row per plane-shear run (bulk I, mu, phi and their errors)."""
    rows = []
    for t in plan.tasks():
        if t.kind != "shear":
            continue
        p = dem.plane_shear_point(_case(out, t.name, t.overrides),
                                  plan.shear_window_of(float(t.overrides["I"])))
        rows.append({"name": t.name, **p.row()})
    return pd.DataFrame(rows).sort_values("I").reset_index(drop=True)


def _sigma(err: pd.Series, floor: float) -> np.ndarray:
    return np.maximum(err.to_numpy(float), floor)


def fit_laws(points: pd.DataFrame) -> dict[str, calibration.Fit]:
    """Jop-Pouliquen, the extended law, and phi(I); the extended law is returned as
    ``"mu"`` only when the F-test keeps mu_inf."""
    I = points["I"].to_numpy(float)
    s_mu = _sigma(points["mu_err"], 1e-3)
    jp = calibration.fit_jop_pouliquen(I, points["mu"], s_mu)
    fits = {"JopPouliquen": jp, "mu": jp,
            "phi": calibration.fit_solid_fraction(I, points["phi"],
                                                  _sigma(points["phi_err"], 1e-4))}
    if len(I) >= 5:
        ext = calibration.fit_extended(I, points["mu"], s_mu)
        fits["extended"] = ext
        n = len(I)
        chi_jp, chi_ext = jp.reduced_chi2 * (n - 3), ext.reduced_chi2 * (n - 4)
        if chi_ext > 0:
            from scipy.stats import f as f_dist
            F = (chi_jp - chi_ext) / (chi_ext / (n - 4))
            if F > f_dist.ppf(0.95, 1, n - 4):
                fits["mu"] = ext
    return fits


def fits_json(fits: dict[str, calibration.Fit]) -> dict[str, object]:
    return {k: f.as_dict() for k, f in fits.items()}


# ---------------------------------------------------------------------------------------
# 2. Inclined planes
# ---------------------------------------------------------------------------------------

def incline_tasks(plan: StudyPlan) -> list:
    return [t for t in plan.tasks() if t.kind == "incline" and t.name.startswith("incline_")]


def incline_slab_points(prof: dem.InclineProfiles, d: float, fit: calibration.Fit
                        ) -> pd.DataFrame:
    """mu and I averaged over slabs of SLAB d, flagged base, surface or bulk, and whether
    each falls on the fit within two combined standard errors (of its mu, and of its I
    times the fit's slope; the fit's own error is left out)."""
    rows = []
    edges = np.arange(0.0, prof.h + 1e-12, SLAB * d)
    for lo, hi in zip(edges[:-1], edges[1:]):
        sel = (prof.z >= lo) & (prof.z < hi) & np.isfinite(prof.mu) & np.isfinite(prof.I)
        if sel.sum() < 2:
            continue
        I, mu = float(np.mean(prof.I[sel])), float(np.mean(prof.mu[sel]))
        I_err = float(np.sqrt(np.mean(prof.I_err[sel] ** 2)))
        mu_err = float(np.sqrt(np.mean(prof.mu_err[sel] ** 2)))
        zc = 0.5 * (lo + hi)
        where = ("base" if zc < MARGIN * d else "surface" if zc > prof.h - MARGIN * d
                 else "bulk")
        on_fit = False
        if I > 0:
            slope = float((fit(I * 1.01) - fit(I * 0.99)) / (0.02 * I))
            on_fit = bool(abs(mu - float(fit(I))) <= 2 * math.hypot(mu_err, slope * I_err))
        rows.append({"theta": prof.theta, "z/d": zc / d, "I": I, "I_err": I_err, "mu": mu,
                     "mu_err": mu_err, "where": where, "on_fit": on_fit})
    return pd.DataFrame(rows)


# ---------------------------------------------------------------------------------------
# 3. Continuum prediction
# ---------------------------------------------------------------------------------------

def _layer_settings(theta: float, h: float, d: float, rho_s: float, phi: float,
                    params: dict[str, float], end: float, nz: int) -> dict[str, str]:
    """caseSettings entries of a 1D layer of the inclinedPlane tutorial with the fitted
    Jop-Pouliquen ``params``: ``nz`` cells across it and a quarter as many in the air,
    ``end`` seconds written once."""
    return {"theta": f"{theta:g}", "d": f"{d:g}", "h": f"{h:.8g}", "L": f"{h:.8g}",
            "rhoS": f"{rho_s:g}", "phi": f"{phi:.6g}", "mus": f"{params['mus']:.10g}",
            "mu2": f"{params['mu2']:.10g}", "I0": f"{params['I0']:.10g}", "nz": str(nz),
            "nzAir": str(nz // 4), "endTime": f"{end:.4g}", "writeInterval": f"{end:.4g}",
            "maxDeltaT": "0.001"}


def continuum_variants(profiles: dict[str, dem.InclineProfiles], fits: dict[str, calibration.Fit],
                       d: float, rho_s: float) -> list[Variant]:
    """Local and nonlocal runs of the inclinedPlane tutorial for each DEM incline."""
    mu_fit, phi_fit = fits["JopPouliquen"], fits["phi"]
    p = mu_fit.params
    out = []
    for name, prof in profiles.items():
        bulk = (prof.z > MARGIN * d) & (prof.z < prof.h - MARGIN * d) & np.isfinite(prof.I)
        I_layer = float(np.mean(prof.I[bulk]))
        phi = float(phi_fit(I_layer))
        h = prof.h
        law = JopLaw(p["mus"], p["mu2"], p["I0"])
        if math.tan(math.radians(prof.theta)) > p["mus"]:
            # three settling times of the local layer (flow_rule.settling_time, for
            # d = 0.5 mm; times scale as sqrt(d/g))
            end = 3.0 * settling_time(prof.theta, h / d, law) * math.sqrt(d / 5e-4)
        else:
            end = 10.0
        end = max(3.0, end)
        common = _layer_settings(prof.theta, h, d, rho_s, phi, p, end, nz=40)
        out.append(Variant(f"{name}_local", {**common, "rheology": "localMuI"}))
        out.append(Variant(f"{name}_nonlocal", {**common, "rheology": "nonlocalFluidity",
                                                "A": f"{A_NONLOCAL:g}",
                                                "localFluidity": "JopPouliquen",
                                                "t0": "1e-3"}))
    return out


def continuum_steady(case: Path, column: str = "maxMagU") -> bool:
    """The continuum run's ``column`` of its granular diagnostics (the largest velocity by
    default) changed by less than 1e-3 over its last 20 %."""
    history = foamio.read_time_series(case, "granularDiagnostics", "granularDiagnostics.dat")
    t, u = history["Time"].to_numpy(float), history[column].to_numpy(float)
    return bool(steady.is_steady(t, u, 0.2 * t[-1], 1e-3))


def continuum_profile(case: Path) -> tuple[np.ndarray, np.ndarray]:
    """z and u of the continuum run's last profile, within the layer."""
    s = read_case_settings(case)
    prof = foamio.read_sets(case, "profile")
    z, u = prof["z"].to_numpy(float), prof["U_0"].to_numpy(float)
    keep = z <= float(s["h"])
    return z[keep], u[keep]


def compare(prof: dem.InclineProfiles, z_c: np.ndarray, u_c: np.ndarray, d: float
            ) -> dict[str, float]:
    """Surface velocity, bulk relative L2 of u(z), and the base and surface differences
    of the continuum profile against the DEM's."""
    inside = (prof.z >= 0) & (prof.z <= prof.h) & np.isfinite(prof.u)
    zd, ud = prof.z[inside], prof.u[inside]
    uc = np.interp(zd, z_c, u_c)
    bulk = (zd > MARGIN * d) & (zd < prof.h - MARGIN * d)
    base = zd <= MARGIN * d
    surf = zd >= prof.h - MARGIN * d
    u_s_dem = float(np.interp(prof.h, prof.z[np.isfinite(prof.u)], prof.u[np.isfinite(prof.u)]))
    u_s_c = float(u_c[-1])
    return {"u_surface_dem": u_s_dem, "u_surface_continuum": u_s_c,
            "surface_rel_diff": u_s_c / u_s_dem - 1,
            "bulk_rel_L2": float(np.linalg.norm(uc[bulk] - ud[bulk]) / np.linalg.norm(ud[bulk])),
            "base_mean_diff": float(np.mean(uc[base] - ud[base])) / u_s_dem,
            "surface_mean_diff": float(np.mean(uc[surf] - ud[surf])) / u_s_dem}


# ---------------------------------------------------------------------------------------
# 4. h_stop
# ---------------------------------------------------------------------------------------

def hstop_table(out: Path, plan: StudyPlan, states: dict[str, str] | None = None
                ) -> pd.DataFrame:
    """Depth (dem.layer_depth, over the last 20 sqrt(d/g)) and outcome of each h_stop
    layer: stopped, flowing (steady) or unsteady (still slowing at the end), from the
    study's run states."""
    rows = []
    for t in plan.tasks():
        if not t.name.startswith("hstop_"):
            continue
        case = _case(out, t.name, t.overrides)
        s = dem.incline_series(case)
        stopped = dem.is_stopped(case, series=s)
        state = (states or {}).get(t.name, "stopped" if stopped else "unsteady")
        prof = dem.incline_profiles(case, 20.0)
        d = case.settings["d"]
        final = s[np.isclose(s["angleNow"], float(t.overrides["theta"]))]
        rows.append({"name": t.name, "theta": float(t.overrides["theta"]),
                     "h_nominal/d": float(t.overrides["h"]), "h/d": prof.h / d,
                     "state": state, "stopped": state == "stopped",
                     "flowing": state == "steady",
                     "t_switch": float(final["t_star"].iloc[0]) if len(final) else math.nan,
                     "t_end": float(s["t_star"].iloc[-1]),
                     "u_end/sqrt(gd)": float(s["ux"].iloc[-1])
                     / math.sqrt(case.settings["g"] * d)})
    return pd.DataFrame(rows).sort_values("h_nominal/d").reset_index(drop=True)


def hstop_bracket(table: pd.DataFrame, column: str = "h/d") -> tuple[float, float]:
    """Deepest stopped and shallowest layer that did not stop (steady or still moving at
    the end; NaN when there is none)."""
    st, fl = table[table["stopped"]], table[~table["stopped"]]
    return (float(st[column].max()) if len(st) else math.nan,
            float(fl[column].min()) if len(fl) else math.nan)


def local_run_of_stopped_layer(out: Path, hs: pd.DataFrame, fits: dict[str, calibration.Fit],
                               d: float, rho_s: float, processes: int = 2
                               ) -> dict[str, float] | None:
    """granularInterFoam with the local rheology on the deepest layer the DEM stopped: it
    flows (the local law has no h_stop); None when no layer stopped."""
    stopped = hs[hs["stopped"]]
    if stopped.empty:
        return None
    row = stopped.loc[stopped["h/d"].idxmax()]
    p = fits["JopPouliquen"].params
    theta, h = float(row["theta"]), float(row["h/d"]) * d
    if math.tan(math.radians(theta)) <= p["mus"]:
        return None
    end = 3.0
    v = Variant("hstop_local", {**_layer_settings(theta, h, d, rho_s, float(fits["phi"](0.0)),
                                                  p, end, nz=32), "rheology": "localMuI"})
    root = out / "continuum"
    run_missing(CONTINUUM_TUTORIAL, root, [v], processes)
    z, u = continuum_profile(root / v.name)
    return {"theta": theta, "h/d": h / d, "u_surface": float(u[-1]), "end_time": end}


# ---------------------------------------------------------------------------------------
# Figures and report
# ---------------------------------------------------------------------------------------

def plot_mu_phi(points: pd.DataFrame, fits: dict[str, calibration.Fit],
                incline: pd.DataFrame, out: Path) -> list[Path]:
    from ..plots import style
    import matplotlib.pyplot as plt
    saved = []
    I = np.geomspace(min(1e-3, points["I"].min()), max(1.0, points["I"].max()), 200)
    fig, ax = plt.subplots(figsize=(6.0, 4.2))
    ax.errorbar(points["I"], points["mu"], xerr=points["I_err"], yerr=points["mu_err"],
                fmt="o", color="k", label="DEM plane shear (bulk)")
    ax.plot(I, fits["JopPouliquen"](I), "k-",
            label="fit: $\\mu_s$ {mus:.3f}, $\\mu_2$ {mu2:.3f}, $I_0$ {I0:.3f}".format(
                **fits["JopPouliquen"].params))
    if fits["mu"] is not fits["JopPouliquen"]:
        ax.plot(I, fits["mu"](I), "k--", label="fit with $\\mu_\\infty$ {:.3f}".format(
            fits["mu"].params["mu_inf"]))
    for k, (label, mus, mu2, I0) in enumerate(PUBLISHED):
        ax.plot(I, mu_jop(I, mus, mu2, I0), ":", color=style.colour(k + 3),
                label=label)
    if not incline.empty:
        for k, (theta, g) in enumerate(incline.groupby("theta")):
            for where, marker in (("bulk", "s"), ("base", "v"), ("surface", "^")):
                sel = g[g["where"] == where]
                ax.errorbar(sel["I"], sel["mu"], xerr=sel["I_err"], yerr=sel["mu_err"],
                            fmt=marker, mfc="none", color=style.colour(k),
                            label=f"DEM incline {theta:g}°, {where}" if len(sel) else None)
    ax.set_xscale("log")
    ax.set_xlabel("$I$")
    ax.set_ylabel("$\\mu = \\tau / P$")
    ax.legend(fontsize=6.5, loc="upper left")
    saved.append(style.save(fig, out / "dem-muI.png"))
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(5.0, 3.6))
    ax.errorbar(points["I"], points["phi"], xerr=points["I_err"], yerr=points["phi_err"],
                fmt="o", color="k", label="DEM plane shear (bulk)")
    Il = np.linspace(0, points["I"].max() * 1.05, 100)
    pp = fits["phi"].params
    ax.plot(Il, fits["phi"](Il), "k-", label=f"$\\phi_{{max}}$ {pp['phi_max']:.4f}, "
            f"$\\phi_{{min}}$ {pp['phi_min']:.4f}")
    ax.set_xlabel("$I$")
    ax.set_ylabel("$\\phi$")
    ax.legend(fontsize=7)
    saved.append(style.save(fig, out / "dem-phiI.png"))
    plt.close(fig)
    return saved


def plot_profiles(profiles: dict[str, dem.InclineProfiles],
                  continuum: dict[str, tuple[np.ndarray, np.ndarray]], d: float,
                  path: Path, ax: "Axes | None" = None) -> Path | None:
    """u(z) of the DEM inclines (points) and of the continuum runs (lines); on ``ax`` if
    given (then nothing is saved), else saved to ``path``."""
    from ..plots import style
    import matplotlib.pyplot as plt
    own = ax is None
    if own:
        fig, ax = plt.subplots(figsize=(5.0, 4.2))
    for k, (name, prof) in enumerate(profiles.items()):
        c = style.colour(k)
        ok = np.isfinite(prof.u) & (prof.z <= prof.h + d)
        ax.plot(prof.u[ok], prof.z[ok] / d, "o", ms=2.5, color=c,
                label=f"DEM {prof.theta:g}°")
        for tag, line_style in (("local", "-"), ("nonlocal", "--")):
            if f"{name}_{tag}" in continuum:
                z, u = continuum[f"{name}_{tag}"]
                ax.plot(u, z / d, line_style, color=c,
                        label=f"granularInterFoam {tag}" if k == 0 else None)
    ax.set_xlabel("$u$ [m/s]")
    ax.set_ylabel("$z / d$")
    ax.legend(fontsize=7)
    if own:
        out = style.save(fig, path)
        plt.close(fig)
        return out
    return None


def plot_loop(points: pd.DataFrame, fits: dict[str, calibration.Fit],
              profiles: dict[str, dem.InclineProfiles],
              continuum: dict[str, tuple[np.ndarray, np.ndarray]], d: float, path: Path) -> Path:
    """The README's figure: mu(I) from DEM plane shear, then the continuum prediction of
    the DEM inclined planes with it."""
    from ..plots import style
    import matplotlib.pyplot as plt
    fig, (a, b) = plt.subplots(1, 2, figsize=(10.0, 4.0))
    I = np.geomspace(min(1e-3, points["I"].min()), 1.0, 200)
    a.errorbar(points["I"], points["mu"], yerr=points["mu_err"], fmt="o", color="k",
               label="DEM plane shear")
    a.plot(I, fits["JopPouliquen"](I), "k-", label="$\\mu(I)$ fit")
    a.set_xscale("log")
    a.set_xlabel("$I$")
    a.set_ylabel("$\\mu$")
    a.set_title("1. calibrate: $\\mu(I)$ from plane shear (LIGGGHTS)", fontsize=9)
    a.legend(fontsize=8)
    plot_profiles(profiles, continuum, d, path, ax=b)
    b.set_title("2. predict: inclined planes, continuum vs DEM", fontsize=9)
    fig.tight_layout()
    out = style.save(fig, path)
    plt.close(fig)
    return out


def analyse(out: Path, plan: StudyPlan, processes: int = 2) -> int:
    """Every step of the analysis; returns 0 (the checks are reported, not enforced)."""
    out = Path(out)
    points = shear_points(out, plan)
    points.to_csv(out / "shear_points.csv", index=False)
    fitted = points[points["steady"]]
    fits = fit_laws(fitted)
    (out / "fits.json").write_text(json.dumps(fits_json(fits), indent=1))

    runs = pd.read_csv(out / "runs.csv") if (out / "runs.csv").is_file() else pd.DataFrame()
    states = dict(zip(runs.get("name", []), runs.get("state", [])))
    profiles: dict[str, dem.InclineProfiles] = {}
    d = rho_s = math.nan
    for t in incline_tasks(plan):
        case = _case(out, t.name, t.overrides)
        d, rho_s = case.settings["d"], case.settings["rho"]
        if states.get(t.name) not in plan.incline_states:
            continue
        profiles[t.name] = dem.incline_profiles(case, plan.incline_window)
        profiles[t.name].frame().to_csv(out / f"{t.name}_profiles.csv", index=False)
    slabs = pd.concat([incline_slab_points(p, d, fits["mu"]) for p in profiles.values()],
                      ignore_index=True) if profiles else pd.DataFrame()
    slabs.to_csv(out / "incline_points.csv", index=False)

    variants = continuum_variants(profiles, fits, d, rho_s) if profiles else []
    root = out / "continuum"
    run_missing(CONTINUUM_TUTORIAL, root, variants, processes)
    continuum = {v.name: continuum_profile(root / v.name) for v in variants}
    rows = []
    for name, prof in profiles.items():
        for tag in ("local", "nonlocal"):
            z, u = continuum[f"{name}_{tag}"]
            rows.append({"case": name, "theta": prof.theta, "rheology": tag,
                         "h/d": prof.h / d, **compare(prof, z, u, d),
                         "continuum_steady": continuum_steady(root / f"{name}_{tag}")})
    comp = pd.DataFrame(rows)
    comp.to_csv(out / "continuum.csv", index=False)

    hs = hstop_table(out, plan, states)
    hs.to_csv(out / "hstop.csv", index=False)
    hstop_local = local_run_of_stopped_layer(out, hs, fits, d, rho_s, processes)
    (out / "hstop_local.json").write_text(json.dumps(hstop_local, indent=1))

    plot_mu_phi(fitted, fits, slabs, out)
    if profiles:
        plot_profiles(profiles, continuum, d, out / "dem-profiles.png")
        plot_loop(fitted, fits, profiles, continuum, d, out / "dem-loop.png")
    write_report(out, plan, points, fits, slabs, comp, hs, hstop_local)
    return 0


def write_report(out: Path, plan: StudyPlan, points: pd.DataFrame,
                 fits: dict[str, calibration.Fit], slabs: pd.DataFrame, comp: pd.DataFrame,
                 hs: pd.DataFrame, hstop_local: dict[str, float] | None = None) -> Path:
    """``dem-calibration.md``: every table of the study."""
    lines = ["# DEM calibration study", ""]
    cpu = sum(dem.loop_time(_case(out, t.name, t.overrides)) for t in plan.tasks())
    wt = out / "wall_time.txt"
    last = f"; the last `run` took {float(wt.read_text()):.0f} s" if wt.is_file() else ""
    lines += [f"DEM cost: {cpu:.0f} core-seconds of LIGGGHTS run loops over every chunk of "
              f"every case, {cpu / 2:.0f} s of wall time on both cores{last} (a resumed "
              f"study only runs what is missing).", ""]
    lines += ["## Plane shear (bulk, at least 5 d from the walls)", "",
              report.markdown_table(points), "", "## Fits", ""]
    for k, f in fits.items():
        par = ", ".join(f"{n} = {v:.4g} ± {f.errors.get(n, math.nan):.2g}"
                        for n, v in f.params.items())
        lines.append(f"- {k} ({f.law}): {par}; reduced chi2 {f.reduced_chi2:.3g}, "
                     f"{f.n_points} points")
    lines += ["", "## Inclined planes: slabs of 2 d", ""]
    if not slabs.empty:
        lines += [report.markdown_table(slabs), ""]
    lines += ["## Continuum prediction", ""]
    if not comp.empty:
        lines += [report.markdown_table(comp), ""]
    lines += ["## h_stop", "", report.markdown_table(hs), ""]
    if not hs.empty:
        lo, hi = hstop_bracket(hs)
        theta = float(hs["theta"].iloc[0])
        mus = fits["JopPouliquen"].params["mus"]
        if math.tan(math.radians(theta)) > mus:
            ngf = float(ngf_h_stop(math.radians(theta), A=A_NONLOCAL, d=1.0, mus=mus))
            lines.append(f"DEM h_stop at {theta:g}°: between {lo:.2f} d (stopped) and "
                         f"{hi:.2f} d (did not stop); nonlocal model with A = {A_NONLOCAL} and "
                         f"the fitted mus: {ngf:.2f} d (the A that gives the bracket's middle: "
                         f"{A_NONLOCAL * 0.5 * (lo + hi) / ngf:.3g}); local rheology: none "
                         f"(tan θ > mus).")
    if hstop_local:
        lines.append(f"The local rheology on the deepest layer the DEM stopped "
                     f"(h = {hstop_local['h/d']:.2f} d, {hstop_local['theta']:g}°) flows: "
                     f"surface velocity {hstop_local['u_surface']:.4g} m/s after "
                     f"{hstop_local['end_time']:.3g} s.")
    path = out / "dem-calibration.md"
    path.write_text("\n".join(lines) + "\n")
    return path
