/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Class
    Foam::regularisations::ChauchatMedale

Description
    The regularisation of Chauchat & Medale (JFM 2014):
    \f[
        \dot\gamma_r = \sqrt{|\dot\gamma|^2 + \lambda^2}
    \f]
    used in I and in eta = mu(I) p/gammaDotR, so that the shear stress
    eta |gammaDot| = mu(I) p |gammaDot|/gammaDotR goes smoothly to zero at
    rest and eta stays bounded by mu p/lambda. lambda is a strain rate well
    below those of the flow (sedFoam uses 1e-6 1/s).

Usage
    \verbatim
    regularisation  ChauchatMedale;
    lambda          1e-6;       // [1/s], (0, 1e6]
    \endverbatim

SourceFiles
    ChauchatMedale.C

\*---------------------------------------------------------------------------*/

#ifndef regularisations_ChauchatMedale_H
#define regularisations_ChauchatMedale_H

#include "regularisation.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace regularisations
{

/*---------------------------------------------------------------------------*\
                        Class ChauchatMedale Declaration
\*---------------------------------------------------------------------------*/

class ChauchatMedale
:
    public regularisation
{
    // Private Data

        scalar lambda_;


public:

    //- Runtime type information
    TypeName("ChauchatMedale");


    // Constructors

        explicit ChauchatMedale(const dictionary& dict);


    //- Destructor
    virtual ~ChauchatMedale() = default;


    // Member Functions

        //- The coefficients: keyword, meaning, dimensions and range, as
        //  read() reads them and the reader of the shared dictionary checks
        //  them when another model is selected
        static const granularInput::coefficientList& coefficients();

        virtual scalar strainRate(const scalar gammaDot) const override
        {
            return sqrt(sqr(gammaDot) + sqr(lambda_));
        }

        virtual void strainRate
        (
            const scalarField& gammaDot,
            scalarField& result
        ) const override;

        virtual void read(const dictionary& dict) override;

        virtual void write(Ostream& os) const override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace regularisations
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
