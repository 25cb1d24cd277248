"""Coarse-graining of DEM (LIGGGHTS/LAMMPS) data onto a 1D profile along the normal ``z``.

The layer is periodic in ``x`` and ``y`` with plan area ``A``; every field is averaged over
the plane and smoothed along ``z`` by a kernel ``phi`` of width ``w`` (about one particle
diameter) whose 1D integral is exactly 1 (Goldhirsch, "Stress, stress asymmetry and couple
stress: from discrete particles to continuous fields", Granular Matter 12, 239 (2010);
Weinhart, Thornton, Luding & Bokhove, "From discrete particles to continuum fields near a
boundary", Granular Matter 14, 289 (2012)).

Fields (``z`` a grid point, particle ``i`` of mass ``m_i``, volume ``V_i``, centre ``x_i``,
velocity ``v_i``)::

    rho(z)     = sum_i m_i phi(z - z_i) / A                     density
    phi_s(z)   = sum_i V_i phi(z - z_i) / A                     solid fraction
    p(z)       = sum_i m_i v_i phi(z - z_i) / A                 momentum density
    u(z)       = p(z) / rho(z)                                  velocity (NaN where rho ~ 0)
    sigma_k(z) = - sum_i m_i v'_i (x) v'_i phi(z - z_i) / A     kinetic stress
    sigma_c(z) = - sum_c f_c (x) r_c  L_c(z) / A                contact stress
    sigma      = sigma_k + sigma_c

* ``v'_i = v_i - u(z_i)``, the fluctuation about the coarse-grained velocity *at the
  particle* (``fluctuation="particle"``, the default; ``u(z_i)`` is evaluated exactly by the
  kernel sums at ``z_i``, not interpolated).  ``fluctuation="point"`` uses ``u(z)`` at the
  evaluation point instead (Weinhart et al. 2012), for which
  ``sigma_k = -(sum_i m_i v_i v_i phi / A - rho u u)`` exactly.
* Each contact ``c`` is counted once: ``f_c`` is the force on particle ``i`` exerted by the
  other body, ``r_c = x_i - x_j`` the branch vector from the other body's point ``x_j`` to
  ``x_i``, and ``L_c(z)`` the line integral of the kernel along the branch,
  ``L_c(z) = int_0^1 phi(z - z_j - s (z_i - z_j)) ds
  = [Phi(z - z_j) - Phi(z - z_i)] / (z_i - z_j)``, with ``Phi`` the kernel's cumulative
  integral; for ``z_i = z_j`` exactly it is ``phi(z - z_i)`` (the limit), and for
  ``|z_i - z_j| < 1e-3 w`` it is computed by 3-point Gauss-Legendre quadrature of the
  segment (no cancellation).  ``-f (x) r`` is unchanged when ``i`` and ``j`` are swapped,
  so only the pairing "force on the body at ``x_i``, branch ``x_i - x_j``" matters.
* ``x_j`` is the other particle's centre for particle-particle contacts, **including fixed
  (wall or base) particles**: a contact with a glued base grain contributes along its
  whole branch, also the part inside the base grain.  For a contact with a geometric wall
  (mesh or primitive, no centre) pass the contact point as ``x_j``: the branch then runs
  from the contact point to the particle centre (the boundary term of Weinhart et al.
  2012).  A consequence: in static equilibrium ``d sigma_az / dz = - rho g_a`` holds
  exactly at every ``z`` covered by the particles' branches, which the tests use.
* Periodic images: branch vectors are taken with the minimum-image convention along
  every periodic axis (box lengths given), so a contact across the ``x``/``y`` boundaries
  has its real (short) branch.  ``z`` is never periodic.

Conventions: SI units throughout (whatever consistent units the dump uses; LIGGGHTS
``units si``).  Stresses are **tension positive** (continuum mechanics): a compressed
packing has ``sigma_zz < 0``.  :attr:`Profiles.pressure` is ``p = -tr(sigma)/3`` (positive
in compression) and :attr:`Profiles.shear` is ``tau = sigma_xz``, the ``x``-traction that
the material above a plane ``z = const`` exerts on the material below: positive for a
layer driven toward ``+x`` from above (plane shear with the top wall moving toward
``+x``) or by gravity toward ``+x`` over a base (``d sigma_xz/dz = -rho g sin(theta)``), so
``mu = tau / p`` is positive in both flows.

Kernels (:class:`Kernel`):

* ``"gaussian"``: ``exp(-u^2 / 2 w^2)`` cut at ``|u| = 3 w`` and renormalised so that its
  integral is exactly 1 (standard deviation 0.987 w);
* ``"lucy"``: Lucy's polynomial in 1D, ``5/(4c) (1 + 3|u|/c) (1 - |u|/c)^3`` for ``|u| < c``,
  compactly supported, ``C^2``, cutoff ``c = 2 w`` by default (standard deviation
  ``c sqrt(2/21) = 0.617 w``).

Readers: :func:`read_atom_dump` (``dump custom`` atom files, any column order) and
:func:`read_local_dump` (``dump local`` of ``compute pair/gran/local`` or
``wall/gran/local``).  Both return every frame of the file, tolerate any column order, and
raise :class:`DumpFormatError` naming the file and the missing column.

Limitations: orthogonal boxes only (a triclinic ``BOX BOUNDS xy xz yz`` is refused);
the profile is a plane average, so it assumes statistical homogeneity in ``x`` and ``y``;
rotational (spin) kinetic energy and couple stresses are not computed; the per-snapshot
cost is O(N_grid (N_particles + N_contacts)) plus O(N_particles^2) for
``fluctuation="particle"`` (dense chunked kernel sums: 3-4 s for 10^4 grains, 3 10^4
contacts and 300 grid points on one core).
"""

