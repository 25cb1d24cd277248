"""The discharge of a flat-bottomed 2D silo: Q(t), its steadiness and the mass balance.

``granular-validate check silo CASE [--no-plot]`` (the silo tutorial's ``runValidation
silo``).

The ``silo`` tutorial is a silo of width W filled to H with grains at rest, emptying
through an orifice of width D in the middle of its floor (an outlet patch at p = 0,
Staron, Lagrée & Popinet, Phys. Fluids 24, 103301, 2012).  The solver writes, every
step, the granular volume and time step (``granularDiagnostics.dat``) and the granular
volume flux out through each open patch from the MULES flux (``patchFluxes.dat``).
From them this module computes the discharge rate per unit depth of the whole silo,

    Q(t) = rho * (granular volume flux out through the orifice) / depth

(rho = phi rhoS; depth: the mesh's, dx; times 2 for the half domain), the mean fill
height h(t) = (granular volume)/(W depth), and holds the run to:

1. the mass that left equals the time integral of Q to :data:`MASS_TOLERANCE`
   (relative), and the top lets no grain out;
2. alpha within [0, 1] to :data:`ALPHA_TOLERANCE` at every written time;
3. while the silo is full above W, from :data:`TRANSIENT` sqrt(D/g) on (the flow's
   start-up), Q is constant: the means over :data:`N_BINS` equal parts of that window
   differ by at most :data:`STEADY_TOLERANCE` of their mean.

It writes ``<case>/validation/`` (``report.md``, ``checks.csv``, ``history.csv``, the
figures ``discharge`` and ``flow`` as PNG and PDF) and exits 1 when a check fails.
The Beverloo fit over orifices is :mod:`granular_validation.studies.silo_study`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from ..core import foamio, report
from ..core.caseinfo import read_case_settings
from .base import CaseValidation

#: Tolerances of the acceptance: mass balance (relative), alpha's bounds, steadiness
MASS_TOLERANCE = 1e-6
ALPHA_TOLERANCE = 1e-6
STEADY_TOLERANCE = 0.05

#: The start-up left out of the steady window, in sqrt(D/g): the flow through the orifice
#: sets in over a few times the free fall over D
TRANSIENT = 3.0

#: The window is cut into this many equal parts for the steadiness
N_BINS = 4

#: The grains: cells with at least this fraction
GRAIN_ALPHA = 0.5


# --------------------------------------------------------------------------------------
# A run
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class SiloRun:
    """One run of the tutorial: its geometry and the per-step history."""

    case: Path
    W: float
    D: float
    H: float
    d: float
    dx: float
    rho: float
    g: float
    half: bool
    #: Every step: t, dt [s], volume [m3 of the mesh], the fluxes out [m3/s of the mesh]
    #: through the orifice and the top, Q [kg/(s m)] and the mean fill height h [m]
    history: pd.DataFrame

    @property
    def mirror(self) -> float:
        """The whole silo's share of the mesh: 2 for the half domain."""
        return 2.0 if self.half else 1.0

    @property
    def time_scale(self) -> float:
        """sqrt(D/g) [s]."""
        return math.sqrt(self.D / self.g)

    @property
    def beverloo_scale(self) -> float:
        """rho sqrt(g) D^(3/2) [kg/(s m)]: Q over it is the dimensionless rate."""
        return self.rho * math.sqrt(self.g) * self.D ** 1.5


