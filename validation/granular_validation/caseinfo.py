"""Read a case's ``system/caseSettings`` (all #eval expanded) with OpenFOAM's foamDictionary."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

from .foamio import FoamOutputError


def read_case_settings(case: str | os.PathLike[str]) -> dict[str, float | str]:
    """Return the entries of ``<case>/system/caseSettings`` as numbers (or words).

    foamDictionary -expand evaluates the ``#eval`` entries exactly as the
    solver sees them, so the harness and the run use the same parameters.
    """
    path = Path(case) / "system" / "caseSettings"
    if not path.is_file():
        raise FoamOutputError(f"{path}: no caseSettings file")
    try:
        out = subprocess.run(
            ["foamDictionary", "-expand", "-precision", "16", str(path)],
            check=True, capture_output=True, text=True,
        ).stdout
    except FileNotFoundError as err:  # pragma: no cover - environment
        raise FoamOutputError("foamDictionary not found: source etc/bashrc") from err
    except subprocess.CalledProcessError:
        out = subprocess.run(
            ["foamDictionary", "-expand", str(path)],
            check=True, capture_output=True, text=True,
        ).stdout
    settings: dict[str, float | str] = {}
    for line in out.splitlines():
        line = line.strip()
        if not line.endswith(";") or line.startswith(("/", "|", "\\", "FoamFile")):
            continue
        parts = line[:-1].split(None, 1)
        if len(parts) != 2:
            continue
        key, value = parts
        try:
            settings[key] = float(value)
        except ValueError:
            settings[key] = value
    return settings
