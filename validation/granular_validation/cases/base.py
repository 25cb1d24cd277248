"""The one interface of a tutorial's validation, and the one run of its steps.

A tutorial's validation is a :class:`CaseValidation`: it reads the run of a case, evaluates
it against its reference (an analytic solution, discrete data, a balance), holds the
result to its acceptance checks, draws its figures and writes its tables and report in
``<case>/validation``. :func:`validate` makes these steps in that order for every tutorial,
prints the summary and the checks, and returns the exit status a tutorial's ``Allrun``
stops on (:func:`granular_validation.core.report.conclude`); ``granular-validate check
NAME CASE`` (:func:`granular_validation.cases.main`) parses the command line and picks the
validation a case needs.
"""

from __future__ import annotations

import argparse
from abc import ABC, abstractmethod
from collections.abc import Sequence
from pathlib import Path
from typing import ClassVar, Generic, TypeVar

from ..core import report

RunT = TypeVar("RunT")
ResultT = TypeVar("ResultT")

#: The folder of a case where its validation writes
OUTPUT = "validation"


class CaseValidation(ABC, Generic[RunT, ResultT]):
    """The validation of one kind of run: read → evaluate → checks → figures → write.

    A subclass implements the steps; ``self.options`` holds its command line (the
    options its :meth:`add_arguments` declares, and ``case``). A tutorial with several
    kinds of run (the local or the nonlocal rheology, 2D or 3D) names the one a case
    needs in :meth:`for_case`.
    """

    #: One line: what the validation compares (the command's description)
    title: ClassVar[str]

    def __init__(self, options: argparse.Namespace) -> None:
        self.options = options

    @classmethod
    def add_arguments(cls, parser: argparse.ArgumentParser) -> None:
        """The options of the command beyond the case and ``--no-plot`` (none by default)."""

    @classmethod
    def for_case(cls, case: Path, options: argparse.Namespace) -> CaseValidation:
        """The validation that ``case`` needs (this one by default)."""
        return cls(options)

    @abstractmethod
    def read(self, case: Path) -> RunT:
        """What the run wrote that the validation needs, with the case's settings."""

    @abstractmethod
    def evaluate(self, run: RunT) -> ResultT:
        """The measured numbers of the run against its reference."""

    @abstractmethod
    def checks(self, run: RunT, result: ResultT) -> list[report.Check]:
        """The acceptance criteria the run is held to."""

    def figures(self, run: RunT, result: ResultT, out: Path) -> list[Path]:
        """Draw the figures in ``out`` (PNG and PDF); their PNGs (none by default)."""
        return []

    def write(self, run: RunT, result: ResultT, checks: Sequence[report.Check],
              figures: Sequence[Path], out: Path) -> None:
        """Write the tables and the report in ``out`` (nothing by default)."""

    @abstractmethod
    def summary(self, run: RunT, result: ResultT) -> str:
        """What the run measured, as printed before the checks."""


def validate(validation: CaseValidation, case: Path, plot: bool = True) -> int:
    """Run the steps of ``validation`` on ``case``: read, evaluate, check, draw the
    figures (unless ``plot`` is False), write the tables and the report, print each
    figure's path, the summary and the checks; write ``checks.csv``. Returns 0 when
    every check passed, else 1."""
    run = validation.read(case)
    result = validation.evaluate(run)
    checks = validation.checks(run, result)
    out = case / OUTPUT
    figures = validation.figures(run, result, out) if plot else []
    validation.write(run, result, checks, figures, out)
    for figure in figures:
        print(f"plot: {figure}")
    print(validation.summary(run, result))
    return report.conclude(checks, out)
