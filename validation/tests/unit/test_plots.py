"""Tests of granular_validation.plots.figures and of the studies' figures: every function writes
a PNG and a PDF beside it; axis labels carry units or name a dimensionless quantity;
no legend covers data; the chute study's colours mean θ alone; the fits of the studies
use the steady runs only."""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from matplotlib.collections import PathCollection
from matplotlib.colors import to_rgb
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.offsetbox import AnchoredOffsetbox
from matplotlib.transforms import Bbox

from granular_validation.physics import bagnold, friction
from granular_validation.plots import figures as plots, style

PNG = b"\x89PNG\r\n\x1a\n"

#: An axis label names a unit in brackets, or one of these dimensionless quantities
UNIT = re.compile(r"\[[^\]]+\]")
DIMENSIONLESS = ("number", "ratio", "relative", "error", "friction", "cells")
SYMBOLS = ("I",)  # the inertial number, dimensionless by definition


@pytest.fixture
def figures(monkeypatch) -> list[Figure]:
    """The figures the plot functions save, as they are when written."""
    saved: list[Figure] = []
    original = style.save

    def capture(fig, path):
        out = original(fig, path)
        saved.append(fig)
        return out

    monkeypatch.setattr(style, "save", capture)
    return saved


def assert_files(png: Path) -> None:
    data = png.read_bytes()
    assert png.suffix == ".png" and data[:8] == PNG and len(data) > 5000
    pdf = png.with_suffix(".pdf")
    assert pdf.is_file(), f"no PDF beside {png}"
    assert pdf.read_bytes()[:5] == b"%PDF-" and pdf.stat().st_size > 5000


def assert_units(fig: Figure) -> None:
    for ax in fig.axes:
        for label in (ax.get_xlabel(), ax.get_ylabel()):
            assert (UNIT.search(label) or any(w in label for w in DIMENSIONLESS)
                    or label in SYMBOLS), f"axis label {label!r}: no unit, not dimensionless"


def _marker_pad(line: Line2D, fig: Figure) -> float:
    """Half the marker size in pixels: a marker whose centre is that close covers the box."""
    return 0.5 * line.get_markersize() * fig.dpi / 72.0 if line.get_marker() not in (
        None, "None", "none", "", " ") else 0.0


def covered_data(fig: Figure, box: Bbox) -> list[str]:
    """What of the figure's data the box (display coordinates) covers: markers (with their
    size), line segments and band outlines, exactly (Path.intersects_bbox), and texts.
    Only the visible part of each axes counts."""
    found = []
    for ax in fig.axes:
        region = Bbox.intersection(box, ax.bbox)
        if region is None:
            continue
        for line in ax.get_lines():
            if not line.get_visible():
                continue
            xy = line.get_transform().transform(np.asarray(line.get_xydata(), float))
            xy = xy[np.isfinite(xy).all(axis=1)]
            if line.get_marker() not in (None, "None", "none", "", " "):
                pad = _marker_pad(line, fig)
                near = region.padded(pad)
                if any(near.contains(x, y) for x, y in xy):
                    found.append(f"marker of {line.get_label()!r}")
            if line.get_linestyle() not in ("None", "none", "", " ") and len(xy) > 1:
                path = line.get_transform().transform_path(line.get_path())
                if path.intersects_bbox(region, filled=False):
                    found.append(f"line {line.get_label()!r}")
        for coll in ax.collections:
            if isinstance(coll, PathCollection):
                offsets = coll.get_offset_transform().transform(coll.get_offsets())
                if any(region.contains(x, y) for x, y in offsets):
                    found.append("scatter point")
            else:
                for path in coll.get_paths():
                    if coll.get_transform().transform_path(path).intersects_bbox(
                            region, filled=False):
                        found.append("band edge")
        renderer = fig.canvas.get_renderer()
        for text in ax.texts:
            if text.get_visible() and text.get_window_extent(renderer).overlaps(region):
                found.append(f"text {text.get_text()!r}")
    return found


