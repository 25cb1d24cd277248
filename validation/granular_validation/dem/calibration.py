"""Calibration of the local rheology from discrete simulations: fits of mu(I) and phi(I).

A plane-shear (or inclined-plane) DEM run gives, in its bulk, steady time series of the
shear stress tau, the pressure P, the solid fraction phi and the shear rate; each run is one
point (I, mu = tau/P, phi) with error bars from its time series (:func:`block_average`).
The points are fitted by

* the friction law of Jop, Forterre & Pouliquen (Nature 2006),
  ``mu(I) = mus + (mu2 - mus) I/(I0 + I)`` (:func:`fit_jop_pouliquen`), or the three-term
  law with the high-I slope ``mu_inf`` of Barker & Gray (JFM 2017) where the high-I data ask
  for it (:func:`fit_extended`);
* the linear dilatancy law ``phi(I) = phi_max - (phi_max - phi_min) I`` (GDR MiDi, Eur. Phys.
  J. E 2004; da Cruz et al., Phys. Rev. E 2005) (:func:`fit_solid_fraction`).

Weighted least squares (scipy.optimize.least_squares) with the points' standard errors;
the parameters' standard errors from the Jacobian, scaled by the reduced chi-square when
it exceeds 1 (the scatter is then larger than the error bars say). The fits are
parametrised so that their constraints hold by construction: mus > 0, mu2 > mus, I0 > 0,
mu_inf >= 0, phi_max in (0, 1].

Error bars of a correlated time series: the mean of contiguous blocks (Flyvbjerg &
Petersen, J. Chem. Phys. 1989), whose standard error no longer grows once the blocks are
longer than the correlation time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt
from scipy.optimize import least_squares

from ..physics.friction import mu_extended, mu_jop

FloatArray = npt.NDArray[np.float64]


#: Upper bounds of the Jop-Pouliquen fit: mu2 - mus and I0 (granularInterFoam accepts
#: mu2 <= 10 and I0 <= 100)
MAX_FRICTION_RISE, MAX_I0 = 5.0, 100.0


@dataclass(frozen=True)
class Fit:
    """A fitted law: its parameters, their standard errors, the fit's reduced chi-square."""

    law: str
    params: dict[str, float]
    errors: dict[str, float]
    reduced_chi2: float
    n_points: int
    residuals: FloatArray = field(repr=False)

    @property
    def at_bound(self) -> bool:
        """The Jop-Pouliquen fit stopped at a bound (the points do not fix mu2 and I0)."""
        p = self.params
        return self.law == "JopPouliquen" and (
            p["mu2"] - p["mus"] >= MAX_FRICTION_RISE * (1 - 1e-6)
            or p["I0"] >= MAX_I0 * (1 - 1e-6))

    def __call__(self, I: npt.ArrayLike) -> FloatArray:
        """The fitted law at I."""
        return np.asarray(evaluate(self.law, I, self.params), dtype=float)

    def as_dict(self) -> dict[str, object]:
        """The fit as the calibration's tables write it (``doc/dem-fits.json``)."""
        return {"law": self.law, "params": self.params, "errors": self.errors,
                "reduced_chi2": self.reduced_chi2, "n_points": self.n_points,
                "at_bound": self.at_bound}

    @classmethod
    def from_dict(cls, d: dict[str, object]) -> "Fit":
        """A fit read back from :meth:`as_dict` (without its residuals)."""
        return cls(str(d["law"]), dict(d["params"]), dict(d["errors"]),  # type: ignore[arg-type]
                   float(d["reduced_chi2"]), int(d["n_points"]), np.array([]))  # type: ignore[arg-type]


