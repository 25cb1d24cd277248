"""Coarse-graining onto a channel's cross-section (granular_validation.dem.cross_section):
the branch kernel's closed form, mass and momentum over the plane, a lattice under an
isotropic load (no deviator), the kinetic stress of a uniform shear, and the section's
table read back."""

from __future__ import annotations

import math

import numpy as np
import pytest

from granular_validation.dem import cross_section as cs

W = 0.5e-3


def test_the_branch_kernel_is_the_mean_of_the_kernel_along_the_branch():
    rng = np.random.default_rng(3)
    g = rng.uniform(-2e-3, 2e-3, size=(40, 2))
    a = rng.uniform(-1e-3, 1e-3, size=(25, 2))
    b = a + rng.normal(scale=0.8e-3, size=(25, 2))
    b[0] = a[0] + [1e-9, 0.0]             # a branch almost along x only
    s = (np.arange(20000) + 0.5) / 20000  # midpoint rule
    exact = cs.segment_kernel(W, g[:, :1], g[:, 1:], a[None, :, 0], a[None, :, 1],
                              b[None, :, 0], b[None, :, 1])
    py = a[None, :, 0, None] + s * (b - a)[None, :, 0, None]
    pz = a[None, :, 1, None] + s * (b - a)[None, :, 1, None]
    quad = cs.kernel_2d(W, g[:, None, None, 0] - py, g[:, None, None, 1] - pz).mean(axis=2)
    np.testing.assert_allclose(exact, quad, rtol=1e-7, atol=1e-7 * quad.max())


def _grid(lo: float, hi: float, h: float) -> np.ndarray:
    return np.arange(lo, hi + 0.5 * h, h)


def test_mass_and_momentum_over_the_plane_are_the_grains():
    rng = np.random.default_rng(7)
    n, Lx = 60, 4e-3
    x = np.column_stack([rng.uniform(0, Lx, n), rng.uniform(2e-3, 6e-3, n),
                         rng.uniform(2e-3, 6e-3, n)])
    v = rng.normal(size=(n, 3))
    m = rng.uniform(1e-6, 2e-6, n)
    r = rng.uniform(4e-4, 6e-4, n)
    y = z = _grid(-2e-3, 10e-3, 0.25 * W)
    none = np.zeros((0, 3))
    f = cs.frame_fields(y, z, x, v, m, r, Lx, W, none, none, none)
    cell = (y[1] - y[0]) * (z[1] - z[0]) * Lx
    assert f.rho.sum() * cell == pytest.approx(m.sum(), rel=1e-6)
    np.testing.assert_allclose(f.momentum.sum(axis=(0, 1)) * cell, m @ v, rtol=1e-6)
    assert f.phi.sum() * cell == pytest.approx((4 / 3 * math.pi * r ** 3).sum(), rel=1e-6)


def test_a_lattice_under_an_isotropic_load_has_no_deviator():
    """A simple cubic lattice of spacing a, every contact pressed by the same force F:
    the contact stress is -F/a^2 times the identity, with a kernel as wide as a grain (the
    lattice's ripple is then exp(-2 pi^2 w^2/a^2) ~ 3e-9)."""
    a, F, w = 1e-3, 2e-3, 1e-3
    n_x, n_y, n_z = 3, 16, 16
    ix, iy, iz = np.meshgrid(np.arange(n_x), np.arange(n_y), np.arange(n_z), indexing="ij")
    centres = a * np.column_stack([ix.ravel(), iy.ravel(), iz.ravel()]).astype(float)
    Lx = n_x * a
    xi, xj, forces = [], [], []
    index = {tuple(k): i for i, k in enumerate(np.column_stack([ix.ravel(), iy.ravel(),
                                                                iz.ravel()]))}
    for (i, j, k), p in index.items():
        for axis in range(3):
            nb = [i, j, k]
            nb[axis] += 1
            if axis == 0:
                nb[0] %= n_x                      # periodic along x
            elif nb[axis] >= (n_y if axis == 1 else n_z):
                continue
            q = index[tuple(nb)]
            branch = np.zeros(3)
            branch[axis] = -a                     # x_i - x_j, i the lower grain
            xi.append(centres[p])
            xj.append(centres[p] - branch)
            forces.append(F * branch / a)         # compression: pushes i away from j
            del q
    xi, xj, forces = np.array(xi), np.array(xj), np.array(forces)
    y = z = a * np.arange(6.0, 9.01, 0.5)       # the interior, far from the lattice's edges
    n = len(centres)
    f = cs.frame_fields(y, z, centres, np.zeros((n, 3)), np.ones(n), np.full(n, 0.5 * a), Lx,
                        w, xi, xj, forces)
    sigma = f.contact
    p = -np.trace(sigma, axis1=-2, axis2=-1) / 3
    np.testing.assert_allclose(p, F / a ** 2, rtol=1e-6)
    dev = sigma + p[..., None, None] * np.eye(3)
    assert np.abs(dev).max() < 1e-6 * F / a ** 2


