/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Class
    Foam::frictionLaws::BarkerGray

Description
    The partially regularised mu(I) law of Barker & Gray (JFM 2017), well
    posed at low inertial numbers (where the law of Jop et al. is not):
    \f[
        \mu(I) = \frac{\mu_s I_0 + \mu_2 I + \mu_\infty I^2}{I_0 + I},
        \quad I \ge I_1^N
    \f]
    \f[
        \mu(I) = \sqrt{\frac{\alpha}{\ln(A_-/I)}},
        \quad I < I_1^N
    \f]
    with
    \f[
        A_- = I_1^N \exp\left[\frac{\alpha (I_0 + I_1^N)^2}
              {(\mu_s I_0 + \mu_2 I_1^N + \mu_\infty {I_1^N}^2)^2}\right]
    \f]
    so that mu is continuous at I1N, the lower root of the well-posedness
    criterion C(I) of the upper branch (Barker et al. JFM 2015). I1N and A-
    depend on the coefficients only: they are computed once, in read().

    The low-I branch is well posed for alpha < 2 (there C = mu^2(1 - 2/alpha)
    + O(mu^4)), and mu -> 0 as I -> 0: the material creeps under any shear
    stress; the yielded field still uses mus as Drucker-Prager threshold.

Usage
    \verbatim
    frictionLaw     BarkerGray;
    mus             0.342;      // (0, 10]
    mu2             0.557;      // (mus, 10]
    I0              0.069;      // (0, 100]
    muInf           0.05;       // [0, 10], slope of mu at large I
    alpha           1.9;        // (0, 2)
    \endverbatim

SourceFiles
    BarkerGray.C

\*---------------------------------------------------------------------------*/

#ifndef frictionLaws_BarkerGray_H
#define frictionLaws_BarkerGray_H

#include "frictionLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace frictionLaws
{

/*---------------------------------------------------------------------------*\
                         Class BarkerGray Declaration
\*---------------------------------------------------------------------------*/

class BarkerGray
:
    public frictionLaw
{
    // Private Data

        scalar muInf_;
        scalar alpha_;

        //- Lower well-posedness root of the upper branch
        scalar I1N_;

        //- Upper well-posedness root of the upper branch (GREAT if none)
        scalar I2N_;

        //- Constant of the low-I branch
        scalar Aminus_;


    // Private Member Functions

        //- The upper branch (mus I0 + mu2 I + muInf I^2)/(I0 + I)
        scalar muUpper(const scalar I) const
        {
            return (mus_*I0_ + mu2_*I + muInf_*sqr(I))/(I0_ + I);
        }

        scalar dmuUpper(const scalar I) const
        {
            return
                ((mu2_ + 2*muInf_*I)*(I0_ + I) - muUpper(I)*(I0_ + I))
               /sqr(I0_ + I);
        }


public:

    //- Runtime type information
    TypeName("BarkerGray");


    // Constructors

        explicit BarkerGray(const dictionary& dict);


    //- Destructor
    virtual ~BarkerGray() = default;


    // Member Functions

        //- The coefficients (frictionLaw's shared ones, mus, mu2 and I0, and
        //  muInf and alpha): keyword, meaning, dimensions and range, as
        //  read() reads them and the reader of the shared dictionary checks
        //  them when another model is selected
        static const granularInput::coefficientList& coefficients();

        //- mu(I); NaN for a NaN I (a flow that blew up shows as such)
        virtual scalar mu(const scalar I) const override
        {
            if (std::isnan(I) || I >= I1N_)
            {
                return muUpper(I);
            }
            return I > 0 ? sqrt(alpha_/log(Aminus_/I)) : 0;
        }

        virtual scalar dmudI(const scalar I) const override;

        //- Lower well-posedness root of the upper branch
        scalar I1N() const
        {
            return I1N_;
        }

        //- Upper well-posedness root of the upper branch
        scalar I2N() const
        {
            return I2N_;
        }

        //- Constant A- of the low-I branch
        scalar Aminus() const
        {
            return Aminus_;
        }

        virtual void read(const dictionary& dict) override;

        virtual void write(Ostream& os) const override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace frictionLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
