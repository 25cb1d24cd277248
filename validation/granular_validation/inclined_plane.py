"""Validation of the rough inclined-plane tutorial against the Bagnold solution.

Usage: ``python -m granular_validation.inclined_plane <case> [--time T] [--tolerance TOL]``

Reads the case's ``system/caseSettings``, the ``profile`` sets of the latest
(or given) time and the granular diagnostics, compares u(z), p(z) and I(z)
in the granular layer with the steady Bagnold solution (GDR MiDi 2004, with
the ambient air's buoyancy: the solver's grain pressure excludes the air's
hydrostatic pressure), writes ``<case>/validation/profiles.png``, a
``report.md``, ``errors.csv`` and ``checks.csv``, and prints the errors. It exits 1
when the relative L2 error of u exceeds the tolerance (:data:`U_L2_TOLERANCE`, or
``--tolerance``): a run that has not settled, or a case whose settings changed
since it ran, fails.
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from . import analytic, compare, foamio, report
from .caseinfo import friction_law, read_case_settings

#: Largest relative L2 error of u(z) against Bagnold that the tutorial's Allrun accepts:
#: second-order convergence puts nz = 8 near 3e-3, the default nz = 32 near 2e-4
U_L2_TOLERANCE = 1e-2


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
        theta=math.radians(float(settings["theta"])), h=float(settings["h"]),
        rho_s=float(settings["rhoS"]), phi=float(settings["phi"]), g=float(settings["g0"]),
        eta_max=float(settings["etaMax"]), rho_ambient=float(settings.get("rhoAir", 0.0)))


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

    u_ex = analytic.bagnold_velocity(z, I_theta=I_theta, **prm)
    p_ex = analytic.bagnold_pressure(
        z, h=prm["h"], theta=prm["theta"], rho_s=prm["rho_s"], phi=prm["phi"], g=prm["g"],
        rho_ambient=prm["rho_ambient"])
    I_ex = np.full_like(z, I_theta)

    result = InclinedPlaneResult(
        time=float(t_used), nz=int(settings["nz"]),
        u_l2=compare.relative_l2(u, u_ex), u_max=compare.max_relative_error(u, u_ex),
        p_l2=compare.relative_l2(p, p_ex), I_l2=compare.relative_l2(I, I_ex),
        u_surface=float(u[-1]),
        u_surface_exact=float(analytic.bagnold_surface_velocity(
            prm["h"], theta=prm["theta"], d=prm["d"], rho_s=prm["rho_s"], phi=prm["phi"],
            g=prm["g"], I_theta=I_theta, rho_ambient=prm["rho_ambient"])),
    )
    table = pd.DataFrame({"z": z, "u": u, "u_exact": u_ex, "p": p, "p_exact": p_ex,
                          "I": I, "I_exact": I_ex})
    return result, table


def write_outputs(case: Path, result: InclinedPlaneResult, table: pd.DataFrame,
                  checks: Sequence[report.Check] = ()) -> Path:
    """Plot, csv and markdown report in ``<case>/validation``."""
    from . import plots  # matplotlib only when plotting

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
        tables=[("Relative errors against the Bagnold solution (GDR MiDi 2004)", errors),
                ("Acceptance", report.checks_table(checks))],
        figures=[("u, p and I across the depth", png.name)],
        notes=["The analytic solution includes the air's buoyancy: the grain pressure is "
               "(phi rhoS - rhoAir) g cos(theta) (h - z).",
               "The local mu(I) rheology predicts flow for any depth once tan(theta) > mus: "
               "it has no hstop (Pouliquen 1999; doc/theory.md)."],
    )
    return png


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("case", type=Path)
    parser.add_argument("--time", default=None)
    parser.add_argument("--tolerance", type=float, default=U_L2_TOLERANCE,
                        help=f"largest relative L2 error of u (default {U_L2_TOLERANCE:g})")
    parser.add_argument("--no-plot", action="store_true")
    args = parser.parse_args(argv)
    if str(read_case_settings(args.case).get("rheology", "localMuI")) == "nonlocalFluidity":
        return _main_nonlocal(args.case, args.time)
    result, table = evaluate(args.case, args.time)
    checks = [report.Check("relative L2 error of u against Bagnold", result.u_l2, args.tolerance)]
    if not args.no_plot:
        png = write_outputs(args.case, result, table, checks)
        print(f"plot: {png}")
    print(f"nz {result.nz}, t {result.time:g} s: relative L2 error of u {result.u_l2:.3e}, "
          f"max {result.u_max:.3e}, p {result.p_l2:.3e}, I {result.I_l2:.3e}; "
          f"u(h) {result.u_surface:.5f} m/s (exact {result.u_surface_exact:.5f})")
    return report.conclude(checks, args.case / "validation")


#: The nonlocal layer's surface velocity against its local law's Bagnold velocity, less
#: the leading-order deficit of the base's boundary layer (flow_rule.ngf_thick_layer_deficit),
#: from h = NONLOCAL_THICK h_stop on: within this relative tolerance (measured -1.0 % at
#: 20 d, 25 deg; the formula is first order in h_stop/h)
NONLOCAL_RATIO_TOLERANCE = 0.03
NONLOCAL_THICK = 5.0


def _main_nonlocal(case: Path, time: str | None) -> int:
    """A layer of the nonlocal fluidity: below h_stop it stops (its surface velocity falls
    to the viscosity cap's creep); above it flows, and from NONLOCAL_THICK h_stop on its
    surface velocity is its local law's Bagnold velocity less the base's boundary-layer
    deficit (doc/theory.md §2.6, doc/validation.md)."""
    from . import flow_rule

    settings = read_case_settings(case)
    theta, h, d = (math.radians(float(settings["theta"])), float(settings["h"]),
                   float(settings["d"]))
    A, mus = float(settings["A"]), float(settings["mus"])
    law = str(settings.get("localFluidity", "linear"))
    profile = foamio.read_sets(case, "profile", time=time)
    t_used = time if time is not None else foamio.latest_time(case / "postProcessing" / "profile")
    z = profile["z"].to_numpy()
    u = profile["U_0"].to_numpy()[z < h]
    u_surface = float(u[-1])
    creep = cap_creep(settings)
    h_stop = float(analytic.ngf_h_stop(theta, A=A, d=d, mus=mus)) if math.tan(theta) > mus \
        else math.inf
    print(f"nonlocal fluidity ({law}), t {float(t_used):g} s: h = {h / d:.3g} d, h_stop = "
          f"{h_stop / d:.3g} d; u(h) {u_surface:.5g} m/s (the cap's creep {creep:.3g} m/s)")
    if h < h_stop:
        checks = [report.Check("below h_stop: u(h) at most 10 times the cap's creep",
                               bool(u_surface <= 10 * creep))]
    else:
        u_local = flow_rule.bagnold_velocity_of_law(h, settings, law)
        ratio = u_surface / u_local
        checks = [report.Check("above h_stop: u(h) above 10 times the cap's creep",
                               bool(u_surface > 10 * creep))]
        if h >= NONLOCAL_THICK * h_stop:
            expected = 1 - flow_rule.ngf_thick_layer_deficit(theta, h, A=A, d=d, mus=mus)
            print(f"u(h)/u_Bagnold of the local law {ratio:.4f}, leading-order "
                  f"1 - 1.211 h_stop/h = {expected:.4f}")
            checks.append(report.Check(
                "u(h)/u_Bagnold against 1 - (3/pi)(3 - sqrt 3) h_stop/h, relative",
                ratio / expected - 1, NONLOCAL_RATIO_TOLERANCE))
    return report.conclude(checks, Path(case) / "validation")


if __name__ == "__main__":
    sys.exit(main())
