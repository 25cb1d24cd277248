"""The run-out of a granular column collapse against its aspect ratio a: the laws of the
quasi-2D channel experiments of Lube et al. (PRE 2005)."""

from __future__ import annotations

import numpy as np

#: Lube et al. (PRE 2005), quasi-2D channels: (L_inf - L0)/L0 = 1.2 a below a = 2.3,
#: 1.9 a^(2/3) beyond
LUBE_BREAK = 2.3


def lube_runout(a: np.ndarray | float) -> np.ndarray:
    """(L_inf - L0)/L0 of the quasi-2D experiments of Lube et al. (2005)."""
    a = np.asarray(a, dtype=float)
    return np.where(a < LUBE_BREAK, 1.2 * a, 1.9 * a ** (2.0 / 3.0))
