"""The silo discharge, reduced: W = 40 d, D = 12 d, fill 60 d, dx = d = 2 mm (half domain,
20 × 65 cells), 0.3 s of discharge; and Beverloo's fit on synthetic data.

The reduced silo's steady window (from 3 sqrt(D/g) = 0.15 s until the mean fill height
is down to W) is short, about 0.1 s: its Q is held to the tutorial's 5 %.
"""

from __future__ import annotations

import math
import re
import shutil
from pathlib import Path

import numpy as np
import pytest

from conftest import TUTORIALS, copy_case, run, set_entry
from granular_validation import cases
from granular_validation.cases import silo
from granular_validation.core import foamio
from granular_validation.core.run import RUN_OUTPUTS, prepare
from granular_validation.studies.silo_study import BeverlooFit, fit_beverloo

SMALL = dict(d=0.002, dx=0.002, W=0.08, D=0.024, H=0.12, headroom=0.01, endTime=0.3,
             writeInterval=0.01)

#: How far the restarted and the 2-rank runs may drift from the serial one over the whole
#: run, in the mean Q of the steady window (measured 5e-5 and 2e-4): the air drawn in
#: through the orifice amplifies round-off (a 2e-13 difference in U right after a
#: restart grew to 1e-3 of the grains' speeds 0.04 s later), which the grains' mean
#: flow does not feel
Q_DRIFT = 1e-3


def _prepare(root: Path, name: str, **settings: object) -> Path:
    values = {**SMALL, **settings}
    return prepare(TUTORIALS / "silo", root / name,
                   {key: str(value) for key, value in values.items()})


@pytest.fixture(scope="module")
def serial_run(tmp_path_factory: pytest.TempPathFactory, request: pytest.FixtureRequest) -> Path:
    """The reduced silo run once, serial and uninterrupted, to its end."""
    request.getfixturevalue("_foam_build")
    case = _prepare(tmp_path_factory.mktemp("silo"), "serial")
    run(["granularInterFoam"], cwd=case)
    return case


def _relative(a: np.ndarray, b: np.ndarray, where: np.ndarray | None = None) -> float:
    """max |a - b| (over ``where``) relative to max |a|."""
    diff = np.abs(a - b) if where is None else np.abs(a - b)[where]
    return float(np.max(diff) / np.max(np.abs(a)))


@pytest.mark.needs_build
def test_reduced_silo_discharges_steadily_and_conserves_mass(serial_run: Path) -> None:
    """The mass that left equals the time integral of Q within 1e-6 (relative), no grain
    leaves through the top, alpha stays in [0, 1] within 1e-6, and Q varies by less than
    5 % over the steady window (the tutorial's tolerance, kept for the reduced run: its
    window is shorter, but Q's start-up is over by 3 sqrt(D/g) and the slow decline as
    the crater deepens is of 1 %)."""
    r = silo.read_run(serial_run)
    result = silo.evaluate(r)
    assert abs(result.mass_error) < 1e-6, result
    assert abs(result.Q_integral / result.mass_left - 1) < 1e-6, result
    assert result.top_share < 1e-6, result
    assert result.alpha_min > -1e-6 and result.alpha_max < 1 + 1e-6, result
    assert result.emptied_to_W and result.window[1] - result.window[0] > 0.05, result
    assert result.steadiness < silo.STEADY_TOLERANCE, result
    # A rate of Beverloo's order: C (1 - k d/D)^1.5 with C 1.3-1.6 and k of 1-2
    assert 0.9 < result.Q_normalised < 1.8, result
    assert all(c.passed for c in silo.checks(r, result))
    # The validation step writes its report and figures
    assert cases.main("silo", [str(serial_run)]) == 0
    for name in ("report.md", "checks.csv", "history.csv", "discharge.png", "discharge.pdf",
                 "flow.png", "flow.pdf"):
        assert (serial_run / "validation" / name).is_file(), name


@pytest.mark.needs_build
def test_silo_restart_reproduces_the_uninterrupted_run(serial_run: Path, tmp_path: Path) -> None:
    """Stopped at 0.15 s and restarted from the written 0.15 (startFrom latestTime) to
    0.3 s: U, alpha and p_rgh at 0.16 s are those of the uninterrupted run within 1e-8
    (fields in binary at 17 digits), and the mean Q and the mass that left within
    Q_DRIFT."""
    parts = _prepare(tmp_path, "parts", endTime=0.15)
    run(["granularInterFoam"], cwd=parts)
    set_entry(parts, "system/caseSettings", "endTime", "0.3")
    second = run(["granularInterFoam"], cwd=parts)
    first_step = re.search(r"^Time = (\S+)$", second.stdout, re.MULTILINE)
    assert first_step and 0.15 < float(first_step.group(1)) < 0.16, second.stdout[-2000:]
    for field in ("U", "alpha.grains", "p_rgh"):
        a = foamio.read_internal_field(serial_run / "0.16" / field)
        b = foamio.read_internal_field(parts / "0.16" / field)
        assert _relative(a, b) < 1e-8, (field, _relative(a, b))
    full = silo.evaluate(silo.read_run(serial_run))
    joined = silo.evaluate(silo.read_run(parts))
    assert abs(joined.Q / full.Q - 1) < Q_DRIFT, (full.Q, joined.Q)
    assert abs(joined.mass_left / full.mass_left - 1) < Q_DRIFT, (full, joined)
    assert abs(joined.mass_error) < 1e-6, joined


