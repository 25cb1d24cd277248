"""The figures of the validation cases and studies: each function draws one figure in the
style of :mod:`granular_validation.plots.style` and writes its PNG and PDF."""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt
from matplotlib.artist import Artist
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from matplotlib.ticker import NullLocator

if TYPE_CHECKING:
    import pandas as pd

from . import style
from .style import NOT_STEADY, PathLike

#: An exact profile: values at the numeric points, (z, values) on its own grid, or f(z).
ExactProfile = (npt.ArrayLike | tuple[npt.ArrayLike, npt.ArrayLike]
                | Callable[[np.ndarray], npt.ArrayLike])
Series = tuple[npt.ArrayLike, npt.ArrayLike]


def _exact_curve(z: np.ndarray, exact: ExactProfile) -> tuple[np.ndarray, np.ndarray]:
    if callable(exact):
        zz = np.linspace(z.min(), z.max(), 400)
        return zz, np.asarray(exact(zz), dtype=float)
    if isinstance(exact, tuple) and len(exact) == 2:
        return np.asarray(exact[0], dtype=float), np.asarray(exact[1], dtype=float)
    values = np.asarray(exact, dtype=float)
    if values.shape != z.shape:
        raise ValueError(f"exact profile has shape {values.shape}, z has {z.shape}")
    return z, values


def plot_profiles(z: npt.ArrayLike, numeric: Mapping[str, npt.ArrayLike],
                  exact: Mapping[str, ExactProfile], path: PathLike, title: str = "",
                  z_label: str = "height above the base z [m]") -> Path:
    """Profiles across the depth, one panel per quantity (e.g. ``u [m/s]``, ``I``); the
    names are the horizontal axes' labels, so they carry their units.

    Numerical values as markers, the analytic solution as a line; the quantity is on the
    horizontal axis and ``z`` vertical.  Quantities in ``exact`` but not in ``numeric``
    (or vice versa) get a panel with only what exists.
    """
    zn = np.asarray(z, dtype=float)
    names = list(dict.fromkeys([*numeric, *exact]))
    if not names:
        raise ValueError("nothing to plot")
    fig, axes = style.figure(len(names), width=3.6)
    for ax, name in zip(axes, names):
        if name in exact:
            ze, ve = _exact_curve(zn, exact[name])
            ax.plot(ve, ze, "-", color="k", lw=1.2, label="analytic")
        if name in numeric:
            ax.plot(np.asarray(numeric[name], dtype=float), zn, "o", ms=3.5, mfc="none",
                    color="C0", label="granularInterFoam")
        ax.set_xlabel(name)
        ax.set_ylabel(z_label)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize="small")
    if title:
        fig.suptitle(title)
    return style.save(fig, path)


def plot_convergence(N: npt.ArrayLike, errors: npt.ArrayLike, path: PathLike,
                     reference_orders: Sequence[float] = (1, 2),
                     extra_series: Mapping[str, Series] | None = None,
                     title: str = "", label: str = "granularInterFoam",
                     ylabel: str = "relative L2 error",
                     steady: Sequence[bool] | None = None,
                     fit: tuple[float, float] | None = None) -> Path:
    """Log-log error against resolution, with reference slopes ``N^-p`` through the first
    point.

    ``extra_series``: other results, e.g. ``{"Gerris": ([8, 16, 32, 64],
    [3.6e-2, 1.2e-2, 3.3e-3, 8.7e-4])}``.  ``steady``: which runs reached a steady
    state (the others are drawn hollow); ``fit``: ``(p, C)`` of ``error = C N^-p``
    fitted to the steady runs, drawn over their range.
    """
    n, e = np.asarray(N, dtype=float), np.asarray(errors, dtype=float)
    ok = style.steady_mask(steady, n.size)
    fig, (ax,) = style.figure()
    order = np.argsort(n)
    ax.loglog(n[order], e[order], "-", color="C0", lw=1)
    ax.loglog(n[ok], e[ok], "o", color="C0", label=label)
    if not ok.all():
        ax.loglog(n[~ok], e[~ok], "o", mfc="none", color="C0", label=NOT_STEADY)
    if fit is not None and ok.any():
        p, constant = fit
        nn = np.array([n[ok].min(), n[ok].max()])
        ax.loglog(nn, constant * nn ** (-p), "--", color="C0", lw=1,
                  label=f"least squares, steady runs: order {p:.2f}")
    for k, (name, (n2, e2)) in enumerate((extra_series or {}).items()):
        ax.loglog(np.asarray(n2, float), np.asarray(e2, float), "s--", label=name,
                  color=style.colour(k + 1))
    span = np.array([n.min(), n.max()])
    first = e[np.argmin(n)]
    for k, p in enumerate(reference_orders):
        ax.loglog(span, first * (span / span[0]) ** (-p), (":", "-.", (0, (5, 2, 1, 2)))[k % 3],
                  color="grey", lw=1, label=f"order {p:g}")
    ticks = sorted({float(v) for v in n} | {float(v) for _, (n2, _) in (extra_series or {}).items()
                                            for v in np.asarray(n2, float)})
    ax.set_xticks(ticks, [f"{v:g}" for v in ticks])
    ax.xaxis.set_minor_locator(NullLocator())
    ax.set_xlabel("cells across the layer N")
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize="small")
    if title:
        ax.set_title(title)
    return style.save(fig, path)