from __future__ import annotations

from collections.abc import Callable

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal, Mapping, Sequence

import numpy as np
import numpy.typing as npt
import pandas as pd

FloatArray = npt.NDArray[np.float64]
PathLike = str | Path
KernelName = Literal["gaussian", "lucy"]
Fluctuation = Literal["particle", "point"]

#: Gaussian cut at this many widths
GAUSSIAN_CUT = 3.0
#: Lucy cutoff in widths, by default
LUCY_CUTOFF = 2.0
#: Below this |z_i - z_j| / w the branch integral is done by quadrature, not by Phi differences
_SHORT_BRANCH = 1e-3
_GL_NODES = np.array([-math.sqrt(0.6), 0.0, math.sqrt(0.6)])
_GL_WEIGHTS = np.array([5.0, 8.0, 5.0]) / 18.0   # sum to 1: the mean over the segment
_CHUNK = 2_000_000   # kernel evaluations per block


# ---------------------------------------------------------------------------------------
# kernels
# ---------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Kernel:
    """A 1D coarse-graining kernel of width ``width`` with unit integral.

    ``cutoff`` is the support half-width: ``3 w`` for the Gaussian (fixed), ``2 w`` by
    default for Lucy (any ``cutoff > 0`` accepted).
    """

    name: KernelName
    width: float
    cutoff: float = 0.0

    def __post_init__(self) -> None:
        if self.name not in ("gaussian", "lucy"):
            raise ValueError(f"unknown kernel {self.name!r}: 'gaussian' or 'lucy'")
        if not (self.width > 0 and math.isfinite(self.width)):
            raise ValueError(f"kernel width must be finite and > 0, got {self.width}")
        if self.name == "gaussian":
            if self.cutoff not in (0.0, GAUSSIAN_CUT * self.width):
                raise ValueError("the Gaussian kernel is cut at 3 w: do not set its cutoff")
            object.__setattr__(self, "cutoff", GAUSSIAN_CUT * self.width)
        elif self.cutoff == 0.0:
            object.__setattr__(self, "cutoff", LUCY_CUTOFF * self.width)
        elif not self.cutoff > 0:
            raise ValueError(f"Lucy cutoff must be > 0, got {self.cutoff}")

    def phi(self, u: npt.ArrayLike) -> FloatArray:
        """The kernel at offsets ``u`` (1/length)."""
        u = np.asarray(u, dtype=float)
        if self.name == "gaussian":
            w = self.width
            norm = math.sqrt(2.0 * math.pi) * w * math.erf(GAUSSIAN_CUT / math.sqrt(2.0))
            return np.where(np.abs(u) < self.cutoff, np.exp(-0.5 * (u / w) ** 2) / norm, 0.0)
        c = self.cutoff
        x = np.minimum(np.abs(u) / c, 1.0)
        return 5.0 / (4.0 * c) * (1.0 + 3.0 * x) * (1.0 - x) ** 3

    def cdf(self, u: npt.ArrayLike) -> FloatArray:
        """``Phi(u) = int_{-inf}^u phi``: 0 below ``-cutoff``, exactly 1 above ``cutoff``."""
        u = np.asarray(u, dtype=float)
        if self.name == "gaussian":
            from scipy.special import erf
            uc = np.clip(u, -self.cutoff, self.cutoff)
            return 0.5 + 0.5 * erf(uc / (math.sqrt(2.0) * self.width)) \
                / math.erf(GAUSSIAN_CUT / math.sqrt(2.0))
        x = np.clip(u / self.cutoff, -1.0, 1.0)
        a = np.abs(x)
        # int_0^a (5/4)(1 + 3t)(1 - t)^3 dt = (5/4)(a - 2a^3 + 2a^4 - 3a^5/5)
        half = 1.25 * (a - 2.0 * a ** 3 + 2.0 * a ** 4 - 0.6 * a ** 5)
        return 0.5 + np.sign(x) * half

    def segment_mean(self, ua: FloatArray, ub: FloatArray) -> FloatArray:
        """Mean of ``phi`` over the segment between ``ua`` and ``ub`` (element-wise).

        ``(Phi(ua) - Phi(ub)) / (ua - ub)``; exactly ``phi(ua)`` when ``ua == ub``, and 3-point
        Gauss-Legendre when ``|ua - ub| < 1e-3 w`` (relative error ~1e-18 there).
        """
        ua = np.asarray(ua, dtype=float)
        ub = np.asarray(ub, dtype=float)
        delta = ua - ub
        short = np.abs(delta) < _SHORT_BRANCH * self.width
        safe = np.where(short, 1.0, delta)
        long_mean = (self.cdf(ua) - self.cdf(ub)) / safe
        mid, half = 0.5 * (ua + ub), 0.5 * delta
        short_mean = sum(wk * self.phi(mid + xk * half) for xk, wk in zip(_GL_NODES, _GL_WEIGHTS))
        return np.where(delta == 0.0, self.phi(ua), np.where(short, short_mean, long_mean))