def test_the_kinetic_stress_of_a_uniform_shear_is_its_fluctuation():
    """Grains in a uniform shear u = gd z with fluctuations of a known variance: the
    fluctuation about u at each grain removes the mean shear, so sigma_k is -rho <v'v'>."""
    rng = np.random.default_rng(11)
    n, Lx, gd, sd = 12000, 2e-3, 50.0, 0.01
    x = np.column_stack([rng.uniform(0, Lx, n), rng.uniform(0, 8e-3, n), rng.uniform(0, 8e-3, n)])
    v = rng.normal(scale=sd, size=(n, 3))
    v[:, 0] += gd * x[:, 2]
    m = np.full(n, 1e-6)
    y = z = np.array([4e-3])
    none = np.zeros((0, 3))
    f = cs.frame_fields(y, z, x, v, m, np.full(n, 1e-4), Lx, W, none, none, none)
    rho = float(f.rho[0, 0])
    assert rho == pytest.approx(n * 1e-6 / (Lx * 64e-6), rel=0.05)
    assert f.momentum[0, 0, 0] / rho == pytest.approx(gd * 4e-3, rel=0.05)
    T = -np.trace(f.kinetic[0, 0]) / (3 * rho)
    # sampling (about 1500 grains under the kernel) and the kernel's own shear: within 10 %
    assert T == pytest.approx(sd ** 2, rel=0.1)


def test_a_section_is_read_back(tmp_path):
    rng = np.random.default_rng(5)
    y, z = np.linspace(0.25e-3, 5.75e-3, 12), np.linspace(0, 6e-3, 13)
    shape = (z.size, y.size)
    A = rng.normal(size=shape + (3, 3))
    stress = -300 * np.eye(3) + 0.5 * (A + np.swapaxes(A, -1, -2))
    sec = cs.Section(y, z, 6e-3, 1e-3, 2500.0, rng.uniform(1000, 1500, shape),
                     rng.uniform(0.5, 0.6, shape), rng.normal(size=shape + (3,)),
                     stress, 0.01 * stress, 7, {"mu": rng.uniform(0, 0.1, shape)})
    cs.write_section(sec, tmp_path / "s.csv")
    back = cs.read_section(tmp_path / "s.csv")
    np.testing.assert_allclose(back.stress, sec.stress, rtol=1e-12)
    np.testing.assert_allclose(back.velocity, sec.velocity, rtol=1e-12)
    np.testing.assert_allclose(back.err["mu"], sec.err["mu"], rtol=1e-12)
    assert back.width == sec.width and back.n_frames == 7
    for name, v in sec.measures().items():
        np.testing.assert_allclose(back.measures()[name], v, rtol=1e-9, err_msg=name)


def test_a_contact_and_a_wall_branch_give_their_stress_with_its_sign():
    """Tension positive: a grain dragged back (-x) by the grain below it gives sigma_xz > 0
    (the material above drags the material below forward); a grain pushed off a wall at
    y = 0 gives sigma_yy < 0 (compression). Integrated over the section and the period,
    each is -f_a r_b."""
    Lx, a = 2e-3, 1e-3
    y = z = _grid(-3e-3, 5e-3, 0.25 * W)
    cell = (y[1] - y[0]) * (z[1] - z[0]) * Lx
    upper, lower = np.array([[1e-3, 1e-3, 2e-3]]), np.array([[1e-3, 1e-3, 1e-3]])
    f = np.array([[-0.3, 0.0, 0.1]])
    one = np.zeros((1, 3))
    st = cs.frame_fields(y, z, upper, one, np.ones(1), np.full(1, 5e-4), Lx, W,
                         upper, lower, f).contact
    assert st[..., 0, 2].sum() * cell == pytest.approx(0.3 * a, rel=1e-6)
    assert st[..., 0, 2].max() > 0 and st[..., 0, 2].min() >= 0
    assert st[..., 2, 2].sum() * cell == pytest.approx(-0.1 * a, rel=1e-6)
    grain = np.array([[1e-3, 0.5e-3, 2e-3]])
    wall = grain.copy()
    wall[0, 1] = 0.0
    push = np.array([[0.0, 0.2, 0.0]])
    sw = cs.frame_fields(y, z, grain, one, np.ones(1), np.full(1, 5e-4), Lx, W,
                         grain, wall, push).contact
    assert sw[..., 1, 1].sum() * cell == pytest.approx(-0.2 * 0.5e-3, rel=1e-6)
    assert sw[..., 1, 1].max() <= 0


def test_the_section_keeps_the_symmetric_stress_and_is_read_back(tmp_path):
    """average() keeps the stress's symmetric part; writing and reading it back changes
    neither it nor any measure."""
    rng = np.random.default_rng(9)
    y, z = np.linspace(0.25e-3, 5.75e-3, 12), np.linspace(0, 6e-3, 13)
    shape = (z.size, y.size)
    frames = []
    for _ in range(6):
        con = -300 * np.eye(3) + rng.normal(scale=20.0, size=shape + (3, 3))
        frames.append(cs.FrameFields(rng.uniform(1000, 1500, shape), rng.uniform(0.5, 0.6, shape),
                                     rng.normal(size=shape + (3,)), np.zeros(shape + (3, 3)),
                                     con, float(rng.uniform(1e-6, 2e-6))))
    sec = cs.average(frames, y, z, 6e-3, 1e-3, 2500.0)
    np.testing.assert_allclose(sec.stress, np.swapaxes(sec.stress, -1, -2), atol=0)
    assert sec.flux == pytest.approx(np.mean([f.flux for f in frames]))
    cs.write_section(sec, tmp_path / "s.csv")
    back = cs.read_section(tmp_path / "s.csv")
    np.testing.assert_allclose(back.stress, sec.stress, rtol=1e-12)
    assert back.flux == sec.flux and back.flux_err == sec.flux_err
    for name, v in sec.measures().items():
        np.testing.assert_allclose(back.measures()[name], v, rtol=1e-9, err_msg=name)
    for name, v in sec.err.items():
        np.testing.assert_allclose(back.err[name], v, rtol=1e-12, err_msg=name)
