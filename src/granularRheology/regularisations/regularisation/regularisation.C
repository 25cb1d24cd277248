/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

#include "regularisation.H"
#include "error.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(regularisation, 0);
    defineRunTimeSelectionTable(regularisation, dictionary);
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::regularisation> Foam::regularisation::New
(
    const dictionary& dict
)
{
    if (!dict.found("regularisation", keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "Missing keyword 'regularisation' in dictionary "
            << dict.name() << nl << "    Valid regularisation types: "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    const word regType(dict.get<word>("regularisation"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(regType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "regularisation",
            regType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<regularisation>(cstrIter()(dict));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::regularisation::strainRate
(
    const scalarField& gammaDot,
    scalarField& result
) const
{
    forAll(gammaDot, i)
    {
        result[i] = strainRate(gammaDot[i]);
    }
}


// ************************************************************************* //
