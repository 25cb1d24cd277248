"""Where chute flows become steady: ``granular-validate study chute OUT``.

Runs the holyoakeChute38 tutorial over chute angles θ (34° to 42°) and inflow mass
fluxes q with PyFoam on both cores (mesh 60 × 8 × (8 + 8) over the tutorial's 3 m ×
0.2 m chute, an air gap as deep as the inflow, 5 s of which the last 2 s are
time-averaged), and classifies each flow over x/L = 0.6 to 0.9 by its mean effective friction μ_stress (base + walls, see
:mod:`granular_validation.cases.chute`) against tanθ:

- *steady within the chute*: |tanθ − μ_stress| < :data:`STEADY_MU` (the mean
  flow's acceleration g cosθ (tanθ − μ) is below 0.02 g cosθ) and the centreline
  surface velocity changes by less than :data:`STEADY_SURFACE` over the reach;
- *developing*: the mean flow is balanced but the surface still accelerates (the
  velocity profile is still shearing up from the no-slip base);
- *accelerating*: tanθ − μ_stress above STEADY_MU; *decelerating*: below −STEADY_MU.

The walls' share μ_walls ≈ μw h/W and the base's μ_base are reported for each run:
with μ2 = 0.68 < tanθ from 34.2° on, the base alone cannot hold a flow, and a steady
flow needs the walls' μw h/W to make up tanθ − μ_base (Holyoake & McElwaine 2012).
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np
import pandas as pd

from ..cases.chute import evaluate
from ..core import paths
from ..core.caseinfo import read_case_settings
from ..core.run import Variant, run_variants

TUTORIAL = paths.TUTORIALS_DIR / "holyoakeChute38"

#: Chute angles [deg] and inflow mass fluxes [kg/s] of the study
THETAS = (34.0, 36.0, 38.0, 40.0, 42.0)
FLUXES = (8.9, 17.8, 35.6)

#: |tanθ − μ_stress| below which the mean flow counts as steady within the chute
STEADY_MU = 0.02

#: Relative change of the surface velocity over the reach below which it is steady
STEADY_SURFACE = 0.02

#: The part of the chute (x/L) over which the regime is judged
REACH = (0.6, 0.9)

END_TIME = 5.0
AVERAGE_START = 3.0


def variant(theta_deg: float, q: float) -> Variant:
    h_in = float(read_case_settings(TUTORIAL)["hIn"])
    return Variant(f"theta{theta_deg:g}_q{q:g}",
                   {"theta": f"{theta_deg:g}", "q": f"{q:g}", "nx": "60", "ny": "8",
                    "nzIn": "8", "nzAir": "8", "hAir": repr(h_in),
                    "endTime": f"{END_TIME:g}", "averageStart": f"{AVERAGE_START:g}",
                    "writeInterval": "1"})


def regime(excess: float, surface_change: float) -> str:
    """The regime of a flow whose tanθ − μ_stress is ``excess`` and whose surface
    velocity changes by the fraction ``surface_change`` over the reach."""
    if abs(excess) < STEADY_MU:
        return "steady" if abs(surface_change) < STEADY_SURFACE else "developing"
    return "accelerating" if excess > 0 else "decelerating"


def summarise(case: Path) -> tuple[dict[str, float | str | bool], pd.DataFrame]:
    """One row of the study table and the case's profiles along the chute."""
    s = read_case_settings(case)
    result, tables = evaluate(case)
    along = tables["along"]
    L = float(s["L"])
    x = along["x"].to_numpy()
    reach = (x > REACH[0] * L) & (x < REACH[1] * L)
    tan = math.tan(math.radians(float(s["theta"])))
    mu = float(along["mu_stress"][reach].mean())
    u = along["u_surface_centre"].to_numpy()
    u_start, u_end = (float(np.interp(f * L, x, u)) for f in REACH)
    row: dict[str, float | str | bool] = {
        "theta [deg]": float(s["theta"]), "q [kg/s]": float(s["q"]), "tan θ": tan,
        "mu_base": float(along["mu_base"][reach].mean()),
        "mu_walls": float(along["mu_walls"][reach].mean()),
        "mu_stress": mu, "tan θ - mu_stress": tan - mu,
        "u_s change over the reach": u_end / u_start - 1,
        "regime": regime(tan - mu, u_end / u_start - 1),
        "u_s inlet [m/s]": float(u[0]), "u_s at 0.9 L [m/s]": u_end,
        "depth at 0.9 L [mm]": 1e3 * float(np.interp(0.9 * L, x, along["depth_centre"])),
        "outflow/inflow - 1": result.flux_imbalance,
        "mu_stress - mu_momentum (max, interior)": result.mu_max_difference,
    }
    return row, along


def write_outputs(out: Path, table: pd.DataFrame, profiles: dict[str, pd.DataFrame],
                  wall_time: float | None = None) -> Path:
    from ..plots import figures
    from ..core import report

    png = figures.plot_chute_study(table, profiles, STEADY_MU, out / "chute_study.png")
    notes = [f"Regime over x/L = {REACH[0]:g}–{REACH[1]:g}: steady when |tanθ − μ_stress| "
             f"< {STEADY_MU}, where μ_stress = (basal + wall shear)/basal normal force, "
             f"time-averaged over {AVERAGE_START:g}–{END_TIME:g} s, and the centreline "
             f"surface velocity changes by less than {STEADY_SURFACE:.0%} over the reach; "
             "developing when only the first holds (the surface accelerates faster than "
             "the mean flow while the profile shears up from the base).",
             "μ2 = 0.68 = tan 34.2°: above it the base alone cannot hold a steady flow; "
             "the walls add μ_walls ≈ μw h/W.",
             "Chute length, width, inflow depth, grain size and μw are the tutorial's "
             "choices (the published geometry could not be checked); mesh 60 × 8 × 16."]
    if wall_time is not None:
        notes.append(f"Wall time of the study: {wall_time:.0f} s on 2 cores.")
    report.write_markdown_report(
        out / "chute_study.md", "Chute flows over θ and q: steady or accelerating",
        tables=[(f"Effective friction over x/L = {REACH[0]:g}–{REACH[1]:g}", table)],
        figures=[("Surface velocity along the chute; friction against θ", png.name)],
        notes=notes)
    return png


def main(argv: list[str]) -> int:
    if argv and argv[0] == "--resummarise":
        # The cases of an earlier study, evaluated again (nothing is run)
        out = Path(argv[1])
        cases = [out / variant(t, q).name for q in FLUXES for t in THETAS]
        start = None
    else:
        out = Path(argv[0])
        variants = [variant(t, q) for q in FLUXES for t in THETAS]
        start = time.time()
        cases = run_variants(TUTORIAL, out, variants)
    rows, profiles = [], {}
    for case in cases:
        row, along = summarise(case)
        rows.append(row)
        profiles[case.name] = along
        along.to_csv(case / "along.csv", index=False)
    table = pd.DataFrame(rows)
    table.to_csv(out / "chute_study.csv", index=False)
    write_outputs(out, table, profiles, None if start is None else time.time() - start)
    print(table.to_string(index=False))
    return 0
