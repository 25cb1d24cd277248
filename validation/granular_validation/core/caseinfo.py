"""A case's ``system/caseSettings``: read it, set an entry, check it against its schema;
and :func:`set_entry`, the one way the harness, the studies, the benchmarks and the tests
set an entry of any dictionary of a case.

caseSettings holds plain values only (numbers and words, no ``#eval`` or ``$``
references: the dictionaries that use them derive what they need), so foamlib reads
and edits it as OpenFOAM does, and the harness sees the values the run sees.

``granular-validate settings CASE KIND`` checks a case against the schema
of its kind (:mod:`granular_validation.core.case_schema`): every tutorial's Allrun runs it
before meshing, and it exits 1 naming caseSettings and each bad keyword.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from foamlib import FoamFile, FoamFileDecodeError

from . import case_schema
from .foamio import FoamOutputError

if TYPE_CHECKING:
    from ..physics.friction import FrictionLaw

__all__ = ["CaseEntryError", "CaseSettingsError", "settings_path", "read_raw_settings",
           "read_case_settings", "set_case_setting", "set_entry", "check_settings",
           "friction_law"]

#: The file of a case that holds its independent inputs, relative to the case
CASE_SETTINGS = Path("system") / "caseSettings"


class CaseEntryError(ValueError):
    """An entry of a case's dictionary cannot be set."""


class CaseSettingsError(CaseEntryError):
    """caseSettings cannot be read, or an entry is missing, unknown or out of range."""


def settings_path(case: str | os.PathLike[str]) -> Path:
    """The absolute path of a case's caseSettings, as messages name it."""
    return Path(case).resolve() / CASE_SETTINGS


def _parse(path: Path) -> FoamFile:
    """The parsed file; CaseSettingsError naming the line OpenFOAM syntax fails on."""
    if not path.is_file():
        raise FoamOutputError(f"{path}: no caseSettings file")
    foam = FoamFile(path)
    try:
        foam.as_dict()
    except FoamFileDecodeError as err:
        raise CaseSettingsError(
            f"{path}: cannot be read ({err}); caseSettings takes plain values (numbers "
            "and words): derived quantities (#eval, $references) belong in the "
            "dictionaries that use them") from err
    return foam


def read_raw_settings(case: str | os.PathLike[str]) -> dict[str, object]:
    """Every entry of ``<case>/system/caseSettings`` as foamlib reads it (numbers, words,
    lists, tuples for several values, None for an empty value)."""
    return dict(_parse(settings_path(case)).as_dict())


def read_case_settings(case: str | os.PathLike[str]) -> dict[str, float | str]:
    """The entries of ``<case>/system/caseSettings``: numbers as floats, words as strings.

    A switch (``yes``, ``on``, ``true``...) reads as the word ``yes`` or ``no``.  Raises
    CaseSettingsError for an entry that is none of these (a list, an empty value).
    """
    settings: dict[str, float | str] = {}
    for key, value in read_raw_settings(case).items():
        if isinstance(value, bool):
            settings[key] = "yes" if value else "no"
        elif isinstance(value, (int, float)):
            settings[key] = float(value)
        elif isinstance(value, str):
            settings[key] = value
        else:
            raise CaseSettingsError(f"{settings_path(case)}: keyword '{key}' must be a "
                                    f"number or a word, got "
                                    f"{case_schema.describe_value(value)}")
    return settings


def set_case_setting(case: str | os.PathLike[str], key: str, value: object) -> None:
    """Set the existing top-level entry ``key`` of ``<case>/system/caseSettings``.

    What :func:`set_entry` does for caseSettings (call that one, for any file).  A
    string is read as OpenFOAM would read the entry's value (``"0.02"`` a number,
    ``"BarkerGray"`` a word, ``"(1 2 3)"`` a list, ``""`` an empty value), anything else
    is written as it is.  foamlib rewrites only that entry: every other line and every
    comment stay as written.  Raises CaseSettingsError when there is no such entry or
    the value cannot be read.
    """
    path = settings_path(case)
    foam = _parse(path)
    if key not in foam:
        raise CaseSettingsError(f"{path}: keyword '{key}' is missing")
    data = value
    if isinstance(value, str):
        try:
            data = FoamFile.loads(f"{key} {value};")[key]
        except FoamFileDecodeError as err:
            raise CaseSettingsError(f"{path}: keyword '{key}': cannot write '{value}' "
                                    f"as a plain value ({err})") from err
    foam[key] = data  # type: ignore[assignment]


