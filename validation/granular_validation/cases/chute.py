"""The Holyoake & McElwaine 38° chute: surface velocities, depth and effective friction.

``granular-validate check chute CASE [--time T] [--mu-tolerance TOL] [--flux-tolerance TOL]
[--no-plot]`` (the holyoakeChute38 tutorial's ``runValidation chute``).

Reads the case's ``system/caseSettings``, the fields of the latest (or given) time
(U, alpha.grains, pGrain and the solver's ``wallShearStress``; cell centres and
volumes are written with ``postProcess`` when absent) and the granular patch fluxes
(``postProcessing/granularDiagnostics/*/patchFluxes.dat``). A chute this steep
carries roll waves (Froude numbers of 4 to 7): where the case's ``fieldAverage``
has written time averages since ``averageStart`` (UMean, UPrime2Mean,
alpha.grainsMean, pGrainMean, wallShearStressMean) those are used, and the
fluxes are averaged over the same window. The mesh is the
structured one of ``chute.geo``: cells are binned in slices along the chute by
their centres.

Along the chute, per slice of length dx (ρb = φ ρs, x down the chute, z normal to
the base):

- the flow depth h = ∫ α dz, on the centreline and averaged across the width;
- the surface velocity (u half a cell below the surface z = h, interpolated in the
  column) on the centreline, in the wall cells and averaged across the width; across
  the width at four stations;
- the effective friction coefficient two ways:

  * from the stresses, μ_stress = (basal shear + wall shear) / basal normal force,
    with the solver's wall shear stress and the grain pressure on the base;
  * from the momentum balance, μ_momentum = tanθ − (1/(g cosθ)) Du/Dt, with
    Du/Dt the steady acceleration of the slice's grains, (1/m) d/dx ∫ ρb α u² dA,
    m = ∫ ρb α dA (Holyoake & McElwaine JFM 2012, Fig. 23); with time averages
    α u² is taken as ᾱ (ū² + <u'u'>), the correlation of α and u left out;
  * also from the surface velocity alone, as an experiment measures it,
    tanθ − u_s (du_s/dx)/(g cosθ).

  The two first differ by the depth-integrated pressure gradient, d/dx ∫ p dA over
  the basal normal force (≈ dh/dx), which the balance as written leaves out, and by
  any non-hydrostatic part of the basal pressure (μ_stress divides by the basal
  pGrain, μ_momentum by the weight m g cosθ);
- the granular mass fluxes through the inlet and the outlet over the averaging
  window (or the last quarter of the run), and their balance (steady state:
  outflow = inflow); and the conservation of the granular volume over the whole run,
  (V_end − V_first + ∫ outflow dt)/V_first (:func:`volume_balance`).

Writes ``<case>/validation/chute.png`` (Fig. 23 style: (a) surface velocities along
the chute, (b) μ along the chute, (c) surface velocity across the width, (d) depth),
``along.csv``, ``across.csv``, ``summary.csv``, ``checks.csv`` and ``report.md``. It
exits 1 when the largest |μ_stress − μ_momentum| in the interior (away from the inlet
and outlet, see :data:`INTERIOR`) or |outflow/inflow − 1| exceeds its tolerance
(:data:`MU_TOLERANCE`, :data:`FLUX_TOLERANCE`, or ``--mu-tolerance`` /
``--flux-tolerance``).
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from ..core import foamio, report
from ..core.caseinfo import read_case_settings
from .base import CaseValidation

#: Fraction of the chute, from its upstream and downstream ends, left out of the
#: μ comparison: the inflow adjusts to the no-slip base over the first slices and
#: the outflow condition's one-sided gradients distort the last ones
INTERIOR = (0.2, 0.1)

#: Fraction of the run, at its end, over which the patch fluxes are averaged when
#: the case has no averageStart
FLUX_WINDOW = 0.25

#: Largest |μ_stress − μ_momentum| in the interior and |outflow/inflow − 1| that the
#: tutorial's Allrun accepts: every run of the study over θ and q stays inside both
MU_TOLERANCE = 0.03
FLUX_TOLERANCE = 0.02

#: Stations along the chute (x/L) of the across-width surface-velocity profiles
WIDTH_STATIONS = (0.25, 0.5, 0.75, 0.95)


@dataclass(frozen=True)
class ChuteParameters:
    """The geometry, inflow and grains of a chute case, from its caseSettings."""

    theta: float          # [rad]
    L: float
    W: float
    h_in: float
    h_air: float
    q: float              # inflow mass flux [kg/s]
    rho_bulk: float       # phi rhoS [kg/m3]
    g: float
    mu_wall: float
    mu_s: float
    mu_2: float
    nx: int
    ny: int
    nz_in: int
    nz_air: int
    average_start: float | None   # start of the fieldAverage window [s]

    @classmethod
    def from_settings(cls, s: dict[str, float | str]) -> "ChuteParameters":
        return cls(theta=math.radians(float(s["theta"])), L=float(s["L"]), W=float(s["W"]),
                   h_in=float(s["hIn"]), h_air=float(s["hAir"]), q=float(s["q"]),
                   rho_bulk=float(s["phi"]) * float(s["rhoS"]), g=float(s["g0"]),
                   mu_wall=float(s["muW"]), mu_s=float(s["mus"]), mu_2=float(s["mu2"]),
                   nx=int(s["nx"]), ny=int(s["ny"]), nz_in=int(s["nzIn"]),
                   nz_air=int(s["nzAir"]),
                   average_start=float(s["averageStart"]) if "averageStart" in s else None)

    @property
    def dx(self) -> float:
        return self.L / self.nx

    @property
    def dy(self) -> float:
        return self.W / self.ny

    @property
    def n_cells(self) -> int:
        return self.nx * self.ny * (self.nz_in + self.nz_air)

    def dz(self, z: np.ndarray) -> np.ndarray:
        """Cell heights at heights z (the two extruded layers of chute.geo)."""
        return np.where(z < self.h_in, self.h_in / self.nz_in, self.h_air / self.nz_air)


@dataclass(frozen=True)
class ChuteResult:
    time: float
    window: tuple[float, float]   # [s]: the averaging window of the fluxes (and fields)
    averaged: bool            # fields are fieldAverage's time averages
    mass_in: float            # [kg/s], averaged over the flux window
    mass_out: float
    flux_imbalance: float     # outflow/inflow - 1
    volume_change: float      # relative change of the granular volume over the window
    volume_balance: float     # (V_end - V_first + sum of the later steps' outflow dt)/V_first
    mu_max_difference: float  # max |mu_stress - mu_momentum| in the interior
    mu_mean_difference: float
    u_surface_outlet: float   # centreline surface velocity at the last slice
    depth_outlet: float       # centreline depth at the last slice


def _index(coordinate: np.ndarray, spacing: float, n: int, what: str) -> np.ndarray:
    i = np.floor(coordinate / spacing).astype(int)
    if i.min() < 0 or i.max() >= n:
        raise foamio.FoamOutputError(f"cell {what} outside the chute of caseSettings: "
                                     f"the mesh is not chute.geo's")
    return i


def read_histories(case: Path) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The per-step patch fluxes (patchFluxes.dat) and granular diagnostics
    (granularDiagnostics.dat) of a run, checked to hold the same steps."""
    fluxes = foamio.read_time_series(case, "granularDiagnostics", "patchFluxes.dat")
    diag = foamio.read_time_series(case, "granularDiagnostics", "granularDiagnostics.dat")
    t, td = fluxes["Time"].to_numpy(), diag["Time"].to_numpy()
    if len(t) < 2:
        raise foamio.FoamOutputError(f"{case}: fewer than two steps in patchFluxes.dat")
    if len(td) != len(t) or not np.allclose(td, t, rtol=1e-12, atol=0):
        raise foamio.FoamOutputError(f"{case}: granularDiagnostics.dat and patchFluxes.dat "
                                     "have different time steps")
    return fluxes, diag


