"""The granular column collapse: the depositProfile function object, the discrete reference
data, the deposit of the a = 0.5 run against it, restart, parallel runs and bad settings.

The suite runs the tutorial's reduced variant (``collapse.SMALL_SETTINGS``: a = 1 on
40 x 15 cells, t* = 2, seconds) and the a = 0.5 collapse on 1.4 d cells to t* = 6
(about 20 s). The a = 1.42 and 6.26 collapses, the mesh and the caps are the study's
(``scripts/collapse-study``; their numbers in the tutorial's README).
"""

from __future__ import annotations

import math
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from conftest import TUTORIALS, copy_case, run, set_entry
from granular_validation.cases import collapse
from granular_validation.core import case_schema, foamio
from granular_validation.core.caseinfo import read_case_settings
from granular_validation.core.run import prepare

SMALL = collapse.SMALL_SETTINGS


# --------------------------------------------------------------------------------------
# The reference data (pure Python)
# --------------------------------------------------------------------------------------

@pytest.mark.parametrize("a", sorted(collapse.DISCRETE_DEPOSITS))
def test_discrete_files_give_the_published_deposits(a: float) -> None:
    """The final blocks of the shape files give the table's run-out within 3 % (the two
    sides' mean) and height within 7 % (the surface at the axis is rough to a grain, 3 %
    of H_inf at a = 0.5)."""
    measured, table = collapse.discrete_deposit(a), collapse.DISCRETE_DEPOSITS[a]
    assert measured.runout == pytest.approx(table.runout, rel=0.03)
    assert measured.height == pytest.approx(table.height, rel=0.07)


def test_discrete_grains_give_the_published_history() -> None:
    """The grains of the a = 6.26 run give the table's h(0, t*) and x_f(t*) within 2 %."""
    measured = collapse.grains_history()
    np.testing.assert_allclose(measured["height"], collapse.DISCRETE_HISTORY["height"], rtol=0.02)
    np.testing.assert_allclose(measured["front"], collapse.DISCRETE_HISTORY["front"], rtol=0.02)


def test_time_scale_and_reference_lookup() -> None:
    assert collapse.time_scale({"a": 6.26, "L0": 0.108, "g0": 9.81}) == \
        pytest.approx(math.sqrt(6.26 * 0.108 / 9.81))
    assert collapse.reference_aspect_ratio(1.42) == 1.42
    assert collapse.reference_aspect_ratio(1.4) is None


@pytest.mark.parametrize("key,value,message", [
    ("a", 0, "keyword 'a' must be a finite number in [0.05, 50]"),
    ("a", -1, "keyword 'a' must be a finite number in [0.05, 50]"),
    ("dx", 0.02, "keyword 'dx' must resolve the column"),
    ("base", "slippery", "keyword 'base' must be one of noSlip, coulomb"),
    ("muW", -0.1, "keyword 'muW' must be a finite number in [0, 10]"),
    ("profileInterval", 0, "keyword 'profileInterval' must be a finite number in (0, 1e6]"),
])
def test_bad_settings_named(key: str, value: object, message: str) -> None:
    settings = read_case_settings(TUTORIALS / "columnCollapse")
    settings[key] = value
    problems = case_schema.check(settings, case_schema.SCHEMAS["columnCollapse"])
    assert len(problems) == 1 and problems[0].startswith(message), problems


@pytest.mark.needs_build
def test_allrun_stops_before_meshing(tmp_path: Path) -> None:
    """A column too thin for its cells stops Allrun before blockMesh, naming dx."""
    case = copy_case(TUTORIALS / "columnCollapse", tmp_path / "columnCollapse")
    set_entry(case, "system/caseSettings", "a", "0.05")
    proc = run(["./Allrun"], cwd=case, check=False)
    assert proc.returncode == 1
    assert "keyword 'dx' must resolve the column" in proc.stderr, proc.stderr
    assert not (case / "constant" / "polyMesh").exists()


# --------------------------------------------------------------------------------------
# The depositProfile function object
# --------------------------------------------------------------------------------------

def test_deposit_profile_of_the_initial_column(tutorial) -> None:
    """On the initial column (a = 2 on cells of L0/10): h = H0 over the column, 0 beyond,
    the front interpolated where h crosses 2 d between the last column cell and the next,
    the volume L0 H0 times the depth."""
    case = tutorial("columnCollapse", a=2)
    run(["granularInterFoam", "-postProcess", "-time", "0"], cwd=case)
    s = read_case_settings(case)
    L0, dx, d = (float(s[k]) for k in ("L0", "dx", "d"))
    H0 = 2 * L0
    x, h = collapse.read_profiles(case)[0.0]
    inside = x < L0
    np.testing.assert_allclose(h[inside], H0, rtol=1e-12)
    np.testing.assert_allclose(h[~inside], 0, atol=1e-15)
    line = foamio.read_time_series(case, "runOut", "depositProfile.dat").iloc[0]
    assert line["front"] == pytest.approx(L0 - dx / 2 + dx * (H0 - 2 * d) / H0, rel=1e-12)
    assert line["heightAtOrigin"] == pytest.approx(H0, rel=1e-12)
    assert line["volume"] == pytest.approx(L0 * H0 * dx, rel=1e-12)


