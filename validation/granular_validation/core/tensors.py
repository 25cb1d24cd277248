"""The tensor measures of a stress against a strain rate: how far a measured stress is from
the tensorial mu(I) of Jop, Forterre & Pouliquen (Nature 441, 727, 2006),
``s = 2 mu(I) p D'/gamma_dot`` (their ``tau_ij = mu(I) P gammaDot_ij/|gammaDot|`` with
``gammaDot_ij = 2 D_ij``, incompressible).

Conventions (the same as :mod:`granular_validation.dem.coarse_graining`): ``sigma`` is the
Cauchy stress, tension positive, so a packing under load has ``p = -tr(sigma)/3 > 0``;
``s = sigma + p 1`` its deviator; ``D`` the strain-rate tensor, ``D'`` its deviator and
``gamma_dot = sqrt(2 D':D')`` the shear rate (``gamma_dot = du/dz`` in simple shear
``u_x(z)``), so that ``I = gamma_dot d / sqrt(p/rho_s)``.

Measures, every one invariant under a rotation of both tensors:

* ``mu_projected = tr(s D') / (p |D'|)`` with ``|D'| = gamma_dot``, that is
  ``s:D' / (p gamma_dot)``: the stress projected on the strain rate, ``s_xz / p`` in
  simple shear (Holyoake & McElwaine, JFM 710, 35, 2012, measured the chute's mu so);
* ``mu_magnitude = sqrt(s:s / 2) / p``, the friction the stress carries whatever its
  direction (``= mu`` when ``s`` is aligned with ``D'``);
* ``misalignment``: the angle between ``s`` and ``D'`` as vectors of the 5-dimensional
  space of deviators, ``arccos(s:D' / (||s|| ||D'||))``, so that
  ``mu_projected = mu_magnitude cos(misalignment)``; the deviator's diagonal in the
  shear frame (the normal-stress differences) is orthogonal to ``D'`` and counts in it;
* ``shear_direction_angle``: in a flow ``u(y, z) e_x``, the angle between the shear
  traction ``(sigma_xy, sigma_xz)`` and the gradient ``(du/dy, du/dz)`` alone;
* the normal-stress differences in the shear frame of a unidirectional flow ``u e_x`` with
  ``u = u(y, z)``: ``e_1 = e_x`` (flow), ``e_2 = grad u / |grad u|`` (gradient), ``e_3 =
  e_1 x e_2`` (vorticity); ``N1 = sigma_11 - sigma_22``, ``N2 = sigma_22 - sigma_33``.

Arrays: tensors are ``(..., 3, 3)``; results have the leading shape.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]


def _tensor(a: npt.ArrayLike, name: str) -> FloatArray:
    t = np.asarray(a, dtype=float)
    if t.shape[-2:] != (3, 3):
        raise ValueError(f"{name}: expected (..., 3, 3) tensors, got shape {t.shape}")
    return t


def pressure(sigma: npt.ArrayLike) -> FloatArray:
    """``p = -tr(sigma)/3`` (compression positive)."""
    s = _tensor(sigma, "sigma")
    return -np.trace(s, axis1=-2, axis2=-1) / 3.0


def deviator(tensor: npt.ArrayLike) -> FloatArray:
    """``A - tr(A)/3 1``."""
    t = _tensor(tensor, "tensor")
    tr = np.trace(t, axis1=-2, axis2=-1)
    return t - tr[..., None, None] / 3.0 * np.eye(3)


def symmetric(tensor: npt.ArrayLike) -> FloatArray:
    """``(A + A^T)/2``."""
    t = _tensor(tensor, "tensor")
    return 0.5 * (t + np.swapaxes(t, -1, -2))


def double_dot(a: npt.ArrayLike, b: npt.ArrayLike) -> FloatArray:
    """``A:B = A_ij B_ij``."""
    return np.einsum("...ij,...ij->...", _tensor(a, "a"), _tensor(b, "b"))


def strain_rate(velocity_gradient: npt.ArrayLike) -> FloatArray:
    """``D = (L + L^T)/2`` of the velocity gradient ``L_ij = du_i/dx_j``."""
    return symmetric(velocity_gradient)


def shear_rate(D: npt.ArrayLike) -> FloatArray:
    """``gamma_dot = sqrt(2 D':D')``."""
    Dd = deviator(D)
    return np.sqrt(2.0 * double_dot(Dd, Dd))


def mu_projected(sigma: npt.ArrayLike, D: npt.ArrayLike) -> FloatArray:
    """``s:D' / (p gamma_dot)``: the friction the stress carries along the strain rate
    (``s_xz/p`` in simple shear)."""
    s, Dd = deviator(sigma), deviator(D)
    with np.errstate(invalid="ignore", divide="ignore"):
        return double_dot(s, Dd) / (pressure(sigma) * shear_rate(D))


def mu_magnitude(sigma: npt.ArrayLike) -> FloatArray:
    """``sqrt(s:s/2)/p``: the deviator's size over the pressure."""
    s = deviator(sigma)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.sqrt(0.5 * double_dot(s, s)) / pressure(sigma)


