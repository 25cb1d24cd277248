/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Class
    Foam::restartTimes

Description
    Before a run starts (before Time reads uniform/time): the time it starts
    from is complete, on every rank.

    With startFrom latestTime (a restart), the latest time folder that is
    complete (timeFolder, every file whole and read through) is the start;
    every later one, left unfinished by a killed run, a full disk or a
    killed writer, is moved aside, not deleted, to <time>.incomplete
    (<time>.incomplete.2 if that exists), which OpenFOAM does not take for a
    time, with a message that says why:
    \verbatim
        Restart: time 4 is incomplete (p_rgh missing, U truncated): moved
        to 4.incomplete; resuming from 3
    \endverbatim
    In parallel each rank checks its processor folder and the start is the
    latest time complete on every rank: a time incomplete or absent on one
    rank is moved aside on all. The master also checks the reconstructed
    times of the case folder (reconstructPar's, which reconstructPar
    -newTimes does not redo while they exist): an incomplete one is moved
    aside there too.

    The first time folder (the initial conditions, 0) is the user's input:
    it is never moved. With startFrom startTime or firstTime the time asked
    for is checked and, if incomplete, the run stops naming what is wrong;
    nothing is moved.

    A time must hold the required files (the fields the solver reads, the
    caller's list) and uniform/time, and, once any time of its folder holds
    a record of a complete write (writeGuard records every write and the
    start time of every run), a record and every file it lists; every file
    must read through (timeFolder).

Usage
    In a solver, after argList and before createTime.H:
    \verbatim
    restartTimes::prepare(args, {"U", "p_rgh", "alpha.grains"});
    \endverbatim

See also
    Foam::timeFolder
    Foam::writeGuard

SourceFiles
    restartTimes.C

\*---------------------------------------------------------------------------*/

#ifndef restartTimes_H
#define restartTimes_H

#include "argList.H"
#include "instantList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class restartTimes Declaration
\*---------------------------------------------------------------------------*/

class restartTimes
{
    // Private Member Functions

        //- The time folders of dir (names that read as numbers), by value
        static instantList times(const fileName& dir);

        //- Move the folder of a time aside: the name it got
        static fileName moveAside(const fileName& dir, const word& time);

        //- The master's check of the reconstructed times of a parallel case
        static void checkReconstructed
        (
            const fileName& caseDir,
            const fileNameList& required
        );


public:

    // Static Member Functions

        //- Make the start time of the run complete (see Description).
        //  required: the files every time must hold (the solver's fields)
        static void prepare
        (
            const argList& args,
            const wordList& required
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