def plot_flow_rule(h_over_hstop: npt.ArrayLike, froude: npt.ArrayLike, path: PathLike,
                   beta: float = 0.136, bagnold: Series | None = None, title: str = "",
                   froude_label: str = r"Froude number $\bar u/\sqrt{gh}$",
                   unsteady: Series | None = None, fitted_beta: float | None = None) -> Path:
    """Froude number against ``h / hstop``: the steady simulated points (fitted by
    ``Fr = fitted_beta h/hstop`` when given), the ``unsteady`` ones hollow, the Bagnold
    prediction of the local rheology (a curve ``(h/hstop, Fr)``) and Pouliquen's rule
    ``Fr = beta h / hstop``."""
    x, fr = np.asarray(h_over_hstop, dtype=float), np.asarray(froude, dtype=float)
    ux, ufr = ((np.asarray(unsteady[0], float), np.asarray(unsteady[1], float))
               if unsteady is not None else (np.empty(0), np.empty(0)))
    fig, (ax,) = style.figure()
    xmax = 1.1 * float(max(x.max() if x.size else 0.0, ux.max() if ux.size else 0.0,
                           np.max(bagnold[0]) if bagnold is not None else 0.0))
    line = np.array([0.0, xmax])
    ax.plot(line, beta * line, "-", color="k",
            label=rf"Pouliquen, $\beta$ = {beta:g}")
    if bagnold is not None:
        ax.plot(np.asarray(bagnold[0], float), np.asarray(bagnold[1], float), "--",
                color="0.45", label="Bagnold, local $\\mu(I)$")
    ax.plot(x, fr, "o", color="C0",
            label="granularInterFoam, steady")
    if ux.size:
        ax.plot(ux, ufr, "o", mfc="none", color="C0",
                label=NOT_STEADY if fitted_beta is not None else "not steady")
    if fitted_beta is not None and x.size:
        fit_x = np.array([0.0, x.max()])
        ax.plot(fit_x, fitted_beta * fit_x, "-.", color="C0", lw=1,
                label=rf"least squares, steady runs: $\beta$ = {fitted_beta:.3f}")
    ax.set_xlabel(r"depth ratio $h/h_{stop}(\theta)$")
    ax.set_ylabel(froude_label)
    ax.set_xlim(0, xmax)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small")
    if title:
        ax.set_title(title)
    return style.save(fig, path)


def plot_time_series(times: npt.ArrayLike, series: Mapping[str, npt.ArrayLike], path: PathLike,
                     title: str = "", ylabel: str = "", logy: bool = False,
                     vlines: Mapping[str, float] | None = None) -> Path:
    """Quantities against time [s]; ``vlines`` marks instants, e.g. ``{"steady (0.1%)": 4.0}``
    (grey, one line style each).  ``ylabel`` carries the unit."""
    t = np.asarray(times, dtype=float)
    fig, (ax,) = style.figure(width=6.0)
    for k, (name, values) in enumerate(series.items()):
        ax.plot(t, np.asarray(values, dtype=float), "-", color=style.colour(k), label=name)
    for k, (name, at) in enumerate((vlines or {}).items()):
        ax.axvline(at, ls=("--", ":", "-.")[k % 3], color="grey", label=name)
    if logy:
        ax.set_yscale("log")
    ax.set_xlabel("time t [s]")
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small")
    if title:
        ax.set_title(title)
    return style.save(fig, path)