def legend_boxes(fig: Figure) -> list[Bbox]:
    renderer = fig.canvas.get_renderer()
    boxes = [leg.get_window_extent(renderer) for leg in fig.legends]
    for ax in fig.axes:
        if ax.get_legend() is not None:
            boxes.append(ax.get_legend().get_window_extent(renderer))
        boxes += [a.get_window_extent(renderer) for a in ax.artists
                  if isinstance(a, AnchoredOffsetbox)]
    return boxes


def assert_legends_off_data(fig: Figure) -> None:
    fig.draw_without_rendering()  # the layout as saved
    boxes = legend_boxes(fig)
    assert boxes, "the figure has no legend"
    for box in boxes:
        assert not covered_data(fig, box), f"a legend covers {covered_data(fig, box)}"


# ---------------------------------------------------------------------------------------
# One builder per plot function: (tmp_path) -> the PNG written

def profiles(tmp_path: Path) -> Path:
    h, th, d = 0.01, math.radians(25), 5e-4
    law = friction.JopLaw(math.tan(math.radians(20.9)), math.tan(math.radians(32.76)), 0.279)
    I = bagnold.inertial_number_on_slope(th, law)
    z = (np.arange(16) + 0.5) / 16 * h
    grains = dict(h=h, theta=th, rho_s=2500.0, phi=0.6, g=9.81)
    exact_u = lambda zz: bagnold.bagnold_velocity(zz, d=d, I_theta=I, **grains)
    p_bed = 0.6 * 2500 * 9.81 * math.cos(th) * h
    numeric = {"u [m/s]": exact_u(z) * 1.01, "I": np.full_like(z, I),
               "p [Pa]": bagnold.bagnold_pressure(z, **grains)}
    # the three accepted forms of an exact profile: callable, values at z, (z, values)
    exact = {"u [m/s]": exact_u, "I": np.full_like(z, I),
             "p [Pa]": (np.array([0, h]), np.array([p_bed, 0]))}
    return plots.plot_profiles(z, numeric, exact, tmp_path / "fig" / "profiles.png", "Bagnold")


def convergence(tmp_path: Path) -> Path:
    gerris = ([8, 16, 32, 64], [3.6e-2, 1.2e-2, 3.3e-3, 8.7e-4])
    return plots.plot_convergence([8, 16, 32, 64, 128], [2.8e-3, 7e-4, 1.7e-4, 2.8e-5, 1.3e-5],
                                  tmp_path / "conv.png", extra_series={"Gerris": gerris},
                                  title="Bagnold", steady=[True] * 4 + [False], fit=(2.0, 0.18))


def flow_rule(tmp_path: Path) -> Path:
    x = np.array([0.5, 1.5, 3.0, 6.0, 12.0, 23.0, 31.0])
    bagnold = np.linspace(0.5, 190, 10)
    return plots.plot_flow_rule(x, 0.136 * x * 1.05, tmp_path / "rule.png",
                                bagnold=(bagnold, 0.13 * bagnold),
                                unsteady=([47.0, 124.0, 187.0], [6.3, 14.3, 18.2]),
                                fitted_beta=0.14)


def time_series(tmp_path: Path) -> Path:
    t = np.linspace(0, 6, 200)
    return plots.plot_time_series(t, {"u(h)": 0.4 * (1 - np.exp(-t / 0.61))}, tmp_path / "ts.png",
                                  ylabel="u(h) [m/s]", vlines={"steady (0.1 %)": 4.2})


def heap_profile(tmp_path: Path) -> Path:
    y = np.linspace(0, 0.02, 41)
    exact = np.where(y < 0.011, 0.16 * np.clip(1 - y / 0.011, 0, 1) ** 1.5, 0.0)
    u = exact + np.where(y > 0.011, 8e-6 * np.exp(-(y - 0.011) / 0.004), 0.0)
    return plots.plot_heap_profile(y, u, (y, exact), 0.011, tmp_path / "heap.png",
                                   hc_simulated=0.0111, title="heap",
                                   note="Below hc a local rheology gives a static zone: the "
                                        "creep measured in heaps needs a nonlocal rheology.")


