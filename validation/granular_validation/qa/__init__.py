"""The harness's reliability tests of the solver and the tutorials:

* :mod:`~granular_validation.qa.mutation` -- the seeded mutation test of the tutorials'
  inputs (``granular-validate mutate``);
* :mod:`~granular_validation.qa.faults` -- the seeded fault injection of runs and restarts
  (``granular-validate faults``);
* :mod:`~granular_validation.qa.reliability` -- runs the reliability tests and writes
  ``validation/RELIABILITY.md`` (``granular-validate report``).
"""
