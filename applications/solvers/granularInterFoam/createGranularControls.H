// Solver controls of constant/granularProperties (see the solver's Usage)
const scalar stressImplicitFactor = granularInput::getOrDefault
(
    granularProperties, "stressImplicitFactor", dimless,
    "implicit share of the viscous stress", granularInput::range::between(1, 100, true, true),
    2
);

const granularRheology& rheology =
    refCast<const viscosityModels::muI>(mixture.nuModel1()).rheology();