def mass_fluxes(fluxes: pd.DataFrame, diag: pd.DataFrame, prm: ChuteParameters,
                end: float | None = None
                ) -> tuple[float, float, float, tuple[float, float], pd.DataFrame]:
    """Inflow and outflow granular mass fluxes [kg/s] averaged from averageStart (or
    over the last FLUX_WINDOW of the run) to ``end`` (default: the last step), the
    relative change of the granular volume over that window, the window, and the whole
    history (time, inlet, outlet in kg/s). ``fluxes``, ``diag``: read_histories."""
    for name in ("inlet", "outlet"):
        if name not in fluxes.columns:
            raise foamio.FoamOutputError(f"patchFluxes.dat has no '{name}' column")
    t = fluxes["Time"].to_numpy()
    stop = t[-1] if end is None else end
    start = prm.average_start if prm.average_start is not None \
        else stop - FLUX_WINDOW * (stop - t[0])
    window = (t >= start) & (t <= stop * (1 + 1e-12))
    if window.sum() < 2:
        raise foamio.FoamOutputError(f"too few time steps in {start:g}–{stop:g} s in "
                                     f"patchFluxes.dat (has the run reached averageStart?)")
    # Each flux belongs to its step (t[n-1], t[n]]: weighted by the step length
    w = np.diff(t, prepend=t[0] - (t[1] - t[0]))[window]
    mass_in = -prm.rho_bulk * float(np.average(fluxes["inlet"].to_numpy()[window], weights=w))
    mass_out = prm.rho_bulk * float(np.average(fluxes["outlet"].to_numpy()[window], weights=w))
    vwin = diag["volume"].to_numpy()[window]
    volume_change = float((vwin[-1] - vwin[0]) / vwin[0])
    history = pd.DataFrame({"time": t, "inflow": -prm.rho_bulk * fluxes["inlet"].to_numpy(),
                            "outflow": prm.rho_bulk * fluxes["outlet"].to_numpy()})
    return mass_in, mass_out, volume_change, (float(start), float(stop)), history


