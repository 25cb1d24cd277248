// Solver controls of constant/granularProperties used in every step (read
// and checked in createFields.H, see granularControls)
const scalar stressImplicitFactor = controls.stressImplicitFactor();

typedef granularControls::viscosityInterpolationType viscosityInterpolationType;
const viscosityInterpolationType viscosityInterpolation =
    controls.viscosityInterpolation();


// The granular phase's rheology (any of the granularRheology family)
const granularRheology& rheology =
    viscosityModels::muI::rheology(mixture.nuModel1(), mixture.phase1Name());
