"""Readers for OpenFOAM (ESI v1912) case outputs, returning pandas DataFrames.

* :func:`time_dirs`, :func:`latest_time`: numeric time folders of a case (or of any
  ``postProcessing/<name>`` folder).
* :func:`read_sets` / :func:`read_all_sets`: files written by the ``sets`` function object,
  ``postProcessing/<name>/<time>/<setName>_<field1>_<field2>...<ext>``:

  - ``setFormat csv`` (``.csv``): a header of comma-separated names, the coordinate
    column(s) first (``x,y,z`` for ``axis xyz``, a single ``z``/``x``/``distance``...
    otherwise), then one column per component, v1912 writing ``U_0,U_1,U_2``
    (``U_x,U_y,U_z`` is accepted too and renamed to ``U_0..``).  One file per field type
    (scalars together, vectors together).
  - ``setFormat raw`` (``.xy``): whitespace separated.  v1912 writes no header: names are
    then taken from the file name and the number of coordinate columns from ``axis`` (or
    inferred from the column counts of the set's files).  A header line starting with
    ``#`` (newer versions) is used when present.

  All files of one set and one time are joined column-wise into one frame, after
  checking that they hold the same sample points.
* :func:`read_dat`, :func:`read_time_series`: function-object ``.dat`` time series, with
  vectors ``(a b c)`` split into ``name_0, name_1, name_2`` columns, and restarts
  (``postProcessing/<name>/<startTime>/<file>``) concatenated.
* :func:`read_internal_field`, :func:`read_patch_field`: a field file's cell or patch
  values, ascii or binary, read with foamlib, checked (uniform, missing, non-finite).

The sets and ``.dat`` readers are the project's own because no maintained reader joins
a set's files and a time series' restarts; field files are foamlib's.

Every problem raises :class:`FoamOutputError` naming the path: missing folders or files,
empty or truncated files, non-numeric values, and NaN/inf values (never compared silently).
"""

from __future__ import annotations

import math
import os
import re
import subprocess
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

if TYPE_CHECKING:
    from foamlib import FoamFieldFile

__all__ = [
    "FoamOutputError", "time_dirs", "latest_time", "read_sets", "read_all_sets",
    "read_dat", "read_cell_counts", "restart_file", "restart_files", "join_restarts",
    "read_time_series", "solver_logs", "read_internal_field", "read_patch_field",
    "alpha_extremes", "ensure_cell_geometry",
]

PathLike = str | os.PathLike[str]

#: Component suffixes OpenFOAM may use instead of _0, _1, ... (vector, symmTensor, tensor).
_COMPONENT_SUFFIXES: tuple[tuple[str, ...], ...] = (
    ("x", "y", "z"),
    ("xx", "xy", "xz", "yy", "yz", "zz"),
    ("xx", "xy", "xz", "yx", "yy", "yz", "zx", "zy", "zz"),
)
_N_COMPONENTS = (1, 3, 6, 9)  # scalar, vector, symmTensor, tensor
_SET_SUFFIXES = {".csv": "csv", ".xy": "raw", ".raw": "raw"}


class FoamOutputError(ValueError):
    """An OpenFOAM output is missing, empty, truncated or holds invalid (NaN) data."""


# --------------------------------------------------------------------------------------
# Time folders
# --------------------------------------------------------------------------------------


def time_value(name: str) -> float | None:
    try:
        value = float(name)
    except ValueError:
        return None
    return value if math.isfinite(value) else None


def time_dirs(case: PathLike) -> list[str]:
    """Names of the numeric sub-folders of ``case`` (``0``, ``0.5``, ``1e-3``...), sorted by value.

    Non-numeric folders (``constant``, ``system``, ``0.orig``...) are ignored.
    """
    root = Path(case)
    if not root.is_dir():
        raise FoamOutputError(f"folder not found: {root}")
    values = {p.name: time_value(p.name) for p in root.iterdir() if p.is_dir()}
    return sorted((n for n, v in values.items() if v is not None), key=lambda n: values[n] or 0.0)


