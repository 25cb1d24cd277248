"""Coarse-graining of a DEM channel onto its cross-section: fields of ``(y, z)`` averaged
along the periodic flow direction ``x``, with the full stress and strain-rate tensors.

The 1D profiles of :mod:`granular_validation.dem.coarse_graining` average over a periodic
plane; a channel between walls is periodic along ``x`` only, so its fields depend on the
position across the width ``y`` and on the height ``z``.  With an isotropic 2D Gaussian
``G(q) = exp(-|q|^2 / 2w^2) / (2 pi w^2)`` of the cross-section coordinates ``q = (y,
z)`` and the period ``Lx`` (Goldhirsch, Granular Matter 12, 239, 2010; Weinhart et al.,
Granular Matter 14, 289, 2012)::

    rho(q)     = sum_i m_i G(q - q_i) / Lx
    phi_s(q)   = sum_i V_i G(q - q_i) / Lx
    u(q)       = sum_i m_i v_i G(q - q_i) / Lx / rho(q)
    sigma_k(q) = - sum_i m_i v'_i (x) v'_i G(q - q_i) / Lx,   v'_i = v_i - u(q_i)
    sigma_c(q) = - sum_c f_c (x) r_c L_c(q) / Lx

``r_c = x_i - x_j`` is the 3D branch vector (minimum image along ``x``) and ``L_c`` the
kernel's mean over the branch's projection on the cross-section, in closed form: with
``a`` and ``b = a + l t`` the projected ends, ``q|| = (q - a).t`` and ``q_perp`` the
distance to the line, ``L = exp(-q_perp^2/2w^2)/(2 pi w^2) * w sqrt(2 pi)/l *
[Phi(q||/w) - Phi((q|| - l)/w)]`` (``Phi`` the normal distribution), and ``G`` at the
midpoint for a branch shorter than ``1e-3 w`` in the section.  The kernel is not cut, so
mass and momentum are conserved exactly over the plane.  Contacts with the flat side
walls are branches from the contact point on the wall, ``(x_i, 0 or W, z_i)``, to the
grain's centre, with the force the wall fix stored (``store_force``); a glued base grain
counts as a particle (its contacts along the whole branch), as in the 1D profiles.

A frame's fields are summed on the grid; the section (:class:`Section`) is the time
average of the frames over the steady window, with the velocity the averaged momentum
over the averaged density, the stress's symmetric part, the grains' volume flux
``sum_i V_i v_x,i / Lx`` exact (not from the grid), and the derived measures (:mod:`granular_validation.core.tensors`)
taken on the averaged fields, and on five blocks of frames for their standard errors.
"""

from __future__ import annotations

import math
import os
import warnings
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np
import numpy.typing as npt
from scipy.special import ndtr

from ..core import tensors
from . import coarse_graining as cg

FloatArray = npt.NDArray[np.float64]

#: Kernel evaluations per block of grid points (memory)
_CHUNK = 4_000_000
#: Below this projected length / w a branch is a point (its midpoint)
_SHORT = 1e-3
#: Blocks of frames for the standard errors
N_BLOCKS = 5


def kernel_2d(w: float, qy: FloatArray, qz: FloatArray) -> FloatArray:
    """``G`` of the offsets ``(qy, qz)``."""
    return np.exp(-(qy * qy + qz * qz) / (2.0 * w * w)) / (2.0 * math.pi * w * w)


def segment_kernel(w: float, gy: FloatArray, gz: FloatArray, ay: FloatArray, az: FloatArray,
                   by: FloatArray, bz: FloatArray) -> FloatArray:
    """The mean of ``G(g - a - s (b - a))`` over ``s`` in [0, 1], for grid points ``g``
    (shape (n, 1)) and segments ``a -> b`` (shape (1, m)): the closed form of the module's
    docstring."""
    ey, ez = by - ay, bz - az
    length = np.hypot(ey, ez)
    short = length < _SHORT * w
    safe = np.where(short, 1.0, length)
    ty, tz = ey / safe, ez / safe
    qy, qz = gy - ay, gz - az
    par = qy * ty + qz * tz
    perp2 = np.maximum(qy * qy + qz * qz - par * par, 0.0)
    along = (ndtr(par / w) - ndtr((par - safe) / w)) * (w * math.sqrt(2.0 * math.pi) / safe)
    out = np.exp(-perp2 / (2.0 * w * w)) / (2.0 * math.pi * w * w) * along
    if short.any():
        mid = kernel_2d(w, gy - 0.5 * (ay + by), gz - 0.5 * (az + bz))
        out = np.where(short, mid, out)
    return out