def flowing_depth(tmp_path: Path) -> Path:
    f = np.array([0.11, 0.22, 0.33, 0.45] * 3)
    return plots.plot_flowing_depth_law(f, f * 1.003, [f"W = {w} d" for w in [50] * 4 + [100] * 4
                                                       + [200] * 4], tmp_path / "depth.png",
                                        steady=[k != 5 for k in range(12)], fitted_slope=1.003)


def heap_3d(tmp_path: Path) -> Path:
    y = np.linspace(0, 0.02, 41)
    prof = lambda a, hc: (y, a * np.clip(1 - y / hc, 0, 1) ** 1.5)
    ya = np.linspace(0.0005, 0.0245, 20)
    return plots.plot_heap_3d({"centre": prof(0.16, 0.011), "next to a wall": prof(0.1, 0.006)},
                              prof(0.056, 0.0055), 0.0055,
                              (ya, 0.157 - 0.1 * ((ya - 0.0125) / 0.0125) ** 4), 0.025,
                              tmp_path / "heap3d.png", title="3D heap")


def chute(tmp_path: Path) -> Path:
    x = np.linspace(0.015, 2.985, 100)
    u = 1.9 + 0.6 * x
    mu = {"stresses": 0.66 + 0 * x, "momentum": 0.66 + 0.01 * np.sin(x)}
    across = (np.linspace(0.00625, 0.19375, 16), {"0.5 L": 3 - (np.linspace(-1, 1, 16) ** 8)})
    return plots.plot_chute(x, {"centreline": u, "wall": 0.95 * u}, mu, across,
                            {"centreline": 0.03 - 0.003 * x, "width average": 0.031 - 0.003 * x},
                            3.0, 0.2, math.tan(math.radians(38)), (0.54, 0.68), (0.2, 0.1),
                            tmp_path / "chute.png", title="chute")


THETAS, FLUXES = (34.0, 38.0, 42.0), (8.9, 35.6)


def chute_study_data() -> tuple[pd.DataFrame, dict[str, pd.DataFrame]]:
    """A study table and its profiles; each run's velocity tells its θ and q apart."""
    x = np.linspace(0.015, 2.985, 60)
    rows, profiles = [], {}
    for q in FLUXES:
        for th in THETAS:
            tan = math.tan(math.radians(th))
            regime = {34.0: "steady", 38.0: "developing"}.get(th, "accelerating")
            mu = tan - (0.01 if regime != "accelerating" else 0.1) + 1e-4 * q
            rows.append({"theta [deg]": th, "q [kg/s]": q, "mu_base": mu - 0.03,
                         "mu_stress": mu, "regime": regime})
            profiles[f"theta{th:g}_q{q:g}"] = pd.DataFrame(
                {"x": x, "u_surface_centre": 1 + 0.1 * th * np.sqrt(x) + q})
    return pd.DataFrame(rows), profiles


def chute_study(tmp_path: Path) -> Path:
    table, profiles = chute_study_data()
    return plots.plot_chute_study(table, profiles, 0.02, tmp_path / "s.png")


BUILDERS: dict[str, Callable[[Path], Path]] = {
    f.__name__: f for f in (profiles, convergence, flow_rule, time_series, heap_profile,
                            flowing_depth, heap_3d, chute, chute_study)}


@pytest.mark.parametrize("name", BUILDERS)
def test_figure_files_units_and_legends(name, tmp_path, figures):
    png = BUILDERS[name](tmp_path)
    assert_files(png)
    (fig,) = figures
    assert_units(fig)
    assert_legends_off_data(fig)


def test_profiles_refuses_mismatched_exact_and_non_png(tmp_path):
    with pytest.raises(ValueError):
        plots.plot_profiles(np.ones(4), {}, {"u [m/s]": np.ones(3)}, tmp_path / "bad.png")
    with pytest.raises(ValueError, match="png"):
        plots.plot_time_series([0, 1], {"u": [0, 1]}, tmp_path / "t.pdf", ylabel="u [m/s]")


