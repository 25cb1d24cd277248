"""The repository's own documentation covers what the code reads, and cites no private notes.

doc/parameters.md must name every keyword that a dictionary accepts: those of every
tutorial's caseSettings schema, and those the library and the solver list when they
refuse an unknown keyword (their own lists, so the test follows the code).
"""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest

from conftest import PROJECT_DIR, TEST_CASES, TUTORIALS, copy_case, run
from granular_validation.core import case_schema

PARAMETERS = (PROJECT_DIR / "doc" / "parameters.md").read_text()


#: The words of every code span of doc/parameters.md (`mus`, `slopeDriving { direction ... }`)
CODE_WORDS = {w for span in re.findall(r"`([^`\n]+)`", PARAMETERS)
              for w in re.findall(r"[A-Za-z][A-Za-z0-9_]*", span)}


def _documented(keyword: str) -> bool:
    return keyword in CODE_WORDS


@pytest.mark.parametrize("kind", sorted(case_schema.SCHEMAS))
def test_case_settings_keywords_documented(kind: str) -> None:
    missing = [k for k in case_schema.SCHEMAS[kind].entries if not _documented(k)]
    assert not missing, f"{kind}: caseSettings keywords missing from doc/parameters.md: {missing}"


def _allowed_keywords(message: str) -> list[str]:
    """The keywords an 'Unknown keyword' error lists (allowed and read by other models)."""
    words: list[str] = []
    for label in ("Allowed keywords:", "Also accepted (read by other models):"):
        if label in message:
            text = message.split(label, 1)[1]
            block = re.split(r"\n\s*\n|\n\s*(?:Also accepted|file:|From function)", text)[0]
            words += re.findall(r"[A-Za-z][A-Za-z0-9_.]*", block)
    return words


@pytest.mark.needs_build
def test_rheology_keywords_documented(tmp_path: Path) -> None:
    case = copy_case(TEST_CASES / "rheologyTest", tmp_path / "rheologyTest")
    run(["blockMesh"], cwd=case)
    path = case / "constant" / "rheologyTest"
    path.write_text(path.read_text().replace("etaMax          50;",
                                             "etaMax          50;\n    notAKeyword 1;"))
    proc = run(["Test-granularRheology", "-checkInput"], cwd=case, check=False)
    keywords = _allowed_keywords(proc.stdout + proc.stderr)
    assert "mus" in keywords and "etaMax" in keywords, (proc.stdout + proc.stderr)[-2000:]
    missing = [k for k in keywords if not _documented(k)]
    assert not missing, f"muICoeffs keywords missing from doc/parameters.md: {missing}"


@pytest.mark.needs_build
def test_granular_properties_keywords_documented(tmp_path: Path) -> None:
    case = copy_case(TUTORIALS / "inclinedPlane", tmp_path / "inclinedPlane")
    path = case / "constant" / "granularProperties"
    path.write_text(path.read_text() + "\nnotAKeyword 1;\n")
    proc = run(["granularCheckCase"], cwd=case, check=False)
    keywords = _allowed_keywords(proc.stdout + proc.stderr)
    assert "slopeDriving" in keywords, (proc.stdout + proc.stderr)[-2000:]
    missing = [k for k in keywords if not _documented(k)]
    assert not missing, f"granularProperties keywords missing from doc/parameters.md: {missing}"


def test_no_private_notes_cited() -> None:
    """The repository documents itself: nothing cites the team's private design notes."""
    if shutil.which("git") is None:
        pytest.skip("git is not installed: the tracked files cannot be listed")
    files = subprocess.run(["git", "-C", str(PROJECT_DIR), "ls-files", "--cached", "--others",
                            "--exclude-standard"],
                           capture_output=True, text=True, check=True).stdout.split()
    pattern = re.compile(r"design\.md|\bshared/")
    cited = [f for f in files if f.endswith((".py", ".md", ".H", ".C", ".sh", ".txt", ".cff"))
             and (PROJECT_DIR / f).is_file()
             and pattern.search((PROJECT_DIR / f).read_text(errors="replace"))
             and f != "validation/tests/unit/test_docs.py"]
    assert not cited, f"files citing private notes: {cited}"
