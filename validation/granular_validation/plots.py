"""PNG figures of the validation cases (matplotlib, Agg canvas, no pyplot global state).

Each function writes one PNG and returns its path.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.ticker import NullLocator

if TYPE_CHECKING:
    import pandas as pd

PathLike = str | os.PathLike[str]
#: An exact profile: values at the numeric points, (z, values) on its own grid, or f(z).
ExactProfile = (npt.ArrayLike | tuple[npt.ArrayLike, npt.ArrayLike]
                | Callable[[np.ndarray], npt.ArrayLike])
Series = tuple[npt.ArrayLike, npt.ArrayLike]


def _figure(n_panels: int = 1, width: float = 5.0,
            height: float = 4.0) -> tuple[Figure, list[Axes]]:
    fig = Figure(figsize=(width * n_panels, height), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(1, n_panels, squeeze=False)[0]
    return fig, list(axes)


def _save(fig: Figure, path: PathLike, dpi: int = 120) -> Path:
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=dpi, format="png")
    return out


def _finish(fig: Figure, axes: Sequence[Axes], path: PathLike, title: str = "") -> Path:
    """Grid and legend on every panel, the title, and the PNG."""
    for axis in axes:
        axis.grid(alpha=0.3)
        axis.legend(fontsize="x-small")
    if title:
        fig.suptitle(title, fontsize="medium")
    return _save(fig, path)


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
                  z_label: str = "z") -> Path:
    """Profiles across the depth, one panel per quantity (e.g. u, I, p).

    Numerical values as markers, the analytic solution as a line; the quantity is on the
    horizontal axis and ``z`` vertical.  Quantities in ``exact`` but not in ``numeric``
    (or vice versa) get a panel with only what exists.
    """
    zn = np.asarray(z, dtype=float)
    names = list(dict.fromkeys([*numeric, *exact]))
    if not names:
        raise ValueError("nothing to plot")
    fig, axes = _figure(len(names), width=3.6)
    for ax, name in zip(axes, names):
        if name in exact:
            ze, ve = _exact_curve(zn, exact[name])
            ax.plot(ve, ze, "-", color="k", lw=1.2, label="analytic")
        if name in numeric:
            ax.plot(np.asarray(numeric[name], dtype=float), zn, "o", ms=3.5, mfc="none",
                    color="C0", label="numeric")
        ax.set_xlabel(name)
        ax.set_ylabel(z_label)
        ax.grid(alpha=0.3)
    axes[0].legend(loc="best", fontsize="small")
    if title:
        fig.suptitle(title)
    return _save(fig, path)


def plot_convergence(N: npt.ArrayLike, errors: npt.ArrayLike, path: PathLike,
                     reference_orders: Sequence[float] = (1, 2),
                     extra_series: Mapping[str, Series] | None = None,
                     title: str = "", label: str = "granularInterFoam",
                     ylabel: str = "relative L2 error") -> Path:
    """Log-log error against resolution, with slopes ``N^-p`` through the first point.

    ``extra_series``: other results, e.g. ``{"Gerris": ([8, 16, 32, 64],
    [3.6e-2, 1.2e-2, 3.3e-3, 8.7e-4])}``.
    """
    n, e = np.asarray(N, dtype=float), np.asarray(errors, dtype=float)
    fig, (ax,) = _figure()
    ax.loglog(n, e, "o-", label=label)
    for k, (name, (n2, e2)) in enumerate((extra_series or {}).items()):
        ax.loglog(np.asarray(n2, float), np.asarray(e2, float), "s--", label=name,
                  color=f"C{k + 1}")
    span = np.array([n.min(), n.max()])
    for p in reference_orders:
        ax.loglog(span, e[np.argmin(n)] * (span / span[0]) ** (-p), ":", color="grey", lw=1)
        ax.annotate(f"order {p:g}", (span[1], e[np.argmin(n)] * (span[1] / span[0]) ** (-p)),
                    fontsize="small", color="grey")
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
    return _save(fig, path)


def plot_flow_rule(h_over_hstop: npt.ArrayLike, froude: npt.ArrayLike, path: PathLike,
                   beta: float = 0.136, bagnold: Series | None = None, title: str = "",
                   froude_label: str = r"$\bar u/\sqrt{gh}$",
                   unsteady: Series | None = None) -> Path:
    """Froude number against ``h / hstop``: simulated points, the Bagnold prediction of the
    local rheology (a curve ``(h/hstop, Fr)``) and Pouliquen's rule ``Fr = beta h / hstop``."""
    x, fr = np.asarray(h_over_hstop, dtype=float), np.asarray(froude, dtype=float)
    fig, (ax,) = _figure()
    xmax = 1.1 * float(max(x.max() if x.size else 0.0,
                           np.max(bagnold[0]) if bagnold is not None else 0.0,
                           np.max(unsteady[0]) if unsteady is not None and len(unsteady[0]) else 0.0))
    line = np.array([0.0, xmax])
    ax.plot(line, beta * line, "-", color="k",
            label=rf"Pouliquen $\beta h/h_{{stop}}$, $\beta$={beta:g}")
    if bagnold is not None:
        ax.plot(np.asarray(bagnold[0], float), np.asarray(bagnold[1], float), "--", color="C1",
                label="Bagnold, local $\\mu(I)$")
    ax.plot(x, fr, "o", color="C0", label="simulation")
    if unsteady is not None and len(unsteady[0]):
        ax.plot(np.asarray(unsteady[0], float), np.asarray(unsteady[1], float), "o",
                mfc="none", color="C0", label="simulation, not steady at its end time")
    ax.set_xlabel(r"$h/h_{stop}(\theta)$")
    ax.set_ylabel(froude_label)
    ax.set_xlim(0, xmax)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small")
    if title:
        ax.set_title(title)
    return _save(fig, path)