def latest_time(case: PathLike) -> str:
    """Name of the latest numeric time folder of ``case``."""
    names = time_dirs(case)
    if not names:
        raise FoamOutputError(f"no time folder in {case}")
    return names[-1]


def previous_time(case: PathLike, time: str) -> str | None:
    """The time folder of ``case`` written before ``time``, None when ``time`` is the first
    after 0 (the initial fields are no run's output)."""
    times = time_dirs(case)
    k = times.index(time)
    return times[k - 1] if k > 0 and float(times[k - 1]) > 0 else None


def _time_dir(parent: Path, time: float | str | None) -> Path:
    """The folder of ``parent`` for ``time`` (latest when None), matched by numeric value."""
    if time is None:
        return parent / latest_time(parent)
    wanted = time_value(str(time))
    for name in time_dirs(parent):
        if wanted is not None and math.isclose(time_value(name) or 0.0, wanted, rel_tol=1e-12):
            return parent / name
    raise FoamOutputError(f"time {time} not found in {parent} (have {time_dirs(parent)})")


def _post_processing_dir(case: PathLike, name: str) -> Path:
    path = Path(case) / "postProcessing" / name
    if not path.is_dir():
        raise FoamOutputError(f"function-object output folder not found: {path}")
    return path


# --------------------------------------------------------------------------------------
# Shared table checks
# --------------------------------------------------------------------------------------


def _to_float(token: str, path: Path, lineno: int) -> float:
    try:
        return float(token)
    except ValueError:
        raise FoamOutputError(f"{path}:{lineno}: non-numeric value {token!r}") from None


def _check_finite(frame: pd.DataFrame, path: Path) -> pd.DataFrame:
    """Raise if any numeric column holds NaN or inf."""
    numeric = frame.select_dtypes(include="number")
    bad = [c for c in numeric.columns if not np.isfinite(numeric[c].to_numpy()).all()]
    if bad:
        raise FoamOutputError(f"{path}: NaN or inf values in column(s) {bad}")
    return frame


def _data_lines(path: Path, partial_end: bool = False) -> list[tuple[int, str]]:
    """Non-blank lines of a text file with their 1-based numbers; raises when empty.

    ``partial_end``: a last line without its newline (a run killed while it wrote it) is
    left out."""
    if not path.is_file():
        raise FoamOutputError(f"file not found: {path}")
    text = path.read_text()
    lines = text.splitlines()
    if partial_end and lines and not text.endswith("\n"):
        lines = lines[:-1]
    numbered = [(k + 1, line.strip()) for k, line in enumerate(lines) if line.strip()]
    if not numbered:
        raise FoamOutputError(f"empty file: {path}")
    return numbered


# --------------------------------------------------------------------------------------
# sets function object
# --------------------------------------------------------------------------------------


def _normalise_components(names: list[str]) -> list[str]:
    """Rename ``U_x, U_y, U_z`` (and tensor suffixes) to ``U_0, U_1, U_2``."""
    out = list(names)
    k = 0
    while k < len(names):
        base, _, suffix = names[k].rpartition("_")
        for suffixes in _COMPONENT_SUFFIXES:
            group = names[k:k + len(suffixes)]
            if base and suffix == suffixes[0] and group == [f"{base}_{s}" for s in suffixes]:
                out[k:k + len(suffixes)] = [f"{base}_{j}" for j in range(len(suffixes))]
                k += len(suffixes) - 1
                break
        k += 1
    return out


def _base_fields(columns: list[str]) -> list[str]:
    """Field names behind the columns: ``U_0, U_1, U_2, p`` -> ``U, p``."""
    bases: list[str] = []
    k = 0
    while k < len(columns):
        base, _, suffix = columns[k].rpartition("_")
        n = next((n for n in _N_COMPONENTS[:0:-1]
                  if base and suffix == "0"
                  and columns[k:k + n] == [f"{base}_{j}" for j in range(n)]), 1)
        bases.append(base if n > 1 else columns[k])
        k += n
    return bases


