"""Unit tests of the analytic solutions (granular_validation.physics) against closed forms (doc/theory.md §2 and §4)."""

from __future__ import annotations

import importlib
import inspect
import math
import pkgutil

import numpy as np
import pytest

from granular_validation import physics
from granular_validation.physics import bagnold, friction, heap, numerics, pouliquen

# Barker & Gray (JFM 2017) constants
BG = dict(mus=0.342, mu2=0.557, I0=0.069, mu_inf=0.05, alpha=1.9)
# ... and those of its three-term branch (mu_extended)
EXT = {k: BG[k] for k in ("mus", "mu2", "I0", "mu_inf")}
# Jop glass beads from the flow rule (Pouliquen 1999: theta1 = 20.9°, theta2 = 32.76°)
JOP_DESIGN = friction.JopLaw(math.tan(math.radians(20.9)), math.tan(math.radians(32.76)), 0.279)
JOP_2006 = friction.JopLaw(0.38, 0.64, 0.279)          # Jop, Forterre & Pouliquen, Nature 2006
LAGREE = friction.JopLaw(0.32, 0.60, 0.4)              # Lagrée, Staron & Popinet JFM 2011
GERRIS = friction.JopLaw(0.38, 0.38 + 0.26, 0.3)       # Gerris test "bagnold"


def fd(f, x, h=1e-6):
    """Central finite difference with a relative step."""
    dx = h * x
    return (np.asarray(f(x + dx)) - np.asarray(f(x - dx))) / (2 * dx)


# ---------------------------------------------------------------- friction laws


def test_mu_jop_limits_and_vectorisation():
    I = np.array([0.0, 0.279, 1e12])
    mu = friction.mu_jop(I, 0.38, 0.64, 0.279)
    assert mu.shape == (3,)
    np.testing.assert_allclose(mu, [0.38, 0.51, 0.64], rtol=1e-11)
    assert isinstance(friction.mu_jop(0.1, 0.38, 0.64, 0.279), np.floating)
    with pytest.raises(ValueError):
        friction.mu_jop(-1e-3, 0.38, 0.64, 0.279)
    with pytest.raises(ValueError):
        friction.mu_jop(np.nan, 0.38, 0.64, 0.279)


@pytest.mark.parametrize("I", [1e-4, 0.05, 0.3, 3.0])
def test_derivatives_match_finite_differences(I):
    law = friction.BarkerGrayLaw(**BG)
    np.testing.assert_allclose(friction.dmu_jop(I, 0.38, 0.64, 0.279),
                               fd(lambda x: friction.mu_jop(x, 0.38, 0.64, 0.279), I), rtol=1e-7)
    np.testing.assert_allclose(friction.dmu_extended(I, **EXT),
                               fd(lambda x: friction.mu_extended(x, **EXT), I), rtol=1e-7)
    np.testing.assert_allclose(law.dmu(I), fd(law.mu, I), rtol=1e-6)


def test_extended_law_reduces_to_jop():
    I = np.geomspace(1e-6, 1e3, 50)
    np.testing.assert_allclose(friction.mu_extended(I, mus=0.38, mu2=0.64, I0=0.279, mu_inf=0.0),
                               friction.mu_jop(I, 0.38, 0.64, 0.279), rtol=1e-15)
    # (mus I0 + mu2 I + mu_inf I^2)/(I0 + I), the form of Barker & Gray (JFM 2017)
    np.testing.assert_allclose(friction.mu_extended(I, **EXT),
                               (0.342 * 0.069 + 0.557 * I + 0.05 * I**2) / (0.069 + I), rtol=1e-13)


def test_barker_gray_constants():
    I1N, A_minus = friction.barker_gray_constants(**BG)
    # values derived from Barker & Gray's formulas ...
    assert I1N == pytest.approx(3.963e-3, abs=5e-7)
    assert A_minus == pytest.approx(1.564e4, abs=5.0)
    # ... and the precise values computed here (bisection to machine precision)
    assert I1N == pytest.approx(3.962813017307868e-3, rel=1e-11)
    assert A_minus == pytest.approx(1.5640679066430675e4, rel=1e-9)
    law = friction.BarkerGrayLaw(**BG)
    assert (law.I1N, law.A_minus) == (I1N, A_minus)
    assert law.mu_1N == pytest.approx(0.353688008696559, rel=1e-12)
    assert law.mu_1N == pytest.approx(0.3537, abs=5e-5)
    # I1N is a root of the criterion of the three-term law and mu is continuous there
    c = friction.well_posedness_criterion(
        I1N, lambda i: friction.mu_extended(i, **EXT), lambda i: friction.dmu_extended(i, **EXT))
    assert abs(c) < 1e-13
    below = float(law.mu(I1N * (1 - 1e-12)))
    assert below == pytest.approx(law.mu_1N, rel=1e-11)
    assert math.sqrt(BG["alpha"] / math.log(A_minus / I1N)) == pytest.approx(law.mu_1N, rel=1e-13)


