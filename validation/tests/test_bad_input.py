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


# (what is wrong, case, file, entry, value or None to remove it, keyword the
# message must name): the column collapse has the rheology, the inclined plane
# the slope driving, the heap flow the side-wall friction
FV = "sidewallFriction.sidewallFrictionCoeffs"
BAD_SOLVER_INPUT = [
    ("granular rho differs from phi*rhoS", "columnCollapse", "constant/transportProperties",
     "grains.rho", "1500", "rho"),
    ("unknown friction law in the solver", "columnCollapse", "constant/transportProperties",
     "grains.muICoeffs.frictionLaw", "Coulomb", "frictionLaw"),
    ("negative etaMax in the solver", "columnCollapse", "constant/transportProperties",
     "grains.muICoeffs.etaMax", "-1", "etaMax"),
    ("stressImplicitFactor below 1", "columnCollapse", "constant/granularProperties",
     "stressImplicitFactor", "0.5", "stressImplicitFactor"),
    ("unknown viscosity interpolation", "columnCollapse", "constant/granularProperties",
     "viscosityInterpolation", "cubic", "viscosityInterpolation"),
    ("zero slope direction", "inclinedPlane", "constant/granularProperties",
     "slopeDriving.direction", "(0 0 0)", "direction"),
    ("side-wall width zero", "SSH", "constant/fvOptions", f"{FV}.W", "0", "W"),
    ("side-wall width negative", "SSH", "constant/fvOptions", f"{FV}.W", "-0.05", "W"),
    ("side-wall width missing", "SSH", "constant/fvOptions", f"{FV}.W", None, "W"),
    ("side-wall width with wrong dimensions", "SSH", "constant/fvOptions", f"{FV}.W",
     "[0 0 1 0 0 0 0] 0.05", "W"),
    ("wall friction negative", "SSH", "constant/fvOptions", f"{FV}.muW", "-0.1", "muW"),
    ("wall friction not a number", "SSH", "constant/fvOptions", f"{FV}.muW", "rough", "muW"),
    ("wall friction missing", "SSH", "constant/fvOptions", f"{FV}.muW", None, "muW"),
    ("regularisation velocity zero", "SSH", "constant/fvOptions", f"{FV}.uSlip", "0", "uSlip"),
    ("two velocity fields", "SSH", "constant/fvOptions", f"{FV}.fields", "(U U)", "fields"),
    ("pressure field that does not exist", "SSH", "constant/fvOptions", f"{FV}.pGrain",
     "pSolid", "pGrain"),
]


@pytest.mark.parametrize("what,tutorial_name,file,entry,value,keyword", BAD_SOLVER_INPUT,
                         ids=[b[0] for b in BAD_SOLVER_INPUT])
def test_solver_stops_before_first_step(tutorial, what: str, tutorial_name: str, file: str,
                                        entry: str, value: str | None, keyword: str) -> None:
    case = tutorial(tutorial_name, **({"nz": 8, "nzAir": 2} if tutorial_name != "columnCollapse"
                                      else {}))
    if value is None:
        run(["foamDictionary", "-entry", entry, "-remove", file], cwd=case)
    else:
        set_entry(case, file, entry, value)
    proc = run(["granularInterFoam"], cwd=case, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0, f"{what}: solver ran"
    assert "FOAM FATAL IO ERROR" in out and keyword in out and Path(file).name in out, out[-1500:]
    assert "Starting time loop" not in out


@pytest.mark.parametrize(
    "tutorial_name,entry,value",
    [("inclinedPlane", "theta", "0"), ("inclinedPlane", "theta", "95"),
     ("inclinedPlane", "nz", "0"), ("inclinedPlane", "nz", "12.5"),
     ("inclinedPlane", "h", "-0.01"), ("inclinedPlane", "endTime", "0"),
     ("SSH", "W", "0"), ("SSH", "W", "-0.05"), ("SSH", "muW", "0"), ("SSH", "muW", "-0.2"),
     ("SSH", "H", "0"), ("SSH", "theta", "90"), ("SSH", "nzAir", "0"),
     ("SSH3D", "ny", "0"), ("SSH3D", "muW", "-0.1"),
     ("holyoakeChute38", "theta", "-38"), ("holyoakeChute38", "W", "0"),
     ("holyoakeChute38", "muW", "-0.35"), ("holyoakeChute38", "q", "0"),
     ("holyoakeChute38", "nx", "0"), ("holyoakeChute38", "nzIn", "2.5"),
     ("holyoakeChute38", "averageStart", "-1")],
)
def test_bad_case_settings(tmp_path: Path, tutorial_name: str, entry: str, value: str) -> None:
    """A tutorial's Allrun stops before meshing, naming caseSettings and the keyword."""
    from conftest import TUTORIALS

    case = copy_case(TUTORIALS / tutorial_name, tmp_path / tutorial_name)
    set_entry(case, "system/caseSettings", entry, value)
    proc = run(["./Allrun"], cwd=case, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "caseSettings" in out and f"'{entry}'" in out, out[-1000:]
    assert not (case / "constant" / "polyMesh").exists()
    assert not (case / "constant" / "chute.msh").exists()
