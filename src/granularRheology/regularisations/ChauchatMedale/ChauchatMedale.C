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
#include "granularInputSelect.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace regularisations
{
    defineTypeNameAndDebug(ChauchatMedale, 0);
    addToRunTimeSelectionTable(regularisation, ChauchatMedale, dictionary);

    static const granularInput::addCoefficients<regularisation, ChauchatMedale>
        addChauchatMedaleCoefficients;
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


const Foam::granularInput::coefficientList&
Foam::regularisations::ChauchatMedale::coefficients()
{
    static const granularInput::coefficientList list
    ({
        {
            "lambda", dimless/dimTime, "regularisation strain rate",
            granularInput::range::between(0, 1e6, false, true)
        }
    });
    return list;
}


void Foam::regularisations::ChauchatMedale::read(const dictionary& dict)
{
    // Beside the keyword the shared dictionary is checked by its reader;
    // a sub-dictionary of its own holds its coefficients only
    if (dict.isDict(typeName + "Coeffs"))
    {
        granularInput::checkKeywords
        (
            dict.subDict(typeName + "Coeffs"), coefficients().names()
        );
    }

    lambda_ = coefficients().get
    (
        dict.optionalSubDict(typeName + "Coeffs"), "lambda"
    );
}


void Foam::regularisations::ChauchatMedale::write(Ostream& os) const
{
    os  << "ChauchatMedale: gammaDotR = sqrt(|gammaDot|^2 + lambda^2),"
        << " lambda " << lambda_;
}


// ************************************************************************* //