def test_barker_gray_law_branches_and_inverse():
    law = friction.BarkerGrayLaw(**BG)
    assert law.mu(0.0) == 0.0 and law.mu_static == 0.0
    I = np.array([1e-6, 1e-3, law.I1N, 0.1, 10.0])
    expected = np.where(I < law.I1N, np.sqrt(1.9 / np.log(law.A_minus / I)),
                        friction.mu_extended(I, **EXT))
    np.testing.assert_allclose(law.mu(I), expected, rtol=1e-14)
    mu = np.linspace(0.2, 1.5, 131)  # creeping branch, three-term branch, beyond mu2
    np.testing.assert_allclose(law.mu(law.inverse(mu)), mu, rtol=1e-13)
    jop = friction.JopLaw(0.38, 0.64, 0.3)
    mu = np.linspace(0.38, 0.6399, 50)
    np.testing.assert_allclose(jop.mu(jop.inverse(mu)), mu, rtol=1e-13)
    with pytest.raises(ValueError):
        jop.inverse(0.64)


# ---------------------------------------------------------------- well-posedness


@pytest.mark.parametrize("law, low, high", [
    (JOP_DESIGN, 0.019350091887371, 0.85226581486577),   # 0.0194 < I < 0.852
    (JOP_2006, 0.019127995222828, 0.86337539598236),
    (LAGREE, 0.013630622791894, 1.810110150647276),      # 0.0136 < I < 1.81
])
def test_well_posed_range_jop(law, low, high):
    lo, hi = friction.well_posed_range(law.mu, law.dmu)
    assert lo == pytest.approx(low, rel=1e-11)
    assert hi == pytest.approx(high, rel=1e-11)
    c = friction.well_posedness_criterion(np.array([0.5 * lo, math.sqrt(lo * hi), 2 * hi]), law.mu, law.dmu)
    assert c[0] > 0 and c[1] < 0 and c[2] > 0


def test_design_rounded_ranges():
    assert friction.well_posed_range(JOP_DESIGN.mu, JOP_DESIGN.dmu) == pytest.approx((0.0194, 0.852), abs=6e-4)
    assert friction.well_posed_range(LAGREE.mu, LAGREE.dmu) == pytest.approx((0.0136, 1.81), rel=3e-3)


def test_well_posed_range_barker_gray():
    lo, hi = friction.well_posed_range(lambda i: friction.mu_extended(i, **EXT),
                                       lambda i: friction.dmu_extended(i, **EXT))
    assert lo == pytest.approx(3.962813017307868e-3, rel=1e-11)
    assert hi == pytest.approx(16.991874741816, rel=1e-11)  # 17.0
    # the regularised law is well posed from the bottom of the scan range up to 17.0
    law = friction.BarkerGrayLaw(**BG)
    assert friction.well_posed_intervals(law.mu, law.dmu) == [(friction.I_SCAN_MIN, pytest.approx(hi, rel=1e-11))]


def test_bisect():
    assert numerics.bisect(lambda x: x * x - 2, 0.0, 2.0) == pytest.approx(math.sqrt(2), rel=1e-15)
    with pytest.raises(ValueError, match="not bracketed"):
        numerics.bisect(lambda x: x * x + 1, -1.0, 1.0)


# ---------------------------------------------------------------- Bagnold flow


def test_gerris_bagnold_surface_velocity():
    """Gerris test 'bagnold': u(h) = 2.0663 with g = h = 1, d = 0.04.

    Reproduced with rho_g = rho_s (phi = 1): Gerris uses one density for I and momentum.
    """
    I_theta = bagnold.inertial_number_on_slope(0.43, GERRIS)
    assert I_theta == pytest.approx(0.3 * (math.tan(0.43) - 0.38) / (0.64 - math.tan(0.43)), rel=1e-14)
    assert I_theta == pytest.approx(0.13003881430430, rel=1e-12)
    u_h = bagnold.bagnold_surface_velocity(1.0, theta=0.43, d=0.04, rho_s=1.0, phi=1.0, g=1.0,
                                           I_theta=I_theta)
    assert u_h == pytest.approx(2.0663, abs=5e-5)
    assert u_h == pytest.approx(2.066310155133123, rel=1e-13)
    # phi = 0.6 would give sqrt(0.6) times less: not the Gerris convention
    u_06 = bagnold.bagnold_surface_velocity(1.0, theta=0.43, d=0.04, rho_s=1.0, phi=0.6, g=1.0,
                                            I_theta=I_theta)
    assert u_06 == pytest.approx(2.066310155133123 * math.sqrt(0.6), rel=1e-13)


