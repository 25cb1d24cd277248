"""The style of every figure of the harness, and the helpers that keep it (matplotlib, Agg
canvas, no pyplot global state): a figure of panels (:func:`figure`, :func:`grid`), one
colour per series (:func:`colour`, :class:`ColourKey`), notes and legends placed off the
data (:func:`note`, :func:`place_boxes`), and the files (:func:`finish`, :func:`save`).

Every figure function writes a PNG and, beside it with the same stem, a PDF (vector graphics with
TrueType fonts, for papers), and returns the PNG's path.  Every figure keeps to these rules:

- an axis label carries its unit in brackets (``u [m/s]``) or names a dimensionless
  quantity (``Froude number``, ``depth ratio``, ``relative L2 error``, ``I``);
- a legend sits in a corner of its axes that no data point, curve, band edge or text
  crosses, else outside the axes (the figure widens so that the axes keep their size);
- a colour means one thing throughout a figure; references (analytic solutions, laws,
  slopes) are black or grey;
- a run that did not reach a steady state is drawn hollow and labelled
  :data:`NOT_STEADY`: it is kept out of every fit drawn.
"""

from __future__ import annotations

import math
import os
import textwrap
from collections.abc import Sequence
from pathlib import Path

import matplotlib as mpl
import numpy as np
import numpy.typing as npt
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg, RendererAgg
from matplotlib.collections import PathCollection
from matplotlib.figure import Figure
from matplotlib.legend import Legend
from matplotlib.offsetbox import AnchoredOffsetbox, AnchoredText
from matplotlib.transforms import Bbox

PathLike = str | os.PathLike[str]

#: Resolution of the PNGs [dots per inch]; the PDFs are vector graphics
DPI = 120

#: Legend label of the runs that did not reach a steady state (drawn hollow, not fitted)
NOT_STEADY = "not steady, not fitted"

#: Where a legend may go inside its axes, in order of preference
_INSIDE = ("upper left", "upper right", "lower left", "lower right",
           "upper center", "lower center", "center left", "center right")

#: Colours of the data series (tab10 without its grey, which marks references here)
_SERIES_COLOURS = tuple(f"C{k}" for k in (0, 1, 2, 3, 4, 5, 6, 8, 9))

#: Markers of the categories drawn as points, in order
MARKERS = "os^Dv<>ph"

#: Sampling step [pixels] along a drawn line when checking what a legend covers
_STEP = 2.0

#: Clearance [pixels] between a legend inside the axes and the data
_CLEARANCE = 3.0


def colour(k: int) -> str:
    return _SERIES_COLOURS[k % len(_SERIES_COLOURS)]


def grid(nrows: int, ncols: int, width: float, height: float) -> tuple[Figure, np.ndarray]:
    """A figure of nrows x ncols panels, each ``width`` x ``height`` inches."""
    fig = Figure(figsize=(width * ncols, height * nrows), dpi=DPI, layout="constrained")
    FigureCanvasAgg(fig)
    return fig, fig.subplots(nrows, ncols, squeeze=False)


def figure(n_panels: int = 1, width: float = 5.0,
           height: float = 4.0) -> tuple[Figure, list[Axes]]:
    fig, axes = grid(1, n_panels, width, height)
    return fig, list(axes[0])


# ---------------------------------------------------------------------------------------
# Legends off the data

def _sampled(xy: np.ndarray) -> np.ndarray:
    """The points of a polyline in display coordinates, with every segment sampled each
    :data:`_STEP` pixels (at most 4000 samples per segment: parts far outside the axes
    are clipped anyway)."""
    if len(xy) < 2:
        return xy
    parts = [xy[:1]]
    for a, b in zip(xy[:-1], xy[1:]):
        n = int(min(4000, max(1, math.ceil(float(np.hypot(*(b - a))) / _STEP))))
        s = np.linspace(0.0, 1.0, n + 1)[1:, None]
        parts.append(a + s * (b - a))
    return np.concatenate(parts)


def _finite(xy: np.ndarray) -> np.ndarray:
    return xy[np.isfinite(xy).all(axis=1)] if xy.size else xy.reshape(0, 2)


def _data_points(ax: Axes) -> np.ndarray:
    """Display coordinates of what a legend must not cover: the markers of ax, its curves
    sampled every few pixels, and the edges of its filled bands (their inside is shading)."""
    points = [np.empty((0, 2))]
    for line in ax.get_lines():
        if not line.get_visible():
            continue
        xy = _finite(line.get_transform().transform(np.asarray(line.get_xydata(), float)))
        drawn = line.get_linestyle() not in ("None", "none", "", " ")
        points.append(_sampled(xy) if drawn else xy)
    for coll in ax.collections:
        if not coll.get_visible():
            continue
        if isinstance(coll, PathCollection):
            points.append(_finite(coll.get_offset_transform().transform(coll.get_offsets())))
            continue
        transform = coll.get_transform()
        for path in coll.get_paths():
            points.append(_sampled(_finite(transform.transform(path.vertices))))
    return np.concatenate(points)


