"""What every part of the harness stands on: reading a case, setting its inputs, running it,
and reporting what it did.

* :mod:`~granular_validation.core.foamio` -- the one reader of OpenFOAM's outputs: time
  folders, fields, ``sets``, ``.dat`` series and probes over restarts, solver logs;
* :mod:`~granular_validation.core.caseinfo` -- read and set a case's ``caseSettings``
  (foamlib), check them against their schema; ``set_entry``, the one way to set an entry
  of any case file;
* :mod:`~granular_validation.core.case_schema` -- what each tutorial's ``caseSettings``
  may hold (kinds, ranges, checks between entries);
* :mod:`~granular_validation.core.input_rules` -- the input rules the C++ declares, as
  ``granularCheckCase -schema`` wrote them (``input_rules.json``);
* :mod:`~granular_validation.core.rules_docs` -- what is generated from those rules: the
  JSON, the ranges of doc/parameters.md and of the tutorials' caseSettings, the
  restart-safe list (``scripts/input-rules``);
* :mod:`~granular_validation.core.run` -- the one way to prepare, run and vary a case
  (copies of a tutorial, PyFoam runs, variants on both cores);
* :mod:`~granular_validation.core.compare` -- error norms and observed convergence orders;
* :mod:`~granular_validation.core.tensors` -- a stress against a strain rate: pressure,
  deviator, shear rate, projected friction, misalignment, normal-stress differences in
  the shear frame;
* :mod:`~granular_validation.core.steady` -- steady-state detection of time series;
* :mod:`~granular_validation.core.report` -- markdown reports, and the pass/fail checks
  every validation ends with;
* :mod:`~granular_validation.core.decomposition` -- decomposePar and what it made of a
  mesh;
* :mod:`~granular_validation.core.paths` -- the project's folders.
"""