def make_kernel(name: KernelName, width: float, cutoff: float | None = None) -> Kernel:
    """A :class:`Kernel`; ``cutoff`` only for Lucy (default ``2 w``)."""
    return Kernel(name, float(width), 0.0 if cutoff is None else float(cutoff))


# ---------------------------------------------------------------------------------------
# kernel sums
# ---------------------------------------------------------------------------------------

def _as_points(name: str, values: npt.ArrayLike, n: int | None = None, dim: int = 3) -> FloatArray:
    a = np.asarray(values, dtype=float)
    if a.ndim == 1 and dim == 1:
        a = a[:, None]
    if a.ndim != 2 or a.shape[1] != dim:
        raise ValueError(f"{name} must have shape (n, {dim}), got {a.shape}")
    if n is not None and a.shape[0] != n:
        raise ValueError(f"{name} has {a.shape[0]} rows, expected {n}")
    if not np.isfinite(a).all():
        raise ValueError(f"{name} contains NaN or inf")
    return a


def _grid(z: npt.ArrayLike) -> FloatArray:
    g = np.asarray(z, dtype=float).ravel()
    if g.size == 0 or not np.isfinite(g).all():
        raise ValueError("the z grid must be non-empty and finite")
    return g


def _chunked(targets: FloatArray, n_sources: int, n_columns: int,
             block: Callable[[FloatArray], FloatArray]) -> FloatArray:
    """``block(t)`` (rows of the targets t) over the targets in chunks of at most _CHUNK
    kernel values, stacked."""
    out = np.zeros((targets.size, n_columns))
    if n_sources == 0:
        return out
    step = max(1, _CHUNK // n_sources)
    for start in range(0, targets.size, step):
        out[start:start + step] = block(targets[start:start + step])
    return out


def _kernel_sum(kernel: Kernel, targets: FloatArray, sources: FloatArray,
                weights: FloatArray) -> FloatArray:
    """``out[t, k] = sum_s weights[s, k] phi(targets[t] - sources[s])``."""
    return _chunked(targets, sources.size, weights.shape[1],
                    lambda t: kernel.phi(t[:, None] - sources[None, :]) @ weights)


def _segment_sum(kernel: Kernel, targets: FloatArray, za: FloatArray, zb: FloatArray,
                 weights: FloatArray) -> FloatArray:
    """``out[t, k] = sum_c weights[c, k] * mean of phi(targets[t] - z)`` over z in [zb_c, za_c]."""
    return _chunked(targets, za.size, weights.shape[1],
                    lambda t: kernel.segment_mean(t[:, None] - za[None, :],
                                                  t[:, None] - zb[None, :]) @ weights)


def minimum_image(d: npt.ArrayLike, box_lengths: Sequence[float | None] | None) -> FloatArray:
    """Separation vectors ``d`` (n, 3) folded into ``[-L/2, L/2)`` along each periodic axis.

    ``box_lengths`` = ``(Lx, Ly, Lz)`` with ``None`` (or 0) for a non-periodic axis;
    ``None`` altogether: no folding.
    """
    d = np.array(d, dtype=float, copy=True)
    if box_lengths is None:
        return d
    if len(box_lengths) != 3:
        raise ValueError(f"box_lengths must have 3 entries, got {box_lengths!r}")
    for axis, length in enumerate(box_lengths):
        if length:
            if length < 0:
                raise ValueError(f"box length {length} along axis {axis} is negative")
            d[..., axis] -= length * np.floor(d[..., axis] / length + 0.5)
    return d


# ---------------------------------------------------------------------------------------
# fields
# ---------------------------------------------------------------------------------------

@dataclass
class Profiles:
    """Coarse-grained profiles on the grid ``z`` (n points); tension-positive stresses."""

    z: FloatArray
    density: FloatArray                 # (n,)   kg/m^3
    solid_fraction: FloatArray          # (n,)   -
    momentum: FloatArray                # (n, 3) kg/(m^2 s)
    velocity: FloatArray                # (n, 3) m/s, NaN where density < rho_floor
    kinetic_stress: FloatArray          # (n, 3, 3) Pa
    contact_stress: FloatArray          # (n, 3, 3) Pa
    meta: dict[str, object] = field(default_factory=dict)

    @property
    def stress(self) -> FloatArray:
        """Total stress ``sigma_k + sigma_c`` (n, 3, 3), tension positive."""
        return self.kinetic_stress + self.contact_stress

    @property
    def pressure(self) -> FloatArray:
        """``p = -tr(sigma) / 3`` (positive in compression)."""
        return -np.trace(self.stress, axis1=1, axis2=2) / 3.0

    @property
    def shear(self) -> FloatArray:
        """``tau = sigma_xz``: x-traction of the material above ``z`` on the material below."""
        return self.stress[:, 0, 2]

    @property
    def friction(self) -> FloatArray:
        """``mu = tau / p`` (NaN where ``p <= 0``)."""
        p = self.pressure
        return np.where(p > 0, self.shear / np.where(p > 0, p, 1.0), np.nan)

    def frame(self) -> pd.DataFrame:
        """The profiles as one table: z, rho, phi_s, u_x.., sigma_xx.., p, tau."""
        cols: dict[str, FloatArray] = {"z": self.z, "rho": self.density,
                                       "phi_s": self.solid_fraction}
        for k, a in enumerate("xyz"):
            cols[f"u_{a}"] = self.velocity[:, k]
        sigma = self.stress
        for i, a in enumerate("xyz"):
            for j, b in enumerate("xyz"):
                if j >= i:
                    cols[f"sigma_{a}{b}"] = sigma[:, i, j]
        cols["p"] = self.pressure
        cols["tau"] = self.shear
        return pd.DataFrame(cols)


def _masses(masses: npt.ArrayLike, n: int) -> FloatArray:
    m = np.asarray(masses, dtype=float).ravel()
    if m.size != n:
        raise ValueError(f"{m.size} masses for {n} particles")
    if not (np.isfinite(m).all() and (m > 0).all()):
        raise ValueError("masses must be finite and > 0")
    return m


def _area(area: float) -> float:
    if not (area > 0 and math.isfinite(area)):
        raise ValueError(f"plan area must be finite and > 0, got {area}")
    return float(area)


def density_profile(z: npt.ArrayLike, positions: npt.ArrayLike, masses: npt.ArrayLike,
                    area: float, kernel: Kernel) -> FloatArray:
    """``rho(z) = sum_i m_i phi(z - z_i) / A``."""
    x = _as_points("positions", positions)
    m = _masses(masses, x.shape[0])
    return _kernel_sum(kernel, _grid(z), x[:, 2], m[:, None])[:, 0] / _area(area)


def solid_fraction_profile(z: npt.ArrayLike, positions: npt.ArrayLike, radii: npt.ArrayLike,
                           area: float, kernel: Kernel) -> FloatArray:
    """``phi_s(z) = sum_i (4/3) pi r_i^3 phi(z - z_i) / A``."""
    x = _as_points("positions", positions)
    r = np.asarray(radii, dtype=float).ravel()
    if r.size != x.shape[0] or not (np.isfinite(r).all() and (r > 0).all()):
        raise ValueError("radii must be finite, > 0, one per particle")
    vol = 4.0 / 3.0 * math.pi * r ** 3
    return _kernel_sum(kernel, _grid(z), x[:, 2], vol[:, None])[:, 0] / _area(area)


def _velocity(rho: FloatArray, mom: FloatArray, rho_floor: float) -> FloatArray:
    ok = rho > rho_floor
    return np.where(ok[:, None], mom / np.where(ok, rho, 1.0)[:, None], np.nan)


def _moving_particles(z: npt.ArrayLike, positions: npt.ArrayLike, velocities: npt.ArrayLike,
                      masses: npt.ArrayLike, area: float
                      ) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, float]:
    """The grid, positions, velocities, masses and plan area, checked."""
    x = _as_points("positions", positions)
    n = x.shape[0]
    return (_grid(z), x, _as_points("velocities", velocities, n), _masses(masses, n),
            _area(area))


