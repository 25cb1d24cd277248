/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

#include "timeFolder.H"
#include "IFstream.H"
#include "OFstream.H"
#include "OStringStream.H"
#include "IOobject.H"
#include "dictionary.H"
#include "HashSet.H"
#include "OSspecific.H"
#include "stringOps.H"

#include <cstring>
#include <fstream>
#include <zlib.h>

// * * * * * * * * * * * * * * * Static Data  * * * * * * * * * * * * * * * //

const Foam::word Foam::timeFolder::recordName("writeComplete");


// * * * * * * * * * * * * * * * Local Functions  * * * * * * * * * * * * * //

namespace
{

// The end divider as OpenFOAM writes it, without the white space around it
const std::string& endDivider()
{
    static std::string divider;
    if (divider.empty())
    {
        Foam::OStringStream os;
        Foam::IOobject::writeEndDivider(os);
        divider = Foam::stringOps::trim(os.str());
    }
    return divider;
}


// The last bytes of a file, decompressed if it is a .gz file: empty if it
// cannot be read, or if a compressed file stops before its gzip trailer
std::string fileEnd(const Foam::fileName& file, const std::streamoff length)
{
    if (file.hasExt("gz"))
    {
        gzFile gz = gzopen(file.c_str(), "rb");
        if (!gz)
        {
            return std::string();
        }
        std::string end;
        char buffer[65536];
        int n;
        while ((n = gzread(gz, buffer, sizeof(buffer))) > 0)
        {
            end.append(buffer, n);
            if (std::streamoff(end.size()) > 2*length)
            {
                end.erase(0, end.size() - length);
            }
        }
        // Z_BUF_ERROR: the data stops inside the compressed stream
        const int closed = gzclose(gz);
        return n < 0 || closed != Z_OK ? std::string() : end;
    }

    std::ifstream is(file.c_str(), std::ios::binary);
    if (!is.good())
    {
        return std::string();
    }
    is.seekg(0, std::ios::end);
    const std::streamoff size = is.tellg();
    const std::streamoff tail = std::min<std::streamoff>(size, length);
    is.seekg(size - tail);
    std::string end(tail, '\0');
    is.read(&end[0], tail);
    return is.gcount() == tail ? end : std::string();
}


// Whether a file ends with the end divider (and white space)
bool endsWithDivider(const Foam::fileName& file)
{
    std::string end(fileEnd(file, 512));
    const std::string::size_type last = end.find_last_not_of(" \t\r\n");
    if (last == std::string::npos)
    {
        return false;
    }
    end.erase(last + 1);
    const std::string& divider = endDivider();
    return
        end.size() >= divider.size()
     && end.compare(end.size() - divider.size(), divider.size(), divider) == 0;
}


// The first line of an error's message, for a short phrase
Foam::string firstLine(const Foam::string& message)
{
    return Foam::stringOps::trim(message.substr(0, message.find('\n')));
}


// The files below dir (relative to top), recursively
void listFiles
(
    const Foam::fileName& top,
    const Foam::fileName& local,
    Foam::DynamicList<Foam::fileName>& files
)
{
    const Foam::fileName dir(local.empty() ? top : top/local);
    for (const Foam::fileName& f : Foam::readDir(dir, Foam::fileName::FILE, false, true))
    {
        files.append(local.empty() ? f : local/f);
    }
    for
    (
        const Foam::fileName& d
      : Foam::readDir(dir, Foam::fileName::DIRECTORY, false, true)
    )
    {
        listFiles(top, local.empty() ? d : local/d, files);
    }
}


// Turns OpenFOAM's fatal errors into exceptions while it lives
class throwingErrors
{
    bool error_;
    bool ioError_;

public:

    throwingErrors()
    :
        error_(Foam::FatalError.throwExceptions(true)),
        ioError_(Foam::FatalIOError.throwExceptions(true))
    {}

