"""The rheology library against closed forms (applications/test/granularRheology)."""

from __future__ import annotations

from pathlib import Path

import pytest

from conftest import TEST_CASES, copy_case, run, set_entry, run_test_application

pytestmark = pytest.mark.needs_build

# Each check of Test-granularRheology compares with a closed form to 1e-10
# relative (or the stated tolerance of the Barker-Gray constants), among them
# the bounded inertial number of a vanishing pressure floor (pMin 0, as
# OpenFOAM reads pMin 1e-300) for both friction laws
N_CHECKS = 67


@pytest.mark.parametrize("regularisation", ["cap", "ChauchatMedale"])
def test_closed_forms(tmp_path: Path, regularisation: str) -> None:
    case = copy_case(TEST_CASES / "rheologyTest", tmp_path / "rheologyTest")
    run(["blockMesh"], cwd=case)
    set_entry(case, "constant/rheologyTest", "rheology.regularisation", regularisation)
    passed = run_test_application(case)
    assert len(passed) == N_CHECKS