def plot_time_series(times: npt.ArrayLike, series: Mapping[str, npt.ArrayLike], path: PathLike,
                     title: str = "", ylabel: str = "", logy: bool = False,
                     vlines: Mapping[str, float] | None = None) -> Path:
    """Quantities against time; ``vlines`` marks instants, e.g. ``{"steady (0.1%)": 4.0}``."""
    t = np.asarray(times, dtype=float)
    fig, (ax,) = _figure(width=6.0)
    for name, values in series.items():
        ax.plot(t, np.asarray(values, dtype=float), "-", label=name)
    for k, (name, at) in enumerate((vlines or {}).items()):
        ax.axvline(at, ls="--", color=f"C{k + len(series)}", label=name)
    if logy:
        ax.set_yscale("log")
    ax.set_xlabel("t")
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small")
    if title:
        ax.set_title(title)
    return _save(fig, path)


def plot_heap_profile(depth: npt.ArrayLike, u: npt.ArrayLike, exact: Series, hc: float,
                      path: PathLike, hc_simulated: float | None = None, title: str = "",
                      note: str = "") -> Path:
    """Velocity against depth below the free surface, linear (left) and log u (right).

    ``exact`` is (depth, u) of the semi-analytic profile; ``hc`` the flowing depth of the
    formula, drawn as a line (and the simulated one dashed, when given).  The log panel
    shows the static zone below ``hc``; ``note`` is printed in it.
    """
    y, v = np.asarray(depth, dtype=float), np.asarray(u, dtype=float)
    ye, ve = (np.asarray(a, dtype=float) for a in exact)
    fig, axes = _figure(2, width=4.6, height=4.6)
    for ax, log in zip(axes, (False, True)):
        flowing = ve > 0
        ax.plot(ve[flowing] if log else ve, ye[flowing] if log else ye, "-", color="C0",
                label="semi-analytic (local μ(I))")
        shown = v > 0 if log else np.ones_like(v, dtype=bool)
        ax.plot(v[shown], y[shown], "o", ms=3, color="C1", label="granularInterFoam")
        ax.axhline(hc, color="k", ls=":", label=f"$h_c$ = W(tanθ − μs)/μw = {hc * 1e3:.3g} mm")
        if hc_simulated is not None:
            ax.axhline(hc_simulated, color="C1", ls="--",
                       label=f"$h_c$ simulated = {hc_simulated * 1e3:.3g} mm")
        ax.set_ylim(float(y.max()) * 1.02, 0)
        ax.set_ylabel("depth below the surface y [m]")
        ax.set_xlabel("u [m/s]" + (" (log)" if log else ""))
        if log:
            ax.set_xscale("log")
            if note:
                ax.text(0.03, 0.97, note, transform=ax.transAxes, fontsize="x-small",
                        va="top", wrap=True)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize="x-small", loc="lower right")
    if title:
        fig.suptitle(title, fontsize="medium")
    return _save(fig, path)


