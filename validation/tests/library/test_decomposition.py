"""scotch decomposition of the chute and the silo: OpenFOAM's scotchDecomp built on Debian's
libscotch by scripts/install-dependencies (Debian's own libscotchDecomp.so is a stub).

On the tutorials' default meshes (chute 100 × 16 × 16 = 25 600 cells, silo 50 × 160 =
8 000): decomposePar with scotch balances the cells, cuts no more faces than hierarchical
cut across the length (the tutorials' advice), and a 2-rank run on the scotch pieces gives
the serial run's fields. The decompositions are single-threaded scotch
(granular_validation.core.decomposition.SCOTCH_THREADS), the same at every run.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from conftest import TUTORIALS, run, set_entry
from granular_validation.core import foamio
from granular_validation.core.decomposition import decompose
from granular_validation.core.foamio import FoamOutputError
from granular_validation.core.run import prepare

pytestmark = pytest.mark.needs_build

#: Per tutorial: its default mesh, a fixed step and the run's end (10 steps of the chute,
#: 20 of the silo, from the initial state; the steps of benchmarks/decomposition.py)
RUNS = {"holyoakeChute38": (2.5e-4, 10), "silo": (5e-4, 20)}

#: Each piece's cells within this fraction of cells/pieces (measured at most 1.0 %:
#: the chute in 4, 6464 of 6400; the others exact)
BALANCE = 0.02

#: scotch's processor faces over hierarchical's n (N 1 1), at most. Measured: the chute
#: 256 against 256 in 2 pieces and 826 against 768 in 4 (1.08: the box's cross-section is
#: the smallest cut, which hierarchical takes by construction); the silo 50 against 160
#: and 150 against 482 (0.31: scotch cuts across its height, the shorter side)
FACE_RATIO = {"holyoakeChute38": 1.15, "silo": 0.5}

#: 2 ranks on scotch's pieces against serial, after RUNS' steps: max |difference| over
#: max |serial value|, U in the grains (alpha >= 0.5: the air's velocities, 1e-3 of the
#: grains' in the chute, differ at 4e-3 of them there), p_rgh and alpha everywhere.
#: Measured: chute U 4.0e-5, p_rgh 2.3e-5, alpha 8.1e-6 (GAMG pressure, U to a velocity
#: tolerance of 1e-6; with PCG and U to 1e-12: 2.2e-5, 2.2e-6, 1.5e-6); silo 2.0e-6,
#: 1.2e-5, 9.6e-8. The linear solves stop at their tolerances, and their preconditioners
#: and GAMG's agglomeration are processor-local
TOLERANCE = {"U": 5e-4, "p_rgh": 5e-4, "alpha.grains": 1e-4}


@pytest.fixture(scope="module")
def meshed(tmp_path_factory: pytest.TempPathFactory, request: pytest.FixtureRequest) -> dict[str, Path]:
    """Each tutorial meshed and initialised once, set to RUNS' fixed steps."""
    request.getfixturevalue("_foam_build")
    root = tmp_path_factory.mktemp("decomposition")
    cases = {}
    for name, (dt, steps) in RUNS.items():
        end = f"{dt * steps:.10g}"
        case = prepare(TUTORIALS / name, root / name,
                       {"endTime": end, "writeInterval": end})
        for entry, value in (("adjustTimeStep", "no"), ("deltaT", f"{dt:g}"),
                             ("functions", "{}")):
            set_entry(case, "system/controlDict", entry, value)
        cases[name] = case
    return cases


def _copy(case: Path, destination: Path) -> Path:
    return Path(shutil.copytree(case, destination, ignore=shutil.ignore_patterns("processor*")))


def test_decomposepar_loads_the_real_scotch() -> None:
    """The libscotchDecomp.so that decomposePar loads calls libscotch (SCOTCH_graphMap):
    not Debian's stub, which has no SCOTCH_ symbol."""
    ldd = subprocess.run(["ldd", shutil.which("decomposePar")], capture_output=True,
                         text=True, check=True).stdout
    found = re.search(r"libscotchDecomp\.so => (\S+)", ldd)
    assert found, ldd
    symbols = subprocess.run(["nm", "-D", found.group(1)], capture_output=True, text=True,
                             check=True).stdout
    assert re.search(r"^\s+U SCOTCH_graphMap$", symbols, re.MULTILINE), (
        f"{found.group(1)} is a stub (no SCOTCH_graphMap): run scripts/install-dependencies "
        "and source etc/bashrc")


