/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

#include "restartTimes.H"
#include "timeFolder.H"
#include "IFstream.H"
#include "dictionary.H"
#include "HashTable.H"
#include "HashSet.H"
#include "Pstream.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * * Local Functions  * * * * * * * * * * * * * //

namespace
{

// Whether any time of a folder holds a record: its writes are recorded
// (writeGuard records the start time of every run, the initial one too)
bool anyRecorded(const Foam::fileName& dir, const Foam::instantList& times)
{
    for (Foam::label i = 0; i < times.size(); ++i)
    {
        if (Foam::timeFolder(dir/times[i].name()).recorded())
        {
            return true;
        }
    }
    return false;
}

} // End anonymous namespace


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::instantList Foam::restartTimes::times(const fileName& dir)
{
    DynamicList<instant> result;
    for
    (
        const fileName& name
      : readDir(dir, fileName::DIRECTORY, false, true)
    )
    {
        scalar value;
        if (readScalar(name, value))
        {
            result.append(instant(value, name));
        }
    }
    Foam::sort(result, instant::less());
    return instantList(std::move(result));
}


Foam::fileName Foam::restartTimes::moveAside
(
    const fileName& dir,
    const word& time
)
{
    fileName aside(time + ".incomplete");
    for (label n = 2; exists(dir/aside, false, false); ++n)
    {
        aside = time + ".incomplete." + Foam::name(n);
    }
    if (!mv(dir/time, dir/aside))
    {
        FatalErrorInFunction
            << "Cannot move the incomplete time folder " << dir/time
            << " to " << dir/aside << ": check the permissions and the free"
            << " space of " << dir << exit(FatalError);
    }
    return aside;
}


