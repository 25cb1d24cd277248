"""Confined heap flow (SSH), quasi-2D: flowing depth and profile against the local-μ(I) solution."""

from __future__ import annotations

import math

import numpy as np
import pytest

from conftest import run
from granular_validation.cases import ssh
from granular_validation.core import foamio
from granular_validation.physics import friction, heap


def test_quasi2d_heap(tutorial) -> None:
    """Steady heap flow of the tutorial's defaults (θ 25°, W 100 d, H 40 d, nz 40): hc
    within 1 % of W (tanθ − μs)/μw, u(y) within 0.5 % (relative L2).

    Measured: hc +0.11 %, L2(u) 6.5e-4; the static zone below hc moves at the
    regularisation's creep only (7.4e-6 m/s, 5e-5 of the surface velocity). Other widths
    and angles: scripts/ssh-flowing-depth-study (8 of 9 settings within 1.1 %).
    """
    case = tutorial("SSH")
    run(["granularInterFoam"], cwd=case)
    result, _ = ssh.evaluate(case)
    assert result.steady, result
    assert abs(result.hc_error) < 1e-2, result
    assert result.u_l2 < 5e-3, result
    assert result.static_zone_max_u < 1e-4 * result.u_surface, result


def _law() -> friction.JopLaw:
    return friction.JopLaw(math.tan(math.radians(20.9)), math.tan(math.radians(32.76)), 0.279)


@pytest.mark.parametrize("n", [40, 80])
def test_flowing_depth_estimator_on_exact_profile(n: int) -> None:
    """On the semi-analytic profile sampled at cell centres the estimator is within 0.3 %."""
    law, theta, W = _law(), math.radians(25), 0.05
    hc = heap.ssh_flowing_depth(W, theta, law.mu_static, law.mu_static)
    H = 0.02
    y = H - (np.arange(n) + 0.5) * H / n
    u = np.asarray(heap.ssh_velocity_profile(
        y, W=W, theta=theta, muw=law.mu_static, law=law, d=5e-4, rho_s=2450, phi=0.6, g=9.81,
        rho_ambient=1.0))
    assert abs(ssh.flowing_depth(y, u) / hc - 1) < 3e-3


def test_flowing_depth_estimator_rejects_unresolved_profiles() -> None:
    y = np.linspace(0, 0.01, 5)
    with pytest.raises(ValueError, match="not resolved"):
        ssh.flowing_depth(y, np.array([1.0, 0.5, 0.2, 0.0, 0.0]))
    with pytest.raises(ValueError, match="NaN"):
        ssh.flowing_depth(y, np.array([1.0, np.nan, 0.2, 0.0, 0.0]))
    with pytest.raises(ValueError, match="no flowing layer"):
        ssh.flowing_depth(y, np.zeros(5))


def test_3d_cross_section_between_coulomb_walls(tutorial) -> None:
    """The 3D heap (SSH3D, ny = 10, 15 s): mirror-symmetric across the width, no
    cross-flow in the grains, a flat surface, and a static zone below a flowing layer.

    Measured (ny 10, 30 s): hc 11.38 mm at the centre, 10.95 mm width-averaged (twice the
    quasi-2D formula's 5.53 mm, see the tutorial's README); cross-flows below 1e-10 m/s;
    the flow is steady from about 10 s.
    """
    case = tutorial("SSH3D", ny=10, endTime=15, writeInterval=15)
    run(["granularInterFoam"], cwd=case)
    result, tables = ssh.evaluate_3d(case)
    u = tables["width"]["u_surface"].to_numpy()
    assert np.max(np.abs(u - u[::-1])) < 1e-6 * u.max(), u
    assert result.hc_formula < result.hc_mean < result.hc_centre < 0.02, result
    assert abs(result.hc_centre / 0.01138 - 1) < 0.05, result
    U = foamio.read_internal_field(case / "15" / "U")
    alpha = foamio.read_internal_field(case / "15" / "alpha.grains")
    grains = alpha > 0.5
    assert np.abs(U[grains, 1:]).max() < 1e-6, np.abs(U[grains, 1:]).max()
    assert grains.sum() == 10 * 40   # the surface stays on the face between the blocks
