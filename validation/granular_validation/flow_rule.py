"""Flow-rule study of the inclined plane: ``python -m granular_validation.flow_rule OUT``.

Runs the tutorial (1D, nz = 32) over slope angles and depths with PyFoam on both
cores, measures the steady depth-averaged velocity and plots the Froude number
ū/sqrt(g h) against h/hstop(θ), with the Bagnold prediction of the local μ(I)
rheology and Pouliquen's flow rule β h/hstop (Pouliquen, Phys. Fluids 1999). The glass-bead
constants give μs = tan θ1, μ2 = tan θ2, and I0 = 0.279 matches β = 0.136,
L = 1.65 d at 25°: the local rheology reproduces the flow rule above hstop but
flows at any depth, so it has no hstop.
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd

from . import analytic, foamio, steady
from .caseinfo import read_case_settings
from .study import Variant, run_variants

TUTORIAL = Path(__file__).resolve().parents[2] / "tutorials" / "granularInterFoam" / "inclinedPlane"
THETA1, THETA2, BETA, L_OVER_D = math.radians(20.9), math.radians(32.76), 0.136, 1.65

#: Longest simulated time of one run [s]: thick fast layers that need more are
#: reported as not steady
MAX_END_TIME = 40.0


def variant(theta_deg: float, h_over_d: float, d: float, law: analytic.JopLaw) -> Variant:
    """Settings of one run; endTime from the settling time of the layer.

    The settling time scales as h^{3/2} I_theta (≈ 4 s to 1e-3 at 25°, h = 20 d); the
    Courant number sets the time step, up to 0.01 s: slow thin layers near mus
    would otherwise take so few steps that the lagged viscosity has not converged.
    """
    I = analytic.inertial_number_on_slope(math.radians(theta_deg), law)
    end = min(MAX_END_TIME, max(3.0, 3.0 * 4.0 * (h_over_d / 20) ** 1.5 * I / 0.133))
    return Variant(f"theta{theta_deg:g}_h{h_over_d:g}d",
                   {"theta": f"{theta_deg:g}", "h": f"{h_over_d * d:.8g}", "L": f"{h_over_d * d:.8g}",
                    "nz": "32",
                    "nzAir": "8", "endTime": f"{end:.4g}", "writeInterval": f"{end:.4g}",
                    "maxDeltaT": "0.01"})


def write_outputs(out: Path, table: pd.DataFrame, wall_time: float | None = None) -> Path:
    """Figure and markdown report of a flow-rule table (as written to flow_rule.csv)."""
    from . import plots, report

    steady_rows = table["steady (1e-3 over last 20%)"].astype(bool)
    x = table.loc[steady_rows, "h/hstop"].to_numpy(dtype=float)
    fr = table.loc[steady_rows, "Fr simulated"].to_numpy(dtype=float)
    # Pouliquen's form Fr = β h/hstop, least squares through the origin, steady runs only
    beta_fit = float(x @ fr / (x @ x)) if x.size else None
    png = plots.plot_flow_rule(
        x, fr, out / "flow_rule.png", beta=BETA,
        bagnold=(table["h/hstop"].to_numpy(), table["Fr Bagnold"].to_numpy()),
        unsteady=(table.loc[~steady_rows, "h/hstop"].to_numpy(),
                  table.loc[~steady_rows, "Fr simulated"].to_numpy()),
        fitted_beta=beta_fit, title="Inclined plane: flow rule (glass beads, nz = 32)")
    notes = ["The local μ(I) rheology gives the Bagnold Froude number, which equals "
             "Pouliquen's β h/hstop exactly only at 25° (where I0 = 5βd/(2L sqrt(φ cosθ)) "
             "= 0.279): away from it the two differ, and a layer of any depth flows once "
             "tanθ > μs (points with h < hstop). Predicting hstop needs a nonlocal rheology.",
             f"Runs longer than {MAX_END_TIME:g} s of simulated time were stopped there: "
             "thick fast layers (settling time ∝ h^{3/2} I_θ) are reported as not steady.",
             (f"Least squares Fr = β h/hstop over the {x.size} steady runs: β = {beta_fit:.4f} "
              f"(Pouliquen: {BETA:g}); the {int((~steady_rows).sum())} runs not steady are "
              "drawn hollow and not fitted." if beta_fit is not None
              else "No run is steady: nothing fitted.")]
    if wall_time is not None:
        notes.append(f"Wall time of the study: {wall_time:.0f} s on 2 cores.")
    report.write_markdown_report(
        out / "flow_rule.md", "Inclined plane: flow rule",
        tables=[("Steady Froude numbers", table)],
        figures=[("Fr = ū/sqrt(g h) against h/hstop", png.name)], notes=notes)
    return png


def main(argv: list[str]) -> int:
    if argv and argv[0] == "--replot":
        out = Path(argv[1])
        write_outputs(out, pd.read_csv(out / "flow_rule.csv"))
        return 0
    out = Path(argv[0])
    thetas = [21.5, 23.0, 25.0, 27.0, 29.0, 31.0]
    depths = [10.0, 20.0, 40.0, 60.0]
    base = read_case_settings(TUTORIAL)
    d = float(base["d"])
    law = analytic.JopLaw(float(base["mus"]), float(base["mu2"]), float(base["I0"]))
    variants = [variant(t, hd, d, law) for t in thetas for hd in depths]
    start = time.time()
    cases = run_variants(TUTORIAL, out, variants)

    rows = []
    for v, case in zip(variants, cases):
        s = read_case_settings(case)
        theta, h, g = math.radians(float(s["theta"])), float(s["h"]), float(s["g0"])
        profile = foamio.read_sets(case, "profile")
        layer = profile["z"].to_numpy() < h
        u_mean = float(profile["U_0"].to_numpy()[layer].mean())
        history = foamio.read_time_series(case, "granularDiagnostics", "granularDiagnostics.dat")
        t, umax = history["Time"].to_numpy(), history["maxMagU"].to_numpy()
        I_theta = analytic.inertial_number_on_slope(theta, law)
        hs = float(analytic.hstop(theta, THETA1, THETA2, L_OVER_D * d))
        rows.append({
            "theta [deg]": float(s["theta"]), "h/d": h / d, "h/hstop": h / hs,
            "Fr simulated": u_mean / math.sqrt(g * h),
            "Fr Bagnold": float(analytic.bagnold_froude(
                h, theta=theta, d=d, rho_s=float(s["rhoS"]), phi=float(s["phi"]), g=g,
                I_theta=I_theta, rho_ambient=float(s["rhoAir"]))),
            "Fr Pouliquen": float(analytic.pouliquen_froude(
                h, theta=theta, theta1=THETA1, theta2=THETA2, L=L_OVER_D * d, beta=BETA)),
            "steady (1e-3 over last 20%)": steady.is_steady(t, umax, 0.2 * t[-1], 1e-3),
            "endTime [s]": t[-1],
        })
    table = pd.DataFrame(rows).sort_values("h/hstop", ignore_index=True)
    table.to_csv(out / "flow_rule.csv", index=False)
    write_outputs(out, table, time.time() - start)
    print(table.to_string(index=False))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
