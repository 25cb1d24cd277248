// Solver controls of constant/granularProperties (see the solver's Usage)
const scalar stressImplicitFactor = granularInput::getOrDefault
(
    granularProperties, "stressImplicitFactor", dimless,
    "implicit share of the viscous stress",
    granularInput::range::between(1, 100, true, true),
    1
);

// Face viscosity of the viscous stress:
//   face      the granular law evaluated on each face, with the face strain
//             rate and pGrain (default): the stress of a face is mu(I) p of
//             that face, also next to a yield surface or the free surface;
//   linear    interFoam's interpolation of the cell mixture viscosities,
//             which overestimates it where eta varies steeply;
//   harmonic  the harmonic mean of the cell viscosities (as Gerris), which
//             underestimates it there
const word viscosityInterpolation = [&]()
{
    const word method
    (
        granularProperties.getOrDefault<word>
        (
            "viscosityInterpolation", "face"
        )
    );
    if (method != "face" && method != "harmonic" && method != "linear")
    {
        granularInput::fail
        (
            granularProperties, "viscosityInterpolation",
            "keyword 'viscosityInterpolation' must be face, linear or"
            " harmonic, got " + method
        );
    }
    return method;
}();

const granularRheology& rheology = granularModelPtr->rheology();