def read_run(case: str | Path) -> SiloRun:
    """Read a silo run's settings and its granular diagnostics (restarts joined)."""
    case = Path(case)
    s = read_case_settings(case)
    W, D, H, d, dx, g = (float(s[k]) for k in ("W", "D", "H", "d", "dx", "g0"))
    rho = float(s["phi"]) * float(s["rhoS"])
    half = s["domain"] == "half"
    diag = foamio.read_time_series(case, "granularDiagnostics", "granularDiagnostics.dat")
    flux = foamio.read_time_series(case, "granularDiagnostics", "patchFluxes.dat")
    t = diag.iloc[:, 0].to_numpy(dtype=float)
    if len(flux) != len(diag) or not np.array_equal(flux.iloc[:, 0].to_numpy(dtype=float), t):
        raise foamio.FoamOutputError(
            f"{case}/postProcessing/granularDiagnostics: granularDiagnostics.dat and "
            f"patchFluxes.dat do not have the same steps ({len(diag)} and {len(flux)} rows)")
    for patch in ("orifice", "atmosphere"):
        if patch not in flux.columns:
            raise foamio.FoamOutputError(f"{case}: patchFluxes.dat has no column '{patch}' "
                                         f"(columns {list(flux.columns)})")
    mirror = 2.0 if half else 1.0
    # The mesh is one cell of side dx deep (blockMeshDict)
    depth = dx
    volume = diag["volume"].to_numpy(dtype=float)
    orifice = flux["orifice"].to_numpy(dtype=float)
    history = pd.DataFrame({
        "t": t, "dt": diag["deltaT"].to_numpy(dtype=float), "volume": volume,
        "flux orifice": orifice, "flux atmosphere": flux["atmosphere"].to_numpy(dtype=float),
        "Q": rho * mirror * orifice / depth,
        "h": mirror * volume / (W * depth)})
    return SiloRun(case, W, D, H, d, dx, rho, g, half, history)


@dataclass(frozen=True)
class SiloResult:
    """The measured numbers of a run."""

    #: The steady window [s]: from the start-up's end to where h falls to W (or the end)
    window: tuple[float, float]
    #: Whether h fell to W within the run (else the window ends with the run)
    emptied_to_W: bool
    #: Mean Q over the window [kg/(s m)] and over each of its N_BINS parts
    Q: float
    Q_bins: tuple[float, ...]
    #: (max - min)/mean of the parts' means
    steadiness: float
    #: Linear drift of Q over the window, relative to Q
    drift: float
    #: Q/(rho sqrt(g) D^(3/2))
    Q_normalised: float
    #: The mass that left the whole silo [kg/m] and the time integral of Q [kg/m], from
    #: the end of the first step on
    mass_left: float
    Q_integral: float
    mass_error: float
    #: Granular volume out through the top over that out through the orifice
    top_share: float
    alpha_min: float
    alpha_max: float
    end: float


def _integral(values: np.ndarray, dt: np.ndarray, mask: np.ndarray) -> float:
    return float(np.sum(values[mask] * dt[mask]))


def evaluate(run: SiloRun) -> SiloResult:
    """The window, Q, its steadiness, the balances and alpha's bounds of ``run``."""
    h = run.history
    t, dt, Q = (h[c].to_numpy() for c in ("t", "dt", "Q"))
    start = TRANSIENT * run.time_scale
    below = np.nonzero(h["h"].to_numpy() <= run.W)[0]
    emptied = below.size > 0
    stop = float(t[below[0]]) if emptied else float(t[-1])
    # A step belongs to the window when it ends inside it
    inside = (t > start) & (t <= stop)
    if inside.sum() < N_BINS * 2:
        nan = math.nan
        Q_mean, bins, steadiness, drift = nan, (nan,) * N_BINS, nan, nan
    else:
        Q_mean = _integral(Q, dt, inside) / float(dt[inside].sum())
        edges = np.linspace(start, stop, N_BINS + 1)
        bins = tuple(_integral(Q, dt, (t > a) & (t <= b)) / float(dt[(t > a) & (t <= b)].sum())
                     for a, b in zip(edges[:-1], edges[1:]))
        steadiness = (max(bins) - min(bins)) / Q_mean
        slope = np.polyfit(t[inside], Q[inside], 1, w=dt[inside])[0]
        drift = float(slope * (stop - start) / Q_mean)
    # Volume balance over the steps after the first: V_1 - V_n against the outflow of
    # steps 2..n (the file has no line for the initial volume)
    volume = h["volume"].to_numpy()
    out = h["flux orifice"].to_numpy() + h["flux atmosphere"].to_numpy()
    later = np.arange(len(t)) > 0
    scale = run.rho * run.mirror / run.dx
    mass_left = scale * float(volume[0] - volume[-1])
    outflow = scale * _integral(out, dt, later)
    Q_integral = _integral(Q, dt, later)
    mass_error = (mass_left - outflow) / mass_left if mass_left > 0 else math.nan
    top = _integral(np.abs(h["flux atmosphere"].to_numpy()), dt, later)
    orifice = _integral(h["flux orifice"].to_numpy(), dt, later)
    lo, hi = alpha_bounds(run.case)
    return SiloResult(
        window=(start, stop), emptied_to_W=emptied, Q=Q_mean, Q_bins=bins,
        steadiness=steadiness, drift=drift, Q_normalised=Q_mean / run.beverloo_scale,
        mass_left=mass_left, Q_integral=Q_integral, mass_error=mass_error,
        top_share=top / orifice if orifice > 0 else math.nan,
        alpha_min=lo, alpha_max=hi, end=float(t[-1]))


