"""Validation of the confined heap flow (SSH) against the semi-analytic local-μ(I) solution.

Usage: ``python -m granular_validation.ssh <case> [--time T] [--tolerance TOL] [--hc-tolerance TOL]``

Reads the case's ``system/caseSettings`` (θ, H, W, muW and the rheology), the
``profile`` sets of the latest (or given) time and the granular diagnostics,
and compares:

- u(y), y the depth below the free surface, with the semi-analytic profile
  (μ(I(y)) = tanθ − μw y/W, integrated up from hc; relative L2 over the granular
  column; doc/theory.md §4.3);
- the flowing depth, measured by :func:`flowing_depth`, with
  hc = W (tanθ − μs)/μw (Taberlet et al. PRL 2003; Jop et al. JFM 2005).

Writes ``<case>/validation/profile.png`` (u(y) in linear and log scales),
``report.md``, ``errors.csv`` and ``checks.csv``. It exits 1 when the L2 error of u or
the relative error of hc exceeds its tolerance (:data:`U_L2_TOLERANCE`,
:data:`HC_TOLERANCE`, or ``--tolerance`` / ``--hc-tolerance``). With ``--3d`` (the
SSH3D cross-section, which has no analytic solution) it checks that the run is steady.
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt
import pandas as pd

from . import analytic, compare, foamio, report, steady
from .caseinfo import friction_law, read_case_settings

#: Largest relative L2 error of u(y) and of hc against the semi-analytic solution that
#: the tutorial's Allrun accepts (the flowing-depth study over 3 widths and 4 angles stays
#: within a third of both)
U_L2_TOLERANCE = 1e-2
HC_TOLERANCE = 0.03

#: Velocities between these fractions of the surface velocity define the toe of the
#: flowing layer from which hc is extrapolated (see :func:`flowing_depth`)
HC_WINDOW = (0.01, 0.1)

#: What the log-scale plot and the report say about the static zone
NO_CREEP_NOTE = ("Below hc a local rheology gives a static zone (here only the regularisation's "
                 "creep); the exponential creep tail measured in heaps (Richard et al. PRL 2008) "
                 "needs a nonlocal rheology.")


@dataclass(frozen=True)
class HeapParameters:
    """What the semi-analytic solution needs, from a case's caseSettings."""

    theta: float
    H: float
    W: float
    muW: float
    d: float
    rho_s: float
    phi: float
    g: float
    rho_ambient: float
    law: analytic.FrictionLaw

    @classmethod
    def from_settings(cls, settings: dict[str, float | str]) -> HeapParameters:
        return cls(theta=math.radians(float(settings["theta"])), H=float(settings["H"]),
                   W=float(settings["W"]), muW=float(settings["muW"]), d=float(settings["d"]),
                   rho_s=float(settings["rhoS"]), phi=float(settings["phi"]),
                   g=float(settings["g0"]), rho_ambient=float(settings.get("rhoAir", 0.0)),
                   law=friction_law(settings))

    @property
    def hc(self) -> float:
        """hc = W (tanθ − μs)/μw."""
        return analytic.ssh_flowing_depth(self.W, self.theta, self.law.mu_static, self.muW)

    def velocity(self, depth: npt.ArrayLike) -> np.ndarray:
        """Semi-analytic u at the given depths below the surface."""
        return np.asarray(analytic.ssh_velocity_profile(
            depth, W=self.W, theta=self.theta, muw=self.muW, law=self.law, d=self.d,
            rho_s=self.rho_s, phi=self.phi, g=self.g, rho_ambient=self.rho_ambient),
            dtype=float)


