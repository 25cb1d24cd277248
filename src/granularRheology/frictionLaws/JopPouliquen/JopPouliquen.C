/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

#include "JopPouliquen.H"
#include "granularInput.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace frictionLaws
{
    defineTypeNameAndDebug(JopPouliquen, 0);
    addToRunTimeSelectionTable(frictionLaw, JopPouliquen, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::frictionLaws::JopPouliquen::JopPouliquen(const dictionary& dict)
:
    frictionLaw(),
    mus_(0),
    mu2_(0),
    I0_(0)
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


void Foam::frictionLaws::JopPouliquen::read(const dictionary& dict)
{
    using namespace granularInput;
    const dictionary& coeffs = dict.optionalSubDict(typeName + "Coeffs");

    mus_ = get
    (
        coeffs, "mus", dimless, "static friction coefficient",
        range::positive()
    );
    mu2_ = get
    (
        coeffs, "mu2", dimless, "limiting friction coefficient at large I",
        range::between(mus_, GREAT, false, true)
    );
    I0_ = get(coeffs, "I0", dimless, "inertial number scale", range::positive());
}


void Foam::frictionLaws::JopPouliquen::write(Ostream& os) const
{
    os  << "JopPouliquen: mus " << mus_ << ", mu2 " << mu2_
        << ", I0 " << I0_;
}


// ************************************************************************* //
