"""The analysis of the tensorial mu(I) study (:mod:`granular_validation.dem.tensor_study`):
the DEM cross-sections measured against the plane-shear calibration, the continuum on the
same sections, the tables, figures and report.

At every grid point of a section with enough shear (:func:`section_points`):

1. the misalignment of the stress deviator with ``D'``, and of the shear traction with the
   velocity gradient (:mod:`granular_validation.core.tensors`);
2. the projected ``mu = tr(s D')/(p |D'|)`` (``|D'| = gamma_dot``) against ``I``, and
   against the plane-shear fit ``mu(I)`` within the point's and the fit's combined error;
3. ``N1/p`` and ``N2/p`` in the shear frame;
4. ``phi`` against the plane-shear ``phi(I)``;
5. where a point departs: its distances to the walls, the base and the surface in ``d``,
   the nonlocal length ``xi = A d / sqrt|mu - mus|`` and the granular temperature.

The continuum (:func:`continuum_variants`): the ``SSH3D`` tutorial, a cross-section periodic
along the flow between Coulomb walls, on each DEM channel's width, depth and angle, the
walls' friction measured in the DEM, the plane-shear Jop-Pouliquen and ``phi(I)`` fits
(``doc/dem-fits.json``), locally and with the nonlocal fluidity at the amplitude the DEM's
h_stop asks for (:data:`A_NONLOCAL`), at the glass-bead one (:data:`A_GLASS`) and at a
weaker one (:data:`A_LOW`); and, locally, with the channels' own mu(I)
(:func:`channel_fit`), which tells a law's coefficients from what a local law cannot do.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import numpy.typing as npt
import pandas as pd
from scipy.interpolate import RegularGridInterpolator

from ..core import foamio, paths, report, steady
from ..core.caseinfo import read_case_settings
from ..core.run import Variant, run_missing
from . import calibration, cross_section, runs as dem
from .analysis import continuum_steady
from .tensor_plan import TensorPlan, case_of, section_path

FloatArray = npt.NDArray[np.float64]

#: The plane-shear calibration of this material (the DEM calibration study's fits)
FITS_FILE = paths.DOC_DIR / "dem-fits.json"
#: Its points, drawn with the sections' on the mu(I) figure
SHEAR_POINTS_FILE = paths.DOC_DIR / "dem-shear-points.csv"
#: The continuum cross-section: a channel periodic along the flow between Coulomb walls
CONTINUUM_TUTORIAL = paths.TUTORIALS_DIR / "SSH3D"
#: The nonlocal amplitude that puts the DEM's h_stop(24 deg) at the middle of its bracket
#: (doc/validation.md, the DEM calibration)
A_NONLOCAL = 1.09
#: The glass-bead amplitude of Henann & Kamrin (PNAS 110, 6730, 2013), an alternative
A_GLASS = 0.48
#: A weaker nonlocality still, between the glass-bead one and the local law
A_LOW = 0.25
#: The continuum runs of each section: (tag, rheology, friction law's origin, A)
CONTINUUM_RUNS = (("local", "localMuI", "planeShear", None),
                  ("localChannelFit", "localMuI", "channels", None),
                  ("nonlocal", "nonlocalFluidity", "planeShear", A_NONLOCAL),
                  ("nonlocalGlassA", "nonlocalFluidity", "planeShear", A_GLASS),
                  ("nonlocalLowA", "nonlocalFluidity", "planeShear", A_LOW))
#: The bulk: at least this far [d] from the walls, the base and the free surface
MARGIN = 3.0
#: Enough shear: I resolved to this relative standard error, and above I_MIN
I_RESOLVED, I_MIN = 0.25, 1e-3
#: A point falls on mu(I) when within this many combined standard errors
N_SIGMA = 2.0
#: Secondary flow: the largest cross-stream speed in the bulk (where it exceeds three of its
#: standard errors) over the largest downstream speed, above which a flow is not
#: unidirectional
SECONDARY = 0.02


# ---------------------------------------------------------------------------------------
# 1. The DEM sections against the plane-shear calibration
# ---------------------------------------------------------------------------------------

def load_fits(path: Path = FITS_FILE) -> dict[str, calibration.Fit]:
    """The Jop-Pouliquen and phi(I) fits of the calibration study."""
    raw = json.loads(Path(path).read_text())
    return {key: calibration.Fit.from_dict(raw[key]) for key in ("JopPouliquen", "phi")}


def surface_height(sec: cross_section.Section, fraction: float = 0.5) -> FloatArray:
    """The free surface of each column: the lowest height above 2 d where phi falls below
    ``fraction`` of the column's largest value (linear interpolation)."""
    out = np.full(sec.y.size, np.nan)
    for j in range(sec.y.size):
        col = sec.phi[:, j]
        level = fraction * np.nanmax(col)
        above = np.where((sec.z > 2 * sec.d) & (col < level))[0]
        if above.size:
            k = above[0]
            z0, z1, p0, p1 = sec.z[k - 1], sec.z[k], col[k - 1], col[k]
            out[j] = z0 + (p0 - level) / (p0 - p1) * (z1 - z0)
    return out