def test_inertial_number_general_callable_and_mu_inf():
    theta = math.radians(25)
    jop = friction.JopLaw(math.tan(math.radians(20.9)), math.tan(math.radians(32.76)), 0.279)
    assert bagnold.inertial_number_on_slope(theta, jop.mu) == pytest.approx(
        bagnold.inertial_number_on_slope(theta, jop), rel=1e-12)
    law = friction.BarkerGrayLaw(**BG)
    for th in (math.radians(25), math.radians(35), math.radians(45)):  # 45°: beyond mu2
        I = bagnold.inertial_number_on_slope(th, law)
        assert float(law.mu(I)) == pytest.approx(math.tan(th), rel=1e-13)
        assert bagnold.inertial_number_on_slope(th, law.mu) == pytest.approx(I, rel=1e-10)
    with pytest.raises(ValueError):
        bagnold.inertial_number_on_slope(math.radians(20), jop)  # tan < mus: no flow
    with pytest.raises(ValueError):
        bagnold.inertial_number_on_slope(math.radians(35), jop)  # tan > mu2: accelerates


CASE = dict(h=0.01, theta=math.radians(25), d=5e-4, rho_s=2500.0, phi=0.6, g=9.81)
#: CASE without the depth, for the functions of h
SLOPE = {k: v for k, v in CASE.items() if k != "h"}


def _case_I():
    return bagnold.inertial_number_on_slope(CASE["theta"], JOP_DESIGN)


def test_bagnold_mean_is_three_fifths_of_surface():
    I = _case_I()
    z = np.linspace(0, CASE["h"], 200001)
    u = bagnold.bagnold_velocity(z, I_theta=I, **CASE)
    mean = np.trapezoid(u, z) / CASE["h"]
    um = bagnold.bagnold_mean_velocity(CASE["h"], I_theta=I, **SLOPE)
    us = bagnold.bagnold_surface_velocity(CASE["h"], I_theta=I, **SLOPE)
    assert um == pytest.approx(0.6 * us, rel=1e-15)
    assert mean == pytest.approx(um, rel=1e-8)
    assert u[0] == 0.0


@pytest.mark.parametrize("rho_ambient", [0.0, 1.2])
def test_bagnold_stresses_and_inertial_number(rho_ambient):
    I = _case_I()
    h, th = CASE["h"], CASE["theta"]
    z = np.linspace(0, 0.9 * h, 7)
    args = dict(h=h, theta=th, rho_s=CASE["rho_s"], phi=CASE["phi"], g=CASE["g"],
                rho_ambient=rho_ambient)
    p = bagnold.bagnold_pressure(z, **args)
    tau = bagnold.bagnold_shear_stress(z, **args)
    np.testing.assert_allclose(p, (0.6 * 2500 - rho_ambient) * 9.81 * math.cos(th) * (h - z), rtol=1e-14)
    np.testing.assert_allclose(tau / p, math.tan(th), rtol=1e-14)
    np.testing.assert_allclose(JOP_DESIGN.mu(I), math.tan(th), rtol=1e-14)
    # du/dz of the closed-form profile gives back the uniform I_theta
    u = lambda zz: bagnold.bagnold_velocity(zz, I_theta=I, rho_ambient=rho_ambient, **CASE)
    dudz = fd(u, z[1:])
    rate = bagnold.bagnold_shear_rate(z[1:], I_theta=I, rho_ambient=rho_ambient, **CASE)
    np.testing.assert_allclose(dudz, rate, rtol=1e-7)
    np.testing.assert_allclose(friction.inertial_number(dudz, p[1:], CASE["d"], CASE["rho_s"]), I, rtol=1e-7)


def test_bagnold_buoyancy_and_textbook_formula():
    I = _case_I()
    h, th = CASE["h"], CASE["theta"]
    textbook = (2 / 3) * I / CASE["d"] * math.sqrt(0.6 * 9.81 * math.cos(th)) * h**1.5
    u0 = bagnold.bagnold_surface_velocity(h, I_theta=I, **SLOPE)
    u_air = bagnold.bagnold_surface_velocity(h, I_theta=I, rho_ambient=1.2, **SLOPE)
    assert u0 == pytest.approx(textbook, rel=1e-14)
    assert u_air / u0 == pytest.approx(math.sqrt((1500 - 1.2) / 1500), rel=1e-14)
    with pytest.raises(ValueError):
        bagnold.bagnold_velocity(1.01 * h, I_theta=I, **CASE)
    with pytest.raises(ValueError):
        friction.buoyant_density(2500.0, 0.6, 2000.0)


