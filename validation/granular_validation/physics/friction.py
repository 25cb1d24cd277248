"""The friction laws mu(I) and what follows from them alone.

* the law of Jop, Forterre & Pouliquen (Nature 2006), the three-term law with a high-I term
  mu_inf, and the partially regularised law of Barker & Gray (JFM 2017), as functions and
  as law objects (:class:`JopLaw`, :class:`BarkerGrayLaw`, the :class:`FrictionLaw`
  protocol the flow solutions take);
* the well-posedness criterion of Barker et al. (JFM 2015) and its roots;
* the inertial number I = |gammadot| d / sqrt(p / rho_s) (GDR MiDi 2004) and the density
  that drives the grain pressure.

The equations are those of doc/theory.md §2; the conventions those of
:mod:`granular_validation.physics`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np
import numpy.typing as npt

from .numerics import (FloatOrArray, ScalarFunction, as_array, log_bisect, nonnegative,
                       scalar_or_array)

#: Default scan range of the inertial number for root finding (design brief: 1e-9 .. 1e4).
I_SCAN_MIN = 1e-9
I_SCAN_MAX = 1e4

# --------------------------------------------------------------------------------------
# Friction laws mu(I)
# --------------------------------------------------------------------------------------


def mu_jop(I: npt.ArrayLike, mus: float, mu2: float, I0: float) -> FloatOrArray:
    """Friction law of Jop, Forterre & Pouliquen (Nature 2006).

    ``mu(I) = mus + (mu2 - mus) / (I0/I + 1) = mus + (mu2 - mus) I / (I0 + I)``;
    the second form is used so that ``mu(0) = mus`` exactly.
    """
    i = nonnegative(I, "I")
    return scalar_or_array(mus + (mu2 - mus) * i / (I0 + i))


def dmu_jop(I: npt.ArrayLike, mus: float, mu2: float, I0: float) -> FloatOrArray:
    """Derivative of :func:`mu_jop`: ``mu'(I) = (mu2 - mus) I0 / (I0 + I)^2``."""
    i = nonnegative(I, "I")
    return scalar_or_array((mu2 - mus) * I0 / (I0 + i) ** 2)


def mu_extended(
    I: npt.ArrayLike, *, mus: float, mu2: float, I0: float, mu_inf: float
) -> FloatOrArray:
    """Three-term law with a high-I friction term (Barker & Gray, JFM 2017, eq. for I >= I1N).

    ``mu(I) = (mus I0 + mu2 I + mu_inf I^2) / (I0 + I) = mu_jop(I) + mu_inf I^2 / (I0 + I)``;
    ``mu_inf = 0`` gives :func:`mu_jop`.
    """
    i = nonnegative(I, "I")
    return scalar_or_array(np.asarray(mu_jop(i, mus, mu2, I0)) + mu_inf * i**2 / (I0 + i))


def dmu_extended(
    I: npt.ArrayLike, *, mus: float, mu2: float, I0: float, mu_inf: float
) -> FloatOrArray:
    """Derivative of :func:`mu_extended`:
    ``mu'(I) = (mu2 - mus) I0 / (I0 + I)^2 + mu_inf I (2 I0 + I) / (I0 + I)^2``."""
    i = nonnegative(I, "I")
    return scalar_or_array(np.asarray(dmu_jop(i, mus, mu2, I0)) + mu_inf * i * (2 * I0 + i) / (I0 + i) ** 2)


def well_posedness_criterion(
    I: npt.ArrayLike, mu: ScalarFunction, dmu: ScalarFunction
) -> FloatOrArray:
    """Criterion of Barker, Schaeffer, Bohorquez & Gray (JFM 2015) for the incompressible mu(I) law.

    ``C(I) = 4 X^2 - 4 X + mu^2 (1 - X/2)^2`` with ``X = I mu'(I) / mu(I)``;
    the equations are well posed where ``C < 0`` (Barker et al. JFM 2015).
    """
    i = nonnegative(I, "I")
    m = np.asarray(mu(i), dtype=float)
    x = i * np.asarray(dmu(i), dtype=float) / m
    return scalar_or_array(4 * x**2 - 4 * x + m**2 * (1 - x / 2) ** 2)


