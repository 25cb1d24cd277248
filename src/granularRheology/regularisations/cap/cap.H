/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Class
    Foam::regularisations::cap

Description
    No change of the strain rate: the viscosity is only capped,
    eta = min(mu(I) p/|gammaDot|, etaMax), as Lagree, Staron & Popinet
    (JFM 2011) do in Gerris. Exact wherever the cap is not active; static
    zones become a Newtonian fluid of viscosity etaMax.

Usage
    \verbatim
    regularisation  cap;
    etaMax          10;         // [Pa s], read by granularRheology
    \endverbatim

SourceFiles
    cap.C

\*---------------------------------------------------------------------------*/

#ifndef regularisations_cap_H
#define regularisations_cap_H

#include "regularisation.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace regularisations
{

/*---------------------------------------------------------------------------*\
                             Class cap Declaration
\*---------------------------------------------------------------------------*/

class cap
:
    public regularisation
{
public:

    //- Runtime type information
    TypeName("cap");


    // Constructors

        explicit cap(const dictionary& dict);


    //- Destructor
    virtual ~cap() = default;


    // Member Functions

        //- The coefficients: keyword, meaning, dimensions and range, as
        //  read() reads them and the reader of the shared dictionary checks
        //  them when another model is selected
        static const granularInput::coefficientList& coefficients();

        virtual scalar strainRate(const scalar gammaDot) const override
        {
            return gammaDot;
        }

        virtual void strainRate
        (
            const scalarField& gammaDot,
            scalarField& result
        ) const override
        {
            result = gammaDot;
        }

        virtual void read(const dictionary& dict) override;

        virtual void write(Ostream& os) const override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace regularisations
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
