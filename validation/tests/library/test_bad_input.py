"""Bad rheology input stops before the first time step, naming the file and the keyword."""

from __future__ import annotations

import math
import re
import shutil
from pathlib import Path

import pytest

from conftest import TEST_CASES, copy_case, run, set_entry, run_test_application

pytestmark = pytest.mark.needs_build

DICT = "constant/rheologyTest"

#: The nonlocal rheology with valid coefficients (the test case has 0/fluidity)
NONLOCAL = {"rheology": "nonlocalFluidity", "A": "0.48", "t0": "1e-3"}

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
    # Upper bounds: values no granular flow has and the run cannot survive
    ("mus above 10", {"mus": "11", "mu2": "12"}, "mus"),
    ("mu2 above 10", {"mu2": "11"}, "mu2"),
    ("I0 above 100", {"I0": "200"}, "I0"),
    ("d above 1 m", {"d": "2"}, "'d'"),
    ("rhoS above 1e5", {"rhoS": "2e5"}, "rhoS"),
    ("pMin above 1e6", {"pMin": "1e7"}, "pMin"),
    ("etaMax above 1e12", {"etaMax": "1e13"}, "etaMax"),
    ("rhoAmbient above 1e5", {"rhoAmbient": "1e6"}, "rhoAmbient"),
    ("lambda above 1e6", {"regularisation": "ChauchatMedale", "lambda": "1e7"}, "lambda"),
    ("Barker-Gray muInf above 10", {"frictionLaw": "BarkerGray", "alpha": "1.9", "muInf": "11"},
     "muInf"),
    # The rheology family and the nonlocal fluidity's coefficients
    ("unknown rheology", {"rheology": "granularFluidity"}, "rheology"),
    ("nonlocal A negative", {**NONLOCAL, "A": "-0.1"}, "'A'"),
    ("nonlocal A above 100", {**NONLOCAL, "A": "200"}, "'A'"),
    ("nonlocal without A", {"rheology": "nonlocalFluidity", "t0": "1e-3"}, "'A'"),
    ("nonlocal t0 zero", {**NONLOCAL, "t0": "0"}, "t0"),
    ("nonlocal t0 negative", {**NONLOCAL, "t0": "-1e-3"}, "t0"),
    ("nonlocal without t0", {"rheology": "nonlocalFluidity", "A": "0.48"}, "t0"),
    ("nonlocal unknown local fluidity", {**NONLOCAL, "localFluidity": "quadratic"},
     "localFluidity"),
    ("nonlocal with the Barker-Gray law",
     {**NONLOCAL, "frictionLaw": "BarkerGray", "muInf": "0.05", "alpha": "1.9"}, "frictionLaw"),
    ("nonlocal b zero (mu2 = mus)", {**NONLOCAL, "mu2": "0.381862867"}, "mu2"),
    ("A negative under localMuI", {"A": "-1"}, "'A'"),
    # Unknown keywords
    ("misspelt mus", {"mus": None, "muss": "0.381862867"}, "'muss'"),
    ("unknown keyword", {"grainShape": "round"}, "'grainShape'"),
]


@pytest.fixture(scope="module")
def meshed_case(tmp_path_factory: pytest.TempPathFactory) -> Path:
    case = copy_case(TEST_CASES / "rheologyTest", tmp_path_factory.mktemp("bad") / "case")
    run(["blockMesh"], cwd=case)
    return case


def test_valid_input_is_read(meshed_case: Path) -> None:
    proc = run(["Test-granularRheology", "-checkInput"], cwd=meshed_case, check=False)
    assert proc.returncode == 0, proc.stdout[-2000:]


def _check_input(meshed_case: Path, tmp_path: Path, entries: dict[str, str | None]
                 ) -> tuple[int, str]:
    """Test-granularRheology -checkInput on a copy with entries of rheology set (None: removed)."""
    case = tmp_path / "case"
    shutil.copytree(meshed_case, case)
    for key, value in entries.items():
        if value is None:
            run(["foamDictionary", "-entry", f"rheology.{key}", "-remove", DICT], cwd=case)
        else:
            set_entry(case, DICT, f"rheology.{key}", value)
    proc = run(["Test-granularRheology", "-checkInput"], cwd=case, check=False)
    return proc.returncode, proc.stdout + proc.stderr


