"""Read a case's ``system/caseSettings`` (all #eval expanded) with OpenFOAM's foamDictionary."""

from __future__ import annotations

import os
import re
import subprocess
from pathlib import Path

from typing import TYPE_CHECKING

from .foamio import FoamOutputError

if TYPE_CHECKING:
    from .analytic import FrictionLaw


def read_case_settings(case: str | os.PathLike[str]) -> dict[str, float | str]:
    """Return the entries of ``<case>/system/caseSettings`` as numbers (or words).

    foamDictionary -expand evaluates the ``#eval`` entries exactly as the
    solver sees them, so the harness and the run use the same parameters.
    """
    path = Path(case) / "system" / "caseSettings"
    if not path.is_file():
        raise FoamOutputError(f"{path}: no caseSettings file")
    try:
        proc = subprocess.run(
            ["foamDictionary", "-expand", "-precision", "16", str(path)],
            capture_output=True, text=True,
        )
    except FileNotFoundError as err:  # pragma: no cover - environment
        raise FoamOutputError("foamDictionary not found: source etc/bashrc") from err
    if proc.returncode != 0:
        raise FoamOutputError(f"{path}: foamDictionary failed:\n{proc.stdout[-1000:]}{proc.stderr[-1000:]}")
    out = proc.stdout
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


class CaseSettingsError(ValueError):
    """A caseSettings entry is missing or out of its allowed range."""


def set_case_setting(case: str | os.PathLike[str], key: str, value: object) -> None:
    """Set the top-level entry ``key`` of ``<case>/system/caseSettings`` to ``value``.

    The line is edited in place and every other line is left as written, so entries
    derived with ``#eval`` (``h0 #eval{ $a*$w0 };``) still follow the new value.
    ``foamDictionary -set`` would rewrite the whole file with every ``#eval`` already
    evaluated, freezing the derived entries at their old values.  The comment after the
    entry is kept.  Raises CaseSettingsError when there is no such entry.
    """
    path = Path(case) / "system" / "caseSettings"
    text = path.read_text()
    pattern = re.compile(rf"^({re.escape(key)})([ \t]+)([^;\n]*|#eval\{{[^}}]*\}}[ \t]*);", re.MULTILINE)
    new, count = pattern.subn(lambda m: f"{m.group(1)}{m.group(2)}{value};", text, count=1)
    if count == 0:
        raise CaseSettingsError(f"{path}: keyword '{key}' is missing")
    path.write_text(new)


#: Allowed ranges of the inclined-plane caseSettings: (low, high, integer), open interval
INCLINED_PLANE_RANGES: dict[str, tuple[float, float, bool]] = {
    "theta": (0.0, 90.0, False),
    "h": (0.0, float("inf"), False),
    "d": (0.0, float("inf"), False),
    "nz": (0.0, float("inf"), True),
    "nzAir": (0.0, float("inf"), True),
    "nx": (0.0, float("inf"), True),
    "endTime": (0.0, float("inf"), False),
}


#: The confined heap flow (SSH): the inclined-plane keys, with the total depth H for h,
#: plus the channel width W and the wall friction muW
SSH_RANGES: dict[str, tuple[float, float, bool]] = {
    **{k: v for k, v in INCLINED_PLANE_RANGES.items() if k != "h"},
    "H": (0.0, float("inf"), False),
    "W": (0.0, float("inf"), False),
    "muW": (0.0, float("inf"), False),
}

#: The 3D cross-section of the heap flow: the SSH keys plus ny cells across the width
SSH3D_RANGES: dict[str, tuple[float, float, bool]] = {
    **SSH_RANGES, "ny": (0.0, float("inf"), True),
}

#: The Holyoake & McElwaine chute: geometry, inflow, wall friction and gmsh resolution
CHUTE_RANGES: dict[str, tuple[float, float, bool]] = {
    "theta": (0.0, 90.0, False),
    **{k: (0.0, float("inf"), False) for k in ("L", "W", "q", "hIn", "hAir", "d", "endTime")},
    **{k: (0.0, float("inf"), True) for k in ("nx", "ny", "nzIn", "nzAir")},
}

#: Entries that may be 0 (closed lower bound), by case kind: frictionless chute walls,
#: time averages from the start
NON_NEGATIVE: dict[str, tuple[str, ...]] = {"holyoakeChute38": ("muW", "averageStart")}

#: Ranges by case kind, for ``python -m granular_validation.caseinfo CASE [KIND]``
RANGES: dict[str, dict[str, tuple[float, float, bool]]] = {
    "inclinedPlane": INCLINED_PLANE_RANGES, "SSH": SSH_RANGES, "SSH3D": SSH3D_RANGES,
    "holyoakeChute38": CHUTE_RANGES,
}


def friction_law(settings: dict[str, float | str]) -> "FrictionLaw":
    """The μ(I) law a case's caseSettings select (frictionLaw, mus, mu2, I0, muInf, alphaBG)."""
    from .analytic import BarkerGrayLaw, JopLaw

    coeffs = (float(settings["mus"]), float(settings["mu2"]), float(settings["I0"]))
    if settings.get("frictionLaw", "JopPouliquen") == "BarkerGray":
        return BarkerGrayLaw(*coeffs, float(settings["muInf"]), float(settings["alphaBG"]))
    return JopLaw(*coeffs)


def check_settings(case: str | os.PathLike[str],
                   ranges: dict[str, tuple[float, float, bool]] = INCLINED_PLANE_RANGES,
                   non_negative: tuple[str, ...] = ()) -> None:
    """Raise CaseSettingsError naming the file, keyword and allowed range of a bad entry.

    ``ranges`` are open intervals; the keys of ``non_negative`` may also be 0.
    """
    path = Path(case) / "system" / "caseSettings"
    settings = read_case_settings(case)
    checks = [(key, low, high, integer, False) for key, (low, high, integer) in ranges.items()]
    checks += [(key, 0.0, float("inf"), False, True) for key in non_negative]
    for key, low, high, integer, closed_low in checks:
        if key not in settings:
            raise CaseSettingsError(f"{path}: keyword '{key}' is missing")
        value = settings[key]
        above_low = isinstance(value, float) and (low <= value if closed_low else low < value)
        if not above_low or not value < high or (integer and value != int(value)):
            kind = "an integer" if integer else "a number"
            raise CaseSettingsError(f"{path}: keyword '{key}' must be {kind} in "
                                    f"{'[' if closed_low else '('}{low:g}, {high:g}), "
                                    f"got {value}")

if __name__ == "__main__":
    import sys

    kind = sys.argv[2] if len(sys.argv) > 2 else "inclinedPlane"
    if kind not in RANGES:
        print(f"Error: unknown case kind '{kind}', expected one of {sorted(RANGES)}",
              file=sys.stderr)
        sys.exit(2)
    try:
        check_settings(sys.argv[1] if len(sys.argv) > 1 else ".", RANGES[kind],
                       NON_NEGATIVE.get(kind, ()))
    except (CaseSettingsError, FoamOutputError) as err:
        print(f"Error: {err}", file=sys.stderr)
        sys.exit(1)
