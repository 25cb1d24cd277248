/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Class
    Foam::frictionLaw

Description
    Abstract base class of the friction laws mu(I) of dense granular flows:
    the ratio of shear stress to pressure as a function of the inertial
    number I = |gammaDot| d/sqrt(p/rhoS).

    Every law rises from its static friction coefficient mus (the
    Drucker-Prager yield threshold |tau| >= mus p) towards mu2 over the
    inertial number scale I0: the base class reads these three, declared
    once (sharedCoefficients), and a law adds its own (BarkerGray's muInf
    and alpha). A law supplies mu(I) and its derivative mu'(I).
    From mu and mu' the base class evaluates the well-posedness criterion of
    Barker, Schaeffer, Bohorquez & Gray (JFM 2015) for incompressible mu(I)
    flow,
        C(I) = 4 X^2 - 4 X + mu^2 (1 - X/2)^2,   X = I mu'(I)/mu(I),
    (C < 0: well posed) and the interval of I on which it holds.

    A law owns its coefficients: it reads and checks them in read()
    (readShared() for mus, mu2 and I0), where it also computes once whatever
    derived constants it needs. It declares them, keyword, meaning,
    dimensions and range, once in a static coefficients() (a
    granularInput::coefficientList: sharedCoefficients() and its own) that
    its read() reads them with, so that the reader of the shared rheology
    dictionary refuses any other keyword and holds the keywords of a law not
    selected to their law's ranges. Adding a law is one new class pair
    derived from this one, registered with addToRunTimeSelectionTable and
    granularInput::addCoefficients, plus one line in Make/files.

Usage
    The law is selected in the rheology dictionary, its coefficients sit
    beside the keyword (or in an optional <law>Coeffs sub-dictionary):
    \verbatim
    frictionLaw     JopPouliquen;
    mus             0.382;
    mu2             0.643;
    I0              0.279;
    \endverbatim

SourceFiles
    frictionLaw.C

\*---------------------------------------------------------------------------*/

#ifndef frictionLaw_H
#define frictionLaw_H

#include "dictionary.H"
#include "scalarField.H"
#include "Pair.H"
#include "HashTable.H"
#include "coefficientList.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "typeInfo.H"
#include <functional>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class frictionLaw Declaration
\*---------------------------------------------------------------------------*/

class frictionLaw
{
protected:

    // Protected Data

        //- Static friction coefficient
        scalar mus_;

        //- Limiting friction coefficient of the rise over I0
        scalar mu2_;

        //- Inertial number scale
        scalar I0_;


    // Protected Member Functions

        //- Read mus, mu2 and I0 of coeffs with the declarations of a law's
        //  coefficients() (which hold sharedCoefficients())
        void readShared
        (
            const dictionary& coeffs,
            const granularInput::coefficientList& declared
        );

        //- The first interval of I in [1e-12, 1e6] on which C(I) < 0, from
        //  a logarithmic scan (40 points a decade) refined by bisection;
        //  the lower end is 0 where C < 0 already at 1e-12, the upper GREAT
        //  where C < 0 up to 1e6, and (0, 0) where C is nowhere negative
        static Pair<scalar> negativeInterval
        (
            const std::function<scalar(scalar)>& C
        );


public:

    //- Runtime type information
    TypeName("frictionLaw");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            frictionLaw,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        frictionLaw();

        //- No copy construct
        frictionLaw(const frictionLaw&) = delete;

        //- No copy assignment
        void operator=(const frictionLaw&) = delete;


    // Selectors

        //- Select the law named by the keyword 'frictionLaw' of dict
        static autoPtr<frictionLaw> New(const dictionary& dict);

        //- The coefficients of every law, by law name (each law registers
        //  its coefficients() with granularInput::addCoefficients)
        static HashTable<granularInput::coefficientList>&
            coefficientsTable();

        //- The coefficients every law reads: mus (0, 10], mu2 (mus, 10],
        //  I0 (0, 100]
        static const granularInput::coefficientList& sharedCoefficients();


    //- Destructor
    virtual ~frictionLaw() = default;


    // Member Functions

        //- The friction coefficient mu(I), I >= 0
        virtual scalar mu(const scalar I) const = 0;

        //- Its derivative dmu/dI
        virtual scalar dmudI(const scalar I) const = 0;

        //- Static friction coefficient mus: yield at |tau| = mus p
        scalar staticFriction() const noexcept
        {
            return mus_;
        }

        //- Limiting friction coefficient mu2 of the rise over I0
        scalar limitingFriction() const noexcept
        {
            return mu2_;
        }

        //- Inertial number scale I0
        scalar inertialNumberScale() const noexcept
        {
            return I0_;
        }

        //- mu(I) of a whole field (a law may override it for speed)
        virtual void mu(const scalarField& I, scalarField& result) const;

        //- The inertial number at which mu(I) = muValue, or -1 if none:
        //  the first root on a logarithmic scan of I in [1e-12, 1e6]
        scalar inertialNumber(const scalar muValue) const;

        //- Well-posedness criterion C of Barker et al. (2015) from
        //  I, mu(I) and mu'(I)
        static scalar wellPosedness
        (
            const scalar I,
            const scalar mu,
            const scalar dmudI
        );

        //- Well-posedness criterion C(I) of this law
        scalar wellPosedness(const scalar I) const;

        //- The interval (Imin, Imax) of I on which this law is well posed
        //  (see negativeInterval)
        Pair<scalar> wellPosedRange() const;

        //- Read and check the coefficients, compute derived constants
        virtual void read(const dictionary& dict) = 0;

        //- Write the coefficients and derived constants
        virtual void write(Ostream& os) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