def set_entry(case: str | os.PathLike[str], file: str, entry: str, value: str) -> None:
    """Set ``entry`` of the dictionary ``file`` (relative to ``case``) to ``value``.

    The one way the harness, the studies, the benchmarks and the tests change an entry of
    a case, whatever the file:

    * ``system/caseSettings``: :func:`set_case_setting` (foamlib), which rewrites that
      entry only and keeps every comment; ``entry`` is a top-level keyword that exists.
    * any other file: ``foamDictionary -entry ENTRY -set VALUE`` (OpenFOAM must be on
      PATH: source etc/bashrc), ``entry`` scoped with ``.`` or ``/`` for sub-dictionaries
      (``PIMPLE.nCorrectors``); a missing entry of an existing (sub-)dictionary is
      added. These files use
      ``#include``, ``$variable`` and ``#eval``, which foamlib cannot parse and
      foamDictionary expands: the file is written back without its comments and with
      every value taken from caseSettings frozen (written with 17 digits, so nothing is
      rounded). Set the caseSettings entries first: a caseSettings entry set afterwards
      no longer reaches that file.

    ``value`` is written as OpenFOAM reads it (``"0.02"``, ``"BarkerGray"``,
    ``"(0 0 -9.81)"``).  Raises CaseEntryError (CaseSettingsError for caseSettings)
    naming the file and the entry when it cannot be set.

    :mod:`granular_validation.qa.mutation` alone writes values as raw text instead: its
    values are deliberately malformed.
    """
    if Path(file) == CASE_SETTINGS:
        set_case_setting(case, entry, value)
        return
    path = Path(case).resolve() / file
    if not path.is_file():
        raise CaseEntryError(f"{path}: no such file, cannot set '{entry}'")
    if shutil.which("foamDictionary") is None:
        raise CaseEntryError(f"{path}: cannot set '{entry}': foamDictionary not found on "
                             "PATH (source etc/bashrc of granularInterFoam)")
    proc = subprocess.run(["foamDictionary", "-precision", "17", "-entry", entry, "-set", value,
                           file], cwd=Path(case), capture_output=True, text=True, timeout=300)
    if proc.returncode != 0:
        raise CaseEntryError(f"{path}: cannot set '{entry}' to '{value}' (foamDictionary exit "
                             f"{proc.returncode}):\n{(proc.stdout + proc.stderr)[-2000:]}")


def check_settings(case: str | os.PathLike[str], kind: str) -> None:
    """Raise CaseSettingsError listing every problem of a case's caseSettings against the
    schema of ``kind``, each line naming caseSettings and the keyword."""
    path = settings_path(case)
    problems = case_schema.check(read_raw_settings(case), case_schema.SCHEMAS[kind])
    if problems:
        raise CaseSettingsError("\n".join(f"{path}: {p}" for p in problems))


def friction_law(settings: dict[str, float | str]) -> "FrictionLaw":
    """The μ(I) law a case's caseSettings select (frictionLaw, mus, mu2, I0, muInf, alphaBG)."""
    from ..physics.friction import BarkerGrayLaw, JopLaw

    coeffs = (float(settings["mus"]), float(settings["mu2"]), float(settings["I0"]))
    if settings.get("frictionLaw", "JopPouliquen") == "BarkerGray":
        return BarkerGrayLaw(*coeffs, float(settings["muInf"]), float(settings["alphaBG"]))
    return JopLaw(*coeffs)


def main(argv: list[str]) -> int:
    """``CASE KIND``: 0 when the case's caseSettings pass, 1 naming each problem, 2 for a
    bad command line."""
    if len(argv) != 2 or argv[1] not in case_schema.SCHEMAS:
        print("Usage: granular-validate settings CASE KIND, KIND one of "
              f"{', '.join(case_schema.SCHEMAS)}", file=sys.stderr)
        return 2
    try:
        check_settings(argv[0], argv[1])
    except (CaseSettingsError, FoamOutputError) as err:
        print(f"Error: {err}", file=sys.stderr)
        return 1
    return 0
