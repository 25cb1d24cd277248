"""Validation harness of granularInterFoam.

Modules (import them explicitly; ``plots`` pulls in matplotlib):

* :mod:`granular_validation.analytic` -- mu(I) laws, well-posedness, Bagnold flow, flow rule,
  confined heap flow (doc/theory.md);
* :mod:`granular_validation.foamio` -- readers of OpenFOAM ``sets`` and ``.dat`` outputs;
* :mod:`granular_validation.compare` -- error norms and observed convergence orders;
* :mod:`granular_validation.steady` -- steady-state detection of time series;
* :mod:`granular_validation.plots` -- figures, PNG and PDF (Agg);
* :mod:`granular_validation.report` -- markdown reports, and the pass/fail checks every
  tutorial's validation ends with;
* :mod:`granular_validation.caseinfo` -- read and set a case's ``caseSettings`` (foamlib),
  check them against their schema, its law; ``set_entry``, the one way to set an entry of
  any case file;
* :mod:`granular_validation.case_schema` -- what each tutorial's ``caseSettings`` may hold
  (kinds, ranges, checks between entries);
* :mod:`granular_validation.mutation` -- the seeded mutation test of the tutorials' inputs;
* :mod:`granular_validation.faults` -- the seeded fault injection of runs and restarts;
* :mod:`granular_validation.render` -- headless pictures and animations of a case (pyvista);
* :mod:`granular_validation.study` -- PyFoam runs of tutorial variants on both cores;
* :mod:`granular_validation.inclined_plane`, :mod:`~granular_validation.convergence`,
  :mod:`~granular_validation.flow_rule` -- the inclined plane and its studies;
* :mod:`granular_validation.ssh`, :mod:`~granular_validation.heap_study` -- the confined
  heap flow and its flowing-depth study;
* :mod:`granular_validation.chute`, :mod:`~granular_validation.chute_study` -- the
  Holyoake & McElwaine chute and its study over θ and q;
* :mod:`granular_validation.reliability` -- runs the reliability tests and writes
  ``validation/RELIABILITY.md``.
"""

__version__ = "0.1.0"
