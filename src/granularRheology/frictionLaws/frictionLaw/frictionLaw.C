/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

#include "frictionLaw.H"
#include "granularInputSelect.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(frictionLaw, 0);
    defineRunTimeSelectionTable(frictionLaw, dictionary);
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * //

Foam::frictionLaw::frictionLaw()
:
    mus_(0),
    mu2_(0),
    I0_(0)
{}


const Foam::granularInput::coefficientList&
Foam::frictionLaw::sharedCoefficients()
{
    using granularInput::range;
    static const granularInput::coefficientList list
    ({
        {
            "mus", dimless, "static friction coefficient",
            range::between(0, 10, false, true)
        },
        {
            "mu2", dimless, "limiting friction coefficient of the rise over I0",
            range::between(0, 10, false, true), "mus"
        },
        {
            "I0", dimless, "inertial number scale",
            range::between(0, 100, false, true)
        }
    });
    return list;
}


void Foam::frictionLaw::readShared
(
    const dictionary& coeffs,
    const granularInput::coefficientList& declared
)
{
    mus_ = declared.get(coeffs, "mus");
    mu2_ = declared.get(coeffs, "mu2");
    I0_ = declared.get(coeffs, "I0");
}


Foam::autoPtr<Foam::frictionLaw> Foam::frictionLaw::New
(
    const dictionary& dict
)
{
    return granularInput::select<frictionLaw>(dict, "frictionLaw");
}


Foam::HashTable<Foam::granularInput::coefficientList>&
Foam::frictionLaw::coefficientsTable()
{
    // Constructed on first use: the laws register from their own static
    // initialisers, in any order
    static HashTable<granularInput::coefficientList> table;
    return table;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::frictionLaw::mu(const scalarField& I, scalarField& result) const
{
    forAll(I, i)
    {
        result[i] = mu(I[i]);
    }
}


Foam::scalar Foam::frictionLaw::wellPosedness
(
    const scalar I,
    const scalar mu,
    const scalar dmudI
)
{
    const scalar X = I*dmudI/mu;
    return 4*sqr(X) - 4*X + sqr(mu)*sqr(1 - 0.5*X);
}


Foam::scalar Foam::frictionLaw::wellPosedness(const scalar I) const
{
    return wellPosedness(I, mu(I), dmudI(I));
}


namespace Foam
{

//- Bisection on [a, b] for the sign change of f; f(a), f(b) differ in sign
template<class Function>
static scalar bisectLog(const Function& f, scalar a, scalar b)
{
    const bool negA = f(a) < 0;
    for (label iter = 0; iter < 200 && (b - a) > 1e-15*b; ++iter)
    {
        const scalar m = sqrt(a*b);
        if ((f(m) < 0) == negA)
        {
            a = m;
        }
        else
        {
            b = m;
        }
    }
    return sqrt(a*b);
}

// Logarithmic scan: 40 points a decade over [1e-12, 1e6]
static const scalar scanMin = 1e-12;
static const label scanPoints = 721;
static const scalar scanRatio = pow(10.0, 18.0/(scanPoints - 1));

} // End namespace Foam


Foam::scalar Foam::frictionLaw::inertialNumber(const scalar muValue) const
{
    const auto f = [this, muValue](scalar I) { return mu(I) - muValue; };

    scalar a = scanMin;
    for (label i = 1; i < scanPoints; ++i)
    {
        const scalar b = a*scanRatio;
        if ((f(a) < 0) != (f(b) < 0))
        {
            return bisectLog(f, a, b);
        }
        a = b;
    }
    return -1;
}


Foam::Pair<Foam::scalar> Foam::frictionLaw::negativeInterval
(
    const std::function<scalar(scalar)>& C
)
{
    Pair<scalar> bounds(0, 0);
    bool inside = C(scanMin) < 0;

    scalar a = scanMin;
    for (label i = 1; i < scanPoints; ++i)
    {
        const scalar b = a*scanRatio;
        const bool negB = C(b) < 0;
        if (negB != inside)
        {
            const scalar root = bisectLog(C, a, b);
            if (negB)
            {
                bounds.first() = root;
                inside = true;
            }
            else
            {
                bounds.second() = root;
                return bounds;
            }
        }
        a = b;
    }

    if (inside)
    {
        bounds.second() = GREAT;
    }
    return bounds;
}


Foam::Pair<Foam::scalar> Foam::frictionLaw::wellPosedRange() const
{
    return negativeInterval
    (
        [this](scalar I) { return wellPosedness(I); }
    );
}


// ************************************************************************* //
