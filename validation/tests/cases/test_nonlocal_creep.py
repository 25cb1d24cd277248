"""Nonlocal granular fluidity below yield (issue 14, items 5 and 6): the creep length of a
layer at uniform mu < mus, and the Airy tail of the heap flow.

Both runs are coarse, 1D and take a few seconds: the full studies (five frictions, four
meshes each, the SSH mesh from dx = 2 d to d/4) are ``scripts/creep-study``
(granular_validation.studies.creep), whose numbers the tolerances below come from.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from conftest import TEST_CASES, copy_case, run, set_entry
from granular_validation.cases import ssh
from granular_validation.core.caseinfo import read_case_settings
from granular_validation.physics import ngf
from granular_validation.studies import creep

pytestmark = pytest.mark.needs_build


def test_creep_length_is_the_cooperative_length(tmp_path: Path) -> None:
    """Planar shear at mu = tau/P ~ mus - 0.05 (next to no gravity: uniform stress), g held
    at the moving top wall, g = 0 at the base: the steady fluidity is gw sinh(z/xi)/
    sinh(h/xi) with xi = A d/sqrt(mus - mu) within 3 % (issue 14). Coarse mesh, dz = d
    (nz = 20, 2 s): the 3-point Laplacian lengthens the decay to dz/(2 asinh(dz/(2 xi))),
    +0.86 % here (measured +0.855 %; dz = d/8 gives +0.012 %), so the fit is also checked
    against that discrete length, to 1e-3 (measured 1.4e-5)."""
    case = copy_case(TEST_CASES / "planarShearCreep", tmp_path / "planarShearCreep")
    for key, value in creep.creep_settings(0.05, 20).items():
        set_entry(case, "system/caseSettings", key, value)
    run(["blockMesh"], cwd=case)
    run(["granularInterFoam"], cwd=case)
    fit = creep.fit_creep(case)
    # Steady: the stress is the same at both walls and xi no longer moves
    assert fit.mu_imbalance < 1e-6, fit
    assert abs(fit.change_last_write) < 1e-5, fit
    # Below yield, by about the amount asked for (mu is measured, not imposed)
    assert 0.04 < fit.underload < 0.06, fit
    # The cell friction muI is the wall stress over P
    assert fit.mu_cells == pytest.approx(fit.mu, rel=1e-4), fit
    assert abs(fit.error) < creep.CREEP_TOLERANCE, fit
    assert fit.xi_over_d == pytest.approx(fit.xi_discrete_over_d, rel=1e-3), fit
    assert fit.n_fit >= 10 and fit.rms_ln_g < 1e-3, fit


def test_heap_flow_tail_is_airy(tutorial) -> None:
    """SSH with rheology nonlocalFluidity, coarse (nz = 40, dx = d, 15 s simulated, about
    3 s; at dx = 2 d the window holds 3 cells, too few for the 3-parameter fit): below hc
    the velocity does not stop but the fluidity decays as an Airy function of length
    l = (A^2 d^2 W/muW)^(1/3) = 3.92 d. Within 10 % of l (issue 14) for both fits: origin
    where the measured mu crosses mus (measured -0.39 %; -0.44 % at dx = d/4) and origin
    free (+2.6 %; +2.0 % at d/4: the g^2 term near hc shifts it). The measured mu(y) is
    tan(theta) - muW y/W in the fit window (slope within 1 %, measured 0.05 %)."""
    case = tutorial("SSH", rheology="nonlocalFluidity", nz=40, nzAir=8, endTime=15,
                    writeInterval=5)
    run(["granularInterFoam"], cwd=case)
    fit = ssh.fit_tail(case)
    s = read_case_settings(case)
    d = float(s["d"])
    assert fit.l_formula_over_d * d == pytest.approx(ngf.ngf_airy_length(
        A=float(s["A"]), d=d, W=float(s["W"]), mu_w=float(s["muW"])))
    assert abs(fit.change_last_write) < 1e-4, fit
    assert fit.n_fit >= 6, fit
    assert abs(fit.mu_slope_ratio - 1.0) < 0.01, fit
    assert abs(fit.y0_over_d / fit.hc_over_d - 1.0) < 0.01, fit
    assert abs(fit.error) < ssh.TAIL_TOLERANCE, fit
    assert abs(fit.error_free) < ssh.TAIL_TOLERANCE, fit
    # Tighter, from the measurements: the fit with the measured origin is within 1 %
    assert abs(fit.error) < 0.01, fit
    # The tail: u below hc + 2 l is far above the local model's cap creep there
    prof = ssh.heap_profile(case)
    deep = prof["y"].to_numpy() > (fit.hc_over_d + 2.0 * fit.l_formula_over_d) * d
    assert prof["u"].to_numpy()[deep].max() > 1e-4


def test_fit_helpers_recover_exact_profiles() -> None:
    """The fits return the length of exact sinh and Airy profiles (no solver)."""
    z = np.linspace(0.5, 19.5, 20)
    _, xi, rms = creep.fit_sinh(z, 0.1 * np.sinh(z / 2.3) / math.sinh(20.0 / 2.3), 2.0)
    assert xi == pytest.approx(2.3, rel=1e-8) and rms < 1e-10
    y = np.linspace(26.0, 32.0, 13)
    tail = ssh.airy_tail(y, 22.1, 3.9, 40.0)
    assert np.all(tail > 0)
    assert ssh.airy_tail(np.array([40.0]), 22.1, 3.9, 40.0)[0] == pytest.approx(0.0, abs=1e-15)
    assert creep.mesh_changes([1.02, 1.0, 1.0]).tolist() == pytest.approx([0.02, 0.0, 0.0])
    s = read_case_settings(TEST_CASES / "planarShearCreep")
    mu = float(s["mus"]) - 0.05
    s = {**s, "Uw": creep.creep_wall_velocity(mu, s)}
    assert creep.creep_friction(s) == pytest.approx(mu, rel=1e-10)