def plot_heap_profile(depth: npt.ArrayLike, u: npt.ArrayLike, exact: Series, hc: float,
                      path: PathLike, hc_simulated: float | None = None, title: str = "",
                      note: str = "") -> Path:
    """Velocity against depth below the free surface, linear (left) and log u (right).

    ``exact`` is (depth, u) of the semi-analytic profile; ``hc`` the flowing depth of the
    formula, drawn as a line (and the simulated one dashed, when given).  The log panel
    shows the static zone below ``hc``; ``note`` is printed in it, off the data.
    """
    y, v = np.asarray(depth, dtype=float), np.asarray(u, dtype=float)
    ye, ve = (np.asarray(a, dtype=float) for a in exact)
    fig, axes = style.figure(2, width=4.6, height=4.6)
    for ax, log in zip(axes, (False, True)):
        flowing = ve > 0
        ax.plot(ve[flowing] if log else ve, ye[flowing] if log else ye, "-", color="k",
                label="semi-analytic (local μ(I))")
        shown = v > 0 if log else np.ones_like(v, dtype=bool)
        ax.plot(v[shown], y[shown], "o", ms=3, color="C0", label="granularInterFoam")
        ax.axhline(hc, color="k", ls=":", label=f"$h_c$ = W(tanθ − μs)/μw = {hc * 1e3:.3g} mm")
        if hc_simulated is not None:
            ax.axhline(hc_simulated, color="C0", ls="--",
                       label=f"$h_c$ simulated = {hc_simulated * 1e3:.3g} mm")
        ax.set_ylim(float(y.max()) * 1.02, 0)
        ax.set_ylabel("depth below the surface y [m]")
        ax.set_xlabel("u [m/s]" + (", log scale" if log else ""))
        if log:
            ax.set_xscale("log")
            if note:
                style.note(ax, note)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize="x-small")
    if title:
        fig.suptitle(title, fontsize="medium")
    return style.save(fig, path)


def plot_flowing_depth_law(hc_over_W_formula: npt.ArrayLike, hc_over_W: npt.ArrayLike,
                           labels: Sequence[str], path: PathLike, title: str = "",
                           steady: Sequence[bool] | None = None,
                           fitted_slope: float | None = None) -> Path:
    """Simulated flowing depth hc/W against the formula (tanθ − μs)/μw, one colour and
    marker per label (e.g. the width); the runs not ``steady`` hollow, and the slope of
    the steady runs' least-squares line through the origin when given."""
    x, y = np.asarray(hc_over_W_formula, dtype=float), np.asarray(hc_over_W, dtype=float)
    ok = style.steady_mask(steady, x.size)
    fig, (ax,) = style.figure(width=5.2, height=4.6)
    groups: dict[str, list[int]] = {}
    for i, label in enumerate(labels):
        groups.setdefault(label, []).append(i)
    for k, (label, idx) in enumerate(groups.items()):
        members = np.array(idx)
        good, bad = members[ok[members]], members[~ok[members]]
        marker = style.MARKERS[k % len(style.MARKERS)]
        ax.plot(x[good], y[good], marker, color=style.colour(k), label=label)
        if bad.size:
            ax.plot(x[bad], y[bad], marker, mfc="none", color=style.colour(k))
    if not ok.all():
        ax.plot([], [], "o", mfc="none", color="0.3",
                label=NOT_STEADY if fitted_slope is not None else "not steady")
    finite = np.concatenate([x[np.isfinite(x)], y[np.isfinite(y)]])
    top = float(finite.max()) * 1.1
    line = np.array([0.0, top])
    ax.plot(line, line, "k-", lw=1, label="$h_c/W = (\\tan θ − μ_s)/μ_w$")
    ax.fill_between(line, 0.95 * line, 1.05 * line, color="k", alpha=0.08, label="±5 %")
    if fitted_slope is not None:
        ax.plot(line, fitted_slope * line, "-.", color="0.4", lw=1,
                label=f"least squares, steady runs: slope {fitted_slope:.3f}")
    ax.set_xlim(0, top)
    ax.set_ylim(0, top)
    ax.set_xlabel("predicted depth ratio $h_c/W = (\\tan θ − μ_s)/μ_w$")
    ax.set_ylabel("simulated depth ratio $h_c/W$")
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small")
    if title:
        ax.set_title(title)
    return style.save(fig, path)


