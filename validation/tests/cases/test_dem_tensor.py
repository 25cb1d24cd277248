"""The tensorial mu(I) study's pipeline on real LIGGGHTS runs of a few hundred grains
(tutorials/dem/channel; granular_validation.dem.cross_section, tensor_study,
tensor_analysis):

* a channel packing at rest under gravity between its flat walls: the coarse-grained
  cross-section balances the weight, d sigma_ay/dy + d sigma_az/dz = rho g delta_az, within
  5 % of rho g inside it, and the walls' contacts are needed for it (without them the
  balance across the width is off by more than 10 %);
* the reduced study, every step of the full one: a channel run, its section, the measures
  against the plane-shear calibration, the continuum on the same section, figures and
  report; the walls' friction is below the grain-wall contact friction (Coulomb), the
  section holds the grains' mass, the continuum's surface velocity is positive.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from granular_validation.dem import (cross_section as cs, runs as dem,
                                   tensor_analysis, tensor_study)
from granular_validation.dem.tensor_plan import REDUCED, case_of, section_path

pytestmark = pytest.mark.skipif(not dem.shutil.which("liggghts"),
                                reason="LIGGGHTS not installed (scripts/install-dependencies)")

SMALL = {"W": "6", "h": "6", "Lx": "5", "framesPerTime": "1"}


@pytest.fixture(scope="module")
def static_channel(tmp_path_factory):
    """A small channel at theta = 0 run until at rest (the packing, poured without
    rotation, settles again once the grains may roll)."""
    root = tmp_path_factory.mktemp("static")
    case = dem.DemCase(dem.copy_case(dem.DEM_TUTORIALS / "channel", root / "channel"),
                       {**SMALL, "theta": "0", "timePerChunk": "20"})
    dem.prepare(case)
    while len(dem.restarts(case, "flow")) < 2:
        dem.run_chunk(case, "in.flow", "flow")
    return case


def _balance(case: dem.DemCase, with_walls: bool) -> tuple[float, float, float]:
    """The largest residual of the x, y and z momentum balance inside the section (1.75 d
    from the walls, 2.5 d to 4.5 d above the base), over rho g."""
    s = case.settings
    d, W = s["d"], s["W"] * s["d"]
    step = dem.dump_steps(case)[-1]
    atoms, _ = dem.frame(case, step)
    assert np.abs(atoms.array("vx", "vy", "vz")).max() < 1e-6 * math.sqrt(s["g"] * d)
    zb = dem.base_level(atoms)
    y = np.arange(0.0, W + 1e-12, d / 8)
    z = zb + np.arange(1.5 * d, 5 * d, d / 8)
    ff = dem.channel_frame_fields(case, step, y, z, W, walls=with_walls)
    sig = ff.kinetic + ff.contact
    g = s["g"]
    res = [np.gradient(sig[..., a, 1], y, axis=1) + np.gradient(sig[..., a, 2], z, axis=0)
           for a in range(3)]
    res[2] = res[2] - ff.rho * g
    iy = (y >= 1.75 * d) & (y <= W - 1.75 * d)
    iz = (z - zb >= 2.5 * d) & (z - zb <= 4.5 * d)
    scale = float(ff.rho[np.ix_(iz, iy)].max()) * g
    return tuple(float(np.abs(r[np.ix_(iz, iy)]).max()) / scale for r in res)  # type: ignore[return-value]


def test_a_channel_at_rest_balances_its_weight_across_the_section(static_channel):
    rx, ry, rz = _balance(static_channel, with_walls=True)
    assert max(rx, ry, rz) < 0.05, (rx, ry, rz)
    # the flat walls' contacts, branches from the wall to the grain, are what balances
    # the section across its width
    _, ry_without, _ = _balance(static_channel, with_walls=False)
    assert ry_without > 0.10, ry_without


def test_the_wall_fix_stores_coulomb_forces(static_channel):
    """The force each flat wall exerts on a grain at rest pushes it into the channel and
    lies within the grain-wall friction cone."""
    s = static_channel.settings
    atoms, _ = dem.frame(static_channel, dem.dump_steps(static_channel)[-1])
    x, c, f = cs.wall_contacts(atoms, s["W"] * s["d"])
    assert len(f) > 10
    fn = np.abs(f[:, 1])
    ft = np.hypot(f[:, 0], f[:, 2])
    # every wall pushes its grains into the channel
    y = x[:, 1]
    lo = y < 0.5 * s["W"] * s["d"]
    assert (f[lo, 1] > 0).all() and (f[~lo, 1] < 0).all()
    # at rest the stored forces are elastic ones, inside the cone without the cap
    assert (ft <= s["muWall"] * fn * (1 + 1e-6)).all()


@pytest.fixture(scope="module")
def reduced_study(tmp_path_factory):
    out = tmp_path_factory.mktemp("tensor")
    runs = tensor_study.run(out, REDUCED, jobs=1, progress=lambda m: None)
    assert tensor_analysis.analyse(out, REDUCED, processes=1) == 0
    return out, runs


def test_the_reduced_study_runs_every_step(reduced_study):
    out, runs = reduced_study
    row = runs.iloc[0]
    task = REDUCED.tasks[0]
    assert row["state"] in REDUCED.states
    s = case_of(out, task).settings
    d = s["d"]
    # the depth of the grains at their own solid fraction, near the nominal one at 0.6
    assert 0.8 * s["h"] * d < row["depth"] < 1.4 * s["h"] * d
    # Coulomb: the walls cannot hold more than the grain-wall friction
    assert 0 < row["mu_wall"] <= s["muWall"]
    sec = cs.read_section(section_path(out, task))
    atoms, _ = dem.frame(case_of(out, task),
                         dem.dump_steps(case_of(out, task))[-1])
    mass = float(atoms.data.loc[atoms.data["type"] != dem.WALL_TYPE, "mass"].sum())
    cell = (sec.y[1] - sec.y[0]) * (sec.z[1] - sec.z[0]) * s["Lx"] * d
    # the kernel spills past the walls and below the base level: a few per cent
    assert 0.85 * mass < np.nansum(sec.rho) * cell <= 1.0001 * mass
    # the grains' flux, summed grain by grain, and the section's momentum over rho_s,
    # which misses what the kernel spreads past the walls and the base
    q_grid = np.nansum(sec.rho * sec.velocity[..., 0]) * cell / (s["Lx"] * d) / s["rho"]
    assert sec.flux > 0
    assert 0.85 * sec.flux < q_grid <= 1.0001 * sec.flux
    pts = pd.read_csv(out / f"{task.name}_points.csv")
    sheared = pts[pts["sheared"]]
    assert len(sheared) > 20
    # the shear stress drives the shear: the traction on the section is along the
    # velocity gradient, not against it (a sign error gives 180 deg)
    assert sheared["shear_angle"].median() < 45.0
    # on a tilted layer every sheared point carries a friction between the grains'
    # static one and the layer's slope plus what its walls add
    assert 0.5 * math.tan(math.radians(s["theta"])) < sheared["mu"].median() < 1.0
    summary = pd.read_csv(out / "summary.csv")
    assert summary["points_sheared"].iloc[0] == len(sheared)
    comp = pd.read_csv(out / "continuum.csv").set_index("rheology")
    assert comp.loc["local", "u_surface_continuum"] > 0
    # the reduced channel has no bulk to fit its own mu(I) to: the other four runs
    assert set(comp.index) == {"local", "nonlocal", "nonlocalGlassA", "nonlocalLowA"}
    for name in ("dem-tensor-sections", "dem-tensor-surface", "dem-tensor-misalignment",
                 "dem-tensor-muI"):
        assert (out / f"{name}.png").stat().st_size > 5000
        assert (out / f"{name}.pdf").is_file()
    text = (out / "dem-tensor.md").read_text()
    assert "core-seconds" in text and task.name in text