def volume_balance(fluxes: pd.DataFrame, diag: pd.DataFrame) -> float:
    """Conservation of the granular volume of an open domain over the whole run:
    (V_end − V_first + Σ outflow·dt of the later steps)/V_first, with the per-step
    volumes and patch fluxes (positive out) of read_histories."""
    t, vol = fluxes["Time"].to_numpy(), diag["volume"].to_numpy()
    net = fluxes.drop(columns="Time").sum(axis=1).to_numpy()
    outflow = float(np.sum(net[1:] * np.diff(t)))
    return (vol[-1] - vol[0] + outflow) / vol[0]


@dataclass(frozen=True)
class ChuteFields:
    """What a chute run wrote at one time (its time averages where fieldAverage wrote
    them), on the cells and on the base and side-wall patches, and its per-step histories."""

    case: Path
    prm: ChuteParameters
    time: str
    averaged: bool
    C: np.ndarray             # cell centres
    V: np.ndarray             # cell volumes
    alpha: np.ndarray         # grain fraction, clipped to [0, 1]
    U: np.ndarray
    u2: np.ndarray            # u_x squared, with <u'u'>_xx where averaged
    cf_base: np.ndarray       # face centres of the base and of the side walls
    cf_wall: np.ndarray
    tau_base: np.ndarray      # wall shear stress on the base and the side walls
    tau_wall: np.ndarray
    p_base: np.ndarray        # grain pressure on the base
    fluxes: pd.DataFrame      # patchFluxes.dat and granularDiagnostics.dat (read_histories)
    diag: pd.DataFrame


def read_chute(case: str | Path, time: str | None = None) -> ChuteFields:
    """The fields of a chute run at ``time`` (latest by default; cell centres and volumes
    written with postProcess when absent) and its histories."""
    case = Path(case)
    prm = ChuteParameters.from_settings(read_case_settings(case))
    t = time if time is not None else foamio.latest_time(case)
    if float(t) == 0.0:
        raise foamio.FoamOutputError(f"{case}: no time written after 0: has the case run?")
    foamio.ensure_cell_geometry(case, t)
    d = case / t
    C = foamio.read_internal_field(d / "C")
    if len(C) != prm.n_cells:
        raise foamio.FoamOutputError(f"{d / 'C'}: {len(C)} cells, caseSettings' mesh has "
                                     f"{prm.n_cells}")
    V = foamio.read_internal_field(d / "V")
    averaged = (d / "UMean").is_file()
    suffix = "Mean" if averaged else ""
    alpha = np.clip(foamio.read_internal_field(d / f"alpha.grains{suffix}"), 0.0, 1.0)
    U = foamio.read_internal_field(d / f"U{suffix}")
    u2 = U[:, 0] ** 2
    if averaged and (d / "UPrime2Mean").is_file():
        u2 = u2 + foamio.read_internal_field(d / "UPrime2Mean")[:, 0]
    cf_base = foamio.read_patch_field(d / "C", "base")
    cf_wall = foamio.read_patch_field(d / "C", "sideWalls")

    def patch(field: str, name: str) -> np.ndarray:
        size = len(cf_base) if name == "base" else len(cf_wall)
        return foamio.read_patch_field(d / field, name, size)

    fluxes, diag = read_histories(case)
    return ChuteFields(case, prm, t, averaged, C, V, alpha, U, u2, cf_base, cf_wall,
                       patch(f"wallShearStress{suffix}", "base"),
                       patch(f"wallShearStress{suffix}", "sideWalls"),
                       patch(f"pGrain{suffix}", "base"), fluxes, diag)


