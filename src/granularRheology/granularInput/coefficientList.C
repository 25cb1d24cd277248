/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

#include "coefficientList.H"
#include "error.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularInput::coefficientList::declaration::declaration
(
    const word& name,
    const dimensionSet& dims,
    const string& meaning,
    const range& allowed,
    const word& above
)
:
    name(name),
    dims(dims),
    meaning(meaning),
    allowed(allowed),
    above(above)
{}


Foam::granularInput::coefficientList::coefficientList
(
    const coefficientList& base,
    std::initializer_list<declaration> list
)
:
    list_(base.list_)
{
    list_.insert(list_.end(), list.begin(), list.end());
    checkBounds();
}


Foam::granularInput::coefficientList::coefficientList
(
    std::initializer_list<declaration> list
)
:
    list_(list)
{
    checkBounds();
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::granularInput::coefficientList::checkBounds() const
{
    for (const declaration& c : list_)
    {
        if (!c.above.empty() && !find(c.above))
        {
            FatalErrorInFunction
                << "Coefficient " << c.name << " is bounded by "
                << c.above << ", which is not declared" << exit(FatalError);
        }
    }
}


const Foam::granularInput::coefficientList::declaration&
Foam::granularInput::coefficientList::lookup(const word& key) const
{
    const declaration* c = find(key);
    if (!c)
    {
        FatalErrorInFunction
            << "Coefficient " << key << " is read but not declared; declared: "
            << names() << exit(FatalError);
    }
    return *c;
}


Foam::granularInput::range
Foam::granularInput::coefficientList::allowedIn
(
    const dictionary& dict,
    const declaration& c
) const
{
    return c.above.empty() ? c.allowed : c.allowed.raisedTo(get(dict, c.above));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::granularInput::coefficientList::names() const
{
    wordList result(label(list_.size()));
    forAll(result, i)
    {
        result[i] = list_[i].name;
    }
    return result;
}


const Foam::granularInput::coefficientList::declaration*
Foam::granularInput::coefficientList::find(const word& key) const
{
    for (const declaration& c : list_)
    {
        if (c.name == key)
        {
            return &c;
        }
    }
    return nullptr;
}


Foam::scalar Foam::granularInput::coefficientList::get
(
    const dictionary& dict,
    const word& key
) const
{
    const declaration& c = lookup(key);

    const range allowed(allowedIn(dict, c));

    return granularInput::get(dict, c.name, c.dims, c.meaning, allowed);
}


Foam::scalar Foam::granularInput::coefficientList::get
(
    const dictionary& dict,
    const word& key,
    const string& of
) const
{
    const declaration& c = lookup(key);
    return granularInput::get
    (
        dict, c.name, c.dims, c.meaning + " " + of, allowedIn(dict, c)
    );
}


Foam::scalar Foam::granularInput::coefficientList::getOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt
) const
{
    const declaration& c = lookup(key);

    const range allowed(allowedIn(dict, c));

    return granularInput::getOrDefault
    (
        dict, c.name, c.dims, c.meaning, allowed, deflt
    );
}


Foam::scalar Foam::granularInput::coefficientList::getAs
(
    const dictionary& dict,
    const word& key,
    const word& entryKey
) const
{
    const declaration& c = lookup(key);
    return granularInput::get
    (
        dict, entryKey, c.dims, c.meaning, allowedIn(dict, c)
    );
}


void Foam::granularInput::coefficientList::check
(
    const dictionary& dict,
    const wordList& keys,
    const string& reader
) const
{
    for (const word& key : keys)
    {
        const declaration* c = find(key);
        if (!c || !dict.found(key, keyType::LITERAL))
        {
            continue;
        }

        // The bounding coefficient may be absent: only the model's own
        // reading makes it mandatory
        range allowed(c->allowed);
        if (!c->above.empty() && dict.found(c->above, keyType::LITERAL))
        {
            const declaration& bound = lookup(c->above);
            allowed = allowed.raisedTo
            (
                granularInput::get
                (
                    dict, bound.name, bound.dims,
                    reader + ", not selected: " + bound.meaning,
                    bound.allowed
                )
            );
        }

        granularInput::get
        (
            dict, c->name, c->dims,
            reader + ", not selected: " + c->meaning,
            allowed
        );
    }
}


// ************************************************************************* //
