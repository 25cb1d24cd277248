"""caseSettings as the standard tools see it, and Allrun's refusal to restart on changed inputs.

- every tutorial's caseSettings reads the same in PyFoam, foamlib and OpenFOAM itself
  (plain values: no #eval, no $references);
- ``foamDictionary -set`` on an independent entry carries through to what derives from it;
- the studies set entries through caseinfo.set_case_setting (foamlib), and the mesh
  follows;
- a re-run of Allrun whose inputs changed stops and asks for ./Allclean; an unchanged one
  restarts from its latest time.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from conftest import TUTORIALS, copy_case, run
from granular_validation.core import case_schema, foamio
from granular_validation.core.caseinfo import (read_case_settings, read_raw_settings,
                                               set_case_setting)
from granular_validation.core.run import RUN_OUTPUTS, prepare

pytestmark = pytest.mark.needs_build

KINDS = sorted(case_schema.SCHEMAS)


def _openfoam_values(case: Path) -> dict[str, float | str]:
    """The entries as OpenFOAM reads them: foamDictionary, every digit."""
    proc = run(["foamDictionary", "-expand", "-precision", "17", "system/caseSettings"], cwd=case)
    values: dict[str, float | str] = {}
    for line in proc.stdout.splitlines():
        parts = line.strip().rstrip(";").split()
        if len(parts) == 2 and line.strip().endswith(";"):
            try:
                values[parts[0]] = float(parts[1])
            except ValueError:
                values[parts[0]] = parts[1]
    return values


@pytest.mark.parametrize("kind", KINDS)
def test_read_alike_by_pyfoam_foamlib_and_openfoam(kind: str) -> None:
    from PyFoam.RunDictionary.ParsedParameterFile import ParsedParameterFile

    case = TUTORIALS / kind
    pyfoam = dict(ParsedParameterFile(str(case / "system" / "caseSettings"), noHeader=True).content)
    foamlib = read_raw_settings(case)
    assert pyfoam == foamlib
    assert all(isinstance(v, (int, float, str)) and not isinstance(v, bool)
               and not str(v).startswith("$") for v in foamlib.values())
    assert _openfoam_values(case) == read_case_settings(case)


def _column(case: Path) -> tuple[float, float, float]:
    """Width and height of the granular column (alpha = 1 cells) and the box height."""
    run(["postProcess", "-func", "writeCellCentres", "-time", "0"], cwd=case)
    C = foamio.read_internal_field(case / "0" / "C")
    alpha = foamio.read_internal_field(case / "0" / "alpha.grains")
    # Binary fields carry the centres' round-off: 1e-12 m tells cells apart
    x, z = np.unique(C[:, 0].round(12)), np.unique(C[:, 2].round(12))
    dx, dz = x[1] - x[0], z[1] - z[0]
    grains = alpha > 0.5
    return (C[grains, 0].max() + dx / 2, C[grains, 2].max() + dz / 2, z.max() + dz / 2)


def test_foam_dictionary_set_carries_through(tmp_path: Path) -> None:
    """foamDictionary -set of the aspect ratio: the column and the box follow (they froze
    at a = 1 when caseSettings derived them with #eval)."""
    case = copy_case(TUTORIALS / "columnCollapse", tmp_path / "columnCollapse")
    settings = read_case_settings(case)
    L0, headroom = float(settings["L0"]), float(settings["headroom"])
    run(["foamDictionary", "-entry", "a", "-set", "2", "system/caseSettings"], cwd=case)
    assert read_case_settings(case)["a"] == 2
    run(["./Allmesh"], cwd=case)
    run(["setFields"], cwd=case)
    width, height, box = _column(case)
    assert width == pytest.approx(L0, rel=1e-9)
    assert height == pytest.approx(2 * L0, rel=1e-9)
    assert box == pytest.approx((2 + headroom) * L0, rel=1e-9)    # headroom L0 of air


def test_study_sets_entries_with_foamlib(tmp_path: Path) -> None:
    """prepare: the entries set, every comment kept, the mesh derived from them (the
    air layer follows h: nzAir cells of the layer's)."""
    case = prepare(TUTORIALS / "inclinedPlane", tmp_path / "inclinedPlane",
                   {"h": "0.02", "L": "0.04", "nz": "16", "nzAir": "4"})
    text = (case / "system" / "caseSettings").read_text()
    comments = [line.split("//", 1)[1] for line in
                (TUTORIALS / "inclinedPlane" / "system" / "caseSettings").read_text().splitlines()
                if "//" in line]
    assert all(c in text for c in comments)
    run(["postProcess", "-func", "writeCellCentres", "-time", "0"], cwd=case)
    C = foamio.read_internal_field(case / "0" / "C")
    assert C[:, 0].max() == pytest.approx(0.02, rel=1e-9)          # L/2, one cell
    assert C[:, 2].max() == pytest.approx(0.02 * (1 + 3.5 / 16), rel=1e-9)


def _allrun(case: Path) -> tuple[int, str]:
    proc = run(["./Allrun"], cwd=case, check=False)
    return proc.returncode, proc.stdout + proc.stderr


def test_rerun_with_changed_inputs_stops(tmp_path: Path) -> None:
    """A small inclined plane run to 2 s; run on to 6 s with only endTime changed (and a
    comment): it restarts and validates; then theta changed: Allrun exits 1 naming the
    change and ./Allclean, and leaves the run as it was."""
    case = tmp_path / "inclinedPlane"
    shutil.copytree(TUTORIALS / "inclinedPlane", case, ignore=RUN_OUTPUTS)   # no 0: Allrun sets it
    for key, value in (("nz", 8), ("nzAir", 2), ("endTime", 2), ("writeInterval", 2)):
        set_case_setting(case, key, value)
    rc, out = _allrun(case)
    assert (case / "2").is_dir() and (case / "log.runInputs").is_file(), out[-2000:]
    assert (case / "inclinedPlane.foam").is_file()      # for ParaView's OpenFOAM reader

    set_case_setting(case, "endTime", 6)
    path = case / "system" / "caseSettings"
    path.write_text(path.read_text().replace("// Slope and layer", "// Slope and layer, edited"))
    rc, out = _allrun(case)
    assert rc == 0, out[-2000:]
    assert "Inputs unchanged since the last run" in out
    assert foamio.time_dirs(case) == ["0", "2", "4", "6"]
    assert "Starting time loop" in (case / "log.granularInterFoam").read_text()

    solver_log = (case / "log.granularInterFoam").read_text()
    set_case_setting(case, "theta", 30)
    set_case_setting(case, "endTime", 8)
    rc, out = _allrun(case)
    assert rc == 1
    assert "changed since its last run" in out and "./Allclean" in out
    assert "was: system/caseSettings: theta 25;" in out
    assert "now: system/caseSettings: theta 30;" in out
    assert "endTime" not in out.split("changed since its last run")[1].split("The mesh")[0]
    assert (case / "log.granularInterFoam").read_text() == solver_log
    assert foamio.time_dirs(case)[-1] == "6"

    run(["./Allclean"], cwd=case)
    assert not (case / "log.runInputs").exists() and not (case / "inclinedPlane.foam").exists()


def test_outputs_without_a_record_stop(tmp_path: Path) -> None:
    """A mesh made outside Allrun (no record of its inputs): Allrun asks for ./Allclean."""
    case = copy_case(TUTORIALS / "inclinedPlane", tmp_path / "inclinedPlane")
    run(["blockMesh"], cwd=case)
    rc, out = _allrun(case)
    assert rc == 1
    assert "no record" in out and "./Allclean" in out
    assert not (case / "log.granularInterFoam").exists()
