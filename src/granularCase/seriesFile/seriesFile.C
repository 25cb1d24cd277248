/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

#include "seriesFile.H"
#include "OSspecific.H"
#include "Pstream.H"

// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

Foam::autoPtr<Foam::OFstream> Foam::seriesFile::New
(
    const Time& runTime,
    const word& name,
    const word& file
)
{
    if (!Pstream::master())
    {
        return nullptr;
    }

    const word timeName(runTime.timeName());
    const fileName dir
    (
        runTime.rootPath()/runTime.globalCaseName()/"postProcessing"/name
       /timeName
    );
    mkDir(dir);

    fileName path(dir/file);
    if (isFile(path))
    {
        const fileName plain(file);
        path = dir/(plain.lessExt() + "_" + timeName);
        if (plain.hasExt())
        {
            path = path + "." + plain.ext();
        }
    }

    return autoPtr<OFstream>::New(path);
}


// ************************************************************************* //