@pytest.mark.parametrize(
    "entries,unused",
    [({}, ["lambda"]),
     ({"muInf": "0.05", "alpha": "1.9"}, ["muInf", "alpha", "lambda"]),
     ({"regularisation": "ChauchatMedale"}, []),
     ({"frictionLaw": "BarkerGray", "muInf": "0.05", "alpha": "1.9",
       "regularisation": "ChauchatMedale"}, [])],
    ids=["cap with lambda", "Jop with Barker-Gray keywords", "Chauchat-Medale reads lambda",
         "all read"])
def test_other_models_keywords_are_accepted_and_listed_once(
        meshed_case: Path, tmp_path: Path, entries: dict[str, str], unused: list[str]) -> None:
    """Keywords of the friction laws and regularisations not selected pass (the tutorials
    pass them all through) and are listed once, on one line, as unused."""
    code, out = _check_input(meshed_case, tmp_path, entries)
    assert code == 0 and "Input read" in out, out[-1500:]
    lines = [line.split() for line in out.splitlines() if line.strip().startswith("unused")]
    if unused:
        assert len(lines) == 1, out[-1500:]
        assert sorted(lines[0][1:1 + len(unused)]) == sorted(unused), lines[0]
    else:
        assert not lines, lines


# A keyword only a model that is not selected reads, with a value outside that model's
# range: (what is wrong, entries to set, keyword, the range as the message writes it,
# the model). The defaults are JopPouliquen and cap.
BAD_UNSELECTED = [
    ("lambda not a number under cap", {"lambda": "banana"}, "lambda", "(0, 1e+06]",
     "regularisation ChauchatMedale"),
    ("lambda zero under cap", {"lambda": "0"}, "lambda", "(0, 1e+06]",
     "regularisation ChauchatMedale"),
    ("muInf negative under JopPouliquen", {"muInf": "-5", "alpha": "1.9"}, "muInf", "[0, 10]",
     "frictionLaw BarkerGray"),
    ("alpha 2.5 under JopPouliquen", {"muInf": "0.05", "alpha": "2.5"}, "alpha", "(0, 2)",
     "frictionLaw BarkerGray"),
    ("alpha 2 under JopPouliquen", {"alpha": "2"}, "alpha", "(0, 2)", "frictionLaw BarkerGray"),
    ("lambda in the sub-dictionary of ChauchatMedale under cap",
     {"ChauchatMedaleCoeffs": "{ lambda -1; }"}, "lambda", "(0, 1e+06]",
     "regularisation ChauchatMedale"),
    ("mu2 below mus in the sub-dictionary of BarkerGray under JopPouliquen",
     {"BarkerGrayCoeffs": "{ mus 0.5; mu2 0.4; }"}, "mu2", "(0.5, 10]",
     "frictionLaw BarkerGray"),
]


@pytest.mark.parametrize("what,entries,keyword,allowed,model", BAD_UNSELECTED,
                         ids=[b[0] for b in BAD_UNSELECTED])
def test_keyword_of_a_model_not_selected_is_held_to_its_range(
        meshed_case: Path, tmp_path: Path, what: str, entries: dict[str, str], keyword: str,
        allowed: str, model: str) -> None:
    """A keyword of a model that is not selected is accepted, but not with any value: the value
    is checked against the range its own model gives it, and the message names the file, the
    keyword, the range and the model that reads it."""
    code, out = _check_input(meshed_case, tmp_path, entries)
    assert code != 0 and "FOAM FATAL IO ERROR" in out, f"{what}: accepted\n{out[-1500:]}"
    assert f"Bad entry '{keyword}'" in out and "rheologyTest" in out, out[-1500:]
    assert f"allowed range {allowed}" in out, out[-1500:]
    assert f"{model}, not selected" in out, out[-1500:]
    assert "Input read" not in out


@pytest.mark.parametrize(
    "entries,unused",
    [({"lambda": "1e-3"}, ["lambda"]),
     ({"lambda": "1e6"}, ["lambda"]),
     ({"muInf": "0", "alpha": "1.999"}, ["muInf", "alpha", "lambda"]),
     ({"muInf": "10", "alpha": "1e-3"}, ["muInf", "alpha", "lambda"]),
     ({"ChauchatMedaleCoeffs": "{ lambda 1e-3; }"}, ["lambda", "ChauchatMedaleCoeffs"])],
    ids=["lambda 1e-3", "lambda at its upper end", "muInf at its closed lower end",
         "muInf at its upper end", "ChauchatMedaleCoeffs"])
