// Solver controls of constant/granularProperties (see the solver's Usage)
const scalar stressImplicitFactor = granularInput::getOrDefault
(
    granularProperties, "stressImplicitFactor", dimless,
    "implicit share of the viscous stress",
    granularInput::range::between(1, 100, true, true),
    1
);

// Face viscosity from the cell mixture viscosities: linear (interFoam's
// choice, the default) or the harmonic mean, which lets the low viscosity of
// the ambient fluid set the stress at a free surface (as Gerris does) but
// underestimates the face viscosity where eta ~ sqrt(depth) near a surface
const bool harmonicViscosity = [&]()
{
    const word method
    (
        granularProperties.getOrDefault<word>
        (
            "viscosityInterpolation", "linear"
        )
    );
    if (method != "harmonic" && method != "linear")
    {
        granularInput::fail
        (
            granularProperties, "viscosityInterpolation",
            "keyword 'viscosityInterpolation' must be harmonic or linear,"
            " got " + method
        );
    }
    return method == "harmonic";
}();

const granularRheology& rheology = granularModelPtr->rheology();