@pytest.mark.parametrize("name", sorted(RUNS))
@pytest.mark.parametrize("pieces", [2, 4])
def test_scotch_balances_and_cuts_few_faces(meshed: dict[str, Path], tmp_path: Path,
                                            name: str, pieces: int) -> None:
    """decomposePar's scotch: each piece within BALANCE of cells/pieces, every piece
    bordering another, and processor faces at most FACE_RATIO times hierarchical's (N 1 1)."""
    case = _copy(meshed[name], tmp_path / name)
    scotch = decompose(case, pieces, "scotch")
    hierarchical = decompose(case, pieces, "hierarchical", (pieces, 1, 1))
    mean = sum(hierarchical.cells) / pieces
    assert all(abs(c - mean) <= BALANCE * mean for c in scotch.cells), scotch.cells
    assert scotch.total_processor_faces <= FACE_RATIO[name] * hierarchical.total_processor_faces, (
        scotch.total_processor_faces, hierarchical.total_processor_faces)
    # one connected domain cut in pieces: every piece borders another
    assert min(scotch.neighbours) >= 1 and min(scotch.processor_faces) > 0, scotch


@pytest.mark.parametrize("name", sorted(RUNS))
def test_scotch_two_ranks_equal_serial(meshed: dict[str, Path], tmp_path: Path, name: str) -> None:
    """A 2-rank run on scotch's pieces (decomposePar, mpirun -np 2 -parallel,
    reconstructPar) gives the serial run's U (in the grains), p_rgh and alpha.grains
    within TOLERANCE."""
    serial = _copy(meshed[name], tmp_path / "serial")
    parallel = _copy(meshed[name], tmp_path / "parallel")
    run(["granularInterFoam"], cwd=serial)
    decompose(parallel, 2, "scotch")
    log = run(["mpirun", "-np", "2", "granularInterFoam", "-parallel"], cwd=parallel).stdout
    assert re.search(r"^nProcs\s*:\s*2$", log, re.MULTILINE), log[:3000]
    run(["reconstructPar", "-latestTime"], cwd=parallel)
    time = foamio.latest_time(serial)
    dt, steps = RUNS[name]
    assert float(time) == pytest.approx(dt * steps) and foamio.latest_time(parallel) == time
    grains = foamio.read_internal_field(serial / time / "alpha.grains") >= 0.5
    assert grains.any()
    for field, tolerance in TOLERANCE.items():
        a = foamio.read_internal_field(serial / time / field)
        b = foamio.read_internal_field(parallel / time / field)
        where = grains if field == "U" else np.ones(len(a), dtype=bool)
        difference = float(np.max(np.abs(a - b)[where]) / np.max(np.abs(a)[where]))
        assert difference < tolerance, (field, difference)


def test_debian_stub_is_refused(meshed: dict[str, Path], tmp_path: Path,
                                monkeypatch: pytest.MonkeyPatch) -> None:
    """Without the built library on LD_LIBRARY_PATH, decomposePar finds Debian's stub in
    /usr/lib/dummy, which stops with 'Attempted to use <scotch> without the scotchDecomp
    library loaded': decompose() raises, naming decomposePar, instead of reading a log of
    no decomposition."""
    import os

    built = os.environ.get("GRANULAR_FOAM_LIBBIN")
    if not built or os.environ.get("GRANULAR_OPENFOAM_KIND") != "debian":
        pytest.skip("not Debian's OpenFOAM: no stub to fall back on")
    path = [p for p in os.environ.get("LD_LIBRARY_PATH", "").split(":") if p != built]
    monkeypatch.setenv("LD_LIBRARY_PATH", ":".join(path))
    case = _copy(meshed["silo"], tmp_path / "silo")
    with pytest.raises(FoamOutputError, match=r"(?s)decomposePar.*without the scotchDecomp"):
        decompose(case, 2, "scotch")