@dataclass
class _SetFile:
    """One parsed ``sets`` file."""

    path: Path
    set_name: str
    coords: list[str]
    fields: list[str]
    data: np.ndarray  # all columns, coordinates first

    def frame(self) -> pd.DataFrame:
        return pd.DataFrame(self.data, columns=self.coords + self.fields)


def _split(line: str, fmt: str) -> list[str]:
    return [t.strip() for t in line.split(",")] if fmt == "csv" else line.split()


def _parse_rows(lines: list[tuple[int, str]], fmt: str, ncols: int, path: Path) -> np.ndarray:
    rows = []
    for lineno, line in lines:
        if line.startswith("#"):
            continue
        tokens = _split(line, fmt)
        if len(tokens) != ncols:
            raise FoamOutputError(
                f"{path}:{lineno}: {len(tokens)} values, expected {ncols} "
                "(truncated or corrupt file)")
        rows.append([_to_float(t, path, lineno) for t in tokens])
    if not rows:
        raise FoamOutputError(f"{path}: header but no data")
    data = np.array(rows, dtype=float)
    if not np.isfinite(data).all():
        raise FoamOutputError(f"{path}: NaN or inf values")
    return data


def _set_name_from_stem(stem: str, fields: list[str], set_name: str | None) -> str:
    if set_name is not None and stem.startswith(set_name + "_"):
        return set_name
    suffix = "_" + "_".join(fields)
    return stem[: -len(suffix)] if stem.endswith(suffix) and len(stem) > len(suffix) else stem


def _parse_set_with_header(path: Path, fmt: str, lines: list[tuple[int, str]],
                           set_name: str | None) -> _SetFile:
    header = lines[0][1].lstrip("#") if fmt == "raw" else lines[0][1]
    names = _normalise_components(_split(header, fmt))
    n_coord = 3 if names[:3] == ["x", "y", "z"] else 1
    if len(names) <= n_coord:
        raise FoamOutputError(f"{path}: header {names} has no field column")
    data = _parse_rows(lines[1:], fmt, len(names), path)
    fields = names[n_coord:]
    return _SetFile(path, _set_name_from_stem(path.stem, _base_fields(fields), set_name),
                    names[:n_coord], fields, data)


def _headerless_layouts(ncols: int, n_fields: int) -> dict[int, int]:
    """Possible ``{n_coord: n_components}`` of a headerless file."""
    out = {}
    for n_coord in (1, 3):
        rest = ncols - n_coord
        if rest > 0 and rest % n_fields == 0 and rest // n_fields in _N_COMPONENTS:
            out[n_coord] = rest // n_fields
    return out


def _headerless_set_name(paths: list[Path]) -> str | None:
    """Set name shared by headerless files: their common ``_``-separated prefix.

    ``line_p_I.xy`` and ``line_U.xy`` give ``line``; a single file gives its first token.
    None when the files share no prefix (each file then uses its own first token).
    """
    tokens = [p.stem.split("_") for p in paths]
    common = os.path.commonprefix(tokens) if len(tokens) > 1 else tokens[0][:1]
    if common and all(len(common) < len(t) for t in tokens):
        return "_".join(common)
    return None


