/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Class
    Foam::granularInput::coefficientList

Description
    The scalar coefficients a model reads, each declared once with its
    keyword, meaning, dimensions and allowed range.

    The model reads its coefficients through get(), and the reader of a
    dictionary shared by the models of a family checks with check() the
    values of the keywords of the models it does not select against the
    same declarations: a keyword that no selected model reads is still a
    value the user wrote for a model, so it is held to that model's range
    (lambda of ChauchatMedale under cap, muInf of BarkerGray under
    JopPouliquen). A range therefore exists in one place only.

    A range whose lower end is another coefficient (mu2 above mus) names
    that coefficient in 'above': the lower end is then raised to its value.

Usage
    In the model's .C file:
    \verbatim
    const Foam::granularInput::coefficientList&
    Foam::frictionLaws::myLaw::coefficients()
    {
        using granularInput::range;
        static const granularInput::coefficientList list
        ({
            {"mus", dimless, "static friction coefficient",
                range::between(0, 10, false, true)},
            {"mu2", dimless, "limiting friction coefficient",
                range::between(0, 10, false, true), "mus"}
        });
        return list;
    }

    void Foam::frictionLaws::myLaw::read(const dictionary& dict)
    {
        mus_ = coefficients().get(dict, "mus");
        mu2_ = coefficients().get(dict, "mu2");     // in (mus, 10]
    }
    \endverbatim

SourceFiles
    coefficientList.C

\*---------------------------------------------------------------------------*/

#ifndef granularInput_coefficientList_H
#define granularInput_coefficientList_H

#include "granularInput.H"
#include <initializer_list>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace granularInput
{

/*---------------------------------------------------------------------------*\
                       Class coefficientList Declaration
\*---------------------------------------------------------------------------*/

class coefficientList
{
public:

    //- One coefficient: what granularInput::get needs to read it
    struct declaration
    {
        word name;
        dimensionSet dims;
        string meaning;
        range allowed;

        //- The coefficient whose value raises the lower end of allowed
        //  (empty: none)
        word above;

        declaration
        (
            const word& name,
            const dimensionSet& dims,
            const string& meaning,
            const range& allowed,
            const word& above = word::null
        );
    };


private:

    // Private Data

        // A std::vector: a declaration has no default construction, which
        // a Foam::List of it would need
        std::vector<declaration> list_;


    // Private Member Functions

        //- A coefficient bounded by one not declared is a defect of the
        //  model: a FatalError
        void checkBounds() const;

        //- The range of c in dict: its lower end raised to the value of the
        //  coefficient named in 'above' (read, and checked, first)
        range allowedIn(const dictionary& dict, const declaration& c) const;


public:

    // Constructors

        //- No coefficients
        coefficientList() = default;

        coefficientList(std::initializer_list<declaration> list);

        //- The declarations of base, then those of list
        coefficientList
        (
            const coefficientList& base,
            std::initializer_list<declaration> list
        );


    // Member Functions

        //- The keywords, in the order of declaration
        wordList names() const;

        //- The declarations, in their order
        const std::vector<declaration>& declarations() const
        {
            return list_;
        }

        //- The declaration of key, nullptr if there is none
        const declaration* find(const word& key) const;

        //- The declaration of key; a FatalError (a defect of the model, not
        //  of the input) if there is none
        const declaration& lookup(const word& key) const;

        //- The value of the mandatory coefficient key of dict, read with
        //  granularInput::get and its declaration (a coefficient named in
        //  'above' is read first, likewise)
        scalar get(const dictionary& dict, const word& key) const;

        //- As get(), with the meaning completed by of (the declaration's
        //  "density of phase", of "air")
        scalar get
        (
            const dictionary& dict,
            const word& key,
            const string& of
        ) const;

        //- The value of the optional coefficient key of dict, deflt where
        //  it is absent, checked as get() checks it
        scalar getOrDefault
        (
            const dictionary& dict,
            const word& key,
            const scalar deflt
        ) const;

        //- The value of the entry entryKey of dict held to the declaration
        //  of key (an older name of the keyword OpenFOAM still reads)
        scalar getAs
        (
            const dictionary& dict,
            const word& key,
            const word& entryKey
        ) const;

        //- Check, as get() would, the value of each keyword of keys that is
        //  declared here and present in dict, for the model named reader
        //  that is not selected (the messages say so). A coefficient named
        //  in 'above' raises the lower end only where dict has it.
        void check
        (
            const dictionary& dict,
            const wordList& keys,
            const string& reader
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granularInput
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