def written_times(case: Path) -> list[str]:
    """The written times that hold alpha.grains."""
    return [t for t in foamio.time_dirs(case) if (case / t / "alpha.grains").is_file()]


def alpha_bounds(case: Path) -> tuple[float, float]:
    """alpha's smallest and largest values over every written time."""
    times = written_times(case)
    if not times:
        raise foamio.FoamOutputError(f"{case}: no written alpha.grains")
    lo, hi = math.inf, -math.inf
    for t in times:
        alpha = foamio.read_internal_field(case / t / "alpha.grains")
        lo, hi = min(lo, float(alpha.min())), max(hi, float(alpha.max()))
    return lo, hi


def checks(run: SiloRun, result: SiloResult) -> list[report.Check]:
    """The acceptance criteria of one run."""
    out = [report.Check("mass that left against the time integral of Q (relative)",
                        result.mass_error, MASS_TOLERANCE),
           report.Check("grains out through the top, share of the orifice's",
                        result.top_share, MASS_TOLERANCE),
           report.Check("alpha below 0 (most negative value)", min(result.alpha_min, 0.0),
                        ALPHA_TOLERANCE),
           report.Check("alpha above 1 (largest excess)", max(result.alpha_max - 1, 0.0),
                        ALPHA_TOLERANCE),
           report.Check(f"spread of Q over the {N_BINS} parts of the steady window "
                        f"(t = {result.window[0]:.3g} to {result.window[1]:.3g} s), relative",
                        result.steadiness, STEADY_TOLERANCE)]
    return out


# --------------------------------------------------------------------------------------
# The fields on the structured mesh
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Grid:
    """The mesh as an image: cell edges along x and z, and the cell index of each pixel."""

    x_edges: np.ndarray
    z_edges: np.ndarray
    #: (nz, nx) cell indices
    index: np.ndarray


def grid(run: SiloRun) -> Grid:
    """The blocks of blockMeshDict side by side: blockMesh numbers each block's cells x
    fastest, then z, block after block."""
    n = foamio.read_cell_counts(run.case, ("nOrifice", "nCentre", "nFloor", "nz"))
    nO, nF, nz = n["nOrifice"], n["nFloor"], n["nz"]
    xO, xW = 0.5 * run.D, 0.5 * run.W
    if run.half:
        blocks = [(0.0, xO, nO), (xO, xW, nF)]
    else:
        blocks = [(-xW, -xO, nF), (-xO, xO, n["nCentre"]), (xO, xW, nF)]
    columns, edges, offset = [], [np.array([blocks[0][0]])], 0
    for a, b, nx in blocks:
        columns.append(offset + np.arange(nz * nx).reshape(nz, nx))
        edges.append(np.linspace(a, b, nx + 1)[1:])
        offset += nz * nx
    z_edges = np.linspace(0.0, run.H + float(read_case_settings(run.case)["headroom"]), nz + 1)
    return Grid(np.concatenate(edges), z_edges, np.hstack(columns))


def field_image(run: SiloRun, time: str, name: str, g: Grid) -> np.ndarray:
    """A scalar field (a vector's magnitude) at ``time`` as a (nz, nx) image."""
    values = foamio.read_internal_field(run.case / time / name)
    if values.ndim > 1:
        values = np.linalg.norm(values, axis=1)
    if values.size != g.index.size:
        raise foamio.FoamOutputError(f"{run.case / time / name}: {values.size} cells, the "
                                     f"blocks of system/cellCounts have {g.index.size}")
    return values[g.index]