def _parse_headerless_raw(paths: list[Path], set_name: str | None,
                          axis: str | None) -> list[_SetFile]:
    """Headerless raw files (v1912): field names from ``<setName>_<f1>_<f2>.xy``."""
    shared = set_name if set_name is not None else _headerless_set_name(paths)
    members: dict[str, list[tuple[Path, list[str], list[tuple[int, str]]]]] = {}
    for path in paths:
        name = shared if shared is not None else path.stem.split("_")[0]
        if not path.stem.startswith(name + "_"):
            raise FoamOutputError(f"{path}: file name does not start with set name {name!r}_")
        fields = path.stem[len(name) + 1:].split("_")
        members.setdefault(name, []).append((path, fields, _data_lines(path)))
    results = []
    for name, files in sorted(members.items()):
        layouts = [_headerless_layouts(len(lines[0][1].split()), len(fields))
                   for _, fields, lines in files]
        if axis is not None:
            n_coord = 3 if axis == "xyz" else 1
        else:
            candidates = set.intersection(*(set(layout) for layout in layouts))
            if len(candidates) != 1:
                raise FoamOutputError(
                    f"cannot tell the coordinate columns of the headerless raw set {name!r} "
                    f"({[str(f[0]) for f in files]}): pass axis= or use setFormat csv")
            n_coord = candidates.pop()
        coords = ["x", "y", "z"] if n_coord == 3 else [axis or "distance"]
        for (path, fields, lines), layout in zip(files, layouts):
            if n_coord not in layout:
                raise FoamOutputError(f"{path}: its columns do not fit {n_coord} coordinate(s) "
                                      f"and the fields {fields}")
            n_comp = layout[n_coord]
            columns = fields if n_comp == 1 else [f"{f}_{j}" for f in fields for j in range(n_comp)]
            data = _parse_rows(lines, "raw", n_coord + len(columns), path)
            results.append(_SetFile(path, name, coords, columns, data))
    return results


def _parse_set_dir(folder: Path, set_name: str | None, axis: str | None) -> list[_SetFile]:
    files = sorted(p for p in folder.iterdir() if p.is_file() and p.suffix in _SET_SUFFIXES)
    if not files:
        raise FoamOutputError(f"no csv/raw set file in {folder}")
    parsed, headerless = [], []
    for path in files:
        fmt = _SET_SUFFIXES[path.suffix]
        lines = _data_lines(path)
        if fmt == "raw" and not lines[0][1].startswith("#"):
            headerless.append(path)
        else:
            parsed.append(_parse_set_with_header(path, fmt, lines, set_name))
    if headerless:
        parsed += _parse_headerless_raw(headerless, set_name, axis)
    return parsed


def _join_set(files: list[_SetFile]) -> pd.DataFrame:
    """Join the files of one set column-wise, checking they sample the same points."""
    first = files[0]
    frames = [first.frame()]
    seen = set(first.coords + first.fields)
    for other in files[1:]:
        where = f"{first.path} and {other.path}"
        if other.coords != first.coords:
            raise FoamOutputError(
                f"different coordinate columns {first.coords} / {other.coords} in {where}")
        if other.data.shape[0] != first.data.shape[0]:
            raise FoamOutputError(f"different numbers of samples ({first.data.shape[0]}, "
                                  f"{other.data.shape[0]}) in {where}")
        nc = len(first.coords)
        a, b = first.data[:, :nc], other.data[:, :nc]
        if not np.allclose(a, b, rtol=1e-9, atol=1e-12 * max(1.0, float(np.abs(a).max()))):
            raise FoamOutputError(f"different sample points in {where}")
        duplicate = seen.intersection(other.fields)
        if duplicate:
            raise FoamOutputError(f"column(s) {sorted(duplicate)} appear twice in {where}")
        seen.update(other.fields)
        frames.append(other.frame()[other.fields])
    return pd.concat(frames, axis=1)


def read_all_sets(case: PathLike, name: str, time: float | str | None = None,
                  axis: str | None = None) -> dict[str, pd.DataFrame]:
    """All sets of ``postProcessing/<name>/<time>`` (latest time by default), one frame per set.

    ``axis`` (the sets' ``axis`` entry) is only needed for headerless raw files whose
    coordinate columns cannot be inferred.
    """
    folder = _time_dir(_post_processing_dir(case, name), time)
    files = _parse_set_dir(folder, None, axis)
    return {s: _join_set([f for f in files if f.set_name == s])
            for s in sorted({f.set_name for f in files})}