void Foam::restartTimes::checkReconstructed
(
    const fileName& caseDir,
    const fileNameList& required
)
{
    const instantList all(times(caseDir));
    const bool expectRecord = anyRecorded(caseDir, all);

    for (label i = all.size() - 1; i > 0; --i)
    {
        const List<string> problems
        (
            timeFolder(caseDir/all[i].name()).problems
            (
                required, expectRecord, true
            )
        );
        if (problems.empty())
        {
            return;
        }
        const fileName aside(moveAside(caseDir, all[i].name()));
        Info<< "Restart: the reconstructed time " << all[i].name()
            << " of the case folder is incomplete ("
            << timeFolder::join(problems).c_str() << "): moved to " << aside.c_str()
            << " (reconstructPar -newTimes makes it again)" << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::restartTimes::prepare
(
    const argList& args,
    const wordList& required
)
{
    const fileName caseDir(args.rootPath()/args.globalCaseName());
    const fileName dir(args.path());
    fileNameList requiredFiles(required.size());
    forAll(required, i)
    {
        requiredFiles[i] = required[i];
    }

    IFstream controlDictFile(caseDir/"system"/"controlDict");
    const dictionary controlDict(controlDictFile);
    const word startFrom
    (
        controlDict.getOrDefault<word>("startFrom", "latestTime")
    );

    const instantList all(times(dir));
    const bool expectRecord = anyRecorded(dir, all);
    const bool master = Pstream::master();

    // The problems of one time of this folder, each checked once
    HashTable<List<string>, word> checked;
    const auto problemsOf = [&](const word& time) -> const List<string>&
    {
        if (!checked.found(time))
        {
            checked.set
            (
                time,
                timeFolder(dir/time).problems(requiredFiles, expectRecord, true)
            );
        }
        return checked[time];
    };

    // Times per rank, in order of the ranks, for the master's messages
    const auto gatherByRank = [](const HashTable<string, word>& mine)
    {
        List<HashTable<string, word>> all(Pstream::nProcs());
        all[Pstream::myProcNo()] = mine;
        Pstream::gatherList(all);
        return all;
    };

    if (startFrom != "latestTime")
    {
        // The time asked for: the user's to change, so nothing is moved
        word time;
        if (startFrom == "firstTime")
        {
            if (all.size())
            {
                time = all.first().name();
            }
        }
        else
        {
            const scalar startTime
            (
                controlDict.getOrDefault<scalar>("startTime", 0)
            );
            for (const instant& t : all)
            {
                if (t.equal(startTime))
                {
                    time = t.name();
                }
            }
        }

        HashTable<string, word> mine;
        if (!time.empty() && time != all.first().name())
        {
            const string problems(timeFolder::join(problemsOf(time)));
            if (!problems.empty())
            {
                mine.set(time, problems);
            }
        }
        const List<HashTable<string, word>> byRank(gatherByRank(mine));
        if (returnReduce(mine.size(), sumOp<label>()))
        {
            string why;
            forAll(byRank, rank)
            {
                forAllConstIters(byRank[rank], iter)
                {
                    why += (why.empty() ? "" : "; ")
                      + (
                            Pstream::parRun()
                          ? "processor" + Foam::name(rank) + ": "
                          : ""
                        )
                      + iter.val();
                }
            }
            FatalErrorInFunction
                << "The start time " << time << " (startFrom " << startFrom
                << " in " << caseDir/"system"/"controlDict" << ") is"
                << " incomplete (" << why.c_str() << ")" << nl
                << "    It was left unfinished by a killed run or a full disk."
                << " Start from latestTime (the latest complete time is then"
                << " taken and the later ones are moved aside), or move "
                << time << " aside." << exit(FatalError);
        }
        return;
    }

    if (Pstream::parRun() && master)
    {
        checkReconstructed(caseDir, requiredFiles);
    }

    if
    (
        !returnReduce(all.size() > 1, orOp<bool>())
     || !returnReduce(all.size() > 0, andOp<bool>())
    )
    {
        // A first start (nothing but the initial conditions), or a folder
        // without a time, for OpenFOAM to refuse
        return;
    }

    // The latest complete time of this folder at or before bound (the first
    // time, the initial conditions, if none; -VGREAT if even that is later)
    const auto latestComplete = [&](const scalar bound)
    {
        for (label i = all.size() - 1; i > 0; --i)
        {
            if (all[i].value() <= bound && problemsOf(all[i].name()).empty())
            {
                return all[i].value();
            }
        }
        return all.first().value() <= bound ? all.first().value() : -VGREAT;
    };

    // The latest time complete on every rank: each round lowers the bound to
    // the smallest latest time of a rank, until every rank has it
    scalar bound = VGREAT;
    scalar start = VGREAT;
    while (true)
    {
        const scalar mine = latestComplete(bound);
        start = returnReduce(mine, minOp<scalar>());
        if (start == -VGREAT)
        {
            FatalErrorInFunction
                << "The processor folders of " << caseDir << " have no time"
                << " in common to start from: decompose the case again"
                << exit(FatalError);
        }
        if (returnReduce(mine == start, andOp<bool>()))
        {
            break;
        }
        bound = start;
    }

    // Every later time moved aside, with what was wrong with it here
    HashTable<string, word> moved;
    HashTable<word, word> movedTo;
    for (label i = 1; i < all.size(); ++i)
    {
        if (all[i].value() > start)
        {
            const word& time = all[i].name();
            moved.set
            (
                time,
                checked.found(time) ? timeFolder::join(checked[time]) : string()
            );
            movedTo.set(time, moveAside(dir, time));
        }
    }

    const List<HashTable<string, word>> byRank(gatherByRank(moved));
    List<HashTable<word, word>> asideByRank(Pstream::nProcs());
    asideByRank[Pstream::myProcNo()] = movedTo;
    Pstream::gatherList(asideByRank);

    if (!master)
    {
        return;
    }

    // The moved times, in order, with the problems of each rank
    DynamicList<instant> movedTimes;
    wordHashSet seen;
    forAll(byRank, rank)
    {
        forAllConstIters(byRank[rank], iter)
        {
            if (seen.insert(iter.key()))
            {
                movedTimes.append(instant(readScalar(iter.key()), iter.key()));
            }
        }
    }
    Foam::sort(movedTimes, instant::less());

    for (const instant& t : movedTimes)
    {
        const word& time = t.name();
        string why;
        word aside;
        forAll(byRank, rank)
        {
            const string prefix
            (
                Pstream::parRun() ? "processor" + Foam::name(rank) + ": " : ""
            );
            string problems;
            if (!byRank[rank].found(time))
            {
                problems = "folder missing";
            }
            else
            {
                problems = byRank[rank][time];
                aside = asideByRank[rank][time];
            }
            if (!problems.empty())
            {
                why += (why.empty() ? "" : "; ") + prefix + problems;
            }
        }
        if (why.empty())
        {
            why = "a later time of the run was incomplete";
        }
        Info<< "Restart: time " << time << " is incomplete (" << why.c_str()
            << "): moved to " << (Pstream::parRun() ? "processor*/" : "")
            << aside << endl;
    }

    if (movedTimes.size())
    {
        word startName;
        for (const instant& t : all)
        {
            if (t.value() == start)
            {
                startName = t.name();
            }
        }
        if (startName == all.first().name())
        {
            Info<< "Restart: no complete time after the initial one:"
                << " starting again from " << startName << nl << endl;
        }
        else
        {
            Info<< "Restart: resuming from " << startName << nl << endl;
        }
    }
}


// ************************************************************************* //