def test_valid_keyword_of_a_model_not_selected_is_accepted_and_listed_unused(
        meshed_case: Path, tmp_path: Path, entries: dict[str, str], unused: list[str]) -> None:
    """The control of the test above: a value inside the model's range, its ends included where
    they are closed, passes and is listed once as unused."""
    code, out = _check_input(meshed_case, tmp_path, entries)
    assert code == 0 and "Input read" in out, out[-1500:]
    lines = [line.split() for line in out.splitlines() if line.strip().startswith("unused")]
    assert len(lines) == 1, out[-1500:]
    assert sorted(lines[0][1:1 + len(unused)]) == sorted(unused), lines[0]


def test_misspelt_keyword_in_the_sub_dictionary_of_a_model_not_selected(
        meshed_case: Path, tmp_path: Path) -> None:
    code, out = _check_input(meshed_case, tmp_path, {"ChauchatMedaleCoeffs": "{ lamda 1e-3; }"})
    assert code != 0 and "Unknown keyword 'lamda'" in out, out[-1500:]
    assert "did you mean 'lambda'?" in out and "ChauchatMedaleCoeffs" in out, out[-1500:]


@pytest.mark.parametrize(
    "typo,meant,value",
    [("muss", "mus", "0.381862867"), ("etaMx", "etaMax", "50"),
     ("regularization", "regularisation", "cap"), ("I_0", "I0", "0.279"),
     ("lamda", "lambda", "1e-3")])
def test_misspelt_keyword_names_the_closest_known_one(meshed_case: Path, tmp_path: Path,
                                                      typo: str, meant: str, value: str) -> None:
    """A misspelt keyword is refused as unknown (not reported as the missing keyword it was
    meant to be, nor replaced by a default), with the known keyword it is closest to."""
    code, out = _check_input(meshed_case, tmp_path, {meant: None, typo: value})
    assert code != 0 and "FOAM FATAL IO ERROR" in out, out[-1500:]
    assert f"Unknown keyword '{typo}'" in out, out[-1500:]
    assert f"did you mean '{meant}'?" in out, out[-1500:]
    assert "rheologyTest" in out and "Allowed keywords" in out, out[-1500:]
    assert "Input read" not in out


def test_upper_bound_names_the_range(meshed_case: Path, tmp_path: Path) -> None:
    code, out = _check_input(meshed_case, tmp_path, {"d": "2"})
    assert code != 0
    assert "allowed range (0, 1]" in out and "out of range: 2" in out, out[-1500:]


def _include_case_settings(case: Path, settings: str, rheology: dict[str, str]) -> None:
    """Write system/caseSettings and make rheologyTest include it and use its entries."""
    (case / "system" / "caseSettings").write_text(settings)
    path = case / DICT
    text = path.read_text().replace(
        "\nrheology\n{", '\n#include "$FOAM_CASE/system/caseSettings"\n\nrheology\n{', 1)
    for key, value in rheology.items():
        text, n = re.subn(rf"^(\s+{key}\s+)[^;]*;", rf"\g<1>{value};", text, count=1,
                          flags=re.MULTILINE)
        assert n == 1, key
    path.write_text(text)


@pytest.mark.parametrize(
    "settings,rheology,key,note",
    [("d -5e-4;\n", {"d": "$d"}, "'d'", "this value comes from $d of"),
     ("musDeg -20;\n", {"mus": "#eval{ tan(degToRad($musDeg)) }"}, "mus",
      "this value is computed from $musDeg of")],
    ids=["$d", "#eval of $musDeg"])
