"""caseSettings edits keep the entries derived with #eval."""

from __future__ import annotations

from pathlib import Path

import pytest

from conftest import TUTORIALS, copy_case
from granular_validation.caseinfo import CaseSettingsError, read_case_settings, set_case_setting


def test_derived_entries_follow_an_edit(tmp_path: Path) -> None:
    """Column collapse: h0 = a w0 and Lz = 2 h0 follow a new aspect ratio a (foamDictionary
    -set would have frozen them at a = 1)."""
    case = copy_case(TUTORIALS / "columnCollapse", tmp_path / "columnCollapse")
    set_case_setting(case, "a", 6)
    s = read_case_settings(case)
    assert s["a"] == 6
    assert s["h0"] == pytest.approx(6 * s["w0"])
    assert s["Lz"] == pytest.approx(12 * s["w0"])
    assert "#eval{ $a*$w0 }" in (case / "system" / "caseSettings").read_text()


def test_missing_entry_is_an_error(tmp_path: Path) -> None:
    case = copy_case(TUTORIALS / "inclinedPlane", tmp_path / "inclinedPlane")
    with pytest.raises(CaseSettingsError, match="'thetta'"):
        set_case_setting(case, "thetta", 25)
