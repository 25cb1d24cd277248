/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class EnumType>
EnumType Foam::granularInputChecks::getEnumOrDefault
(
    const dictionary& dict,
    const word& key,
    const string& meaning,
    const Enum<EnumType>& names,
    const EnumType deflt
)
{
    return names.get
    (
        getChoiceOrDefault(dict, key, meaning, names.toc(), names[deflt])
    );
}


template<class Table>
Foam::wordList Foam::granularInputChecks::tableNames(const Table* table)
{
    return table ? table->sortedToc() : wordList();
}


// ************************************************************************* //