def test_bad_value_from_case_settings_names_case_settings(
        meshed_case: Path, tmp_path: Path, settings: str, rheology: dict[str, str], key: str,
        note: str) -> None:
    """A bad entry that only repeats a caseSettings entry says to fix it in caseSettings."""
    case = tmp_path / "case"
    shutil.copytree(meshed_case, case)
    _include_case_settings(case, settings, rheology)
    proc = run(["Test-granularRheology", "-checkInput"], cwd=case, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0 and "FOAM FATAL IO ERROR" in out, out[-1500:]
    assert key in out and "out of range" in out, out[-1500:]
    assert f"{note} {case / 'system' / 'caseSettings'}: fix" in out, out[-1500:]


def test_bad_value_written_in_place_does_not_blame_case_settings(meshed_case: Path,
                                                                 tmp_path: Path) -> None:
    """The control: the same bad value written in the dictionary itself, with caseSettings
    included and defining d, is reported without the caseSettings note."""
    case = tmp_path / "case"
    shutil.copytree(meshed_case, case)
    _include_case_settings(case, "d 5e-4;\n", {"d": "-5e-4"})
    proc = run(["Test-granularRheology", "-checkInput"], cwd=case, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0 and "'d'" in out and "out of range" in out, out[-1500:]
    assert "caseSettings" not in out, out[-1500:]


@pytest.mark.parametrize("what,entries,keyword", BAD_RHEOLOGY, ids=[b[0] for b in BAD_RHEOLOGY])
def test_bad_rheology_entry(meshed_case: Path, tmp_path: Path, what: str,
                            entries: dict[str, str | None], keyword: str) -> None:
    returncode, out = _check_input(meshed_case, tmp_path, entries)
    assert returncode != 0, f"{what}: accepted\n{out[-1500:]}"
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
     "grains.rho", "1400", "rho"),
    ("unknown friction law in the solver", "columnCollapse", "constant/transportProperties",
     "grains.muICoeffs.frictionLaw", "Coulomb", "frictionLaw"),
    ("negative etaMax in the solver", "columnCollapse", "constant/transportProperties",
     "grains.muICoeffs.etaMax", "-1", "etaMax"),
    ("stressImplicitFactor below 1", "columnCollapse", "constant/granularProperties",
     "stressImplicitFactor", "0.5", "stressImplicitFactor"),
    ("unknown viscosity interpolation", "columnCollapse", "constant/granularProperties",
     "viscosityInterpolation", "cubic", "viscosityInterpolation"),
    ("unknown momentum residual", "columnCollapse", "constant/granularProperties",
     "momentumResidual", "pressure", "momentumResidual"),
    ("unknown Courant cells", "columnCollapse", "constant/granularProperties",
     "courantCells", "air", "courantCells"),
    ("ambient Courant bound zero", "columnCollapse", "constant/granularProperties",
     "maxAmbientCo", "0", "maxAmbientCo"),
    ("ambient Courant bound above 20", "columnCollapse", "constant/granularProperties",
     "maxAmbientCo", "50", "maxAmbientCo"),
    # The velocity residual scales the matrix's rows, which OpenFOAM cannot with the
    # face-flux correction of a fluxRequired U (it stopped at the first step with a trace)
    ("momentum residual velocity with U flux required", "columnCollapse", "system/fvSchemes",
     "fluxRequired", "{ default no; U; }", "momentumResidual"),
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
    ("side-wall width above 1 km", "SSH", "constant/fvOptions", f"{FV}.W", "2e3", "W"),
    ("wall friction above 10", "SSH", "constant/fvOptions", f"{FV}.muW", "11", "muW"),
    ("regularisation velocity above 1 m/s", "SSH", "constant/fvOptions", f"{FV}.uSlip", "2",
     "uSlip"),
    # Unknown keywords, named with the closest known one
    ("misspelt side-wall coefficient", "SSH", "constant/fvOptions", f"{FV}.uslip", "1e-5",
     "did you mean 'uSlip'?"),
    ("misspelt side-wall option keyword", "SSH", "constant/fvOptions", "sidewallFriction.activ",
     "yes", "did you mean 'active'?"),
    ("misspelt rheology keyword in the solver", "columnCollapse", "constant/transportProperties",
     "grains.muICoeffs.etamax", "50", "did you mean 'etaMax'?"),
    ("unknown keyword of the granular phase", "columnCollapse", "constant/transportProperties",
     "grains.rhoo", "1470", "did you mean 'rho'?"),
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


def _coulomb_plug(tmp_path: Path, **settings: str) -> Path:
    """The Coulomb-wall test case, meshed, with caseSettings entries set."""
    case = copy_case(TEST_CASES / "coulombPlug", tmp_path / "coulombPlug")
    for key, value in settings.items():
        set_entry(case, "system/caseSettings", key, value)
    run(["blockMesh"], cwd=case)
    return case


def _solver_refuses(case: Path) -> str:
    proc = run(["granularInterFoam"], cwd=case, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0, out[-1500:]
    assert "FOAM FATAL IO ERROR" in out and "Starting time loop" not in out, out[-1500:]
    return out


def test_coulomb_wall_refuses_an_unknown_keyword(tmp_path: Path) -> None:
    case = _coulomb_plug(tmp_path)
    u = case / "0" / "U"
    text = u.read_text()
    assert text.count("type            coulombWallFriction;") == 1
    u.write_text(text.replace("type            coulombWallFriction;",
                              "type            coulombWallFriction;\n        muWall 0.1;"))
    out = _solver_refuses(case)
    assert "Unknown keyword 'muWall'" in out and "did you mean 'muW'?" in out, out[-1500:]
    assert "0/U.boundaryField.sideWalls" in out, out[-1500:]


def test_coulomb_wall_value_from_case_settings_names_case_settings(tmp_path: Path) -> None:
    """0/U has 'muW $muW;': the message says to fix muW in caseSettings."""
    case = _coulomb_plug(tmp_path, muW="-0.1")
    out = _solver_refuses(case)
    assert "'muW'" in out and "out of range: -0.1" in out, out[-1500:]
    assert f"this value comes from $muW of {case / 'system' / 'caseSettings'}" in out, out[-1500:]


def test_nan_flow_is_not_bounded_away(tmp_path: Path) -> None:
    """A NaN pressure or velocity (a blown-up flow, traps off) gives NaN pGrain, I, mu, eta.

    They once came out bounded (I = IMax, mu and eta finite), hiding the blow-up
    in the fields and the statistics. Test-granularRheology -nanInput prints one
    PASS line a check: 9 a friction law, for each of the two laws.
    """
    case = copy_case(TEST_CASES / "rheologyTest", tmp_path / "rheologyTest")
    run(["blockMesh"], cwd=case)
    passed = run_test_application(case, "-nanInput")
    assert len(passed) == 18, "\n".join(passed)
    for law in ("JopPouliquen", "BarkerGray"):
        for what in ("I", "mu", "eta", "statistics"):
            assert f"PASS {law} NaN U {what}" in passed and f"PASS {law} NaN p {what}" in passed


_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*(?:[eE][-+]?\d+)?|nan|inf)", re.IGNORECASE)


def _internal_values(path: Path) -> list[float]:
    """Every number of the internalField of an ascii field file (nan and inf included)."""
    text = path.read_text()
    assert "format      ascii;" in text, f"{path} is not ascii"
    body = text.split("internalField", 1)[1].split("boundaryField", 1)[0]
    body = re.sub(r"List<\w+>", " ", body)
    return [float(token) for token in _NUMBER.findall(body)]


def test_tiny_pressure_floor_gives_a_finite_run(tutorial) -> None:
    """pMin 1e-300 (read as 0 by OpenFOAM) crashed with a floating-point exception in the
    inertial number (issue 18): now a few steps run and every written field is finite."""
    case = tutorial("inclinedPlane", nz=8, nzAir=2, pMin="1e-300", endTime="0.005",
                    writeInterval="0.005")
    proc = run(["granularInterFoam"], cwd=case, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out[-2000:]
    assert "pMin 0 Pa" in out, "the floor was not read as 0: the test lost its point"
    latest = max((d for d in case.iterdir() if d.is_dir() and _is_time(d.name)),
                 key=lambda d: float(d.name))
    assert float(latest.name) > 0, "no time step written"
    fields = [f for f in latest.iterdir() if f.is_file()]
    assert {"U", "p", "pGrain", "I", "muI", "eta"} <= {f.name for f in fields}
    for field in fields:
        values = _internal_values(field)
        assert values, f"{field}: no values"
        assert all(math.isfinite(v) for v in values), f"{field}: not finite"


def _is_time(name: str) -> bool:
    try:
        float(name)
    except ValueError:
        return False
    return True
