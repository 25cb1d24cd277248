"""Validation harness of granularInterFoam.

Modules (import them explicitly; ``plots`` pulls in matplotlib):

* :mod:`granular_validation.analytic` -- mu(I) laws, well-posedness, Bagnold flow, flow rule,
  confined heap flow (design.md §1.1-1.4);
* :mod:`granular_validation.foamio` -- readers of OpenFOAM ``sets`` and ``.dat`` outputs;
* :mod:`granular_validation.compare` -- error norms and observed convergence orders;
* :mod:`granular_validation.steady` -- steady-state detection of time series;
* :mod:`granular_validation.plots` -- PNG figures (Agg);
* :mod:`granular_validation.report` -- markdown reports;
* :mod:`granular_validation.caseinfo` -- a case's ``caseSettings``, their allowed ranges, its law;
* :mod:`granular_validation.study` -- PyFoam runs of tutorial variants on both cores;
* :mod:`granular_validation.inclined_plane`, :mod:`~granular_validation.convergence`,
  :mod:`~granular_validation.flow_rule` -- the inclined plane and its studies;
* :mod:`granular_validation.ssh`, :mod:`~granular_validation.heap_study` -- the confined
  heap flow and its flowing-depth study;
* :mod:`granular_validation.reliability` -- runs the reliability tests and writes
  ``validation/RELIABILITY.md``.
"""

__version__ = "0.1.0"
