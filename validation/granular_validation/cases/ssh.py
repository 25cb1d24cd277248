"""The confined heap flow (the SSH and SSH3D tutorials) against the semi-analytic local-μ(I)
solution.

``granular-validate check ssh CASE [--time T] [--tolerance TOL] [--hc-tolerance TOL]
[--3d] [--no-plot]`` (the tutorials' ``runValidation ssh`` and ``runValidation ssh --3d``).

Reads the case's ``system/caseSettings`` (θ, H, W, muW and the rheology), the
``profile`` sets of the latest (or given) time and the granular diagnostics,
and compares (:class:`HeapFlow`):

- u(y), y the depth below the free surface, with the semi-analytic profile
  (μ(I(y)) = tanθ − μw y/W, integrated up from hc; relative L2 over the granular
  column; doc/theory.md §4.3);
- the flowing depth, measured by :func:`flowing_depth`, with
  hc = W (tanθ − μs)/μw (Taberlet et al. PRL 2003; Jop et al. JFM 2005).

Writes ``<case>/validation/profile.png`` (u(y) in linear and log scales),
``report.md``, ``errors.csv`` and ``checks.csv``. It exits 1 when the L2 error of u or
the relative error of hc exceeds its tolerance (:data:`U_L2_TOLERANCE`,
:data:`HC_TOLERANCE`, or ``--tolerance`` / ``--hc-tolerance``). With ``--3d`` (the
SSH3D cross-section, which has no analytic solution: :class:`HeapFlow3D`) it checks that
the run is steady. A heap flow of the nonlocal fluidity has no semi-analytic profile: its
fluidity's tail below hc is fitted by the Airy solution instead (:class:`NonlocalHeapTail`,
:func:`fit_tail`).
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt
import pandas as pd
from scipy.optimize import least_squares
from scipy.special import airy

from ..core import compare, foamio, report, steady
from ..core.caseinfo import friction_law, read_case_settings
from ..physics.friction import FrictionLaw
from ..physics.heap import ssh_flowing_depth, ssh_velocity_profile
from ..physics.ngf import ngf_airy_length
from .base import CaseValidation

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
    law: FrictionLaw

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
        return ssh_flowing_depth(self.W, self.theta, self.law.mu_static, self.muW)

    def velocity(self, depth: npt.ArrayLike) -> np.ndarray:
        """Semi-analytic u at the given depths below the surface."""
        return np.asarray(ssh_velocity_profile(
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


@dataclass(frozen=True)
class HeapRun:
    """A run of the heap flow: its settings, the profile at one time and the history of
    the granular diagnostics."""

    case: Path
    settings: dict[str, float | str]
    time: str
    profile: pd.DataFrame
    history: pd.DataFrame


def read_heap(case: str | Path, time: str | None = None) -> HeapRun:
    """A heap flow's settings, its ``profile`` sets at ``time`` (latest by default) and
    its granularDiagnostics (restarts joined)."""
    case = Path(case)
    settings = read_case_settings(case)
    prm = HeapParameters.from_settings(settings)
    if prm.hc >= prm.H:
        raise foamio.FoamOutputError(f"{case}: hc = {prm.hc:.4g} m >= H = {prm.H:.4g} m, "
                                     "no static zone: make H deeper")
    profile = foamio.read_sets(case, "profile", time=time)
    t_used = time if time is not None else foamio.latest_time(case / "postProcessing" / "profile")
    history = foamio.read_time_series(case, "granularDiagnostics", "granularDiagnostics.dat")
    return HeapRun(case, settings, t_used, profile, history)


def compare_with_solution(run: HeapRun) -> tuple[HeapResult, pd.DataFrame]:
    """The run's profile and flowing depth against the semi-analytic solution, and the
    profile beside the solution (y, u, u_exact)."""
    prm = HeapParameters.from_settings(run.settings)
    hc = prm.hc
    z = run.profile["z"].to_numpy()
    grains = z < prm.H
    if grains.sum() < 4:
        raise foamio.FoamOutputError(f"{run.case}: fewer than 4 samples inside the granular layer")
    y = prm.H - z[grains]
    u = run.profile["U_0"].to_numpy()[grains]
    u_ex = prm.velocity(y)
    hc_sim = flowing_depth(y, u)

    t_hist, u_hist = run.history["Time"].to_numpy(), run.history["maxMagU"].to_numpy()
    window = 0.1 * float(t_hist[-1])

    result = HeapResult(
        time=float(run.time), nz=int(run.settings["nz"]), hc_formula=hc, hc_simulated=hc_sim,
        hc_error=hc_sim / hc - 1.0,
        u_l2=compare.relative_l2(u, u_ex), u_max=compare.max_relative_error(u, u_ex),
        u_surface=float(u[np.argmin(y)]), u_surface_exact=float(u_ex[np.argmin(y)]),
        static_zone_max_u=float(np.abs(u[y > hc]).max()) if (y > hc).any() else 0.0,
        steady=steady.is_steady(t_hist, u_hist, window, 1e-4),
    )
    return result, pd.DataFrame({"y": y, "u": u, "u_exact": u_ex})


def evaluate(case: str | Path, time: str | None = None) -> tuple[HeapResult, pd.DataFrame]:
    """Compare the profile of ``case`` at ``time`` (latest by default) with the solution."""
    return compare_with_solution(read_heap(case, time))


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




@dataclass(frozen=True)
class Heap3DRun:
    """A run of the 3D cross-section: its settings, the profile sets at one time, the
    width-averaged velocity of its granular block and the granular diagnostics."""

    case: Path
    settings: dict[str, float | str]
    time: str
    sets: dict[str, pd.DataFrame]
    u_mean: np.ndarray
    history: pd.DataFrame


def read_heap_3d(case: str | Path, time: str | None = None) -> Heap3DRun:
    """An SSH3D run's settings, its ``profile`` sets at ``time`` (latest by default), the
    velocity of its granular block averaged across the width, and its diagnostics."""
    case = Path(case)
    settings = read_case_settings(case)
    nx, ny, nz = (int(settings[k]) for k in ("nx", "ny", "nz"))
    sets = foamio.read_all_sets(case, "profile", time=time)
    t_used = time if time is not None else foamio.latest_time(case / "postProcessing" / "profile")
    u_mean = width_averaged_velocity(case, str(t_used), nx, ny, nz)
    history = foamio.read_time_series(case, "granularDiagnostics", "granularDiagnostics.dat")
    return Heap3DRun(case, settings, t_used, sets, u_mean, history)


def compare_3d(run: Heap3DRun) -> tuple[Heap3DResult, dict[str, pd.DataFrame]]:
    """The 3D cross-section: hc at the centre and of the width average, surface velocities
    against the quasi-2D solution; the profiles as tables."""
    settings = run.settings
    prm = HeapParameters.from_settings(settings)
    ny, nz = (int(settings[k]) for k in ("ny", "nz"))
    sets = run.sets

    def column(name: str) -> tuple[np.ndarray, np.ndarray]:
        frame = sets[name]
        z = frame["z"].to_numpy()
        grains = z < prm.H
        return prm.H - z[grains], frame["U_0"].to_numpy()[grains]

    y_c, u_c = column("depth")
    y_w, u_w = column("wallDepth")
    width = sets["width"]
    z_mean = prm.H * (np.arange(nz) + 0.5) / nz
    y_m, u_m = prm.H - z_mean, run.u_mean
    u_c_ex, u_m_ex = prm.velocity(y_c), prm.velocity(y_m)

    t_hist, ke = run.history["Time"].to_numpy(), run.history["kineticEnergy"].to_numpy()
    result = Heap3DResult(
        time=float(run.time), ny=ny, nz=nz, hc_formula=prm.hc,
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


def evaluate_3d(case: str | Path, time: str | None = None) -> tuple[Heap3DResult, dict[str, pd.DataFrame]]:
    """The 3D cross-section of ``case`` at ``time`` (latest by default) against the
    quasi-2D solution."""
    return compare_3d(read_heap_3d(case, time))


# --------------------------------------------------------------------------------------
# The nonlocal fluidity's tail below hc (doc/theory.md §2.6)
# --------------------------------------------------------------------------------------

#: The fitted tail length within this fraction of (A^2 d^2 W/muW)^(1/3) (issue 14)
TAIL_TOLERANCE = 0.10

#: Tail fit: from y0 + TAIL_X_MIN l down to where u >= TAIL_SLIP_FACTOR uSlip and
#: g >= TAIL_FLOOR_FACTOR pGrain/etaMax
TAIL_X_MIN = 1.0
TAIL_SLIP_FACTOR = 10.0
TAIL_FLOOR_FACTOR = 20.0




def airy_tail(y: np.ndarray, y0: float, l: float, H: float) -> np.ndarray:
    """Shape of the linearised tail, ``Ai(x) - Ai(xb)/Bi(xb) Bi(x)``, x = (y - y0)/l,
    xb = (H - y0)/l: Airy's decaying solution with g = 0 at the bed y = H."""
    x, xb = (np.asarray(y, dtype=float) - y0) / l, (H - y0) / l
    ai, _, bi, _ = airy(x)
    aib, _, bib, _ = airy(xb)
    return ai - aib / bib * bi