def kinetic_stress_profile(z: npt.ArrayLike, positions: npt.ArrayLike, velocities: npt.ArrayLike,
                           masses: npt.ArrayLike, area: float, kernel: Kernel,
                           fluctuation: Fluctuation = "particle") -> FloatArray:
    """``sigma_k(z) = -sum_i m_i v'_i (x) v'_i phi(z - z_i) / A`` (n, 3, 3).

    ``fluctuation="particle"``: ``v'_i = v_i - u(z_i)``, ``u(z_i)`` from the kernel sums at
    ``z_i`` (always defined: ``rho(z_i) >= m_i phi(0) / A > 0``); ``"point"``: ``v'_i = v_i
    - u(z)``, i.e. ``-(sum m v v phi / A - rho u u)`` (0 where ``rho`` vanishes).
    """
    zg, x, v, m, A = _moving_particles(z, positions, velocities, masses, area)
    n = x.shape[0]
    if fluctuation == "particle":
        zi = x[:, 2]
        sums = _kernel_sum(kernel, zi, zi, np.column_stack([m, m[:, None] * v]))
        vp = v - sums[:, 1:] / sums[:, :1]
        outer = (m[:, None, None] * vp[:, :, None] * vp[:, None, :]).reshape(n, 9)
        return -_kernel_sum(kernel, zg, zi, outer).reshape(-1, 3, 3) / A
    if fluctuation == "point":
        outer = (m[:, None, None] * v[:, :, None] * v[:, None, :]).reshape(n, 9)
        sums = _kernel_sum(kernel, zg, x[:, 2], np.column_stack([m, m[:, None] * v, outer])) / A
        rho, mom, flux = sums[:, 0], sums[:, 1:4], sums[:, 4:].reshape(-1, 3, 3)
        safe = np.where(rho > 0, rho, 1.0)
        convective = mom[:, :, None] * mom[:, None, :] / safe[:, None, None]
        return -(flux - np.where(rho[:, None, None] > 0, convective, 0.0))
    raise ValueError(f"fluctuation must be 'particle' or 'point', got {fluctuation!r}")


