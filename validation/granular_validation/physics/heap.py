"""The confined heap flow with side-wall friction (SSH; Taberlet et al. PRL 2003, Jop et al.
JFM 2005: its flowing depth and semi-analytic velocity profile, doc/theory.md §4.3), and a
plug between two Coulomb side walls on a frictionless bed (the test of the 3D wall
condition)."""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from .friction import FrictionLaw, buoyant_density, shear_rate_from_inertial_number
from .numerics import FloatOrArray, as_array, nonnegative, scalar_or_array


def ssh_flowing_depth(W: float, theta: float, mus: float, muw: float) -> float:
    """Depth where the heap flow stops: ``hc = W (tan theta - mus) / muw``
    (Taberlet et al. PRL 2003; Jop et al. JFM 2005)."""
    if muw <= 0 or W <= 0:
        raise ValueError("W and muw must be > 0")
    hc = W * (math.tan(theta) - mus) / muw
    if hc <= 0:
        raise ValueError(f"tan(theta)={math.tan(theta)} <= mus={mus}: no flowing layer")
    return hc


def ssh_friction(y: npt.ArrayLike, W: float, theta: float, muw: float) -> FloatOrArray:
    """Stress ratio at depth ``y`` below the surface: ``tau/p = tan(theta) - muw y / W``."""
    return scalar_or_array(math.tan(theta) - muw * as_array(y, "y") / W)


def ssh_inertial_number(
    y: npt.ArrayLike, *, W: float, theta: float, muw: float, law: FrictionLaw
) -> FloatOrArray:
    """``I(y)`` solving ``mu(I) = tan(theta) - muw y / W``; zero at and below ``hc``."""
    yy = nonnegative(y, "y")
    hc = ssh_flowing_depth(W, theta, law.mu_static, muw)
    target = np.asarray(ssh_friction(np.minimum(yy, hc), W, theta, muw))
    target = np.maximum(target, law.mu_static)  # rounding at y = hc
    return scalar_or_array(np.where(yy < hc, np.asarray(law.inverse(target)), 0.0))


def ssh_shear_rate(
    y: npt.ArrayLike, *, W: float, theta: float, muw: float, law: FrictionLaw, d: float,
    rho_s: float, phi: float, g: float, rho_ambient: float = 0.0,
) -> FloatOrArray:
    """``|du/dy| = I(y) sqrt(p / rho_s) / d``, ``p = (phi rho_s - rho_ambient) g cos(theta) y``."""
    yy = nonnegative(y, "y")
    p = buoyant_density(rho_s, phi, rho_ambient) * g * math.cos(theta) * yy
    I = ssh_inertial_number(yy, W=W, theta=theta, muw=muw, law=law)
    return shear_rate_from_inertial_number(I, p, d, rho_s)


def ssh_velocity_profile(
    y: npt.ArrayLike, *, W: float, theta: float, muw: float, law: FrictionLaw, d: float,
    rho_s: float, phi: float, g: float, rho_ambient: float = 0.0, n_panels: int = 64,
    order: int = 8,
) -> FloatOrArray:
    """Semi-analytic velocity of the confined heap flow, ``u(y) = int_y^hc gammadot(y') dy'``.

    ``y`` is the depth below the free surface, ``gammadot`` from :func:`ssh_shear_rate`
    (Jop et al. JFM 2005); ``u = 0`` at and below ``hc`` (static zone of the local model).

    Quadrature: ``gammadot ~ sqrt(y)`` near the surface, so the integral is taken in
    ``s = sqrt(y')`` (``dy' = 2 s ds``), where the integrand is smooth, with composite
    Gauss-Legendre (``order`` points, about ``n_panels`` panels over ``[0, sqrt(hc)]``)
    between the requested depths and the law's breakpoints (where I(mu) has a kink), and
    summed from ``hc`` upwards.  Exact for integrands polynomial in s of degree
    < 2 order; convergence is checked by a refinement test.
    """
    yy = nonnegative(y, "y")
    hc = ssh_flowing_depth(W, theta, law.mu_static, muw)
    s_hc = math.sqrt(hc)
    kinks = [math.sqrt(W * (math.tan(theta) - m) / muw) for m in law.mu_breakpoints]
    knots = np.unique(np.concatenate([
        np.sqrt(np.minimum(yy.ravel(), hc)), [s_hc], [k for k in kinks if 0 < k < s_hc]
    ]))
    seg_len = np.diff(knots)
    n_sub = np.maximum(1, np.ceil(seg_len / (s_hc / n_panels)).astype(int))
    # panel ends: each segment split in n_sub equal panels
    seg_of_panel = np.repeat(np.arange(seg_len.size), n_sub)
    first = np.concatenate([[0], np.cumsum(n_sub)[:-1]])
    local = np.arange(seg_of_panel.size) - first[seg_of_panel]
    width = seg_len[seg_of_panel] / n_sub[seg_of_panel]
    a = knots[seg_of_panel] + local * width
    x, w = np.polynomial.legendre.leggauss(order)
    s = a[:, None] + 0.5 * width[:, None] * (x[None, :] + 1.0)
    f = np.asarray(ssh_shear_rate(s**2, W=W, theta=theta, muw=muw, law=law, d=d, rho_s=rho_s,
                                  phi=phi, g=g, rho_ambient=rho_ambient)) * 2 * s
    panel = 0.5 * width * (f @ w)
    segment = np.bincount(seg_of_panel, weights=panel, minlength=seg_len.size)
    # u at knot k = sum of segments above it (from knot k to hc)
    u_knot = np.concatenate([np.cumsum(segment[::-1])[::-1], [0.0]])
    idx = np.searchsorted(knots, np.sqrt(np.minimum(yy, hc)))
    return scalar_or_array(np.where(yy >= hc, 0.0, u_knot[np.minimum(idx, knots.size - 1)]))


# --------------------------------------------------------------------------------------
# A plug between Coulomb side walls on a frictionless bed (test of the 3D wall condition)
# --------------------------------------------------------------------------------------


def coulomb_plug_critical_friction(W: float, H: float, theta: float) -> float:
    """Wall friction above which two Coulomb walls hold a plug of depth H, width W:
    ``muW* = W tan(theta) / H`` (driving rho' g sin(theta) H W against the largest wall
    friction 2 muW rho' g cos(theta) H^2/2 of a hydrostatic pressure)."""
    if W <= 0 or H <= 0:
        raise ValueError("W and H must be > 0")
    return W * math.tan(theta) / H


def coulomb_plug_acceleration(*, theta: float, H: float, W: float, muw: float, rho_s: float,
                              phi: float, g: float, rho_ambient: float = 0.0) -> float:
    """Acceleration of the mean velocity of a plug sliding between Coulomb walls.

    ``a = g (rho'/rho) (sin(theta) - muW cos(theta) H/W)`` for muW below
    :func:`coulomb_plug_critical_friction`, 0 above (it sticks); ``rho = phi rho_s``,
    ``rho' = rho - rho_ambient`` (the ambient fluid's buoyancy).
    """
    if muw < 0:
        raise ValueError("muW must be >= 0")
    if muw >= coulomb_plug_critical_friction(W, H, theta):
        return 0.0
    rho = phi * rho_s
    return g * (rho - rho_ambient) / rho * (math.sin(theta) - muw * math.cos(theta) * H / W)

