/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

#include "ChauchatMedale.H"
#include "granularInput.H"
#include "dimensionSets.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace regularisations
{
    defineTypeNameAndDebug(ChauchatMedale, 0);
    addToRunTimeSelectionTable(regularisation, ChauchatMedale, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::regularisations::ChauchatMedale::ChauchatMedale(const dictionary& dict)
:
    regularisation(),
    lambda_(0)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::regularisations::ChauchatMedale::strainRate
(
    const scalarField& gammaDot,
    scalarField& result
) const
{
    result = sqrt(sqr(gammaDot) + sqr(lambda_));
}


void Foam::regularisations::ChauchatMedale::read(const dictionary& dict)
{
    lambda_ = granularInput::get
    (
        dict.optionalSubDict(typeName + "Coeffs"),
        "lambda", dimless/dimTime, "regularisation strain rate",
        granularInput::range::positive()
    );
}


void Foam::regularisations::ChauchatMedale::write(Ostream& os) const
{
    os  << "ChauchatMedale: gammaDotR = sqrt(|gammaDot|^2 + lambda^2),"
        << " lambda " << lambda_;
}


// ************************************************************************* //
