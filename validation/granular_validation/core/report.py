"""Short markdown reports of validation runs (tables, figures, notes) and their pass/fail checks.

Every tutorial's validation driver ends the same way: its checks (an error against its
tolerance) go into ``checks.csv`` and the report, each failed one is printed on stderr as
``FAILED: ...``, and the exit status is 1 if any failed (:func:`conclude`), so that a
tutorial's ``Allrun`` fails on wrong physics.
"""

from __future__ import annotations

import math
import os
import sys
from collections.abc import Sequence
from dataclasses import dataclass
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


@dataclass(frozen=True)
class Check:
    """One acceptance criterion of a validation run.

    With a ``tolerance`` it passes when ``|value| <= tolerance`` (a NaN fails); without
    one, ``value`` is a condition (True passes).
    """

    name: str
    value: float | bool
    tolerance: float | None = None

    @property
    def passed(self) -> bool:
        if self.tolerance is None:
            return bool(self.value)
        return math.isfinite(float(self.value)) and abs(float(self.value)) <= self.tolerance

    def describe(self) -> str:
        if self.tolerance is None:
            return f"{self.name}: {'yes' if self.value else 'no'}"
        return f"{self.name} {float(self.value):.3e} (tolerance {self.tolerance:g})"


def checks_table(checks: Sequence[Check]) -> pd.DataFrame:
    """The checks as a table: criterion, value, tolerance, passed."""
    return pd.DataFrame([{"criterion": c.name, "value": c.value,
                          "tolerance": "" if c.tolerance is None else c.tolerance,
                          "passed": "yes" if c.passed else "NO"} for c in checks],
                        columns=["criterion", "value", "tolerance", "passed"])


def conclude(checks: Sequence[Check], out_dir: PathLike | None = None) -> int:
    """Write ``out_dir/checks.csv`` (if given), print each check, return the exit status.

    A passed check is printed on stdout as ``passed: ...``, a failed one on stderr as
    ``FAILED: ...``; the status is 1 when any failed, else 0.
    """
    if out_dir is not None:
        Path(out_dir).mkdir(parents=True, exist_ok=True)
        checks_table(checks).to_csv(Path(out_dir) / "checks.csv", index=False)
    for check in checks:
        if check.passed:
            print(f"passed: {check.describe()}")
        else:
            print(f"FAILED: {check.describe()}", file=sys.stderr)
    return 0 if all(c.passed for c in checks) else 1
