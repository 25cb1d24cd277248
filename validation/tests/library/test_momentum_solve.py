"""The momentum predictor's stopping criterion (momentumResidual, constant/granularProperties).

``momentumResidual velocity`` scales every row of the momentum matrix by its diagonal before
the linear solve, so that the solver's normalised residual is a velocity correction of
every cell alike (interFoam's ``equation`` residual is dominated by the dense, viscous
grains). The solution is the same; only where the solver stops changes. The suite's
column collapse (a = 1) runs to t* = 0.3 with each criterion.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from conftest import TUTORIALS, run, set_entry
from granular_validation.cases import collapse
from granular_validation.core import foamio
from granular_validation.core.run import prepare

SETTINGS = {**collapse.SMALL_SETTINGS, "endTime": "0.3", "writeInterval": "0.3"}


def _run(root: Path, residual: str, tolerance: str) -> tuple[np.ndarray, float]:
    """Velocity at the end and U iterations per step of one run."""
    case = prepare(TUTORIALS / "columnCollapse", root / f"{residual}-{tolerance}",
                   SETTINGS)
    properties = case / "constant" / "granularProperties"
    text = re.sub(r"^momentumResidual\s+\w+;\s*$", "", properties.read_text(), flags=re.M)
    properties.write_text(text + f"\nmomentumResidual {residual};\n")
    # One outer corrector: the momentum predictor uses UFinal, which takes precedence
    # over the tutorial's "U.*"
    set_entry(case, "system/fvSolution", "solvers.UFinal",
              f"{{ solver PBiCGStab; preconditioner DILU; tolerance {tolerance}; relTol 0; }}")
    log = run(["granularInterFoam"], cwd=case).stdout
    iterations = sum(int(n) for n in re.findall(r"Solving for U[xyz], .*No Iterations (\d+)", log))
    steps = len(re.findall(r"^Time = ", log, re.M))
    velocity = foamio.read_internal_field(case / foamio.latest_time(case) / "U")
    return velocity, iterations / steps


@pytest.fixture(scope="module")
def runs(tmp_path_factory: pytest.TempPathFactory) -> dict[tuple[str, str], tuple[np.ndarray, float]]:
    root = tmp_path_factory.mktemp("momentumResidual")
    return {(r, t): _run(root, r, t)
            for r, t in (("equation", "1e-12"), ("velocity", "1e-12"), ("velocity", "1e-6"),
                         ("equation", "1e-6"))}


@pytest.mark.needs_build
def test_velocity_residual_converges_to_the_same_solution(runs) -> None:
    """Both criteria at 1e-12: the same velocity field to 1e-10 m/s (measured 7e-12)."""
    np.testing.assert_allclose(runs["velocity", "1e-12"][0], runs["equation", "1e-12"][0],
                               rtol=0, atol=1e-10)


@pytest.mark.needs_build
def test_velocity_tolerance_is_a_velocity_error(runs) -> None:
    """At the tutorials' 1e-6 the velocity criterion stops within 1e-4 m/s of the converged
    field everywhere (measured 1.4e-5, the air's velocities reaching 0.5 m/s), in under
    half the iterations of the converged solve, and at another iterate than the equation
    criterion at the same tolerance: the rows are scaled."""
    converged = runs["equation", "1e-12"][0]
    loose, loose_iterations = runs["velocity", "1e-6"]
    assert np.abs(loose - converged).max() < 1e-4
    assert loose_iterations < 0.5 * runs["equation", "1e-12"][1]
    assert np.abs(loose - runs["equation", "1e-6"][0]).max() > 1e-7