def plot_heap_3d(profiles: Mapping[str, Series], quasi2d: Series, hc: float, surface: Series,
                 W: float, path: PathLike, title: str = "") -> Path:
    """3D heap flow: u against depth for several columns with the quasi-2D solution
    (left), and the surface velocity across the width (right).  Colour: the column;
    black: the quasi-2D solution; dark grey: the profile across the width."""
    fig, (ax, bx) = style.figure(2, width=4.8, height=4.6)
    ye, ue = (np.asarray(a, dtype=float) for a in quasi2d)
    ax.plot(ue, ye, "k-", lw=1, label="quasi-2D semi-analytic")
    for k, (name, (y, u)) in enumerate(profiles.items()):
        ax.plot(np.asarray(u, dtype=float), np.asarray(y, dtype=float),
                style.MARKERS[k % len(style.MARKERS)], ms=3, color=style.colour(k), label=name)
    ax.axhline(hc, color="k", ls=":", label=f"$h_c$ quasi-2D = {hc * 1e3:.3g} mm")
    ax.set_ylim(float(ye.max()), 0)
    ax.set_xlabel("u [m/s]")
    ax.set_ylabel("depth below the surface y [m]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize="x-small")
    yy, uu = (np.asarray(a, dtype=float) for a in surface)
    bx.plot(yy / W, uu, "o-", ms=3, color="0.25", label="granularInterFoam")
    bx.axhline(float(np.interp(ye.min(), ye, ue)), color="k", ls="--", lw=1,
               label="quasi-2D surface velocity")
    bx.set_xlabel("relative position across the width y/W")
    bx.set_ylabel("surface velocity [m/s]")
    bx.set_xlim(0, 1)
    bx.set_ylim(bottom=0)
    bx.grid(alpha=0.3)
    bx.legend(fontsize="x-small")
    if title:
        fig.suptitle(title, fontsize="medium")
    return style.save(fig, path)


def plot_chute(x: npt.ArrayLike, surface: Mapping[str, npt.ArrayLike],
               mu: Mapping[str, npt.ArrayLike],
               across: tuple[npt.ArrayLike, Mapping[str, npt.ArrayLike]],
               depth: Mapping[str, npt.ArrayLike], L: float, W: float, tan_theta: float,
               mu_range: tuple[float, float], interior: tuple[float, float], path: PathLike,
               title: str = "") -> Path:
    """Chute flow in the manner of Holyoake & McElwaine's Fig. 23: (a) surface
    velocities along the chute, (b) effective friction coefficients along it with
    tanθ, μs and μ2 and the interior where they are compared shaded, (c) surface
    velocity across the width at several stations, (d) flow depth.

    A colour names one series throughout (the centreline is the same colour in (a) and
    (d)); the stations of (c) are shades of grey, darker downstream.
    """
    fig, ((ax, bx), (cx, dx)) = style.grid(2, 2, 5.0, 3.8)
    colour = style.ColourKey()
    xs = np.asarray(x, dtype=float)
    for name, u in surface.items():
        ax.plot(xs, np.asarray(u, dtype=float), "-", color=colour(name), label=name)
    ax.set_xlabel("distance down the chute x [m]")
    ax.set_ylabel("velocity [m/s]")
    ax.set_title("(a) surface velocities", fontsize="medium", loc="left")
    for k, (name, m) in enumerate(mu.items()):
        bx.plot(xs, np.asarray(m, dtype=float), "-" if k % 2 == 0 else "--",
                color=colour(f"μ {name}"), label=name)
    bx.axhline(tan_theta, color="k", lw=1, label=f"tanθ = {tan_theta:.3f}")
    for value, name in zip(mu_range, ("μs", "μ2")):
        bx.axhline(value, color="grey", ls=":", lw=1)
        bx.annotate(name, (xs[-1], value), fontsize="x-small", va="bottom", ha="right")
    bx.axvspan(interior[0] * L, (1 - interior[1]) * L, color="0.9", zorder=0,
               label="compared")
    bx.set_xlabel("distance down the chute x [m]")
    bx.set_ylabel("effective friction μ")
    bx.set_title("(b) effective friction", fontsize="medium", loc="left")
    y, profiles = across
    ys = np.asarray(y, dtype=float) / W
    shades = np.linspace(0.65, 0.0, max(len(profiles), 2))
    for k, (name, u) in enumerate(profiles.items()):
        cx.plot(ys, np.asarray(u, dtype=float), "-", marker=style.MARKERS[k % len(style.MARKERS)],
                ms=3, color=str(round(float(shades[k]), 3)), label=f"x = {name}")
    cx.set_xlim(0, 1)
    cx.set_xlabel("relative position across the width y/W")
    cx.set_ylabel("surface velocity [m/s]")
    cx.set_title("(c) across the width", fontsize="medium", loc="left")
    for name, h in depth.items():
        dx.plot(xs, 1e3 * np.asarray(h, dtype=float), "-", color=colour(name), label=name)
    dx.set_ylim(bottom=0)
    dx.set_xlabel("distance down the chute x [m]")
    dx.set_ylabel("flow depth [mm]")
    dx.set_title("(d) flow depth", fontsize="medium", loc="left")
    return style.finish(fig, (ax, bx, cx, dx), path, title)


#: Fill style of each regime of the chute study: filled only when steady
_REGIME_FILL = {"steady": "full", "developing": "left", "accelerating": "none",
                "decelerating": "none"}


def plot_chute_study(table: pd.DataFrame, profiles: Mapping[str, pd.DataFrame],
                     steady_mu: float, path: PathLike) -> Path:
    """Chute study: (a) centreline surface velocity along the chute for every run,
    (b) the effective friction over x/L = 0.6–0.9 against θ, base + walls (markers) and
    base alone (bars, joined to them: the walls' share), with tanθ and the band where the
    flow counts as steady.

    In both panels colour is θ and marker (with line style in (a)) is q; in (b) the fill
    is the regime: filled steady, half filled developing, hollow accelerating or
    decelerating (below or above the band).  One legend for both, right of the panels.
    """
    fig, (ax, bx) = style.figure(2, width=5.0, height=4.4)
    thetas = sorted(set(table["theta [deg]"]))
    fluxes = sorted(set(table["q [kg/s]"]))
    styles = ("--", "-", ":", "-.")
    for (_, row), (name, along) in zip(table.iterrows(), profiles.items()):
        k, j = thetas.index(row["theta [deg]"]), fluxes.index(row["q [kg/s]"])
        xa = np.asarray(along["x"], dtype=float)
        ax.plot(xa, np.asarray(along["u_surface_centre"], dtype=float), styles[j % 4],
                color=style.colour(k), marker=style.MARKERS[j % len(style.MARKERS)], ms=4,
                markevery=max(1, xa.size // 6))
    ax.set_xlabel("distance down the chute x [m]")
    ax.set_ylabel("centreline surface velocity [m/s]")
    ax.set_title("(a) surface velocity", fontsize="medium", loc="left")
    t = np.linspace(min(thetas) - 0.5, max(thetas) + 0.5, 50)
    tan = np.tan(np.radians(t))
    bx.plot(t, tan, "k-", lw=1)
    bx.fill_between(t, tan - steady_mu, tan + steady_mu, color="0.85")
    for j, q in enumerate(fluxes):
        rows = table[table["q [kg/s]"] == q]
        shift = 0.15 * (j - (len(fluxes) - 1) / 2)
        for _, row in rows.iterrows():
            k = thetas.index(row["theta [deg]"])
            th = row["theta [deg]"] + shift
            bx.plot([th, th], [row["mu_base"], row["mu_stress"]], "-", color=style.colour(k), lw=0.8)
            bx.plot(th, row["mu_base"], "_", color=style.colour(k), ms=7, mew=1.5)
            bx.plot(th, row["mu_stress"], style.MARKERS[j % len(style.MARKERS)], color=style.colour(k),
                    fillstyle=_REGIME_FILL[row["regime"]], ms=6)
    bx.set_xlabel("chute angle θ [deg]")
    bx.set_ylabel("effective friction μ, x/L = 0.6–0.9")
    bx.set_title("(b) friction and regime", fontsize="medium", loc="left")
    for axis in (ax, bx):
        axis.grid(alpha=0.3)
    key: list[Artist] = [Line2D([], [], color=style.colour(k), lw=2, label=f"θ = {th:g}°")
                         for k, th in enumerate(thetas)]
    key += [Line2D([], [], ls=styles[j % 4], marker=style.MARKERS[j % len(style.MARKERS)], ms=4,
                   color="k", label=f"q = {q:g} kg/s") for j, q in enumerate(fluxes)]
    key += [Line2D([], [], ls="none", marker="o", ms=6, color="0.45", fillstyle=fill,
                   label=label)
            for fill, label in (("full", "steady"), ("left", "developing"),
                                ("none", "accelerating (below the band)\n"
                                         "or decelerating (above)"))]
    key += [Line2D([], [], ls="none", marker="_", ms=7, mew=1.5, color="0.45",
                   label="base alone (markers: base + walls)"),
            Line2D([], [], color="k", lw=1, label="tanθ"),
            Patch(color="0.85", label=f"steady band, |tanθ − μ| < {steady_mu:g}")]
    fig.legend(handles=key, loc="outside right upper", fontsize="small")
    return style.save(fig, path)


# ---------------------------------------------------------------------------------------
# Column collapse

_X_OVER_L0 = "distance from the axis x/L0"
_H_OVER_L0 = "thickness h/L0"


def plot_collapse_deposit(x: npt.ArrayLike, h: npt.ArrayLike,
                          discrete: Sequence[Series] | None, path: PathLike,
                          title: str = "", others: Mapping[str, Series] | None = None) -> Path:
    """The simulated deposit h(x) (lengths in L0) over the discrete initial column and
    deposit (``discrete``: (x, h) of the first and last blocks, black), with further
    simulated deposits ``others`` (a label to (x, h))."""
    fig, (ax,) = style.figure(width=7.0, height=3.2)
    colour = style.ColourKey()
    if discrete is not None:
        (x0, h0), (xf, hf) = discrete
        ax.plot(np.abs(np.asarray(x0)), h0, ".", ms=2, color="0.6", label="discrete, t = 0")
        ax.plot(np.abs(np.asarray(xf)), hf, ".", ms=3, color="black", label="discrete deposit")
    ax.plot(np.asarray(x, dtype=float), np.asarray(h, dtype=float), "-", color=colour("run"),
            label="granularInterFoam")
    for name, (xo, ho) in (others or {}).items():
        ax.plot(np.asarray(xo, dtype=float), np.asarray(ho, dtype=float), "--",
                color=colour(name), label=name)
    ax.set_xlabel(_X_OVER_L0)
    ax.set_ylabel(_H_OVER_L0)
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    return style.finish(fig, [ax], path, title)


def plot_collapse_history(t_star: npt.ArrayLike, front: npt.ArrayLike, height: npt.ArrayLike,
                          discrete: "pd.DataFrame | None", grains: "pd.DataFrame | None",
                          path: PathLike, title: str = "") -> Path:
    """Front x_f/L0 (left) and height at the axis h(0)/L0 (right) against t*, with the
    discrete values (``discrete``: columns t*, front, height; black squares) and those
    measured here from the discrete grains (``grains``, open circles)."""
    fig, axes = style.figure(2, width=4.5, height=3.5)
    t = np.asarray(t_star, dtype=float)
    for ax, values, column, label in ((axes[0], front, "front", "front x_f/L0"),
                                      (axes[1], height, "height", "height at the axis h(0)/L0")):
        ax.plot(t, np.asarray(values, dtype=float), "-", color=style.colour(0),
                label="granularInterFoam")
        if discrete is not None:
            ax.plot(discrete["t*"], discrete[column], "s", color="black",
                    label="discrete (Lagrée et al. 2011)")
        if grains is not None:
            ax.plot(grains["t*"], grains[column], "o", mfc="none", color="0.4",
                    label="from the discrete grains")
        ax.set_xlabel("time t* = t sqrt(g/H0)")
        ax.set_ylabel(label)
    return style.finish(fig, axes, path, title)


def plot_collapse_snapshots(snapshots: Sequence[tuple[float, np.ndarray, np.ndarray,
                                                      np.ndarray, np.ndarray]],
                            path: PathLike, title: str = "") -> Path:
    """One panel per time: the simulated surface h(x) (line) over the discrete grains'
    centres (grey dots); each item is (t*, x, h, grain |x|, grain y), lengths in L0."""
    n = len(snapshots)
    ncols = min(3, n)
    nrows = math.ceil(n / ncols)
    fig, grid = style.grid(nrows, ncols, 4.2, 2.6)
    axes = list(grid.flat)
    for ax, (t, x, h, gx, gy) in zip(axes, snapshots):
        ax.plot(gx, gy, ".", ms=1, color="0.6", label="discrete grains")
        ax.plot(x, h, "-", color=style.colour(0), label="granularInterFoam")
        ax.set_title(f"t* = {t:g}", fontsize="small")
        ax.set_xlabel(_X_OVER_L0)
        ax.set_ylabel("height z/L0")
        ax.set_xlim(0, max(float(np.max(gx)), float(x[h > 0].max()) if np.any(h > 0) else 1.0))
        ax.set_ylim(bottom=0)
    for ax in axes[n:]:
        ax.set_axis_off()
    return style.finish(fig, axes[:n], path, title)


def plot_collapse_scaling(a: npt.ArrayLike, runout: npt.ArrayLike, a_discrete: npt.ArrayLike,
                          runout_discrete: npt.ArrayLike,
                          law: Callable[[np.ndarray], npt.ArrayLike], path: PathLike,
                          fit: tuple[float, float] | None = None, title: str = "",
                          resolved: Series | None = None, label: str = "granularInterFoam (2D)",
                          ) -> Path:
    """(L_inf - L0)/L0 against a on log-log axes: the runs (hollow), the better resolved
    runs ``resolved`` (a, run-out; filled), the discrete points (open black squares), an
    experimental law (grey line) and the runs' power-law fit (n, c) of c a^n (dashed)."""
    fig, (ax,) = style.figure(width=5.5, height=4.2)
    a = np.asarray(a, dtype=float)
    ax.loglog(a, np.asarray(runout, dtype=float), "o", mfc="none", color=style.colour(0),
              label=label)
    if resolved is not None:
        ax.loglog(np.asarray(resolved[0], dtype=float), np.asarray(resolved[1], dtype=float),
                  "o", color=style.colour(1), label="granularInterFoam, cells of 0.7-1.4 d")
    ax.loglog(a_discrete, runout_discrete, "s", mfc="none", ms=10, color="black",
              label="discrete 2D (Lagrée et al. 2011)")
    grid = np.geomspace(min(a.min(), 0.5), max(a.max(), 10.0), 200)
    ax.loglog(grid, law(grid), "-", color="0.5", label="quasi-2D experiments (Lube et al. 2005)")
    if fit is not None and all(math.isfinite(v) for v in fit):
        n, c = fit
        ax.loglog(grid[grid > 2.3], c * grid[grid > 2.3] ** n, "--", color=style.colour(0),
                  label=f"fit {c:.2g} a^{n:.2f}")
    ax.set_xlabel("aspect ratio a = H0/L0")
    ax.set_ylabel("run-out (L_inf - L0)/L0")
    return style.finish(fig, [ax], path, title)


def plot_axisymmetric_profiles(snapshots: Sequence[tuple[float, np.ndarray, np.ndarray]],
                               law: tuple[float, float], path: PathLike,
                               near_axis: float | None, title: str = "",
                               coordinate: str = "r", unit: str = "r0",
                               source: str = "Lube et al. 2004") -> Path:
    """The thickness h(r) of a collapse at several times (each item t*, r, h, lengths in
    ``unit``, r the ``coordinate`` from the column's axis): the whole profiles with the
    experimental deposit's run-out and height (``law``: r_inf, H_inf; black, from
    ``source``), and unless ``near_axis`` is None the same near the axis, r <
    ``near_axis``, each bin's value marked, where a spike at r = 0 would show."""
    fig, axes = style.figure(1 if near_axis is None else 2, width=5.0, height=3.6)
    for k, (t, r, h) in enumerate(snapshots):
        label = f"t* = {t:.2g}"
        axes[0].plot(r, h, "-", color=style.colour(k), label=label)
        if near_axis is not None:
            near = r < near_axis
            axes[1].plot(r[near], h[near], "o-", ms=3, color=style.colour(k), label=label)
    r_inf, h_inf = law
    axes[0].plot([r_inf], [0.0], "v", ms=9, color="black",
                 label=f"experiments' {coordinate}_inf ({source})")
    axes[0].plot([0.0], [h_inf], ">", ms=9, color="black",
                 label=f"experiments' H_inf ({source})")
    for ax in axes:
        ax.set_xlabel(f"{'radius ' if coordinate == 'r' else ''}{coordinate}/{unit}")
        ax.set_ylabel(f"thickness h/{unit}")
        ax.set_xlim(left=0)
        ax.set_ylim(bottom=0)
    if near_axis is not None:
        axes[0].set_title("profiles", fontsize="small")
        axes[1].set_title("near the axis (bin centres)", fontsize="small")
    return style.finish(fig, axes, path, title)


def plot_axisymmetric_scaling(a: npt.ArrayLike, runout: npt.ArrayLike, height: npt.ArrayLike,
                              runout_law: Callable[[np.ndarray], npt.ArrayLike],
                              height_law: Callable[[np.ndarray], npt.ArrayLike],
                              path: PathLike,
                              fits: Sequence[tuple[str, float, float, float, float]] = (),
                              title: str = "", label: str = "granularInterFoam (axisymmetric)",
                              ) -> Path:
    """(r_inf - r0)/r0 (left) and H_inf/r0 (right) against a on log-log axes: the runs,
    the experimental laws (grey) and power-law fits c a^n over ranges of a (``fits``:
    each 'runout' or 'height', its lowest and highest a, n, c; dashed)."""
    fig, axes = style.figure(2, width=4.8, height=4.0)
    a = np.asarray(a, dtype=float)
    grid = np.geomspace(min(a.min(), 0.5), max(a.max(), 10.0), 200)
    for ax, values, law, name in ((axes[0], runout, runout_law, "runout"),
                                  (axes[1], height, height_law, "height")):
        ax.loglog(a, np.asarray(values, dtype=float), "o", color=style.colour(0), label=label)
        ax.loglog(grid, law(grid), "-", color="0.5", label="experiments (Lube et al. 2004)")
        for k, (_, low, high, n, c) in enumerate(f for f in fits if f[0] == name):
            span = grid[(grid >= low) & (grid <= high)]
            ax.loglog(span, c * span ** n, "--", color=style.colour(1 + k),
                      label=f"fit {c:.2g} a^{n:.2f}")
        ax.set_xlabel("aspect ratio a = H0/r0")
    axes[0].set_ylabel("run-out (r_inf - r0)/r0")
    axes[1].set_ylabel("final height H_inf/r0")
    return style.finish(fig, axes, path, title)


def plot_channel_scaling(series: Mapping[str, tuple[np.ndarray, np.ndarray, np.ndarray]],
                         laws: Mapping[str, tuple[Callable[[np.ndarray], npt.ArrayLike],
                                                  Callable[[np.ndarray], npt.ArrayLike]]],
                         path: PathLike, title: str = "") -> Path:
    """(L_inf - L0)/L0 (left) and H_inf/L0 (right) against a on log-log axes: each
    channel's runs (``series``: label to a, run-out, height) and the experiments' laws
    (``laws``: label to the run-out and height laws; grey and black lines)."""
    fig, axes = style.figure(2, width=4.8, height=4.0)
    every = np.concatenate([np.asarray(v[0], dtype=float) for v in series.values()])
    grid = np.geomspace(min(every.min(), 0.5), max(every.max(), 10.0), 200)
    for k, (label, (a, spread, height)) in enumerate(series.items()):
        axes[0].loglog(a, spread, "o-", color=style.colour(k), label=label)
        axes[1].loglog(a, height, "o-", color=style.colour(k), label=label)
    for k, (label, (runout_law, height_law)) in enumerate(laws.items()):
        line = ("-", "--", ":")[k % 3]
        axes[0].loglog(grid, runout_law(grid), line, color="0.3", label=label)
        axes[1].loglog(grid, height_law(grid), line, color="0.3", label=label)
    for ax in axes:
        ax.set_xlabel("aspect ratio a = H0/L0")
    axes[0].set_ylabel("run-out (L_inf - L0)/L0")
    axes[1].set_ylabel("final height H_inf/L0")
    return style.finish(fig, axes, path, title)


def plot_collapse_yielded(maps: Sequence[tuple[float, np.ndarray, np.ndarray]], dx: float,
                          path: PathLike, title: str = "", at_most: int = 6) -> Path:
    """The grains (alpha >= 0.5) coloured flowing (yielded, |tau| >= mus p) or static, one
    panel per written time (``maps``: t*, alpha and yielded on the (nz, nx) grid of
    square cells of side ``dx``, in L0), at most ``at_most`` of them spread over the run."""
    from matplotlib.colors import ListedColormap

    if len(maps) > at_most:
        keep = np.unique(np.linspace(0, len(maps) - 1, at_most).round().astype(int))
        maps = [maps[k] for k in keep]
    n = len(maps)
    ncols = min(2, n)
    nrows = math.ceil(n / ncols)
    nz, nx = maps[0][1].shape
    fig, grid = style.grid(nrows, ncols, 5.0, max(1.2, 5.0 * nz / nx) + 0.6)
    axes = list(grid.flat)
    colours = ListedColormap(["white", "0.55", style.colour(1)])   # air, static, flowing
    for ax, (t, alpha, yielded) in zip(axes, maps):
        state = np.where(alpha < 0.5, 0, np.where(yielded > 0.5, 2, 1))
        ax.imshow(state, origin="lower", cmap=colours, vmin=0, vmax=2,
                  extent=(0, nx * dx, 0, nz * dx), interpolation="nearest")
        ax.set_title(f"t* = {t:.3g}", fontsize="small")
        ax.set_xlabel(_X_OVER_L0)
        ax.set_ylabel("height z/L0")
    for ax in axes[n:]:
        ax.set_axis_off()
    handles = [Patch(color="0.55", label="static"), Patch(color=style.colour(1), label="flowing")]
    axes[0].legend(handles=handles, fontsize="x-small")
    if title:
        fig.suptitle(title, fontsize="medium")
    return style.save(fig, path)


def plot_growth_rates(series: Mapping[str, tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray,
                                                 float]],
                      path: PathLike, title: str = "") -> Path:
    """The growth rates of short waves (``series``: label to |k|, the measured rate, the
    theory's, the viscous rate eta k^2/rho and the theory's F): left, the rate over the
    viscous rate against |k| with the theory's -F (dashed), on a symmetric-log axis
    (above 0: growth); right, |sigma| against |k| (filled: growth, open: decay) with the
    theory's (dashed, as k^2)."""
    fig, axes = style.figure(2, width=5.0, height=4.0)
    for i, (label, (k, sigma, theory, viscous, F)) in enumerate(series.items()):
        c = style.colour(i)
        axes[0].plot(k, sigma / viscous, "o", color=c, label=label)
        axes[0].axhline(-F, color=c, lw=1, ls="--")
        grow = sigma > 0
        axes[1].plot(k[grow], sigma[grow], "o", color=c, label=label)
        axes[1].plot(k[~grow], -sigma[~grow], "o", mfc="none", color=c)
        axes[1].plot(k, np.abs(theory), "--x", lw=1, ms=5, color=c)
    axes[0].axhline(0, color="k", lw=0.5)
    axes[0].set_yscale("symlog", linthresh=1e-3, linscale=0.5)
    axes[0].set_ylabel(r"$\sigma\,\rho/(\eta k^2)$ (dashed: theory $-F$)")
    axes[1].set_yscale("log")
    axes[1].set_ylabel(r"$|\sigma|$ [1/s] at mid-depth (open: decay; x: theory)")
    for ax in axes:
        ax.set_xscale("log")
        ax.set_xlabel("|k| [1/m]")
    return style.finish(fig, axes, path, title)
