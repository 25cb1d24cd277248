"""Fixtures of the tests that run OpenFOAM: cases are copied to tmp_path, never run in place."""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import pytest

PROJECT_DIR = Path(__file__).resolve().parents[2]
TUTORIALS = PROJECT_DIR / "tutorials" / "granularInterFoam"
TEST_CASES = Path(__file__).resolve().parent / "cases"

# What a case copy leaves out: outputs of a run made in the tracked folder
_IGNORE = shutil.ignore_patterns("0", "[1-9]*", "0.[0-9]*", "processor*", "postProcessing",
                                 "log.*", "validation", "polyMesh")


def run(cmd: list[str], cwd: Path, check: bool = True, timeout: float = 900) -> subprocess.CompletedProcess[str]:
    """Run an OpenFOAM command in ``cwd``; output is kept in log.<command>."""
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout)
    (cwd / f"log.{Path(cmd[0]).name}").write_text(proc.stdout + proc.stderr)
    if check and proc.returncode != 0:
        pytest.fail(f"{' '.join(cmd)} failed in {cwd} (exit {proc.returncode}):\n"
                    + (proc.stdout + proc.stderr)[-3000:])
    return proc


@pytest.fixture(scope="session", autouse=True)
def foam_environment() -> None:
    """The tests need the project's environment (source etc/bashrc) and a build (./Allwmake)."""
    for exe in ("blockMesh", "granularInterFoam", "Test-granularRheology"):
        if shutil.which(exe) is None:
            pytest.fail(f"{exe} not found on PATH: source {PROJECT_DIR}/etc/bashrc and run ./Allwmake")
    os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")


def copy_case(source: Path, destination: Path) -> Path:
    """Copy a case without its run outputs; restore 0.orig as 0."""
    shutil.copytree(source, destination, ignore=_IGNORE)
    if (destination / "0.orig").is_dir():
        shutil.copytree(destination / "0.orig", destination / "0")
    return destination


def set_entry(case: Path, file: str, entry: str, value: str) -> None:
    """Set ``entry`` (dotted for sub-dictionaries) of a case file with foamDictionary."""
    run(["foamDictionary", "-entry", entry, "-set", value, file], cwd=case)


@pytest.fixture
def tutorial(tmp_path: Path):
    """Factory: a fresh copy of a tutorial, meshed and initialised."""
    def make(name: str, **settings: str) -> Path:
        case = copy_case(TUTORIALS / name, tmp_path / name)
        for key, value in settings.items():
            set_entry(case, "system/caseSettings", key, str(value))
        run(["blockMesh"], cwd=case)
        if (case / "system" / "setFieldsDict").is_file():
            run(["setFields"], cwd=case)
        return case
    return make
