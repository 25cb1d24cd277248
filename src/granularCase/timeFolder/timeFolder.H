/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Class
    Foam::timeFolder

Description
    One time folder of a case (or of a processor folder) as a restart sees
    it: complete, or what a killed writer left unfinished.

    OpenFOAM writes a time's files one after the other, straight into the
    folder (uniform/time first, the fields after it), and a file ends with
    its end divider
    \verbatim
        // ************************************************************************* //
    \endverbatim
    written last. A run killed while it writes leaves files that stop short
    of it, and files not yet made. So a folder is complete when
    - it holds the record of a complete write, uniform/writeComplete, the
      list of its files (writeGuard writes it once every file of the time,
      the function objects' outputs included, is on disk and whole), and
      every file the record lists. writeGuard also records the start time
      of every run: once a run of the solver started in a folder, a later
      time without a record was left unfinished. Where no time of the folder
      has a record (times written by another solver or by an older version),
      uniform/time and the required files (the fields the solver reads)
      stand in for the record;
    - each file present is whole: it starts with a FoamFile header and ends
      with the end divider (a compressed .gz file is read through instead);
      a restart's check (parse) also reads every dictionary and field
      (dimensions, internalField, boundaryField) as OpenFOAM does, binary
      lists included, and uniform/time's value, index and deltaT.

    The problems are short phrases, "p_rgh missing", "U truncated",
    "uniform/time unreadable (...)", for messages such as
    \verbatim
        time 4 is incomplete (p_rgh missing, U truncated)
    \endverbatim

Usage
    \verbatim
    const timeFolder folder(caseDir/"4");
    const List<string> problems(folder.problems(required, true, true));
    \endverbatim

See also
    Foam::restartTimes
    Foam::writeGuard

SourceFiles
    timeFolder.C

\*---------------------------------------------------------------------------*/

#ifndef timeFolder_H
#define timeFolder_H

#include "fileNameList.H"
#include "stringList.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class timeFolder Declaration
\*---------------------------------------------------------------------------*/

class timeFolder
{
    // Private Data

        //- The folder
        fileName path_;


    // Private Member Functions

        //- The files below the folder, relative to it, sorted; the record
        //  and the files of a record being written left out
        fileNameList files() const;

        //- What is wrong with the contents of one whole file: its
        //  dictionary (the part after the header) as OpenFOAM reads it
        static string contentProblem(const fileName& file);


public:

    // Static Data

        //- The record of a complete write, in the folder's uniform/
        static const word recordName;


    // Constructors

        //- The time folder at path
        explicit timeFolder(const fileName& path);


    // Member Functions

        //- The folder
        const fileName& path() const
        {
            return path_;
        }

        //- Whether the folder holds a record of a complete write
        bool recorded() const;

        //- The files of the record, relative to the folder (empty without
        //  a record, or with an unreadable one)
        fileNameList recordedFiles() const;

        //- What is wrong with the folder, a phrase a problem, empty when it
        //  is complete.
        //  required: files the folder must hold, relative to it, whether
        //      or not it has a record
        //  expectRecord: a folder without a record is incomplete
        //  parse: read every file through (a restart) rather than its
        //      header and end only (after a write)
        List<string> problems
        (
            const fileNameList& required,
            const bool expectRecord,
            const bool parse
        ) const;

        //- Write the record of a complete write, listing every file of the
        //  folder, once each is whole (its end): return the problems
        //  instead, writing no record, if one is not (checkWhole: the
        //  start time, which OpenFOAM has just read, is recorded as it is).
        //  The record is written beside its place and renamed into it, so
        //  that it is never seen half written.
        List<string> record(const bool checkWhole = true) const;


    // Static Member Functions

        //- What is wrong with one file, empty if nothing: "missing",
        //  "empty", "truncated", "unreadable (the reader's message)";
        //  parse: read it through
        static string fileProblem(const fileName& file, const bool parse);

        //- The problems as one phrase, "p_rgh missing, U truncated"
        static string join(const List<string>& problems);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
