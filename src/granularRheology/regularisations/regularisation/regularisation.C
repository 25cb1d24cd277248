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


Foam::HashTable<Foam::granularInput::coefficientList>&
Foam::regularisation::coefficientsTable()
{
    // Constructed on first use: the regularisations register from their own
    // static initialisers, in any order
    static HashTable<granularInput::coefficientList> table;
    return table;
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
