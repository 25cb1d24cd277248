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

from granular_validation import study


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
    shutil.copytree(source, destination, ignore=study.RUN_OUTPUTS)
    if (destination / "0.orig").is_dir():
        shutil.copytree(destination / "0.orig", destination / "0")
    return destination


def set_entry(case: Path, file: str, entry: str, value: str) -> None:
    """Set ``entry`` (dotted for sub-dictionaries) of a case file with foamDictionary.

    caseSettings entries are edited in place instead (caseinfo.set_case_setting), so
    that the entries derived from them with #eval follow.
    """
    if file == "system/caseSettings":
        from granular_validation.caseinfo import set_case_setting

        set_case_setting(case, entry, value)
        return
    run(["foamDictionary", "-entry", entry, "-set", value, file], cwd=case)


@pytest.fixture
def tutorial(tmp_path: Path):
    """Factory: a fresh copy of a tutorial, meshed and initialised."""
    def make(name: str, **settings: object) -> Path:
        return study.prepare(TUTORIALS / name, tmp_path / name,
                             {key: str(value) for key, value in settings.items()})
    return make