@pytest.mark.parametrize("entry,value,keyword", [
    ("functions.runOut.direction", "(0 0 1)", "direction"),
    ("functions.runOut.binWidth", "0", "binWidth"),
    ("functions.runOut.length", "1e-9", "length"),
    ("functions.runOut.frontThickness", "-1", "frontThickness"),
    ("functions.runOut.binWdth", "0.1", "binWdth"),
])
def test_deposit_profile_refuses_bad_entries(tutorial, entry: str, value: str,
                                             keyword: str) -> None:
    case = tutorial("columnCollapse")
    set_entry(case, "system/controlDict", entry, value)
    proc = run(["granularInterFoam", "-postProcess", "-time", "0"], cwd=case, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0, out[-2000:]
    assert "FOAM FATAL IO ERROR" in out and f"'{keyword}'" in out and "controlDict" in out, \
        out[-2000:]


# --------------------------------------------------------------------------------------
# Runs
# --------------------------------------------------------------------------------------

def _run_small(root: Path, name: str, ranks: int = 1, converged: bool = False,
               **settings: str) -> Path:
    """The suite's collapse; ``converged``: every pressure and momentum solve to an
    absolute tolerance (relTol 0), so that the decomposition changes only round-off."""
    case = prepare(TUTORIALS / "columnCollapse", root / name, {**SMALL, **settings})
    if converged:
        set_entry(case, "system/fvSolution", "solvers.p_rgh.relTol", "0")
        # UFinal (one outer corrector) takes precedence over the tutorial's "U.*"
        set_entry(case, "system/fvSolution", "solvers.UFinal",
                  "{ solver PBiCGStab; preconditioner DILU; tolerance 1e-12; relTol 0; }")
    if ranks == 1:
        run(["granularInterFoam"], cwd=case)
    else:
        run(["decomposePar"], cwd=case)
        run(["mpirun", "-np", str(ranks), "granularInterFoam", "-parallel"], cwd=case)
        run(["reconstructPar"], cwd=case)
    return case


@pytest.fixture(scope="module")
def small_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The suite's collapse (a = 1) to t* = 2, serial."""
    return _run_small(tmp_path_factory.mktemp("collapse"), "serial")


@pytest.mark.needs_build
def test_small_collapse_conserves_and_bounds(small_run: Path) -> None:
    """Volume to 1e-6 (the acceptance's tolerance; the run does 1e-8), alpha in [0, 1] to
    1e-6 at every written time, the front advancing, the column sinking."""
    run_ = collapse.read_run(small_run)
    result = collapse.evaluate(run_)
    assert all(c.passed for c in collapse.checks(run_, result)), collapse.checks(run_, result)
    assert result.volume_change < 1e-8
    assert result.fields.alpha_min > -1e-6 and result.fields.alpha_max < 1 + 1e-6
    assert result.runout > 1.5 and result.height < 0.9


@pytest.mark.needs_build
def test_restart_continues_the_run(small_run: Path, tmp_path: Path) -> None:
    """Stopped at t* = 1 and restarted from its written fields, the run ends where the
    uninterrupted one does, and the depositProfile history joins over the restart."""
    case = _run_small(tmp_path, "restarted", endTime="1")
    set_entry(case, "system/caseSettings", "endTime", "2")
    run(["granularInterFoam"], cwd=case)
    last = foamio.latest_time(small_run)
    assert foamio.latest_time(case) == last
    for field in ("alpha.grains", "U"):
        np.testing.assert_allclose(foamio.read_internal_field(case / last / field),
                                   foamio.read_internal_field(small_run / last / field),
                                   rtol=0, atol=1e-9)
    joined = collapse.read_run(case).history
    assert (np.diff(joined["t"]) > 0).all()
    assert joined["front"].iloc[-1] == pytest.approx(
        collapse.read_run(small_run).history["front"].iloc[-1], rel=1e-6)


@pytest.mark.needs_build
def test_parallel_run_matches_serial(small_run: Path, tmp_path: Path) -> None:
    """decomposePar, mpirun -np 2 -parallel, reconstructPar.

    With the tutorial's solver settings the front and the height at the axis agree with
    the serial run's to 1e-5 (measured 5e-6 and 4e-7): the first pressure corrector's
    relTol 0.01 stops the decomposed solve at another iterate, so interface cells differ
    by up to 1e-3. With every pressure solve converged (relTol 0) the fields agree to
    1e-5 (measured 2e-6). Before the viscosity of the processor patches was kept (UEqn.H)
    the fields differed by 2e-3 after two steps.
    """
    os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    serial = collapse.read_run(small_run).history
    parallel = collapse.read_run(_run_small(tmp_path, "parallel", ranks=2)).history
    assert len(parallel) == len(serial)
    for column in ("front", "height"):
        assert parallel[column].iloc[-1] == pytest.approx(serial[column].iloc[-1], rel=1e-5)

    serial_case = _run_small(tmp_path, "serialConverged", converged=True)
    case = _run_small(tmp_path, "parallelConverged", ranks=2, converged=True)
    last = foamio.latest_time(serial_case)
    for field in ("alpha.grains", "U"):
        np.testing.assert_allclose(foamio.read_internal_field(case / last / field),
                                   foamio.read_internal_field(serial_case / last / field),
                                   rtol=0, atol=1e-5)


@pytest.mark.needs_build
def test_coulomb_base_runs_further(small_run: Path, tmp_path: Path) -> None:
    """The Coulomb base (coulombWallFriction, muW 0.4 just above mus) lets the grains slip
    on it: at t* = 2 the front is ahead of the no-slip base's, the volume kept."""
    case = _run_small(tmp_path, "coulomb", base="coulomb", muW="0.4")
    slip = collapse.evaluate(collapse.read_run(case))
    no_slip = collapse.evaluate(collapse.read_run(small_run))
    assert slip.runout > no_slip.runout * 1.02, (slip.runout, no_slip.runout)
    assert slip.volume_change < 1e-8


@pytest.mark.needs_build
def test_deposit_at_a_half_against_discrete(tmp_path: Path) -> None:
    """a = 0.5 on cells of 1.39 d (L0/44) to t* = 6 through the tutorial's Allrun (2
    ranks, its validation step): every acceptance check passes, L_inf within 7 % and
    H_inf within 5 % of the discrete deposit, the run-out still by less than 1 % from
    t* = 4, the deposit's median speed below 2e-3 sqrt(g L0)."""
    case = copy_case(TUTORIALS / "columnCollapse", tmp_path / "columnCollapse")
    L0 = float(read_case_settings(case)["L0"])
    for key, value in {"a": "0.5", "L0": "0.108", "d": "0.0017712", "dx": repr(0.108 / 44),
                       "boxLength": "3", "headroom": "0.5", "endTime": "6",
                       "writeInterval": "2", "profileInterval": "0.1"}.items():
        set_entry(case, "system/caseSettings", key, value)
    assert L0 == pytest.approx(0.02)     # the suite variant's, replaced above
    proc = run(["./Allrun"], cwd=case, check=False, timeout=900)
    assert proc.returncode == 0, (proc.stdout + proc.stderr)[-3000:]
    checks = (case / "validation" / "checks.csv").read_text()
    assert "NO" not in checks and "L_inf/L0 against the discrete" in checks, checks
    assert (case / "validation" / "deposit.png").is_file()


def test_study_checks_mesh_and_creep() -> None:
    """The study's acceptance: 1.4 d against 0.7 d within 2 %, the creep about as 1/etaMax;
    a 3 % mesh change or a creep that ignores the cap fails."""
    import pandas as pd

    from granular_validation.studies import collapse_study

    def table(fine_runout: float, creep_ratio: float) -> pd.DataFrame:
        rows = [("a1.42_dx0.7d", 1.42, 0.7, 10, fine_runout, 0.757, 9e-4),
                ("a1.42_dx1.4d", 1.42, 1.4, 10, 4.0, 0.755, 9e-4),
                ("a6.26_dx1.4d", 6.26, 1.44, 10, 12.2, 1.23, 1.3e-3),
                ("a6.26_dx1.4d_etaMax100", 6.26, 1.44, 100, 12.2, 1.28, 1.3e-3 / creep_ratio)]
        return pd.DataFrame([{"run": r, "a": a, "dx/d": dx, "etaMax": eta,
                              "regularisation": "cap", "frictionLaw": "JopPouliquen",
                              "L_inf/L0": L, "H_inf/L0": H, "median speed [sqrt(g L0)]": u}
                             for r, a, dx, eta, L, H, u in rows])

    assert all(c.passed for c in collapse_study.study_checks(table(4.04, 9.8)))
    failed = [c.name for c in collapse_study.study_checks(table(4.12, 1.0)) if not c.passed]
    assert len(failed) == 2 and "L_inf/L0 from 1.4 d to 0.7 d" in failed[0], failed
