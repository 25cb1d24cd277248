/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Class
    Foam::writeTimeStep

Description
    The time step adjusted to reach the write times (writeControl
    adjustableRunTime) and the output times of the function objects with
    writeControl adjustableRunTime, by OpenFOAM's rules (Time::adjustDeltaT,
    functionObjects::timeControl::adjustTimeStep), with the times counted
    from time 0 instead of from the start time of the run.

    OpenFOAM counts them from the start time: the time to the next write is
    \verbatim
        (index + 1) interval - (t - startTime)
    \endverbatim
    and a step of n equal steps to it is taken, every step. A run restarted
    from 0.3 with writes every 0.1 s computes 0.1 - (t - 0.3) where the run
    that wrote 0.3 computed 0.4 - t: the two differ in their last digit, and
    so do every step and field after the restart. Counted from 0, for a
    start time that is itself on the schedule, the numbers are the same
    whatever time the run was restarted from (with the start time value
    read exactly, see writeGuard), and for a run from 0 they are OpenFOAM's
    own (writeControl and writeInterval read with Time's defaults and its
    older name writeFrequency; a writeInterval changed during the run
    rescales the index as Time does; a function object's changed interval
    is counted afresh from the time reached). Elsewhere (a start off the
    schedule, a function object with a time window, a trigger or
    deltaTCoeff, or OpenFOAM's setTimeStep function object) OpenFOAM's
    adjustment is used as it is.

    The step-rise and -fall limits are OpenFOAM's: at most twice and at
    least a fifth of the step for the write times, twice and a half for a
    function object, which adjusts within nStepsToStartTimeChange (3) steps
    of its output time.

Usage
    Instead of runTime.setDeltaT(deltaT) in the time loop:
    \verbatim
    writeTimeStep steps;
    ...
    steps.set(runTime, deltaT);
    \endverbatim

See also
    Foam::writeGuard
    Foam::Time

SourceFiles
    writeTimeStep.C

\*---------------------------------------------------------------------------*/

#ifndef writeTimeStep_H
#define writeTimeStep_H

#include "Time.H"
#include "HashTable.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class writeTimeStep Declaration
\*---------------------------------------------------------------------------*/

class writeTimeStep
{
    // Private Data

        //- The index of the latest write time, from time 0
        label writeIndex_;

        //- The write interval it counts
        scalar writeInterval_;

        //- The index of the latest output time of each function object
        HashTable<label, word> outputIndex_;

        //- The output interval each counts
        HashTable<scalar, word> outputInterval_;


    // Private Member Functions

        //- Whether a start time is a time of a schedule of interval
        static bool onSchedule(const scalar startTime, const scalar interval);

        //- The step that reaches a time timeToNext ahead in whole steps
        //  from deltaT, OpenFOAM's way (at most twice deltaT, at least fall
        //  times it)
        static scalar reach
        (
            const scalar timeToNext,
            const scalar deltaT,
            const scalar fall
        );

        //- The index of the latest time of a schedule reached, the running
        //  maximum that Time and timeControl keep
        static label reached
        (
            const Time& runTime,
            const scalar interval,
            label& index
        );

        //- The function objects' adjustments, in their order
        void adjustForFunctionObjects(Time& runTime);


public:

    // Constructors

        //- Construct with nothing reached yet
        writeTimeStep();


    // Member Functions

        //- Set the next time step of runTime from the step the limits ask
        void set(Time& runTime, const scalar deltaT);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