def _blocks(n_grid: int, n_src: int) -> list[slice]:
    step = max(1, _CHUNK // max(n_src, 1))
    return [slice(k, min(k + step, n_grid)) for k in range(0, n_grid, step)]


@dataclass
class FrameFields:
    """One frame summed on the grid (``(nz, ny)`` leading shape): mass, volume and
    momentum densities, kinetic and contact stress."""

    rho: FloatArray
    phi: FloatArray
    momentum: FloatArray        # (nz, ny, 3)
    kinetic: FloatArray         # (nz, ny, 3, 3)
    contact: FloatArray         # (nz, ny, 3, 3)
    flux: float = math.nan      # the grains' volume flux along x, sum V_i v_x,i / Lx


def frame_fields(y: FloatArray, z: FloatArray, positions: FloatArray, velocities: FloatArray,
                 masses: FloatArray, radii: FloatArray, Lx: float, w: float,
                 x_i: FloatArray, x_j: FloatArray, forces: FloatArray) -> FrameFields:
    """The fields of one frame on the grid ``y`` (across) by ``z`` (height).

    ``positions``, ``velocities``, ``masses``, ``radii``: the moving grains; ``x_i``,
    ``x_j``, ``forces``: every contact as a branch (the force on the body at ``x_i``), the
    wall contacts included (:func:`wall_contacts`); the branches are taken with the
    minimum image along ``x`` (period ``Lx``).
    """
    Y, Z = np.meshgrid(y, z)
    gy, gz = Y.ravel()[:, None], Z.ravel()[:, None]
    n = gy.shape[0]
    py, pz = positions[None, :, 1], positions[None, :, 2]
    vol = 4.0 / 3.0 * math.pi * radii ** 3
    # the velocity at each grain, for its fluctuation: the same kernel sums at the grains
    q = positions[:, 1:3]
    u_at = np.empty_like(velocities)
    for b in _blocks(q.shape[0], q.shape[0]):
        K = kernel_2d(w, q[b, 0][:, None] - py, q[b, 1][:, None] - pz)
        m_sum = K @ masses
        u_at[b] = (K @ (masses[:, None] * velocities)) / m_sum[:, None]
    fluct = velocities - u_at
    outer = masses[:, None, None] * fluct[:, :, None] * fluct[:, None, :]
    rho = np.empty(n)
    phi = np.empty(n)
    mom = np.empty((n, 3))
    kin = np.empty((n, 3, 3))
    for b in _blocks(n, positions.shape[0]):
        K = kernel_2d(w, gy[b] - py, gz[b] - pz) / Lx
        rho[b] = K @ masses
        phi[b] = K @ vol
        mom[b] = K @ (masses[:, None] * velocities)
        kin[b] = -np.einsum("gk,kab->gab", K, outer)
    branch = x_i - x_j
    branch[:, 0] -= Lx * np.round(branch[:, 0] / Lx)
    fr = forces[:, :, None] * branch[:, None, :]
    ay, az = x_j[None, :, 1], x_j[None, :, 2]
    by_, bz_ = ay + branch[None, :, 1], az + branch[None, :, 2]
    con = np.zeros((n, 3, 3))
    if x_i.shape[0]:
        for b in _blocks(n, x_i.shape[0]):
            L = segment_kernel(w, gy[b], gz[b], ay, az, by_, bz_) / Lx
            con[b] = -np.einsum("gc,cab->gab", L, fr)
    shape = Z.shape
    return FrameFields(rho.reshape(shape), phi.reshape(shape), mom.reshape(shape + (3,)),
                       kin.reshape(shape + (3, 3)), con.reshape(shape + (3, 3)),
                       float(vol @ velocities[:, 0]) / Lx)


def wall_contacts(atoms: cg.DumpFrame, width: float, fix_ids: Sequence[str] = ("wallLo", "wallHi"),
                  planes: Sequence[float] | None = None
                  ) -> tuple[FloatArray, FloatArray, FloatArray]:
    """``(x_i, x_c, f)`` of the grains touching a flat side wall: the centre, the contact
    point on the wall plane ``y = 0`` or ``y = width`` and the force the wall fix stored
    (columns ``f_force_<fix>[1..3]`` of the atom dump)."""
    planes = (0.0, width) if planes is None else planes
    xs, cs, fs = [], [], []
    data = atoms.data
    for fix, y_wall in zip(fix_ids, planes):
        cols = [f"f_force_{fix}[{k}]" for k in (1, 2, 3)]
        missing = [c for c in cols if c not in data]
        if missing:
            raise cg.DumpFormatError(f"{atoms.path}: no column {missing[0]!r} (the wall fix "
                                     f"{fix} with store_force yes)")
        f = data[cols].to_numpy(float)
        touch = np.any(f != 0.0, axis=1)
        x = data.loc[touch, ["x", "y", "z"]].to_numpy(float)
        c = x.copy()
        c[:, 1] = y_wall
        xs.append(x)
        cs.append(c)
        fs.append(f[touch])
    return np.vstack(xs), np.vstack(cs), np.vstack(fs)


@dataclass
class Section:
    """The time-averaged cross-section: grid, fields and their derived measures, with
    standard errors from blocks of frames (``err``)."""

    y: FloatArray                   # across, from the wall y = 0 [m]
    z: FloatArray                   # above the base level [m]
    width: float                    # W [m]
    d: float
    rho_s: float
    rho: FloatArray                 # (nz, ny)
    phi: FloatArray
    velocity: FloatArray            # (nz, ny, 3)
    stress: FloatArray              # (nz, ny, 3, 3), kinetic + contact, symmetric part
    kinetic: FloatArray
    n_frames: int
    err: dict[str, FloatArray] = field(default_factory=dict)
    flux: float = math.nan          # grains' volume flux along x [m^3/s], exact
    flux_err: float = math.nan

    @property
    def gradient(self) -> FloatArray:
        """``L_ij = du_i/dx_j`` (``d/dx = 0``: the mean flow is uniform along it)."""
        return velocity_gradient(self.velocity, self.y, self.z)

    def measures(self) -> dict[str, FloatArray]:
        """Every derived field (:func:`measures`)."""
        return measures(self.velocity, self.stress, self.kinetic, self.rho, self.y, self.z,
                        self.d, self.rho_s)


def velocity_gradient(velocity: FloatArray, y: FloatArray, z: FloatArray) -> FloatArray:
    """``du_i/dx_j`` on the grid: central differences inside, one-sided first-order ones at
    the grid's edges."""
    L = np.zeros(velocity.shape[:2] + (3, 3))
    for i in range(3):
        dz, dy = np.gradient(velocity[..., i], z, y)
        L[..., i, 1], L[..., i, 2] = dy, dz
    return L


def measures(velocity: FloatArray, stress: FloatArray, kinetic: FloatArray, rho: FloatArray,
             y: FloatArray, z: FloatArray, d: float, rho_s: float) -> dict[str, FloatArray]:
    """``p``, ``gamma_dot``, ``I``, the projected and magnitude frictions, the misalignment
    of the deviators and the angle of the shear traction to the velocity gradient [deg],
    ``N1/p``, ``N2/p``, the granular temperature ``T = -tr(sigma_k)/(3 rho)`` and
    ``divergence = tr D / gamma_dot`` on the grid."""
    L = velocity_gradient(velocity, y, z)
    D = tensors.strain_rate(L)
    p = tensors.pressure(stress)
    gd = tensors.shear_rate(D)
    with np.errstate(invalid="ignore", divide="ignore"):
        n1, n2 = tensors.normal_stress_differences(stress, L[..., 0, 1], L[..., 0, 2])
        return {"p": p, "gamma_dot": gd,
                "I": tensors.inertial_number(stress, D, d, rho_s),
                "mu": tensors.mu_projected(stress, D),
                "mu_magnitude": tensors.mu_magnitude(stress),
                "angle": np.degrees(tensors.misalignment(stress, D)),
                "shear_angle": np.degrees(tensors.shear_direction_angle(
                    stress, L[..., 0, 1], L[..., 0, 2])),
                "N1": n1 / p, "N2": n2 / p,
                "T": -np.trace(kinetic, axis1=-2, axis2=-1) / (3.0 * rho),
                "divergence": np.trace(D, axis1=-2, axis2=-1) / gd,
                "u": velocity[..., 0], "uy": velocity[..., 1], "uz": velocity[..., 2]}


def average(frames: Sequence[FrameFields], y: FloatArray, z: FloatArray, width: float,
            d: float, rho_s: float) -> Section:
    """The time average of the frames, with the standard errors of every measure from
    :data:`N_BLOCKS` consecutive blocks (NaN where fewer than three blocks have a value).

    The stress kept is the symmetric part of the coarse-grained one: its antisymmetric
    part is the grains' couple stress on the kernel's scale (about 1 % of the trace in the
    1D profiles, more within a grain of a flat wall, whose branches all run along y),
    which the tensorial law does not describe."""
    if len(frames) < N_BLOCKS:
        raise ValueError(f"{len(frames)} frames, need at least {N_BLOCKS} for the errors")

    def mean(fs: Sequence[FrameFields]) -> tuple[FloatArray, ...]:
        rho = np.mean([f.rho for f in fs], axis=0)
        phi = np.mean([f.phi for f in fs], axis=0)
        mom = np.mean([f.momentum for f in fs], axis=0)
        kin = np.mean([f.kinetic for f in fs], axis=0)
        con = np.mean([f.contact for f in fs], axis=0)
        with np.errstate(invalid="ignore", divide="ignore"):
            u = mom / rho[..., None]
        return rho, phi, u, tensors.symmetric(kin + con), tensors.symmetric(kin)

    rho, phi, u, sig, kin = mean(frames)
    fluxes = np.array([f.flux for f in frames])
    q, q_err = _block_mean(fluxes)
    sec = Section(y, z, width, d, rho_s, rho, phi, u, sig, kin, len(frames), flux=q,
                  flux_err=q_err)
    per_block = []
    for idx in np.array_split(np.arange(len(frames)), N_BLOCKS):
        rb, fb, ub, sb, kb = mean([frames[k] for k in idx])
        m = measures(ub, sb, kb, rb, y, z, d, rho_s)
        m["phi"] = fb
        per_block.append(m)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        for name in per_block[0]:
            stack = np.array([m[name] for m in per_block])
            n = np.sum(np.isfinite(stack), axis=0)
            err = np.nanstd(stack, axis=0, ddof=1) / np.sqrt(np.maximum(n, 1))
            sec.err[name] = np.where(n >= 3, err, np.nan)
    return sec


def _block_mean(values: FloatArray) -> tuple[float, float]:
    """Mean and standard error of a series from :data:`N_BLOCKS` consecutive blocks."""
    blocks = [float(np.mean(values[idx]))
              for idx in np.array_split(np.arange(values.size), N_BLOCKS) if idx.size]
    return float(np.mean(values)), float(np.std(blocks, ddof=1) / math.sqrt(len(blocks)))


def section_table(sec: Section) -> "pd.DataFrame":
    """One row per grid point: ``y``, ``z``, the fields, the stress components
    ``s_xx ... s_zz`` (kinetic + contact) and ``k_xx ... k_zz`` (kinetic), every measure
    and its standard error (``*_err``)."""
    import pandas as pd
    Y, Z = np.meshgrid(sec.y, sec.z)
    cols: dict[str, FloatArray] = {"y": Y.ravel(), "z": Z.ravel(), "rho": sec.rho.ravel(),
                                   "phi": sec.phi.ravel()}
    for k, c in enumerate("xyz"):
        cols[f"u{c}"] = sec.velocity[..., k].ravel()
    for a, ca in enumerate("xyz"):
        for b, cb in enumerate("xyz"):
            if b >= a:
                cols[f"s_{ca}{cb}"] = sec.stress[..., a, b].ravel()
                cols[f"k_{ca}{cb}"] = sec.kinetic[..., a, b].ravel()
    for name, v in sec.measures().items():
        if name not in ("u", "uy", "uz"):
            cols[name] = v.ravel()
    for name, v in sec.err.items():
        cols[f"{name}_err"] = v.ravel()
    return pd.DataFrame(cols)


def write_section(sec: Section, path: "str | os.PathLike[str]") -> None:
    """The section as a csv table (:func:`section_table`), with ``W``, ``d``, ``rho_s``
    and the number of frames in a first comment line."""
    from pathlib import Path
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    with p.open("w") as fh:
        fh.write(f"# W {sec.width!r} d {sec.d!r} rho_s {sec.rho_s!r} n_frames {sec.n_frames} "
                 f"flux {sec.flux!r} flux_err {sec.flux_err!r}\n")
        section_table(sec).to_csv(fh, index=False)


def read_section(path: "str | os.PathLike[str]") -> Section:
    """A section written by :func:`write_section` (its stress is symmetric: six
    components)."""
    import pandas as pd
    from pathlib import Path
    p = Path(path)
    with p.open() as fh:
        words = fh.readline().lstrip("#").split()
    meta = dict(zip(words[::2], words[1::2]))
    t = pd.read_csv(p, comment="#")
    y, z = np.unique(t["y"].to_numpy(float)), np.unique(t["z"].to_numpy(float))
    shape = (z.size, y.size)
    t = t.sort_values(["z", "y"])

    def grid(name: str) -> FloatArray:
        return t[name].to_numpy(float).reshape(shape)

    vel = np.stack([grid(f"u{c}") for c in "xyz"], axis=-1)
    stress = np.zeros(shape + (3, 3))
    kin = np.zeros(shape + (3, 3))
    for a, ca in enumerate("xyz"):
        for b, cb in enumerate("xyz"):
            lo, hi = min(a, b), max(a, b)
            key = f"{'xyz'[lo]}{'xyz'[hi]}"
            stress[..., a, b] = grid(f"s_{key}")
            kin[..., a, b] = grid(f"k_{key}")
    err = {c[:-4]: grid(c) for c in t.columns if c.endswith("_err")}
    return Section(y, z, float(meta["W"]), float(meta["d"]), float(meta["rho_s"]),
                   grid("rho"), grid("phi"), vel, stress, kin, int(meta["n_frames"]), err,
                   float(meta.get("flux", "nan")), float(meta.get("flux_err", "nan")))