def evaluate(law: str, I: npt.ArrayLike, params: dict[str, float]) -> FloatArray:
    """A law by name ("JopPouliquen", "extended", "phiLinear") with its parameters."""
    i = np.asarray(I, dtype=float)
    if law == "JopPouliquen":
        return np.asarray(mu_jop(i, params["mus"], params["mu2"], params["I0"]))
    if law == "extended":
        return np.asarray(mu_extended(i, mus=params["mus"], mu2=params["mu2"],
                                      I0=params["I0"], mu_inf=params["mu_inf"]))
    if law == "phiLinear":
        return params["phi_max"] - (params["phi_max"] - params["phi_min"]) * i
    raise ValueError(f"unknown law {law!r}: JopPouliquen, extended or phiLinear")


def _points(I: npt.ArrayLike, y: npt.ArrayLike, sigma: npt.ArrayLike | None,
            name: str) -> tuple[FloatArray, FloatArray, FloatArray]:
    i, v = np.asarray(I, dtype=float).ravel(), np.asarray(y, dtype=float).ravel()
    if i.size != v.size:
        raise ValueError(f"I and {name} differ in length ({i.size} and {v.size})")
    s = np.ones_like(v) if sigma is None else np.asarray(sigma, dtype=float).ravel()
    if s.size != v.size:
        raise ValueError(f"the errors of {name} differ in length from the points")
    if not (np.isfinite(i).all() and np.isfinite(v).all() and np.isfinite(s).all()):
        raise ValueError(f"I, {name} and their errors must be finite")
    if (i <= 0).any():
        raise ValueError("the inertial numbers must be > 0")
    if (s <= 0).any():
        raise ValueError(f"the errors of {name} must be > 0")
    return i, v, s


def _fit(law: str, names: list[str], to_params, x0: FloatArray, i: FloatArray,
         v: FloatArray, s: FloatArray, weighted: bool,
         upper: FloatArray | None = None) -> Fit:
    """Least squares in the variables x, params = to_params(x); ``upper`` bounds x from
    above (then by the trust-region method, else Levenberg-Marquardt)."""
    def residuals(x: FloatArray) -> FloatArray:
        return (evaluate(law, i, to_params(x)) - v) / s

    n_par = len(x0)
    if i.size <= n_par:
        raise ValueError(f"{law}: {i.size} points cannot fix {n_par} parameters")
    if upper is None:
        result = least_squares(residuals, x0, method="lm", xtol=1e-14, ftol=1e-14,
                               gtol=1e-14, max_nfev=20000)
    else:
        x0 = np.minimum(x0, upper - 1e-6)
        result = least_squares(residuals, x0, method="trf", bounds=(-np.inf, upper),
                               xtol=1e-14, ftol=1e-14, gtol=1e-14, max_nfev=20000)
    if not result.success:
        raise RuntimeError(f"{law}: the fit did not converge ({result.message})")
    chi2 = float(result.fun @ result.fun) / (i.size - n_par)
    # Standard errors of the parameters by the delta method, through the Jacobian of
    # params(x) (finite differences on the smooth transforms)
    jtj = result.jac.T @ result.jac
    cov_x = np.linalg.pinv(jtj)
    scale = chi2 if not weighted else max(chi2, 1.0)
    cov_x = cov_x * scale
    p0 = to_params(result.x)
    jac_p = np.empty((n_par, n_par))
    for k in range(n_par):
        h = 1e-7 * max(1.0, abs(result.x[k]))
        dx = np.zeros(n_par)
        dx[k] = h
        pk = to_params(result.x + dx)
        jac_p[:, k] = [(pk[name] - p0[name]) / h for name in names]
    cov_p = jac_p @ cov_x @ jac_p.T
    errors = {name: float(math.sqrt(max(cov_p[k, k], 0.0))) for k, name in enumerate(names)}
    return Fit(law, {name: float(p0[name]) for name in names}, errors, chi2, int(i.size),
               result.fun * s)