def _fit_sigma(fit: calibration.Fit, I: FloatArray) -> FloatArray:
    """The standard error of the fitted law at I from its parameters' errors (independent,
    by finite differences)."""
    var = np.zeros_like(I)
    for name, err in fit.errors.items():
        if not math.isfinite(err) or err == 0:
            continue
        step = 1e-6 * max(abs(fit.params[name]), 1e-12)
        hi = dict(fit.params, **{name: fit.params[name] + step})
        deriv = (calibration.evaluate(fit.law, I, hi) - fit(I)) / step
        var += (deriv * err) ** 2
    return np.sqrt(var)


def section_points(sec: cross_section.Section, fits: dict[str, calibration.Fit],
                   A: float = A_NONLOCAL, g: float = 9.81,
                   theta: float = math.nan) -> pd.DataFrame:
    """Every grid point inside the layer with its measures, distances and the calibration's
    prediction; columns ``sheared`` (enough shear), ``bulk`` (:data:`MARGIN` from the
    walls, the base and the surface) and ``on_law`` (mu within :data:`N_SIGMA` errors);
    with the angle ``theta`` [deg], ``balance_x``, the residual of the steady momentum
    balance along the flow, ``d sigma_xy/dy + d sigma_xz/dz + rho g sin(theta)``, over
    ``rho g sin(theta)``."""
    m = sec.measures()
    s_ = sec.stress
    with np.errstate(invalid="ignore", divide="ignore"):
        weight = sec.rho * g * math.sin(math.radians(theta))
        balance = (np.gradient(s_[..., 0, 1], sec.y, axis=1)
                   + np.gradient(s_[..., 0, 2], sec.z, axis=0) + weight) / weight
    d = sec.d
    zs = surface_height(sec)
    Y, Z = np.meshgrid(sec.y, sec.z)
    ZS = np.broadcast_to(zs, Y.shape)
    inside = Z < ZS
    mu_fit, phi_fit = fits["JopPouliquen"], fits["phi"]
    I = m["I"]
    with np.errstate(invalid="ignore", divide="ignore"):
        Ipos = np.where(I > 0, I, np.nan)
        law = mu_fit(Ipos)
        slope = (mu_fit(Ipos * (1 + 1e-6)) - law) / (Ipos * 1e-6)
        sigma = np.sqrt(sec.err["mu"] ** 2 + (slope * sec.err["I"]) ** 2
                        + _fit_sigma(mu_fit, Ipos) ** 2)
        sheared = (I > I_MIN) & (sec.err["I"] < I_RESOLVED * I) & np.isfinite(m["mu"])
        xi = A / np.sqrt(np.abs(m["mu"] - mu_fit.params["mus"]))
    wall = np.minimum(Y, sec.width - Y) / d
    base, below = Z / d, (ZS - Z) / d
    bulk = (wall >= MARGIN) & (base >= MARGIN) & (below >= MARGIN)
    table = pd.DataFrame({
        "y/d": Y.ravel() / d, "z/d": Z.ravel() / d, "wall/d": wall.ravel(),
        "base/d": base.ravel(), "surface/d": below.ravel(),
        "u": m["u"].ravel(), "u_err": sec.err["u"].ravel(),
        "uy": sec.velocity[..., 1].ravel(), "uz": sec.velocity[..., 2].ravel(),
        "cross_err": np.hypot(sec.err.get("uy", np.full(I.shape, np.nan)),
                              sec.err.get("uz", np.full(I.shape, np.nan))).ravel(),
        "p": m["p"].ravel(), "I": I.ravel(), "I_err": sec.err["I"].ravel(),
        "mu": m["mu"].ravel(), "mu_err": sec.err["mu"].ravel(),
        "mu_magnitude": m["mu_magnitude"].ravel(),
        "angle": m["angle"].ravel(), "angle_err": sec.err["angle"].ravel(),
        "shear_angle": m["shear_angle"].ravel(),
        "shear_angle_err": sec.err["shear_angle"].ravel() if "shear_angle" in sec.err
        else np.full(I.size, np.nan),
        "N1": m["N1"].ravel(), "N2": m["N2"].ravel(),
        "phi": sec.phi.ravel(), "phi_err": sec.err["phi"].ravel(),
        "T/gd": (m["T"] / (g * d)).ravel(), "divergence": m["divergence"].ravel(),
        "mu_law": law.ravel(), "sigma": sigma.ravel(), "phi_law": phi_fit(Ipos).ravel(),
        "xi/d": xi.ravel(), "balance_x": balance.ravel(),
        "inside": inside.ravel(), "sheared": (sheared & inside).ravel(),
        "bulk": (bulk & inside).ravel(),
    })
    table["on_law"] = np.abs(table["mu"] - table["mu_law"]) <= N_SIGMA * table["sigma"]
    return table