def read_sets(case: PathLike, name: str, time: float | str | None = None,
              set_name: str | None = None, axis: str | None = None) -> pd.DataFrame:
    """One set of the ``sets`` function object ``name`` as a DataFrame.

    Columns: the coordinate(s) (e.g. ``z``) then every sampled field, e.g.
    ``z, U_0, U_1, U_2, p, I, alpha.grains``.  ``time`` defaults to the latest;
    ``set_name`` is required when the function object holds several sets.
    """
    folder = _time_dir(_post_processing_dir(case, name), time)
    files = _parse_set_dir(folder, set_name, axis)
    names = sorted({f.set_name for f in files})
    if set_name is None:
        if len(names) != 1:
            raise FoamOutputError(f"{folder} holds several sets {names}: pass set_name")
        set_name = names[0]
    chosen = [f for f in files if f.set_name == set_name]
    if not chosen:
        raise FoamOutputError(f"set {set_name!r} not found in {folder} (have {names})")
    return _join_set(chosen)


# --------------------------------------------------------------------------------------
# .dat time series
# --------------------------------------------------------------------------------------

_DAT_TOKEN = re.compile(r"\(([^()]*)\)|([^\s()]+)")


def _dat_tokens(line: str, path: Path, lineno: int) -> list[str | list[str]]:
    """Tokens of a data line; a parenthesised group becomes a list of its components."""
    if line.count("(") != line.count(")"):
        raise FoamOutputError(f"{path}:{lineno}: unbalanced parentheses (truncated file?)")
    return [m.group(1).split() if m.group(1) is not None else m.group(2)
            for m in _DAT_TOKEN.finditer(line)]


def _shape(tokens: list[str | list[str]]) -> tuple[int, ...]:
    return tuple(len(t) if isinstance(t, list) else 0 for t in tokens)


def _dat_header(comment: str) -> list[str]:
    text = comment.lstrip("#")
    names = text.split("\t") if "\t" in text else text.split()
    return [n.strip() for n in names if n.strip()]


def read_dat(path: PathLike, allow_empty: bool = False, partial_end: bool = False) -> pd.DataFrame:
    """Read a function-object ``.dat`` file, e.g. ``postProcessing/<name>/0/volFieldValue.dat``.

    Lines starting with ``#`` are comments; the last comment line before the data holds
    the column names (tab separated in v1912, whitespace accepted).  A value ``(a b c)``
    fills the columns ``name_0, name_1, name_2`` (unless the header already lists each
    component).  Columns whose first value is not a number (e.g. a field name) are kept
    as strings.  Raises :class:`FoamOutputError` on a missing, empty (unless
    ``allow_empty``), truncated or NaN-holding file; ``partial_end``: a last line cut short
    (no newline: the run was killed while it wrote it) is left out instead.
    """
    path = Path(path)
    lines = _data_lines(path, partial_end)
    header: list[str] | None = None
    rows: list[list[str | list[str]]] = []
    linenos: list[int] = []
    for lineno, line in lines:
        if line.startswith("#"):
            if not rows:
                header = _dat_header(line)
            continue
        rows.append(_dat_tokens(line, path, lineno))
        linenos.append(lineno)
    if header is None:
        raise FoamOutputError(f"{path}: no '#' header line with the column names")
    if not rows:
        if allow_empty:
            return pd.DataFrame(columns=header)
        raise FoamOutputError(f"{path}: no data rows")
    shape = _shape(rows[0])
    for tokens, lineno in zip(rows, linenos):
        if _shape(tokens) != shape:
            raise FoamOutputError(
                f"{path}:{lineno}: {len(tokens)} values with layout {_shape(tokens)}, "
                f"expected {shape} (truncated or corrupt file)")
    n_scalar = sum(max(n, 1) for n in shape)
    if len(header) == len(shape):
        columns = [c for name, n in zip(header, shape)
                   for c in ([name] if n == 0 else [f"{name}_{j}" for j in range(n)])]
    elif len(header) == n_scalar:
        columns = header
    else:
        raise FoamOutputError(f"{path}: header has {len(header)} names {header} but rows have "
                              f"{len(shape)} values ({n_scalar} components)")
    flat = [[v for t in tokens for v in (t if isinstance(t, list) else [t])] for tokens in rows]
    data: dict[str, list[float] | list[str]] = {}
    for j, name in enumerate(columns):
        column = [r[j] for r in flat]
        try:
            float(column[0])
        except ValueError:
            data[name] = column  # a word column, e.g. the field name of fieldMinMax
            continue
        data[name] = [_to_float(v, path, n) for v, n in zip(column, linenos)]
    return _check_finite(pd.DataFrame(data), path)


