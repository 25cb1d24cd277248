"""Mesh convergence of the inclined plane: ``granular-validate study convergence OUT [NZ ...]``
(``--replot OUT`` redraws the figure and report of an earlier study)."""

from __future__ import annotations

import time
from pathlib import Path

import pandas as pd

from ..cases import inclined_plane
from ..core import compare, foamio, paths, steady
from ..core.run import Variant, run_variants

TUTORIAL = paths.TUTORIALS_DIR / "inclinedPlane"

# Gerris' bagnold test: no air phase, its own parameters
GERRIS = ([8, 16, 32, 64], [3.6e-2, 1.2e-2, 3.3e-3, 8.7e-4])


#: A run counts as steady when max|U| stays within STEADY_TOL of its last value over the
#: last STEADY_WINDOW of its time (the criterion of the flow-rule study)
STEADY_TOL, STEADY_WINDOW = 1e-3, 0.2
STEADY = f"steady ({STEADY_TOL:g} over last {STEADY_WINDOW:.0%})"


def write_outputs(out: Path, table: pd.DataFrame, wall_time: float | None = None) -> Path:
    """Figure and markdown report of a convergence table (as written to convergence.csv):
    the observed order is fitted to the steady runs only."""
    from ..plots import figures
    from ..core import report

    ok = table[STEADY].astype(bool).to_numpy()
    nz, l2 = table["nz"].to_numpy(), table["L2(u)"].to_numpy()
    order = compare.observed_order(nz[ok], l2[ok]) if ok.sum() >= 2 else None
    png = figures.plot_convergence(nz, l2, out / "convergence.png",
                                   extra_series={"Gerris bagnold (no air)": GERRIS},
                                   title="Inclined plane: relative L2 error of u(z)",
                                   steady=ok, fit=None if order is None
                                   else (order.fitted, order.constant))
    if order is None:
        notes = [f"Fewer than two of the {len(table)} runs are steady: no order fitted."]
    else:
        notes = [f"Observed order (least squares over the {int(ok.sum())} steady runs): "
                 f"{order.fitted:.2f}; pairwise: " + ", ".join(f"{o:.2f}" for o in order.pairwise)]
    if not ok.all():
        notes.append("Not steady, not fitted (drawn hollow): nz = "
                     + ", ".join(str(n) for n in nz[~ok]) + ".")
    if wall_time is not None:
        notes.append(f"Wall time of the study: {wall_time:.0f} s on 2 cores.")
    report.write_markdown_report(
        out / "convergence.md", "Inclined plane: mesh convergence",
        tables=[("Errors against the Bagnold solution", table)],
        figures=[("Relative L2 error of u(z) against nz", png.name)], notes=notes)
    if order is not None:
        print(f"observed order {order.fitted:.2f} over the steady runs (pairwise "
              f"{', '.join(f'{o:.2f}' for o in order.pairwise)})")
    return png


def main(argv: list[str]) -> int:
    if argv and argv[0] == "--replot":
        out = Path(argv[1])
        write_outputs(out, pd.read_csv(out / "convergence.csv"))
        return 0
    out = Path(argv[0])
    nzs = [int(n) for n in argv[1:]] or [8, 16, 32, 64, 128]
    variants = [Variant(f"nz{nz}", {"nz": str(nz), "nzAir": str(max(nz // 4, 2))}) for nz in nzs]
    start = time.time()
    cases = run_variants(TUTORIAL, out, variants)
    rows = []
    for nz, case in zip(nzs, cases):
        result, _ = inclined_plane.evaluate(case)
        history = foamio.read_time_series(case, "granularDiagnostics", "granularDiagnostics.dat")
        t, umax = history["Time"].to_numpy(), history["maxMagU"].to_numpy()
        rows.append({"nz": nz, "L2(u)": result.u_l2, "max(u)": result.u_max,
                     "L2(p)": result.p_l2, "L2(I)": result.I_l2, "u(h)": result.u_surface,
                     STEADY: steady.is_steady(t, umax, STEADY_WINDOW * t[-1], STEADY_TOL)})
    table = pd.DataFrame(rows)
    table.to_csv(out / "convergence.csv", index=False)
    write_outputs(out, table, time.time() - start)
    print(table.to_string(index=False))
    return 0