def plot_flowing_depth_law(hc_over_W_formula: npt.ArrayLike, hc_over_W: npt.ArrayLike,
                           labels: Sequence[str], path: PathLike, title: str = "") -> Path:
    """Simulated flowing depth hc/W against the formula (tanθ − μs)/μw, one marker per run."""
    x, y = np.asarray(hc_over_W_formula, dtype=float), np.asarray(hc_over_W, dtype=float)
    fig, (ax,) = _figure(width=5.2, height=4.6)
    groups: dict[str, list[int]] = {}
    for i, label in enumerate(labels):
        groups.setdefault(label, []).append(i)
    for k, (label, idx) in enumerate(groups.items()):
        ax.plot(x[idx], y[idx], "os^dv<>"[k % 7], color=f"C{k}", label=label)
    top = float(max(x.max(), y.max())) * 1.1
    line = np.array([0.0, top])
    ax.plot(line, line, "k-", lw=1, label="$h_c/W = (\\tan θ − μ_s)/μ_w$")
    ax.fill_between(line, 0.95 * line, 1.05 * line, color="k", alpha=0.08, label="±5 %")
    ax.set_xlim(0, top)
    ax.set_ylim(0, top)
    ax.set_xlabel("(tanθ − μs)/μw")
    ax.set_ylabel("simulated $h_c$/W")
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small")
    if title:
        ax.set_title(title)
    return _save(fig, path)