def heap_profile(case: Path, time_name: str | None = None) -> pd.DataFrame:
    """Cell profile of the granular column of an SSH run, y the depth below the surface:
    y, fluidity g (zero for a localMuI run), u, muI, pGrain, the floor pGrain/etaMax."""
    s = read_case_settings(case)
    t = time_name or foamio.latest_time(case)
    alpha = foamio.read_internal_field(case / t / "alpha.grains")
    nz = int(float(s["nz"]))
    if alpha.size < nz or not (alpha[:nz] > 0.5).all():
        raise foamio.FoamOutputError(f"{case}: the first nz cells are not all granular")
    H = float(s["H"])
    z = (np.arange(nz) + 0.5) * H / nz
    p = foamio.read_internal_field(case / t / "pGrain")[:nz]
    fluidity = case / t / "fluidity"
    g = foamio.read_internal_field(fluidity)[:nz] if fluidity.is_file() else np.zeros(nz)
    u = foamio.read_internal_field(case / t / "U")[:nz, 0]
    mu = foamio.read_internal_field(case / t / "muI")[:nz]
    return pd.DataFrame({"y": H - z, "g": g, "u": u, "mu": mu, "p": p,
                         "floor": p / float(s["etaMax"])})


@dataclass(frozen=True)
class TailFit:
    """The tail of one NGF heap flow against the Airy length."""

    nz: int
    dx_over_d: float
    hc_over_d: float            # W (tan(theta) - mus)/muW
    l_formula_over_d: float     # (A^2 d^2 W/muW)^(1/3) / d
    y0_over_d: float            # where the measured mu crosses mus
    mu_slope_ratio: float       # measured -dmu/dy over muW/W
    l_over_d: float             # fitted, origin y0
    error: float                # l_fit/l - 1
    y0_free_over_d: float       # fitted with a free origin
    l_free_over_d: float
    error_free: float
    rms_ln_g: float
    n_fit: int
    y_min_over_d: float         # fit window
    y_max_over_d: float
    change_last_write: float    # relative change of l_fit since the previous write


