"""Coarse inclined plane: the steady profile against the Bagnold solution."""

from __future__ import annotations

import pytest

from conftest import run
from granular_validation import inclined_plane


@pytest.mark.parametrize("theta", [25])
def test_bagnold_profile_coarse(tutorial, theta: float) -> None:
    """nz = 16, 6 s from rest: relative L2 error of u(z) below 1%, p(z) below 1e-4."""
    case = tutorial("inclinedPlane", theta=theta, nz=16, nzAir=4, endTime=6, writeInterval=6)
    run(["granularInterFoam"], cwd=case)
    result, _ = inclined_plane.evaluate(case)
    assert result.u_l2 < 1e-2, result
    assert result.p_l2 < 1e-4, result
