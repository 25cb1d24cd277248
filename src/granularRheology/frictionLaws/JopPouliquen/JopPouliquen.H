/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Class
    Foam::frictionLaws::JopPouliquen

Description
    The local mu(I) friction law of Jop, Forterre & Pouliquen (Nature 2006),
    GDR MiDi (EPJE 2004):
    \f[
        \mu(I) = \mu_s + \frac{\mu_2 - \mu_s}{I_0/I + 1}
    \f]
    rising from mus at rest to mu2 at large I. It is well posed only on a
    bounded interval of I (Barker et al. JFM 2015); wellPosedRange() gives it.

Usage
    \verbatim
    frictionLaw     JopPouliquen;
    mus             0.382;      // tan(20.9 deg), glass beads, (0, 10]
    mu2             0.643;      // tan(32.76 deg), (mus, 10]
    I0              0.279;      // (0, 100]
    \endverbatim

SourceFiles
    JopPouliquen.C

\*---------------------------------------------------------------------------*/

#ifndef frictionLaws_JopPouliquen_H
#define frictionLaws_JopPouliquen_H

#include "frictionLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace frictionLaws
{

/*---------------------------------------------------------------------------*\
                        Class JopPouliquen Declaration
\*---------------------------------------------------------------------------*/

class JopPouliquen
:
    public frictionLaw
{
public:

    //- Runtime type information
    TypeName("JopPouliquen");


    // Constructors

        explicit JopPouliquen(const dictionary& dict);


    //- Destructor
    virtual ~JopPouliquen() = default;


    // Member Functions

        //- The coefficients (frictionLaw's shared ones, mus, mu2 and I0):
        //  keyword, meaning, dimensions and range, as read() reads them and
        //  the reader of the shared dictionary checks them when another
        //  model is selected
        static const granularInput::coefficientList& coefficients();

        virtual scalar mu(const scalar I) const override
        {
            return mus_ + (mu2_ - mus_)*I/(I0_ + I);
        }

        virtual scalar dmudI(const scalar I) const override
        {
            return (mu2_ - mus_)*I0_/sqr(I0_ + I);
        }

        virtual void mu
        (
            const scalarField& I,
            scalarField& result
        ) const override;

        virtual void read(const dictionary& dict) override;

        virtual void write(Ostream& os) const override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace frictionLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