def flowing_depth(depth: npt.ArrayLike, u: npt.ArrayLike,
                  window: tuple[float, float] = HC_WINDOW) -> float:
    """Depth where the flowing layer ends, from a velocity profile.

    Near hc the local μ(I) law is linear in I and the pressure nearly constant, so the
    shear rate vanishes linearly and ``u ≈ C (hc − y)²``: sqrt(u) is fitted by a straight
    line over the samples with ``window[0] < u/u_surface < window[1]`` and extrapolated to
    zero. On the semi-analytic profile sampled at 40 or 80 points this recovers hc within
    0.3 %.  Raises ValueError with fewer than 2 samples in the window.
    """
    y, v = np.asarray(depth, dtype=float), np.asarray(u, dtype=float)
    if not (np.isfinite(y).all() and np.isfinite(v).all()):
        raise ValueError("the profile contains NaN or inf")
    u_surface = float(v[np.argmin(y)])
    if u_surface <= 0:
        raise ValueError(f"surface velocity {u_surface} <= 0: no flowing layer")
    toe = (v > window[0] * u_surface) & (v < window[1] * u_surface)
    if toe.sum() < 2:
        raise ValueError(f"only {int(toe.sum())} samples with {window[0]:g} < u/u(0) < "
                         f"{window[1]:g}: the flowing layer is not resolved")
    slope, intercept = np.polyfit(y[toe], np.sqrt(v[toe]), 1)
    if slope >= 0:
        raise ValueError("sqrt(u) does not decrease with depth at the toe of the layer")
    return float(-intercept / slope)


@dataclass(frozen=True)
class HeapResult:
    """A run against the semi-analytic solution."""

    time: float
    nz: int
    hc_formula: float
    hc_simulated: float
    hc_error: float
    u_l2: float
    u_max: float
    u_surface: float
    u_surface_exact: float
    static_zone_max_u: float
    steady: bool


def evaluate(case: str | Path, time: str | None = None) -> tuple[HeapResult, pd.DataFrame]:
    """Compare the profile of ``case`` at ``time`` (latest by default) with the solution."""
    case = Path(case)
    settings = read_case_settings(case)
    prm = HeapParameters.from_settings(settings)
    hc = prm.hc
    if hc >= prm.H:
        raise foamio.FoamOutputError(f"{case}: hc = {hc:.4g} m >= H = {prm.H:.4g} m, "
                                     "no static zone: make H deeper")
    profile = foamio.read_sets(case, "profile", time=time)
    t_used = time if time is not None else foamio.latest_time(case / "postProcessing" / "profile")

    z = profile["z"].to_numpy()
    grains = z < prm.H
    if grains.sum() < 4:
        raise foamio.FoamOutputError(f"{case}: fewer than 4 samples inside the granular layer")
    y = prm.H - z[grains]
    u = profile["U_0"].to_numpy()[grains]
    u_ex = prm.velocity(y)
    hc_sim = flowing_depth(y, u)

    history = foamio.read_time_series(case, "granularDiagnostics", "granularDiagnostics.dat")
    t_hist, u_hist = history["Time"].to_numpy(), history["maxMagU"].to_numpy()
    window = 0.1 * float(t_hist[-1])

    result = HeapResult(
        time=float(t_used), nz=int(settings["nz"]), hc_formula=hc, hc_simulated=hc_sim,
        hc_error=hc_sim / hc - 1.0,
        u_l2=compare.relative_l2(u, u_ex), u_max=compare.max_relative_error(u, u_ex),
        u_surface=float(u[np.argmin(y)]), u_surface_exact=float(u_ex[np.argmin(y)]),
        static_zone_max_u=float(np.abs(u[y > hc]).max()) if (y > hc).any() else 0.0,
        steady=steady.is_steady(t_hist, u_hist, window, 1e-4),
    )
    return result, pd.DataFrame({"y": y, "u": u, "u_exact": u_ex})