def read_cell_counts(case: PathLike, names: Sequence[str]) -> dict[str, int]:
    """The whole cell counts ``names`` of ``system/cellCounts``, the file that the
    tutorials' Allmesh writes (bin/granularRunFunctions' writeCellCounts) for blockMesh."""
    path = Path(case) / "system" / "cellCounts"
    if not path.is_file():
        raise FoamOutputError(f"{path}: no cell counts (has ./Allmesh run?)")
    counts = {m[1]: int(m[2]) for m in re.finditer(r"^(\w+)\s+(\d+);", path.read_text(), re.M)}
    for key in names:
        if key not in counts:
            raise FoamOutputError(f"{path}: no entry {key}")
    return {key: counts[key] for key in names}


def restart_file(folder: PathLike, file_name: str) -> Path | None:
    """The function-object file ``file_name`` of one start-time folder written last,
    None if absent (:func:`restart_folder_files`)."""
    files = restart_folder_files(folder, file_name)
    return files[-1] if files else None


def restart_folder_files(folder: PathLike, file_name: str) -> list[Path]:
    """The function-object files ``file_name`` of one start-time folder, in the order
    the runs wrote them.

    A run that restarts from a time whose folder already holds the file (an earlier run
    from the same time, killed before its next write) gets ``<stem>_<time><suffix>``
    from OpenFOAM's writeFile (and the solver's own series, seriesFile) beside it.
    """
    folder = Path(folder)
    stem, suffix = Path(file_name).stem, Path(file_name).suffix
    return [p for p in (folder / file_name, folder / f"{stem}_{folder.name}{suffix}")
            if p.is_file()]


def restart_files(base: PathLike, file_name: str) -> list[Path]:
    """The files ``file_name`` of every start-time folder of ``base`` (a
    ``postProcessing/<name>`` folder), in increasing start time and, in a folder, in the
    order they were written (:func:`restart_folder_files`)."""
    base = Path(base)
    return [p for t in time_dirs(base) for p in restart_folder_files(base / t, file_name)]


def join_restarts(frames: Sequence[tuple[Path, pd.DataFrame]]) -> pd.DataFrame:
    """One series from the series of successive runs (increasing start times), each the
    path it came from and its frame (time first): each run's rows replace the rows of
    the runs before it over its own time range, from its first row to its last, and
    the earlier rows outside that range are kept. A restart resumes from the latest
    complete time, which may be earlier than a killed run's own start (its start time
    folder damaged): that run's rows then lie inside a later run's range and the later
    run's rows beyond them stay. Runs without rows (a crash at start-up) contribute
    nothing. Raises :class:`FoamOutputError` if no run has rows, the columns differ
    between runs, or times decrease."""
    read = [(p, f) for p, f in frames if not f.empty]
    if not read:
        raise FoamOutputError(f"no data rows in {[str(p) for p, _ in frames]}")
    first_path, result = read[0]
    columns = list(result.columns)
    time = columns[0]
    for path, frame in read[1:]:
        if list(frame.columns) != columns:
            raise FoamOutputError(f"{path}: columns {list(frame.columns)} differ from {columns} "
                                  f"in {first_path}")
        start, end = frame[time].iloc[0], frame[time].iloc[-1]
        result = pd.concat([result[result[time] < start], frame, result[result[time] > end]],
                           ignore_index=True)
    if (np.diff(result[time].to_numpy(dtype=float)) < 0).any():
        raise FoamOutputError(f"times decrease in {[str(p) for p, _ in read]}")
    return result.reset_index(drop=True)