def _covers(box: Bbox, points: np.ndarray, others: Sequence[Bbox]) -> bool:
    b = box.padded(_CLEARANCE)
    inside = ((points[:, 0] >= b.x0) & (points[:, 0] <= b.x1)
              & (points[:, 1] >= b.y0) & (points[:, 1] <= b.y1))
    return bool(inside.any()) or any(b.overlaps(o) for o in others)


def _boxes(ax: Axes) -> list[Legend | AnchoredOffsetbox]:
    """The legend and the anchored notes of ax."""
    found: list[Legend | AnchoredOffsetbox] = [a for a in ax.artists
                                               if isinstance(a, AnchoredOffsetbox)]
    legend = ax.get_legend()
    return ([legend] if legend is not None else []) + found


def _set_loc(box: Legend | AnchoredOffsetbox, loc: str) -> None:
    if isinstance(box, Legend):
        box.set_loc(loc)
    else:
        box.loc = AnchoredOffsetbox.codes[loc]


def place_boxes(fig: Figure) -> None:
    """Put every legend and note of the figure's axes in the first corner that leaves the
    data, the texts and the other boxes of its axes uncovered, else out to the right of
    its axes, widening the figure by the box.  A box moved out narrows the layout, which
    may bring data under a box placed before: placing repeats until nothing moves."""
    outside: set[int] = set()
    for _ in range(len(fig.axes) + 2):
        fig.draw_without_rendering()
        renderer: RendererAgg = fig.canvas.get_renderer()
        moved = False
        for ax in fig.axes:
            points = _data_points(ax)
            taken = [t.get_window_extent(renderer) for t in ax.texts if t.get_visible()]
            for box in _boxes(ax):
                if id(box) in outside:
                    continue
                for loc in _INSIDE:
                    _set_loc(box, loc)
                    extent = box.get_window_extent(renderer)
                    if not _covers(extent, points, taken):
                        break
                else:
                    _set_loc(box, "upper left")
                    box.set_bbox_to_anchor((1.02, 1.0), transform=ax.transAxes)
                    fig.set_figwidth(fig.get_figwidth() + extent.width / fig.dpi + 0.1)
                    outside.add(id(box))
                    moved = True
                    continue
                taken.append(extent)
        if not moved:
            return


def note(ax: Axes, text: str, width: int = 48) -> None:
    """A framed note in ax, placed like a legend (off the data)."""
    box = AnchoredText(textwrap.fill(text, width), loc="upper left",
                       prop={"fontsize": "x-small"}, frameon=True)
    box.patch.set_alpha(0.85)
    ax.add_artist(box)


def save(fig: Figure, path: PathLike) -> Path:
    """Place the legends off the data, write the PNG at ``path`` and a PDF of the same
    stem beside it; the PNG's path."""
    out = Path(path)
    if out.suffix.lower() != ".png":
        raise ValueError(f"{out}: a figure's path ends in .png (its PDF goes beside it)")
    out.parent.mkdir(parents=True, exist_ok=True)
    place_boxes(fig)
    fig.savefig(out, dpi=DPI, format="png")
    # TrueType fonts in the PDF (journals refuse Type 3), no creation date (re-runs
    # write the same bytes)
    with mpl.rc_context({"pdf.fonttype": 42}):
        fig.savefig(out.with_suffix(".pdf"), format="pdf", metadata={"CreationDate": None})
    return out


def finish(fig: Figure, axes: Sequence[Axes], path: PathLike, title: str = "") -> Path:
    """Grid and legend on every panel, the title, and the figure files."""
    for axis in axes:
        axis.grid(alpha=0.3)
        axis.legend(fontsize="x-small")
    if title:
        fig.suptitle(title, fontsize="medium")
    return save(fig, path)


class ColourKey:
    """One colour per series name across all panels of a figure."""

    def __init__(self) -> None:
        self._names: dict[str, str] = {}

    def __call__(self, name: str) -> str:
        return self._names.setdefault(name, colour(len(self._names)))


def steady_mask(steady: Sequence[bool] | npt.ArrayLike | None, n: int) -> np.ndarray:
    if steady is None:
        return np.ones(n, dtype=bool)
    mask = np.asarray(steady, dtype=bool)
    if mask.shape != (n,):
        raise ValueError(f"steady has shape {mask.shape}, the data {n} points")
    return mask


