// Solver controls of constant/granularProperties used in every step (read
// and checked in createFields.H, see granularControls)
const scalar stressImplicitFactor = controls.stressImplicitFactor();

typedef granularControls::viscosityInterpolationType viscosityInterpolationType;
const viscosityInterpolationType viscosityInterpolation =
    controls.viscosityInterpolation();

const granularRheology& rheology = granularModelPtr->rheology();
