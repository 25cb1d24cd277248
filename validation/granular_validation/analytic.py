"""Analytic solutions used to validate granularInterFoam.

Everything the validation compares against lives here, each formula written once:

* friction laws mu(I): Jop et al. (2006), the three-term law with a high-I
  term mu_inf, and the partially regularised law of Barker & Gray (2017);
* the well-posedness criterion of Barker et al. (2015) and its roots;
* the steady uniform (Bagnold) flow on a rough incline (GDR MiDi 2004);
* the flow rule of Pouliquen (1999) and its equivalence with mu(I) (Jop et al. JFM 2005);
* the confined heap flow with sidewall friction (SSH; Taberlet et al. PRL 2003).

The equations are those of doc/theory.md §2 and §4.

Conventions
-----------
``I`` is the inertial number ``I = |gammadot| d / sqrt(p / rho_s)`` with ``rho_s`` the
grain *material* density; the bulk density is ``rho_g = phi rho_s``.  Angles are in
radians.  The solver subtracts the ambient fluid's hydrostatic pressure, so the
pressure the grains feel in a layer at rest in air of density ``rho_ambient`` is
``(rho_g - rho_ambient) g cos(theta) (h - z)``: every pressure/velocity formula takes an
optional ``rho_ambient`` (0 gives the textbook formulas).

A function of more than four parameters takes them keyword-only, after the coordinate or
the main argument (``bagnold_velocity(z, h=..., theta=..., ...)``): a call cannot swap
two of them (``rho_s`` and ``phi``, ``W`` and ``theta``) and still run.

All functions are vectorised over numpy arrays and return a numpy scalar for scalar input.
No scipy: roots are found with the bisection written below.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
#: A float or an array of floats (the functions accept anything numpy converts).
FloatOrArray = float | FloatArray
ScalarFunction = Callable[[FloatOrArray], FloatOrArray]

#: Default scan range of the inertial number for root finding (design brief: 1e-9 .. 1e4).
I_SCAN_MIN = 1e-9
I_SCAN_MAX = 1e4


# --------------------------------------------------------------------------------------
# Small numerical helpers
# --------------------------------------------------------------------------------------


def _array(x: npt.ArrayLike, name: str = "value") -> FloatArray:
    """Return ``x`` as a float array, raising on NaN (never compare NaNs silently)."""
    a = np.asarray(x, dtype=float)
    if np.isnan(a).any():
        raise ValueError(f"{name} contains NaN")
    return a


def _nonnegative(x: npt.ArrayLike, name: str) -> FloatArray:
    a = _array(x, name)
    if (a < 0).any():
        raise ValueError(f"{name} must be >= 0, got min {a.min()!r}")
    return a


def _out(a: FloatArray) -> FloatOrArray:
    """Numpy scalar for 0-d results, the array otherwise."""
    return a[()] if a.ndim == 0 else a


def bisect(
    f: Callable[[float], float],
    a: float,
    b: float,
    *,
    rtol: float = 4e-16,
    atol: float = 0.0,
    maxiter: int = 400,
) -> float:
    """Root of ``f`` in ``[a, b]`` by bisection.

    ``f(a)`` and ``f(b)`` must have opposite signs (or one of them be zero).  Stops when
    the bracket is narrower than ``atol + rtol * |x|``; with the defaults this is
    machine precision, reached in about 60 halvings for roots of order 1.

    Raises ``ValueError`` if the root is not bracketed or ``f`` returns NaN.
    """
    fa, fb = float(f(a)), float(f(b))
    if math.isnan(fa) or math.isnan(fb):
        raise ValueError(f"bisect: f is NaN at a bracket end ({a}, {b})")
    if fa == 0.0:
        return a
    if fb == 0.0:
        return b
    if (fa > 0) == (fb > 0):
        raise ValueError(f"bisect: root not bracketed, f({a})={fa}, f({b})={fb}")
    for _ in range(maxiter):
        m = 0.5 * (a + b)
        if abs(b - a) <= atol + rtol * abs(m) or m in (a, b):
            return m
        fm = float(f(m))
        if math.isnan(fm):
            raise ValueError(f"bisect: f is NaN at {m}")
        if fm == 0.0:
            return m
        if (fm > 0) == (fa > 0):
            a, fa = m, fm
        else:
            b = m
    return 0.5 * (a + b)


def _log_bisect(f: Callable[[float], float], a: float, b: float) -> float:
    """Bisection in ``log x`` for positive roots spanning decades (inertial numbers)."""
    return math.exp(bisect(lambda s: f(math.exp(s)), math.log(a), math.log(b), rtol=0.0,
                           atol=1e-15))


# --------------------------------------------------------------------------------------
# Friction laws mu(I)
# --------------------------------------------------------------------------------------


def mu_jop(I: npt.ArrayLike, mus: float, mu2: float, I0: float) -> FloatOrArray:
    """Friction law of Jop, Forterre & Pouliquen (Nature 2006).

    ``mu(I) = mus + (mu2 - mus) / (I0/I + 1) = mus + (mu2 - mus) I / (I0 + I)``;
    the second form is used so that ``mu(0) = mus`` exactly.
    """
    i = _nonnegative(I, "I")
    return _out(mus + (mu2 - mus) * i / (I0 + i))


def dmu_jop(I: npt.ArrayLike, mus: float, mu2: float, I0: float) -> FloatOrArray:
    """Derivative of :func:`mu_jop`: ``mu'(I) = (mu2 - mus) I0 / (I0 + I)^2``."""
    i = _nonnegative(I, "I")
    return _out((mu2 - mus) * I0 / (I0 + i) ** 2)