def tail_fits(case: Path, time_name: str) -> dict[str, float]:
    """The numbers of the Airy fit of an NGF heap flow's fluidity at one time: the formula's
    hc and l, the origin y0 where the measured mu crosses mus, the fitted l (origin y0) and
    ln C, the fit with a free origin, the window and its cells (:func:`fit_tail`)."""
    s = read_case_settings(case)
    d, W, muW, H = (float(s[k]) for k in ("d", "W", "muW", "H"))
    mus = float(s["mus"])
    hc = ssh_flowing_depth(W, math.radians(float(s["theta"])), mus, muW)
    l = ngf_airy_length(A=float(s["A"]), d=d, W=W, mu_w=muW)
    prof = heap_profile(case, time_name)
    y, g, u, mu = (prof[k].to_numpy() for k in ("y", "g", "u", "mu"))
    sel = ((y >= hc + TAIL_X_MIN * l) & (u >= TAIL_SLIP_FACTOR * float(s["uSlip"]))
           & (g >= TAIL_FLOOR_FACTOR * prof["floor"].to_numpy()))
    if sel.sum() < 3:
        raise foamio.FoamOutputError(f"{case}: {int(sel.sum())} cells in the tail window: "
                                     "refine the mesh")
    # The origin: mu(y) = mus, a straight line through the measured friction in the window
    slope, intercept = (float(c) for c in np.polyfit(y[sel], mu[sel], 1))
    y0 = (mus - intercept) / slope
    ys, ln_g = y[sel], np.log(g[sel])

    def shape(y_: np.ndarray, y0_: float, l_: float) -> np.ndarray:
        return np.log(np.abs(airy_tail(y_, y0_, l_, H)))

    fixed = least_squares(lambda q: q[0] + shape(ys, y0, q[1]) - ln_g,
                          [float(ln_g.max()), l], x_scale=[1.0, l],
                          bounds=([-np.inf, 1e-2 * l], [np.inf, np.inf]))
    free = least_squares(lambda q: q[0] + shape(ys, q[1], q[2]) - ln_g,
                         [float(ln_g.max()), y0, l], x_scale=[1.0, l, l],
                         bounds=([-np.inf, -np.inf, 1e-2 * l], [np.inf, H, np.inf]))
    return {"d": d, "hc": hc, "l": l, "y0": y0, "slope_ratio": -slope * W / muW,
            "l_fit": float(fixed.x[1]), "lnC": float(fixed.x[0]),
            "rms": float(np.sqrt(np.mean(fixed.fun ** 2))), "y0_free": float(free.x[1]),
            "l_free": float(free.x[2]), "n": int(sel.sum()), "y_min": float(ys.min()),
            "y_max": float(ys.max()), "H": H, "nz": int(float(s["nz"]))}


