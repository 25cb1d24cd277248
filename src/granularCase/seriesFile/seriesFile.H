/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Class
    Foam::seriesFile

Description
    A time-series file of postProcessing/<name>/<startTime>/, named as
    OpenFOAM's function objects name theirs (functionObjects::writeFile), so
    that a restart keeps the series of the runs before it: a run that starts
    from a time whose folder already holds <file>.dat (an earlier run from
    the same time, killed before its next write) writes <file>_<time>.dat
    beside it instead of overwriting it. The readers of the series
    (granular_validation.core.foamio.read_time_series) join the files of every
    start time, a later run's rows replacing the earlier ones from its
    first time on.

Usage
    \verbatim
    autoPtr<OFstream> file(seriesFile::New(runTime, "granularDiagnostics", "courant.dat"));
    \endverbatim

See also
    Foam::functionObjects::writeFile

SourceFiles
    seriesFile.C

\*---------------------------------------------------------------------------*/

#ifndef seriesFile_H
#define seriesFile_H

#include "Time.H"
#include "OFstream.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class seriesFile Declaration
\*---------------------------------------------------------------------------*/

class seriesFile
{
public:

    // Static Member Functions

        //- The file (with its extension) of the series of name
        //  for the run of runTime, on the master (null elsewhere)
        static autoPtr<OFstream> New
        (
            const Time& runTime,
            const word& name,
            const word& file
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
