"""Flowing depth of the confined heap flow against W and θ: ``granular-validate study heap OUT``.

Runs the quasi-2D SSH tutorial over channel widths and heap angles with PyFoam
on both cores (each run: total depth H = 1.6 hc, nz = 64, so about 40 cells
across the flowing layer), measures the flowing depth of each steady profile
(:func:`granular_validation.cases.ssh.flowing_depth`) and the L2 error of u against the
semi-analytic solution, and draws hc/W against (tanθ − μs)/μw, the law of Taberlet
et al. (PRL 2003) and Jop et al. (JFM 2005).
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import pandas as pd

from ..cases.ssh import evaluate
from ..core import paths
from ..core.caseinfo import friction_law, read_case_settings
from ..core.run import Variant, run_variants
from ..physics.heap import ssh_flowing_depth

TUTORIAL = paths.TUTORIALS_DIR / "SSH"

#: Channel widths in grain diameters and heap angles [deg] of the study
WIDTHS_D = (50.0, 100.0, 200.0)
THETAS = (23.0, 25.0, 27.0, 29.0)

#: Simulated time of every run [s]: the toe of the flowing layer settles slowly
END_TIME = 150.0


def variant(theta_deg: float, W: float, settings: dict[str, float | str]) -> Variant:
    """Settings of one run: H = 1.6 hc, nz = 64 (so ≈ 40 cells in the flowing layer), the
    periodic length L = H as in the tutorial."""
    hc = ssh_flowing_depth(W, math.radians(theta_deg),
                           friction_law(settings).mu_static, float(settings["muW"]))
    d = float(settings["d"])
    return Variant(f"theta{theta_deg:g}_W{W / d:g}d",
                   {"theta": f"{theta_deg:g}", "W": f"{W:.8g}", "H": f"{1.6 * hc:.8g}",
                    "L": f"{1.6 * hc:.8g}", "nz": "64", "nzAir": "8", "endTime": f"{END_TIME:g}",
                    "writeInterval": f"{END_TIME:g}"})


def write_outputs(out: Path, table: pd.DataFrame, wall_time: float | None = None) -> Path:
    """Figure and markdown report of a study table (as written to flowing_depth.csv)."""
    from ..plots import figures
    from ..core import report

    ok = table["steady (1e-4)"].astype(bool)
    formula = table["(tan θ - μs)/μw"].to_numpy(dtype=float)
    simulated = table["hc/W simulated"].to_numpy(dtype=float)
    # hc/W = k (tanθ − μs)/μw, least squares through the origin, steady runs only
    x, y = formula[ok.to_numpy()], simulated[ok.to_numpy()]
    slope = float(x @ y / (x @ x)) if x.size else None
    png = figures.plot_flowing_depth_law(
        formula, simulated, [f"W = {w:g} d" for w in table["W/d"]], out / "flowing_depth.png",
        title="Confined heap flow (quasi-2D): flowing depth", steady=ok.to_numpy(),
        fitted_slope=slope)
    failed = table.loc[~ok]
    notes = [f"{int(ok.sum())} of {len(table)} runs steady (drawn filled, fitted); "
             "not steady (drawn hollow, not fitted): "
             + (", ".join(f"θ = {r['theta [deg]']:g}°, W = {r['W/d']:g} d"
                          for _, r in failed.iterrows()) or "none")
             + ". A run that is not steady blew up after reaching the steady state (the "
             "grain-pressure mode of the SSH tutorial's README).",
             "hc simulated: sqrt(u) extrapolated to zero at the toe of the steady profile "
             "(ssh.flowing_depth); on the semi-analytic profile itself this estimator is "
             "within 0.3 %.",
             "μw = μs (chosen, not from a measurement), glass beads of Jop et al. (2006).",
             (f"Least squares hc/W = k (tanθ − μs)/μw over the steady runs: k = {slope:.4f}."
              if slope is not None else "No run is steady: nothing fitted.")]
    if wall_time is not None:
        notes.append(f"Wall time of the study: {wall_time:.0f} s on 2 cores.")
    report.write_markdown_report(
        out / "flowing_depth.md", "Confined heap flow: flowing depth against W and θ",
        tables=[("Simulated against hc = W (tanθ − μs)/μw", table)],
        figures=[("hc/W against (tanθ − μs)/μw", png.name)], notes=notes)
    return png


def main(argv: list[str]) -> int:
    if argv and argv[0] == "--replot":
        out = Path(argv[1])
        write_outputs(out, pd.read_csv(out / "flowing_depth.csv"))
        return 0
    out = Path(argv[0])
    base = read_case_settings(TUTORIAL)
    d = float(base["d"])
    variants = [variant(t, w * d, base) for w in WIDTHS_D for t in THETAS]
    start = time.time()
    cases = run_variants(TUTORIAL, out, variants)
    rows = []
    for case in cases:
        s = read_case_settings(case)
        result, _ = evaluate(case)
        W = float(s["W"])
        rows.append({
            "theta [deg]": float(s["theta"]), "W/d": W / d, "W [mm]": W * 1e3,
            "(tan θ - μs)/μw": result.hc_formula / W,
            "hc/W simulated": result.hc_simulated / W,
            "hc formula [mm]": result.hc_formula * 1e3,
            "hc simulated [mm]": result.hc_simulated * 1e3,
            "hc error": result.hc_error, "L2(u)": result.u_l2,
            "u(0) [m/s]": result.u_surface, "steady (1e-4)": result.steady,
        })
    table = pd.DataFrame(rows)
    table.to_csv(out / "flowing_depth.csv", index=False)
    write_outputs(out, table, time.time() - start)
    print(table.to_string(index=False))
    return 0