def fit_tail(case: str | Path, time_name: str | None = None) -> TailFit:
    """Fit the fluidity tail of a steady NGF heap flow (latest time by default)."""
    case = Path(case)
    t = time_name or foamio.latest_time(case)
    f = tail_fits(case, t)
    previous = foamio.previous_time(case, t)
    change = (f["l_fit"] / tail_fits(case, previous)["l_fit"] - 1.0) if previous else math.nan
    d = f["d"]
    return TailFit(
        nz=f["nz"], dx_over_d=f["H"] / f["nz"] / d, hc_over_d=f["hc"] / d,
        l_formula_over_d=f["l"] / d, y0_over_d=f["y0"] / d, mu_slope_ratio=f["slope_ratio"],
        l_over_d=f["l_fit"] / d, error=f["l_fit"] / f["l"] - 1.0,
        y0_free_over_d=f["y0_free"] / d, l_free_over_d=f["l_free"] / d,
        error_free=f["l_free"] / f["l"] - 1.0, rms_ln_g=f["rms"], n_fit=f["n"],
        y_min_over_d=f["y_min"] / d, y_max_over_d=f["y_max"] / d, change_last_write=change)


# --------------------------------------------------------------------------------------
# The validations
# --------------------------------------------------------------------------------------

Evaluation = tuple[HeapResult, pd.DataFrame]


