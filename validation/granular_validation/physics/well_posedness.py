"""Short waves on a sheared granular layer: the linear stability of the incompressible
mu(I) equations in the limit of large wavenumbers (Barker, Schaeffer, Bohorquez & Gray,
JFM 779, 2015), and what the Barker-Gray law and the nonlocal fluidity change.

A plane wave ``u' = A t exp(i k.x + sigma t)`` (``t`` normal to the unit wavevector
``n = (cos w, sin w)``, ``w`` measured from the flow direction x towards the shear
direction z) on a simple shear of strain rate ``gammaDot`` and pressure ``p``, whose
linearised deviatoric stress is

    tau' = (mu p/|D|) [D' - a S |D|'] + b mu p' S,     S = D/|D|,  |D| = gammaDot/2,

grows or decays at ``sigma = -(eta/rho) k^2 F(w)`` for ``k -> infinity`` (the terms of
the shear flow itself are of lower order: ``sigma/gammaDot = mu (k d)^2 F/(phi I^2)``),

    F(w) = (1 - mu b s - a c^2)/(1 - mu b s),   s = sin 2w,  c = cos 2w,

with ``eta = mu p/gammaDot`` and ``rho = phi rho_s``. For the local law ``mu(I)``,
``a = 1 - nu`` and ``b = 1 - nu/2`` with ``nu = I mu'(I)/mu(I)``: then, where
``mu b < 1`` and ``mu b <= 2 a`` (the fastest direction lies inside the quadrant),
``min_w F < 0`` exactly where the criterion of Barker et al.,
``C = 4 nu^2 - 4 nu + mu^2 (1 - nu/2)^2``, is positive (the equations are ill posed:
the growth rate increases without bound with k). The derivation is in doc/theory.md
("Well-posedness").

The nonlocal granular fluidity (``eta = p/g``) has ``a = 0, b = 1`` at short waves: the
fluidity's diffusion damps its own perturbation (``g' = O(1/(xi k)^2)``), so the wave's
stress is ``p/g`` times its strain rate and ``F = 1`` in every direction.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from .friction import FrictionLaw, well_posedness_criterion
from .numerics import FloatOrArray, scalar_or_array

__all__ = [
    "ShortWaveResponse", "local_response", "nonlocal_response", "dispersion_factor",
    "least_stable_direction", "short_wave_growth_rate", "bagnold_growth_rate",
]


@dataclass(frozen=True)
class ShortWaveResponse:
    """The coefficients of the linearised stress of a rheology at one state:
    ``tau' = (mu p/|D|)[D' - a S |D|'] + b mu p' S``."""

    mu: float
    a: float
    b: float

    @property
    def m(self) -> float:
        """``mu b``, the weight of the pressure wave in the stress."""
        return self.mu * self.b


def local_response(law: FrictionLaw, I: float) -> ShortWaveResponse:
    """The local law at ``I``: ``a = 1 - nu``, ``b = 1 - nu/2``, ``nu = I mu'/mu``."""
    mu = float(law.mu(I))
    nu = I * float(law.dmu(I)) / mu
    return ShortWaveResponse(mu=mu, a=1.0 - nu, b=1.0 - 0.5 * nu)


def nonlocal_response(mu: float) -> ShortWaveResponse:
    """The nonlocal fluidity at short waves: ``a = 0``, ``b = 1`` (``F = 1``)."""
    return ShortWaveResponse(mu=mu, a=0.0, b=1.0)


def dispersion_factor(response: ShortWaveResponse, w: npt.ArrayLike) -> FloatOrArray:
    """``F(w) = (1 - m s - a c^2)/(1 - m s)`` with ``s = sin 2w``, ``c = cos 2w``:
    ``sigma = -(eta/rho) k^2 F``."""
    ww = np.asarray(w, dtype=float)
    s, c = np.sin(2.0 * ww), np.cos(2.0 * ww)
    denominator = 1.0 - response.m * s
    if (denominator <= 0).any():
        raise ValueError(f"mu b = {response.m} >= 1: the pressure wave is not bounded")
    return scalar_or_array((1.0 - response.m * s - response.a * c**2) / denominator)


def least_stable_direction(response: ShortWaveResponse) -> tuple[float, float]:
    """``(w*, F(w*))``: the direction in ``(0, pi/2)`` of the smallest F (the fastest
    growth, or the slowest decay), by a fine scan refined with a bounded minimiser.

    Both ``w*`` and ``pi/2 - w*`` have the same F (F depends on ``sin 2w``)."""
    from scipy.optimize import minimize_scalar

    grid = np.linspace(1e-4, 0.25 * math.pi, 2001)
    values = np.asarray(dispersion_factor(response, grid))
    i = int(np.argmin(values))
    lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, grid.size - 1)]
    best = minimize_scalar(lambda w: float(dispersion_factor(response, w)), bounds=(lo, hi),
                           method="bounded", options={"xatol": 1e-12})
    return float(best.x), float(best.fun)


def short_wave_growth_rate(response: ShortWaveResponse, *, k: npt.ArrayLike, w: float,
                           eta: npt.ArrayLike, rho: float) -> FloatOrArray:
    """``sigma = -(eta/rho) k^2 F(w)`` [1/s]."""
    kk, ee = np.asarray(k, dtype=float), np.asarray(eta, dtype=float)
    return scalar_or_array(-(ee / rho) * kk**2 * float(dispersion_factor(response, w)))


def bagnold_growth_rate(response: ShortWaveResponse, *, k: npt.ArrayLike, w: float,
                        z: npt.ArrayLike, h: float, theta: float, d: float, rho_s: float,
                        phi: float, g: float, I: float) -> FloatOrArray:
    """The short-wave growth rate at height ``z`` of a steady uniform layer of depth
    ``h`` on a slope ``theta`` (Bagnold flow at the uniform ``I``, no ambient fluid):
    ``eta = mu p/gammaDot = mu d sqrt(rho_s p)/I`` with ``p = phi rho_s g cos(theta)
    (h - z)``."""
    zz = np.asarray(z, dtype=float)
    p = phi * rho_s * g * math.cos(theta) * (h - zz)
    eta = response.mu * d * np.sqrt(rho_s * p) / I
    return short_wave_growth_rate(response, k=k, w=w, eta=eta, rho=phi * rho_s)


def criterion_agrees(law: FrictionLaw, I: float) -> bool:
    """Whether ``min_w F < 0`` at ``I`` exactly when Barker et al.'s criterion is
    positive (the consistency of this module with :mod:`.friction`; it holds where
    ``mu b < 1`` and ``mu b <= 2 a``)."""
    _, f_min = least_stable_direction(local_response(law, I))
    c = float(well_posedness_criterion(I, law.mu, law.dmu))
    return (f_min < 0) == (c > 0)