@pytest.mark.needs_build
def test_silo_two_ranks_equal_serial(serial_run: Path, tmp_path: Path) -> None:
    """decomposePar (simple, 2 pieces across x), mpirun -np 2 -parallel, reconstructPar:
    at 0.05 s, alpha and U in the grains within 1e-5 of the serial run (measured 1.5e-7
    in the grains, 2.3e-5 in the air), and the mean Q within Q_DRIFT."""
    parallel = _prepare(tmp_path, "parallel")
    set_entry(parallel, "system/decomposeParDict", "numberOfSubdomains", "2")
    set_entry(parallel, "system/decomposeParDict", "coeffs/n", "(2 1 1)")
    run(["decomposePar"], cwd=parallel)
    run(["mpirun", "-np", "2", "granularInterFoam", "-parallel"], cwd=parallel)
    run(["reconstructPar"], cwd=parallel)
    assert (parallel / "processor1").is_dir()
    grains = foamio.read_internal_field(serial_run / "0.05" / "alpha.grains") >= 0.5
    for field, where in (("U", grains), ("alpha.grains", None)):
        a = foamio.read_internal_field(serial_run / "0.05" / field)
        b = foamio.read_internal_field(parallel / "0.05" / field)
        assert _relative(a, b, where) < 1e-5, (field, _relative(a, b, where))
    q_serial = silo.evaluate(silo.read_run(serial_run)).Q
    q_parallel = silo.evaluate(silo.read_run(parallel)).Q
    assert abs(q_parallel / q_serial - 1) < Q_DRIFT, (q_serial, q_parallel)


@pytest.mark.needs_build
def test_silo_full_width_mesh(tutorial) -> None:
    """domain full meshes both halves: twice the cells, no symmetry plane, the orifice
    D wide about x = 0."""
    half = tutorial("silo", **SMALL)
    half = half.rename(half.parent / "half")
    full = tutorial("silo", **SMALL, domain="full")

    def cells(case: Path) -> int:
        return int(re.search(r"nCells:\s*(\d+)", (case / "log.blockMesh").read_text()).group(1))

    assert cells(full) == 2 * cells(half)
    boundary = (full / "constant" / "polyMesh" / "boundary").read_text()
    assert "axis" not in boundary and "orifice" in boundary
    assert re.search(r"orifice\s*\{[^}]*nFaces\s+12;", boundary), boundary


@pytest.mark.parametrize("entry, value, keyword", [
    ("D", "0.1", "'D'"),               # as wide as the silo
    ("D", "0.003", "'dx'"),            # 3 cells across the orifice
    ("H", "-0.1", "'H'"),
    ("headrom", "0.01", "'headrom'"),   # unknown: did you mean 'headroom'?
])
@pytest.mark.needs_build
def test_bad_silo_settings_stop_before_meshing(tmp_path: Path, entry: str, value: str,
                                               keyword: str) -> None:
    """./Allrun stops on the schema's check naming the keyword and caseSettings, before
    blockMesh writes a mesh."""
    case = tmp_path / "silo"
    shutil.copytree(TUTORIALS / "silo", case, ignore=RUN_OUTPUTS)
    settings = case / "system" / "caseSettings"
    if entry == "headrom":
        settings.write_text(settings.read_text() + f"\n{entry} {value};\n")
    else:
        set_entry(case, "system/caseSettings", entry, value)
    proc = run(["./Allrun"], cwd=case, check=False)
    output = proc.stdout + proc.stderr
    assert proc.returncode != 0, output
    assert keyword in output and "caseSettings" in output, output
    if entry == "headrom":
        assert "did you mean 'headroom'" in output, output
    assert not (case / "constant" / "polyMesh").exists()
    assert not (case / "log.blockMesh").exists()


def test_beverloo_fit_recovers_known_law() -> None:
    """Exact rates of C = 1.45, k = 1.7 over D = 12-30 d give C and k back to 1e-6, with
    vanishing errors; rates with 1 % noise (seeded) give them within 3 standard errors,
    and errors of the size the noise implies."""
    d, rho, g = 0.001, 1500.0, 9.81
    D = np.array([12, 15, 18, 21, 24, 30], dtype=float) * d
    law = BeverlooFit(1.45, 1.7, 0.0, 0.0)
    exact = fit_beverloo(D, law.Q(D, d, rho, g), d=d, rho=rho, g=g)
    assert abs(exact.C - 1.45) < 1e-6 and abs(exact.k - 1.7) < 1e-6, exact
    assert exact.C_error < 1e-6 and exact.k_error < 1e-4, exact
    rng = np.random.default_rng(13)
    noisy = law.Q(D, d, rho, g) * (1 + 0.01 * rng.standard_normal(D.size))
    fit = fit_beverloo(D, noisy, d=d, rho=rho, g=g)
    assert abs(fit.C - 1.45) < 3 * fit.C_error and abs(fit.k - 1.7) < 3 * fit.k_error, fit
    assert 0.005 < fit.C_error < 0.2 and 0.05 < fit.k_error < 2, fit


def test_beverloo_fit_needs_three_orifices() -> None:
    with pytest.raises(ValueError, match="at least 3 orifices"):
        fit_beverloo(np.array([0.01, 0.02]), np.array([1.0, 3.0]), d=0.001, rho=1500.0, g=9.81)


def test_beverloo_normalised_rate_tends_to_C() -> None:
    """Q/(rho sqrt(g) D^1.5) = C (1 - k d/D)^1.5: below C for k > 0, C for large D."""
    d, rho, g = 0.001, 1500.0, 9.81
    law = BeverlooFit(1.4, 2.0, 0.0, 0.0)
    D = np.array([0.012, 1.0])
    normalised = law.Q(D, d, rho, g) / (rho * math.sqrt(g) * D ** 1.5)
    assert normalised[0] == pytest.approx(1.4 * (1 - 2 / 12) ** 1.5)
    assert normalised[1] == pytest.approx(1.4, rel=5e-3)