# ---------------------------------------------------------------- flow rule


def test_equivalent_I0_and_flow_rule():
    th = math.radians(25)
    beads = dict(beta=0.136, d=1.0, L=1.65, phi=0.6, theta=th)
    assert pouliquen.equivalent_I0(**beads) == pytest.approx(0.279, abs=5e-4)
    assert pouliquen.equivalent_I0(**beads) == pytest.approx(0.2794354440480047, rel=1e-14)
    assert pouliquen.equivalent_I0(**beads, slope_normal=True) == pytest.approx(
        0.26602309852737815, rel=1e-14)
    t1, t2, d = math.radians(20.9), math.radians(32.76), 5e-4
    L = 1.65 * d
    assert pouliquen.hstop(th, t1, t2, L) == pytest.approx(
        L * (math.tan(t2) - math.tan(th)) / (math.tan(th) - math.tan(t1)), rel=1e-15)
    assert pouliquen.hstop(th, t1, t2, L) / d == pytest.approx(3.4616131618303, rel=1e-12)  # at 25°
    h = np.array([0.005, 0.01, 0.02])
    for slope_normal in (False, True):
        I0 = pouliquen.equivalent_I0(beta=0.136, d=d, L=L, phi=0.6, theta=th, slope_normal=slope_normal)
        law = friction.JopLaw(math.tan(t1), math.tan(t2), I0)
        I = bagnold.inertial_number_on_slope(th, law)
        fr = pouliquen.bagnold_froude(h, theta=th, d=d, rho_s=2500.0, phi=0.6, g=9.81, I_theta=I,
                                      slope_normal=slope_normal)
        np.testing.assert_allclose(
            fr, pouliquen.pouliquen_froude(h, theta=th, theta1=t1, theta2=t2, L=L, beta=0.136), rtol=1e-13)
    with pytest.raises(ValueError):
        pouliquen.hstop(math.radians(20), t1, t2, L)


def test_froude_conventions():
    th = math.radians(30)
    assert pouliquen.froude_number(2.0, h=0.01, g=9.81) == pytest.approx(2 / math.sqrt(0.0981), rel=1e-15)
    assert pouliquen.froude_number(2.0, h=0.01, g=9.81, theta=th, slope_normal=True) == pytest.approx(
        2 / math.sqrt(0.0981 * math.cos(th)), rel=1e-15)


# ---------------------------------------------------------------- heap flow (SSH)

SSH = dict(W=0.01, theta=math.radians(30), muw=0.3)
GRAIN = dict(d=5e-4, rho_s=2500.0, phi=0.6, g=9.81)


class LinearLaw:
    """mu = mus + I/k: the heap-flow integral then has a closed form."""

    mu_breakpoints = ()

    def __init__(self, mus, k):
        self.mu_static, self.k = mus, k

    def mu(self, I):
        return self.mu_static + np.asarray(I) / self.k

    def dmu(self, I):
        return np.full_like(np.asarray(I, float), 1 / self.k)

    def inverse(self, mu):
        return self.k * (np.asarray(mu) - self.mu_static)


def test_ssh_flowing_depth():
    hc = heap.ssh_flowing_depth(0.01, math.radians(30), 0.38, 0.3)
    assert hc == pytest.approx(0.01 * (math.tan(math.radians(30)) - 0.38) / 0.3, rel=1e-15)
    assert hc == pytest.approx(6.578342306320858e-3, rel=1e-13)
    with pytest.raises(ValueError):
        heap.ssh_flowing_depth(0.01, math.radians(20), 0.38, 0.3)


def test_ssh_exact_for_linear_law():
    law = LinearLaw(0.38, 2.0)
    hc = heap.ssh_flowing_depth(SSH["W"], SSH["theta"], 0.38, SSH["muw"])
    y = np.linspace(0, 1.2 * hc, 25)
    u = heap.ssh_velocity_profile(y, law=law, **SSH, **GRAIN)
    c = math.sqrt(0.6 * 9.81 * math.cos(SSH["theta"]))
    yc = np.minimum(y, hc)
    exact = (2.0 * 0.3 / 0.01) * c / 5e-4 * (hc * (2 / 3) * (hc**1.5 - yc**1.5) - 0.4 * (hc**2.5 - yc**2.5))
    np.testing.assert_allclose(u, exact, rtol=1e-12, atol=1e-15)
    assert (u[y >= hc] == 0).all()


