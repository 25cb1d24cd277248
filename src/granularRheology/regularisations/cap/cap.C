/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

#include "cap.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace regularisations
{
    defineTypeNameAndDebug(cap, 0);
    addToRunTimeSelectionTable(regularisation, cap, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::regularisations::cap::cap(const dictionary&)
:
    regularisation()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::regularisations::cap::write(Ostream& os) const
{
    os  << "cap: eta = min(mu(I) p/|gammaDot|, etaMax)";
}


// ************************************************************************* //