def criterion_roots(
    mu: ScalarFunction,
    dmu: ScalarFunction,
    *,
    I_min: float = I_SCAN_MIN,
    I_max: float = I_SCAN_MAX,
    n_scan: int = 4000,
) -> list[float]:
    """Sign changes of :func:`well_posedness_criterion` in ``[I_min, I_max]``.

    Scans ``n_scan`` points uniformly in ``log I`` and refines each bracketed sign
    change by bisection in ``log I`` (to ~1e-15 relative).
    """
    grid = np.geomspace(I_min, I_max, n_scan)
    c = np.asarray(well_posedness_criterion(grid, mu, dmu))

    def crit(x: float) -> float:
        return float(well_posedness_criterion(x, mu, dmu))

    roots = []
    for k in np.nonzero(np.sign(c[:-1]) * np.sign(c[1:]) < 0)[0]:
        roots.append(log_bisect(crit, float(grid[k]), float(grid[k + 1])))
    return roots


def well_posed_intervals(
    mu: ScalarFunction,
    dmu: ScalarFunction,
    *,
    I_min: float = I_SCAN_MIN,
    I_max: float = I_SCAN_MAX,
    n_scan: int = 4000,
) -> list[tuple[float, float]]:
    """Intervals of ``[I_min, I_max]`` where ``C(I) < 0`` (well posed, Barker et al. 2015).

    An interval touching a scan end is clipped at ``I_min`` / ``I_max``.
    """
    roots = criterion_roots(mu, dmu, I_min=I_min, I_max=I_max, n_scan=n_scan)
    edges = [I_min, *roots, I_max]
    out = []
    for lo, hi in zip(edges[:-1], edges[1:]):
        mid = math.sqrt(lo * hi)
        if float(well_posedness_criterion(mid, mu, dmu)) < 0:
            out.append((lo, hi))
    return out


def well_posed_range(
    mu: ScalarFunction,
    dmu: ScalarFunction,
    *,
    I_min: float = I_SCAN_MIN,
    I_max: float = I_SCAN_MAX,
    n_scan: int = 4000,
) -> tuple[float, float]:
    """The single interval ``(I_low, I_high)`` where ``C(I) < 0``.

    Raises ``ValueError`` if the law is well posed on zero or several intervals of the
    scan range.  For the Jop law both ends are roots of C (ill posed at low and high I).
    """
    intervals = well_posed_intervals(mu, dmu, I_min=I_min, I_max=I_max, n_scan=n_scan)
    if len(intervals) != 1:
        raise ValueError(f"expected one well-posed interval, found {intervals}")
    return intervals[0]


def barker_gray_constants(
    *, mus: float, mu2: float, I0: float, mu_inf: float, alpha: float
) -> tuple[float, float]:
    """Constants ``(I1N, A_minus)`` of the partially regularised law (Barker & Gray, JFM 2017).

    ``I1N`` is the lower root of the well-posedness criterion C(I) of the three-term law
    :func:`mu_extended` and
    ``A_minus = I1N exp[alpha (I0 + I1N)^2 / (mus I0 + mu2 I1N + mu_inf I1N^2)^2]``,
    which makes mu continuous at ``I1N``: ``ln(A_minus/I1N) = alpha / mu(I1N)^2``.
    """
    I1N = well_posed_range(
        lambda i: mu_extended(i, mus=mus, mu2=mu2, I0=I0, mu_inf=mu_inf),
        lambda i: dmu_extended(i, mus=mus, mu2=mu2, I0=I0, mu_inf=mu_inf),
    )[0]
    mu_1N = (mus * I0 + mu2 * I1N + mu_inf * I1N**2) / (I0 + I1N)
    A_minus = I1N * math.exp(alpha / mu_1N**2)
    return I1N, A_minus


def mu_barker_gray(
    I: npt.ArrayLike,
    *,
    mus: float,
    mu2: float,
    I0: float,
    mu_inf: float,
    alpha: float,
    I1N: float,
    A_minus: float,
) -> FloatOrArray:
    """Partially regularised mu(I) of Barker & Gray (JFM 2017).

    ``mu = sqrt(alpha / ln(A_minus / I))`` for ``I < I1N`` (so ``mu(0) = 0``) and
    :func:`mu_extended` for ``I >= I1N``.  ``I1N, A_minus`` from :func:`barker_gray_constants`.
    """
    i = nonnegative(I, "I")
    high = np.asarray(mu_extended(i, mus=mus, mu2=mu2, I0=I0, mu_inf=mu_inf))
    with np.errstate(divide="ignore", invalid="ignore"):  # unused where i >= I1N
        low = np.sqrt(alpha / np.log(A_minus / i))
    return scalar_or_array(np.where(i >= I1N, high, low))