def test_legend_goes_outside_when_no_corner_is_free(tmp_path, figures):
    """Curves through every corner: the legend leaves the axes, the figure widens."""
    t = np.linspace(0, 6, 300)
    series = {"rising [m/s]": t, "falling [m/s]": 6 - t, "top [m/s]": np.full_like(t, 6.0),
              "bottom [m/s]": np.zeros_like(t), "middle [m/s]": np.full_like(t, 3.0)}
    plots.plot_time_series(t, series, tmp_path / "full.png", ylabel="u [m/s]")
    (fig,) = figures
    fig.draw_without_rendering()
    ax = fig.axes[0]
    box = ax.get_legend().get_window_extent(fig.canvas.get_renderer())
    assert box.x0 >= ax.bbox.x1, "the legend stayed inside axes full of data"
    assert fig.get_figwidth() > 6.0
    assert_legends_off_data(fig)


def test_legend_check_sees_covered_data(figures, tmp_path):
    """The overlap check itself: a legend forced onto a curve is reported."""
    time_series(tmp_path)
    (fig,) = figures
    ax = fig.axes[0]
    ax.get_legend().set_loc("center right")  # onto the curve's plateau at 0.4
    ax.set_ylim(0.35, 0.45)
    fig.draw_without_rendering()
    (box,) = legend_boxes(fig)
    assert covered_data(fig, box)


def _colour(line: Line2D) -> tuple[float, float, float]:
    return tuple(round(c, 4) for c in to_rgb(line.get_color()))


def _neutral(rgb: tuple[float, float, float]) -> bool:
    return max(rgb) - min(rgb) < 1e-3  # black, white and greys mark references


def test_chute_study_colour_is_theta_and_marker_is_q(tmp_path, figures):
    table, profiles = chute_study_data()
    plots.plot_chute_study(table, profiles, 0.02, tmp_path / "s.png")
    (fig,) = figures
    by_colour: dict[tuple, set[float]] = {}
    by_marker: dict[str, set[float]] = {}
    fills: dict[str, set[str]] = {}
    along, friction = fig.axes
    velocity = {name: p["u_surface_centre"].to_numpy() for name, p in profiles.items()}
    for line in along.get_lines():
        y = np.asarray(line.get_ydata(), float)
        (name,) = [n for n, v in velocity.items() if v.shape == y.shape and np.allclose(v, y)]
        row = table.iloc[list(profiles).index(name)]
        by_colour.setdefault(_colour(line), set()).add(row["theta [deg]"])
        by_marker.setdefault(line.get_marker(), set()).add(row["q [kg/s]"])
    for line in friction.get_lines():
        rgb = _colour(line)
        if _neutral(rgb):
            continue
        x = float(np.mean(line.get_xdata()))
        theta = min(THETAS, key=lambda th: abs(th - x))
        by_colour.setdefault(rgb, set()).add(theta)
        if line.get_marker() not in ("None", "_"):  # the bars of the base alone: any q
            y = float(np.mean(line.get_ydata()))
            row = table[(table["theta [deg]"] == theta)
                        & np.isclose(table["mu_stress"], y)].iloc[0]
            by_marker.setdefault(line.get_marker(), set()).add(row["q [kg/s]"])
            fills.setdefault(row["regime"], set()).add(line.get_fillstyle())
    assert all(len(v) == 1 for v in by_colour.values()), by_colour
    assert len(by_colour) == len(THETAS)  # and θ → colour is one-to-one
    assert all(len(v) == 1 for v in by_marker.values()), by_marker
    assert len(by_marker) == len(FLUXES)
    assert fills == {"steady": {"full"}, "developing": {"left"}, "accelerating": {"none"}}


def test_chute_figure_colour_names_one_series(tmp_path, figures):
    """Across the four panels a colour is one series (the centreline in (a) and (d))."""
    chute(tmp_path)
    (fig,) = figures
    names: dict[tuple, set[str]] = {}
    for ax in fig.axes:
        for line in ax.get_lines():
            rgb = _colour(line)
            if not _neutral(rgb):
                names.setdefault(rgb, set()).add(line.get_label())
    assert all(len(v) == 1 for v in names.values()), names
    assert {"centreline"} in names.values()