def write_outputs(case: Path, result: HeapResult, table: pd.DataFrame,
                  checks: Sequence[report.Check] = ()) -> Path:
    """Plot, csv and markdown report in ``<case>/validation``."""
    from . import plots  # matplotlib only when plotting

    prm = HeapParameters.from_settings(read_case_settings(case))
    out = case / "validation"
    out.mkdir(exist_ok=True)
    y_fine = np.linspace(0.0, prm.H, 400)
    png = plots.plot_heap_profile(
        table["y"].to_numpy(), table["u"].to_numpy(), (y_fine, prm.velocity(y_fine)),
        result.hc_formula, out / "profile.png", hc_simulated=result.hc_simulated,
        title=(f"Confined heap flow, θ = {math.degrees(prm.theta):g}°, W = {prm.W * 1e3:g} mm, "
               f"μw = {prm.muW:.3g}, nz = {result.nz}, t = {result.time:g} s"),
        note=NO_CREEP_NOTE)
    errors = pd.DataFrame([{
        "nz": result.nz, "time [s]": result.time, "L2(u)": result.u_l2, "max(u)": result.u_max,
        "hc formula [m]": result.hc_formula, "hc simulated [m]": result.hc_simulated,
        "hc error": result.hc_error, "u(0) [m/s]": result.u_surface,
        "u(0) exact [m/s]": result.u_surface_exact,
        "max u below hc [m/s]": result.static_zone_max_u, "steady (1e-4)": result.steady,
    }])
    errors.to_csv(out / "errors.csv", index=False)
    report.write_markdown_report(
        out / "report.md", "Confined heap flow (SSH), quasi-2D",
        tables=[("Against the semi-analytic solution (Taberlet et al. 2003; Jop et al. 2005)",
                 errors), ("Acceptance", report.checks_table(checks))],
        figures=[("u against depth, linear and log", png.name)],
        notes=["hc simulated: sqrt(u) extrapolated to zero over the samples with "
               f"{HC_WINDOW[0]:g} < u/u(0) < {HC_WINDOW[1]:g} (flowing_depth).",
               "The grain pressure in the solution includes the air's buoyancy: "
               "(phi rhoS - rhoAir) g cos(theta) y.", NO_CREEP_NOTE],
    )
    return png


@dataclass(frozen=True)
class Heap3DResult:
    """A 3D cross-section run (coulombWallFriction walls) against the quasi-2D solution."""

    time: float
    ny: int
    nz: int
    hc_formula: float
    hc_centre: float
    hc_mean: float
    u_surface_centre: float
    u_surface_wall: float
    u_surface_quasi2d: float
    centre_l2: float
    mean_l2: float
    steady: bool


def width_averaged_velocity(case: Path, time: str, nx: int, ny: int, nz: int) -> np.ndarray:
    """u(z) of the granular block averaged across the width and along the slope.

    Reads the internal U of the blockMesh of the SSH3D tutorial, whose grain block comes
    first with x fastest, then y, then z; returns nz values, bottom first.
    """
    U = foamio.read_internal_field(case / time / "U")
    n = nx * ny * nz
    if U.ndim != 2 or U.shape[0] < n:
        raise foamio.FoamOutputError(f"{case / time / 'U'}: {U.shape[0]} cells, expected at "
                                     f"least nx ny nz = {n}")
    return U[:n, 0].reshape(nz, ny, nx).mean(axis=(1, 2))