def flow_time(run: SiloRun, result: SiloResult) -> str:
    """The written time nearest the middle of the steady window."""
    times = [t for t in written_times(run.case) if float(t) > 0]
    if not times:
        raise foamio.FoamOutputError(f"{run.case}: no written time after 0")
    middle = 0.5 * sum(result.window) if math.isfinite(result.window[1]) else result.end
    return min(times, key=lambda t: abs(float(t) - middle))


# --------------------------------------------------------------------------------------
# Report
# --------------------------------------------------------------------------------------


def summary_table(run: SiloRun, result: SiloResult) -> pd.DataFrame:
    return pd.DataFrame([{
        "W/d": run.W / run.d, "D/d": run.D / run.d, "H/W": run.H / run.W,
        "dx/d": run.dx / run.d, "domain": "half" if run.half else "full",
        "window start [s]": result.window[0], "window end [s]": result.window[1],
        "Q [kg/(s m)]": result.Q, "Q/(rho g^0.5 D^1.5)": result.Q_normalised,
        "spread": result.steadiness, "drift": result.drift}])


def write_outputs(run: SiloRun, result: SiloResult, acceptance: Sequence[report.Check],
                  figures: Sequence[Path], out: Path) -> Path:
    """history.csv and report.md in ``out``: the steady discharge, Q over the parts of the
    window, the acceptance."""
    out.mkdir(exist_ok=True)
    run.history.to_csv(out / "history.csv", index=False)
    bins = pd.DataFrame({"part": np.arange(1, N_BINS + 1), "Q [kg/(s m)]": result.Q_bins})
    return report.write_markdown_report(
        out / "report.md", f"Silo discharge, D = {run.D / run.d:g} d, W = {run.W / run.d:g} d",
        tables=[("The steady discharge (Q per unit depth of the whole silo)",
                 summary_table(run, result)),
                ("Q over the parts of the steady window", bins),
                ("Acceptance", report.checks_table(acceptance))],
        figures=[(p.stem, p.name) for p in figures],
        notes=[f"Steady window: from {TRANSIENT:g} sqrt(D/g) (the start-up) until the mean "
               "fill height (granular volume)/(W depth) falls to W"
               + ("" if result.emptied_to_W else " (not reached: to the end of the run)") + ".",
               "Q from the solver's MULES flux through the orifice (patchFluxes.dat), the "
               "same flux that changes the granular volume: the mass balance holds to "
               "round-off.",
               f"Mass that left {result.mass_left:.6g} kg/m, integral of Q "
               f"{result.Q_integral:.6g} kg/m (from the end of the first step).",
               "Static zones in the flow figure: grains (alpha >= 0.5) below the "
               "Drucker-Prager yield (the solver's 'yielded' field 0)."])


class Silo(CaseValidation[SiloRun, SiloResult]):
    """The silo's discharge rate: its mass balance, alpha's bounds and its steadiness."""

    title = "Silo discharge: Q(t), its steadiness and the mass balance"

    def read(self, case: Path) -> SiloRun:
        return read_run(case)

    def evaluate(self, run: SiloRun) -> SiloResult:
        return evaluate(run)

    def checks(self, run: SiloRun, result: SiloResult) -> list[report.Check]:
        return checks(run, result)

    def figures(self, run: SiloRun, result: SiloResult, out: Path) -> list[Path]:
        return plot_run(run, result, out)

    def write(self, run: SiloRun, result: SiloResult, checks: Sequence[report.Check],
              figures: Sequence[Path], out: Path) -> None:
        write_outputs(run, result, checks, figures, out)

    def summary(self, run: SiloRun, result: SiloResult) -> str:
        return (f"D {run.D / run.d:g} d, W {run.W / run.d:g} d, H {run.H / run.W:.3g} W, dx "
                f"{run.dx / run.d:.3g} d: Q {result.Q:.5g} kg/(s m) over t = "
                f"{result.window[0]:.3g} to {result.window[1]:.3g} s, Q/(rho g^0.5 D^1.5) "
                f"{result.Q_normalised:.4g}, spread {result.steadiness:.2%}, mass balance "
                f"{result.mass_error:.2e}")


# --------------------------------------------------------------------------------------
# Figures
# --------------------------------------------------------------------------------------