def branch_vectors(x_i: npt.ArrayLike, x_j: npt.ArrayLike,
                   box_lengths: Sequence[float | None] | None = None) -> FloatArray:
    """``r = x_i - x_j`` with the minimum-image convention along the periodic axes."""
    a = _as_points("x_i", x_i)
    b = _as_points("x_j", x_j, a.shape[0])
    return minimum_image(a - b, box_lengths)


def contact_stress_profile(z: npt.ArrayLike, x_i: npt.ArrayLike, x_j: npt.ArrayLike,
                           forces: npt.ArrayLike, area: float, kernel: Kernel,
                           box_lengths: Sequence[float | None] | None = None) -> FloatArray:
    """``sigma_c(z) = -sum_c f_c (x) r_c L_c(z) / A`` (n, 3, 3), tension positive.

    One row per contact: ``forces`` the force on the body at ``x_i`` from the body at
    ``x_j`` (a particle centre, a fixed particle's centre, or a wall's contact point),
    ``r_c = x_i - x_j`` by the minimum image (``box_lengths``, see :func:`minimum_image`),
    and ``L_c(z)`` the line integral of the kernel along the branch (module docstring).
    """
    zg = _grid(z)
    a = _as_points("x_i", x_i)
    nc = a.shape[0]
    f = _as_points("forces", forces, nc)
    r = branch_vectors(a, x_j, box_lengths)
    if box_lengths is not None and box_lengths[2]:
        raise ValueError("z is the profile direction and cannot be periodic")
    zi = a[:, 2]
    zj = zi - r[:, 2]      # the other end of the (unfolded) branch
    weights = -(f[:, :, None] * r[:, None, :]).reshape(nc, 9)
    return _segment_sum(kernel, zg, zi, zj, weights).reshape(-1, 3, 3) / _area(area)


def repulsive_fraction(x_i: npt.ArrayLike, x_j: npt.ArrayLike, forces: npt.ArrayLike,
                       box_lengths: Sequence[float | None] | None = None) -> float:
    """Fraction of contacts with ``f . (x_i - x_j) > 0``: about 1 for non-cohesive grains.

    A value near 0 means the forces are those on the *other* body: negate them.
    """
    r = branch_vectors(x_i, x_j, box_lengths)
    f = _as_points("forces", forces, r.shape[0])
    if r.shape[0] == 0:
        return math.nan
    return float(np.mean(np.einsum("ij,ij->i", f, r) > 0))


