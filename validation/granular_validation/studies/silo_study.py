"""Beverloo's law of the 2D silo: ``granular-validate study silo OUT``.

Runs the silo tutorial (W = 100 d, half domain) with PyFoam, one run at a time:

- orifices D/d = :data:`ORIFICES` at dx = d, each filled to the height :func:`fill`
  that keeps the silo full above W for :data:`WINDOW` sqrt(D/g) after the start-up;
- the mesh: dx = d/2 for D/d = :data:`MESH_ORIFICES` (all >= 18);
- the fill: :data:`EXTRA_FILL` W more at D = :data:`FILL_ORIFICE` d;
- the symmetry: the full width at D = :data:`FILL_ORIFICE` d.

Each run's Q is the mean over its steady window (:mod:`granular_validation.cases.silo`).  The
dx = d runs give Beverloo's 2D law Q = C rho sqrt(g) (D − k d)^(3/2) (rho = phi rhoS, Q
per unit depth) by least squares (scipy's curve_fit: C and k with their standard errors
from the covariance).  It writes OUT/silo_study.csv, silo_study.md and silo_study.png
(and .pdf): Q/(rho sqrt(g) D^(3/2)) against D/d with the fit, and the acceptance:
C in [1.0, 1.6], |k| <= 3, the mesh and fill changes of Q below 5 %, the full width
within 5 % of the half.  ``--resummarise OUT`` evaluates the cases of an earlier study
again.
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd

from ..cases.silo import (ALPHA_TOLERANCE, MASS_TOLERANCE, STEADY_TOLERANCE, evaluate,
                          read_run)
from ..core import paths, report
from ..core.caseinfo import read_case_settings
from ..core.run import Variant, run_variants
from ..physics.beverloo import BeverlooFit, fit_beverloo

TUTORIAL = paths.TUTORIALS_DIR / "silo"

#: The orifices of the Beverloo fit [d]
ORIFICES = (12.0, 15.0, 18.0, 21.0, 24.0, 30.0)
#: The orifices of the mesh study [d]
MESH_ORIFICES = (18.0,)
#: The orifice of the fill-height and symmetry comparisons [d]
FILL_ORIFICE = 18.0

#: Silo width [d]; the lowest fill [W] and the taller fill's addition [W]
WIDTH = 100.0
MIN_FILL = 1.25
EXTRA_FILL = 0.5

#: The steady window's length to aim for [sqrt(D/g)]; the rate of the estimate
WINDOW = 4.0
C_ESTIMATE = 1.47

#: Acceptance: Beverloo's C and k, the relative changes of Q
C_RANGE = (1.0, 1.6)
K_MAX = 3.0
CHANGE_TOLERANCE = 0.05

#: For the end time: a C below the expected, so that every run outlasts its window
C_SLOW = 1.3
#: The end time's margin over the expected end of the window
END_MARGIN = 1.1


def end_time(D: float, H: float, W: float, g: float, transient: float) -> float:
    """When a run can stop: its start-up and its drain from H to W at the slowest C."""
    drain = (H - W) * W / (C_SLOW * math.sqrt(g) * D ** 1.5)
    return END_MARGIN * (transient * math.sqrt(D / g) + drain)


def fill(D_d: float) -> float:
    """The fill height [W] that keeps the silo above W for the start-up and WINDOW
    sqrt(D/g) more: the grains that leave meanwhile at Beverloo's rate (C_ESTIMATE,
    k = 0) are (TRANSIENT + WINDOW) C_ESTIMATE (D/W)^2 W of fill; at least MIN_FILL."""
    from ..cases.silo import TRANSIENT

    return max(MIN_FILL, 1.0 + (TRANSIENT + WINDOW) * C_ESTIMATE * (D_d / WIDTH) ** 2)


def variant(name: str, D_d: float, dx_d: float = 1.0, extra: float = 0.0,
            domain: str = "half") -> Variant:
    from ..cases.silo import TRANSIENT

    s = read_case_settings(TUTORIAL)
    d, g = float(s["d"]), float(s["g0"])
    W, D, H = WIDTH * d, D_d * d, round(fill(D_d) + extra, 2) * WIDTH * d
    end = end_time(D, H, W, g, TRANSIENT)
    return Variant(name, {"W": repr(W), "D": repr(D), "H": repr(H), "dx": repr(dx_d * d),
                          "domain": domain, "endTime": f"{end:.4g}",
                          "writeInterval": f"{end / 4:.4g}"})


def variants() -> list[Variant]:
    out = [variant(f"D{D:g}", D) for D in ORIFICES]
    out += [variant(f"D{D:g}_fine", D, dx_d=0.5) for D in MESH_ORIFICES]
    out += [variant(f"D{FILL_ORIFICE:g}_tall", FILL_ORIFICE, extra=EXTRA_FILL),
            variant(f"D{FILL_ORIFICE:g}_full", FILL_ORIFICE, domain="full")]
    return out


# --------------------------------------------------------------------------------------
# The study
# --------------------------------------------------------------------------------------


def summarise(case: Path) -> dict[str, float | str]:
    run = read_run(case)
    result = evaluate(run)
    return {"case": case.name, "D/d": run.D / run.d, "dx/d": run.dx / run.d,
            "H/W": run.H / run.W, "domain": "half" if run.half else "full",
            "Q [kg/(s m)]": result.Q, "Q/(rho g^0.5 D^1.5)": result.Q_normalised,
            "spread": result.steadiness, "mass balance": result.mass_error,
            "alpha min": result.alpha_min, "alpha max - 1": result.alpha_max - 1,
            "window [s]": result.window[1] - result.window[0]}


def _close(column: pd.Series, value: float) -> pd.Series:
    return pd.Series(np.isclose(column.to_numpy(dtype=float), value), index=column.index)


def _q(table: pd.DataFrame, name: str) -> float:
    return float(table.loc[table["case"] == name, "Q [kg/(s m)]"].iloc[0])


def analyse(table: pd.DataFrame, d: float, rho: float, g: float) -> tuple[BeverlooFit,
                                                                          pd.DataFrame,
                                                                          list[report.Check]]:
    """The fit over the dx = d half-domain runs at the standard fill, the comparisons and
    the acceptance."""
    base = table[_close(table["dx/d"], 1.0) & ~table["case"].str.endswith("_tall")
                 & (table["domain"] == "half")]
    base = base.drop_duplicates("D/d").sort_values("D/d")
    fit = fit_beverloo(base["D/d"].to_numpy() * d, base["Q [kg/(s m)]"].to_numpy(), d=d, rho=rho,
                       g=g)
    tag = f"D{FILL_ORIFICE:g}"
    pairs = [(f"mesh dx = d/2 against d, D = {D:g} d", f"D{D:g}_fine", f"D{D:g}")
             for D in MESH_ORIFICES]
    pairs += [(f"fill H + {EXTRA_FILL:g} W against H = {fill(FILL_ORIFICE):.2f} W, D = "
               f"{FILL_ORIFICE:g} d", f"{tag}_tall", tag),
              (f"full width against the half with a symmetry plane, D = {FILL_ORIFICE:g} d",
               f"{tag}_full", tag)]
    names = set(table["case"])
    # A comparison whose runs are missing (a study cut short) is left out, and said so
    rows = [{"comparison": what, "change": _q(table, a) / _q(table, b) - 1}
            for what, a, b in pairs if {a, b} <= names]
    missing = [what for what, a, b in pairs if not {a, b} <= names]
    rows += [{"comparison": f"{what} (not run)", "change": math.nan} for what in missing]
    changes = pd.DataFrame(rows)
    rows = [r for r in rows if math.isfinite(r["change"])]
    centre, half_width = 0.5 * sum(C_RANGE), 0.5 * (C_RANGE[1] - C_RANGE[0])
    acceptance = [report.Check(f"Beverloo C = {fit.C:.3f} ± {fit.C_error:.3f}, distance "
                               f"from {centre:g}", fit.C - centre, half_width),
                  report.Check(f"Beverloo k = {fit.k:.2f} ± {fit.k_error:.2f}", fit.k, K_MAX)]
    acceptance += [report.Check(f"Q change, {r['comparison']}", r["change"], CHANGE_TOLERANCE)
                   for r in rows]
    acceptance += [report.Check(f"{r['case']}: Q spread over its steady window", r["spread"],
                                STEADY_TOLERANCE) for _, r in table.iterrows()]
    acceptance += [report.Check(f"{r['case']}: mass balance", r["mass balance"],
                                MASS_TOLERANCE)
                   for _, r in table.iterrows()]
    acceptance += [report.Check(f"{r['case']}: alpha outside [0, 1]",
                                max(r["alpha max - 1"], -r["alpha min"], 0.0), ALPHA_TOLERANCE)
                   for _, r in table.iterrows()]
    return fit, changes, acceptance


def write(out: Path, table: pd.DataFrame, wall: float | None) -> int:
    s = read_case_settings(TUTORIAL)
    d, g, rho = float(s["d"]), float(s["g0"]), float(s["phi"]) * float(s["rhoS"])
    fit, changes, acceptance = analyse(table, d, rho, g)
    table.to_csv(out / "silo_study.csv", index=False)
    figure = plot_beverloo(table, fit, out / "silo_study.png")
    notes = [f"Silo W = {WIDTH:g} d, fill H/W in the table (at least {MIN_FILL:g}, "
             f"taller for larger D, {EXTRA_FILL:g} W more in the tall-fill run), "
             "half domain with a symmetry plane at the axis (but the full-width run); Q "
             "per unit depth of the whole silo, the mean over the steady window.",
             f"Fit over the dx = d runs: Q = C rho sqrt(g) (D - k d)^(3/2), C = "
             f"{fit.C:.4f} ± {fit.C_error:.4f}, k = {fit.k:.3f} ± {fit.k_error:.3f} "
             "(standard errors, scipy curve_fit)."]
    if wall is not None:
        notes.append(f"Wall time of the {len(table)} runs, one at a time: {wall / 60:.1f} min.")
    report.write_markdown_report(
        out / "silo_study.md", "Silo discharge: Beverloo's law, mesh and fill height",
        tables=[("Runs", table), ("Changes of Q", changes),
                ("Acceptance", report.checks_table(acceptance))],
        figures=[("silo_study", figure.name)], notes=notes)
    print(f"Beverloo: C = {fit.C:.4f} ± {fit.C_error:.4f}, k = {fit.k:.3f} ± {fit.k_error:.3f}")
    print(changes.to_string(index=False))
    return report.conclude(acceptance, out)


def main(argv: list[str]) -> int:
    if len(argv) == 2 and argv[0] == "--resummarise":
        out = Path(argv[1])
        names = [v.name for v in variants() if (out / v.name / "postProcessing").is_dir()]
        table = pd.DataFrame([summarise(out / n) for n in dict.fromkeys(names)])
        return write(out, table, None)
    if len(argv) != 1:
        print("Usage: granular-validate study silo OUT | --resummarise OUT",
              file=sys.stderr)
        return 2
    out = Path(argv[0])
    todo = list({v.name: v for v in variants()}.values())
    start = time.monotonic()
    # One solver at a time: the 2D runs are small and the machine is shared
    cases = run_variants(TUTORIAL, out, todo, processes=1)
    wall = time.monotonic() - start
    table = pd.DataFrame([summarise(c) for c in cases])
    return write(out, table, wall)


# --------------------------------------------------------------------------------------
# Figures
# --------------------------------------------------------------------------------------


def plot_beverloo(table: pd.DataFrame, fit: BeverlooFit, path: Path) -> Path:
    """Q/(rho sqrt(g) D^(3/2)) against D/d: the runs by mesh, fill and domain, and the
    fitted law C (1 − k d/D)^(3/2)."""
    from ..plots import style  # matplotlib only when plotting

    fig, (ax,) = style.figure(1, width=5.5, height=4.0)
    tall = table["case"].str.endswith("_tall")
    groups = [("dx = d", _close(table["dx/d"], 1.0) & ~tall & (table["domain"] == "half"),
               "o"),
              ("dx = d/2", _close(table["dx/d"], 0.5), "s"),
              (f"fill + {EXTRA_FILL:g} W", tall, "^"),
              ("full width", table["domain"] == "full", "D")]
    for k, (label, mask, marker) in enumerate(groups):
        rows = table[mask]
        if rows.empty:
            continue
        ax.plot(rows["D/d"], rows["Q/(rho g^0.5 D^1.5)"], marker, color=style.colour(k),
                mfc="none" if k else style.colour(k), ms=7 if k else 6, label=label)
    x = np.linspace(0.9 * table["D/d"].min(), 1.05 * table["D/d"].max(), 200)
    ax.plot(x, fit.C * np.clip(1 - fit.k / x, 0, None) ** 1.5, color="k", lw=1.0,
            label=f"C (1 - k d/D)^1.5, C = {fit.C:.3f} ± {fit.C_error:.3f}, "
                  f"k = {fit.k:.2f} ± {fit.k_error:.2f}")
    ax.axhline(fit.C, color="0.5", ls="--", lw=0.8, label="C (large D)")
    ax.axhspan(1.3, 1.5, color="0.9", label="C of 2D continuum μ(I) silos, 1.3-1.5")
    # From 0.9 to 1.7: the acceptance's range of C, so that a flat law looks flat
    ax.set_ylim(0.9, 1.7)
    ax.set_xlabel("D/d")
    ax.set_ylabel("Q/(rho g^0.5 D^1.5)")
    return style.finish(fig, [ax], path, title=f"2D silo, W = {WIDTH:g} d: Beverloo's law")
