/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

#include "writeGuard.H"
#include "timeFolder.H"
#include "IFstream.H"
#include "IStringStream.H"
#include "Pstream.H"
#include "OSspecific.H"

#include <csignal>
#include <cstdlib>
#include <iostream>
#include <fstream>
#include <string>
#include <sys/resource.h>
#include <sys/statvfs.h>

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::string Foam::writeGuard::disk(const fileName& dir)
{
    const std::string path(dir.isAbsolute() ? dir : cwd()/dir);

    // The mount of the longest mount point that holds the folder
    std::string device("?"), mountPoint("/");
    std::ifstream mounts("/proc/self/mounts");
    std::string dev, point, rest;
    while (mounts >> dev >> point && std::getline(mounts, rest))
    {
        const bool holds =
            path.compare(0, point.size(), point) == 0
         && (
                path.size() == point.size() || point == "/"
             || path[point.size()] == '/'
            );
        if (holds && point.size() >= mountPoint.size())
        {
            device = dev;
            mountPoint = point;
        }
    }

    string result("disk " + device + " mounted on " + mountPoint);

    struct statvfs fs;
    if (statvfs(path.c_str(), &fs) == 0)
    {
        const double unit = fs.f_frsize;
        result +=
            ": " + Foam::name(label(unit*fs.f_bavail/1048576)) + " MiB free of "
          + Foam::name(label(unit*fs.f_blocks/1048576)) + " MiB";
    }

    struct rlimit limit;
    if
    (
        getrlimit(RLIMIT_FSIZE, &limit) == 0
     && limit.rlim_cur != RLIM_INFINITY
    )
    {
        result +=
            "; file-size limit (ulimit -f) "
          + Foam::name(label(limit.rlim_cur/1024)) + " KiB";
    }

    return result;
}


void Foam::writeGuard::stopOnProblems
(
    const word& time,
    const List<string>& problems
) const
{
    if (!returnReduce(problems.size(), sumOp<label>()))
    {
        return;
    }

    List<string> byRank(Pstream::nProcs());
    byRank[Pstream::myProcNo()] =
        problems.empty()
      ? string()
      : timeFolder::join(problems) + " in " + runTime_.path()/time
      + " (" + disk(runTime_.path()) + ")";
    Pstream::gatherList(byRank);

    string what;
    forAll(byRank, rank)
    {
        if (!byRank[rank].empty())
        {
            what +=
                (Pstream::parRun() ? "    processor" + Foam::name(rank) + ": " : "    ")
              + byRank[rank] + "\n";
        }
    }

    const std::string message
    (
        "Could not write time " + time + ":\n" + what
      + "    The disk is full or a file-size limit was reached. Free space"
        " (or raise the limit), then run again: the run resumes from the"
        " latest complete time, and time " + time + " is moved aside."
    );

    // The log may be on the full disk too: OpenFOAM's error stream then
    // fails in the middle of the message and reports that failure through
    // itself again, until the stack overflows (a segmentation fault instead
    // of exit 1). The message goes out through the C++ streams, which only
    // fail, and the run stops as FatalError stops it
    if (Pstream::master())
    {
        std::cout.flush();
        std::cout
            << "\n\n--> FOAM FATAL ERROR: \n" << message
            << "\n\n    From function void Foam::writeGuard::stopOnProblems"
            << "\n\nFOAM exiting\n\n" << std::flush;
        if (!std::cout.good())
        {
            std::cerr << "\n--> FOAM FATAL ERROR: \n" << message << '\n'
                << std::flush;
        }
    }
    if (Pstream::parRun())
    {
        Pstream::exit(1);
    }
    std::exit(1);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::writeGuard::writeGuard(Time& runTime)
:
    runTime_(runTime)
{
    // Beyond the file-size limit a write then fails, which write() reports,
    // instead of the signal's default action, a kill without a message
    std::signal(SIGXFSZ, SIG_IGN);

    const fileName timeFile(runTime_.timePath()/"uniform"/"time");
    if (isFile(timeFile))
    {
        IFstream is(timeFile);
        const dictionary timeDict(is);
        scalar exact;
        if
        (
            timeDict.readIfPresent("value", exact)
         && runTime_.timeName(exact) == runTime_.timeName()
        )
        {
            runTime_.setTime(exact, runTime_.timeIndex());
        }
    }

    // The start time recorded as it is, if it has no record (the initial
    // conditions, or a time written otherwise): from now on this folder's
    // times are recorded, and one without a record is incomplete
    const timeFolder start(runTime_.timePath());

    // decomposePar links a processor's uniform/ to the case's: a folder of
    // its own first, so that each rank records its own time
    const fileName uniform(start.path()/"uniform");
    if (type(uniform, false) == fileName::LINK)
    {
        const fileName copy(uniform + ".copy");
        if (!cp(uniform, copy) || !rm(uniform) || !mv(copy, uniform))
        {
            Info<< "Could not replace the link " << uniform << " by a copy of"
                << " its folder: the start time is not recorded" << endl;
            return;
        }
    }

    if (isDir(start.path()) && !start.recorded())
    {
        const List<string> problems(start.record(false));
        if (problems.size())
        {
            Info<< "Could not record the start time " << runTime_.timeName()
                << " (" << timeFolder::join(problems).c_str() << "): a"
                << " restart then also takes a time without a record" << endl;
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::writeGuard::write()
{
    if (runTime_.writeTime())
    {
        // A time written again (a write at a time already written) is not
        // complete until it is recorded again
        rm(runTime_.timePath()/"uniform"/timeFolder::recordName);
    }

    // OpenFOAM's ascii writer stops on a stream that failed (a FatalIOError
    // naming the file, not the cause), its binary writer does not: both are
    // reported below, with the disk
    bool written = false;
    string failure;
    {
        const bool throwing = FatalIOError.throwExceptions(true);
        const bool throwingError = FatalError.throwExceptions(true);
        try
        {
            written = runTime_.write();
        }
        catch (Foam::error& err)
        {
            FatalIOError.throwExceptions(throwing);
            FatalError.throwExceptions(throwingError);
            failure = err.message();
            failure = failure.substr(0, failure.find('\n'));
            if (failure.find("error in IOstream") == std::string::npos)
            {
                // Not a failed stream: OpenFOAM's own error, as it is
                err.exit();
            }
        }
        FatalIOError.throwExceptions(throwing);
        FatalError.throwExceptions(throwingError);
    }

    if (runTime_.writeTime())
    {
        unrecorded_ = runTime_.timeName();

        List<string> problems
        (
            timeFolder(runTime_.timePath()).problems(fileNameList(), false, false)
        );
        if (!failure.empty())
        {
            problems.append("the writer stopped: " + failure);
        }
        else if (!written && problems.empty())
        {
            problems.append("a file not written");
        }
        stopOnProblems(unrecorded_, problems);
    }
}


void Foam::writeGuard::record()
{
    if (unrecorded_.empty())
    {
        return;
    }
    const word time(unrecorded_);
    unrecorded_.clear();

    const fileName dir(runTime_.path()/time);
    stopOnProblems
    (
        time,
        isDir(dir) ? timeFolder(dir).record() : List<string>({"folder missing"})
    );
}


// ************************************************************************* //
