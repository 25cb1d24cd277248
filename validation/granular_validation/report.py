"""Short markdown reports of validation runs (tables, figures, notes)."""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from numbers import Integral, Real
from pathlib import Path

import pandas as pd

PathLike = str | os.PathLike[str]


def _cell(value: object, float_format: str) -> str:
    if isinstance(value, Real) and not isinstance(value, bool | Integral):
        v = float(value)
        text = "NaN" if math.isnan(v) else float_format.format(v)
    else:
        text = str(value)
    return text.replace("|", r"\|").replace("\n", " ")


def markdown_table(frame: pd.DataFrame, float_format: str = "{:.4g}",
                   index: bool | None = None) -> str:
    """A GitHub-flavoured markdown table of ``frame`` (no ``tabulate`` needed).

    Floats use ``float_format``; numeric columns are right-aligned.  The index is written
    when ``index`` is True, or by default when it is not a plain 0..n-1 range.
    """
    if index is None:
        index = not isinstance(frame.index, pd.RangeIndex) or frame.index.name is not None
    data = frame.reset_index() if index else frame
    header = [str(c) for c in data.columns]
    align = ["---:" if pd.api.types.is_numeric_dtype(data[c]) else ":---" for c in data.columns]
    rows = [[_cell(v, float_format) for v in row] for row in data.itertuples(index=False)]
    lines = ["| " + " | ".join(cells) + " |" for cells in [header, align, *rows]]
    return "\n".join(lines)


def write_markdown_report(path: PathLike, title: str,
                          tables: Sequence[tuple[str, pd.DataFrame]] = (),
                          figures: Sequence[tuple[str, str]] = (),
                          notes: Sequence[str] = (), float_format: str = "{:.4g}") -> Path:
    """Write ``# title``, then each table under its caption, each figure
    (``![caption](relative png path)``) and the notes as a bullet list.  Returns the path."""
    parts = [f"# {title}", ""]
    for caption, frame in tables:
        parts += [f"**{caption}**", "", markdown_table(frame, float_format), ""]
    for caption, png in figures:
        parts += [f"![{caption}]({Path(png).as_posix()})", "", f"*{caption}*", ""]
    if notes:
        parts += ["## Notes", ""] + [f"- {note}" for note in notes] + [""]
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text("\n".join(parts))
    return out