def section_summary(name: str, pts: pd.DataFrame) -> dict[str, float | str | int]:
    """The numbers of one section: over the sheared bulk, and over every sheared point."""
    sb = pts[pts["sheared"] & pts["bulk"]]
    sh = pts[pts["sheared"]]
    rel = (sb["mu"] - sb["mu_law"]) / sb["mu_law"]
    off = sh[~sh["on_law"]]
    inside = pts[pts["inside"] & pts["bulk"]]
    u_max = float(np.nanmax(np.abs(pts.loc[pts["inside"], "u"])))
    cross_all = np.hypot(inside["uy"], inside["uz"])
    # a cross-stream velocity counts where it exceeds three of its standard errors
    significant = cross_all > 3.0 * inside["cross_err"]
    cross = cross_all[significant] if significant.any() else pd.Series([0.0])
    return {
        "case": name, "points_sheared": int(len(sh)), "points_bulk": int(len(sb)),
        "angle_max_bulk": float(sb["angle"].max()) if len(sb) else math.nan,
        "angle_median_bulk": float(sb["angle"].median()) if len(sb) else math.nan,
        "angle_err_median_bulk": float(sb["angle_err"].median()) if len(sb) else math.nan,
        "angle_max_sheared": float(sh["angle"].max()) if len(sh) else math.nan,
        "shear_angle_max_bulk": float(sb["shear_angle"].max()) if len(sb) else math.nan,
        "shear_angle_median_bulk": float(sb["shear_angle"].median()) if len(sb) else math.nan,
        "shear_angle_err_median_bulk": float(sb["shear_angle_err"].median()) if len(sb) else math.nan,
        "N1_std_bulk": float(sb["N1"].std()) if len(sb) else math.nan,
        "N2_std_bulk": float(sb["N2"].std()) if len(sb) else math.nan,
        "angle_from_N_bulk": float(np.degrees(np.arctan(np.median(np.sqrt(
            (sb["N1"] ** 2 + sb["N2"] ** 2 + (sb["N1"] + sb["N2"]) ** 2) / 3)
            / (np.sqrt(2) * sb["mu"]))))) if len(sb) else math.nan,
        "balance_x_bulk": float(sb["balance_x"].mean()) if len(sb) else math.nan,
        "mu_rel_rms_bulk": float(np.sqrt(np.mean(rel ** 2))) if len(sb) else math.nan,
        "mu_rel_mean_bulk": float(rel.mean()) if len(sb) else math.nan,
        "on_law_bulk": float(sb["on_law"].mean()) if len(sb) else math.nan,
        "on_law_sheared": float(sh["on_law"].mean()) if len(sh) else math.nan,
        "N1_bulk": float(sb["N1"].mean()) if len(sb) else math.nan,
        "N2_bulk": float(sb["N2"].mean()) if len(sb) else math.nan,
        "phi_rel_rms_bulk": float(np.sqrt(np.mean(((sb["phi"] - sb["phi_law"])
                                                   / sb["phi_law"]) ** 2))) if len(sb) else math.nan,
        "I_range_bulk": (f"{sb['I'].min():.3g}-{sb['I'].max():.3g}" if len(sb) else ""),
        "off_law_wall_median": float(off["wall/d"].median()) if len(off) else math.nan,
        "off_law_base_median": float(off["base/d"].median()) if len(off) else math.nan,
        "off_law_xi_median": float(off["xi/d"].median()) if len(off) else math.nan,
        "on_law_xi_median": float(sh.loc[sh["on_law"], "xi/d"].median()) if len(sh) else math.nan,
        "secondary": float(np.nanmax(cross) / u_max) if u_max > 0 else math.nan,
        "secondary_share": float(significant.mean()) if len(inside) else math.nan,
        "unidirectional": bool(np.nanmax(cross) < SECONDARY * u_max),
    }


