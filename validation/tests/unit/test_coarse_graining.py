"""Coarse-graining of DEM data (granular_validation.dem.coarse_graining), on synthetic data.

Every test states its tolerance; all are pure Python and fast (well under 20 s together).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import cumulative_trapezoid
from scipy.linalg import null_space

from granular_validation.dem import coarse_graining as cg

KERNELS = ["gaussian", "lucy"]
G = 9.81


def _integrate_piecewise(f, breakpoints: np.ndarray, piece: float, order: int = 12) -> float:
    """Composite Gauss-Legendre of ``f`` between sorted breakpoints (f smooth between them)."""
    nodes, weights = np.polynomial.legendre.leggauss(order)
    b = np.unique(breakpoints)
    edges = [b[0]]
    for lo, hi in zip(b[:-1], b[1:]):
        n = max(1, math.ceil((hi - lo) / piece))
        edges += list(np.linspace(lo, hi, n + 1)[1:])
    edges = np.asarray(edges)
    lo, hi = edges[:-1], edges[1:]
    x = (0.5 * (hi - lo))[:, None] * nodes[None, :] + (0.5 * (hi + lo))[:, None]
    values = f(x.ravel()).reshape(x.shape)
    return float(np.sum(0.5 * (hi - lo)[:, None] * weights[None, :] * values))


@pytest.mark.parametrize("name", KERNELS)
def test_kernel_conserves_mass(name: str) -> None:
    """int rho dz * A = sum m_i, int phi_s dz * A = sum V_i, int p dz * A = sum m_i v_i.

    Tolerance 1e-10 (relative).  The profiles are integrated by composite Gauss-Legendre
    split at every point where the kernel is not smooth (z_i, z_i +- cutoff), so the
    quadrature error (~1e-15) does not hide a kernel-normalisation error.
    """
    rng = np.random.default_rng(1)
    n, area = 40, 7.3
    x = rng.uniform([0, 0, 0], [3, 2.5, 6], size=(n, 3))
    m = rng.uniform(0.5, 2.0, n)
    r = rng.uniform(0.4, 0.6, n)
    v = rng.normal(size=(n, 3))
    kernel = cg.make_kernel(name, 0.9)
    c = kernel.cutoff
    breaks = np.concatenate([x[:, 2] - c, x[:, 2], x[:, 2] + c])
    mass = _integrate_piecewise(lambda z: cg.density_profile(z, x, m, area, kernel), breaks, 0.2)
    vol = _integrate_piecewise(lambda z: cg.solid_fraction_profile(z, x, r, area, kernel),
                               breaks, 0.2)
    prof = lambda z: cg.coarse_grain(z, x, v, m, r, area, kernel).momentum[:, 0]  # noqa: E731
    mom_x = _integrate_piecewise(prof, breaks, 0.2)
    err_m = abs(mass * area - m.sum()) / m.sum()
    err_v = abs(vol * area - (4 / 3 * np.pi * r ** 3).sum()) / (4 / 3 * np.pi * r ** 3).sum()
    err_p = abs(mom_x * area - (m * v[:, 0]).sum()) / np.abs(m * v[:, 0]).sum()
    assert err_m < 1e-10 and err_v < 1e-10 and err_p < 1e-10, (err_m, err_v, err_p)
    # the branch integral's exact limit for z_i = z_j and its quadrature branch
    u = np.linspace(-3.5, 3.5, 701)
    assert np.array_equal(kernel.segment_mean(u, u), kernel.phi(u))
    dz = 1e-5
    ref = (kernel.cdf(u + 0.1) - kernel.cdf(u)) / 0.1
    assert np.allclose(kernel.segment_mean(u + 0.1, u), ref, rtol=0, atol=1e-14)
    inner = np.abs(np.abs(u) - c) > 2 * dz
    # mean over a short segment = midpoint value + O(dz^2 phi''), i.e. ~1e-11 phi(0) here
    peak = float(kernel.phi(0.0))
    assert np.allclose(kernel.segment_mean(u + dz, u)[inner], kernel.phi(u + dz / 2)[inner],
                       rtol=0, atol=1e-9 * peak)


def _stacks(rng: np.random.Generator, nx: int = 4, ny: int = 3):
    """Vertical stacks of touching equal spheres on fixed base spheres; exact static forces.

    Each stack k has its own diameter d_k and height N_k; the contact below sphere n
    carries the weight of sphere n and all above it.  Returns mobile positions, masses,
    radii, contacts (x_i upper, x_j lower, force on the upper sphere), area, top heights.
    """
    d_max, rho_p = 2.4e-3, 2500.0
    s = 1.1 * d_max
    Lx, Ly = nx * s, ny * s
    pos, mass, rad, xi, xj, f, tops = [], [], [], [], [], [], []
    for a in range(nx):
        for b in range(ny):
            d = rng.uniform(1.6e-3, 2.4e-3)
            N = int(rng.integers(20, 31))
            m = rho_p * np.pi * d ** 3 / 6
            centre = np.array([(a + 0.5) * s, (b + 0.5) * s, 0.0])
            below = centre.copy()                      # the fixed base sphere, z = 0
            for k in range(N):
                here = centre + [0, 0, (k + 1) * d]
                pos.append(here)
                mass.append(m)
                rad.append(d / 2)
                xi.append(here)
                xj.append(below)
                f.append([0.0, 0.0, (N - k) * m * G])
                below = here
            tops.append(N * d)
    return (np.array(pos), np.array(mass), np.array(rad), np.array(xi), np.array(xj),
            np.array(f), Lx * Ly, (Lx, Ly, None), np.array(tops))


@pytest.mark.parametrize("name", KERNELS)
def test_static_column_is_hydrostatic(name: str) -> None:
    """sigma_zz(z) = -int_z^top rho g dz' in the bulk within 2 % (the issue's criterion);
    horizontal normal stresses vanish there (|sigma_xx|, |sigma_yy| <= 1e-12 |sigma_zz|).

    Bulk: from 4 d above the base to 3 d below the lowest stack top.  The weight above is
    integrated by the trapezoidal rule on the profile's grid (spacing d/400).  With the
    branch line integral the identity is exact up to that quadrature: the measured error
    is ~1e-6 (Gaussian, whose cut makes the profile discontinuous) and ~1e-9 (Lucy).
    """
    rng = np.random.default_rng(7)
    x, m, r, xi, xj, f, area, box, tops = _stacks(rng)
    d = 2e-3
    kernel = cg.make_kernel(name, d)
    z = np.linspace(-3 * d, tops.max() + 4 * d, int((tops.max() + 7 * d) / (d / 400)) + 1)
    prof = cg.coarse_grain(z, x, np.zeros_like(x), m, r, area, kernel, xi, xj, f, box)
    weight_above = -cumulative_trapezoid((prof.density * G)[::-1], z[::-1], initial=0.0)[::-1]
    bulk = (z > 4 * d) & (z < tops.min() - 3 * d)
    szz = prof.stress[:, 2, 2]
    rel = np.abs(-szz[bulk] - weight_above[bulk]) / weight_above[bulk]
    assert rel.max() < 0.02, rel.max()
    assert rel.max() < 1e-5, f"much worse than the exact identity predicts: {rel.max():.2e}"
    for k in (0, 1):
        assert np.abs(prof.stress[bulk, k, k]).max() <= 1e-12 * np.abs(szz[bulk]).max()
    # conventions: compression negative, p = -tr/3 > 0, no kinetic stress at rest
    assert (szz[bulk] < 0).all() and (prof.pressure[bulk] > 0).all()
    assert np.abs(prof.kinetic_stress).max() == 0.0
    # exactness of the momentum balance d sigma_zz / dz = rho g above the base region
    dsdz = np.gradient(szz, z)
    inner = (z > 4 * d) & (z < tops.max() + 4 * d - kernel.cutoff) & (prof.density > 0)
    smooth = np.ones_like(z, dtype=bool)
    if name == "gaussian":   # the cut kernel jumps at z_i +- 3 w: skip those grid cells
        jumps = np.concatenate([x[:, 2] - kernel.cutoff, x[:, 2] + kernel.cutoff])
        smooth = np.min(np.abs(z[:, None] - jumps[None, :]), axis=1) > 2 * (z[1] - z[0])
    sel = inner & smooth
    scale = (prof.density * G).max()
    assert np.abs(dsdz[sel] - prof.density[sel] * G).max() < 1e-3 * scale


def _random_balanced(rng: np.random.Generator, n: int = 50, box=(4.0, 4.0)):
    """Random particles in a box periodic in x, y; central forces in the equilibrium
    matrix's null space (every particle's net force vanishes), tension and compression."""
    x = rng.uniform([0, 0, 0], [box[0], box[1], 4.0], size=(n, 3))
    lengths = (box[0], box[1], None)
    i, j = np.triu_indices(n, 1)
    r = cg.minimum_image(x[i] - x[j], lengths)
    close = np.linalg.norm(r, axis=1) < 1.5
    i, j, r = i[close], j[close], r[close]
    e = r / np.linalg.norm(r, axis=1)[:, None]
    B = np.zeros((3 * n, i.size))
    for c in range(i.size):
        B[3 * i[c]:3 * i[c] + 3, c] += e[c]
        B[3 * j[c]:3 * j[c] + 3, c] -= e[c]
    basis = null_space(B)
    assert basis.shape[1] > 0, "no force-balanced state: too few contacts"
    lam = basis @ rng.normal(size=basis.shape[1])
    lam /= np.abs(lam).max()
    f = lam[:, None] * e
    net = np.zeros((n, 3))
    np.add.at(net, i, f)
    np.add.at(net, j, -f)
    assert np.abs(net).max() < 1e-12
    return x, x[i], x[j], f, box[0] * box[1], lengths


@pytest.mark.parametrize("name", KERNELS)
def test_stress_symmetric_and_uniform_motion_has_no_kinetic_stress(name: str) -> None:
    """Random force-balanced central forces: max|sigma - sigma^T| <= 1e-3 max|tr sigma|
    (measured ~1e-16), and sigma_xz = sigma_yz = sigma_zz = 0 at every z (no body force:
    d sigma_az/dz = 0 and sigma vanishes outside), to 1e-10 of max|sigma_xx|.
    A tangential force breaks the symmetry (> 1e-3): the test can fail.
    Particles all moving with one velocity U: |sigma_k| <= 1e-12 rho |U|^2, u = U to 1e-12.
    """
    rng = np.random.default_rng(3)
    x, xi, xj, f, area, box = _random_balanced(rng)
    kernel = cg.make_kernel(name, 1.0)
    z = np.linspace(-4, 8, 601)
    s = cg.contact_stress_profile(z, xi, xj, f, area, kernel, box)
    trace = np.abs(np.trace(s, axis1=1, axis2=2)).max()
    asym = np.abs(s - np.transpose(s, (0, 2, 1))).max()
    assert trace > 0 and asym <= 1e-3 * trace, (asym, trace)
    assert np.abs(s[:, :, 2]).max() <= 1e-10 * np.abs(s[:, 0, 0]).max()
    # a non-central force is detected
    t = np.cross(f, rng.normal(size=f.shape))
    s_bad = cg.contact_stress_profile(z, xi, xj, f + t, area, kernel, box)
    assert np.abs(s_bad - np.transpose(s_bad, (0, 2, 1))).max() > 1e-3 * trace
    # uniform motion
    U = np.array([0.3, -0.2, 0.1])
    m = rng.uniform(1.0, 2.0, x.shape[0])
    v = np.tile(U, (x.shape[0], 1))
    for mode in ("particle", "point"):
        prof = cg.coarse_grain(z, x, v, m, np.full(x.shape[0], 0.5), area, kernel,
                               fluctuation=mode)
        bound = 1e-12 * prof.density.max() * (U @ U)
        assert np.abs(prof.kinetic_stress).max() <= bound, mode
        ok = ~np.isnan(prof.velocity[:, 0])
        assert ok.sum() > 100 and np.allclose(prof.velocity[ok], U, rtol=0, atol=1e-12)


def test_kinetic_stress_of_known_fluctuations() -> None:
    """Two particles at the same height moving at +-c along x: u = 0 and
    sigma_k,xx = -2 m c^2 phi(z - z0) / A exactly (1e-12 relative), other entries 0."""
    kernel = cg.make_kernel("lucy", 1.0)
    x = np.array([[0.1, 0.2, 1.0], [0.7, 0.4, 1.0]])
    v = np.array([[0.5, 0.0, 0.0], [-0.5, 0.0, 0.0]])
    z = np.linspace(-1.0, 3.0, 81)
    prof = cg.coarse_grain(z, x, v, [2.0, 2.0], [0.5, 0.5], 3.0, kernel)
    expected = -2 * 2.0 * 0.25 * kernel.phi(z - 1.0) / 3.0
    assert np.allclose(prof.kinetic_stress[:, 0, 0], expected, rtol=1e-12, atol=0)
    rest = prof.kinetic_stress.copy()
    rest[:, 0, 0] = 0
    assert np.abs(rest).max() == 0.0
    outside = (z <= -1.0) | (z >= 3.0)               # beyond the Lucy support (cutoff 2)
    assert np.isnan(prof.velocity[outside]).all() and not np.isnan(prof.velocity[~outside]).any()


def test_minimum_image_contact_equals_inner_contact() -> None:
    """A contact across the x and y periodic boundaries gives the same contact stress
    (1e-12 relative) as the same contact inside the box; so does a whole configuration
    translated (and wrapped) in x, y.  Without the box lengths it does not."""
    kernel = cg.make_kernel("gaussian", 1.0)
    box = (5.0, 4.0, None)
    z = np.linspace(-3, 5, 321)
    xi = np.array([[0.2, 3.9, 1.0]])
    xj = np.array([[4.7, 0.1, 1.6]])
    f = np.array([[0.3, -1.2, 2.0]])
    across = cg.contact_stress_profile(z, xi, xj, f, 20.0, kernel, box)
    r = np.array([[0.5, -0.2, -0.6]])
    inner_i = np.array([[2.7, 2.0, 1.0]])
    inside = cg.contact_stress_profile(z, inner_i, inner_i - r, f, 20.0, kernel)
    scale = np.abs(inside).max()
    assert np.abs(across - inside).max() <= 1e-12 * scale
    naive = cg.contact_stress_profile(z, xi, xj, f, 20.0, kernel)
    assert np.abs(naive - inside).max() > 0.1 * scale
    # translate a random balanced configuration and wrap it into the box
    rng = np.random.default_rng(11)
    _, xi, xj, f, area, lengths = _random_balanced(rng, box=(5.0, 4.0))
    shift = np.array([2.3, -1.7, 0.0])
    period = np.array([5.0, 4.0, np.inf])
    wrap = lambda p: np.where(np.isinf(period), p, np.mod(p + shift, period))  # noqa: E731
    a = cg.contact_stress_profile(z, xi, xj, f, area, kernel, lengths)
    b = cg.contact_stress_profile(z, wrap(xi), wrap(xj), f, area, kernel, lengths)
    assert np.abs(a - b).max() <= 1e-12 * np.abs(a).max()


ATOM_HEADER = "id type x y z vx vy vz radius mass"
ATOMS = [  # id type x y z vx vy vz radius mass
    (1, 1, 0.5, 0.5, 1.0, 0.1, 0.0, 0.0, 0.5, 2.0),
    (2, 1, 0.5, 0.5, 2.0, 0.2, 0.0, 0.0, 0.5, 2.0),
    (3, 2, 0.5, 0.5, 0.0, 0.0, 0.0, 0.0, 0.5, 2.0),
]


def _atom_dump(order: list[str], timesteps=(0, 100)) -> str:
    names = ATOM_HEADER.split()
    out = []
    for ts in timesteps:
        out += ["ITEM: TIMESTEP", str(ts), "ITEM: NUMBER OF ATOMS", str(len(ATOMS)),
                "ITEM: BOX BOUNDS pp pp fm", "0 2.0", "0 1.5", "-1 4.0",
                "ITEM: ATOMS " + " ".join(order)]
        for row in ATOMS:
            values = dict(zip(names, row))
            out.append(" ".join(f"{values[c] + (ts / 1000 if c == 'vx' else 0)}" for c in order))
    return "\n".join(out) + "\n"


def _local_dump(header: list[str], rows: list[list[float]]) -> str:
    return "\n".join(["ITEM: TIMESTEP", "100", "ITEM: NUMBER OF ENTRIES", str(len(rows)),
                      "ITEM: BOX BOUNDS pp pp fm", "0 2.0", "0 1.5", "-1 4.0",
                      "ITEM: ENTRIES " + " ".join(header)]
                     + [" ".join(str(v) for v in r) for r in rows]) + "\n"


def test_dump_readers(tmp_path: Path) -> None:
    """Atom and local dumps in two column orders parse to the same arrays (exactly);
    a missing required column raises DumpFormatError naming the file and the column;
    the end-to-end profile of the parsed frames has the expected stress (1e-12)."""
    names = ATOM_HEADER.split()
    a = tmp_path / "atoms_a.dump"
    b = tmp_path / "atoms_b.dump"
    a.write_text(_atom_dump(names))
    b.write_text(_atom_dump(names[::-1] + []))
    fa, fb = cg.read_atom_dump(a), cg.read_atom_dump(b)
    assert [f.timestep for f in fa] == [0, 100] == [f.timestep for f in fb]
    for x, y in zip(fa, fb):
        assert np.array_equal(x.array(*names), y.array(*names))
    assert fa[1].array("vx")[:, 0].tolist() == [0.2, 0.30000000000000004, 0.1]
    assert fa[0].periodic == (True, True, False) and fa[0].box_lengths == (2.0, 1.5, None)
    assert fa[0].area == 3.0 and fa[0].data["id"].dtype == np.int64

    missing = tmp_path / "no_radius.dump"
    missing.write_text(_atom_dump([c for c in names if c != "radius"]))
    with pytest.raises(cg.DumpFormatError, match=r"no_radius\.dump.*'radius'"):
        cg.read_atom_dump(missing)

    # contacts 1-2 (mobile) and 1-3 (3 is a fixed base grain), force on particle 1
    rows = [[1, 2, 0.5, 0.5, 1.0, 0.5, 0.5, 2.0, 0.0, 0.0, -4.0],
            [1, 3, 0.5, 0.5, 1.0, 0.5, 0.5, 0.0, 0.0, 0.0, 8.0]]
    liggghts = [f"c_pgl[{k}]" for k in range(1, 12)]
    canon = ["id1", "id2", "x1", "y1", "z1", "x2", "y2", "z2", "fx", "fy", "fz"]
    mapping = dict(zip(canon, liggghts))
    la = tmp_path / "pairs_a.dump"
    la.write_text(_local_dump(liggghts, rows))
    perm = [10, 3, 0, 7, 4, 9, 1, 5, 8, 2, 6]
    lb = tmp_path / "pairs_b.dump"
    lb.write_text(_local_dump([canon[p] for p in perm], [[r[p] for p in perm] for r in rows]))
    ca, cb = cg.read_local_dump(la, mapping)[0], cg.read_local_dump(lb)[0]
    assert np.array_equal(ca.array(*canon), cb.array(*canon))
    xi, xj, f = cg.contact_arrays(ca)
    # by ids only (positions looked up in the atom frame of the same timestep)
    ids_only = tmp_path / "pairs_ids.dump"
    ids_only.write_text(_local_dump(["id1", "id2", "fx", "fy", "fz"],
                                    [r[:2] + r[8:] for r in rows]))
    xi2, xj2, f2 = cg.contact_arrays(cg.read_local_dump(ids_only)[0], fa[1])
    assert np.array_equal(xi, xi2) and np.array_equal(xj, xj2) and np.array_equal(f, f2)
    assert cg.repulsive_fraction(xi, xj, f) == 1.0

    no_force = tmp_path / "pairs_no_fz.dump"
    no_force.write_text(_local_dump(canon[:-1], [r[:-1] for r in rows]))
    with pytest.raises(cg.DumpFormatError, match=r"pairs_no_fz\.dump.*'fz'"):
        cg.read_local_dump(no_force)
    with pytest.raises(cg.DumpFormatError, match=r"pairs_a\.dump.*'c_pgl\[13\]'"):
        cg.read_local_dump(la, {**mapping, "fz": "c_pgl[13]"})
    no_pos = tmp_path / "pairs_no_pos.dump"
    no_pos.write_text(_local_dump(["fx", "fy", "fz"], [r[8:] for r in rows]))
    with pytest.raises(cg.DumpFormatError, match=r"pairs_no_pos\.dump.*'x1'"):
        cg.read_local_dump(no_pos)

    # end to end: sigma_zz between particle 1 and the base is -8 * 1 * L / A
    kernel = cg.make_kernel("lucy", 0.5)
    z = np.linspace(-1.0, 3.5, 91)
    prof = cg.coarse_grain_frames(fa[1], ca, z, kernel, fixed_types=[2])
    expected = -(8.0 * 1.0 * kernel.segment_mean(z - 1.0, z - 0.0)
                 + (-4.0) * (-1.0) * kernel.segment_mean(z - 1.0, z - 2.0)) / 3.0
    assert np.allclose(prof.contact_stress[:, 2, 2], expected, rtol=0,
                       atol=1e-12 * np.abs(expected).max())
    assert prof.meta["n_particles"] == 2        # the fixed grain carries no mass
    assert set(prof.frame().columns) >= {"z", "rho", "phi_s", "u_x", "sigma_xz", "p", "tau"}
