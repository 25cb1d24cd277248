"""The DEM calibration pipeline (LIGGGHTS cases of tutorials/dem, granular_validation.dem.runs,
dem_study, dem_analysis): real LIGGGHTS runs of a few hundred grains.

* a static packing under gravity: sigma_zz = -int rho g dz within 2 % (1 d above the base
  to 2 d below the surface), the kernel conserves the mass to 1e-5, and the stress
  integrated over the layer is symmetric to 1e-3 of its trace (the grains' torque balance);
* the reduced study (``dem_study --reduced``): every step of the full one, on both cores;
  the plane shear's bulk (coarse-grained) mu agrees with the wall's tau/P (the shear
  stress is uniform across the gap) and the steady state is detected;
* the fit recovers known mu(I) and phi(I) from synthetic DEM-like points.
"""

from __future__ import annotations

import json
import math
import re

import numpy as np
import pandas as pd
import pytest

from granular_validation.dem import (analysis as dem_analysis, calibration,
                                   coarse_graining as cg, runs as dem,
                                   study as dem_study)
from granular_validation.dem.plan import REDUCED

# ---------------------------------------------------------------------------------------
# Pure functions
# ---------------------------------------------------------------------------------------

def test_hertz_stiffness_number_is_the_tangent_stiffness():
    E, nu, P, d = 1e9, 0.3, 500.0, 1e-3
    e_star, r_star = E / (2 * (1 - nu ** 2)), d / 4
    F = lambda delta: 4 / 3 * e_star * math.sqrt(r_star) * delta ** 1.5  # noqa: E731
    delta = (P * d * d / (4 / 3 * e_star * math.sqrt(r_star))) ** (2 / 3)
    h = 1e-6 * delta
    kn = (F(delta + h) - F(delta - h)) / (2 * h)
    assert dem.hertz_stiffness_number(E, nu, P, d) == pytest.approx(kn / (P * d), rel=1e-8)
    # the tutorials' grains are in the rigid limit at the plane shear's pressure
    s = dem.DemCase(dem.DEM_TUTORIALS / "planeShear").settings
    assert dem.hertz_stiffness_number(s["E"], s["nu"], s["P"], s["d"]) >= 1e4


def test_settings_and_unknown_override(tmp_path):
    case = dem.copy_case(dem.DEM_TUTORIALS / "planeShear", tmp_path / "planeShear")
    s = dem.DemCase(case, {"I": "0.05"}).settings
    assert s["I"] == 0.05 and s["mup"] == 0.5 and s["e"] == 0.5
    with pytest.raises(dem.DemError, match="unknown setting.*'Iota'"):
        dem.DemCase(case, {"Iota": "1"})


def test_every_dem_setting_is_documented():
    text = (dem.DEM_TUTORIALS.parents[1] / "doc" / "parameters.md").read_text()
    words = {w for span in re.findall(r"`([^`\n]+)`", text)
             for w in re.findall(r"[A-Za-z][A-Za-z0-9_]*", span)}
    for path in [dem.DEM_TUTORIALS / "grains.lmp",
                 *sorted(dem.DEM_TUTORIALS.glob("*/settings.lmp"))]:
        missing = sorted(set(dem.read_settings(path)) - words)
        assert not missing, f"{path}: settings missing from doc/parameters.md: {missing}"


def test_steady_window_tells_drift_from_noise():
    rng = np.random.default_rng(3)
    x = np.linspace(0, 3, 600)
    noise = 0.02 * rng.standard_normal(x.size)
    steady, _ = dem.steady_window(x, {"mu": (0.4 + noise, 0.005)}, 1.0, 1.0)
    assert steady
    drifting, tests = dem.steady_window(x, {"mu": (0.4 + 0.05 * x + noise, 0.005)}, 1.0, 1.0)
    assert not drifting and not tests[0].passed
    early, _ = dem.steady_window(x[:100], {"mu": (0.4 + noise[:100], 0.005)}, 1.0, 1.0)
    assert not early   # before the minimum strain
    # a noisy series near zero (a layer coming to rest) is not resolved: not steady
    resting, _ = dem.steady_window(x, {"u": (0.003 + noise, 1e-6, 0.05)}, 1.0, 1.0)
    assert not resting
    assert dem.steady_window(x, {"u": (0.4 + noise, 1e-6, 0.05)}, 1.0, 1.0)[0]


def test_fit_recovers_known_laws_from_noisy_points():
    rng = np.random.default_rng(11)
    I = np.array([0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.4, 0.7])
    mus, mu2, I0 = 0.36, 0.62, 0.32
    err = 0.004 * np.ones_like(I)
    mu = np.asarray(calibration.evaluate("JopPouliquen", I, {"mus": mus, "mu2": mu2, "I0": I0}))
    phi = 0.60 - 0.22 * I
    points = pd.DataFrame({"I": I, "mu": mu + err * rng.standard_normal(I.size),
                           "mu_err": err, "phi": phi + 5e-4 * rng.standard_normal(I.size),
                           "phi_err": 5e-4 * np.ones_like(I)})
    fits = dem_analysis.fit_laws(points)
    jp = fits["JopPouliquen"]
    for name, true in (("mus", mus), ("mu2", mu2), ("I0", I0)):
        assert abs(jp.params[name] - true) <= 3 * jp.errors[name], name
    assert fits["mu"] is jp            # no mu_inf asked for by these points
    p = fits["phi"].params
    assert p["phi_max"] == pytest.approx(0.60, abs=2e-3)
    assert p["phi_max"] - p["phi_min"] == pytest.approx(0.22, abs=1e-2)