def mu_extended(
    I: npt.ArrayLike, *, mus: float, mu2: float, I0: float, mu_inf: float
) -> FloatOrArray:
    """Three-term law with a high-I friction term (Barker & Gray, JFM 2017, eq. for I >= I1N).

    ``mu(I) = (mus I0 + mu2 I + mu_inf I^2) / (I0 + I) = mu_jop(I) + mu_inf I^2 / (I0 + I)``;
    ``mu_inf = 0`` gives :func:`mu_jop`.
    """
    i = _nonnegative(I, "I")
    return _out(np.asarray(mu_jop(i, mus, mu2, I0)) + mu_inf * i**2 / (I0 + i))


def dmu_extended(
    I: npt.ArrayLike, *, mus: float, mu2: float, I0: float, mu_inf: float
) -> FloatOrArray:
    """Derivative of :func:`mu_extended`:
    ``mu'(I) = (mu2 - mus) I0 / (I0 + I)^2 + mu_inf I (2 I0 + I) / (I0 + I)^2``."""
    i = _nonnegative(I, "I")
    return _out(np.asarray(dmu_jop(i, mus, mu2, I0)) + mu_inf * i * (2 * I0 + i) / (I0 + i) ** 2)


def well_posedness_criterion(
    I: npt.ArrayLike, mu: ScalarFunction, dmu: ScalarFunction
) -> FloatOrArray:
    """Criterion of Barker, Schaeffer, Bohorquez & Gray (JFM 2015) for the incompressible mu(I) law.

    ``C(I) = 4 X^2 - 4 X + mu^2 (1 - X/2)^2`` with ``X = I mu'(I) / mu(I)``;
    the equations are well posed where ``C < 0`` (Barker et al. JFM 2015).
    """
    i = _nonnegative(I, "I")
    m = np.asarray(mu(i), dtype=float)
    x = i * np.asarray(dmu(i), dtype=float) / m
    return _out(4 * x**2 - 4 * x + m**2 * (1 - x / 2) ** 2)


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
        roots.append(_log_bisect(crit, float(grid[k]), float(grid[k + 1])))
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
    i = _nonnegative(I, "I")
    high = np.asarray(mu_extended(i, mus=mus, mu2=mu2, I0=I0, mu_inf=mu_inf))
    with np.errstate(divide="ignore", invalid="ignore"):  # unused where i >= I1N
        low = np.sqrt(alpha / np.log(A_minus / i))
    return _out(np.where(i >= I1N, high, low))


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
    i = _nonnegative(I, "I")
    high = np.asarray(dmu_extended(i, mus=mus, mu2=mu2, I0=I0, mu_inf=mu_inf))
    m = np.asarray(mu_barker_gray(i, mus=mus, mu2=mu2, I0=I0, mu_inf=mu_inf, alpha=alpha,
                                  I1N=I1N, A_minus=A_minus))
    with np.errstate(divide="ignore", invalid="ignore"):
        low = np.where(i > 0, m**3 / (2 * alpha * i), np.inf)
    return _out(np.where(i >= I1N, high, low))


