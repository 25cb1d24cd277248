"""Validation of the rough inclined-plane tutorial against the Bagnold solution.

Usage: ``python -m granular_validation.inclined_plane <case> [--time T] [--tolerance TOL]``

Reads the case's ``system/caseSettings``, the ``profile`` sets of the latest
(or given) time and the granular diagnostics, compares u(z), p(z) and I(z)
in the granular layer with the steady Bagnold solution (design.md §1.2, with
the ambient air's buoyancy: the solver's grain pressure excludes the air's
hydrostatic pressure), writes ``<case>/validation/profiles.png``, a
``report.md`` and ``errors.csv``, and prints the errors. With
``--tolerance`` it exits 1 when the relative L2 error of u exceeds it.
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from . import analytic, compare, foamio
from .caseinfo import friction_law, read_case_settings


@dataclass(frozen=True)
class InclinedPlaneResult:
    """Errors of one run against the Bagnold solution."""

    time: float
    nz: int
    u_l2: float
    u_max: float
    p_l2: float
    I_l2: float
    u_surface: float
    u_surface_exact: float


def bagnold_reference(settings: dict[str, float | str]) -> tuple[float, dict[str, float]]:
    """I_theta and the parameters of the analytic solution for these settings."""
    theta = math.radians(float(settings["theta"]))
    law = friction_law(settings)
    I_theta = analytic.inertial_number_on_slope(theta, law)
    params = dict(
        h=float(settings["h"]), theta=theta, d=float(settings["d"]),
        rho_s=float(settings["rhoS"]), phi=float(settings["phi"]),
        g=float(settings["g0"]), rho_ambient=float(settings.get("rhoAir", 0.0)),
    )
    return I_theta, params


def cap_creep(settings: dict[str, float | str]) -> float:
    """Surface velocity of a layer below atan(mus) held only by the viscosity cap, for a
    case's caseSettings (theta, h, rhoS, phi, g0, etaMax, rhoAir):
    analytic.cap_creep_surface_velocity."""
    return analytic.cap_creep_surface_velocity(
        math.radians(float(settings["theta"])), float(settings["h"]), float(settings["rhoS"]),
        float(settings["phi"]), float(settings["g0"]), float(settings["etaMax"]),
        float(settings.get("rhoAir", 0.0)))


def evaluate(case: str | Path, time: str | None = None) -> tuple[InclinedPlaneResult, pd.DataFrame]:
    """Compare the profile of ``case`` at ``time`` (latest by default) with Bagnold."""
    case = Path(case)
    settings = read_case_settings(case)
    I_theta, prm = bagnold_reference(settings)
    profile = foamio.read_sets(case, "profile", time=time)
    t_used = time if time is not None else foamio.latest_time(case / "postProcessing" / "profile")

    z = profile["z"].to_numpy()
    layer = z < prm["h"]
    if layer.sum() < 2:
        raise foamio.FoamOutputError(f"{case}: fewer than 2 samples inside the layer")
    z = z[layer]
    u = profile["U_0"].to_numpy()[layer]
    p = profile["pGrain"].to_numpy()[layer]
    I = profile["I"].to_numpy()[layer]

    u_ex = analytic.bagnold_velocity(z, prm["h"], prm["theta"], prm["d"], prm["rho_s"],
                                     prm["phi"], prm["g"], I_theta, prm["rho_ambient"])
    p_ex = analytic.bagnold_pressure(z, prm["h"], prm["theta"], prm["rho_s"], prm["phi"],
                                     prm["g"], prm["rho_ambient"])
    I_ex = np.full_like(z, I_theta)

    result = InclinedPlaneResult(
        time=float(t_used), nz=int(settings["nz"]),
        u_l2=compare.relative_l2(u, u_ex), u_max=compare.max_relative_error(u, u_ex),
        p_l2=compare.relative_l2(p, p_ex), I_l2=compare.relative_l2(I, I_ex),
        u_surface=float(u[-1]),
        u_surface_exact=float(analytic.bagnold_surface_velocity(
            prm["h"], prm["theta"], prm["d"], prm["rho_s"], prm["phi"], prm["g"],
            I_theta, prm["rho_ambient"])),
    )
    table = pd.DataFrame({"z": z, "u": u, "u_exact": u_ex, "p": p, "p_exact": p_ex,
                          "I": I, "I_exact": I_ex})
    return result, table


def write_outputs(case: Path, result: InclinedPlaneResult, table: pd.DataFrame) -> Path:
    """Plot, csv and markdown report in ``<case>/validation``."""
    from . import plots, report  # matplotlib only when plotting

    out = case / "validation"
    out.mkdir(exist_ok=True)
    png = plots.plot_profiles(
        table["z"].to_numpy(),
        {"u [m/s]": table["u"].to_numpy(), "p [Pa]": table["p"].to_numpy(),
         "I": table["I"].to_numpy()},
        {"u [m/s]": table["u_exact"].to_numpy(), "p [Pa]": table["p_exact"].to_numpy(),
         "I": table["I_exact"].to_numpy()},
        out / "profiles.png",
        title=f"Inclined plane, nz = {result.nz}, t = {result.time:g} s: granularInterFoam vs Bagnold",
    )
    errors = pd.DataFrame([{
        "nz": result.nz, "time [s]": result.time, "L2(u)": result.u_l2,
        "max(u)": result.u_max, "L2(p)": result.p_l2, "L2(I)": result.I_l2,
        "u(h) [m/s]": result.u_surface, "u(h) exact [m/s]": result.u_surface_exact,
    }])
    errors.to_csv(out / "errors.csv", index=False)
    report.write_markdown_report(
        out / "report.md", "Rough inclined plane: steady Bagnold flow",
        tables=[("Relative errors against the Bagnold solution (design.md §1.2)", errors)],
        figures=[("u, p and I across the depth", png.name)],
        notes=["The analytic solution includes the air's buoyancy: the grain pressure is "
               "(phi rhoS - rhoAir) g cos(theta) (h - z).",
               "The local mu(I) rheology predicts flow for any depth once tan(theta) > mus: "
               "it has no hstop (design.md §1.3)."],
    )
    return png


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("case", type=Path)
    parser.add_argument("--time", default=None)
    parser.add_argument("--tolerance", type=float, default=None)
    parser.add_argument("--no-plot", action="store_true")
    args = parser.parse_args(argv)
    result, table = evaluate(args.case, args.time)
    if not args.no_plot:
        png = write_outputs(args.case, result, table)
        print(f"plot: {png}")
    print(f"nz {result.nz}, t {result.time:g} s: relative L2 error of u {result.u_l2:.3e}, "
          f"max {result.u_max:.3e}, p {result.p_l2:.3e}, I {result.I_l2:.3e}; "
          f"u(h) {result.u_surface:.5f} m/s (exact {result.u_surface_exact:.5f})")
    if args.tolerance is not None and not result.u_l2 <= args.tolerance:
        print(f"FAILED: relative L2 error of u {result.u_l2:.3e} > {args.tolerance:g}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
