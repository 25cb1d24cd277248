"""Restart and parallel runs of the inclined plane and the heap flow give the uninterrupted serial result."""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

from conftest import run, set_entry
from granular_validation.core import foamio

pytestmark = pytest.mark.needs_build

#: Per tutorial: settings of a 6 s run written every second (the heap flow at its
#: default mesh, nz 40, with its sidewallFriction fvOption)
SETTINGS = {
    "inclinedPlane": dict(nz=16, nzAir=4, endTime=6, writeInterval=1),
    "SSH": dict(endTime=6, writeInterval=1),
}
TUTORIALS = pytest.mark.parametrize("name", sorted(SETTINGS))


def _velocity(case: Path, time: str) -> np.ndarray:
    return foamio.read_internal_field(case / time / "U")


def _relative_difference(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.max(np.abs(a - b)) / np.max(np.abs(a)))


@TUTORIALS
def test_restart_from_latest_time(tutorial, name: str) -> None:
    """Stopped at 3 s and restarted (startFrom latestTime) to 6 s: U within 1e-8 and U,
    p_rgh, alpha and phi of 6 s the uninterrupted run's to the bit (the tutorials write 17
    digits and a restart takes the steps of the run it resumes; with 12 digits U had
    differed by 3e-10 on the inclined plane, 2.6e-11 on the heap flow)."""
    full = tutorial(name, **SETTINGS[name])
    full = full.rename(full.parent / "uninterrupted")
    run(["granularInterFoam"], cwd=full)

    parts = tutorial(name, **{**SETTINGS[name], "endTime": 3})
    run(["granularInterFoam"], cwd=parts)
    set_entry(parts, "system/caseSettings", "endTime", "6")
    second = run(["granularInterFoam"], cwd=parts)
    # The second run starts from the written 3 s, not from 0
    assert "Create time" in second.stdout
    first_step = re.search(r"^Time = (\S+)$", second.stdout, re.MULTILINE)
    assert first_step and float(first_step.group(1)) > 3.0

    assert _relative_difference(_velocity(full, "6"), _velocity(parts, "6")) < 1e-8
    for field in ("U", "p_rgh", "alpha.grains", "phi"):
        assert (full / "6" / field).read_bytes() == (parts / "6" / field).read_bytes(), field


@TUTORIALS
def test_parallel_equals_serial(tutorial, name: str) -> None:
    """decomposePar (simple, 2 slabs across the depth), mpirun -np 2 -parallel,
    reconstructPar: U within 1e-5 of serial (measured 1.6e-6 on the inclined plane, 3.5e-6 on
    the heap flow)."""
    serial = tutorial(name, **SETTINGS[name])
    serial = serial.rename(serial.parent / "serial")
    run(["granularInterFoam"], cwd=serial)

    parallel = tutorial(name, **SETTINGS[name])
    run(["decomposePar"], cwd=parallel)
    run(["mpirun", "-np", "2", "granularInterFoam", "-parallel"], cwd=parallel)
    run(["reconstructPar", "-latestTime"], cwd=parallel)

    assert (parallel / "processor1").is_dir()
    assert _relative_difference(_velocity(serial, "6"), _velocity(parallel, "6")) < 1e-5


def test_hydrostatic_first_step(tutorial) -> None:
    """The first step from rest sees the hydrostatic grain pressure and does not jump.

    With hydrostaticInitialisation the grain pressure used in the first step is
    (phi rhoS - rhoAir) g cos(theta) (h - z) to 1 % at the bed cell (without it,
    pMin); no grain moves faster than free sliding, |U| <= g sin(theta) dt.
    """
    import math

    from granular_validation.physics import bagnold
    from granular_validation.core.caseinfo import read_case_settings

    case = tutorial("inclinedPlane", nz=16, nzAir=4, endTime=1e-4, writeInterval=1e-4, maxDeltaT=1e-4)
    run(["granularInterFoam"], cwd=case)
    s = read_case_settings(case)
    theta, h, g = math.radians(float(s["theta"])), float(s["h"]), float(s["g0"])
    z_bed = 0.5 * h / 16
    expected = float(bagnold.bagnold_pressure(z_bed, h=h, theta=theta, rho_s=float(s["rhoS"]),
                                              phi=float(s["phi"]), g=g,
                                              rho_ambient=float(s["rhoAir"])))
    p_bed = float(foamio.read_internal_field(case / "0.0001" / "pGrain")[0])
    assert abs(p_bed - expected) < 1e-2 * expected, (p_bed, expected)
    u = _velocity(case, "0.0001")
    assert np.max(np.linalg.norm(u, axis=1)) <= g * math.sin(theta) * 1e-4 * 1.01


def test_blow_up_writes_nothing(tutorial) -> None:
    """A run that blows up stops with a non-zero exit and writes nothing: the last good
    time stays on disk, finite, and no later time appears.

    The inclined plane runs to 0.1 s, then continues with a momentum source of 1e160
    N/m3 (OpenFOAM's vectorSemiImplicitSource: valid input that no physics survives).
    With OpenFOAM's floating-point trap (the default) the first overflow stops the run
    (sigFpe); without it (FOAM_SIGFPE=false) the NaN stops the linear solver's
    bookkeeping, or the solver's own check of U and p, before the write.
    """
    import os

    case = tutorial("inclinedPlane", nz=8, nzAir=2, endTime=0.1, writeInterval=0.1)
    run(["granularInterFoam"], cwd=case)
    good = _velocity(case, "0.1")
    assert np.isfinite(good).all() and np.abs(good).max() > 0

    set_entry(case, "system/caseSettings", "endTime", "0.2")
    (case / "constant" / "fvOptions").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary; object fvOptions; }\n"
        "blowUp\n{\n    type vectorSemiImplicitSource;\n    active true;\n"
        "    selectionMode all;\n    volumeMode specific;\n"
        "    injectionRateSuSp { U ((1e160 0 0) 0); }\n}\n")
    for trap in ("true", "false"):
        env = {**os.environ, "FOAM_SIGFPE": trap}
        proc = subprocess.run(["granularInterFoam"], cwd=case, capture_output=True, text=True,
                              env=env, timeout=300)
        out = proc.stdout + proc.stderr
        assert proc.returncode != 0, out[-1500:]
        assert re.search(r"sigFpe|Floating point exception|Non-finite|nan", out), out[-1500:]
        written = sorted(foamio.time_dirs(case), key=float)
        assert written[-1] == "0.1", written
        assert np.array_equal(_velocity(case, "0.1"), good)
