"""The steady uniform (Bagnold) flow of a layer on a rough incline (GDR MiDi 2004), and the
creep of a layer below atan(mus) held only by the viscosity cap (doc/theory.md §2)."""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from .friction import (FrictionLaw, buoyant_density, invert_friction_law,
                       shear_rate_from_inertial_number)
from .numerics import FloatArray, FloatOrArray, ScalarFunction, as_array, scalar_or_array


def inertial_number_on_slope(theta: float, law: FrictionLaw | ScalarFunction) -> float:
    """Uniform inertial number of a steady layer on a slope: the root of ``mu(I) = tan(theta)``.

    For :class:`JopLaw` this is ``I_theta = I0 (tan theta - mus) / (mu2 - tan theta)``
    (GDR MiDi 2004); a law object uses its exact inverse, a plain callable ``mu(I)``
    (monotonically increasing) is inverted by bisection.  Raises ``ValueError`` when no
    steady flow exists (``tan theta <= mu_static`` or beyond the law's range).
    """
    t = math.tan(theta)
    if isinstance(law, FrictionLaw):
        if t <= law.mu_static:
            raise ValueError(f"tan(theta)={t} <= mu_static={law.mu_static}: no flow")
        return float(law.inverse(t))
    return invert_friction_law(law, t)


def _depth_coordinate(z: npt.ArrayLike, h: npt.ArrayLike) -> tuple[FloatArray, FloatArray]:
    """``(z, h)`` as arrays, checking ``0 <= z <= h`` (the layer; no air above it)."""
    zz, hh = as_array(z, "z"), as_array(h, "h")
    if ((zz < 0) | (zz > hh)).any():
        raise ValueError(f"z must lie in [0, h], got z in [{zz.min()}, {zz.max()}], h={h}")
    return zz, hh


def bagnold_pressure(
    z: npt.ArrayLike, *, h: npt.ArrayLike, theta: float, rho_s: float, phi: float, g: float,
    rho_ambient: float = 0.0,
) -> FloatOrArray:
    """Grain pressure of the steady layer:
    ``p = (phi rho_s - rho_ambient) g cos(theta) (h - z)``."""
    zz, hh = _depth_coordinate(z, h)
    return scalar_or_array(buoyant_density(rho_s, phi, rho_ambient) * g * math.cos(theta) * (hh - zz))


def bagnold_shear_stress(
    z: npt.ArrayLike, *, h: npt.ArrayLike, theta: float, rho_s: float, phi: float, g: float,
    rho_ambient: float = 0.0,
) -> FloatOrArray:
    """Shear stress of the steady layer: ``tau = (phi rho_s - rho_ambient) g sin(theta) (h - z)``,
    so that ``tau / p = tan(theta)`` everywhere."""
    p = np.asarray(bagnold_pressure(z, h=h, theta=theta, rho_s=rho_s, phi=phi, g=g,
                                    rho_ambient=rho_ambient))
    return scalar_or_array(p * math.tan(theta))


def bagnold_shear_rate(
    z: npt.ArrayLike, *, h: npt.ArrayLike, theta: float, d: float, rho_s: float, phi: float,
    g: float, I_theta: float, rho_ambient: float = 0.0,
) -> FloatOrArray:
    """``du/dz = I_theta sqrt(p(z) / rho_s) / d`` with ``p`` from :func:`bagnold_pressure`."""
    p = bagnold_pressure(z, h=h, theta=theta, rho_s=rho_s, phi=phi, g=g, rho_ambient=rho_ambient)
    return shear_rate_from_inertial_number(I_theta, p, d, rho_s)


def bagnold_velocity(
    z: npt.ArrayLike, *, h: npt.ArrayLike, theta: float, d: float, rho_s: float, phi: float,
    g: float, I_theta: float, rho_ambient: float = 0.0,
) -> FloatOrArray:
    """Bagnold velocity profile (no slip at z = 0, free surface at z = h).

    ``u(z) = (2/3) (I_theta / d) sqrt((phi rho_s - rho_ambient) g cos(theta) / rho_s)
    [h^{3/2} - (h - z)^{3/2}]``, the integral of :func:`bagnold_shear_rate`.  With
    ``rho_ambient = 0`` this is ``(2/3)(I_theta/d) sqrt(phi g cos theta)[...]``.
    """
    zz, hh = _depth_coordinate(z, h)
    scale = (2.0 / 3.0) * I_theta / d * math.sqrt(
        buoyant_density(rho_s, phi, rho_ambient) * g * math.cos(theta) / rho_s
    )
    return scalar_or_array(scale * (hh**1.5 - (hh - zz) ** 1.5))


def bagnold_surface_velocity(
    h: npt.ArrayLike, *, theta: float, d: float, rho_s: float, phi: float, g: float,
    I_theta: float, rho_ambient: float = 0.0,
) -> FloatOrArray:
    """``u(h)`` of :func:`bagnold_velocity` (vectorised over h)."""
    return bagnold_velocity(h, h=h, theta=theta, d=d, rho_s=rho_s, phi=phi, g=g,
                            I_theta=I_theta, rho_ambient=rho_ambient)


def bagnold_mean_velocity(
    h: npt.ArrayLike, *, theta: float, d: float, rho_s: float, phi: float, g: float,
    I_theta: float, rho_ambient: float = 0.0,
) -> FloatOrArray:
    """Depth-averaged velocity ``(1/h) int_0^h u dz = (3/5) u(h)``
    (since ``(1/h) int_0^h (h - z)^{3/2} dz = (2/5) h^{3/2}``)."""
    return scalar_or_array(0.6 * np.asarray(bagnold_surface_velocity(
        h, theta=theta, d=d, rho_s=rho_s, phi=phi, g=g, I_theta=I_theta,
        rho_ambient=rho_ambient)))


def cap_creep_surface_velocity(*, theta: float, h: float, rho_s: float, phi: float, g: float,
                               eta_max: float, rho_ambient: float = 0.0) -> float:
    """Surface velocity of a layer below atan(mus) held only by the viscosity cap: a
    Newtonian film of viscosity ``eta_max``, ``u(h) = (phi rho_s - rho_ambient) g sin(theta)
    h^2 / (2 eta_max)``."""
    if eta_max <= 0:
        raise ValueError("eta_max must be > 0")
    return buoyant_density(rho_s, phi, rho_ambient) * g * math.sin(theta) * h * h / (2 * eta_max)

