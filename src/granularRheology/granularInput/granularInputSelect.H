/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Description
    Foam::granularInput::select: the run-time selector shared by the model
    families of the library (frictionLaw, regularisation). A missing keyword
    or an unknown name stops with a FatalIOError naming the file, the
    keyword and the valid names.

\*---------------------------------------------------------------------------*/

#ifndef granularInputSelect_H
#define granularInputSelect_H

#include "dictionary.H"
#include "autoPtr.H"
#include "error.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace granularInput
{

//- The Model named by keyword of dict, from Model's dictionary table
template<class Model>
autoPtr<Model> select(const dictionary& dict, const word& keyword)
{
    const auto& table = *Model::dictionaryConstructorTablePtr_;

    if (!dict.found(keyword, keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "Missing keyword '" << keyword << "' in dictionary "
            << dict.name() << nl << "    Valid " << keyword << " types: "
            << table.sortedToc() << exit(FatalIOError);
    }

    const word modelType(dict.get<word>(keyword));

    auto cstrIter = table.cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup(dict, keyword, modelType, table)
            << exit(FatalIOError);
    }

    return autoPtr<Model>(cstrIter()(dict));
}

} // End namespace granularInput
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