def inverse_mu_jop(mu: npt.ArrayLike, mus: float, mu2: float, I0: float) -> FloatOrArray:
    """Inverse of :func:`mu_jop`: ``I = I0 (mu - mus) / (mu2 - mu)`` for ``mus <= mu < mu2``."""
    m = _array(mu, "mu")
    if ((m < mus) | (m >= mu2)).any():
        raise ValueError(f"mu must satisfy mus={mus} <= mu < mu2={mu2}, got [{m.min()}, {m.max()}]")
    return _out(I0 * (m - mus) / (mu2 - m))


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
    m = _array(mu, "mu")
    if (m < mus).any():
        raise ValueError(f"mu must be >= mus={mus}, got min {m.min()}")
    b = mu2 - m
    c = (mus - m) * I0
    sq = np.sqrt(b**2 - 4 * mu_inf * c)
    with np.errstate(divide="ignore", invalid="ignore"):
        root = np.where(b >= 0, -2 * c / (b + sq), (-b + sq) / (2 * mu_inf))
    return _out(np.where(c == 0, 0.0, root))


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
        m = _nonnegative(mu, "mu")
        upper = np.maximum(m, self.mu_1N)  # keeps the unused branch in its domain
        high = np.asarray(inverse_mu_extended(upper, **self._extended))
        with np.errstate(divide="ignore"):
            low = self.A_minus * np.exp(-self.alpha / m**2)
        return _out(np.where(m >= self.mu_1N, high, low))


def invert_friction_law(
    mu: ScalarFunction, target: float, I_min: float = 1e-14, I_max: float = 1e8
) -> float:
    """Solve ``mu(I) = target`` for a monotonically increasing law by bisection in log I."""
    try:
        return _log_bisect(lambda i: float(mu(i)) - target, I_min, I_max)
    except ValueError as err:
        raise ValueError(f"no I in [{I_min}, {I_max}] with mu(I) = {target}: {err}") from err


# --------------------------------------------------------------------------------------
# Steady uniform flow on a rough incline (Bagnold profile; GDR MiDi 2004)
# --------------------------------------------------------------------------------------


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
    return _out(_nonnegative(shear_rate, "shear_rate") * d / np.sqrt(_nonnegative(p, "p") / rho_s))


def shear_rate_from_inertial_number(
    I: npt.ArrayLike, p: npt.ArrayLike, d: float, rho_s: float
) -> FloatOrArray:
    """Inverse of :func:`inertial_number`: ``|gammadot| = I sqrt(p / rho_s) / d``."""
    return _out(_nonnegative(I, "I") * np.sqrt(_nonnegative(p, "p") / rho_s) / d)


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
    zz, hh = _array(z, "z"), _array(h, "h")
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
    return _out(buoyant_density(rho_s, phi, rho_ambient) * g * math.cos(theta) * (hh - zz))