def coarse_grain(z: npt.ArrayLike, positions: npt.ArrayLike, velocities: npt.ArrayLike,
                 masses: npt.ArrayLike, radii: npt.ArrayLike, area: float, kernel: Kernel,
                 contact_x_i: npt.ArrayLike | None = None,
                 contact_x_j: npt.ArrayLike | None = None,
                 contact_forces: npt.ArrayLike | None = None,
                 box_lengths: Sequence[float | None] | None = None,
                 fluctuation: Fluctuation = "particle",
                 rho_floor: float | None = None) -> Profiles:
    """All the profiles of one snapshot.

    ``positions``, ``velocities`` (N, 3), ``masses``, ``radii`` (N,): the particles that
    carry mass (usually the mobile ones; fixed base grains may be left out or included
    at will).  ``contact_*`` (Nc, 3): every contact once, see :func:`contact_stress_profile`
    (contacts with fixed grains and walls included).  ``rho_floor``: velocity is NaN where
    ``rho <= rho_floor`` (default ``1e-9 max(rho)``).
    """
    zg, x, v, m, A = _moving_particles(z, positions, velocities, masses, area)
    n = x.shape[0]
    sums = _kernel_sum(kernel, zg, x[:, 2], np.column_stack([m, m[:, None] * v])) / A
    rho, mom = sums[:, 0], sums[:, 1:]
    floor = 1e-9 * float(rho.max(initial=0.0)) if rho_floor is None else float(rho_floor)
    phis = solid_fraction_profile(zg, x, radii, A, kernel)
    sk = kinetic_stress_profile(zg, x, v, m, A, kernel, fluctuation)
    given = [c is not None for c in (contact_x_i, contact_x_j, contact_forces)]
    if any(given) and not all(given):
        raise ValueError("give contact_x_i, contact_x_j and contact_forces together")
    if all(given):
        sc = contact_stress_profile(zg, contact_x_i, contact_x_j, contact_forces, A, kernel,
                                    box_lengths)
    else:
        sc = np.zeros_like(sk)
    return Profiles(zg, rho, phis, mom, _velocity(rho, mom, floor), sk, sc,
                    meta={"kernel": kernel.name, "width": kernel.width, "cutoff": kernel.cutoff,
                          "area": A, "fluctuation": fluctuation,
                          "n_particles": n, "n_contacts": 0 if not all(given)
                          else int(np.asarray(contact_forces).shape[0])})


# ---------------------------------------------------------------------------------------
# LIGGGHTS / LAMMPS text dumps
# ---------------------------------------------------------------------------------------

class DumpFormatError(ValueError):
    """A dump file that cannot be read; the message names the file (and the column)."""


@dataclass
class DumpFrame:
    """One frame of a dump: the timestep, the box and the table of rows."""

    path: Path
    timestep: int
    bounds: FloatArray               # (3, 2) lo, hi
    periodic: tuple[bool, bool, bool]
    data: pd.DataFrame

    @property
    def box_lengths(self) -> tuple[float | None, float | None, float | None]:
        """Box lengths along the periodic axes, None along the others."""
        L = self.bounds[:, 1] - self.bounds[:, 0]
        return tuple(float(L[k]) if self.periodic[k] else None for k in range(3))  # type: ignore[return-value]

    @property
    def area(self) -> float:
        """Plan area ``Lx Ly`` of the box."""
        L = self.bounds[:, 1] - self.bounds[:, 0]
        return float(L[0] * L[1])

    def array(self, *columns: str) -> FloatArray:
        """The named columns as an (n, len(columns)) float array."""
        return self.data.loc[:, list(columns)].to_numpy(dtype=float)


#: Columns an atom dump must have (``read_atom_dump``'s default)
ATOM_COLUMNS = ("id", "type", "x", "y", "z", "vx", "vy", "vz", "radius", "mass")


def _frames(path: Path, data_item: str) -> list[tuple[int, FloatArray, tuple[bool, bool, bool],
                                                      list[str], list[str]]]:
    """Split a dump into frames: (timestep, bounds, periodic, column names, data lines)."""
    try:
        lines = path.read_text().splitlines()
    except OSError as exc:
        raise DumpFormatError(f"{path}: cannot read ({exc})") from exc
    count_items = {"ATOMS": "NUMBER OF ATOMS", "ENTRIES": "NUMBER OF ENTRIES"}
    frames = []
    k = 0
    n_lines = len(lines)

    def fail(msg: str) -> DumpFormatError:
        return DumpFormatError(f"{path}: line {k + 1}: {msg}")

    while k < n_lines:
        if not lines[k].strip():
            k += 1
            continue
        if not lines[k].startswith("ITEM: TIMESTEP"):
            raise fail(f"expected 'ITEM: TIMESTEP', found {lines[k]!r}")
        try:
            timestep = int(lines[k + 1].split()[0])
        except (IndexError, ValueError):
            raise fail("missing or non-integer timestep") from None
        k += 2
        count: int | None = None
        bounds = np.full((3, 2), np.nan)
        periodic = (False, False, False)
        while k < n_lines and not lines[k].startswith(f"ITEM: {data_item}"):
            line = lines[k]
            if line.startswith("ITEM: TIMESTEP"):
                raise fail(f"frame of timestep {timestep} has no 'ITEM: {data_item}' section")
            if line.startswith(f"ITEM: {count_items[data_item]}"):
                try:
                    count = int(lines[k + 1].split()[0])
                except (IndexError, ValueError):
                    raise fail("missing or non-integer count") from None
                k += 2
            elif line.startswith("ITEM: BOX BOUNDS"):
                flags = line.split()[3:]
                if any(f in ("xy", "xz", "yz") for f in flags):
                    raise fail("triclinic box: only orthogonal boxes are supported")
                if len(flags) != 3:
                    raise fail(f"BOX BOUNDS needs 3 boundary flags, found {flags}")
                periodic = tuple(f == "pp" for f in flags)  # type: ignore[assignment]
                try:
                    bounds = np.array([[float(t) for t in lines[k + 1 + a].split()[:2]]
                                       for a in range(3)])
                except (IndexError, ValueError):
                    raise fail("BOX BOUNDS needs three lines 'lo hi'") from None
                k += 4
            elif line.startswith("ITEM:"):
                raise fail(f"unexpected section {line!r}")
            else:
                raise fail(f"unexpected line {line!r}")
        if k >= n_lines:
            raise fail(f"frame of timestep {timestep} has no 'ITEM: {data_item}' section")
        if count is None:
            raise fail(f"frame of timestep {timestep} has no 'ITEM: {count_items[data_item]}'")
        if np.isnan(bounds).any():
            raise fail(f"frame of timestep {timestep} has no 'ITEM: BOX BOUNDS'")
        columns = lines[k].split()[2:]
        if len(set(columns)) != len(columns):
            raise fail(f"repeated column names in {columns}")
        rows = lines[k + 1:k + 1 + count]
        if len(rows) < count:
            raise fail(f"truncated: {len(rows)} of {count} rows of timestep {timestep}")
        frames.append((timestep, bounds, periodic, columns, rows))
        k += 1 + count
    if not frames:
        raise DumpFormatError(f"{path}: empty dump")
    return frames


