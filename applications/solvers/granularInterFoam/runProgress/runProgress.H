/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Class
    Foam::runProgress

Description
    The progress of a run in the log, one line every progressInterval
    seconds of wall time (constant/granularProperties, see granularControls;
    0 for every time step), at the start and after the last step:
    \verbatim
    Progress: t = 0.5 of 8 s (6.2 %), wall 1.2 s, about 17 s left
    \endverbatim
    The share (rounded down to a tenth of a percent) is that of the
    simulated time of this run (from the time it started at, a restart
    included), the wall time that of its time loop;
    the time left is the simulated time left at the mean rate of the run so
    far (simulated time per wall second), "unknown" before the first step.

    It reads the clock and writes to the log only: no field or time step
    depends on it. PyFoam plots it with the project's etc/customRegexp.

Usage
    \verbatim
    runProgress progress(runTime, controls.progressInterval());
    while (runTime.run())
    {
        ...
        progress.update();
    }
    \endverbatim

SourceFiles
    runProgress.C

\*---------------------------------------------------------------------------*/

#ifndef runProgress_H
#define runProgress_H

#include "Time.H"
#include "clockTime.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class runProgress Declaration
\*---------------------------------------------------------------------------*/

class runProgress
{
    // Private Data

        const Time& runTime_;

        //- Wall time between lines [s]; 0: every update
        const scalar interval_;

        //- Simulated time the run started at [s]
        const scalar startTime_;

        //- Wall clock of the time loop
        clockTime clock_;

        //- Wall time of the last line [s]
        scalar lastLine_;


    // Private Member Functions

        //- Write the line for the current time, at wall time wall
        void write(const scalar wall) const;


public:

    // Constructors

        //- Write the first line; interval in seconds of wall time
        runProgress(const Time& runTime, const scalar interval);

        //- No copy construct
        runProgress(const runProgress&) = delete;

        //- No copy assignment
        void operator=(const runProgress&) = delete;


    // Member Functions

        //- After a time step: a line when interval has passed since the
        //  last one, or when this was the last step
        void update();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
