"""The tensor measures of a stress against a strain rate (granular_validation.core.tensors):
closed forms in simple shear, invariance under rotations, an isotropic load, a known
misalignment, and the normal-stress differences in the shear frame."""

from __future__ import annotations

import math

import numpy as np
import pytest

from granular_validation.core import tensors

P, TAU, GD, D_GRAIN, RHO = 300.0, 120.0, 40.0, 1e-3, 2500.0


def simple_shear(p: float = P, tau: float = TAU, gd: float = GD,
                 n1: float = 0.0, n2: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """sigma (tension positive) and D of the shear u_x(z): flow x, gradient z, vorticity y;
    N1 = s_xx - s_zz and N2 = s_zz - s_yy set through the diagonal (its trace -3p)."""
    # diagonal (xx, yy, zz) with xx - zz = n1, zz - yy = n2 and mean -p
    zz = -p + (n2 - n1) / 3.0
    xx, yy = zz + n1, zz - n2
    sigma = np.array([[xx, 0, tau], [0, yy, 0], [tau, 0, zz]])
    D = np.array([[0, 0, gd / 2], [0, 0, 0], [gd / 2, 0, 0]])
    return sigma, D


def random_rotation(seed: int) -> np.ndarray:
    q, r = np.linalg.qr(np.random.default_rng(seed).normal(size=(3, 3)))
    q = q * np.sign(np.diag(r))
    return q if np.linalg.det(q) > 0 else -q


def test_simple_shear_gives_tau_over_p_and_no_misalignment():
    sigma, D = simple_shear()
    assert tensors.pressure(sigma) == pytest.approx(P, rel=1e-14)
    assert tensors.shear_rate(D) == pytest.approx(GD, rel=1e-14)
    assert tensors.mu_projected(sigma, D) == pytest.approx(TAU / P, rel=1e-14)
    assert tensors.mu_magnitude(sigma) == pytest.approx(TAU / P, rel=1e-14)
    assert tensors.misalignment(sigma, D) == pytest.approx(0.0, abs=1e-7)
    assert tensors.inertial_number(sigma, D, D_GRAIN, RHO) == pytest.approx(
        GD * D_GRAIN / math.sqrt(P / RHO), rel=1e-14)


@pytest.mark.parametrize("seed", [1, 2, 3, 4])
def test_a_rotated_stress_and_strain_rate_give_the_same_measures(seed):
    R = random_rotation(seed)
    sigma, D = simple_shear(n1=-25.0, n2=10.0)
    # a stress not aligned with D: add a deviatoric part along another direction
    sigma = sigma + np.array([[0, 15.0, 0], [15.0, 0, -8.0], [0, -8.0, 0]])
    before = [f(sigma, D) for f in (tensors.mu_projected, tensors.misalignment)]
    before += [tensors.mu_magnitude(sigma), tensors.pressure(sigma), tensors.shear_rate(D)]
    sr, Dr = tensors.rotate(sigma, R), tensors.rotate(D, R)
    assert not np.allclose(sr, sigma)
    after = [f(sr, Dr) for f in (tensors.mu_projected, tensors.misalignment)]
    after += [tensors.mu_magnitude(sr), tensors.pressure(sr), tensors.shear_rate(Dr)]
    np.testing.assert_allclose(after, before, rtol=1e-12, atol=1e-12)
    assert before[1] > 0.05


def test_an_isotropic_load_has_no_deviator():
    sigma = -P * np.eye(3)
    _, D = simple_shear()
    np.testing.assert_allclose(tensors.deviator(sigma), 0.0, atol=1e-12)
    assert tensors.mu_magnitude(sigma) == pytest.approx(0.0, abs=1e-15)
    assert tensors.mu_projected(sigma, D) == pytest.approx(0.0, abs=1e-15)


@pytest.mark.parametrize("alpha_deg", [0.0, 10.0, 35.0, 90.0, 150.0])
def test_a_deviator_turned_by_alpha_is_misaligned_by_alpha(alpha_deg):
    """s = mu p sqrt(2) (cos a A + sin a B), A the unit deviator along D', B a unit deviator
    orthogonal to it: the angle is a, mu_magnitude = mu and mu_projected = mu cos a."""
    mu, a = 0.4, math.radians(alpha_deg)
    _, D = simple_shear()
    A = tensors.deviator(D)
    A = A / math.sqrt(tensors.double_dot(A, A))
    B = np.array([[1.0, 0, 0], [0, -1.0, 0], [0, 0, 0]]) / math.sqrt(2)
    assert tensors.double_dot(A, B) == pytest.approx(0.0, abs=1e-15)
    sigma = -P * np.eye(3) + mu * P * math.sqrt(2) * (math.cos(a) * A + math.sin(a) * B)
    assert math.degrees(tensors.misalignment(sigma, D)) == pytest.approx(alpha_deg, abs=1e-6)
    assert tensors.mu_magnitude(sigma) == pytest.approx(mu, rel=1e-12)
    assert tensors.mu_projected(sigma, D) == pytest.approx(mu * math.cos(a), abs=1e-12)


@pytest.mark.parametrize("beta_deg", [0.0, 30.0, 90.0, 135.0])
def test_normal_stress_differences_in_the_frame_of_a_gradient_across_the_section(beta_deg):
    """A stress with known N1, N2 in the shear frame of a flow u(y, z) e_x whose gradient
    makes beta with e_z, written in the lab frame, gives them back."""
    b = math.radians(beta_deg)
    gy, gz = math.sin(b), math.cos(b)
    n1, n2 = -30.0, 12.0
    local = np.array([[-P + (2 * n1 + n2) / 3, TAU, 0.0],
                      [TAU, -P + (n2 - n1) / 3, 0.0],
                      [0.0, 0.0, -P - (n1 + 2 * n2) / 3]])
    assert local[0, 0] - local[1, 1] == pytest.approx(n1)
    assert local[1, 1] - local[2, 2] == pytest.approx(n2)
    R = tensors.shear_frame(np.array(gy), np.array(gz))
    lab = R.T @ local @ R
    got1, got2 = tensors.normal_stress_differences(lab, np.array(gy), np.array(gz))
    assert float(got1) == pytest.approx(n1, rel=1e-12)
    assert float(got2) == pytest.approx(n2, rel=1e-12)
    # the shear frame is a rotation whose second axis is the gradient
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-14)
    np.testing.assert_allclose(R[1], [0.0, gy, gz], atol=1e-14)


def test_a_bad_shape_is_refused():
    with pytest.raises(ValueError, match=r"\(\.\.\., 3, 3\)"):
        tensors.pressure(np.zeros((3, 2)))