def bagnold_shear_stress(
    z: npt.ArrayLike, *, h: npt.ArrayLike, theta: float, rho_s: float, phi: float, g: float,
    rho_ambient: float = 0.0,
) -> FloatOrArray:
    """Shear stress of the steady layer: ``tau = (phi rho_s - rho_ambient) g sin(theta) (h - z)``,
    so that ``tau / p = tan(theta)`` everywhere."""
    p = np.asarray(bagnold_pressure(z, h=h, theta=theta, rho_s=rho_s, phi=phi, g=g,
                                    rho_ambient=rho_ambient))
    return _out(p * math.tan(theta))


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
    return _out(scale * (hh**1.5 - (hh - zz) ** 1.5))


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
    return _out(0.6 * np.asarray(bagnold_surface_velocity(
        h, theta=theta, d=d, rho_s=rho_s, phi=phi, g=g, I_theta=I_theta,
        rho_ambient=rho_ambient)))


# --------------------------------------------------------------------------------------
# Flow rule (Pouliquen, Phys. Fluids 1999)
# --------------------------------------------------------------------------------------


def cap_creep_surface_velocity(*, theta: float, h: float, rho_s: float, phi: float, g: float,
                               eta_max: float, rho_ambient: float = 0.0) -> float:
    """Surface velocity of a layer below atan(mus) held only by the viscosity cap: a
    Newtonian film of viscosity ``eta_max``, ``u(h) = (phi rho_s - rho_ambient) g sin(theta)
    h^2 / (2 eta_max)``."""
    if eta_max <= 0:
        raise ValueError("eta_max must be > 0")
    return buoyant_density(rho_s, phi, rho_ambient) * g * math.sin(theta) * h * h / (2 * eta_max)


def hstop(theta: npt.ArrayLike, theta1: float, theta2: float, L: float) -> FloatOrArray:
    """Deposit thickness ``hstop = L (tan theta2 - tan theta) / (tan theta - tan theta1)``
    for ``theta1 < theta < theta2`` (Pouliquen 1999)."""
    t = np.tan(_array(theta, "theta"))
    if ((t <= math.tan(theta1)) | (t >= math.tan(theta2))).any():
        raise ValueError("hstop is defined for theta1 < theta < theta2 only")
    return _out(L * (math.tan(theta2) - t) / (t - math.tan(theta1)))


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
    return _out(_array(u_mean, "u_mean") / np.sqrt(gn * _nonnegative(h, "h")))


def pouliquen_froude(
    h: npt.ArrayLike, *, theta: npt.ArrayLike, theta1: float, theta2: float, L: float,
    beta: float = 0.136,
) -> FloatOrArray:
    """Flow rule ``Fr = beta h / hstop(theta)`` (Pouliquen 1999; beta = 0.136 for glass beads)."""
    return _out(beta * _array(h, "h") / np.asarray(hstop(theta, theta1, theta2, L)))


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


# --------------------------------------------------------------------------------------
# Confined heap flow with sidewall friction (SSH; Taberlet et al. PRL 2003, Jop et al. JFM 2005)
# --------------------------------------------------------------------------------------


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
    return _out(math.tan(theta) - muw * _array(y, "y") / W)


def ssh_inertial_number(
    y: npt.ArrayLike, *, W: float, theta: float, muw: float, law: FrictionLaw
) -> FloatOrArray:
    """``I(y)`` solving ``mu(I) = tan(theta) - muw y / W``; zero at and below ``hc``."""
    yy = _nonnegative(y, "y")
    hc = ssh_flowing_depth(W, theta, law.mu_static, muw)
    target = np.asarray(ssh_friction(np.minimum(yy, hc), W, theta, muw))
    target = np.maximum(target, law.mu_static)  # rounding at y = hc
    return _out(np.where(yy < hc, np.asarray(law.inverse(target)), 0.0))


def ssh_shear_rate(
    y: npt.ArrayLike, *, W: float, theta: float, muw: float, law: FrictionLaw, d: float,
    rho_s: float, phi: float, g: float, rho_ambient: float = 0.0,
) -> FloatOrArray:
    """``|du/dy| = I(y) sqrt(p / rho_s) / d``, ``p = (phi rho_s - rho_ambient) g cos(theta) y``."""
    yy = _nonnegative(y, "y")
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
    yy = _nonnegative(y, "y")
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
    return _out(np.where(yy >= hc, 0.0, u_knot[np.minimum(idx, knots.size - 1)]))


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