def failure_zones(pts: pd.DataFrame, bins: tuple[float, ...] = (0, 1, 2, 3, 5, 8, 1e9)
                  ) -> pd.DataFrame:
    """The share of sheared points on the law by distance to the nearest boundary (walls,
    base or surface), in ``d``: where mu(I) fails."""
    sh = pts[pts["sheared"]].copy()
    sh["boundary/d"] = sh[["wall/d", "base/d", "surface/d"]].min(axis=1)
    sh["band"] = pd.cut(sh["boundary/d"], bins=list(bins), right=False)
    g = sh.groupby("band", observed=True)
    return pd.DataFrame({"points": g.size(), "on_law": g["on_law"].mean(),
                         "mu_rel_mean": g.apply(lambda t: float(((t["mu"] - t["mu_law"])
                                                                 / t["mu_law"]).mean())),
                         "angle_median": g["angle"].median(),
                         "xi_median": g["xi/d"].median(),
                         "T_median": g["T/gd"].median()}).reset_index()


# ---------------------------------------------------------------------------------------
# 2. The continuum on the same sections
# ---------------------------------------------------------------------------------------

def channel_fit(points: dict[str, pd.DataFrame], minimum: int = 20) -> calibration.Fit | None:
    """The Jop-Pouliquen law fitted to the sheared bulk points of every section at once
    (weighted by their errors): the channels' own mu(I), against which the plane-shear
    law's departures are measured; None with fewer than ``minimum`` points."""
    bulk = pd.concat([p[p["sheared"] & p["bulk"]] for p in points.values()])
    if len(bulk) < minimum:
        return None
    sigma = np.maximum(bulk["mu_err"].to_numpy(float), 1e-3)
    return calibration.fit_jop_pouliquen(bulk["I"].to_numpy(float), bulk["mu"].to_numpy(float),
                                         sigma)