# ---------------------------------------------------------------------------------------
# A static packing under gravity (LIGGGHTS)
# ---------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def static_packing(tmp_path_factory):
    root = tmp_path_factory.mktemp("dem-static")
    path = dem.copy_case(dem.DEM_TUTORIALS / "inclinedPlane", root / "inclinedPlane")
    case = dem.DemCase(path, {"Lx": "8", "Ly": "5", "h": "8", "theta": "0",
                              "thetaStart": "0", "timePerChunk": "4"})
    dem.prepare(case)
    for _ in range(3):           # rotation switched on: the packing settles again
        dem.run_chunk(case, "in.flow", "flow")
    step = dem.dump_steps(case)[-1]
    atoms, contacts = dem.frame(case, step)
    return case, atoms, contacts


def test_static_packing_is_hydrostatic(static_packing):
    case, atoms, contacts = static_packing
    s = dem.incline_series(case)
    mobile = atoms.data[atoms.data["type"] == 1]
    v_rms = math.sqrt(2 * s["keFlow"].iloc[-1] / mobile["mass"].sum())
    # at rest: the grains rattle at under 3e-3 sqrt(g d), so inertia is below 1e-5 of the weight
    assert v_rms < 3e-3 * math.sqrt(case.settings["g"] * case.settings["d"]), \
        "the packing has not come to rest"
    d, g = case.settings["d"], case.settings["g"]
    zb = dem.base_level(atoms)
    top = float(atoms.data["z"].max())
    z = np.arange(zb - 2 * d, top + 3 * d, 0.25 * d)
    p = dem.profiles_of_steps(case, [atoms.timestep], z, 0.5 * d)[0]
    weight = np.array([np.trapezoid(p.density[i:], z[i:]) for i in range(z.size)]) * g
    inner = (z >= zb + d) & (z <= top - 2 * d)
    rel = np.abs(p.stress[inner, 2, 2] + weight[inner]) / weight[inner]
    assert rel.max() < 0.02, f"sigma_zz off the hydrostatic weight by {rel.max():.3%}"
    # the kernel conserves the mass of the moving grains
    mobile = atoms.data[atoms.data["type"] == 1]["mass"].sum()
    assert np.trapezoid(p.density, z) * atoms.area == pytest.approx(mobile, rel=1e-5)


def test_static_packing_stress_is_symmetric(static_packing):
    case, atoms, contacts = static_packing
    d = case.settings["d"]
    x_i, x_j, f = dem.contacts_with_glued_as_walls(atoms, contacts)
    z = np.arange(-3 * d, float(atoms.data["z"].max()) + 3 * d, 0.25 * d)
    sigma = cg.contact_stress_profile(z, x_i, x_j, f, atoms.area,
                                      cg.make_kernel("gaussian", 0.5 * d), atoms.box_lengths)
    total = np.trapezoid(sigma, z, axis=0)
    asym = np.abs(total - total.T).max()
    assert asym < 1e-3 * abs(np.trace(total)), asym / abs(np.trace(total))


# ---------------------------------------------------------------------------------------
# The reduced study: every step of the pipeline
# ---------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def reduced_study(tmp_path_factory):
    out = tmp_path_factory.mktemp("dem-study")
    runs = dem_study.run(out, REDUCED, jobs=2, progress=lambda m: None)
    assert dem_analysis.analyse(out, REDUCED) == 0
    return out, runs


def test_reduced_study_runs_every_step(reduced_study):
    out, runs = reduced_study
    # a few hundred grains are noisy: a short run may end unsteady by the halves test
    assert set(runs["state"]) <= {"steady", "stopped", "unsteady"}, runs[["name", "state"]]
    assert (runs["state"] != "unsteady").sum() >= len(runs) // 2
    for name in ("shear_points.csv", "fits.json", "incline_points.csv", "continuum.csv",
                 "hstop.csv", "dem-muI.png", "dem-phiI.png", "dem-profiles.png",
                 "dem-loop.png", "dem-calibration.md"):
        assert (out / name).is_file(), name
    comp = pd.read_csv(out / "continuum.csv")
    assert set(comp["rheology"]) == {"local", "nonlocal"}
    assert np.isfinite(comp["bulk_rel_L2"]).all()