# --------------------------------------------------------------------------------------
# Nonlocal granular fluidity (Kamrin & Koval PRL 2012; Henann & Kamrin PNAS 2013; Kamrin &
# Henann Soft Matter 2015): the rheology nonlocalFluidity (doc/theory.md, nonlocal section)
# --------------------------------------------------------------------------------------

#: Glass beads of Henann & Kamrin (PNAS 2013)
NGF_GLASS_BEADS = {"mus": 0.3819, "mu2": 0.6435, "I0": 0.279, "A": 0.48}


def ngf_b(mus: float, mu2: float, I0: float) -> float:
    """Slope ``b = (mu2 - mus) / I0`` of the linear local law ``mu = mus + b I``."""
    if not mu2 > mus or not I0 > 0:
        raise ValueError("need mu2 > mus and I0 > 0")
    return (mu2 - mus) / I0


def ngf_local_fluidity(
    mu: npt.ArrayLike, *, p: npt.ArrayLike, d: float, rho_s: float, mus: float,
    mu2: float, I0: float, law: str = "linear",
) -> FloatOrArray:
    """Local fluidity ``g_loc = sqrt(p/(rho_s d^2)) I_loc(mu) / mu`` (0 for ``mu <= mus``):
    ``I_loc = (mu - mus)/b`` for ``law="linear"``, ``I0 (mu - mus)/(mu2 - mu)`` for
    ``law="JopPouliquen"`` (Dunatunga & Kamrin JFM 2022; infinite from ``mu2`` on)."""
    m = _array(mu, "mu")
    scale = np.sqrt(_nonnegative(p, "p") / rho_s) / d
    excess = np.maximum(m - mus, 0.0)
    if law == "linear":
        i_loc = excess / ngf_b(mus, mu2, I0)
    elif law == "JopPouliquen":
        with np.errstate(divide="ignore"):
            i_loc = np.where(m < mu2, I0 * excess / np.maximum(mu2 - m, 0.0), np.inf)
    else:
        raise ValueError(f"law must be 'linear' or 'JopPouliquen', not {law!r}")
    return _out(scale * i_loc / m)


def ngf_cooperative_length(mu: npt.ArrayLike, *, A: float, d: float, mus: float) -> FloatOrArray:
    """Cooperative length ``xi = A d / sqrt|mu - mus|``; a zone of constant ``mu < mus``
    next to a flowing one creeps with ``g ~ exp(-z/xi)``."""
    return _out(A * d / np.sqrt(np.abs(_array(mu, "mu") - mus)))


def ngf_h_stop(
    theta: npt.ArrayLike, *, A: float, d: float, mus: float, kappa: float = math.pi / 2,
) -> FloatOrArray:
    """Thickness below which a layer on a rough incline stops: ``h_stop = kappa A d /
    sqrt(tan(theta) - mus)``, the marginal mode of the fluidity equation linearised about
    ``g = 0`` with ``mu = tan(theta)``; ``kappa = pi/2`` for ``g = 0`` at the base and no
    flux at the surface, ``pi`` for ``g = 0`` at both."""
    t = np.tan(_array(theta, "theta"))
    if (t <= mus).any():
        raise ValueError("h_stop is defined for tan(theta) > mus only")
    return _out(kappa * A * d / np.sqrt(t - mus))


def ngf_airy_length(*, A: float, d: float, W: float, mu_w: float) -> float:
    """Length ``l = (A^2 d^2 W / mu_w)^(1/3)`` of the Airy tail of a heap flow between side
    walls, where ``mu = tan(theta) - mu_w y / W`` falls through ``mus`` linearly with depth."""
    if A <= 0 or d <= 0 or W <= 0 or mu_w <= 0:
        raise ValueError("A, d, W and mu_w must be > 0")
    return (A * A * d * d * W / mu_w) ** (1.0 / 3.0)
