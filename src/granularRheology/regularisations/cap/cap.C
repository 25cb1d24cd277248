/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

#include "cap.H"
#include "granularInput.H"
#include "granularInputSelect.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace regularisations
{
    defineTypeNameAndDebug(cap, 0);
    addToRunTimeSelectionTable(regularisation, cap, dictionary);

    static const granularInput::addCoefficients<regularisation, cap>
        addcapCoefficients;
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::regularisations::cap::cap(const dictionary& dict)
:
    regularisation()
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::granularInput::coefficientList&
Foam::regularisations::cap::coefficients()
{
    static const granularInput::coefficientList none;
    return none;
}


void Foam::regularisations::cap::read(const dictionary& dict)
{
    // No coefficients: a sub-dictionary of its own must be empty
    if (dict.isDict(typeName + "Coeffs"))
    {
        granularInput::checkKeywords
        (
            dict.subDict(typeName + "Coeffs"), coefficients().names()
        );
    }
}


void Foam::regularisations::cap::write(Ostream& os) const
{
    os  << "cap: eta = min(mu(I) p/|gammaDot|, etaMax)";
}


// ************************************************************************* //
