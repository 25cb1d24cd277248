"""Ill-posedness made visible (studies.well_posedness_study, doc/validation.md
"Well-posedness"): a plane wave on a steady uniform layer grows or decays at the rate of
the short-wave dispersion relation (Barker, Schaeffer, Bohorquez & Gray, JFM 2015), the
reduced version of scripts/well-posedness-study (about a minute and a half)."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from granular_validation.core import foamio, paths
from granular_validation.core.run import prepare, run_solver
from granular_validation.physics.friction import JopLaw, well_posed_range
from granular_validation.studies import well_posedness_study as study

CASES = {c.name: c for c in study.mode_runs()}


@pytest.fixture(scope="module")
def out(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("wellPosedness")


def _run(out: Path, name: str, **changes) -> study.GrowthResult:
    return study.run_case(out, replace(CASES[name], **changes))


@pytest.mark.needs_build
def test_jop_low_inertial_number_waves_grow_at_the_theory_rate(out: Path) -> None:
    """I = 0.005 < 0.0194: the fastest short wave grows, at -F = 2.8 % of its viscous
    rate; at mid-depth within 20 % of the theory already at 5 waves across h (the
    study's acceptance is from 10, where the whole band 0.35-0.65 h meets it)."""
    r = _run(out, "mode-JopPouliquen-I0.005-waves5-nz256")
    assert r.F < 0 and r.sigma > 0
    assert abs(r.ratio - 1) <= study.RATE_TOLERANCE
    # the fit spans a real part of the growth, not a transient
    assert r.window >= 0.2


@pytest.mark.needs_build
def test_jop_inside_its_range_waves_decay_at_the_theory_rate(out: Path) -> None:
    r = _run(out, "mode-JopPouliquen-I0.1-waves5-nz256")
    assert r.F > 0 and r.sigma < 0
    assert abs(r.ratio - 1) <= study.RATE_TOLERANCE


@pytest.mark.needs_build
def test_barker_gray_waves_decay_at_the_same_inertial_number(out: Path) -> None:
    """The same I, the same wave: the partially regularised law damps it. Its F is only
    0.002, and at 5 waves across h the depth's terms are of that size (the study's
    1.9 times the theory): asserted are the sign and the rate within 0.003 of the
    viscous rate of the theory's, against the Jop-Pouliquen law's growth at 0.028."""
    r = _run(out, "mode-BarkerGray-I0.005-waves5-nz256", e_folds=0.25)
    assert r.F > 0
    assert r.sigma < 0
    assert abs(r.sigma - r.sigma_theory) <= 0.003 * r.viscous_rate


@pytest.mark.needs_build
def test_nonlocal_waves_decay_as_a_newtonian_fluid(out: Path) -> None:
    r = _run(out, "mode-nonlocalFluidity-I0.005-waves10-nz512")
    assert r.F == 1.0 and r.sigma < 0
    assert abs(r.ratio - 1) <= study.RATE_TOLERANCE


def test_cases_span_both_sides_of_the_jop_range() -> None:
    settings = study.read_case_settings(study.TUTORIAL)
    law = JopLaw(*(float(settings[k]) for k in ("mus", "mu2", "I0")))
    lo, hi = well_posed_range(law.mu, law.dmu)
    Is = sorted({c.I for c in CASES.values()})
    assert Is[0] < lo < Is[1] < hi < Is[2]
    # each mode is one wavelength along the period and 51 rows a wavelength across h
    for c in CASES.values():
        s = study.case_settings(c, settings)
        w = study.mode_direction(settings, c.I)
        assert float(s["L"]) == pytest.approx(c.h * math.tan(w) / c.waves, rel=1e-12)
        assert c.nz / c.waves == pytest.approx(51.2, rel=2e-3)


def test_acceptance_fails_on_wrong_physics() -> None:
    """The study's acceptance refuses a rate off the theory, a growing wave of a
    well-posed law and an ill-posed rate that does not grow with k."""
    import pandas as pd

    rows = [dict(name="mode-JopPouliquen-I0.005-waves5-nz256", law="JopPouliquen", I=0.005,
                 sigma=1.0, ratio=1.0, F=-0.03, cells_per_wave=51.2),
            dict(name="mode-JopPouliquen-I0.005-waves20-nz1024", law="JopPouliquen", I=0.005,
                 sigma=16.0, ratio=1.0, F=-0.03, cells_per_wave=51.2),
            dict(name="mode-BarkerGray-I0.005-waves10-nz512", law="BarkerGray", I=0.005,
                 sigma=-1.0, ratio=1.1, F=0.002, cells_per_wave=51.2)]
    good = pd.DataFrame(rows)
    assert study.acceptance(good)
    for change in ({"ratio": 1.3}, {"sigma": -1.0}):
        bad = good.copy()
        for key, value in change.items():
            bad.loc[2, key] = value if key == "ratio" else 1.0
        assert not study.acceptance(bad)
    slow = good.copy()
    slow.loc[1, "sigma"] = 3.0
    assert not study.acceptance(slow)


@pytest.mark.needs_build
@pytest.mark.parametrize("theta, law, ill_posed", [
    (21.13, "JopPouliquen", True),     # I = 0.005: below the range 0.0194 < I < 0.852
    (25.0, "JopPouliquen", False),     # I = 0.13: inside it, once started
    (21.13, "BarkerGray", False),      # the same slope: Barker-Gray's low-I branch
    (21.13, "nonlocalFluidity", False),  # the fluidity: well posed at every I
    (34.0, "chute", True),             # the chute's fit (mus 0.54, mu2 0.68): at no I
])
def test_diagnostics_report_the_share_outside_the_well_posed_range(
        tmp_path: Path, theta: float, law: str, ill_posed: bool) -> None:
    """The inclined-plane tutorial started from rest: granularDiagnostics writes the
    shares of the granular cells not capped whose I lies below/above the law's range,
    and the log warns once, naming the law and the range, when they pass 1 %. At 25 deg
    the layer's start passes through low I (the warning comes then), its steady state
    is inside the range."""
    settings = {"theta": repr(theta), "endTime": "3", "writeInterval": "3", "nz": "16",
                "nzAir": "4"}
    if law == "nonlocalFluidity":
        settings.update(rheology=law, localFluidity="JopPouliquen")
    elif law == "chute":
        settings.update(mus="0.54", mu2="0.68", I0="0.3", endTime="0.05",
                        writeInterval="0.05")
    else:
        settings["frictionLaw"] = law
    case = prepare(study.TUTORIAL, tmp_path / "plane", settings)
    run_solver(case)
    diag = foamio.read_time_series(case, "granularDiagnostics", "granularDiagnostics.dat")
    assert {"illPosedLowFraction", "illPosedHighFraction"} <= set(diag.columns)
    steady = diag[diag["Time"] >= (2.0 if law != "chute" else 0.0)]
    low = steady["illPosedLowFraction"].to_numpy()
    high = steady["illPosedHighFraction"].to_numpy()
    log = "".join(p.read_text() for p in sorted(case.glob("log.granularInterFoam*")))
    warnings = log.count("lie outside")
    if law == "chute":
        # no interval: the summary, the warning and the header say so, and every cell
        # that flows counts as above it
        assert "well posed for  no I" in log and "is well posed (no I;" in log
        assert warnings == 1
        header = (case / "postProcessing" / "granularDiagnostics" / "0"
                  / "granularDiagnostics.dat").read_text().splitlines()[0]
        assert "well-posed range no I" in header
        from granular_validation.studies import law_convergence
        assert law_convergence.well_posed_interval(case) == (0.0, 0.0)
        assert (low == 0).all() and high[-1] > 0.9
        return
    assert (high == 0).all()
    if ill_posed:
        # every granular cell flows at I = 0.005 (none is capped)
        assert low.min() == pytest.approx(1.0)
        assert warnings == 1
        assert "JopPouliquen law of the localMuI rheology" in log
        assert "0.0193" in log.split("lie outside")[1][:200]
    else:
        assert (low == 0).all()
        if law != "JopPouliquen":
            assert warnings == 0
        else:
            assert warnings == 1
            at = float(log.split("lie outside")[0].rsplit("At time ", 1)[1].split(",")[0])
            started = diag[diag["illPosedLowFraction"] > 0.01]["Time"]
            assert at == pytest.approx(started.iloc[0], rel=1e-6)
            assert started.iloc[-1] < 1.5


@pytest.mark.parametrize("header, interval", [
    ("# Granular phase alpha.grains: ...; fractions of them, not capped, below and above the "
     "well-posed range 0.0136 < I < 1.81 (all above where it is empty)", (0.0136, 1.81)),
    ("# Granular phase alpha.grains: ...; fractions of them, not capped, below and above the "
     "well-posed range no I (all above where it is empty)", (0.0, 0.0)),
])
def test_law_convergence_reads_the_interval_of_the_diagnostics(tmp_path: Path, header: str,
                                                               interval: tuple) -> None:
    """The convergence study reads the law's interval from the diagnostics' header, also
    for a law well posed at no I (the chute's Jop-Pouliquen law, mus 0.54, mu2 0.68)."""
    from granular_validation.studies import law_convergence

    folder = tmp_path / "postProcessing" / "granularDiagnostics" / "0"
    folder.mkdir(parents=True)
    (folder / "granularDiagnostics.dat").write_text(
        header + "\n# Time\tvolume\n0.1\t1\n")
    assert law_convergence.well_posed_interval(tmp_path) == pytest.approx(interval)


def test_chute_law_is_well_posed_at_no_inertial_number() -> None:
    """The chute tutorial's mu(I) (Holyoake & McElwaine's fit) has C > 0 at every I: no
    well-posed interval, as the diagnostics report it."""
    from granular_validation.physics.friction import well_posedness_criterion

    settings = study.read_case_settings(paths.TUTORIALS_DIR / "holyoakeChute38")
    law = JopLaw(*(float(settings[k]) for k in ("mus", "mu2", "I0")))
    I = np.geomspace(1e-8, 1e4, 2000)
    assert (well_posedness_criterion(I, law.mu, law.dmu) > 0.1).all()


def test_law_convergence_changes_between_meshes() -> None:
    import pandas as pd

    from granular_validation.studies import law_convergence

    table = pd.DataFrame({"tutorial": ["columnCollapse"] * 3, "law": ["JP"] * 3,
                          "mesh": ["L0over31", "L0over16", "L0over22"],
                          "cells": [87668, 23296, 44044]})
    for answer in law_convergence.ANSWERS["columnCollapse"]:
        table[answer] = [1.2, 1.0, 1.1]
    changes = law_convergence.mesh_changes(table)
    assert list(changes.meshes) == ["L0over16 -> L0over22", "L0over22 -> L0over31"]
    first = law_convergence.ANSWERS["columnCollapse"][0]
    assert changes[first].to_numpy() == pytest.approx([0.1, 1.2 / 1.1 - 1])