    ~throwingErrors()
    {
        Foam::FatalError.throwExceptions(error_);
        Foam::FatalIOError.throwExceptions(ioError_);
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::fileNameList Foam::timeFolder::files() const
{
    DynamicList<fileName> found;
    listFiles(path_, fileName(), found);

    const fileName record(fileName("uniform")/recordName);
    const fileName beingWritten(record + ".tmp");

    DynamicList<fileName> result(found.size());
    for (const fileName& f : found)
    {
        if (f != record && f != beingWritten)
        {
            result.append(f);
        }
    }
    Foam::sort(result);
    return fileNameList(std::move(result));
}


Foam::string Foam::timeFolder::contentProblem(const fileName& file)
{
    const throwingErrors throwing;

    try
    {
        IFstream is(file);
        if (!is.good())
        {
            return "unreadable";
        }

        token first(is);
        if (!is.good() || !first.isWord() || first.wordToken() != "FoamFile")
        {
            return "unreadable (no FoamFile header)";
        }
        const dictionary header(is);
        is.format(header.get<word>("format"));
        const word cls(header.get<word>("class"));

        // Dictionaries after their header: the geometric fields (vol, surface
        // and point), their internal parts, the uniform fields and the
        // dictionaries. Lists (the mesh's points, faces, owner..., a cloud's
        // data) are checked by their end alone.
        const auto starts = [&cls](const char* prefix)
        {
            return cls.compare(0, std::strlen(prefix), prefix) == 0;
        };
        const bool internal = cls.find("::Internal") != std::string::npos;
        const bool geometric =
            (starts("vol") || starts("surface") || starts("point"))
         && cls.find("Field") != std::string::npos;
        const bool uniform = starts("uniformDimensioned");
        if (!geometric && !uniform && cls != "dictionary")
        {
            return string();
        }

        const dictionary content(is);

        wordList keys;
        if (geometric && !internal)
        {
            keys = wordList({"dimensions", "internalField", "boundaryField"});
        }
        else if (geometric || uniform)
        {
            keys = wordList({"dimensions", "value"});
        }
        else if (file.name() == "time" && file.path().name() == "uniform")
        {
            keys = wordList({"value", "index", "deltaT"});
        }

        DynamicList<string> missing;
        for (const word& key : keys)
        {
            if (!content.found(key, keyType::LITERAL))
            {
                missing.append(key);
            }
        }
        if (missing.size())
        {
            return "unreadable (no " + join(missing) + ")";
        }
    }
    catch (const Foam::error& err)
    {
        return "unreadable (" + firstLine(err.message()) + ")";
    }

    return string();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::timeFolder::timeFolder(const fileName& path)
:
    path_(path)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::timeFolder::recorded() const
{
    return isFile(path_/"uniform"/recordName, false);
}


Foam::fileNameList Foam::timeFolder::recordedFiles() const
{
    const fileName record(path_/"uniform"/recordName);
    if (!fileProblem(record, true).empty())
    {
        return fileNameList();
    }

    const throwingErrors throwing;
    try
    {
        IFstream is(record);
        token first(is);
        const dictionary header(is);
        const dictionary content(is);
        return content.get<fileNameList>("files");
    }
    catch (const Foam::error&)
    {
        return fileNameList();
    }
}


Foam::List<Foam::string> Foam::timeFolder::problems
(
    const fileNameList& required,
    const bool expectRecord,
    const bool parse
) const
{
    DynamicList<string> result;

    const fileNameList present(files());
    const HashSet<fileName> have(present);

    DynamicList<fileName> wanted(required);
    wanted.append(fileName("uniform")/"time");

    if (recorded())
    {
        const fileNameList listed(recordedFiles());
        if (listed.empty())
        {
            result.append(fileName("uniform")/recordName + " unreadable");
        }
        wanted.append(listed);
    }
    else if (expectRecord)
    {
        result.append
        (
            "uniform/" + recordName + " missing"
        );
    }

    HashSet<fileName> reported;
    for (const fileName& f : wanted)
    {
        if (!have.found(f) && !have.found(f + ".gz") && reported.insert(f))
        {
            result.append(f + " missing");
        }
    }

    for (const fileName& f : present)
    {
        const string problem(fileProblem(path_/f, parse));
        if (!problem.empty())
        {
            result.append(f + " " + problem);
        }
    }

    return List<string>(std::move(result));
}


Foam::List<Foam::string> Foam::timeFolder::record(const bool checkWhole) const
{
    const fileNameList present(files());

    DynamicList<string> result;
    for (const fileName& f : checkWhole ? present : fileNameList())
    {
        const string problem(fileProblem(path_/f, false));
        if (!problem.empty())
        {
            result.append(f + " " + problem);
        }
    }
    if (result.size())
    {
        return List<string>(std::move(result));
    }

    const fileName record(path_/"uniform"/recordName);
    const fileName beingWritten(record + ".tmp");
    mkDir(record.path());
    {
        OFstream os(beingWritten);
        IOobject::writeBanner(os);
        dictionary header;
        header.add("version", 2.0);
        header.add("format", word("ascii"));
        header.add("class", word("dictionary"));
        header.add("location", fileName(path_.name())/"uniform");
        header.add("object", recordName);
        header.writeEntry("FoamFile", os);
        IOobject::writeDivider(os);
        os  << "// Every file of time " << path_.name() << ", each whole. A"
            << " restart takes a time" << nl
            << "// folder without this record as one a killed run left"
            << " unfinished." << nl << nl;
        os.writeEntry("files", present);
        IOobject::writeEndDivider(os);

        if (!os.good())
        {
            result.append(fileName("uniform")/recordName + " not written");
        }
    }
    if (result.empty() && !endsWithDivider(beingWritten))
    {
        result.append(fileName("uniform")/recordName + " truncated");
    }
    if (result.size())
    {
        rm(beingWritten);
        return List<string>(std::move(result));
    }

    if (!mv(beingWritten, record))
    {
        result.append(fileName("uniform")/recordName + " not renamed");
    }
    return List<string>(std::move(result));
}


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

Foam::string Foam::timeFolder::fileProblem
(
    const fileName& file,
    const bool parse
)
{
    if (!isFile(file, false))
    {
        return "missing";
    }
    if (fileSize(file) == 0)
    {
        return "empty";
    }
    // A compressed file is decompressed to its end
    if (!endsWithDivider(file))
    {
        return "truncated";
    }
    if (parse)
    {
        return contentProblem(file.hasExt("gz") ? file.lessExt() : file);
    }
    return string();
}


Foam::string Foam::timeFolder::join(const List<string>& problems)
{
    string result;
    for (const string& p : problems)
    {
        if (!result.empty())
        {
            result += ", ";
        }
        result += p;
    }
    return result;
}


// ************************************************************************* //
