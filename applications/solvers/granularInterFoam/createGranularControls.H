// Solver controls of constant/granularProperties used in every step (read
// and checked in createFields.H, see granularControls)
const scalar stressImplicitFactor = controls.stressImplicitFactor();

typedef granularControls::momentumResidualType momentumResidualType;
const momentumResidualType momentumResidual = controls.momentumResidual();

typedef granularControls::viscosityInterpolationType viscosityInterpolationType;
const viscosityInterpolationType viscosityInterpolation =
    controls.viscosityInterpolation();


// The granular phase's rheology (any of the granularRheology family)
const granularRheology& rheology =
    viscosityModels::muI::rheology(mixture.nuModel1(), mixture.phase1Name());


// The Courant numbers by kind of cell (log, courant.dat) and the time step
granularCourant courant
(
    alpha1, phi, controls.courantCells(), controls.maxAmbientCo()
);