def misalignment(sigma: npt.ArrayLike, D: npt.ArrayLike) -> FloatArray:
    """The angle [rad] between the stress deviator and ``D'``, in [0, pi]."""
    s, Dd = deviator(sigma), deviator(D)
    with np.errstate(invalid="ignore", divide="ignore"):
        c = double_dot(s, Dd) / np.sqrt(double_dot(s, s) * double_dot(Dd, Dd))
    return np.arccos(np.clip(c, -1.0, 1.0))


def inertial_number(sigma: npt.ArrayLike, D: npt.ArrayLike, d: float, rho_s: float
                    ) -> FloatArray:
    """``I = gamma_dot d / sqrt(p / rho_s)`` (NaN where ``p <= 0``)."""
    p = pressure(sigma)
    with np.errstate(invalid="ignore", divide="ignore"):
        return shear_rate(D) * d / np.sqrt(np.where(p > 0, p, np.nan) / rho_s)


def shear_frame(gradient_y: npt.ArrayLike, gradient_z: npt.ArrayLike) -> FloatArray:
    """The rotation ``R`` (rows ``e_1, e_2, e_3``) of the shear frame of a flow ``u(y, z)
    e_x``: flow, gradient ``(0, du/dy, du/dz)/|.|`` and vorticity directions."""
    gy, gz = np.asarray(gradient_y, dtype=float), np.asarray(gradient_z, dtype=float)
    norm = np.hypot(gy, gz)
    with np.errstate(invalid="ignore", divide="ignore"):
        ny, nz = gy / norm, gz / norm
    R = np.zeros(gy.shape + (3, 3))
    R[..., 0, 0] = 1.0
    R[..., 1, 1], R[..., 1, 2] = ny, nz
    R[..., 2, 1], R[..., 2, 2] = -nz, ny
    return R


def normal_stress_differences(sigma: npt.ArrayLike, gradient_y: npt.ArrayLike,
                              gradient_z: npt.ArrayLike) -> tuple[FloatArray, FloatArray]:
    """``(N1, N2) = (sigma_11 - sigma_22, sigma_22 - sigma_33)`` in the shear frame
    (:func:`shear_frame`) of a flow ``u(y, z) e_x`` whose gradient is ``(du/dy, du/dz)``."""
    R = shear_frame(gradient_y, gradient_z)
    s = np.einsum("...ia,...ab,...jb->...ij", R, _tensor(sigma, "sigma"), R)
    return s[..., 0, 0] - s[..., 1, 1], s[..., 1, 1] - s[..., 2, 2]


def shear_direction_angle(sigma: npt.ArrayLike, gradient_y: npt.ArrayLike,
                          gradient_z: npt.ArrayLike) -> FloatArray:
    """The angle [rad] between the shear traction on the cross-section, ``(sigma_xy,
    sigma_xz)``, and the velocity gradient ``(du/dy, du/dz)`` of a flow ``u(y, z) e_x``: the
    codirectionality of the shear alone, without the normal-stress differences that
    :func:`misalignment` counts too."""
    s = _tensor(sigma, "sigma")
    ty, tz = s[..., 0, 1], s[..., 0, 2]
    gy, gz = np.asarray(gradient_y, dtype=float), np.asarray(gradient_z, dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        c = (ty * gy + tz * gz) / (np.hypot(ty, tz) * np.hypot(gy, gz))
    return np.arccos(np.clip(c, -1.0, 1.0))


def rotate(tensor: npt.ArrayLike, R: npt.ArrayLike) -> FloatArray:
    """``R A R^T``."""
    return np.einsum("ia,...ab,jb->...ij", np.asarray(R, dtype=float), _tensor(tensor, "A"),
                     np.asarray(R, dtype=float))