class HeapFlow(CaseValidation[HeapRun, Evaluation]):
    """The quasi-2D heap flow's profile and flowing depth against the semi-analytic
    local-μ(I) solution."""

    title = "Confined heap flow (SSH) against the semi-analytic local mu(I) solution"

    @classmethod
    def add_arguments(cls, parser: argparse.ArgumentParser) -> None:
        parser.add_argument("--time", default=None, help="the time of the profile (latest)")
        parser.add_argument("--tolerance", type=float, default=U_L2_TOLERANCE,
                            help=f"largest relative L2 error of u (default {U_L2_TOLERANCE:g})")
        parser.add_argument("--hc-tolerance", type=float, default=HC_TOLERANCE,
                            help=f"largest relative error of hc (default {HC_TOLERANCE:g})")
        parser.add_argument("--3d", dest="three_d", action="store_true",
                            help="a 3D cross-section (SSH3D): compare with the quasi-2D solution")

    @classmethod
    def for_case(cls, case: Path, options: argparse.Namespace) -> CaseValidation:
        """The 3D cross-section with ``--3d`` (:class:`HeapFlow3D`), the nonlocal
        fluidity's tail (:class:`NonlocalHeapTail`), else the quasi-2D comparison."""
        if options.three_d:
            return HeapFlow3D(options)
        if str(read_case_settings(case).get("rheology", "localMuI")) == "nonlocalFluidity":
            return NonlocalHeapTail(options)
        return cls(options)

    def read(self, case: Path) -> HeapRun:
        return read_heap(case, self.options.time)

    def evaluate(self, run: HeapRun) -> Evaluation:
        return compare_with_solution(run)

    def checks(self, run: HeapRun, result: Evaluation) -> list[report.Check]:
        r = result[0]
        return [report.Check("relative L2 error of u against the semi-analytic solution",
                             r.u_l2, self.options.tolerance),
                report.Check("relative error of hc against W (tanθ − μs)/μw", r.hc_error,
                             self.options.hc_tolerance)]

    def figures(self, run: HeapRun, result: Evaluation, out: Path) -> list[Path]:
        from ..plots import figures  # matplotlib only when plotting

        r, table = result
        prm = HeapParameters.from_settings(run.settings)
        y_fine = np.linspace(0.0, prm.H, 400)
        return [figures.plot_heap_profile(
            table["y"].to_numpy(), table["u"].to_numpy(), (y_fine, prm.velocity(y_fine)),
            r.hc_formula, out / "profile.png", hc_simulated=r.hc_simulated,
            title=(f"Confined heap flow, θ = {math.degrees(prm.theta):g}°, W = "
                   f"{prm.W * 1e3:g} mm, μw = {prm.muW:.3g}, nz = {r.nz}, t = {r.time:g} s"),
            note=NO_CREEP_NOTE)]

    def write(self, run: HeapRun, result: Evaluation, checks: Sequence[report.Check],
              figures: Sequence[Path], out: Path) -> None:
        r = result[0]
        errors = pd.DataFrame([{
            "nz": r.nz, "time [s]": r.time, "L2(u)": r.u_l2, "max(u)": r.u_max,
            "hc formula [m]": r.hc_formula, "hc simulated [m]": r.hc_simulated,
            "hc error": r.hc_error, "u(0) [m/s]": r.u_surface,
            "u(0) exact [m/s]": r.u_surface_exact,
            "max u below hc [m/s]": r.static_zone_max_u, "steady (1e-4)": r.steady,
        }])
        out.mkdir(exist_ok=True)
        errors.to_csv(out / "errors.csv", index=False)
        report.write_markdown_report(
            out / "report.md", "Confined heap flow (SSH), quasi-2D",
            tables=[("Against the semi-analytic solution (Taberlet et al. 2003; Jop et al. 2005)",
                     errors), ("Acceptance", report.checks_table(checks))],
            figures=[("u against depth, linear and log", png.name) for png in figures],
            notes=["hc simulated: sqrt(u) extrapolated to zero over the samples with "
                   f"{HC_WINDOW[0]:g} < u/u(0) < {HC_WINDOW[1]:g} (flowing_depth).",
                   "The grain pressure in the solution includes the air's buoyancy: "
                   "(phi rhoS - rhoAir) g cos(theta) y.", NO_CREEP_NOTE],
        )

    def summary(self, run: HeapRun, result: Evaluation) -> str:
        r = result[0]
        return (f"nz {r.nz}, t {r.time:g} s: relative L2 error of u {r.u_l2:.3e}, "
                f"max {r.u_max:.3e}; hc {r.hc_simulated * 1e3:.4f} mm simulated, "
                f"{r.hc_formula * 1e3:.4f} mm formula ({r.hc_error:+.2%}); "
                f"u(0) {r.u_surface:.5f} m/s (exact {r.u_surface_exact:.5f}); "
                f"max u below hc {r.static_zone_max_u:.2e} m/s; "
                f"{'steady' if r.steady else 'NOT steady'}")


Evaluation3D = tuple[Heap3DResult, dict[str, pd.DataFrame]]


