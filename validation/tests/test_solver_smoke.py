"""granularInterFoam on the column-collapse smoke case: conservation and agreement with interFoam."""

from __future__ import annotations

import numpy as np

from conftest import run, set_entry
from granular_validation import foamio


def test_granular_volume_conserved(tutorial) -> None:
    """Granular volume stays constant to 1e-8 relative over the collapse (0.1 s)."""
    case = tutorial("columnCollapse")
    run(["granularInterFoam"], cwd=case)
    history = foamio.read_time_series(case, "granularDiagnostics", "granularDiagnostics.dat")
    volume = history["volume"].to_numpy()
    assert len(volume) > 50
    drift = np.max(np.abs(volume - volume[0])) / volume[0]
    assert drift < 1e-8, f"granular volume drift {drift:.3e}"
    # The column did collapse: the grains moved
    assert history["maxMagU"].max() > 0.05


def test_same_rheology_as_interFoam_with_adapter(tutorial) -> None:
    """granularInterFoam and stock interFoam + the muI viscosityModel solve the same equations.

    With a fixed time step, interFoam's stress treatment (linear face viscosity)
    and the PISO corrector, mu(I), I and U agree to 1e-8 after 20 steps of the
    collapse.
    """
    cases = {}
    for solver in ("granularInterFoam", "interFoam"):
        case = tutorial("columnCollapse")
        case = case.rename(case.parent / solver)
        for entry, value in (("adjustTimeStep", "no"), ("deltaT", "2.5e-4"),
                             ("endTime", "0.005"), ("writeInterval", "0.005")):
            set_entry(case, "system/controlDict", entry, value)
        # interFoam has no SIMPLEC corrector and starts from the given p_rgh:
        # compare the PISO corrector from the same start
        set_entry(case, "system/fvSolution", "PIMPLE.consistent", "no")
        set_entry(case, "constant/granularProperties", "hydrostaticInitialisation", "false")
        # interFoam interpolates the cell mixture viscosity to the faces
        set_entry(case, "constant/granularProperties", "viscosityInterpolation", "linear")
        run([solver], cwd=case)
        cases[solver] = case
    a, b = (cases[s] / "0.005" for s in ("granularInterFoam", "interFoam"))
    granular = foamio.read_internal_field(a / "alpha.grains") > 0.5
    for field in ("muI", "I", "eta"):
        x, y = foamio.read_internal_field(a / field)[granular], foamio.read_internal_field(b / field)[granular]
        assert np.max(np.abs(x - y)) <= 1e-8 * np.max(np.abs(x)), field
    u, v = foamio.read_internal_field(a / "U"), foamio.read_internal_field(b / "U")
    assert np.max(np.linalg.norm(u - v, axis=1)) <= 1e-8 * np.max(np.linalg.norm(u, axis=1))
    # Not a trivial agreement: the grains move and are partly yielded
    assert np.max(np.linalg.norm(u, axis=1)) > 1e-3