def test_local_rheology_flows_where_the_dem_layer_stopped(reduced_study):
    out, _ = reduced_study
    hs = pd.read_csv(out / "hstop.csv")
    assert hs["stopped"].any(), "the reduced study's thin layer should stop"
    local = json.loads((out / "hstop_local.json").read_text())
    assert local is not None, "no local run of the stopped layer"
    # the local mu(I) law has no h_stop: the same layer flows at a finite velocity
    assert local["u_surface"] > 1e-3
    # the thin layer's depth is measured (volume over the interior's solid fraction)
    assert 1.5 < hs["h/d"].iloc[0] < 4.5


def test_hstop_layer_is_brought_to_its_angle_at_start_time(reduced_study):
    out, _ = reduced_study
    plan = REDUCED
    task = next(t for t in plan.tasks() if t.name.startswith("hstop_"))
    s = dem.incline_series(dem.DemCase(out / "cases" / task.name, task.overrides))
    final = s[np.isclose(s["angleNow"], plan.hstop_angle)]
    steep = s[np.isclose(s["angleNow"], plan.hstop_angle + plan.hstop_start_angle_offset)]
    assert not steep.empty and not final.empty
    assert abs(final["t_star"].iloc[0] - plan.hstop_start_time) < 1.0


def test_capped_contact_forces_balance_the_grains(reduced_study):
    """Each moving grain's contact forces (as coarse-grained: Coulomb-capped) plus its
    weight give the force LIGGGHTS integrated (the atom dump's f), in a flowing layer;
    the raw pair/gran/local forces of sliding contacts exceed the Coulomb cap."""
    out, _ = reduced_study
    task = next(t for t in REDUCED.tasks() if t.name.startswith("incline_"))
    case = dem.DemCase(out / "cases" / task.name, task.overrides)
    atoms, contacts = dem.frame(case, dem.dump_steps(case)[-1])
    x_i, x_j, f_raw = cg.contact_arrays(contacts, atoms)
    f = dem.coulomb_capped(x_i, x_j, f_raw, case.settings["mup"], atoms.box_lengths)
    assert np.mean(np.linalg.norm(f - f_raw, axis=1) > 0) > 0.05
    theta = math.radians(case.settings["theta"])
    g = case.settings["g"] * np.array([math.sin(theta), 0.0, -math.cos(theta)])
    data = atoms.data.reset_index(drop=True)
    row = pd.Series(np.arange(len(data)), index=data["id"].to_numpy())
    net = data[["mass"]].to_numpy(float) * g
    i1 = row.loc[contacts.data["id1"].to_numpy()].to_numpy()
    i2 = row.loc[contacts.data["id2"].to_numpy()].to_numpy()
    np.add.at(net, i1, f)
    np.add.at(net, i2, -f)
    moving = (data["type"] == 1).to_numpy() & (data["z"] - data["radius"] > 0).to_numpy()
    weight = data["mass"].to_numpy(float)[moving] * case.settings["g"]
    err = np.linalg.norm(net[moving] - data[["fx", "fy", "fz"]].to_numpy(float)[moving],
                         axis=1) / weight
    assert np.median(err) < 0.05 and np.percentile(err, 90) < 0.5, np.percentile(err, [50, 90])


def test_series_of_restarted_chunks_are_joined_once(tmp_path):
    case = dem.copy_case(dem.DEM_TUTORIALS / "planeShear", tmp_path / "planeShear")
    (case / "series").mkdir()
    header = "# Time-averaged data for fix series\n# TimeStep v_time v_tau\n"
    (case / "series" / "series.0.dat").write_text(header + "10 1 5\n20 2 6\n30 3 7\n")
    # a killed chunk restarted from step 20 repeats step 30 with the new value
    (case / "series" / "series.20.dat").write_text(header + "30 3 8\n40 4 9\n")
    s = dem.read_series(dem.DemCase(case))
    assert s["step"].tolist() == [10, 20, 30, 40]
    assert s["tau"].tolist() == [5, 6, 8, 9]


def test_plane_shear_bulk_stress_matches_the_walls(reduced_study):
    out, _ = reduced_study
    points = pd.read_csv(out / "shear_points.csv")
    for task in (t for t in REDUCED.tasks() if t.kind == "shear"):
        # the glued walls hold every moving grain between them
        case = dem.DemCase(out / "cases" / task.name, task.overrides)
        atoms, _ = dem.frame(case, dem.dump_steps(case)[-1])
        walls = np.sort(atoms.data.loc[atoms.data["type"] == 2, "z"].to_numpy())
        split = walls[np.argmax(np.diff(walls))]          # the gap between the two walls
        bottom, top = walls[walls <= split], walls[walls > split]
        moving = atoms.data.loc[atoms.data["type"] == 1, "z"]
        assert moving.min() > bottom.min() and moving.max() < top.max(), task.name
    for _, p in points.iterrows():
        err = math.hypot(p["mu_err"], p["mu_wall_err"])
        assert abs(p["mu"] - p["mu_wall"]) <= 3 * err + 0.01, p["name"]
        assert 0.5 < p["phi"] < 0.64, p["name"]
        assert p["I"] > 0