def evaluate_3d(case: str | Path, time: str | None = None) -> tuple[Heap3DResult, dict[str, pd.DataFrame]]:
    """The 3D cross-section: hc at the centre and of the width average, surface velocities."""
    case = Path(case)
    settings = read_case_settings(case)
    prm = HeapParameters.from_settings(settings)
    nx, ny, nz = (int(settings[k]) for k in ("nx", "ny", "nz"))
    sets = foamio.read_all_sets(case, "profile", time=time)
    t_used = time if time is not None else foamio.latest_time(case / "postProcessing" / "profile")

    def column(name: str) -> tuple[np.ndarray, np.ndarray]:
        frame = sets[name]
        z = frame["z"].to_numpy()
        grains = z < prm.H
        return prm.H - z[grains], frame["U_0"].to_numpy()[grains]

    y_c, u_c = column("depth")
    y_w, u_w = column("wallDepth")
    width = sets["width"]
    z_mean = prm.H * (np.arange(nz) + 0.5) / nz
    y_m, u_m = prm.H - z_mean, width_averaged_velocity(case, str(t_used), nx, ny, nz)
    u_c_ex, u_m_ex = prm.velocity(y_c), prm.velocity(y_m)

    history = foamio.read_time_series(case, "granularDiagnostics", "granularDiagnostics.dat")
    t_hist, ke = history["Time"].to_numpy(), history["kineticEnergy"].to_numpy()
    result = Heap3DResult(
        time=float(t_used), ny=ny, nz=nz, hc_formula=prm.hc,
        hc_centre=flowing_depth(y_c, u_c), hc_mean=flowing_depth(y_m, u_m),
        u_surface_centre=float(u_c[np.argmin(y_c)]), u_surface_wall=float(u_w[np.argmin(y_w)]),
        u_surface_quasi2d=float(prm.velocity(np.array([y_c.min()]))[0]),
        centre_l2=compare.relative_l2(u_c, u_c_ex), mean_l2=compare.relative_l2(u_m, u_m_ex),
        steady=steady.is_steady(t_hist, ke, 0.1 * float(t_hist[-1]), 1e-3),
    )
    tables = {
        "centre": pd.DataFrame({"y": y_c, "u": u_c, "u_quasi2d": u_c_ex}),
        "wall": pd.DataFrame({"y": y_w, "u": u_w}),
        "mean": pd.DataFrame({"y": y_m, "u": u_m, "u_quasi2d": u_m_ex}),
        "width": pd.DataFrame({"y_across": width["y"].to_numpy(),
                               "u_surface": width["U_0"].to_numpy()}),
    }
    return result, tables


def write_outputs_3d(case: Path, result: Heap3DResult, tables: dict[str, pd.DataFrame],
                     checks: Sequence[report.Check] = ()) -> Path:
    """Plot (depth profiles, surface velocity across the width), csv and report."""
    from . import plots

    prm = HeapParameters.from_settings(read_case_settings(case))
    out = case / "validation"
    out.mkdir(exist_ok=True)
    y_fine = np.linspace(0.0, prm.H, 400)
    png = plots.plot_heap_3d(
        {"centre": (tables["centre"]["y"], tables["centre"]["u"]),
         "next to a wall": (tables["wall"]["y"], tables["wall"]["u"]),
         "width average": (tables["mean"]["y"], tables["mean"]["u"])},
        (y_fine, prm.velocity(y_fine)), result.hc_formula,
        (tables["width"]["y_across"], tables["width"]["u_surface"]), prm.W,
        out / "profile3d.png",
        title=(f"Confined heap flow in 3D, θ = {math.degrees(prm.theta):g}°, W = "
               f"{prm.W * 1e3:g} mm, μw = {prm.muW:.3g}, {result.ny} × {result.nz} cells, "
               f"t = {result.time:g} s"))
    errors = pd.DataFrame([{
        "time [s]": result.time, "ny": result.ny, "nz": result.nz,
        "hc quasi-2D formula [m]": result.hc_formula, "hc centre [m]": result.hc_centre,
        "hc width average [m]": result.hc_mean,
        "hc centre / formula - 1": result.hc_centre / result.hc_formula - 1,
        "hc width average / formula - 1": result.hc_mean / result.hc_formula - 1,
        "u surface centre [m/s]": result.u_surface_centre,
        "u surface wall cell [m/s]": result.u_surface_wall,
        "u surface quasi-2D [m/s]": result.u_surface_quasi2d,
        "L2 centre vs quasi-2D": result.centre_l2, "L2 width average vs quasi-2D": result.mean_l2,
        "steady (KE, 1e-3)": result.steady,
    }])
    errors.to_csv(out / "errors3d.csv", index=False)
    report.write_markdown_report(
        out / "report.md", "Confined heap flow (SSH), 3D cross-section with Coulomb walls",
        tables=[("Against the quasi-2D solution", errors),
                ("Acceptance", report.checks_table(checks))],
        figures=[("Depth profiles and surface velocity across the width", png.name)],
        notes=["The quasi-2D model averages the wall friction over the width; in 3D the wall "
               "cells stick where the stress needed is below muW p, and the centre feels the "
               "walls only through the grains: the centre flows deeper and faster than the "
               "width average.", NO_CREEP_NOTE])
    return png


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("case", type=Path)
    parser.add_argument("--time", default=None)
    parser.add_argument("--tolerance", type=float, default=U_L2_TOLERANCE,
                        help=f"largest relative L2 error of u (default {U_L2_TOLERANCE:g})")
    parser.add_argument("--hc-tolerance", type=float, default=HC_TOLERANCE,
                        help=f"largest relative error of hc (default {HC_TOLERANCE:g})")
    parser.add_argument("--no-plot", action="store_true")
    parser.add_argument("--3d", dest="three_d", action="store_true",
                        help="a 3D cross-section (SSH3D): compare with the quasi-2D solution")
    args = parser.parse_args(argv)
    if args.three_d:
        result3, tables = evaluate_3d(args.case, args.time)
        checks = [report.Check("steady: kinetic energy within 1e-3 of its last value over "
                               "the last 10 % of the run", result3.steady)]
        if not args.no_plot:
            print(f"plot: {write_outputs_3d(args.case, result3, tables, checks)}")
        print(f"t {result3.time:g} s: hc {result3.hc_centre * 1e3:.3f} mm at the centre, "
              f"{result3.hc_mean * 1e3:.3f} mm width-averaged, quasi-2D formula "
              f"{result3.hc_formula * 1e3:.3f} mm; surface velocity {result3.u_surface_centre:.4f} "
              f"m/s at the centre, {result3.u_surface_wall:.4f} at the wall cell, quasi-2D "
              f"{result3.u_surface_quasi2d:.4f}; {'steady' if result3.steady else 'NOT steady'}")
        return report.conclude(checks, args.case / "validation")
    if str(read_case_settings(args.case).get("rheology", "localMuI")) == "nonlocalFluidity":
        return _main_nonlocal(args.case, args.time)
    result, table = evaluate(args.case, args.time)
    checks = [report.Check("relative L2 error of u against the semi-analytic solution",
                           result.u_l2, args.tolerance),
              report.Check("relative error of hc against W (tanθ − μs)/μw", result.hc_error,
                           args.hc_tolerance)]
    if not args.no_plot:
        print(f"plot: {write_outputs(args.case, result, table, checks)}")
    print(f"nz {result.nz}, t {result.time:g} s: relative L2 error of u {result.u_l2:.3e}, "
          f"max {result.u_max:.3e}; hc {result.hc_simulated * 1e3:.4f} mm simulated, "
          f"{result.hc_formula * 1e3:.4f} mm formula ({result.hc_error:+.2%}); "
          f"u(0) {result.u_surface:.5f} m/s (exact {result.u_surface_exact:.5f}); "
          f"max u below hc {result.static_zone_max_u:.2e} m/s; "
          f"{'steady' if result.steady else 'NOT steady'}")
    return report.conclude(checks, args.case / "validation")


