/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Application
    granularCheckCase

Group
    grpPreProcessingUtilities

Description
    Checks the case files of granularInterFoam before anything else runs:
    system/controlDict, system/fvSolution, constant/transportProperties,
    constant/g and constant/granularProperties, with the solver's own
    start-up checks (granularInputChecks, granularControls). It constructs
    no Time and reads no mesh, so that it can run before blockMesh: every
    OpenFOAM utility constructs a Time from controlDict first, and some bad
    entries of it (libs -1, writePrecision 0) stop them with messages that
    name no keyword. It also checks the names OpenFOAM looks up in its
    run-time selection tables only deep in the run (the linear solvers,
    preconditioners and smoothers, the function objects' types, set writers
    and interpolation schemes), with the libraries of controlDict's libs
    entries loaded, and that application names a program (the tutorials'
    Allrun runs it).

    Exits 0 when every check passes; otherwise with the FatalIOError of the
    first bad entry, which names the file, the keyword and the allowed range
    (and system/caseSettings where the value is a $variable of it).

    The checks that need the mesh (the slope driving against the cyclic
    patch pairs) are made by granularInterFoam at start-up.

    With -schema, it writes the input rules instead, as JSON (inputSchema):
    every scalar entry these checks and the rheology library declare, with
    its range, and every selection with its words. scripts/input-rules
    generates the harness's caseSettings schema, the entries a restart may
    change and the ranges of doc/parameters.md from it.

Usage
    \verbatim
    granularCheckCase [-case dir]
    granularCheckCase -schema FILE
    \endverbatim

See also
    Foam::granularInputChecks
    Foam::inputSchema

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "granularInputChecks.H"
#include "inputSchema.H"
#include "OFstream.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Check the case files of granularInterFoam (controlDict, fvSolution,"
        " transportProperties, g, granularProperties) without a mesh"
    );
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addOption
    (
        "schema",
        "file",
        "Write the input rules as JSON to the file (- for the standard"
        " output) and check no case"
    );

    #include "setRootCase.H"

    fileName schemaFile;
    if (args.readIfPresent("schema", schemaFile))
    {
        const inputSchema rules;
        if (schemaFile == "-")
        {
            rules.write(Info());
        }
        else
        {
            OFstream os(schemaFile);
            if (!os.good())
            {
                FatalErrorInFunction
                    << "Cannot write the input rules to " << schemaFile
                    << exit(FatalError);
            }
            rules.write(os);
        }
        return 0;
    }

    const fileName caseDir(args.rootPath()/args.globalCaseName());

    granularInputChecks::checkCase(caseDir);

    // Not among the solver's checks: it never uses the entry
    granularInputChecks::checkApplication
    (
        granularInputChecks::readCaseFile(caseDir, "system/controlDict")
    );

    Info<< "granularCheckCase: the case files of " << caseDir
        << " pass the checks of granularInterFoam" << nl << endl;

    return 0;
}


// ************************************************************************* //
