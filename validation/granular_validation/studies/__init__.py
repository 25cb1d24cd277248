"""The parameter studies, each a set of variants of a tutorial run on
:mod:`granular_validation.core.run` and evaluated by its case's validation
(``granular-validate study NAME``, ``scripts/*-study``):

* :mod:`~granular_validation.studies.convergence` -- the inclined plane's mesh convergence;
* :mod:`~granular_validation.studies.flow_rule` -- the flow rule over theta and h, local
  and nonlocal (the thick-layer limit);
* :mod:`~granular_validation.studies.heap_study` -- the heap flow's flowing depth over W
  and theta;
* :mod:`~granular_validation.studies.chute_study` -- chute flows over theta and q;
* :mod:`~granular_validation.studies.collapse_study` -- column collapses over a, the mesh,
  the cap and the models;
* :mod:`~granular_validation.studies.axisymmetric_collapse_study` -- axisymmetric collapses
  over a against the experiments of Lube et al. (2004);
* :mod:`~granular_validation.studies.channel_collapse_study` -- collapses in channels with
  side walls over a and W against Lajeunesse et al. (2005), and the quasi-2D walls against
  the resolved 3D channel;
* :mod:`~granular_validation.studies.silo_study` -- silo discharges over the orifice
  (Beverloo), the mesh, the fill and the full width;
* :mod:`~granular_validation.studies.creep` -- the nonlocal creep length and the heap
  flow's Airy tail over the mesh;
* :mod:`~granular_validation.studies.hstop_study` -- the nonlocal h_stop by bisection over
  theta, the mesh and t0;
* :mod:`~granular_validation.studies.well_posedness_study` -- the growth rate of short
  waves on a steady layer against the dispersion relation, three rheologies, low and
  high I;
* :mod:`~granular_validation.studies.law_convergence` -- the chute and the column collapse
  over the mesh with the Jop-Pouliquen and Barker-Gray laws, and the ill-posed shares.
"""
