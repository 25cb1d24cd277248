/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Application
    granularInterFoam

Group
    grpMultiphaseSolvers

Description
    Incompressible two-phase VOF solver for dense granular flows (a granular
    phase of mu(I) rheology under an ambient fluid, usually air).

    - Interface capturing with MULES (OpenFOAM's VoF alpha equation), PIMPLE
      pressure-velocity coupling, time step from the Courant limits.
    - The granular phase uses the muI viscosityModel of libgranularRheology,
      which holds the run-time-selected rheology (granularRheology: localMuI,
      nonlocalFluidity): its viscosity (and the nonlocal fluidity) is updated
      with the current velocity and pressure inside every outer corrector
      (mixture.correct()). The solver sees the base class only.
    - The viscous stress div(mu (grad U + grad U^T)) is treated so that the
      viscosity need not limit the time step: the implicit Laplacian carries
      stressImplicitFactor (default 1, interFoam's treatment) times the
      viscosity, the excess is removed explicitly, the transpose part is
      explicit. At steady state the stress is exact for any factor; the
      SIMPLEC face flux depends on 1/A, which the factor changes, so that
      the inclined plane's steady u(h) moves by 0.5 % at factor 2. A factor
      2 damps every mode of a frozen-viscosity linear analysis but was seen
      to smear the free surface during the start-up of the inclined plane
      and settles more slowly: it is offered for experiments, not as the
      default.
    - The face viscosity of the stress is, by default, the granular law
      evaluated on each face (granularRheology::etaFace(), e.g. localMuI's:
      face strain rate, interpolated pGrain), blended with the ambient fluid's by the face
      phase fraction. Interpolating the cell viscosities (interFoam's
      choice, 'linear') overestimates it where eta varies steeply: the
      confined heap flow's velocity was 27 % low at 40 cells next to its
      yield surface (0.1 % with face), the inclined plane 8 times less
      accurate at 32 cells. The mixture viscosity 'mu' is registered, with
      the viscosity of the wall flux on the patches; on walls that set their
      stress from the wall cells (cellViscosityWall: coulombWallFriction)
      that is the wall cell's viscosity, given by the rheology
      (granularRheology::correctWallViscosity: a face viscosity
      mu(I) p/gammaDot of the wall face would make the wall stress mu(I) p
      whatever the slip).
    - Optional slope driving for layers periodic along the slope: the
      component of g along slopeDirection is taken out of the hydrostatic
      p_rgh formulation and applied as the body force (rho - rhoAmbient) g_t,
      so that only the excess weight over the ambient fluid drives the flow
      (the ambient's own along-slope weight is balanced, as by the
      hydrostatic air of a laboratory). Without it a cyclic p_rgh absorbs
      the along-slope weight and no mean flow develops.
    - Optional SIMPLEC pressure correction ("consistent yes" in PIMPLE): the
      correction uses 1/(A - H1), the inertia left once the viscous coupling
      of neighbouring velocities is taken out. The plain PISO corrector goes
      unstable in 2D/3D once nu dt/dx^2 >> 1 (as stock interFoam does with a
      Newtonian phase of that viscosity). 1/(A - H1) is bounded below by the
      inertia rho/dt, not by 0.1 A as in pimpleFoam: where the viscosity is
      capped A ~ 1e10 rho/dt and that clip left the granular column's
      pressure tied to the reference through rAU ~ 1e-12 (a settled heap flow
      jumped by 1e5 Pa). The flux uses 1/(A - H1); the cell velocity 1/A,
      since with 1/(A - H1) a pressure imbalance at the free surface relaxed
      only at rAU/rAtU ~ 1e-10 per corrector.
    - Cell values of face fluxes (the momentum predictor's pressure and face
      forces, the corrected velocity) as fvc::reconstruct, with the mesh's
      part of it kept from step to step (fluxReconstruction): the mesh is
      static. The same bits, fewer instructions per step
      (benchmarks/results/profile.md).
    - Hydrostatic initialisation: a uniform initial p_rgh is replaced by the
      one balancing the weight of the initial phase distribution, so the
      first step's grain pressure is right (with pGrain = pMin in the first
      step, steps above ~2e-3 s (32/nz)^2 smeared the free surface of the
      inclined plane; with it the Courant number sets the step).
    - Every time step: granular volume, kinetic energy, max |U| of the
      granular phase and rheology statistics (cap and pMin activity) on the
      log and in postProcessing/granularDiagnostics/<startTime>/; the
      granular volume flux through every open patch (inflow, outflow) in
      patchFluxes.dat there; and the field wallShearStress [Pa], the shear
      stress the flow exerts on each wall from the solver's own wall flux
      (-mu_b snGrad(U), tangential), written with the fields and averageable
      with fieldAverage; and courant.dat there, the largest Courant number
      of the grains, the interface and the ambient, where, and what set the
      step (granularCourant, which also holds only the grains and the
      interface to maxCo with courantCells granular).
    - Progress (runProgress): every progressInterval seconds of wall time a
      line "Progress: t = 0.5 of 8 s (6.2 %), wall 1.2 s, about 17 s left";
      etc/customRegexp plots it and the diagnostics above with PyFoam
      (installed in the project's .venv, which is not on PATH):
      \verbatim
      $GRANULAR_PROJECT_DIR/.venv/bin/pyFoamPlotRunner.py --regexp-file=$GRANULAR_PROJECT_DIR/etc/customRegexp granularInterFoam
      \endverbatim

    - Start-up checks (granularInputChecks), before Time is constructed:
      the entries of controlDict, fvSolution, transportProperties and g
      that OpenFOAM reads without a range or looks up late (the names of
      linear solvers, function objects, set writers), and granularProperties
      (granularControls), each bad value a FatalIOError naming the file
      and keyword; then, with the mesh, the slope driving against the
      cyclic patch pairs (slopeDriving). granularCheckCase runs the same
      checks without a mesh.

Usage
    constant/granularProperties (mandatory; an unknown keyword is an error):
    \verbatim
    stressImplicitFactor  1;            // [1, 100]
    viscosityInterpolation face;        // or linear, harmonic
    hydrostaticInitialisation true;     // hydrostatic p_rgh if it is uniform
    momentumResidual      equation;     // or velocity: the U solve's residual
                                        // per cell in velocity units
    progressInterval      5;            // [s] of wall time between progress
                                        // lines, 0: every step
    courantCells          all;          // or granular: maxCo on the grains
                                        // and the interface only
    maxAmbientCo          2;            // the ambient's bound with granular
    slopeDriving                        // layers periodic along the slope
    {
        direction       (1 0 0);        // along the cyclic separation
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "subCycle.H"
#include "immiscibleIncompressibleTwoPhaseMixture.H"
#include "muI.H"
#include "CMULES.H"
#include "EulerDdtScheme.H"
#include "localEulerDdtScheme.H"
#include "CrankNicolsonDdtScheme.H"
#include "pimpleControl.H"
#include "fvOptions.H"
#include "OFstream.H"
#include "wallFvPatch.H"
#include "wallPolyPatch.H"
#include "symmetryPolyPatch.H"
#include "symmetryPlanePolyPatch.H"
#include "wedgePolyPatch.H"
#include "emptyPolyPatch.H"
#include "granularInput.H"
#include "granularInputChecks.H"
#include "granularControls.H"
#include "slopeDriving.H"
#include "runProgress.H"
#include "fluxReconstruction.H"
#include "granularCourant.H"
#include "restartTimes.H"
#include "writeGuard.H"
#include "seriesFile.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Solver for dense granular flows of mu(I) rheology under an ambient"
        " fluid: incompressible two-phase VOF with MULES and PIMPLE"
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"

    // Before Time reads controlDict: OpenFOAM aborts in its constructor on
    // some bad entries (libs -1) without naming them. Every processor reads
    // the case files: with the collated and masterUncollated file handlers
    // an #include is read by the master for all of them, which a check on
    // the master alone waited for without end.
    const wordList startFields
    (
        granularInputChecks::checkCase(args.rootPath()/args.globalCaseName())
    );

    // A restart takes the latest complete time, before Time reads its
    // uniform/time: a run killed while it wrote leaves an incomplete one
    restartTimes::prepare(args, startFields);

    #include "createTime.H"

    writeGuard writes(runTime);

    #include "createMesh.H"
    #include "createPimpleControl.H"
    #include "createTimeControls.H"
    #include "initContinuityErrs.H"
    #include "createFields.H"
    #include "createAlphaFluxes.H"
    #include "createGranularControls.H"
    #include "hydrostaticInitialisation.H"
    #include "createGranularDiagnostics.H"

    const bool LTS = false;

    #include "CourantNo.H"
    #include "setInitialDeltaT.H"

    if (!adjustTimeStep && runTime.deltaTValue() > rheology.maxDeltaT())
    {
        WarningInFunction
            << "The fixed time step " << runTime.deltaTValue() << " s is above"
            << " the rheology's bound " << rheology.maxDeltaT() << " s (the"
            << " nonlocal fluidity's t0): the fluidity and the velocity may"
            << " oscillate" << nl << endl;
    }

    Info<< "\nStarting time loop\n" << endl;

    runProgress progress(runTime, controls.progressInterval());

    while (runTime.run())
    {
        // The last write is complete once the function objects wrote theirs
        writes.record();

        #include "readTimeControls.H"

        // The rheology's own bound (the nonlocal fluidity's t0; none for
        // localMuI)
        maxDeltaT = min(maxDeltaT, rheology.maxDeltaT());

        // interFoam's Courant numbers, by kind of cell, and the step from
        // the cells courantCells selects (granularCourant)
        courant.update();
        courant.setDeltaT
        (
            adjustTimeStep,
            maxCo,
            runTime.controlDict().get<scalar>("maxAlphaCo"),
            maxDeltaT
        );

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        while (pimple.loop())
        {
            #include "alphaControls.H"
            #include "alphaEqnSubCycle.H"

            // The rheology sees the latest U and p of this outer corrector
            mixture.correct();

            #include "UEqn.H"

            while (pimple.correct())
            {
                #include "pEqn.H"
            }
        }

        #include "granularDiagnostics.H"

        writes.write();

        runTime.printExecutionTime(Info);

        progress.update();
    }

    writes.record();

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
