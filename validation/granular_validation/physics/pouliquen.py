"""The flow rule of Pouliquen (Phys. Fluids 1999): the deposit thickness h_stop(theta), the
Froude number of a layer and its flow rule, and the I0 with which the Bagnold solution
reproduces it (Jop, Forterre & Pouliquen JFM 2005; doc/theory.md §2)."""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from .bagnold import bagnold_mean_velocity
from .numerics import FloatOrArray, as_array, nonnegative, scalar_or_array


def hstop(theta: npt.ArrayLike, theta1: float, theta2: float, L: float) -> FloatOrArray:
    """Deposit thickness ``hstop = L (tan theta2 - tan theta) / (tan theta - tan theta1)``
    for ``theta1 < theta < theta2`` (Pouliquen 1999)."""
    t = np.tan(as_array(theta, "theta"))
    if ((t <= math.tan(theta1)) | (t >= math.tan(theta2))).any():
        raise ValueError("hstop is defined for theta1 < theta < theta2 only")
    return scalar_or_array(L * (math.tan(theta2) - t) / (t - math.tan(theta1)))


def froude_number(
    u_mean: npt.ArrayLike, *, h: npt.ArrayLike, g: float, theta: float = 0.0,
    slope_normal: bool = False,
) -> FloatOrArray:
    """Froude number of a layer.

    Default (``slope_normal=False``): ``Fr = u_mean / sqrt(g h)``, the form of Pouliquen (1999)
    and the one with which the equivalence :func:`equivalent_I0` carries ``cos(theta)``
    (Jop, Forterre & Pouliquen JFM 2005).  ``slope_normal=True`` gives
    ``u_mean / sqrt(g h cos(theta))`` (as in Forterre & Pouliquen JFM 2003).  Always pair
    the same convention with :func:`bagnold_froude` and :func:`equivalent_I0`.
    """
    gn = g * math.cos(theta) if slope_normal else g
    return scalar_or_array(as_array(u_mean, "u_mean") / np.sqrt(gn * nonnegative(h, "h")))


def pouliquen_froude(
    h: npt.ArrayLike, *, theta: npt.ArrayLike, theta1: float, theta2: float, L: float,
    beta: float = 0.136,
) -> FloatOrArray:
    """Flow rule ``Fr = beta h / hstop(theta)`` (Pouliquen 1999; beta = 0.136 for glass beads)."""
    return scalar_or_array(beta * as_array(h, "h") / np.asarray(hstop(theta, theta1, theta2, L)))


def bagnold_froude(
    h: npt.ArrayLike, *, theta: float, d: float, rho_s: float, phi: float, g: float,
    I_theta: float, rho_ambient: float = 0.0, slope_normal: bool = False,
) -> FloatOrArray:
    """Froude number of the Bagnold solution (:func:`froude_number` of the mean velocity).

    ``Fr = (2/5) (I_theta / d) h sqrt((phi rho_s - rho_ambient)/rho_s cos(theta))`` for the
    default convention (``sqrt(cos theta)`` dropped when ``slope_normal``).
    """
    u = bagnold_mean_velocity(h, theta=theta, d=d, rho_s=rho_s, phi=phi, g=g, I_theta=I_theta,
                              rho_ambient=rho_ambient)
    return froude_number(u, h=h, g=g, theta=theta, slope_normal=slope_normal)


def equivalent_I0(
    *, beta: float, d: float, L: float, phi: float, theta: float, slope_normal: bool = False
) -> float:
    """I0 with which the Bagnold solution reproduces the flow rule (Jop et al. JFM 2005).

    With ``mus = tan theta1`` and ``mu2 = tan theta2``, ``I_theta = I0 L / hstop`` and the
    Bagnold ``u_mean / sqrt(g h) = (2/5)(I_theta/d) h sqrt(phi cos theta)``; equating it with
    ``beta h / hstop`` gives ``I0 = 5 beta d / (2 L sqrt(phi cos theta))`` (≈ 0.279 at 25°
    for beta = 0.136, L = 1.65 d, phi = 0.6).  With ``slope_normal=True`` (Froude number
    on ``g cos theta``) the cosine drops out: ``I0 = 5 beta d / (2 L sqrt(phi))``.
    """
    c = 1.0 if slope_normal else math.cos(theta)
    return 5.0 * beta * d / (2.0 * L * math.sqrt(phi * c))