def _table(path: Path, timestep: int, columns: list[str], rows: list[str]) -> pd.DataFrame:
    ncol = len(columns)
    tokens = " ".join(rows).split()
    if len(tokens) != ncol * len(rows) or any(len(r.split()) != ncol for r in rows):
        bad = next(i for i, r in enumerate(rows) if len(r.split()) != ncol)
        raise DumpFormatError(f"{path}: timestep {timestep}: row {bad + 1} has "
                              f"{len(rows[bad].split())} values for {ncol} columns")
    try:
        values = np.array(tokens, dtype=float).reshape(len(rows), ncol)
    except ValueError as exc:
        raise DumpFormatError(f"{path}: timestep {timestep}: non-numeric value ({exc})") from None
    if not np.isfinite(values).all():
        raise DumpFormatError(f"{path}: timestep {timestep}: NaN or inf values")
    return pd.DataFrame(values, columns=columns)


def _require(path: Path, available: Sequence[str], required: Sequence[str], what: str) -> None:
    for name in required:
        if name not in available:
            raise DumpFormatError(f"{path}: required column {name!r} missing from the {what} "
                                  f"(columns: {' '.join(available)})")


def read_atom_dump(path: PathLike, required: Sequence[str] = ATOM_COLUMNS) -> list[DumpFrame]:
    """Every frame of a ``dump custom`` atom file, columns in any order.

    Each frame's ``data`` holds all the file's columns (floats; ``id`` and ``type`` as
    integers).  Raises :class:`DumpFormatError` naming the file and the first missing
    ``required`` column, or a malformed line.
    """
    p = Path(path)
    out = []
    for timestep, bounds, periodic, columns, rows in _frames(p, "ATOMS"):
        _require(p, columns, required, "ATOMS header")
        data = _table(p, timestep, columns, rows)
        for name in ("id", "type"):
            if name in data:
                data[name] = data[name].astype(np.int64)
        out.append(DumpFrame(p, timestep, bounds, periodic, data))
    return out


#: Canonical names of the contact columns :func:`read_local_dump` produces
LOCAL_POSITIONS = ("x1", "y1", "z1", "x2", "y2", "z2")
LOCAL_IDS = ("id1", "id2")
LOCAL_FORCE = ("fx", "fy", "fz")
LOCAL_CONTACT_POINT = ("cx", "cy", "cz")


