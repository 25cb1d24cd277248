/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

#include "JopPouliquen.H"
#include "granularInput.H"
#include "granularInputSelect.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace frictionLaws
{
    defineTypeNameAndDebug(JopPouliquen, 0);
    addToRunTimeSelectionTable(frictionLaw, JopPouliquen, dictionary);

    static const granularInput::addCoefficients<frictionLaw, JopPouliquen>
        addJopPouliquenCoefficients;
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::frictionLaws::JopPouliquen::JopPouliquen(const dictionary& dict)
:
    frictionLaw()
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::frictionLaws::JopPouliquen::mu
(
    const scalarField& I,
    scalarField& result
) const
{
    const scalar dMu = mu2_ - mus_;
    forAll(I, i)
    {
        result[i] = mus_ + dMu*I[i]/(I0_ + I[i]);
    }
}


const Foam::granularInput::coefficientList&
Foam::frictionLaws::JopPouliquen::coefficients()
{
    return sharedCoefficients();
}


void Foam::frictionLaws::JopPouliquen::read(const dictionary& dict)
{
    const granularInput::coefficientList& declared = coefficients();

    // Beside the keyword the shared dictionary is checked by its reader;
    // a sub-dictionary of the law's own holds its coefficients only
    if (dict.isDict(typeName + "Coeffs"))
    {
        granularInput::checkKeywords
        (
            dict.subDict(typeName + "Coeffs"), declared.names()
        );
    }
    const dictionary& coeffs = dict.optionalSubDict(typeName + "Coeffs");

    readShared(coeffs, declared);
}


void Foam::frictionLaws::JopPouliquen::write(Ostream& os) const
{
    os  << "JopPouliquen: mus " << mus_ << ", mu2 " << mu2_
        << ", I0 " << I0_;
}


// ************************************************************************* //