def measure(run: ChuteFields) -> tuple[ChuteResult, dict[str, pd.DataFrame]]:
    """Profiles along and across the chute at the run's time, and the flux balance."""
    prm, t, d = run.prm, run.time, run.case / run.time
    C, V, alpha, U, u2, averaged = run.C, run.V, run.alpha, run.U, run.u2, run.averaged
    ix = _index(C[:, 0], prm.dx, prm.nx, "x")
    iy = _index(C[:, 1], prm.dy, prm.ny, "y")
    nx, ny = prm.nx, prm.ny
    x = (np.arange(nx) + 0.5) * prm.dx
    cos, tan = math.cos(prm.theta), math.tan(prm.theta)

    # Slices: grain mass and momentum flux per unit length
    mass = np.bincount(ix, prm.rho_bulk * alpha * V, nx) / prm.dx
    momentum_flux = np.bincount(ix, prm.rho_bulk * alpha * u2 * V, nx) / prm.dx
    if (mass <= 0).any():
        raise foamio.FoamOutputError(f"{d}: a slice of the chute holds no grains")
    acceleration = np.gradient(momentum_flux, prm.dx) / mass
    mu_momentum = tan - acceleration / (prm.g * cos)

    # Columns: depth h = ∫ α dz and the surface velocity, u half a cell below z = h
    # (interpolated in the column: continuous as h moves across cells)
    column = ix * ny + iy
    dz = prm.dz(C[:, 2])
    depth = np.bincount(column, alpha * dz, nx * ny)
    u_surface = np.empty(nx * ny)
    order = np.lexsort((C[:, 2], column))
    bounds = np.searchsorted(column[order], np.arange(nx * ny + 1))
    for c in range(nx * ny):
        cells = order[bounds[c]:bounds[c + 1]]
        if len(cells) == 0:
            raise foamio.FoamOutputError(f"{d}: column {c} of the chute has no cells")
        z_c = C[cells, 2]
        top = np.searchsorted(z_c + 0.5 * dz[cells], depth[c]).clip(0, len(cells) - 1)
        z_probe = depth[c] - 0.5 * float(dz[cells][top])    # the cell holding z = h
        u_surface[c] = np.interp(z_probe, z_c, U[cells, 0])
    depth = depth.reshape(nx, ny)
    u_surface = u_surface.reshape(nx, ny)
    centre = [ny // 2 - 1, ny // 2] if ny % 2 == 0 else [ny // 2]

    def centreline(f: np.ndarray) -> np.ndarray:
        return f[:, centre].mean(axis=1)

    u_s = centreline(u_surface)
    mu_surface = tan - u_s * np.gradient(u_s, prm.dx) / (prm.g * cos)

    # Stresses on the base and the side walls, summed over each slice
    cf_base, cf_wall = run.cf_base, run.cf_wall
    tau_base, tau_wall, p_base = run.tau_base, run.tau_wall, run.p_base
    ib = _index(cf_base[:, 0], prm.dx, nx, "x")
    iw = _index(cf_wall[:, 0], prm.dx, nx, "x")
    area_base = prm.dx * prm.dy
    area_wall = prm.dx * prm.dz(cf_wall[:, 2])
    normal_force = np.bincount(ib, p_base * area_base, nx)
    basal_shear = np.bincount(ib, tau_base[:, 0] * area_base, nx)
    wall_shear = np.bincount(iw, tau_wall[:, 0] * area_wall, nx)
    mu_base = basal_shear / normal_force
    mu_walls = wall_shear / normal_force
    mu_stress = mu_base + mu_walls

    interior = (x > INTERIOR[0] * prm.L) & (x < (1 - INTERIOR[1]) * prm.L)
    difference = np.abs(mu_stress - mu_momentum)[interior]
    fluxes, diag = run.fluxes, run.diag
    mass_in, mass_out, volume_change, window, history = mass_fluxes(fluxes, diag, prm, float(t))

    result = ChuteResult(
        time=float(t), window=window, averaged=averaged, mass_in=mass_in, mass_out=mass_out,
        flux_imbalance=mass_out / mass_in - 1, volume_change=volume_change,
        volume_balance=volume_balance(fluxes, diag),
        mu_max_difference=float(difference.max()), mu_mean_difference=float(difference.mean()),
        u_surface_outlet=float(u_s[-1]), depth_outlet=float(centreline(depth)[-1]),
    )
    along = pd.DataFrame({
        "x": x, "depth_centre": centreline(depth), "depth_mean": depth.mean(axis=1),
        "u_surface_centre": u_s, "u_surface_wall": u_surface[:, [0, -1]].mean(axis=1),
        "u_surface_mean": u_surface.mean(axis=1),
        "u_depth_mean": np.bincount(ix, prm.rho_bulk * alpha * U[:, 0] * V, nx) / prm.dx / mass,
        "mu_stress": mu_stress, "mu_base": mu_base, "mu_walls": mu_walls,
        "mu_momentum": mu_momentum, "mu_surface": mu_surface, "interior": interior,
    })
    y = (np.arange(ny) + 0.5) * prm.dy
    across = pd.DataFrame({"y": y, **{f"u_surface_x{s:g}L": u_surface[min(int(s * nx), nx - 1)]
                                      for s in WIDTH_STATIONS}})
    return result, {"along": along, "across": across, "fluxes": history}


def evaluate(case: str | Path, time: str | None = None) -> tuple[ChuteResult, dict[str, pd.DataFrame]]:
    """Profiles along and across the chute at one time (latest by default), and the flux
    balance."""
    return measure(read_chute(case, time))


Evaluation = tuple[ChuteResult, dict[str, pd.DataFrame]]


class Chute(CaseValidation[ChuteFields, Evaluation]):
    """The chute's effective friction from the stresses against the momentum balance, and
    its outflow against its inflow."""

    title = "Holyoake & McElwaine chute: surface velocity, depth and effective friction"

    @classmethod
    def add_arguments(cls, parser: argparse.ArgumentParser) -> None:
        parser.add_argument("--time", default=None, help="the time of the fields (latest)")
        parser.add_argument("--mu-tolerance", type=float, default=MU_TOLERANCE,
                            help="largest |mu_stress - mu_momentum| in the interior "
                                 f"(default {MU_TOLERANCE:g})")
        parser.add_argument("--flux-tolerance", type=float, default=FLUX_TOLERANCE,
                            help=f"largest |outflow/inflow - 1| (default {FLUX_TOLERANCE:g})")

    def read(self, case: Path) -> ChuteFields:
        return read_chute(case, self.options.time)

    def evaluate(self, run: ChuteFields) -> Evaluation:
        return measure(run)

    def checks(self, run: ChuteFields, result: Evaluation) -> list[report.Check]:
        r = result[0]
        return [report.Check("max |mu_stress - mu_momentum| in the interior",
                             r.mu_max_difference, self.options.mu_tolerance),
                report.Check("|outflow/inflow - 1|", r.flux_imbalance,
                             self.options.flux_tolerance)]

    def figures(self, run: ChuteFields, result: Evaluation, out: Path) -> list[Path]:
        from ..plots import figures

        r, tables = result
        prm = run.prm
        along, across = tables["along"], tables["across"]
        x = along["x"].to_numpy()
        return [figures.plot_chute(
            x,
            {"centreline": along["u_surface_centre"], "wall cells": along["u_surface_wall"],
             "width average": along["u_surface_mean"],
             "mean over the cross-section": along["u_depth_mean"]},
            {"from the stresses (base + walls)": along["mu_stress"],
             "base alone": along["mu_base"],
             "momentum balance tanθ − Du/Dt/(g cosθ)": along["mu_momentum"],
             "from the surface velocity": along["mu_surface"]},
            (across["y"].to_numpy(),
             {c.removeprefix("u_surface_x").replace("L", " L"): across[c] for c in across.columns[1:]}),
            {"centreline": along["depth_centre"], "width average": along["depth_mean"]},
            prm.L, prm.W, math.tan(prm.theta), (prm.mu_s, prm.mu_2), INTERIOR, out / "chute.png",
            title=(f"Chute at θ = {math.degrees(prm.theta):g}°, q = {prm.q:g} kg/s, "
                   f"W = {prm.W:g} m, μw = {prm.mu_wall:g}, {prm.nx} × {prm.ny} × "
                   f"{prm.nz_in + prm.nz_air} cells, "
                   + (f"averaged over {r.window[0]:g}–{r.window[1]:g} s" if r.averaged
                      else f"t = {r.time:g} s")))]

    def write(self, run: ChuteFields, result: Evaluation, checks: Sequence[report.Check],
              figures: Sequence[Path], out: Path) -> None:
        r, tables = result
        prm = run.prm
        out.mkdir(exist_ok=True)
        tables["along"].to_csv(out / "along.csv", index=False)
        tables["across"].to_csv(out / "across.csv", index=False)
        summary = pd.DataFrame([{
            "time [s]": r.time, "window start [s]": r.window[0],
            "time-averaged fields": r.averaged, "inflow [kg/s]": r.mass_in,
            "outflow [kg/s]": r.mass_out, "outflow/inflow - 1": r.flux_imbalance,
            "granular volume change over the window": r.volume_change,
            "volume balance error, whole run": r.volume_balance,
            "max |mu_stress - mu_momentum| (interior)": r.mu_max_difference,
            "mean |mu_stress - mu_momentum| (interior)": r.mu_mean_difference,
            "surface velocity at the outlet [m/s]": r.u_surface_outlet,
            "depth at the outlet [m]": r.depth_outlet,
        }])
        summary.to_csv(out / "summary.csv", index=False)
        report.write_markdown_report(
            out / "report.md", "Holyoake & McElwaine chute: surface velocity and effective friction",
            tables=[("Flux balance and the two effective friction coefficients", summary),
                    ("Acceptance", report.checks_table(checks))],
            figures=[("(a) surface velocities, (b) effective friction, (c) across the width, "
                      "(d) depth", png.name) for png in figures],
            notes=[f"Fluxes averaged over {r.window[0]:g}–{r.window[1]:g} s; fields "
                   + ("time-averaged over the same window (fieldAverage)" if r.averaged
                      else "of one time") + f"; μ compared on "
                   f"{INTERIOR[0]:.0%}–{1 - INTERIOR[1]:.0%} of the chute.",
                   "μ_momentum leaves out the depth-integrated pressure gradient (≈ dh/dx): it "
                   "differs from μ_stress by that much where the depth changes.",
                   (f"tanθ = {math.tan(prm.theta):.3f} > μ2 = {prm.mu_2:g}: the base alone cannot "
                    "hold a steady uniform flow; the walls add μw h/W."
                    if math.tan(prm.theta) > prm.mu_2 else
                    f"tanθ = {math.tan(prm.theta):.3f} < μ2 = {prm.mu_2:g}: a steady uniform flow "
                    "exists, with μ(I) = tanθ − μw h/W at the base.")])

    def summary(self, run: ChuteFields, result: Evaluation) -> str:
        r = result[0]
        window = ("averaged from " + format(r.window[0], "g") + " s" if r.averaged
                  else "not averaged")
        return (f"t {r.time:g} s ({window}): inflow {r.mass_in:.4g} kg/s, outflow "
                f"{r.mass_out:.4g} kg/s ({r.flux_imbalance:+.2%}), volume balance "
                f"{r.volume_balance:.1e}; |mu_stress - "
                f"mu_momentum| max {r.mu_max_difference:.4f}, mean "
                f"{r.mu_mean_difference:.4f} (interior); at the outlet u_s "
                f"{r.u_surface_outlet:.3f} m/s, depth {r.depth_outlet * 1e3:.2f} mm")
