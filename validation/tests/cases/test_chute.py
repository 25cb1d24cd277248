"""The Holyoake & McElwaine 38° chute, coarse and short (gmsh mesh, Coulomb walls, inflow).

Mesh 40 × 8 × (6 + 4) over the tutorial's 3 m × 0.2 m chute, 4 s of which the last
second is time-averaged.
"""

from __future__ import annotations

import math
import re

import numpy as np

from conftest import COARSE_CHUTE_MESH, run
from granular_validation.cases import chute
from granular_validation.core import foamio


def test_coarse_chute_balances_mass_and_momentum(tutorial) -> None:
    """At steady state the outflow carries the inflow's q = 17.8 kg/s (within 2 %), and
    the effective friction from the wall stresses matches the momentum balance
    tanθ − Du/Dt/(g cosθ) along the chute's interior (within 0.03).

    Measured (40 × 8 × 10, averaged over 3–4 s, 10 s wall): outflow −0.52 %, max
    |μ_stress − μ_momentum| 0.016 (mean 0.004), the tutorial's 100 × 16 × 16 mesh 0.011;
    granular volume balance over the run −2e-9; α in [−4e-18, 1 + 1.2e-7] (1.003 in the
    first steps before the outlet's initial value was the inflow velocity; 1 + 1.7e-5 with
    the four pressure correctors' longer steps and the pressure to 1e-10 instead of 1e-12).
    """
    case = tutorial("holyoakeChute38", **COARSE_CHUTE_MESH, endTime=4,
                    averageStart=3, writeInterval=4)
    log = run(["granularInterFoam"], cwd=case).stdout
    result, tables = chute.evaluate(case)
    along = tables["along"]
    alpha_min, alpha_max = foamio.alpha_extremes(log)
    assert -1e-5 < alpha_min and alpha_max < 1 + 1e-5, (alpha_min, alpha_max)
    assert result.averaged and result.window[0] == 3, result
    assert abs(result.mass_in / 17.8 - 1) < 1e-6, result           # the inlet carries q
    assert abs(result.flux_imbalance) < 0.02, result               # steady: out = in
    assert abs(result.volume_balance) < 1e-7, result               # grains conserved
    assert result.mu_max_difference < 0.03, result
    interior = along["interior"].to_numpy()
    mu_stress = along["mu_stress"].to_numpy()[interior]
    # tan 38° = 0.781 > mu2 = 0.68: base and walls together stay below tanθ, so the
    # flow accelerates all along the chute, and thins (q is constant)
    assert np.all((mu_stress > 0.54) & (mu_stress < math.tan(math.radians(38)))), mu_stress
    u = along["u_surface_centre"].to_numpy()
    h = along["depth_centre"].to_numpy()
    assert u[-1] > 1.3 * u[0] and h[-1] < 0.85 * h[0], (u, h)
    # the walls hold part of the weight: mu_walls ~ muW h/W
    mu_walls = along["mu_walls"].to_numpy()[interior]
    expected = 0.35 * h[interior] / 0.2
    assert np.all(np.abs(mu_walls / expected - 1) < 0.5), (mu_walls, expected)
    # mirror symmetry across the width
    across = tables["across"].to_numpy()[:, 1:]
    assert np.max(np.abs(across - across[::-1])) < 0.02 * across.max(), across


def test_chute_regime_classification() -> None:
    """The study's regimes: balanced mean flow and steady surface, balanced mean flow
    with a surface still speeding up, accelerating, decelerating."""
    from granular_validation.studies.chute_study import regime

    assert regime(0.01, 0.01) == "steady"
    assert regime(-0.015, 0.05) == "developing"
    assert regime(0.1, 0.15) == "accelerating"
    assert regime(-0.05, -0.1) == "decelerating"


def test_chute_evaluation_refuses_an_unrun_case(tmp_path) -> None:
    """No time written after 0: a clear error naming the case, not an empty plot."""
    import pytest

    from conftest import TUTORIALS, copy_case
    from granular_validation.core.foamio import FoamOutputError

    case = copy_case(TUTORIALS / "holyoakeChute38", tmp_path / "chute")
    with pytest.raises(FoamOutputError, match="has the case run"):
        chute.evaluate(case)


def test_chute_restart_continues_run_and_averages(tutorial) -> None:
    """Stopped at 1 s and restarted to 2 s (startFrom latestTime) on 2 ranks, with the
    time averages running since 0.5 s: U, p_rgh and the averages UMean,
    alpha.grainsMean and wallShearStressMean are those of an uninterrupted 2-rank run,
    bit for bit (the fields written in binary and read back with 17 digits; ascii with 12 digits perturbs them at
    1e-12, which the roll waves amplify to a different wave pattern within a second)."""
    from conftest import set_entry

    settings = dict(**COARSE_CHUTE_MESH, endTime=2, averageStart=0.5, writeInterval=1)
    full = tutorial("holyoakeChute38", **settings)
    full = full.rename(full.parent / "uninterrupted")
    parts = tutorial("holyoakeChute38", **{**settings, "endTime": 1})

    def write_format(case, fmt: str) -> None:
        # Edited as text: foamDictionary -set would freeze the caseSettings macros
        path = case / "system" / "controlDict"
        text = path.read_text()
        text = re.sub(r"^writeFormat\s+\w+;", f"writeFormat     {fmt};", text, flags=re.M)
        text = re.sub(r"^writePrecision\s+\d+;", "writePrecision  17;", text, flags=re.M)
        path.write_text(text)

    for case in (full, parts):
        write_format(case, "binary")
        run(["decomposePar"], cwd=case)
        run(["mpirun", "-np", "2", "granularInterFoam", "-parallel"], cwd=case)
    set_entry(parts, "system/caseSettings", "endTime", "2")
    second = run(["mpirun", "-np", "2", "granularInterFoam", "-parallel"], cwd=parts)
    first_step = re.search(r"^Time = (\S+)$", second.stdout, re.MULTILINE)
    assert first_step and 1.0 < float(first_step.group(1)) < 1.01, second.stdout[-2000:]
    for case in (full, parts):
        write_format(case, "ascii")
        run(["reconstructPar", "-latestTime"], cwd=case)
    for field in ("U", "p_rgh", "UMean", "alpha.grainsMean"):
        a = foamio.read_internal_field(full / "2" / field)
        b = foamio.read_internal_field(parts / "2" / field)
        assert np.array_equal(a, b), (field, np.max(np.abs(a - b)))
    a = foamio.read_patch_field(full / "2" / "wallShearStressMean", "base")
    b = foamio.read_patch_field(parts / "2" / "wallShearStressMean", "base")
    assert np.array_equal(a, b), np.max(np.abs(a - b))
