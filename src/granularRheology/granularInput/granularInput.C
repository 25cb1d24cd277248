/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

#include "granularInput.H"
#include "ITstream.H"
#include "token.H"
#include "OStringStream.H"
#include "error.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::string Foam::granularInput::range::str() const
{
    OStringStream os;
    if (hi_ >= GREAT)
    {
        os << (loClosed_ ? ">= " : "> ") << lo_;
    }
    else
    {
        os  << (loClosed_ ? '[' : '(') << lo_ << ", " << hi_
            << (hiClosed_ ? ']' : ')');
    }
    return os.str();
}


void Foam::granularInput::fail
(
    const dictionary& dict,
    const word& key,
    const string& message
)
{
    FatalIOErrorInFunction(dict)
        << "Bad entry '" << key << "' in dictionary " << dict.name() << nl
        << "    " << message.c_str() << nl
        << exit(FatalIOError);
}


namespace Foam
{
namespace granularInput
{

static string text(const dimensionSet& dims)
{
    OStringStream os;
    os << dims;
    return os.str();
}


//- Parse the entry of key: optional "[dims]" then one number, nothing else
static scalar parse
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const string& meaning,
    const range& allowed
)
{
    const entry* eptr = dict.findEntry(key, keyType::LITERAL);

    const string expected
    (
        "(" + meaning + ", dimensions " + text(dims)
      + ", allowed range " + allowed.str() + ")"
    );

    if (!eptr || eptr->isDict())
    {
        fail
        (
            dict, key,
            "keyword '" + key + "' " + expected + " is missing"
          + (eptr ? string(" (found a sub-dictionary)") : string())
        );
    }

    ITstream& is = eptr->stream();
    is.rewind();

    scalar multiplier = 1;
    token tok(is);

    if (tok.isPunctuation() && tok.pToken() == token::BEGIN_SQR)
    {
        is.putBack(tok);
        dimensionSet given(dimless);
        given.read(is, multiplier);
        if (given != dims)
        {
            fail
            (
                dict, key,
                "keyword '" + key + "' " + expected + " has dimensions "
              + text(given)
            );
        }
        is >> tok;
    }

    if (!tok.isNumber())
    {
        OStringStream got;
        got << tok.info();
        fail
        (
            dict, key,
            "keyword '" + key + "' " + expected + " must be a number, got "
          + got.str()
        );
    }

    const scalar value = multiplier*tok.number();

    if (!is.eof())
    {
        token extra(is);
        if (extra.good())
        {
            fail
            (
                dict, key,
                "keyword '" + key + "' " + expected
              + " has more than one value"
            );
        }
    }

    if (!std::isfinite(value) || !allowed.contains(value))
    {
        fail
        (
            dict, key,
            "keyword '" + key + "' " + expected + " is out of range: "
          + Foam::name(value)
        );
    }

    return value;
}

} // End namespace granularInput
} // End namespace Foam


Foam::scalar Foam::granularInput::get
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const string& meaning,
    const range& allowed
)
{
    return parse(dict, key, dims, meaning, allowed);
}


Foam::scalar Foam::granularInput::getOrDefault
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const string& meaning,
    const range& allowed,
    const scalar deflt
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return deflt;
    }
    return parse(dict, key, dims, meaning, allowed);
}


// ************************************************************************* //
