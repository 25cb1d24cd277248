"""Bad rheology input stops before the first time step, naming the file and the keyword."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from conftest import TEST_CASES, copy_case, run, set_entry

DICT = "constant/rheologyTest"

# (what is wrong, entries to set or remove, keyword the message must name)
BAD_RHEOLOGY = [
    ("mu2 equal to mus", {"mu2": "0.381862867"}, "mu2"),
    ("mu2 below mus", {"mu2": "0.2"}, "mu2"),
    ("I0 zero", {"I0": "0"}, "I0"),
    ("I0 negative", {"I0": "-0.1"}, "I0"),
    ("d zero", {"d": "0"}, "'d'"),
    ("d negative", {"d": "-5e-4"}, "'d'"),
    ("rhoS zero", {"rhoS": "0"}, "rhoS"),
    ("phi zero", {"phi": "0"}, "phi"),
    ("phi above one", {"phi": "1.2"}, "phi"),
    ("etaMax negative", {"etaMax": "-1"}, "etaMax"),
    ("etaMax zero", {"etaMax": "0"}, "etaMax"),
    ("pMin negative", {"pMin": "-1e-3"}, "pMin"),
    ("unknown friction law", {"frictionLaw": "Coulomb"}, "frictionLaw"),
    ("unknown regularisation", {"regularisation": "smooth"}, "regularisation"),
    ("missing d", {"d": None}, "'d'"),
    ("missing mus", {"mus": None}, "mus"),
    ("missing frictionLaw", {"frictionLaw": None}, "frictionLaw"),
    ("missing regularisation", {"regularisation": None}, "regularisation"),
    ("d with wrong dimensions", {"d": "[1 0 0 0 0 0 0] 5e-4"}, "'d'"),
    ("d not a number", {"d": "large"}, "'d'"),
    ("two values for rhoS", {"rhoS": "2450 2500"}, "rhoS"),
    ("lambda zero", {"regularisation": "ChauchatMedale", "lambda": "0"}, "lambda"),
    ("Barker-Gray alpha 2", {"frictionLaw": "BarkerGray", "muInf": "0.05", "alpha": "2"}, "alpha"),
    ("Barker-Gray without muInf", {"frictionLaw": "BarkerGray", "alpha": "1.9"}, "muInf"),
    ("Barker-Gray negative muInf", {"frictionLaw": "BarkerGray", "alpha": "1.9", "muInf": "-0.1"}, "muInf"),
]


@pytest.fixture(scope="module")
def meshed_case(tmp_path_factory: pytest.TempPathFactory) -> Path:
    case = copy_case(TEST_CASES / "rheologyTest", tmp_path_factory.mktemp("bad") / "case")
    run(["blockMesh"], cwd=case)
    return case


def test_valid_input_is_read(meshed_case: Path) -> None:
    proc = run(["Test-granularRheology", "-checkInput"], cwd=meshed_case, check=False)
    assert proc.returncode == 0, proc.stdout[-2000:]


@pytest.mark.parametrize("what,entries,keyword", BAD_RHEOLOGY, ids=[b[0] for b in BAD_RHEOLOGY])
def test_bad_rheology_entry(meshed_case: Path, tmp_path: Path, what: str,
                            entries: dict[str, str | None], keyword: str) -> None:
    case = tmp_path / "case"
    shutil.copytree(meshed_case, case)
    for key, value in entries.items():
        if value is None:
            run(["foamDictionary", "-entry", f"rheology.{key}", "-remove", DICT], cwd=case)
        else:
            set_entry(case, DICT, f"rheology.{key}", value)
    proc = run(["Test-granularRheology", "-checkInput"], cwd=case, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0, f"{what}: accepted\n{out[-1500:]}"
    assert "FOAM FATAL IO ERROR" in out, out[-1500:]
    assert keyword in out, f"{what}: message does not name {keyword}\n{out[-1500:]}"
    assert "rheologyTest" in out, f"{what}: message does not name the file\n{out[-1500:]}"
    assert "Input read" not in out


# (what is wrong, file, entry, value, keyword the message must name); the
# column collapse has the rheology, the inclined plane the slope driving
BAD_SOLVER_INPUT = [
    ("granular rho differs from phi*rhoS", "constant/transportProperties", "grains.rho", "1500", "rho"),
    ("unknown friction law in the solver", "constant/transportProperties",
     "grains.muICoeffs.frictionLaw", "Coulomb", "frictionLaw"),
    ("negative etaMax in the solver", "constant/transportProperties",
     "grains.muICoeffs.etaMax", "-1", "etaMax"),
    ("stressImplicitFactor below 1", "constant/granularProperties",
     "stressImplicitFactor", "0.5", "stressImplicitFactor"),
    ("unknown viscosity interpolation", "constant/granularProperties",
     "viscosityInterpolation", "cubic", "viscosityInterpolation"),
    ("zero slope direction", "constant/granularProperties",
     "slopeDriving.direction", "(0 0 0)", "direction"),
]


@pytest.mark.parametrize("what,file,entry,value,keyword", BAD_SOLVER_INPUT,
                         ids=[b[0] for b in BAD_SOLVER_INPUT])
def test_solver_stops_before_first_step(tutorial, what: str, file: str, entry: str, value: str,
                                        keyword: str) -> None:
    if "slopeDriving" in entry:
        case = tutorial("inclinedPlane", nz=8, nzAir=2)
    else:
        case = tutorial("columnCollapse")
    set_entry(case, file, entry, value)
    proc = run(["granularInterFoam"], cwd=case, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0, f"{what}: solver ran"
    assert "FOAM FATAL IO ERROR" in out and keyword in out and Path(file).name in out, out[-1500:]
    assert "Starting time loop" not in out


@pytest.mark.parametrize(
    "entry,value",
    [("theta", "0"), ("theta", "95"), ("nz", "0"), ("nz", "12.5"), ("h", "-0.01"), ("endTime", "0")],
)
def test_bad_case_settings(tmp_path: Path, entry: str, value: str) -> None:
    """The inclined plane's Allrun stops before meshing, naming caseSettings and the keyword."""
    from conftest import TUTORIALS

    case = copy_case(TUTORIALS / "inclinedPlane", tmp_path / "inclinedPlane")
    set_entry(case, "system/caseSettings", entry, value)
    proc = run(["./Allrun"], cwd=case, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "caseSettings" in out and f"'{entry}'" in out, out[-1000:]
    assert not (case / "constant" / "polyMesh").exists()
