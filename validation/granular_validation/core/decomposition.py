"""Domain decomposition of a case: write its decomposeParDict, run decomposePar, read the
pieces it made (cells and processor faces per piece) from its log.

* :func:`write_decompose_dict`: ``system/decomposeParDict`` for ``method`` in ``n`` pieces
  (``hierarchical`` and ``simple`` take ``n (nx ny nz)``; ``scotch`` needs nothing).
* :func:`decompose`: the above, then ``decomposePar -force``; returns a
  :class:`Decomposition` read from the log, and raises when decomposePar failed or did
  not use the method asked for (Debian's stub libscotchDecomp.so fails with "Attempted to
  use <scotch> without the scotchDecomp library loaded").
* :func:`read_decompose_log`: the same from a log's text.

Used by ``benchmarks/decomposition.py`` and ``tests/library/test_decomposition.py``.
"""

from __future__ import annotations

import os
import re
import subprocess
from dataclasses import dataclass
from pathlib import Path

from .foamio import FoamOutputError

__all__ = ["Decomposition", "write_decompose_dict", "decompose", "read_decompose_log"]


@dataclass(frozen=True)
class Decomposition:
    """The pieces of one decomposePar run."""

    method: str
    #: cells of each piece, processor0 first
    cells: tuple[int, ...]
    #: faces of each piece on processor patches (a face between two pieces counts in both)
    processor_faces: tuple[int, ...]
    #: processor patches (neighbouring pieces) of each piece
    neighbours: tuple[int, ...]
    #: faces between pieces, each counted once (decomposePar's "Number of processor faces")
    total_processor_faces: int

    @property
    def pieces(self) -> int:
        return len(self.cells)

    @property
    def mean_cells(self) -> float:
        return sum(self.cells) / len(self.cells)

    @property
    def imbalance(self) -> float:
        """max cells / mean cells - 1: the share of work the largest piece carries in excess."""
        return max(self.cells) / self.mean_cells - 1

    @property
    def max_processor_faces(self) -> int:
        return max(self.processor_faces)


def write_decompose_dict(case: str | os.PathLike[str], pieces: int, method: str,
                         n: tuple[int, int, int] | None = None, order: str = "xyz") -> Path:
    """Write ``system/decomposeParDict`` of ``case``: ``pieces`` by ``method``, with
    ``n`` (whose product must be ``pieces``) for hierarchical and simple."""
    lines = ["FoamFile { version 2.0; format ascii; class dictionary; "
             "location \"system\"; object decomposeParDict; }",
             f"numberOfSubdomains {pieces};", f"method {method};"]
    if method in ("hierarchical", "simple"):
        if n is None or n[0] * n[1] * n[2] != pieces:
            raise ValueError(f"{method}: n {n} must multiply to {pieces}")
        lines.append(f"coeffs {{ n ({n[0]} {n[1]} {n[2]}); order {order}; }}")
    elif n is not None:
        raise ValueError(f"{method} takes no n")
    path = Path(case) / "system" / "decomposeParDict"
    path.write_text("\n".join(lines) + "\n")
    return path


def read_decompose_log(text: str, source: str = "decomposePar log") -> Decomposition:
    """The pieces decomposePar reports in its log (``text``)."""
    method = re.search(r"^Selecting decompositionMethod (\w+)", text, re.MULTILINE)
    total = re.search(r"^Number of processor faces = (\d+)", text, re.MULTILINE)
    # Each piece's statistics, before the totals ("Processor N" and its lines; a piece
    # without cells on one line, "Processor N: Number of cells = 0")
    blocks = re.findall(r"^Processor (\d+)(?:\n|: )(.*?)(?=^Processor \d+(?:\n|: )|\Z)",
                        text[:total.start()] if total else "", re.MULTILINE | re.DOTALL)
    if method is None or not blocks or total is None:
        raise FoamOutputError(f"{source}: no decomposition reported:\n{text[-2000:]}")
    cells, faces, neighbours = [], [], []
    for index, (number, body) in enumerate(blocks):
        if int(number) != index:
            raise FoamOutputError(f"{source}: processor {number} reported as the {index}th")
        values = {}
        for key in ("Number of cells", "Number of processor faces",
                    "Number of processor patches"):
            match = re.search(rf"{key} = (\d+)", body)
            if match is None and key != "Number of cells" and values["Number of cells"] == 0:
                values[key] = 0  # an empty piece reports only its cells
                continue
            if match is None:
                raise FoamOutputError(f"{source}: processor {number} reports no '{key}'")
            values[key] = int(match.group(1))
        cells.append(values["Number of cells"])
        faces.append(values["Number of processor faces"])
        neighbours.append(values["Number of processor patches"])
    return Decomposition(method.group(1), tuple(cells), tuple(faces), tuple(neighbours),
                         int(total.group(1)))


#: scotch 7 partitions with threads, and its threaded runs differ from run to run
#: (doc/parallel.md); one thread gives the same decomposition every time. decompose() uses SCOTCH_PTHREAD_NUMBER from the environment
#: when it is set, this otherwise
SCOTCH_THREADS = "1"


def decompose(case: str | os.PathLike[str], pieces: int, method: str,
              n: tuple[int, int, int] | None = None, timeout: float = 3600) -> Decomposition:
    """Decompose ``case`` into ``pieces`` by ``method`` (decomposePar -force, its log in
    ``log.decomposePar``; scotch single-threaded unless SCOTCH_PTHREAD_NUMBER is set);
    FoamOutputError when decomposePar fails or used another method."""
    case = Path(case)
    write_decompose_dict(case, pieces, method, n)
    env = {**os.environ,
           "SCOTCH_PTHREAD_NUMBER": os.environ.get("SCOTCH_PTHREAD_NUMBER", SCOTCH_THREADS)}
    proc = subprocess.run(["decomposePar", "-force"], cwd=case, capture_output=True,
                          text=True, timeout=timeout, env=env)
    log = proc.stdout + proc.stderr
    (case / "log.decomposePar").write_text(log)
    if proc.returncode != 0:
        raise FoamOutputError(f"decomposePar ({method}, {pieces}) failed in {case} "
                              f"(exit {proc.returncode}):\n{log[-2000:]}")
    result = read_decompose_log(log, str(case / "log.decomposePar"))
    if result.method != method or result.pieces != pieces:
        raise FoamOutputError(f"{case}: asked for {method} in {pieces}, decomposePar made "
                              f"{result.method} in {result.pieces}")
    return result
