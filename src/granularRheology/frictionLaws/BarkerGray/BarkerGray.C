/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

#include "BarkerGray.H"
#include "granularInput.H"
#include "granularInputSelect.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace frictionLaws
{
    defineTypeNameAndDebug(BarkerGray, 0);
    addToRunTimeSelectionTable(frictionLaw, BarkerGray, dictionary);

    static const granularInput::addCoefficients<frictionLaw, BarkerGray>
        addBarkerGrayCoefficients;
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::frictionLaws::BarkerGray::BarkerGray(const dictionary& dict)
:
    frictionLaw(),
    muInf_(0),
    alpha_(0),
    I1N_(0),
    I2N_(0),
    Aminus_(0)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::frictionLaws::BarkerGray::dmudI(const scalar I) const
{
    if (I >= I1N_)
    {
        return dmuUpper(I);
    }
    if (I <= 0)
    {
        return GREAT;
    }
    const scalar L = log(Aminus_/I);
    return sqrt(alpha_/L)/(2*I*L);
}


const Foam::granularInput::coefficientList&
Foam::frictionLaws::BarkerGray::coefficients()
{
    using granularInput::range;
    static const granularInput::coefficientList list
    (
        sharedCoefficients(),
        {
        {
            "muInf", dimless, "high-I friction slope",
            range::between(0, 10, true, true)
        },
        {
            "alpha", dimless,
            "low-I regularisation exponent (well posed below 2)",
            range::between(0, 2)
        }
        }
    );
    return list;
}


void Foam::frictionLaws::BarkerGray::read(const dictionary& dict)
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
    muInf_ = declared.get(coeffs, "muInf");
    alpha_ = declared.get(coeffs, "alpha");

    // The constants of the low-I branch, once: they depend on the
    // coefficients only
    I1N_ = 0;
    const Pair<scalar> upper = negativeInterval
    (
        [this](scalar I)
        {
            return wellPosedness(I, muUpper(I), dmuUpper(I));
        }
    );

    if (upper.first() <= 0)
    {
        FatalIOErrorInFunction(coeffs)
            << "BarkerGray coefficients mus " << mus_ << ", mu2 " << mu2_
            << ", I0 " << I0_ << ", muInf " << muInf_
            << " give no well-posed interval of I for the regularisation"
            << " to join in dictionary " << coeffs.name()
            << exit(FatalIOError);
    }

    I1N_ = upper.first();
    I2N_ = upper.second();
    // A- = I1N exp[alpha (I0 + I1N)^2/(mus I0 + mu2 I1N + muInf I1N^2)^2]
    Aminus_ = I1N_*exp(alpha_/sqr(muUpper(I1N_)));
}


void Foam::frictionLaws::BarkerGray::write(Ostream& os) const
{
    os  << "BarkerGray: mus " << mus_ << ", mu2 " << mu2_ << ", I0 " << I0_
        << ", muInf " << muInf_ << ", alpha " << alpha_
        << "; I1N " << I1N_ << ", A- " << Aminus_
        << ", upper branch ill posed above I = " << I2N_;
}


// ************************************************************************* //