def plot_run(run: SiloRun, result: SiloResult, out: Path) -> list[Path]:
    """Q(t) with the fill height, and the flow in the middle of the steady window."""
    return [plot_discharge(run, result, out / "discharge.png"),
            plot_flow(run, flow_time(run, result), out / "flow.png")]


def plot_discharge(run: SiloRun, result: SiloResult, path: Path) -> Path:
    """Q(t) over the run, its steady window and mean, and the mean fill height h(t)/W."""
    from ..plots import style  # matplotlib only when plotting

    fig, (ax, axh) = style.figure(2, width=5.0, height=3.8)
    h = run.history
    ax.plot(h["t"], h["Q"], color=style.colour(0), lw=1.0, label="Q(t)")
    a, b = result.window
    if math.isfinite(result.Q):
        ax.axvspan(a, b, color="0.85", label="steady window")
        ax.plot([a, b], [result.Q] * 2, color="k", lw=1.2, label=f"mean {result.Q:.4g}")
        ax.fill_between([a, b], [result.Q * (1 - STEADY_TOLERANCE / 2)] * 2,
                        [result.Q * (1 + STEADY_TOLERANCE / 2)] * 2, color="0.6", alpha=0.4,
                        label=f"mean ± {STEADY_TOLERANCE / 2:.1%}")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("Q [kg/(s m)]")
    ax.set_title("discharge rate", fontsize="small")
    axh.plot(h["t"], h["h"] / run.W, color=style.colour(1), label="h(t)/W")
    axh.axhline(1.0, color="0.4", ls="--", lw=0.8, label="h = W")
    axh.set_xlabel("t [s]")
    axh.set_ylabel("mean fill height h/W")
    axh.set_title("fill height", fontsize="small")
    return style.finish(fig, [ax, axh], path,
                        title=f"Silo D = {run.D / run.d:g} d, W = {run.W / run.d:g} d: "
                        f"Q/(rho g^0.5 D^1.5) = {result.Q_normalised:.3f}")


def plot_flow(run: SiloRun, time: str, path: Path) -> Path:
    """Velocity magnitude in the grains and their static zones at ``time`` (the half
    domain mirrored)."""
    from ..plots import style  # matplotlib only when plotting

    g = grid(run)
    speed = field_image(run, time, "U", g)
    alpha = field_image(run, time, "alpha.grains", g)
    yielded = field_image(run, time, "yielded", g) \
        if (run.case / time / "yielded").is_file() else None
    x = g.x_edges
    if run.half:
        x = np.concatenate([-x[:0:-1], x])
        speed, alpha = np.hstack([speed[:, ::-1], speed]), np.hstack([alpha[:, ::-1], alpha])
        if yielded is not None:
            yielded = np.hstack([yielded[:, ::-1], yielded])
    grains = alpha >= GRAIN_ALPHA
    fig, (ax,) = style.figure(1, width=4.0, height=4.0 * float(g.z_edges[-1]) / run.W + 0.3)
    image = ax.pcolormesh(x, g.z_edges, np.ma.masked_where(~grains, speed), cmap="viridis",
                          shading="flat")
    fig.colorbar(image, ax=ax, label="|U| [m/s]", shrink=0.8)
    xc, zc = 0.5 * (x[1:] + x[:-1]), 0.5 * (g.z_edges[1:] + g.z_edges[:-1])
    if yielded is not None:
        static = (grains & (yielded < 0.5)).astype(float)
        if static.any():
            ax.contourf(xc, zc, static, levels=[0.5, 1.5], colors="none", hatches=["////"])
            ax.contour(xc, zc, static, levels=[0.5], colors="w", linewidths=1.0)
            ax.plot([], [], color="k", lw=1.0, ls="-", label="unyielded grains (hatched)")
    ax.plot([-run.D / 2, run.D / 2], [0, 0], color="r", lw=3, label="orifice")
    ax.set_aspect("equal")
    ax.set_xlim(x[0], x[-1])
    ax.set_ylim(g.z_edges[0], g.z_edges[-1])
    ax.set_facecolor("0.93")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]")
    return style.finish(fig, [ax], path, title=f"Silo at t = {float(time):.3g} s: speed of the "
                        "grains (air blank)")

