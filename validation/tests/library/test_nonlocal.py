"""The nonlocal granular fluidity rheology (nonlocalFluidity): its homogeneous limit, its
local limit A -> 0, its input checks, and its decomposed run.

The h_stop, flow-rule, creep and heap-flow tail validations are in test_nonlocal_hstop.py,
test_nonlocal_flow_rule.py and test_nonlocal_creep.py.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from conftest import TEST_CASES, TUTORIALS, copy_case, run, set_entry, run_test_application
from granular_validation.core import foamio
from granular_validation.core.run import prepare

pytestmark = pytest.mark.needs_build

#: Homogeneous-shear checks of Test-granularRheology -nonlocal: g, mu and eta for both
#: local laws at three inertial numbers
N_NONLOCAL_CHECKS = 18

NONLOCAL = {"rheology": "nonlocalFluidity", "A": "0.48", "t0": "1e-3"}


def test_homogeneous_shear_recovers_the_local_law(tmp_path: Path) -> None:
    """Simple shear under a uniform pressure, without gravity, from g = 1/s: the fluidity
    relaxes to g_loc = gammaDot/mu_loc(I) and the friction carried, eta gammaDot/p, is
    mu_loc(I) (linear mus + b I, and Jop-Pouliquen), at I = 0.01, 0.1, 0.5, to 1e-6."""
    case = copy_case(TEST_CASES / "rheologyTest", tmp_path / "rheologyTest")
    run(["blockMesh"], cwd=case)
    passed = run_test_application(case, "-nonlocal")
    assert len(passed) == N_NONLOCAL_CHECKS


def _inclined_plane(root: Path, name: str, settings: dict[str, str]) -> Path:
    base = {"nz": "16", "nzAir": "4", "endTime": "20", "writeInterval": "20"}
    case = prepare(TUTORIALS / "inclinedPlane", root / name, {**base, **settings})
    run(["granularInterFoam"], cwd=case)
    return case


def _granular(case: Path, time: str, field: str) -> np.ndarray:
    alpha = foamio.read_internal_field(case / time / "alpha.grains")
    return foamio.read_internal_field(case / time / field)[alpha > 0.5]


def test_zero_amplitude_is_the_local_rheology(tmp_path: Path) -> None:
    """A = 0 with the Jop-Pouliquen local fluidity: the steady inclined plane (25 deg, 20 s,
    about 25 e-folding times of the start) of localMuI to 1e-6 in U, eta and muI (measured
    1e-11: the fluidity's boundary condition g = 0 on the bed has no effect without
    diffusion, and the face viscosity is the local law's)."""
    local = _inclined_plane(tmp_path, "local", {})
    nonlocal_ = _inclined_plane(tmp_path, "nonlocal",
                                {**NONLOCAL, "A": "0", "localFluidity": "JopPouliquen"})
    for field in ("U", "eta", "muI"):
        a, b = _granular(local, "20", field), _granular(nonlocal_, "20", field)
        assert np.max(np.abs(b - a)) <= 1e-6 * np.max(np.abs(a)), field


def test_decomposed_run_is_the_serial_one(tmp_path: Path) -> None:
    """Two ranks split the layer (processor faces inside the grains and at the free
    surface): the fluidity's diffusion and the face viscosity cross them as inside one
    mesh, U and the fluidity after 1 s within 1e-6 of the serial run."""
    settings = {**NONLOCAL, "endTime": "1", "writeInterval": "1"}
    serial = _inclined_plane(tmp_path, "serial", settings)
    parallel = prepare(TUTORIALS / "inclinedPlane", tmp_path / "parallel",
                       {"nz": "16", "nzAir": "4", **settings})
    run(["foamDictionary", "-entry", "numberOfSubdomains", "-set", "2",
         "system/decomposeParDict"], cwd=parallel)
    run(["foamDictionary", "-entry", "method", "-set", "simple",
         "system/decomposeParDict"], cwd=parallel)
    run(["foamDictionary", "-entry", "coeffs", "-set", "{ n (1 1 2); }",
         "system/decomposeParDict"], cwd=parallel)
    run(["decomposePar"], cwd=parallel)
    run(["mpirun", "-np", "2", "granularInterFoam", "-parallel"], cwd=parallel)
    run(["reconstructPar", "-latestTime"], cwd=parallel)
    for field in ("U", "fluidity"):
        a = foamio.read_internal_field(serial / "1" / field)
        b = foamio.read_internal_field(parallel / "1" / field)
        assert np.max(np.abs(b - a)) <= 1e-6 * np.max(np.abs(a)), field


# (what is wrong with 0/fluidity, its replacement text or None to remove it, what the
# message must say)
BAD_FLUIDITY = [
    ("missing", None, "is missing"),
    ("negative value", ("internalField   uniform 1;", "internalField   uniform -1;"),
     "keyword 'internalField'"),
    # OpenFOAM's own reader refuses it, naming the file's internalField
    ("NaN value", ("internalField   uniform 1;", "internalField   uniform nan;"),
     "internalField"),
    ("wrong dimensions", ("[0 0 -1 0 0 0 0]", "[0 0 0 0 0 0 0]"), "keyword 'dimensions'"),
    ("negative wall value", ("type            zeroGradient;",
                             "type            fixedValue; value uniform -2;"),
     "boundaryField of patch walls"),
]


@pytest.mark.parametrize("what,change,message", BAD_FLUIDITY, ids=[b[0] for b in BAD_FLUIDITY])
def test_bad_fluidity_field_is_refused(tmp_path: Path, what: str,
                                       change: tuple[str, str] | None, message: str) -> None:
    """A missing or malformed 0/fluidity stops the construction with a FatalIOError naming
    the file and what is wrong."""
    case = copy_case(TEST_CASES / "rheologyTest", tmp_path / "rheologyTest")
    run(["blockMesh"], cwd=case)
    for key, value in NONLOCAL.items():
        set_entry(case, "constant/rheologyTest", f"rheology.{key}", value)
    path = case / "0" / "fluidity"
    if change is None:
        path.unlink()
    else:
        text = path.read_text()
        assert change[0] in text
        path.write_text(text.replace(change[0], change[1], 1))
    proc = run(["Test-granularRheology", "-checkInput"], cwd=case, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0 and "FOAM FATAL IO ERROR" in out, out[-1500:]
    assert str(path) in out and message in out, out[-1500:]
    assert "Input read" not in out


def test_solver_refuses_a_missing_fluidity_before_the_first_step(tmp_path: Path) -> None:
    """granularInterFoam with rheology nonlocalFluidity and no 0/fluidity stops before its
    first time step, naming the file."""
    case = prepare(TUTORIALS / "inclinedPlane", tmp_path / "case",
                   {"nz": "8", "nzAir": "2", **NONLOCAL})
    (case / "0" / "fluidity").unlink()
    proc = run(["granularInterFoam"], cwd=case, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0 and "FOAM FATAL IO ERROR" in out, out[-1500:]
    assert "0/fluidity" in out and "\nTime = " not in out, out[-1500:]


def test_missing_fluidity_solver_is_refused_before_the_first_step(tmp_path: Path) -> None:
    """With rheology nonlocalFluidity, system/fvSolution must give the fluidity's linear
    solver: the start-up checks name the file and the entry, before the first step."""
    case = prepare(TUTORIALS / "inclinedPlane", tmp_path / "case",
                   {"nz": "8", "nzAir": "2", **NONLOCAL})
    fv_solution = case / "system" / "fvSolution"
    text = fv_solution.read_text()
    assert '"fluidity.*"' in text
    fv_solution.write_text(text.replace('"fluidity.*"', '"unusedSolver.*"'))
    proc = run(["granularInterFoam"], cwd=case, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0 and "FOAM FATAL IO ERROR" in out, out[-1500:]
    assert "fvSolution" in out and "'fluidity'" in out and "\nTime = " not in out, out[-1500:]
