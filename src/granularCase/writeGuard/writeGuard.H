/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Class
    Foam::writeGuard

Description
    The writes of a run, checked and recorded, so that a restart takes only
    complete times and resumes where the run was.

    - At a restart, the time value is that of the start time's uniform/time
      (written to 18 digits) rather than the folder's name (timePrecision
      digits): with writes every 0.1 s, time 0.3 is 0.30000000000000004 in
      the run that wrote it, and the steps after it, which hit the next
      write times, depend on the last digit.
    - write() is Time::write() checked: OpenFOAM's writers do not report a
      failed write (a full disk, a file-size limit), so every file of the
      written time is checked to end whole (timeFolder); a failed one stops
      the run with a message that names the files, the disk (device, mount
      point, free space) and the file-size limit if one is set, and says
      how to resume. The file-size limit's signal (SIGXFSZ), which kills a
      process without a word, is ignored so that the write fails instead.
    - record() writes the record of the last written time (timeFolder,
      uniform/writeComplete) once the function objects wrote theirs at the
      next Time::run(): a time folder without it is one a killed run left
      unfinished (restartTimes). A time written again has its record
      removed before. The start time is recorded as it is when it has no
      record (the initial conditions, or a time another solver wrote), so
      that from the first write on a time without a record is incomplete.
    - OpenFOAM's ascii writer stops the run with a FatalIOError naming the
      file when a stream fails, its binary writer goes on without a word:
      both end in the same message, with the disk.

    In parallel each rank checks and records its own processor folder; a
    failed write on one rank stops every rank.

Usage
    In a solver, after createTime.H:
    \verbatim
    writeGuard writes(runTime);

    while (runTime.run())
    {
        writes.record();        // the last write, function objects' too
        ...
        writes.write();         // instead of runTime.write()
    }
    writes.record();
    \endverbatim

See also
    Foam::timeFolder
    Foam::restartTimes

SourceFiles
    writeGuard.C

\*---------------------------------------------------------------------------*/

#ifndef writeGuard_H
#define writeGuard_H

#include "Time.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class writeGuard Declaration
\*---------------------------------------------------------------------------*/

class writeGuard
{
    // Private Data

        //- The run's time
        Time& runTime_;

        //- The time written and not yet recorded (empty if none)
        word unrecorded_;


    // Private Member Functions

        //- Stop every rank if a rank found problems with the time it wrote
        void stopOnProblems
        (
            const word& time,
            const List<string>& problems
        ) const;

        //- The disk that holds a folder: device, mount point, free space
        //  and the file-size limit if any, as one phrase
        static string disk(const fileName& dir);


public:

    // Constructors

        //- Guard the writes of runTime (at a restart: set its exact value)
        explicit writeGuard(Time& runTime);


    // Member Functions

        //- Time::write(), then the written time's files checked
        void write();

        //- Record the last written time as complete
        void record();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