def read_time_series(case: PathLike, function_object: str, file_name: str) -> pd.DataFrame:
    """Concatenate ``postProcessing/<function_object>/<startTime>/<file_name>`` over restarts.

    Files are taken in increasing start time (in a folder, in the order they were
    written: :func:`restart_folder_files`) and joined by :func:`join_restarts` (each run
    replaces the earlier rows over its own time range). A last line without
    its newline is a row being written (a run killed while it wrote it, or one still
    running): it is left out. The time column is the first column.  Raises
    :class:`FoamOutputError` if no file exists, the columns differ between restarts, or
    times decrease.
    """
    base = _post_processing_dir(case, function_object)
    paths = restart_files(base, file_name)
    if not paths:
        raise FoamOutputError(f"no {file_name} in any time folder of {base}")
    return join_restarts([(p, read_dat(p, allow_empty=True, partial_end=True)) for p in paths])


def read_probe(case: PathLike, function_object: str, field: str) -> tuple[np.ndarray, np.ndarray]:
    """Time and first component of the first probe of a ``probes`` function object's
    ``field`` file (``# Time (x y z)`` rows), its restarts joined as every series is
    (:func:`join_restarts`); a row being written (or cut by a killed run) is left out."""
    base = Path(case) / "postProcessing" / function_object
    frames = []
    for path in restart_files(base, field):
        times, values = [], []
        text = path.read_text()
        lines = text.splitlines()
        if not text.endswith("\n"):
            lines = lines[:-1]      # a row being written (or cut by a killed run)
        for line in lines:
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            time_, vector = line.split("(", 1)
            times.append(float(time_))
            values.append(float(vector.split()[0]))
        frames.append((path, pd.DataFrame({"Time": times, "u": values})))
    if not frames or all(f.empty for _, f in frames):
        raise FoamOutputError(f"{base}: no {function_object} samples")
    joined = join_restarts(frames)
    return joined["Time"].to_numpy(), joined["u"].to_numpy()


def solver_logs(case: PathLike, application: str = "granularInterFoam") -> list[Path]:
    """The logs of ``application``'s runs in ``case``, in the order they ran.

    The tutorials' runApplication keeps the log of an earlier run as
    ``log.<application>.<n>`` (``log.<application>.<n>.failed`` for a failed one), n = 1,
    2, ...; the latest run's is ``log.<application>`` (``log.<application>.failed`` if it
    failed)."""
    case = Path(case)
    name = f"log.{application}"
    numbered = []
    for path in case.glob(f"{name}.*"):
        found = re.fullmatch(re.escape(name) + r"\.(\d+)(\.failed)?", path.name)
        if found:
            numbered.append((int(found.group(1)), path))
    latest = [p for p in (case / name, case / f"{name}.failed") if p.is_file()]
    return [p for _, p in sorted(numbered)] + sorted(latest, key=lambda p: p.stat().st_mtime)


def ensure_cell_geometry(case: PathLike, time: str) -> None:
    """Write the mesh's cell centres (``C``, ``Cx``, ``Cy``, ``Cz``, with face centres on
    the patches) and volumes (``V``) in ``case/time`` with OpenFOAM's postProcess, unless
    they are there; raise with its output if it fails."""
    case = Path(case)
    if (case / time / "C").is_file() and (case / time / "V").is_file():
        return
    proc = subprocess.run(["postProcess", "-case", str(case), "-funcs",
                           "(writeCellCentres writeCellVolumes)", "-time", time],
                          capture_output=True, text=True)
    if proc.returncode != 0:
        raise FoamOutputError(f"{case}: postProcess writeCellCentres failed:\n"
                              f"{proc.stdout[-800:]}{proc.stderr[-800:]}")


def _field_file(path: PathLike) -> tuple[Path, "FoamFieldFile"]:
    from foamlib import FoamFieldFile

    path = Path(path)
    if not path.is_file():
        raise FoamOutputError(f"{path}: no such field file")
    return path, FoamFieldFile(path)


def _read(path: Path, what: str, getter: "Callable[[], object]") -> object:
    """``getter()`` with foamlib's parse errors (a partial or malformed file) named."""
    try:
        return getter()
    except (KeyError, FoamOutputError):
        raise
    except Exception as err:  # foamlib raises its own parse errors
        raise FoamOutputError(f"{path}: unreadable {what} (partial or malformed file?): "
                              f"{err}") from err