def dmu_barker_gray(
    I: npt.ArrayLike,
    *,
    mus: float,
    mu2: float,
    I0: float,
    mu_inf: float,
    alpha: float,
    I1N: float,
    A_minus: float,
) -> FloatOrArray:
    """Derivative of :func:`mu_barker_gray`.

    For ``I < I1N``: ``mu' = mu / (2 I ln(A_minus/I)) = mu^3 / (2 alpha I)`` (infinite at
    I = 0); for ``I >= I1N``: :func:`dmu_extended`.  The derivative jumps at ``I1N``.
    """
    i = nonnegative(I, "I")
    high = np.asarray(dmu_extended(i, mus=mus, mu2=mu2, I0=I0, mu_inf=mu_inf))
    m = np.asarray(mu_barker_gray(i, mus=mus, mu2=mu2, I0=I0, mu_inf=mu_inf, alpha=alpha,
                                  I1N=I1N, A_minus=A_minus))
    with np.errstate(divide="ignore", invalid="ignore"):
        low = np.where(i > 0, m**3 / (2 * alpha * i), np.inf)
    return scalar_or_array(np.where(i >= I1N, high, low))


def inverse_mu_jop(mu: npt.ArrayLike, mus: float, mu2: float, I0: float) -> FloatOrArray:
    """Inverse of :func:`mu_jop`: ``I = I0 (mu - mus) / (mu2 - mu)`` for ``mus <= mu < mu2``."""
    m = as_array(mu, "mu")
    if ((m < mus) | (m >= mu2)).any():
        raise ValueError(f"mu must satisfy mus={mus} <= mu < mu2={mu2}, got [{m.min()}, {m.max()}]")
    return scalar_or_array(I0 * (m - mus) / (mu2 - m))


def inverse_mu_extended(
    mu: npt.ArrayLike, *, mus: float, mu2: float, I0: float, mu_inf: float
) -> FloatOrArray:
    """Inverse of :func:`mu_extended` for ``mu >= mus``.

    ``mu (I0 + I) = mus I0 + mu2 I + mu_inf I^2`` gives ``a I^2 + b I + c = 0`` with
    ``a = mu_inf, b = mu2 - mu, c = (mus - mu) I0 <= 0``, whose non-negative root is taken in
    the cancellation-free form (``-2c / (b + sqrt(D))`` for b >= 0).  ``mu_inf = 0``
    reduces to :func:`inverse_mu_jop`.
    """
    if mu_inf == 0.0:
        return inverse_mu_jop(mu, mus, mu2, I0)
    m = as_array(mu, "mu")
    if (m < mus).any():
        raise ValueError(f"mu must be >= mus={mus}, got min {m.min()}")
    b = mu2 - m
    c = (mus - m) * I0
    sq = np.sqrt(b**2 - 4 * mu_inf * c)
    with np.errstate(divide="ignore", invalid="ignore"):
        root = np.where(b >= 0, -2 * c / (b + sq), (-b + sq) / (2 * mu_inf))
    return scalar_or_array(np.where(c == 0, 0.0, root))


# --------------------------------------------------------------------------------------
# Law objects: coefficients owned by the law, constants computed once
# --------------------------------------------------------------------------------------


@runtime_checkable
class FrictionLaw(Protocol):
    """What the heap-flow and slope solutions need from a friction law."""

    @property
    def mu_static(self) -> float:
        """mu(0): friction below which nothing flows (a Drucker-Prager yield)."""
        ...

    @property
    def mu_breakpoints(self) -> tuple[float, ...]:
        """Friction values where the inverse I(mu) is not smooth (quadrature breakpoints)."""
        ...

    def mu(self, I: npt.ArrayLike) -> FloatOrArray: ...

    def dmu(self, I: npt.ArrayLike) -> FloatOrArray: ...

    def inverse(self, mu: npt.ArrayLike) -> FloatOrArray: ...


@dataclass(frozen=True)
class JopLaw:
    """:func:`mu_jop` with its coefficients (Jop et al. 2006)."""

    mus: float
    mu2: float
    I0: float

    @property
    def mu_static(self) -> float:
        return self.mus

    @property
    def mu_breakpoints(self) -> tuple[float, ...]:
        """I(mu) is smooth on [mus, mu2)."""
        return ()

    def mu(self, I: npt.ArrayLike) -> FloatOrArray:
        return mu_jop(I, self.mus, self.mu2, self.I0)

    def dmu(self, I: npt.ArrayLike) -> FloatOrArray:
        return dmu_jop(I, self.mus, self.mu2, self.I0)

    def inverse(self, mu: npt.ArrayLike) -> FloatOrArray:
        return inverse_mu_jop(mu, self.mus, self.mu2, self.I0)


