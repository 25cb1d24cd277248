"""h_stop of the nonlocal granular fluidity: a layer below h_stop stops, one above flows.

The full bisection (four angles, the mesh, t0) is scripts/hstop-study; here a coarse
layer pair on the inclined plane, the nonlocalHstop tutorial's Allrun and its schema.
"""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import pytest

from conftest import TUTORIALS, copy_case, run
from granular_validation.cases import hstop
from granular_validation.core import case_schema
from granular_validation.core.caseinfo import (check_settings, read_case_settings,
                                               read_raw_settings)
from granular_validation.studies import hstop_study

#: 28 deg: h_stop = 1.95 d, the fastest of the study's angles to settle (the fluidity
#: grows or decays at 2 delta (tan(theta) - mus)/t0 at h = (1 + delta) h_stop)
THETA = 28.0
#: 6 cells across the layer (dx = 0.26 d and 0.41 d): coarse, but the study's simulated
#: h_stop exceeds the formula by about 0.16/nz (+4.3 % at nz = 5, +1.5 % at nz = 11, +2.0 %
#: at 28 deg with nz = 8: doc/nonlocal-hstop.csv), far inside the 20 % and 25 % margins of
#: the two depths; only 2 cells (+25 %) would not be
NZ = 6


@pytest.mark.needs_build
@pytest.mark.parametrize("ratio,expected", [(0.8, "stopped"), (1.25, "flowing")])
def test_layer_below_hstop_stops_above_flows(tutorial, ratio: float, expected: str) -> None:
    """From the Bagnold flowing start, 0.8 h_stop stops (u(surface) below 1e-4 of its
    start and falling) and 1.25 h_stop settles at a finite velocity.

    Measured (28 deg, nz = 6): 0.8 h_stop falls from 1.0e-2 m/s to 4.0e-9 m/s (1.9 times
    the cap's creep) in 0.5 s; 1.25 h_stop settles at 2.3e-3 m/s (0.11 of its start) by
    1 s. About 6 s wall for the two.
    """
    base = read_case_settings(TUTORIALS / "inclinedPlane")
    h = ratio * hstop.formula(base, THETA)
    case = tutorial("inclinedPlane", **{**hstop_study.STUDY_SETTINGS,
                                        **hstop_study.layer_settings(THETA, h, NZ, {"maxDeltaT": "2.5e-4"})})
    hstop.write_flowing_start(case)
    outcome = hstop_study.continue_layer(case, chunks=4)
    assert outcome.state == expected, outcome
    if expected == "flowing":
        assert outcome.u_end > 1e-2 * outcome.u_start, outcome


@pytest.mark.needs_build
def test_tutorial_allrun_prints_stopped_and_flowing(tmp_path: Path) -> None:
    """The tutorial's Allrun (25 deg, 0.8 and 1.25 h_stop, nz = 12, 1.5 s each) ends with
    its check: 'below' stopped, 'above' flowing, exit 0."""
    case = copy_case(TUTORIALS / "nonlocalHstop", tmp_path / "nonlocalHstop")
    shutil.rmtree(case / "0")   # the tutorial's 0.orig is restored in each layer
    proc = run(["./Allrun"], cwd=case)
    out = proc.stdout
    assert "below: h = 0.8 h_stop" in out and "stopped" in out.split("below:")[1].split("\n")[0], out
    assert "above: h = 1.25 h_stop" in out and "flowing" in out.split("above:")[1].split("\n")[0], out
    assert (case / "below" / "system" / "caseSettings").resolve() == \
        (case / "system" / "caseSettings").resolve()


def test_tutorial_passes_its_schema() -> None:
    check_settings(TUTORIALS / "nonlocalHstop", "nonlocalHstop")
    assert set(read_raw_settings(TUTORIALS / "nonlocalHstop")) == \
        set(case_schema.SCHEMAS["nonlocalHstop"].entries)


@pytest.mark.parametrize("key,value,message", [
    ("hBelow", 1.0, "keyword 'hBelow' must be a finite number in (0, 1)"),
    ("hAbove", 0.9, "keyword 'hAbove' must be a finite number in (1, 100]"),
    ("rheology", "localMuI", "keyword 'rheology' must be one of nonlocalFluidity"),
    ("A", 0.0, "keyword 'A' must be a finite number in (0, 100]"),
    ("theta", 20.0, "keyword 'theta' must be above atan(mus) = 20.9 deg"),
])
def test_schema_refuses(key: str, value: object, message: str) -> None:
    settings = read_raw_settings(TUTORIALS / "nonlocalHstop")
    settings[key] = value
    problems = case_schema.check(settings, case_schema.SCHEMAS["nonlocalHstop"])
    assert any(p.startswith(message) for p in problems), problems


def test_layer_depths_follow_the_formula() -> None:
    """h_stop of the tutorial's defaults: (pi/2) 0.48 d/sqrt(tan 25 deg - mus) = 2.59 d."""
    s = read_case_settings(TUTORIALS / "nonlocalHstop")
    d = float(s["d"])
    assert hstop.formula(s) / d == pytest.approx(
        0.5 * math.pi * 0.48 / math.sqrt(math.tan(math.radians(25)) - float(s["mus"])), rel=1e-12)
    assert hstop.layer_depth(s, "hBelow") == pytest.approx(0.8 * hstop.formula(s), rel=1e-12)