def fit_jop_pouliquen(I: npt.ArrayLike, mu: npt.ArrayLike,
                      sigma: npt.ArrayLike | None = None) -> Fit:
    """mus, mu2 and I0 of Jop et al. (2006) fitted to points (I, mu) with standard errors
    sigma (None: unweighted, errors from the scatter).

    mu2 - mus is bounded by MAX_FRICTION_RISE and I0 by MAX_I0 (the solver's ranges): points
    that do not reach the law's saturation (mu linear in I) would otherwise send both to
    infinity; a fit at a bound says so in ``at_bound``."""
    i, v, s = _points(I, mu, sigma, "mu")

    def to_params(x: FloatArray) -> dict[str, float]:
        mus, dmu, I0 = math.exp(x[0]), math.exp(x[1]), math.exp(x[2])
        return {"mus": mus, "mu2": mus + dmu, "I0": I0}

    mus0 = max(float(v[np.argmin(i)]), 1e-3)
    dmu0 = max(float(v.max()) - mus0, 1e-2)
    x0 = np.log([mus0, dmu0, float(np.median(i))])
    upper = np.array([np.inf, math.log(MAX_FRICTION_RISE), math.log(MAX_I0)])
    return _fit("JopPouliquen", ["mus", "mu2", "I0"], to_params, x0, i, v, s,
                sigma is not None, upper)


def fit_extended(I: npt.ArrayLike, mu: npt.ArrayLike,
                 sigma: npt.ArrayLike | None = None) -> Fit:
    """The three-term law with mu_inf >= 0 (Barker & Gray 2017's upper branch), started
    from the Jop-Pouliquen fit."""
    i, v, s = _points(I, mu, sigma, "mu")
    start = fit_jop_pouliquen(i, v, sigma)

    def to_params(x: FloatArray) -> dict[str, float]:
        mus, dmu, I0 = math.exp(x[0]), math.exp(x[1]), math.exp(x[2])
        return {"mus": mus, "mu2": mus + dmu, "I0": I0, "mu_inf": x[3] ** 2}

    p = start.params
    x0 = np.array([math.log(p["mus"]), math.log(p["mu2"] - p["mus"]), math.log(p["I0"]),
                   0.1])
    return _fit("extended", ["mus", "mu2", "I0", "mu_inf"], to_params, x0, i, v, s,
                sigma is not None)


def fit_solid_fraction(I: npt.ArrayLike, phi: npt.ArrayLike,
                       sigma: npt.ArrayLike | None = None) -> Fit:
    """phi_max and phi_min of the linear law phi = phi_max - (phi_max - phi_min) I (phi_min is
    the extrapolation to I = 1)."""
    i, v, s = _points(I, phi, sigma, "phi")

    def to_params(x: FloatArray) -> dict[str, float]:
        phi_max = 1.0 / (1.0 + math.exp(-x[0]))      # in (0, 1)
        return {"phi_max": phi_max, "phi_min": phi_max - x[1]}

    slope, intercept = np.polyfit(i, v, 1)
    intercept = min(max(float(intercept), 1e-3), 1 - 1e-3)
    x0 = np.array([math.log(intercept / (1 - intercept)), -float(slope)])
    return _fit("phiLinear", ["phi_max", "phi_min"], to_params, x0, i, v, s, sigma is not None)


def block_average(series: npt.ArrayLike, n_blocks: int = 10) -> tuple[float, float]:
    """Mean of a steady, correlated time series and its standard error from n_blocks
    contiguous blocks (the samples left over at the start are dropped)."""
    x = np.asarray(series, dtype=float).ravel()
    if n_blocks < 2:
        raise ValueError("n_blocks must be >= 2")
    if x.size < n_blocks:
        raise ValueError(f"{x.size} samples cannot make {n_blocks} blocks")
    if not np.isfinite(x).all():
        raise ValueError("the series must be finite")
    length = x.size // n_blocks
    blocks = x[x.size - length * n_blocks:].reshape(n_blocks, length).mean(axis=1)
    return float(blocks.mean()), float(blocks.std(ddof=1) / math.sqrt(n_blocks))
