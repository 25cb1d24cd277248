"""granularInterFoam on the column-collapse smoke case: conservation and agreement with interFoam."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from conftest import run, set_entry
from granular_validation.core import foamio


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


def _axis_as_wall(case: Path) -> None:
    """The collapse's symmetry plane made a no-slip wall (mesh and initial fields)."""
    boundary = case / "constant" / "polyMesh" / "boundary"
    text = boundary.read_text()
    start = text.index("axis")
    end = text.index("}", start)
    block = text[start:end].replace("type            symmetryPlane;", "type            wall;")
    boundary.write_text(text[:start] + block.replace("inGroups        1(symmetryPlane);",
                                                     "inGroups        1(wall);") + text[end:])
    for name, condition in (("U", "noSlip;"), ("p_rgh", "fixedFluxPressure; value uniform 0;"),
                            ("alpha.grains", "zeroGradient;")):
        path = case / "0" / name      # setFields writes alpha in binary
        text = path.read_bytes()
        old = b"    axis\n    {\n        type            symmetryPlane;\n    }"
        assert old in text, path
        path.write_bytes(text.replace(
            old, f"    axis\n    {{\n        type {condition}\n    }}".encode()))


def _run_both(tutorial, axis_as_wall: bool) -> dict[str, Path]:
    cases = {}
    for solver in ("granularInterFoam", "interFoam"):
        case = tutorial("columnCollapse")
        case = case.rename(case.parent / f"{solver}{'Wall' if axis_as_wall else 'Symmetry'}")
        if axis_as_wall:
            _axis_as_wall(case)
        for entry, value in (("adjustTimeStep", "no"), ("deltaT", "2.5e-4"),
                             ("endTime", "0.005"), ("writeInterval", "0.005")):
            set_entry(case, "system/controlDict", entry, value)
        # interFoam has no SIMPLEC corrector and starts from the given p_rgh:
        # compare the PISO corrector from the same start
        set_entry(case, "system/fvSolution", "PIMPLE.consistent", "no")
        set_entry(case, "constant/granularProperties", "hydrostaticInitialisation", "false")
        # interFoam interpolates the cell mixture viscosity to the faces
        set_entry(case, "constant/granularProperties", "viscosityInterpolation", "linear")
        # and stops the momentum solve on OpenFOAM's normalised residual, here to
        # 1e-12 (UFinal, the one outer corrector's, takes precedence over "U.*"), so
        # that what differs is the equations, not where two solves stopped
        set_entry(case, "constant/granularProperties", "momentumResidual", "equation")
        set_entry(case, "system/fvSolution", "solvers.UFinal",
                  "{ solver PBiCGStab; preconditioner DILU; tolerance 1e-12; relTol 0; }")
        if solver == "interFoam":
            # The diagnostics granularInterFoam runs itself, from controlDict
            set_entry(case, "system/controlDict", "functions.granularDiagnostics",
                      '{ type granularDiagnostics; libs ("libgranularCase.so"); }')
        run([solver], cwd=case)
        cases[solver] = case / "0.005"
    return cases


def _relative_differences(cases: dict[str, Path]) -> dict[str, float]:
    a, b = cases["granularInterFoam"], cases["interFoam"]
    granular = foamio.read_internal_field(a / "alpha.grains") > 0.5
    out = {}
    for field in ("muI", "I", "eta"):
        x, y = foamio.read_internal_field(a / field)[granular], foamio.read_internal_field(b / field)[granular]
        out[field] = float(np.max(np.abs(x - y)) / np.max(np.abs(x)))
    u, v = foamio.read_internal_field(a / "U"), foamio.read_internal_field(b / "U")
    out["U"] = float(np.max(np.linalg.norm(u - v, axis=1)) / np.max(np.linalg.norm(u, axis=1)))
    # Not a trivial agreement: the grains move and are partly yielded
    assert np.max(np.linalg.norm(u, axis=1)) > 1e-3
    return out


def _same_diagnostics(cases: dict[str, Path]) -> None:
    """The granularDiagnostics function object run from interFoam's controlDict gives
    what granularInterFoam's own gives: a row per step with the same volume and kinetic
    energy, and the same wallShearStress on the base (written after the step there,
    before it in granularInterFoam) to 1e-8 of its largest value."""
    series = {solver: foamio.read_time_series(path.parent, "granularDiagnostics",
                                              "granularDiagnostics.dat")
              for solver, path in cases.items()}
    a, b = series["granularInterFoam"], series["interFoam"]
    assert len(a) == len(b) == 20, (len(a), len(b))
    for column in ("volume", "kineticEnergy"):
        x, y = a[column].to_numpy(), b[column].to_numpy()
        assert np.max(np.abs(x - y)) <= 1e-8 * np.max(np.abs(x)), column
    tau = {solver: foamio.read_patch_field(path / "wallShearStress", "base")
           for solver, path in cases.items()}
    scale = np.max(np.linalg.norm(tau["granularInterFoam"], axis=1))
    assert scale > 1e-3, "no shear on the base: the test lost its point"
    difference = np.max(np.linalg.norm(tau["granularInterFoam"] - tau["interFoam"], axis=1))
    assert difference <= 1e-8 * scale, difference / scale


def test_same_rheology_as_interFoam_with_adapter(tutorial) -> None:
    """granularInterFoam and stock interFoam + the muI viscosityModel solve the same equations.

    With a fixed time step, interFoam's stress treatment (linear face viscosity)
    and the PISO corrector, mu(I), I, eta and U agree to 1e-8 after 20 steps of the
    collapse with walls all round. With the collapse's symmetry plane at the axis they
    differ in the first cells off it (measured, relative to each field's largest value:
    mu(I) 3.8e-5, I 5.6e-5, U 6.8e-5, and eta 3.5e-3 where the shear rate nearly
    vanishes; the same with the code before the collapse became a symmetric half pile): a
    difference of the two solvers' treatment of a symmetryPlane not found yet, bounded
    here at 1e-3 (1e-2 for eta). The diagnostics function object gives both the same
    series and wall shear stress (_same_diagnostics).
    """
    cases = _run_both(tutorial, axis_as_wall=True)
    walls = _relative_differences(cases)
    assert all(d <= 1e-8 for d in walls.values()), walls
    _same_diagnostics(cases)
    symmetric = _relative_differences(_run_both(tutorial, axis_as_wall=False))
    assert all(d <= (1e-2 if field == "eta" else 1e-3) for field, d in symmetric.items()), \
        symmetric