def read_local_dump(path: PathLike, columns: Mapping[str, str] | None = None) -> list[DumpFrame]:
    """Every frame of a ``dump local`` file of ``compute pair/gran/local`` contacts.

    ``columns`` maps the canonical names (``x1 y1 z1 x2 y2 z2``, ``id1 id2``,
    ``fx fy fz`` -- the force on particle 1 from particle 2 --, optional ``cx cy cz``
    contact point) to the file's header names, e.g. ``{"fx": "c_pgl[10]", ...}`` (LIGGGHTS
    names local columns ``c_<compute>[k]``, k following the compute's keyword list as
    documented for ``compute pair/gran/local``).  Header names that already are canonical
    need no mapping.  Required: the force and either both particles' positions or both
    ids; raises :class:`DumpFormatError` naming the file and the missing column.
    The returned ``data`` has the canonical names (other columns are kept as they are).
    """
    p = Path(path)
    mapping = dict(columns or {})
    unknown = set(mapping) - set(LOCAL_POSITIONS + LOCAL_IDS + LOCAL_FORCE + LOCAL_CONTACT_POINT)
    if unknown:
        raise ValueError(f"unknown canonical contact column(s) {sorted(unknown)}")
    out = []
    for timestep, bounds, periodic, header, rows in _frames(p, "ENTRIES"):
        missing_src = [src for src in mapping.values() if src not in header]
        if missing_src:
            raise DumpFormatError(f"{p}: required column {missing_src[0]!r} missing from the "
                                  f"ENTRIES header (columns: {' '.join(header)})")
        rename = {src: canon for canon, src in mapping.items()}
        names = [rename.get(h, h) for h in header]
        if len(set(names)) != len(names):
            raise DumpFormatError(f"{p}: column mapping gives repeated names {names}")
        _require(p, names, LOCAL_FORCE, "ENTRIES header")
        if not all(c in names for c in LOCAL_POSITIONS):
            if not all(c in names for c in LOCAL_IDS):
                first = next(c for c in LOCAL_POSITIONS if c not in names)
                raise DumpFormatError(f"{p}: required column {first!r} missing from the ENTRIES "
                                      f"header, and no 'id1'/'id2' to find the positions "
                                      f"(columns: {' '.join(names)})")
        data = _table(p, timestep, names, rows)
        for name in LOCAL_IDS:
            if name in data:
                data[name] = data[name].astype(np.int64)
        out.append(DumpFrame(p, timestep, bounds, periodic, data))
    return out


def contact_arrays(contacts: DumpFrame, atoms: DumpFrame | None = None
                   ) -> tuple[FloatArray, FloatArray, FloatArray]:
    """``(x_i, x_j, f)`` (Nc, 3) of a local frame, ready for :func:`contact_stress_profile`.

    Positions from the local dump when it has them, else looked up by ``id1``/``id2`` in
    ``atoms`` (same timestep required).  ``x_j`` is the contact point instead of
    particle 2's centre for rows whose ``id2`` is not an atom of ``atoms`` (a wall contact
    of ``wall/gran/local``), which needs the ``cx cy cz`` columns.
    """
    d = contacts.data
    f = contacts.array(*LOCAL_FORCE)
    if all(c in d for c in LOCAL_POSITIONS):
        return contacts.array("x1", "y1", "z1"), contacts.array("x2", "y2", "z2"), f
    if atoms is None:
        raise DumpFormatError(f"{contacts.path}: no positions in the local dump: pass the atom "
                              f"frame of timestep {contacts.timestep}")
    if atoms.timestep != contacts.timestep:
        raise ValueError(f"atom frame of timestep {atoms.timestep} for contacts of timestep "
                         f"{contacts.timestep}")
    index = pd.Series(np.arange(len(atoms.data)), index=atoms.data["id"].to_numpy())
    xyz = atoms.array("x", "y", "z")
    id1, id2 = d["id1"].to_numpy(), d["id2"].to_numpy()
    if not np.isin(id1, index.index).all():
        bad = id1[~np.isin(id1, index.index)][0]
        raise DumpFormatError(f"{contacts.path}: id1 {bad} is not in {atoms.path}")
    x_i = xyz[index.loc[id1].to_numpy()]
    known = np.isin(id2, index.index)
    x_j = np.empty_like(x_i)
    x_j[known] = xyz[index.loc[id2[known]].to_numpy()]
    if (~known).any():
        if not all(c in d for c in LOCAL_CONTACT_POINT):
            raise DumpFormatError(f"{contacts.path}: id2 {id2[~known][0]} is not an atom and "
                                  f"there is no contact point column 'cx'")
        x_j[~known] = contacts.array(*LOCAL_CONTACT_POINT)[~known]
    return x_i, x_j, f


def coarse_grain_frames(atoms: DumpFrame, contacts: DumpFrame | None, z: npt.ArrayLike,
                        kernel: Kernel, fixed_types: Sequence[int] = (),
                        fluctuation: Fluctuation = "particle") -> Profiles:
    """Profiles of one atom frame and its contacts; particles of ``fixed_types`` carry no
    mass in the profiles but their contacts count (along the whole branch)."""
    mobile = ~atoms.data["type"].isin(list(fixed_types)).to_numpy()
    sel = atoms.data[mobile]
    args: dict[str, object] = {}
    if contacts is not None:
        x_i, x_j, f = contact_arrays(contacts, atoms)
        args = {"contact_x_i": x_i, "contact_x_j": x_j, "contact_forces": f}
    return coarse_grain(z, sel[["x", "y", "z"]].to_numpy(float),
                        sel[["vx", "vy", "vz"]].to_numpy(float), sel["mass"].to_numpy(float),
                        sel["radius"].to_numpy(float), atoms.area, kernel,
                        box_lengths=atoms.box_lengths, fluctuation=fluctuation,
                        **args)  # type: ignore[arg-type]