def _main_nonlocal(case: Path, time: str | None) -> int:
    """The nonlocal fluidity's heap flow: no semi-analytic profile, but the tail below hc,
    whose fluidity is an Airy function of length l = (A^2 d^2 W/muW)^(1/3) (doc/theory.md
    §2.6): the fitted length within creep.TAIL_TOLERANCE of l."""
    from . import creep

    tail = creep.fit_tail(case, time)
    checks = [report.Check("relative error of the tail length against (A²d²W/μw)^(1/3)",
                           tail.error, creep.TAIL_TOLERANCE),
              report.Check("steady: the tail length within 1e-3 of the previous write's",
                           bool(abs(tail.change_last_write) <= 1e-3))]
    print(f"nonlocal fluidity, nz {tail.nz}: tail length {tail.l_over_d:.4f} d fitted "
          f"(origin where mu = mus, {tail.y0_over_d:.3f} d; hc {tail.hc_over_d:.3f} d), "
          f"{tail.l_formula_over_d:.4f} d formula ({tail.error:+.2%}); free origin "
          f"{tail.l_free_over_d:.4f} d ({tail.error_free:+.2%}); change since the previous "
          f"write {tail.change_last_write:+.1e}")
    return report.conclude(checks, Path(case) / "validation")


if __name__ == "__main__":
    sys.exit(main())
