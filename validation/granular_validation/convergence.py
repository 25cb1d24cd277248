"""Mesh convergence of the inclined plane: ``python -m granular_validation.convergence OUT [NZ ...]``."""

from __future__ import annotations

import sys
import time
from pathlib import Path

import pandas as pd

from . import compare, inclined_plane
from .study import Variant, run_variants

TUTORIAL = Path(__file__).resolve().parents[2] / "tutorials" / "granularInterFoam" / "inclinedPlane"

# Gerris' bagnold test (design.md §1.2): no air phase, its own parameters
GERRIS = ([8, 16, 32, 64], [3.6e-2, 1.2e-2, 3.3e-3, 8.7e-4])


def main(argv: list[str]) -> int:
    out = Path(argv[0])
    nzs = [int(n) for n in argv[1:]] or [8, 16, 32, 64, 128]
    variants = [Variant(f"nz{nz}", {"nz": str(nz), "nzAir": str(max(nz // 4, 2))}) for nz in nzs]
    start = time.time()
    cases = run_variants(TUTORIAL, out, variants)
    rows = []
    for nz, case in zip(nzs, cases):
        result, _ = inclined_plane.evaluate(case)
        rows.append({"nz": nz, "L2(u)": result.u_l2, "max(u)": result.u_max,
                     "L2(p)": result.p_l2, "L2(I)": result.I_l2, "u(h)": result.u_surface})
    table = pd.DataFrame(rows)
    order = compare.observed_order(table["nz"], table["L2(u)"])
    table.to_csv(out / "convergence.csv", index=False)

    from . import plots, report
    png = plots.plot_convergence(table["nz"].to_numpy(), table["L2(u)"].to_numpy(),
                                 out / "convergence.png",
                                 extra_series={"Gerris bagnold (no air)": GERRIS},
                                 title="Inclined plane: relative L2 error of u(z)")
    report.write_markdown_report(
        out / "convergence.md", "Inclined plane: mesh convergence",
        tables=[("Errors against the Bagnold solution", table)],
        figures=[("Relative L2 error of u(z) against nz", png.name)],
        notes=[f"Observed order (least squares): {order.fitted:.2f}; pairwise: "
               + ", ".join(f"{o:.2f}" for o in order.pairwise),
               f"Wall time of the study: {time.time() - start:.0f} s on 2 cores."])
    print(table.to_string(index=False))
    print(f"observed order {order.fitted:.2f} (pairwise {', '.join(f'{o:.2f}' for o in order.pairwise)})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
