"""The harness's figures (matplotlib, Agg canvas), each a PNG and a PDF beside it:

* :mod:`~granular_validation.plots.style` -- the rules every figure keeps (units on the
  axes, legends off the data, one meaning a colour, hollow unsteady runs) and the public
  helpers that keep them, which the cases' and studies' own figures use too;
* :mod:`~granular_validation.plots.figures` -- the figures of the validation cases and
  studies.
"""
