/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

#include "regularisation.H"
#include "granularInputSelect.H"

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
    return granularInput::select<regularisation>(dict, "regularisation");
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