class HeapFlow3D(CaseValidation[Heap3DRun, Evaluation3D]):
    """The 3D cross-section between Coulomb walls: steady, and its profiles beside the
    quasi-2D solution (which has no side-wall profile to hold it to)."""

    title = "Confined heap flow in 3D (SSH3D) beside the quasi-2D solution"

    def read(self, case: Path) -> Heap3DRun:
        return read_heap_3d(case, self.options.time)

    def evaluate(self, run: Heap3DRun) -> Evaluation3D:
        return compare_3d(run)

    def checks(self, run: Heap3DRun, result: Evaluation3D) -> list[report.Check]:
        return [report.Check("steady: kinetic energy within 1e-3 of its last value over "
                             "the last 10 % of the run", result[0].steady)]

    def figures(self, run: Heap3DRun, result: Evaluation3D, out: Path) -> list[Path]:
        from ..plots import figures

        r, tables = result
        prm = HeapParameters.from_settings(run.settings)
        y_fine = np.linspace(0.0, prm.H, 400)
        return [figures.plot_heap_3d(
            {"centre": (tables["centre"]["y"], tables["centre"]["u"]),
             "next to a wall": (tables["wall"]["y"], tables["wall"]["u"]),
             "width average": (tables["mean"]["y"], tables["mean"]["u"])},
            (y_fine, prm.velocity(y_fine)), r.hc_formula,
            (tables["width"]["y_across"], tables["width"]["u_surface"]), prm.W,
            out / "profile3d.png",
            title=(f"Confined heap flow in 3D, θ = {math.degrees(prm.theta):g}°, W = "
                   f"{prm.W * 1e3:g} mm, μw = {prm.muW:.3g}, {r.ny} × {r.nz} cells, "
                   f"t = {r.time:g} s"))]

    def write(self, run: Heap3DRun, result: Evaluation3D, checks: Sequence[report.Check],
              figures: Sequence[Path], out: Path) -> None:
        r = result[0]
        errors = pd.DataFrame([{
            "time [s]": r.time, "ny": r.ny, "nz": r.nz,
            "hc quasi-2D formula [m]": r.hc_formula, "hc centre [m]": r.hc_centre,
            "hc width average [m]": r.hc_mean,
            "hc centre / formula - 1": r.hc_centre / r.hc_formula - 1,
            "hc width average / formula - 1": r.hc_mean / r.hc_formula - 1,
            "u surface centre [m/s]": r.u_surface_centre,
            "u surface wall cell [m/s]": r.u_surface_wall,
            "u surface quasi-2D [m/s]": r.u_surface_quasi2d,
            "L2 centre vs quasi-2D": r.centre_l2, "L2 width average vs quasi-2D": r.mean_l2,
            "steady (KE, 1e-3)": r.steady,
        }])
        out.mkdir(exist_ok=True)
        errors.to_csv(out / "errors3d.csv", index=False)
        report.write_markdown_report(
            out / "report.md", "Confined heap flow (SSH), 3D cross-section with Coulomb walls",
            tables=[("Against the quasi-2D solution", errors),
                    ("Acceptance", report.checks_table(checks))],
            figures=[("Depth profiles and surface velocity across the width", png.name)
                     for png in figures],
            notes=["The quasi-2D model averages the wall friction over the width; in 3D the wall "
                   "cells stick where the stress needed is below muW p, and the centre feels the "
                   "walls only through the grains: the centre flows deeper and faster than the "
                   "width average.", NO_CREEP_NOTE])

    def summary(self, run: Heap3DRun, result: Evaluation3D) -> str:
        r = result[0]
        return (f"t {r.time:g} s: hc {r.hc_centre * 1e3:.3f} mm at the centre, "
                f"{r.hc_mean * 1e3:.3f} mm width-averaged, quasi-2D formula "
                f"{r.hc_formula * 1e3:.3f} mm; surface velocity {r.u_surface_centre:.4f} "
                f"m/s at the centre, {r.u_surface_wall:.4f} at the wall cell, quasi-2D "
                f"{r.u_surface_quasi2d:.4f}; {'steady' if r.steady else 'NOT steady'}")


@dataclass(frozen=True)
class TailRun:
    """A heap flow of the nonlocal fluidity and the time whose tail is fitted."""

    case: Path
    time: str | None


class NonlocalHeapTail(CaseValidation[TailRun, TailFit]):
    """The nonlocal fluidity's heap flow: no semi-analytic profile, but the tail below hc,
    whose fluidity is an Airy function of length l = (A^2 d^2 W/muW)^(1/3) (doc/theory.md
    §2.6): the fitted length within TAIL_TOLERANCE of l, and steady."""

    title = "Nonlocal fluidity's heap flow: the Airy tail below hc"

    def read(self, case: Path) -> TailRun:
        return TailRun(case, self.options.time)

    def evaluate(self, run: TailRun) -> TailFit:
        return fit_tail(run.case, run.time)

    def checks(self, run: TailRun, result: TailFit) -> list[report.Check]:
        return [report.Check("relative error of the tail length against (A²d²W/μw)^(1/3)",
                             result.error, TAIL_TOLERANCE),
                report.Check("steady: the tail length within 1e-3 of the previous write's",
                             bool(abs(result.change_last_write) <= 1e-3))]

    def summary(self, run: TailRun, result: TailFit) -> str:
        tail = result
        return (f"nonlocal fluidity, nz {tail.nz}: tail length {tail.l_over_d:.4f} d fitted "
                f"(origin where mu = mus, {tail.y0_over_d:.3f} d; hc {tail.hc_over_d:.3f} d), "
                f"{tail.l_formula_over_d:.4f} d formula ({tail.error:+.2%}); free origin "
                f"{tail.l_free_over_d:.4f} d ({tail.error_free:+.2%}); change since the "
                f"previous write {tail.change_last_write:+.1e}")
