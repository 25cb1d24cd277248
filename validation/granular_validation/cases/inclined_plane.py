"""The rough inclined plane (the inclinedPlane tutorial) against the Bagnold solution.

``granular-validate check inclined_plane CASE [--time T] [--tolerance TOL] [--no-plot]``
(the tutorial's ``runValidation inclined_plane``).

Reads the case's ``system/caseSettings`` and the ``profile`` sets of the latest (or
given) time, compares u(z), p(z) and I(z) in the granular layer with the steady Bagnold
solution (GDR MiDi 2004, with the ambient air's buoyancy: the solver's grain pressure
excludes the air's hydrostatic pressure), writes ``<case>/validation/profiles.png``, a
``report.md``, ``errors.csv`` and ``checks.csv``, and prints the errors. It exits 1 when
the relative L2 error of u exceeds the tolerance (:data:`U_L2_TOLERANCE`, or
``--tolerance``): a run that has not settled, or a case whose settings changed since it
ran, fails.

A layer of the nonlocal fluidity (``rheology nonlocalFluidity``) is held instead to its
h_stop (:class:`NonlocalLayer`): below it the layer stops, above it flows, and a thick one
moves as its local law's Bagnold layer less the base's boundary layer.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from ..core import compare, foamio, report
from ..core.caseinfo import friction_law, read_case_settings
from ..physics.bagnold import (bagnold_pressure, bagnold_surface_velocity, bagnold_velocity,
                               cap_creep_surface_velocity, inertial_number_on_slope)
from ..physics.ngf import bagnold_velocity_of_law, ngf_h_stop, ngf_thick_layer_deficit
from .base import CaseValidation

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
    I_theta = inertial_number_on_slope(theta, law)
    params = dict(
        h=float(settings["h"]), theta=theta, d=float(settings["d"]),
        rho_s=float(settings["rhoS"]), phi=float(settings["phi"]),
        g=float(settings["g0"]), rho_ambient=float(settings.get("rhoAir", 0.0)),
    )
    return I_theta, params


def cap_creep(settings: dict[str, float | str]) -> float:
    """Surface velocity of a layer below atan(mus) held only by the viscosity cap, for a
    case's caseSettings (theta, h, rhoS, phi, g0, etaMax, rhoAir):
    cap_creep_surface_velocity."""
    return cap_creep_surface_velocity(
        theta=math.radians(float(settings["theta"])), h=float(settings["h"]),
        rho_s=float(settings["rhoS"]), phi=float(settings["phi"]), g=float(settings["g0"]),
        eta_max=float(settings["etaMax"]), rho_ambient=float(settings.get("rhoAir", 0.0)))


@dataclass(frozen=True)
class Layer:
    """A run of the inclined plane: its settings and the profile it wrote at one time."""

    case: Path
    settings: dict[str, float | str]
    time: str
    profile: pd.DataFrame


def read_layer(case: str | Path, time: str | None = None) -> Layer:
    """The settings of ``case`` and its ``profile`` sets at ``time`` (latest by default)."""
    case = Path(case)
    settings = read_case_settings(case)
    profile = foamio.read_sets(case, "profile", time=time)
    t_used = time if time is not None else foamio.latest_time(case / "postProcessing" / "profile")
    return Layer(case, settings, t_used, profile)


def compare_with_bagnold(layer: Layer) -> tuple[InclinedPlaneResult, pd.DataFrame]:
    """The errors of the layer's profile against the Bagnold solution, and the profile
    beside the solution (z, u, p, I and their exact values)."""
    case, settings, profile = layer.case, layer.settings, layer.profile
    I_theta, prm = bagnold_reference(settings)
    z = profile["z"].to_numpy()
    layer_ = z < prm["h"]
    if layer_.sum() < 2:
        raise foamio.FoamOutputError(f"{case}: fewer than 2 samples inside the layer")
    z = z[layer_]
    u = profile["U_0"].to_numpy()[layer_]
    p = profile["pGrain"].to_numpy()[layer_]
    I = profile["I"].to_numpy()[layer_]

    u_ex = bagnold_velocity(z, I_theta=I_theta, **prm)
    p_ex = bagnold_pressure(
        z, h=prm["h"], theta=prm["theta"], rho_s=prm["rho_s"], phi=prm["phi"], g=prm["g"],
        rho_ambient=prm["rho_ambient"])
    I_ex = np.full_like(z, I_theta)

    result = InclinedPlaneResult(
        time=float(layer.time), nz=int(settings["nz"]),
        u_l2=compare.relative_l2(u, u_ex), u_max=compare.max_relative_error(u, u_ex),
        p_l2=compare.relative_l2(p, p_ex), I_l2=compare.relative_l2(I, I_ex),
        u_surface=float(u[-1]),
        u_surface_exact=float(bagnold_surface_velocity(
            prm["h"], theta=prm["theta"], d=prm["d"], rho_s=prm["rho_s"], phi=prm["phi"],
            g=prm["g"], I_theta=I_theta, rho_ambient=prm["rho_ambient"])),
    )
    table = pd.DataFrame({"z": z, "u": u, "u_exact": u_ex, "p": p, "p_exact": p_ex,
                          "I": I, "I_exact": I_ex})
    return result, table


def evaluate(case: str | Path, time: str | None = None) -> tuple[InclinedPlaneResult, pd.DataFrame]:
    """Compare the profile of ``case`` at ``time`` (latest by default) with Bagnold."""
    return compare_with_bagnold(read_layer(case, time))


Evaluation = tuple[InclinedPlaneResult, pd.DataFrame]


class InclinedPlane(CaseValidation[Layer, Evaluation]):
    """u(z), p(z) and I(z) of a local mu(I) layer against the steady Bagnold solution."""

    title = "Rough inclined plane against the steady Bagnold solution"

    @classmethod
    def add_arguments(cls, parser: argparse.ArgumentParser) -> None:
        parser.add_argument("--time", default=None, help="the time of the profile (latest)")
        parser.add_argument("--tolerance", type=float, default=U_L2_TOLERANCE,
                            help=f"largest relative L2 error of u (default {U_L2_TOLERANCE:g})")

    @classmethod
    def for_case(cls, case: Path, options: argparse.Namespace) -> CaseValidation:
        """A layer of the nonlocal fluidity is held to its h_stop (:class:`NonlocalLayer`)."""
        if str(read_case_settings(case).get("rheology", "localMuI")) == "nonlocalFluidity":
            return NonlocalLayer(options)
        return cls(options)

    def read(self, case: Path) -> Layer:
        return read_layer(case, self.options.time)

    def evaluate(self, run: Layer) -> Evaluation:
        return compare_with_bagnold(run)

    def checks(self, run: Layer, result: Evaluation) -> list[report.Check]:
        return [report.Check("relative L2 error of u against Bagnold", result[0].u_l2,
                             self.options.tolerance)]

    def figures(self, run: Layer, result: Evaluation, out: Path) -> list[Path]:
        from ..plots import figures  # matplotlib only when plotting

        errors, table = result
        return [figures.plot_profiles(
            table["z"].to_numpy(),
            {"u [m/s]": table["u"].to_numpy(), "p [Pa]": table["p"].to_numpy(),
             "I": table["I"].to_numpy()},
            {"u [m/s]": table["u_exact"].to_numpy(), "p [Pa]": table["p_exact"].to_numpy(),
             "I": table["I_exact"].to_numpy()},
            out / "profiles.png",
            title=(f"Inclined plane, nz = {errors.nz}, t = {errors.time:g} s: "
                   "granularInterFoam vs Bagnold"))]

    def write(self, run: Layer, result: Evaluation, checks: Sequence[report.Check],
              figures: Sequence[Path], out: Path) -> None:
        r = result[0]
        errors = pd.DataFrame([{
            "nz": r.nz, "time [s]": r.time, "L2(u)": r.u_l2,
            "max(u)": r.u_max, "L2(p)": r.p_l2, "L2(I)": r.I_l2,
            "u(h) [m/s]": r.u_surface, "u(h) exact [m/s]": r.u_surface_exact,
        }])
        out.mkdir(exist_ok=True)
        errors.to_csv(out / "errors.csv", index=False)
        report.write_markdown_report(
            out / "report.md", "Rough inclined plane: steady Bagnold flow",
            tables=[("Relative errors against the Bagnold solution (GDR MiDi 2004)", errors),
                    ("Acceptance", report.checks_table(checks))],
            figures=[("u, p and I across the depth", png.name) for png in figures],
            notes=["The analytic solution includes the air's buoyancy: the grain pressure is "
                   "(phi rhoS - rhoAir) g cos(theta) (h - z).",
                   "The local mu(I) rheology predicts flow for any depth once tan(theta) > mus: "
                   "it has no hstop (Pouliquen 1999; doc/theory.md)."],
        )

    def summary(self, run: Layer, result: Evaluation) -> str:
        r = result[0]
        return (f"nz {r.nz}, t {r.time:g} s: relative L2 error of u {r.u_l2:.3e}, "
                f"max {r.u_max:.3e}, p {r.p_l2:.3e}, I {r.I_l2:.3e}; "
                f"u(h) {r.u_surface:.5f} m/s (exact {r.u_surface_exact:.5f})")


#: The nonlocal layer's surface velocity against its local law's Bagnold velocity, less
#: the leading-order deficit of the base's boundary layer (physics.ngf.ngf_thick_layer_deficit),
#: from h = NONLOCAL_THICK h_stop on: within this relative tolerance (measured -1.0 % at
#: 20 d, 25 deg; the formula is first order in h_stop/h)
NONLOCAL_RATIO_TOLERANCE = 0.03
NONLOCAL_THICK = 5.0


@dataclass(frozen=True)
class NonlocalResult:
    """A nonlocal layer's surface velocity against its h_stop and its local law."""

    time: float
    h_stop: float
    u_surface: float
    creep: float
    #: u(h) over the Bagnold velocity of the local law (above h_stop), and the leading
    #: order 1 - deficit it is held to (from NONLOCAL_THICK h_stop on); NaN where not used
    ratio: float
    expected: float