def read_internal_field(path: PathLike) -> np.ndarray:
    """The internalField of an OpenFOAM volume field file, ascii or binary (foamlib).

    A scalar field gives shape (n,), a vector field (n, 3); a uniform field raises
    (there is no cell count to expand it to). Non-finite values raise.
    """
    path, field = _field_file(path)
    values = _read(path, "internalField", lambda: field.internal_field)
    if not isinstance(values, np.ndarray) or values.ndim == 0 or (
            values.ndim == 1 and _is_vector_class(path, field)):
        raise FoamOutputError(f"{path}: the internalField is uniform: no cell values")
    values = np.asarray(values, dtype=float)
    if not np.all(np.isfinite(values)):
        raise FoamOutputError(f"{path}: non-finite values")
    return values


def _is_vector_class(path: Path, field: "FoamFieldFile") -> bool:
    """Whether the field holds vectors (or tensors): from its header's class, or, in a
    file without one, from the way its internalField is written."""
    header = _read(path, "header", lambda: field.get("FoamFile", {}))
    cls = str(header.get("class", "")) if isinstance(header, Mapping) else ""
    if cls:
        return not cls.endswith("ScalarField")
    internal = _read(path, "internalField", lambda: field.internal_field)
    if isinstance(internal, np.ndarray) and internal.ndim == 2:
        return True
    return re.search(r"internalField\s+uniform\s*\(", path.read_text(errors="replace")) is not None


def _patch_value_is_list(path: Path, patch: str) -> bool:
    """Whether the patch's value is written ``nonuniform`` (ascii or binary file)."""
    text = path.read_bytes().decode("latin-1")
    start = re.search(rf"\n\s*{re.escape(patch)}\s*\n\s*\{{", text)
    if start is None:
        return False
    value = re.compile(r"\bvalue\s+(non)?uniform\b").search(text, start.end())
    return value is not None and value.group(1) is not None


def read_patch_field(path: PathLike, patch: str, size: int | None = None) -> np.ndarray:
    """The ``value`` of one patch of an OpenFOAM volume field file, ascii or binary (foamlib).

    A nonuniform list gives its values; a uniform value is repeated ``size`` times
    (required then). A patch without a value (noSlip, zeroGradient...) raises, as do
    a missing patch and non-finite values.
    """
    path, field = _field_file(path)
    boundary = _read(path, "boundaryField", lambda: field.boundary_field)
    if patch not in boundary:  # type: ignore[operator]
        raise FoamOutputError(f"{path}: no patch '{patch}' in boundaryField")
    entries = boundary[patch]  # type: ignore[index]
    if "value" not in entries:
        raise FoamOutputError(f"{path}: patch '{patch}' has no value entry")
    value = _read(path, f"value of patch '{patch}'", lambda: entries["value"])
    array = np.asarray(value, dtype=float)
    # A list of n scalars and one uniform vector both read as 1D arrays: the file says
    nonuniform = array.ndim == 2 or (array.ndim == 1 and _patch_value_is_list(path, patch))
    if not nonuniform:
        if size is None:
            raise FoamOutputError(f"{path}: patch '{patch}' is uniform: give its size")
        array = np.tile(array, (size, 1)) if array.ndim == 1 else np.full(size, float(array))
    if not np.all(np.isfinite(array)):
        raise FoamOutputError(f"{path}: patch '{patch}': non-finite values")
    return array


def alpha_extremes(log: str) -> tuple[float, float]:
    """The smallest and largest phase fraction a solver log reports (every
    ``Min(alpha.<phase>) = ... Max(alpha.<phase>) = ...`` line of MULES); raises when
    there is none."""
    lows = [float(x) for x in re.findall(r"Min\(alpha\.\w+\) = (\S+)", log)]
    highs = [float(x) for x in re.findall(r"Max\(alpha\.\w+\) = (\S+)", log)]
    if not lows or not highs:
        raise FoamOutputError("the log reports no phase-fraction bounds")
    return min(lows), max(highs)