@pytest.mark.parametrize("law", [JOP_2006, friction.BarkerGrayLaw(**BG)], ids=["Jop", "BarkerGray"])
def test_ssh_profile_converges(law):
    hc = heap.ssh_flowing_depth(SSH["W"], SSH["theta"], law.mu_static, SSH["muw"])
    y = np.array([0.0, 0.1 * hc, 0.3 * hc, 0.6 * hc, 0.9 * hc, hc, 1.5 * hc])
    ref = heap.ssh_velocity_profile(y, law=law, **SSH, **GRAIN, n_panels=256, order=10)
    ns = (8, 16, 32, 64, 128)
    errors = np.array([np.abs(heap.ssh_velocity_profile(y, law=law, **SSH, **GRAIN, n_panels=n, order=2)
                              - ref).max() for n in ns])
    assert errors[-1] < 1e-7 * ref[0]
    assert (np.diff(errors) < 0).all()
    # 2-point Gauss is 4th order in the panel size; the steep creeping branch of the
    # Barker-Gray law is pre-asymptotic on the coarse panels
    mean_rate = math.log2(errors[0] / errors[-1]) / (len(ns) - 1)
    assert mean_rate > 3.2, errors
    assert ref[-2] == 0.0 and ref[-1] == 0.0  # u = 0 at and below hc
    assert (np.diff(ref) <= 0).all()          # fastest at the free surface
    # du/dy = -gammadot
    yy = np.array([0.2, 0.4, 0.5]) * hc
    u = lambda s: heap.ssh_velocity_profile(s, law=law, **SSH, **GRAIN, n_panels=256, order=10)
    np.testing.assert_allclose(-fd(u, yy, 1e-5), heap.ssh_shear_rate(yy, law=law, **SSH, **GRAIN),
                               rtol=1e-6)
    # the local rheology reproduces the imposed stress ratio
    I = heap.ssh_inertial_number(yy, law=law, **SSH)
    np.testing.assert_allclose(law.mu(I), heap.ssh_friction(yy, **SSH), rtol=1e-12)


def test_ssh_surface_velocity_value():
    """Regression value for the documented heap-flow case (W 1 cm, 30°, mu_w 0.3, Jop 2006 law)."""
    u = heap.ssh_velocity_profile(0.0, law=JOP_2006, **SSH, **GRAIN)
    assert u == pytest.approx(0.26752165, rel=1e-7)


def test_ssh_rejects_unsteady_surface():
    with pytest.raises(ValueError):
        heap.ssh_velocity_profile(0.0, W=0.01, theta=math.radians(35), muw=0.3, law=JOP_2006, **GRAIN)


# ---------------------------------------------------------------- calling convention

#: Functions whose main argument is more than one value (a function and its bracket, a
#: law as mu and dmu); every other function has at most one positional parameter
MAIN_ARGUMENTS = {"bisect": ("f", "a", "b"), "criterion_roots": ("mu", "dmu"),
                  "well_posed_intervals": ("mu", "dmu"), "well_posed_range": ("mu", "dmu"),
                  "fit_beverloo": ("D", "Q")}


#: Every module of the analytic solutions
PHYSICS = [importlib.import_module(f"granular_validation.physics.{m.name}")
           for m in pkgutil.iter_modules(physics.__path__)]


def _public_functions():
    return [(name, f) for module in PHYSICS for name, f in vars(module).items()
            if inspect.isfunction(f) and f.__module__ == module.__name__
            and not name.startswith("_")]


@pytest.mark.parametrize("name, function", [
    (name, f) for name, f in _public_functions() if len(inspect.signature(f).parameters) > 4])
def test_many_parameters_are_keyword_only(name, function):
    """A function of more than four parameters takes all but its main argument by keyword,
    so that two of them (rho_s and phi, W and theta) cannot be swapped unnoticed."""
    positional = tuple(p.name for p in inspect.signature(function).parameters.values()
                       if p.kind is not inspect.Parameter.KEYWORD_ONLY)
    assert len(positional) <= 1 or positional == MAIN_ARGUMENTS.get(name), positional


def test_positional_physical_parameters_are_refused():
    with pytest.raises(TypeError):
        bagnold.bagnold_velocity(0.0, 0.01, math.radians(25), 5e-4, 2500.0, 0.6, 9.81, 0.1)
    with pytest.raises(TypeError):
        heap.coulomb_plug_acceleration(math.radians(25), 0.1, 0.05, 0.2, 2500.0, 0.6, 9.81)