def _fit_line(fig: Figure, start: str) -> Line2D:
    (line,) = [ln for ax in fig.axes for ln in ax.get_lines()
               if ln.get_label().startswith(start)]
    return line


def _hollow_points(fig: Figure) -> set[tuple[float, float]]:
    return {(round(float(x), 6), round(float(y), 6)) for ax in fig.axes
            for ln in ax.get_lines() if ln.get_markerfacecolor() == "none"
            for x, y in zip(ln.get_xdata(), ln.get_ydata())}


def test_flow_rule_fits_the_steady_runs_only(tmp_path, figures):
    from granular_validation.studies import flow_rule as study

    x = np.array([1.0, 2.0, 5.0, 10.0, 60.0, 120.0])
    steady = np.array([True, True, True, True, False, False])
    table = pd.DataFrame({"theta [deg]": 25.0, "h/d": 10 * x, "h/hstop": x,
                          "Fr simulated": np.where(steady, 0.13 * x, 0.05 * x),
                          "Fr Bagnold": 0.13 * x, "Fr Pouliquen": 0.136 * x,
                          "steady (1e-3 over last 20%)": steady, "endTime [s]": 10.0})
    png = study.write_outputs(tmp_path, table)
    assert_files(png)
    (fig,) = figures
    fit = _fit_line(fig, "least squares")
    slope = np.diff(fit.get_ydata()) / np.diff(fit.get_xdata())
    assert slope == pytest.approx(0.13, rel=1e-12)  # the unsteady runs (0.05) left out
    assert _hollow_points(fig) == {(60.0, 3.0), (120.0, 6.0)}
    labels = [t.get_text() for leg in (ax.get_legend() for ax in fig.axes) for t in leg.get_texts()]
    assert style.NOT_STEADY in labels
    assert "β = 0.1300" in (tmp_path / "flow_rule.md").read_text()
    assert_legends_off_data(fig)


def test_flowing_depth_fits_the_steady_runs_only(tmp_path, figures):
    from granular_validation.studies import heap_study as study

    formula = np.array([0.11, 0.22, 0.33, 0.45])
    steady = np.array([True, False, True, True])
    simulated = np.where(steady, 1.01 * formula, 1.5 * formula)
    table = pd.DataFrame({"theta [deg]": [23.0, 25.0, 27.0, 29.0], "W/d": 100.0,
                          "(tan θ - μs)/μw": formula, "hc/W simulated": simulated,
                          "steady (1e-4)": steady})
    png = study.write_outputs(tmp_path, table)
    assert_files(png)
    (fig,) = figures
    fit = _fit_line(fig, "least squares")
    assert np.diff(fit.get_ydata()) / np.diff(fit.get_xdata()) == pytest.approx(1.01, rel=1e-12)
    assert _hollow_points(fig) == {(0.22, 0.33)}
    assert "k = 1.0100" in (tmp_path / "flowing_depth.md").read_text()


def test_convergence_fits_the_steady_runs_only(tmp_path, figures):
    from granular_validation.studies import convergence as study

    nz = np.array([8, 16, 32, 64, 128])
    steady = np.array([True, True, True, True, False])
    l2 = np.where(steady, 0.2 * nz ** -2.0, 0.2 * 64.0 ** -2.0)  # the last one stalled
    table = pd.DataFrame({"nz": nz, "L2(u)": l2, study.STEADY: steady})
    png = study.write_outputs(tmp_path, table)
    assert_files(png)
    (fig,) = figures
    fit = _fit_line(fig, "least squares")
    assert fit.get_label().endswith("order 2.00")
    x, y = np.log(fit.get_xdata()), np.log(fit.get_ydata())
    assert -np.diff(y) / np.diff(x) == pytest.approx(2.0, rel=1e-9)
    assert _hollow_points(fig) == {(128.0, round(0.2 / 64 ** 2, 6))}
    assert "over the 4 steady runs): 2.00" in (tmp_path / "convergence.md").read_text()


def test_pdf_is_reproducible(tmp_path):
    a = time_series(tmp_path / "a").with_suffix(".pdf").read_bytes()
    b = time_series(tmp_path / "b").with_suffix(".pdf").read_bytes()
    assert a == b
