/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Namespace
    Foam::granularInput

Description
    Checked reading of the scalar coefficients of the granular models.

    Every coefficient a user writes is read through these functions so that
    bad input stops the run before the first time step with a FatalIOError
    that names the dictionary file, the keyword, what it means and its
    allowed range: a missing keyword, a word where a number is expected,
    optional dimensions "[0 1 0 0 0 0 0]" that differ from the expected ones,
    trailing tokens, or a value outside the range.

    checkKeywords() refuses the keywords a dictionary does not know, naming
    the closest known one, so that a misspelt keyword is not silently
    replaced by a default.

Usage
    \verbatim
    const scalar d = granularInput::get
    (
        dict, "d", dimLength, "grain diameter",
        granularInput::range::positive()
    );
    \endverbatim

SourceFiles
    granularInput.C

\*---------------------------------------------------------------------------*/

#ifndef granularInput_H
#define granularInput_H

#include "dictionary.H"
#include "dimensionSet.H"
#include "scalar.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace granularInput
{

/*---------------------------------------------------------------------------*\
                            Class range Declaration
\*---------------------------------------------------------------------------*/

//- An interval of allowed values, each end open or closed
class range
{
    scalar lo_;
    scalar hi_;
    bool loClosed_;
    bool hiClosed_;

public:

    range(scalar lo, bool loClosed, scalar hi, bool hiClosed)
    :
        lo_(lo), hi_(hi), loClosed_(loClosed), hiClosed_(hiClosed)
    {}

    //- (0, inf)
    static range positive() { return range(0, false, GREAT, true); }

    //- [0, inf)
    static range nonNegative() { return range(0, true, GREAT, true); }

    //- (lo, hi), (lo, hi], [lo, hi) or [lo, hi]
    static range between
    (
        scalar lo, scalar hi, bool loClosed = false, bool hiClosed = false
    )
    {
        return range(lo, loClosed, hi, hiClosed);
    }

    //- The interval with its lower end raised to lo where lo is higher
    //  (a bound given by another coefficient), its closedness kept
    range raisedTo(const scalar lo) const
    {
        return range(lo > lo_ ? lo : lo_, loClosed_, hi_, hiClosed_);
    }

    scalar lo() const { return lo_; }
    scalar hi() const { return hi_; }
    bool loClosed() const { return loClosed_; }
    bool hiClosed() const { return hiClosed_; }

    bool contains(const scalar x) const
    {
        return
            (loClosed_ ? x >= lo_ : x > lo_)
         && (hiClosed_ ? x <= hi_ : x < hi_);
    }

    //- The interval as text, e.g. "(0, 1]" or "> 0"
    string str() const;
};


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

//- Read a mandatory scalar, checked against dims and the allowed range
scalar get
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const string& meaning,
    const range& allowed
);

//- Read an optional scalar with a default, checked as get()
scalar getOrDefault
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const string& meaning,
    const range& allowed,
    const scalar deflt
);

//- Stop with a FatalIOError naming the file, the keyword and the reason.
//  Where the entry is written in its file as \c $var (or an \c #eval of
//  such variables) that the file does not define but takes from an
//  \c #include (system/caseSettings), the message names that file and var.
void fail
(
    const dictionary& dict,
    const word& key,
    const string& message
);

//- The note of fail() on the origin of the value of key in dict (empty
//  unless it is written as variables of an included file)
string originNote(const dictionary& dict, const word& key);

//- The word of candidates closest to key (Levenshtein distance, the first
//  one of equal distance), for "did you mean". Empty if no candidates.
word closestWord(const word& key, const wordList& candidates);

//- FatalIOError for the first top-level keyword of dict that is not in
//  allowed (and not a FoamFile header or a #directive): names the file,
//  the keyword, the closest allowed keyword ("did you mean ...?") and the
//  allowed list
void checkKeywords(const dictionary& dict, const wordList& allowed);

//- As checkKeywords(dict, allowed), tolerating also the keywords of
//  tolerated (those of the models of a family that are not selected).
//  Returns the tolerated keywords present in dict, whose values the caller
//  checks against their models' declarations (granularInputSelect.H,
//  checkUnselected)
wordList checkKeywords
(
    const dictionary& dict,
    const wordList& allowed,
    const wordList& tolerated
);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granularInput
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
