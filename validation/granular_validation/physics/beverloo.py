"""Beverloo's law of the discharge of a silo, Q = C rho sqrt(g) (D - k d)^(3/2) (Beverloo,
Leniger & van de Velde, Chem. Eng. Sci. 1961; per unit depth of a 2D silo), and its
least-squares fit over orifices."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class BeverlooFit:
    """Q = C rho sqrt(g) (D − k d)^(3/2): C and k with their standard errors."""

    C: float
    k: float
    C_error: float
    k_error: float

    def Q(self, D: np.ndarray, d: float, rho: float, g: float) -> np.ndarray:
        return self.C * rho * math.sqrt(g) * np.clip(np.asarray(D) - self.k * d, 0, None) ** 1.5


def fit_beverloo(D: np.ndarray, Q: np.ndarray, *, d: float, rho: float, g: float
                 ) -> BeverlooFit:
    """Least-squares C and k of Q = C rho sqrt(g) (D − k d)^(3/2) over orifices ``D`` [m]
    and rates ``Q`` [kg/(s m)] (at least three), with their standard errors."""
    from scipy.optimize import curve_fit

    D, Q = np.asarray(D, dtype=float), np.asarray(Q, dtype=float)
    if D.size < 3 or D.size != Q.size:
        raise ValueError(f"the Beverloo fit needs at least 3 orifices and one Q each, got "
                         f"{D.size} and {Q.size}")
    # In units of d and of rho sqrt(g d^3) both parameters are of order one
    x, y = D / d, Q / (rho * math.sqrt(g) * d ** 1.5)

    def law(x: np.ndarray, C: float, k: float) -> np.ndarray:
        return C * np.clip(x - k, 1e-12, None) ** 1.5

    # A start from the law through the two extremes with k = 0
    (C, k), cov = curve_fit(law, x, y, p0=(float(np.mean(y / x ** 1.5)), 0.0))
    errors = np.sqrt(np.diag(cov)) if np.all(np.isfinite(cov)) else (math.nan, math.nan)
    return BeverlooFit(float(C), float(k), float(errors[0]), float(errors[1]))
