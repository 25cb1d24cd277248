/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

#include "muI.H"
#include "granularInput.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(muI, 0);
    addToRunTimeSelectionTable(viscosityModel, muI, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

const Foam::dictionary& Foam::viscosityModels::muI::coeffs
(
    const dictionary& viscosityProperties
)
{
    return viscosityProperties.optionalSubDict(typeName + "Coeffs");
}


Foam::wordList Foam::viscosityModels::muI::phaseKeywords
(
    const dictionary& viscosityProperties
)
{
    // What the two-phase mixture reads of a phase dictionary
    const wordList phase({"transportModel", "rho"});

    if (viscosityProperties.isDict(typeName + "Coeffs"))
    {
        // The coefficients in their sub-dictionary: nothing else beside
        granularInput::checkKeywords
        (
            viscosityProperties,
            wordList({"transportModel", "rho", typeName + "Coeffs"})
        );
        return wordList();
    }

    // The coefficients in the phase dictionary: the rheology allows these
    return phase;
}


Foam::scalar Foam::viscosityModels::muI::otherPhaseDensity
(
    const dictionary& viscosityProperties
)
{
    const dictionary& transport = viscosityProperties.parent();
    const word phase(viscosityProperties.dictName());

    wordList phases;
    if (!transport.readIfPresent("phases", phases))
    {
        return 0;
    }

    for (const word& other : phases)
    {
        if (other != phase && transport.isDict(other))
        {
            return granularInput::get
            (
                transport.subDict(other), "rho", dimDensity,
                "density of the ambient phase",
                granularInput::range::between(0, 1e5, false, true)
            );
        }
    }
    return 0;
}


void Foam::viscosityModels::muI::checkDensity
(
    const dictionary& viscosityProperties
) const
{
    if (!viscosityProperties.found("rho", keyType::LITERAL))
    {
        return;
    }

    const scalar rho = granularInput::get
    (
        viscosityProperties, "rho", dimDensity,
        "bulk density of the granular phase",
        granularInput::range::between(0, 1e5, false, true)
    );
    const scalar bulk = rheology_->bulkDensity();

    if (mag(rho - bulk) > 1e-6*bulk)
    {
        granularInput::fail
        (
            viscosityProperties, "rho",
            "keyword 'rho' of the granular phase (" + Foam::name(rho)
          + " kg/m3) must equal phi*rhoS = " + Foam::name(bulk)
          + " kg/m3 of " + typeName + "Coeffs (to within 1e-6): the"
            " inertial number uses rhoS, the momentum equation phi*rhoS"
        );
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscosityModels::muI::muI
(
    const word& name,
    const dictionary& viscosityProperties,
    const volVectorField& U,
    const surfaceScalarField& phi
)
:
    viscosityModel(name, viscosityProperties, U, phi),
    rheology_
    (
        granularRheology::New
        (
        coeffs(viscosityProperties),
        U,
        IOobject::groupName("alpha", viscosityProperties.dictName()),
        otherPhaseDensity(viscosityProperties),
        phaseKeywords(viscosityProperties)
        )
    )
{
    checkDensity(viscosityProperties);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::viscosityModels::muI::read(const dictionary& viscosityProperties)
{
    viscosityModel::read(viscosityProperties);
    phaseKeywords(viscosityProperties);
    rheology_->read(coeffs(viscosityProperties));
    checkDensity(viscosityProperties);
    return true;
}


// ************************************************************************* //
