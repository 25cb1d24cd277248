"""Where the project's folders are, found once from this file: the repository, its
tutorials, the validation data, the test cases and the documentation. Every module names
a folder of the project through these (none counts parents of its own file)."""

from __future__ import annotations

from pathlib import Path

#: The repository (granularInterFoam's project folder)
PROJECT_DIR = Path(__file__).resolve().parents[3]
#: validation/: the harness, its data and its tests
VALIDATION_DIR = PROJECT_DIR / "validation"
#: The granularInterFoam tutorials, one folder each
TUTORIALS_DIR = PROJECT_DIR / "tutorials" / "granularInterFoam"
#: The DEM (LIGGGHTS) cases
DEM_TUTORIALS_DIR = PROJECT_DIR / "tutorials" / "dem"
#: Reference data of the validations (the discrete collapses)
DATA_DIR = VALIDATION_DIR / "data"
#: The test suite and its OpenFOAM test cases
TESTS_DIR = VALIDATION_DIR / "tests"
TEST_CASES_DIR = TESTS_DIR / "foam_cases"
#: The documentation, where the studies' figures and tables go with --doc
DOC_DIR = PROJECT_DIR / "doc"
