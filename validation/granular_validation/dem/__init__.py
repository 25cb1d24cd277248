"""The DEM (LIGGGHTS) side: where the continuum's mu(I) and phi(I) come from.

* :mod:`~granular_validation.dem.runs` -- the DEM cases of tutorials/dem: settings, runs
  chunk by chunk to a detected steady state with restarts, their reduction to bulk points
  and profiles (``granular-validate dem``, the tutorials' Allruns);
* :mod:`~granular_validation.dem.coarse_graining` -- kernel coarse-graining of particle
  dumps into density, solid fraction, velocity and stress profiles; the dump readers;
* :mod:`~granular_validation.dem.calibration` -- the fits of mu(I) and phi(I), block
  averages;
* :mod:`~granular_validation.dem.plan` -- the calibration study's plans (full, reduced);
* :mod:`~granular_validation.dem.study` -- the calibration study's runs
  (``granular-validate study dem``);
* :mod:`~granular_validation.dem.analysis` -- its fits, the continuum predictions of the
  DEM inclined planes, h_stop, figures and report;
* :mod:`~granular_validation.dem.cross_section` -- coarse-graining of a channel onto its
  cross-section (y, z): the full stress and strain-rate tensors, the flat walls' contacts;
* :mod:`~granular_validation.dem.tensor_plan` -- the tensorial mu(I) study's plans (full,
  reduced) and where it keeps each run;
* :mod:`~granular_validation.dem.tensor_study` -- its runs (``granular-validate study
  dem_tensor``);
* :mod:`~granular_validation.dem.tensor_analysis` -- the sections against the plane-shear
  calibration, the continuum on the same sections, figures and report.
"""