def plot_heap_3d(profiles: Mapping[str, Series], quasi2d: Series, hc: float, surface: Series,
                 W: float, path: PathLike, title: str = "") -> Path:
    """3D heap flow: u against depth for several columns with the quasi-2D solution
    (left), and the surface velocity across the width (right)."""
    fig, (ax, bx) = _figure(2, width=4.8, height=4.6)
    ye, ue = (np.asarray(a, dtype=float) for a in quasi2d)
    ax.plot(ue, ye, "k-", lw=1, label="quasi-2D semi-analytic")
    for k, (name, (y, u)) in enumerate(profiles.items()):
        ax.plot(np.asarray(u, dtype=float), np.asarray(y, dtype=float), "osd^"[k % 4],
                ms=3, color=f"C{k}", label=name)
    ax.axhline(hc, color="k", ls=":", label=f"$h_c$ quasi-2D = {hc * 1e3:.3g} mm")
    ax.set_ylim(float(ye.max()), 0)
    ax.set_xlabel("u [m/s]")
    ax.set_ylabel("depth below the surface [m]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize="x-small")
    yy, uu = (np.asarray(a, dtype=float) for a in surface)
    bx.plot(yy / W, uu, "o-", ms=3)
    bx.axhline(float(np.interp(ye.min(), ye, ue)), color="k", ls="--", lw=1,
               label="quasi-2D surface velocity")
    bx.set_xlabel("position across the width y/W")
    bx.set_ylabel("surface velocity [m/s]")
    bx.set_xlim(0, 1)
    bx.set_ylim(bottom=0)
    bx.grid(alpha=0.3)
    bx.legend(fontsize="x-small")
    if title:
        fig.suptitle(title, fontsize="medium")
    return _save(fig, path)


def plot_chute(x: npt.ArrayLike, surface: Mapping[str, npt.ArrayLike],
               mu: Mapping[str, npt.ArrayLike],
               across: tuple[npt.ArrayLike, Mapping[str, npt.ArrayLike]],
               depth: Mapping[str, npt.ArrayLike], L: float, W: float, tan_theta: float,
               mu_range: tuple[float, float], interior: tuple[float, float], path: PathLike,
               title: str = "") -> Path:
    """Chute flow in the manner of Holyoake & McElwaine's Fig. 23: (a) surface
    velocities along the chute, (b) effective friction coefficients along it with
    tanθ, μs and μ2 and the interior where they are compared shaded, (c) surface
    velocity across the width at several stations, (d) flow depth."""
    fig = Figure(figsize=(10.0, 7.6), layout="constrained")
    FigureCanvasAgg(fig)
    (ax, bx), (cx, dx) = fig.subplots(2, 2)
    xs = np.asarray(x, dtype=float)
    for k, (name, u) in enumerate(surface.items()):
        ax.plot(xs, np.asarray(u, dtype=float), "-", color=f"C{k}", label=name)
    ax.set_xlabel("distance down the chute x [m]")
    ax.set_ylabel("velocity [m/s]")
    ax.set_title("(a) surface velocities", fontsize="medium", loc="left")
    for k, (name, m) in enumerate(mu.items()):
        bx.plot(xs, np.asarray(m, dtype=float), "-" if k % 2 == 0 else "--", color=f"C{k}",
                label=name)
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
    for k, (name, u) in enumerate(profiles.items()):
        cx.plot(ys, np.asarray(u, dtype=float), "o-", ms=3, color=f"C{k}", label=f"x = {name}")
    cx.set_xlim(0, 1)
    cx.set_xlabel("position across the width y/W")
    cx.set_ylabel("surface velocity [m/s]")
    cx.set_title("(c) across the width", fontsize="medium", loc="left")
    for k, (name, h) in enumerate(depth.items()):
        dx.plot(xs, 1e3 * np.asarray(h, dtype=float), "-", color=f"C{k}", label=name)
    dx.set_ylim(bottom=0)
    dx.set_xlabel("distance down the chute x [m]")
    dx.set_ylabel("flow depth [mm]")
    dx.set_title("(d) flow depth", fontsize="medium", loc="left")
    return _finish(fig, (ax, bx, cx, dx), path, title)


def plot_chute_study(table: pd.DataFrame, profiles: Mapping[str, pd.DataFrame],
                     steady_mu: float, path: PathLike) -> Path:
    """Chute study: (a) centreline surface velocity along the chute for every run
    (colour: θ; line style: q), (b) the effective friction over x/L = 0.6–0.9
    against θ, split into base and walls, with tanθ and the band where the
    flow counts as steady; marker: the regime."""
    fig, (ax, bx) = _figure(2, width=5.2, height=4.4)
    thetas = sorted(set(table["theta [deg]"]))
    fluxes = sorted(set(table["q [kg/s]"]))
    styles = ("--", "-", ":", "-.")
    for (_, row), (name, along) in zip(table.iterrows(), profiles.items()):
        k, j = thetas.index(row["theta [deg]"]), fluxes.index(row["q [kg/s]"])
        ax.plot(along["x"], along["u_surface_centre"], styles[j % 4], color=f"C{k}",
                label=f"θ = {row['theta [deg]']:g}°" if j == len(fluxes) // 2 else None)
    for j, q in enumerate(fluxes):
        ax.plot([], [], styles[j % 4], color="k", label=f"q = {q:g} kg/s")
    ax.set_xlabel("distance down the chute x [m]")
    ax.set_ylabel("centreline surface velocity [m/s]")
    ax.set_title("(a) surface velocity", fontsize="medium", loc="left")
    t = np.linspace(min(thetas) - 0.5, max(thetas) + 0.5, 50)
    tan = np.tan(np.radians(t))
    bx.plot(t, tan, "k-", lw=1, label="tanθ")
    bx.fill_between(t, tan - steady_mu, tan + steady_mu, color="0.85", label="steady band")
    markers = {"steady": "o", "developing": "D", "accelerating": "^", "decelerating": "v"}
    for j, q in enumerate(fluxes):
        rows = table[table["q [kg/s]"] == q]
        th = rows["theta [deg]"].to_numpy() + 0.15 * (j - (len(fluxes) - 1) / 2)
        bx.plot(th, rows["mu_base"], "s", mfc="none", color=f"C{j}", ms=4)
        for x, m, r in zip(th, rows["mu_stress"], rows["regime"]):
            bx.plot(x, m, markers[r], color=f"C{j}", ms=6)
        bx.plot([], [], "o", color=f"C{j}", label=f"base + walls, q = {q:g}")
    bx.plot([], [], "s", mfc="none", color="k", label="base alone")
    for r, m in markers.items():
        bx.plot([], [], m, color="0.4", label=r)
    bx.set_xlabel("chute angle θ [deg]")
    bx.set_ylabel("effective friction, x/L = 0.6–0.9")
    bx.set_title("(b) friction and regime", fontsize="medium", loc="left")
    return _finish(fig, (ax, bx), path)