def continuum_variants(plan: TensorPlan, runs: pd.DataFrame,
                       sections: dict[str, cross_section.Section],
                       points: dict[str, pd.DataFrame],
                       fits: dict[str, calibration.Fit],
                       channels: calibration.Fit | None = None) -> list[Variant]:
    """The SSH3D runs of each DEM section (:data:`CONTINUUM_RUNS`): its width, its angle,
    the DEM walls' friction, phi of the phi(I) fit at the median bulk I of the section's
    ``points`` (:func:`section_points`) and the depth that holds the DEM's grains at that
    phi; the plane-shear Jop-Pouliquen law, or
    the channels' own (``channels``, :func:`channel_fit`), locally; the nonlocal
    fluidity at three amplitudes."""
    out = []
    for task in plan.ordered():
        if task.name not in sections:
            continue
        row = runs.set_index("name").loc[task.name]
        sec = sections[task.name]
        pts = points[task.name]
        sb = pts[pts["sheared"] & pts["bulk"]]
        I_bulk = float(sb["I"].median()) if len(sb) else float(pts.loc[pts["sheared"], "I"].median())
        d = sec.d
        phi = float(fits["phi"](I_bulk))
        # the DEM's grains at the continuum's solid fraction: the same mass per width
        H, W = float(row["solid_height"]) / phi, sec.width
        ny = max(4, int(round(W / d * plan.cells_per_d)))
        nz = max(4, int(round(H / d * plan.cells_per_d)))
        end = plan.end_of(task.kind)
        common = {"theta": f"{float(task.overrides['theta']):g}", "d": f"{d:g}",
                  "H": f"{H:.8g}", "W": f"{W:.8g}", "muW": f"{float(row['mu_wall']):.8g}",
                  "rhoS": f"{sec.rho_s:g}", "phi": f"{phi:.6g}",
                  "ny": str(ny), "nz": str(nz), "nzAir": str(max(2, nz // 4)), "nx": "1",
                  "L": f"{H:.8g}", "endTime": f"{end:g}", "writeInterval": f"{end:g}",
                  "maxDeltaT": "1e-3"}
        for tag, rheology, law, A in CONTINUUM_RUNS:
            fit = fits["JopPouliquen"] if law == "planeShear" else channels
            if fit is None:
                continue
            p = fit.params
            settings = {**common, "mus": f"{p['mus']:.10g}", "mu2": f"{p['mu2']:.10g}",
                        "I0": f"{p['I0']:.10g}", "rheology": rheology}
            if A is not None:
                settings.update({"A": f"{A:g}", "localFluidity": "JopPouliquen", "t0": "1e-3"})
            out.append(Variant(f"{task.name}_{tag}", settings))
    return out


def continuum_section(case: Path) -> dict[str, FloatArray]:
    """The continuum's cross-section at its last time: cell centres ``y``, ``z`` and
    ``u``, the grains' phase fraction ``alpha`` (``phi`` the solid fraction inside it), ``I`` and the friction ``mu`` the stress carries
    along the strain rate (``eta gamma_dot / pGrain``, the local law's mu(I) or the
    nonlocal fluidity's ratio) and the cross-stream speed ``cross``, each ``(nz, ny)`` over
    the granular block."""
    s = read_case_settings(case)
    nx, ny, nz = (int(s[k]) for k in ("nx", "ny", "nz"))
    W, H = float(s["W"]), float(s["H"])
    t = foamio.latest_time(case)
    n = nx * ny * nz

    def field(name: str) -> FloatArray:
        v = foamio.read_internal_field(case / t / name)
        return np.asarray(v[:n], dtype=float)

    U = field("U")
    u = U[:, 0].reshape(nz, ny, nx).mean(axis=2)
    y = (np.arange(ny) + 0.5) * W / ny
    z = (np.arange(nz) + 0.5) * H / nz
    cross = np.hypot(U[:, 1], U[:, 2]).reshape(nz, ny, nx).mean(axis=2)
    out = {"y": y, "z": z, "u": u, "cross": cross,
           "alpha": field("alpha.grains").reshape(nz, ny, nx).mean(axis=2)}
    if (case / t / "I").is_file():
        out["I"] = field("I").reshape(nz, ny, nx).mean(axis=2)
    if (case / t / "eta").is_file() and (case / t / "pGrain").is_file():
        dz, dy = np.gradient(u, z, y)
        gd = np.hypot(dy, dz)
        with np.errstate(invalid="ignore", divide="ignore"):
            out["mu"] = (field("eta").reshape(nz, ny, nx).mean(axis=2) * gd
                         / field("pGrain").reshape(nz, ny, nx).mean(axis=2))
    out["phi"] = np.array(float(s["phi"]))
    return out


def compare(sec: cross_section.Section, con: dict[str, FloatArray], depth: float,
            pts: pd.DataFrame | None = None) -> dict[str, float]:
    """The continuum against the DEM section: relative L2 of u over the section, surface
    velocity at the centre and its profile across the width, the grains' flux, the slip at
    the walls (the DEM's grid point nearest the wall, at mid-depth, over the centre's
    velocity there, both at the continuum's first cell centre) and, with the DEM's points (:func:`section_points`), the friction and
    I of the continuum against the DEM's where the DEM is sheared in the bulk."""
    d = sec.d
    extra: dict[str, float] = {}
    if pts is not None:
        iz = np.abs(sec.z[None, :] - con["z"][:, None]).argmin(axis=1)
        iy = np.abs(sec.y[None, :] - con["y"][:, None]).argmin(axis=1)
        flat = (iz[:, None] * sec.y.size + iy[None, :]).ravel()
        sel = (pts["sheared"] & pts["bulk"]).to_numpy()[flat]
        for name in ("mu", "I"):
            if name in con and sel.any():
                rel = con[name].ravel()[sel] / pts[name].to_numpy()[flat][sel] - 1
                extra[f"{name}_rel_median"] = float(np.median(rel))
                extra[f"{name}_rel_rms"] = float(np.sqrt(np.mean(rel ** 2)))
    interp = RegularGridInterpolator((sec.z, sec.y), sec.velocity[..., 0],
                                     bounds_error=False, fill_value=None)
    Zc, Yc = np.meshgrid(con["z"], con["y"], indexing="ij")
    u_dem = interp(np.stack([Zc.ravel(), Yc.ravel()], axis=1)).reshape(Zc.shape)
    u_con = con["u"]
    l2 = float(np.linalg.norm(u_con - u_dem) / np.linalg.norm(u_dem))
    top_dem = interp(np.stack([np.full(con["y"].size, con["z"][-1]), con["y"]], axis=1))
    surf_l2 = float(np.linalg.norm(u_con[-1] - top_dem) / np.linalg.norm(top_dem))
    mid = con["y"].size // 2
    dy, dz = con["y"][1] - con["y"][0], con["z"][1] - con["z"][0]
    q_con = float(con["phi"] * np.sum(con["alpha"] * u_con) * dy * dz)
    q_dem = sec.flux
    # the slip: at mid-depth, the velocity at the continuum's first cell centre from the
    # wall over the centre's, the DEM's interpolated to the same points
    k_mid_c = int(np.argmin(np.abs(con["z"] - 0.5 * depth)))
    zm = con["z"][k_mid_c]
    u_near, u_mid = interp(np.array([[zm, con["y"][0]], [zm, con["y"][mid]]]))
    slip_dem = float(u_near / u_mid)
    slip_con = float(u_con[k_mid_c, 0] / u_con[k_mid_c, mid])
    secondary = float(np.max(con["cross"]) / np.max(np.abs(u_con))) if "cross" in con else math.nan
    return {"u_L2": l2, "surface_L2": surf_l2, "secondary_continuum": secondary,
            "u_surface_dem": float(top_dem[mid]), "u_surface_continuum": float(u_con[-1, mid]),
            "surface_rel": float(u_con[-1, mid] / top_dem[mid] - 1),
            "flux_dem": q_dem, "flux_continuum": q_con, "flux_rel": q_con / q_dem - 1,
            "slip_dem": slip_dem, "slip_continuum": slip_con, **extra}


# ---------------------------------------------------------------------------------------
# 3. Figures and report
# ---------------------------------------------------------------------------------------

def plot_sections(sections: dict[str, cross_section.Section],
                  continuum: dict[str, dict[str, FloatArray]], out: Path) -> Path:
    """For each flow: the DEM's u(y, z) with its cross-stream velocity as arrows, the
    local and the nonlocal continuum's u(y, z), on one colour scale a flow."""
    from ..plots import style
    import matplotlib.pyplot as plt
    names = list(sections)
    heights = [float(np.nanmax(surface_height(sections[n]))) / sections[n].d for n in names]
    widths = [sections[n].width / sections[n].d for n in names]
    tags = [t[0] for t in CONTINUUM_RUNS]
    fig, axes = plt.subplots(len(names), 1 + len(tags), squeeze=False, layout="constrained",
                             figsize=((1 + len(tags)) * max(widths) / max(heights) * 3.0 + 1.5,
                                      sum(2.9 * h / max(heights) + 0.6 for h in heights)),
                             gridspec_kw={"height_ratios": heights})
    for row, name, top in zip(axes, names, heights):
        sec = sections[name]
        d = sec.d
        u = sec.velocity[..., 0]
        vmax = float(np.nanmax(u[sec.z / d < top]))
        im = row[0].pcolormesh(sec.y / d, sec.z / d, u, vmin=0, vmax=vmax, shading="auto")
        step = max(1, sec.y.size // 10)
        # an arrow of one grain diameter is a cross-stream speed of vmax/50
        row[0].quiver(sec.y[::step] / d, sec.z[::step] / d, sec.velocity[::step, ::step, 1],
                      sec.velocity[::step, ::step, 2], color="w", angles="xy",
                      scale_units="xy", scale=vmax / 50.0, width=0.006)
        row[0].set_title("DEM (arrows: u_y, u_z; 1 d = u_max/50)", fontsize="small")
        for ax, tag in zip(row[1:], tags):
            con = continuum.get(f"{name}_{tag}")
            if con is None:
                ax.set_visible(False)
                continue
            ax.pcolormesh(con["y"] / d, con["z"] / d, con["u"], vmin=0, vmax=vmax,
                          shading="auto")
            ax.set_title(f"granularInterFoam, {tag}", fontsize="small")
        for ax in row:
            ax.set_aspect("equal")
            ax.set_ylim(0, top)
            ax.set_xlabel("y/d")
        row[0].set_ylabel(f"{name}\nz/d")
        fig.colorbar(im, ax=list(row), label="u [m/s]", shrink=0.9)
    path = out / "dem-tensor-sections.png"
    style.save(fig, path)
    return path


def plot_surface_profiles(sections: dict[str, cross_section.Section],
                          continuum: dict[str, dict[str, FloatArray]], out: Path,
                          unsteady: frozenset[str] = frozenset()) -> Path:
    """For each flow, the velocity across the width at the continuum's top cell centre:
    the DEM's (interpolated there, with its block error) and every continuum run's but
    the ``unsteady`` ones (accelerating: named in the panel's title)."""
    from ..plots import style
    import matplotlib.pyplot as plt
    names = list(sections)
    fig, axes = plt.subplots(1, len(names), figsize=(4.2 * len(names), 3.6), squeeze=False,
                             layout="constrained")
    for ax, name in zip(axes[0], names):
        sec = sections[name]
        d = sec.d
        first = next((continuum[k] for k in continuum if k.startswith(f"{name}_")), None)
        if first is None:
            ax.set_visible(False)
            continue
        z_top = float(first["z"][-1])
        u = RegularGridInterpolator((sec.z, sec.y), sec.velocity[..., 0], bounds_error=False,
                                    fill_value=None)
        e = RegularGridInterpolator((sec.z, sec.y), sec.err.get("u", np.zeros_like(sec.rho)),
                                    bounds_error=False, fill_value=None)
        pts = np.stack([np.full(sec.y.size, z_top), sec.y], axis=1)
        ax.errorbar(sec.y / d, u(pts), yerr=e(pts), fmt="k.", ms=4, label="DEM")
        skipped = []
        for k, (tag, *_rest) in enumerate(CONTINUUM_RUNS):
            con = continuum.get(f"{name}_{tag}")
            if f"{name}_{tag}" in unsteady:
                skipped.append(tag)
            elif con is not None:
                ax.plot(con["y"] / d, con["u"][-1], f"C{k}-", label=tag)
        title = f"{name}: z = {z_top / d:.1f} d"
        if skipped:
            title += f"\n(accelerating, not drawn: {', '.join(skipped)})"
        ax.set_title(title, fontsize="small")
        ax.set_xlabel("y/d")
        ax.set_ylabel("u [m/s]")
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize="x-small")
    path = out / "dem-tensor-surface.png"
    style.save(fig, path)
    return path


def plot_misalignment(sections: dict[str, cross_section.Section],
                      points: dict[str, pd.DataFrame], out: Path) -> Path:
    """Over each section, where sheared: the angle between the stress deviator and D'
    (top) and between the shear traction and the velocity gradient (bottom)."""
    from ..plots import style
    import matplotlib.pyplot as plt
    names = list(sections)
    widths = [sections[n].width for n in names]
    fig, axes = plt.subplots(2, len(names), figsize=(0.33 * sum(widths) / sections[names[0]].d
                                                     + 2.0, 6.4),
                             squeeze=False, layout="constrained",
                             gridspec_kw={"width_ratios": widths})
    for k, name in enumerate(names):
        sec, pts = sections[name], points[name]
        top = float(np.nanmax(surface_height(sec))) / sec.d
        for row, (col, label) in enumerate((("angle", "deviators' angle [deg]"),
                                            ("shear_angle", "shear traction to ∇u [deg]"))):
            ax = axes[row, k]
            ang = np.where(pts["sheared"], pts[col], np.nan).reshape(sec.z.size, sec.y.size)
            im = ax.pcolormesh(sec.y / sec.d, sec.z / sec.d, ang, vmin=0, vmax=30,
                               shading="auto", cmap="magma")
            ax.set_aspect("equal")
            ax.set_ylim(0, top)
            ax.set_title(name if row == 0 else "", fontsize="small")
            ax.set_xlabel("y/d")
            ax.set_ylabel("z/d")
            if k == len(names) - 1:
                fig.colorbar(im, ax=list(axes[row]), label=label, shrink=0.85)
    path = out / "dem-tensor-misalignment.png"
    style.save(fig, path)
    return path


def plot_mu_phi(points: dict[str, pd.DataFrame], fits: dict[str, calibration.Fit],
                shear: pd.DataFrame | None, out: Path) -> Path:
    """Projected mu and phi against I at every sheared point of every section (bulk
    points filled), with the plane-shear points and fits."""
    from ..plots import style
    import matplotlib.pyplot as plt
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    I_all = np.concatenate([p.loc[p["sheared"], "I"].to_numpy() for p in points.values()]
                           + [np.array([1e-3, 1.0])])
    grid = np.logspace(math.log10(max(np.nanmin(I_all), 1e-4)), math.log10(np.nanmax(I_all)), 200)
    for k, (name, pts) in enumerate(points.items()):
        sh = pts[pts["sheared"]]
        colour = f"C{k}"
        for ax, col in ((a, "mu"), (b, "phi")):
            ax.scatter(sh.loc[~sh["bulk"], "I"], sh.loc[~sh["bulk"], col], s=6,
                       facecolors="none", edgecolors=colour, alpha=0.5)
            ax.scatter(sh.loc[sh["bulk"], "I"], sh.loc[sh["bulk"], col], s=8, color=colour,
                       label=name)
    if shear is not None and not shear.empty:
        a.errorbar(shear["I"], shear["mu"], xerr=shear["I_err"], yerr=shear["mu_err"],
                   fmt="ks", ms=4, label="plane shear")
        b.errorbar(shear["I"], shear["phi"], xerr=shear["I_err"], yerr=shear["phi_err"],
                   fmt="ks", ms=4, label="plane shear")
    a.plot(grid, fits["JopPouliquen"](grid), "k-", label="plane-shear fit")
    b.plot(grid, fits["phi"](grid), "k-", label="plane-shear fit")
    for ax, lab in ((a, "projected μ"), (b, "φ")):
        ax.set_xscale("log")
        ax.set_xlabel("I")
        ax.set_ylabel(lab)
    a.legend(fontsize=7)
    path = out / "dem-tensor-muI.png"
    style.save(fig, path)
    return path


def analyse(out: Path, plan: TensorPlan, processes: int = 2) -> int:
    """Every step of the analysis; returns 0 (the numbers are reported, not enforced)."""
    out = Path(out)
    runs = pd.read_csv(out / "runs.csv")
    fits = load_fits()
    sections: dict[str, cross_section.Section] = {}
    points: dict[str, pd.DataFrame] = {}
    rows = []
    zones = []
    for task in plan.ordered():
        state = runs.set_index("name")["state"].get(task.name)
        path = section_path(out, task)
        if state not in plan.states or not path.is_file():
            continue
        sec = cross_section.read_section(path)
        sections[task.name] = sec
        settings = case_of(out, task).settings
        pts = section_points(sec, fits, g=settings["g"], theta=settings["theta"])
        points[task.name] = pts
        pts.to_csv(out / f"{task.name}_points.csv", index=False)
        rows.append({**section_summary(task.name, pts), "kind": task.kind})
        z = failure_zones(pts)
        z.insert(0, "case", task.name)
        zones.append(z)
    summary = pd.DataFrame(rows)
    summary.to_csv(out / "summary.csv", index=False)
    zone_table = pd.concat(zones, ignore_index=True) if zones else pd.DataFrame()
    zone_table.to_csv(out / "zones.csv", index=False)

    channels = channel_fit(points) if points else None
    if channels is not None:
        (out / "channel_fit.json").write_text(json.dumps(channels.as_dict(), indent=1))
    variants = continuum_variants(plan, runs, sections, points, fits, channels)
    root = out / "continuum"
    run_missing(CONTINUUM_TUTORIAL, root, variants, processes)
    continuum = {v.name: continuum_section(root / v.name) for v in variants}
    comp = []
    depth = runs.set_index("name")["depth"]
    for v in variants:
        name, tag = v.name.rsplit("_", 1)
        comp.append({"case": name, "rheology": tag,
                     **compare(sections[name], continuum[v.name], float(depth[name]),
                               points[name]),
                     "continuum_steady": continuum_steady(root / v.name, "kineticEnergy")})
    comp_table = pd.DataFrame(comp)
    comp_table.to_csv(out / "continuum.csv", index=False)

    shear = pd.read_csv(SHEAR_POINTS_FILE) if SHEAR_POINTS_FILE.is_file() else None
    if sections:
        plot_sections(sections, continuum, out)
        unsteady = frozenset(f"{r['case']}_{r['rheology']}" for _, r in comp_table.iterrows()
                             if not r["continuum_steady"])
        plot_surface_profiles(sections, continuum, out, unsteady)
        plot_misalignment(sections, points, out)
        plot_mu_phi(points, fits, shear, out)
    write_report(out, plan, runs, summary, zone_table, comp_table)
    return 0


def write_report(out: Path, plan: TensorPlan, runs: pd.DataFrame, summary: pd.DataFrame,
                 zones: pd.DataFrame, comp: pd.DataFrame) -> Path:
    """``dem-tensor.md``: every table of the study."""
    cpu = sum(dem.loop_time(case_of(out, t)) for t in plan.tasks)
    lines = ["# The tensorial μ(I) in DEM channels", "",
             f"DEM cost: {cpu:.0f} core-seconds of LIGGGHTS run loops "
             f"({cpu / 3600:.2f} core-hours).", "",
             "## Runs", "", report.markdown_table(runs), "",
             "## Sections against the plane-shear μ(I) and φ(I)", "",
             report.markdown_table(summary), "",
             "## Where μ(I) fails: by distance to the nearest boundary", "",
             report.markdown_table(zones) if not zones.empty else "(none)", "",
             "## The continuum on the same sections", "",
             report.markdown_table(comp) if not comp.empty else "(none)", ""]
    path = out / "dem-tensor.md"
    path.write_text("\n".join(lines) + "\n")
    return path
