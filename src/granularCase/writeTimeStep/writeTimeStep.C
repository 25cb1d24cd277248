/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

#include "writeTimeStep.H"
#include "timeControlFunctionObject.H"

// * * * * * * * * * * * * * * * Local Functions  * * * * * * * * * * * * * //

namespace
{

// The function object whose output times are counted here: one of
// writeControl adjustableRunTime without a time window, a trigger or
// deltaTCoeff, wrapping no fo of its own that sets the step
const Foam::functionObjects::timeControl* countedHere
(
    const Foam::functionObject& fo
)
{
    const auto* tc = dynamic_cast<const Foam::functionObjects::timeControl*>(&fo);
    if
    (
        !tc
     || tc->writeControl().control()
     != Foam::timeControl::ocAdjustableRunTime
     || tc->filter().type() == "setTimeStep"
    )
    {
        return nullptr;
    }
    for (const char* key : {"deltaTCoeff", "timeStart", "timeEnd", "triggerStart"})
    {
        if (tc->dict().found(key))
        {
            return nullptr;
        }
    }
    return tc;
}

} // End anonymous namespace


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

bool Foam::writeTimeStep::onSchedule
(
    const scalar startTime,
    const scalar interval
)
{
    const scalar index = startTime/interval;
    return mag(index - std::round(index)) < 1e-6;
}


Foam::scalar Foam::writeTimeStep::reach
(
    const scalar timeToNext,
    const scalar deltaT,
    const scalar fall
)
{
    // A whole number of equal steps (at least one), the rise to at most twice
    // the step, the fall to at least fall times it
    const label nSteps = max(1, round(timeToNext/deltaT));
    const scalar newDeltaT = timeToNext/nSteps;
    return
        newDeltaT >= deltaT
      ? min(newDeltaT, 2*deltaT)
      : max(newDeltaT, fall*deltaT);
}


Foam::label Foam::writeTimeStep::reached
(
    const Time& runTime,
    const scalar interval,
    label& index
)
{
    // Time::operator++ and timeControl::execute, with their start time 0
    index = max
    (
        index,
        label((runTime.value() + 0.5*runTime.deltaTValue())/interval)
    );
    return index;
}


void Foam::writeTimeStep::adjustForFunctionObjects(Time& runTime)
{
    functionObjectList& fos = runTime.functionObjects();
    if (!fos.status())
    {
        return;
    }

    const scalar startTime = runTime.startTime().value();

    for (label i = 0; i < fos.size(); ++i)
    {
        const functionObjects::timeControl* tc = countedHere(fos[i]);
        if (!tc || !onSchedule(startTime, tc->writeControl().interval()))
        {
            fos[i].adjustTimeStep();
            continue;
        }

        // timeControl::adjustTimeStep, by default (no deltaTCoeff)
        const scalar interval = tc->writeControl().interval();
        scalar timeToNextWrite =
            (outputIndex_[tc->name()] + 1)*interval - runTime.value();
        if (timeToNextWrite <= 0.0)
        {
            timeToNextWrite = interval;
        }

        scalar deltaT = runTime.deltaTValue();
        const scalar nSteps = timeToNextWrite/deltaT;
        const label nStepsToStartTimeChange =
            tc->dict().getOrDefault<label>("nStepsToStartTimeChange", 3);

        if (nSteps < labelMax && nSteps < nStepsToStartTimeChange)
        {
            runTime.setDeltaT(reach(timeToNextWrite, deltaT, 0.5), false);
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::writeTimeStep::writeTimeStep()
:
    writeIndex_(-1),
    writeInterval_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::writeTimeStep::set(Time& runTime, const scalar deltaT)
{
    // Time::readDict's entries and defaults
    const dictionary& controlDict = runTime.controlDict();
    const scalar startTime = runTime.startTime().value();
    const bool adjustable =
        Time::writeControlNames.getOrDefault
        (
            "writeControl", controlDict, Time::writeControls::wcTimeStep
        )
     == Time::writeControls::wcAdjustableRunTime;
    scalar writeInterval = 0;
    if (adjustable && !controlDict.readIfPresent("writeInterval", writeInterval))
    {
        controlDict.readEntry("writeFrequency", writeInterval);
    }

    if (adjustable && !onSchedule(startTime, writeInterval))
    {
        // OpenFOAM's adjustments, counted from the start time
        runTime.setDeltaT(deltaT);
        return;
    }

    // The indices reached, from the step just taken, before it changes
    const functionObjectList& fos = runTime.functionObjects();
    for (label i = 0; i < fos.size(); ++i)
    {
        const functionObjects::timeControl* tc = countedHere(fos[i]);
        if (tc)
        {
            // An interval changed: counted afresh from the time reached
            const scalar interval = tc->writeControl().interval();
            if (outputInterval_.lookup(tc->name(), interval) != interval)
            {
                outputIndex_.erase(tc->name());
            }
            outputInterval_.set(tc->name(), interval);
            if (!outputIndex_.found(tc->name()))
            {
                outputIndex_.set(tc->name(), -1);
            }
            reached(runTime, interval, outputIndex_[tc->name()]);
        }
    }

    scalar step = deltaT;
    if (adjustable)
    {
        // A writeInterval changed while the run goes (runTimeModifiable):
        // the index in units of the new one, as Time::readDict rescales it
        if (writeIndex_ >= 0 && writeInterval != writeInterval_)
        {
            writeIndex_ = label(writeIndex_*writeInterval_/writeInterval);
        }
        writeInterval_ = writeInterval;

        const scalar t = runTime.value();
        reached(runTime, writeInterval, writeIndex_);

        // Time::adjustDeltaT
        const scalar timeToNextWrite =
            max(0.0, (writeIndex_ + 1)*writeInterval - t);
        if (timeToNextWrite/step < labelMax)
        {
            step = reach(timeToNextWrite, step, 0.2);
        }
    }

    runTime.setDeltaT(step, false);
    adjustForFunctionObjects(runTime);
}


// ************************************************************************* //