class NonlocalLayer(CaseValidation[Layer, NonlocalResult]):
    """A layer of the nonlocal fluidity: below h_stop it stops (its surface velocity falls
    to the viscosity cap's creep); above it flows, and from NONLOCAL_THICK h_stop on its
    surface velocity is its local law's Bagnold velocity less the base's boundary-layer
    deficit (doc/theory.md §2.6, doc/validation.md)."""

    title = "Nonlocal fluidity on the rough inclined plane: h_stop and the thick-layer limit"

    def read(self, case: Path) -> Layer:
        return read_layer(case, self.options.time)

    def evaluate(self, run: Layer) -> NonlocalResult:
        settings = run.settings
        theta, h, d = (math.radians(float(settings["theta"])), float(settings["h"]),
                       float(settings["d"]))
        A, mus = float(settings["A"]), float(settings["mus"])
        z = run.profile["z"].to_numpy()
        u_surface = float(run.profile["U_0"].to_numpy()[z < h][-1])
        h_stop = float(ngf_h_stop(theta, A=A, d=d, mus=mus)) if math.tan(theta) > mus \
            else math.inf
        ratio = expected = math.nan
        if h >= h_stop:
            law = str(settings.get("localFluidity", "linear"))
            ratio = u_surface / bagnold_velocity_of_law(h, settings, law)
            if h >= NONLOCAL_THICK * h_stop:
                expected = 1 - ngf_thick_layer_deficit(theta, h=h, A=A, d=d, mus=mus)
        return NonlocalResult(float(run.time), h_stop, u_surface, cap_creep(settings), ratio,
                              expected)

    def checks(self, run: Layer, result: NonlocalResult) -> list[report.Check]:
        r = result
        if float(run.settings["h"]) < r.h_stop:
            return [report.Check("below h_stop: u(h) at most 10 times the cap's creep",
                                 bool(r.u_surface <= 10 * r.creep))]
        checks = [report.Check("above h_stop: u(h) above 10 times the cap's creep",
                               bool(r.u_surface > 10 * r.creep))]
        if math.isfinite(r.expected):
            checks.append(report.Check(
                "u(h)/u_Bagnold against 1 - (3/pi)(3 - sqrt 3) h_stop/h, relative",
                r.ratio / r.expected - 1, NONLOCAL_RATIO_TOLERANCE))
        return checks

    def summary(self, run: Layer, result: NonlocalResult) -> str:
        r, s = result, run.settings
        h, d = float(s["h"]), float(s["d"])
        law = str(s.get("localFluidity", "linear"))
        lines = [f"nonlocal fluidity ({law}), t {r.time:g} s: h = {h / d:.3g} d, h_stop = "
                 f"{r.h_stop / d:.3g} d; u(h) {r.u_surface:.5g} m/s (the cap's creep "
                 f"{r.creep:.3g} m/s)"]
        if math.isfinite(r.expected):
            lines.append(f"u(h)/u_Bagnold of the local law {r.ratio:.4f}, leading-order "
                         f"1 - 1.211 h_stop/h = {r.expected:.4f}")
        return "\n".join(lines)
