/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

#include "runProgress.H"

#include <cmath>
#include <iomanip>
#include <sstream>

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::runProgress::write(const scalar wall) const
{
    const scalar t = runTime_.value();
    const scalar endTime = runTime_.endTime().value();
    const scalar span = endTime - startTime_;
    const scalar done = t - startTime_;

    // Rounded down to a tenth: 100.0 % only once the run is done
    const scalar percent =
        span > 0 ? std::floor(1000*min(done/span, scalar(1)))/10 : 100;

    // Formatted here, not with Info's flags, which every later output of
    // the log would keep
    std::ostringstream os;
    os << std::fixed
        << "Progress: t = " << runTime_.timeName()
        << " of " << Time::timeName(endTime) << " s ("
        << std::setprecision(1) << percent << " %), wall " << wall << " s, ";

    if (done > 0 && wall > 0)
    {
        const scalar left = max(span - done, scalar(0))*wall/done;
        os << "about " << std::setprecision(0) << left << " s left";
    }
    else
    {
        os << "time left unknown";
    }

    Info<< os.str().c_str() << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::runProgress::runProgress(const Time& runTime, const scalar interval)
:
    runTime_(runTime),
    interval_(interval),
    startTime_(runTime.value()),
    clock_(),
    lastLine_(0)
{
    write(0);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::runProgress::update()
{
    const scalar wall = clock_.elapsedTime();

    // The test of Time::run for the end of the run
    const bool last =
        runTime_.value()
     >= runTime_.endTime().value() - 0.5*runTime_.deltaTValue();

    if (last || wall - lastLine_ >= interval_)
    {
        write(wall);
        lastLine_ = wall;
    }
}


// ************************************************************************* //