@dataclass(frozen=True)
class BarkerGrayLaw:
    """:func:`mu_barker_gray` with its coefficients; ``I1N, A_minus`` computed once on creation."""

    mus: float
    mu2: float
    I0: float
    mu_inf: float
    alpha: float
    I1N: float = field(init=False)
    A_minus: float = field(init=False)

    def __post_init__(self) -> None:
        I1N, A_minus = barker_gray_constants(mus=self.mus, mu2=self.mu2, I0=self.I0,
                                             mu_inf=self.mu_inf, alpha=self.alpha)
        object.__setattr__(self, "I1N", I1N)
        object.__setattr__(self, "A_minus", A_minus)

    @property
    def _extended(self) -> dict[str, float]:
        """The coefficients of the three-term law (the branch above I1N)."""
        return {"mus": self.mus, "mu2": self.mu2, "I0": self.I0, "mu_inf": self.mu_inf}

    @property
    def _params(self) -> dict[str, float]:
        return {**self._extended, "alpha": self.alpha, "I1N": self.I1N, "A_minus": self.A_minus}

    @property
    def mu_static(self) -> float:
        """The regularised branch tends to 0 as I -> 0: no yield stress."""
        return 0.0

    @property
    def mu_1N(self) -> float:
        """mu(I1N), where the two branches meet."""
        return float(mu_extended(self.I1N, **self._extended))

    @property
    def mu_breakpoints(self) -> tuple[float, ...]:
        return (self.mu_1N,)

    def mu(self, I: npt.ArrayLike) -> FloatOrArray:
        return mu_barker_gray(I, **self._params)

    def dmu(self, I: npt.ArrayLike) -> FloatOrArray:
        return dmu_barker_gray(I, **self._params)

    def inverse(self, mu: npt.ArrayLike) -> FloatOrArray:
        """``I = A_minus exp(-alpha / mu^2)`` below ``mu(I1N)``,
        :func:`inverse_mu_extended` above."""
        m = nonnegative(mu, "mu")
        upper = np.maximum(m, self.mu_1N)  # keeps the unused branch in its domain
        high = np.asarray(inverse_mu_extended(upper, **self._extended))
        with np.errstate(divide="ignore"):
            low = self.A_minus * np.exp(-self.alpha / m**2)
        return scalar_or_array(np.where(m >= self.mu_1N, high, low))


def invert_friction_law(
    mu: ScalarFunction, target: float, I_min: float = 1e-14, I_max: float = 1e8
) -> float:
    """Solve ``mu(I) = target`` for a monotonically increasing law by bisection in log I."""
    try:
        return log_bisect(lambda i: float(mu(i)) - target, I_min, I_max)
    except ValueError as err:
        raise ValueError(f"no I in [{I_min}, {I_max}] with mu(I) = {target}: {err}") from err


def buoyant_density(rho_s: float, phi: float, rho_ambient: float = 0.0) -> float:
    """Density driving the grain pressure: ``rho_g - rho_ambient`` with ``rho_g = phi rho_s``."""
    drho = phi * rho_s - rho_ambient
    if drho <= 0:
        raise ValueError(f"phi*rho_s - rho_ambient must be > 0, got {drho}")
    return drho


def inertial_number(
    shear_rate: npt.ArrayLike, p: npt.ArrayLike, d: float, rho_s: float
) -> FloatOrArray:
    """``I = |gammadot| d / sqrt(p / rho_s)`` (GDR MiDi 2004)."""
    return scalar_or_array(nonnegative(shear_rate, "shear_rate") * d / np.sqrt(nonnegative(p, "p") / rho_s))


def shear_rate_from_inertial_number(
    I: npt.ArrayLike, p: npt.ArrayLike, d: float, rho_s: float
) -> FloatOrArray:
    """Inverse of :func:`inertial_number`: ``|gammadot| = I sqrt(p / rho_s) / d``."""
    return scalar_or_array(nonnegative(I, "I") * np.sqrt(nonnegative(p, "p") / rho_s) / d)

