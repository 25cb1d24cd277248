/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

#include "granularInput.H"
#include "ITstream.H"
#include "IFstream.H"
#include "token.H"
#include "OStringStream.H"
#include "error.H"
#include "entry.H"
#include "stringOps.H"
#include "OSspecific.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::string Foam::granularInput::range::str() const
{
    OStringStream os;
    if (hi_ >= GREAT)
    {
        os << (loClosed_ ? ">= " : "> ") << lo_;
    }
    else
    {
        os  << (loClosed_ ? '[' : '(') << lo_ << ", " << hi_
            << (hiClosed_ ? ']' : ')');
    }
    return os.str();
}


namespace Foam
{
namespace granularInput
{

//- The words separated by blanks, after a prefix of prefixSize
//  characters, on lines of at most 79 characters (continued indented)
static string joined(const wordList& words, const std::size_t prefixSize)
{
    const std::size_t indent = 8;
    string text;
    std::size_t lineSize = prefixSize;
    for (const word& w : words)
    {
        if (lineSize + 1 + w.size() > 79 && lineSize > indent)
        {
            text += "\n" + std::string(indent - 1, ' ');
            lineSize = indent - 1;
        }
        text += " " + w;
        lineSize += 1 + w.size();
    }
    return text;
}


//- The variables ($name, ${name}) a string refers to
static void collectVariables(const std::string& s, DynamicList<word>& vars)
{
    for (std::string::size_type i = 0; i < s.size(); ++i)
    {
        if (s[i] != '$' || i + 1 >= s.size())
        {
            continue;
        }
        std::string::size_type j = i + 1;
        const bool braced = (s[j] == '{');
        if (braced)
        {
            ++j;
        }
        std::string::size_type k = j;
        while (k < s.size() && (isalnum(s[k]) || s[k] == '_'))
        {
            ++k;
        }
        // Scoped or relative names ($a.b, $../a, $:a) are not followed;
        // a '/' after the name is a division in an #eval expression
        const bool plain =
            k > j
         && (
                braced
              ? (k < s.size() && s[k] == '}')
              : (k == s.size() || (s[k] != '.' && s[k] != ':'))
            );
        if (plain)
        {
            const word var(s.substr(j, k - j));
            if (!vars.found(var))
            {
                vars.append(var);
            }
        }
        i = k - 1;
    }
}


//- A dictionary file read as written: #include and $ kept unexpanded.
//  False if it cannot be read.
static bool readRaw(const fileName& file, dictionary& raw)
{
    if (!isFile(file))
    {
        return false;
    }

    const int oldFlag = entry::disableFunctionEntries;
    const bool oldThrow = FatalIOError.throwExceptions(true);
    const bool oldThrowError = FatalError.throwExceptions(true);
    bool ok = true;
    try
    {
        entry::disableFunctionEntries = 1;
        IFstream is(file);
        raw.clear();
        raw.name() = file;
        raw.read(is);
    }
    catch (const Foam::error&)
    {
        ok = false;
    }
    entry::disableFunctionEntries = oldFlag;
    FatalIOError.throwExceptions(oldThrow);
    FatalError.throwExceptions(oldThrowError);
    return ok;
}


//- Whether name is a processor folder of a decomposed case: processorN
//  (uncollated), processorsN or processorsN_first-last (collated)
static bool isProcessorFolder(const std::string& name)
{
    const std::string digits("0123456789");
    const std::string::size_type npos = std::string::npos;

    if (name.compare(0, 9, "processor") != 0 || name.size() < 10)
    {
        return false;
    }
    if (name[9] != 's')
    {
        return name.find_first_not_of(digits, 9) == npos;
    }

    const std::string::size_type end = name.find_first_not_of(digits, 10);
    if (end == 10 || name.size() == 10)
    {
        return false;
    }
    if (end == npos)
    {
        return true;
    }
    const std::string::size_type dash = name.find_first_not_of(digits, end + 1);
    return
        name[end] == '_' && dash != npos && dash > end + 1 && name[dash] == '-'
     && dash + 1 < name.size()
     && name.find_first_not_of(digits, dash + 1) == npos;
}


//- The file a dictionary named file was read from. A processor of a
//  parallel run names its dictionaries after its own folder,
//  <case>/processorN/constant/..., where the files of constant and system
//  are not: OpenFOAM reads them from the case folder. Empty if neither is a
//  file.
static fileName readFrom(const fileName& file)
{
    if (isFile(file))
    {
        return file;
    }

    // The last processor folder of the path, taken out
    const std::string& path = file;
    for
    (
        std::string::size_type end = path.rfind('/');
        end != std::string::npos && end > 0;
        end = path.rfind('/', end - 1)
    )
    {
        const std::string::size_type begin = path.rfind('/', end - 1);
        const std::string::size_type first =
            begin == std::string::npos ? 0 : begin + 1;
        if (isProcessorFolder(path.substr(first, end - first)))
        {
            const fileName root
            (
                path.substr(0, first) + path.substr(end + 1), false
            );
            return isFile(root) ? root : fileName();
        }
        if (begin == std::string::npos)
        {
            break;
        }
    }
    return fileName();
}


//- The sub-dictionary of raw at the scoped path (keywords joined with
//  '.', keywords may contain '.'), or nullptr
static const dictionary* findRawDict
(
    const dictionary& raw,
    const std::string& scope
)
{
    if (scope.empty())
    {
        return &raw;
    }

    // The longest leading keyword that names a sub-dictionary
    for
    (
        std::string::size_type end = scope.size();
        end != std::string::npos && end > 0;
        end = scope.rfind('.', end - 1)
    )
    {
        const dictionary* sub =
            raw.findDict(word(scope.substr(0, end), false), keyType::LITERAL);
        if (sub)
        {
            if (end == scope.size())
            {
                return sub;
            }
            const dictionary* found = findRawDict(*sub, scope.substr(end + 1));
            if (found)
            {
                return found;
            }
        }
        if (end == 0)
        {
            break;
        }
    }
    return nullptr;
}


//- The files the #include directives of raw (and of its parents if
//  parents) name
static void includedFiles
(
    const dictionary* rawDict,
    const fileName& file,
    DynamicList<fileName>& files,
    const bool parents = true
)
{
    for (; rawDict; rawDict = parents ? &rawDict->parent() : nullptr)
    {
        for (const entry& e : *rawDict)
        {
            // Read as written, a directive is an entry keyed by its name
            // followed by the dictionary name and the line number
            const word& key = e.keyword();
            if
            (
                !key.starts_with("#include")
             || key.starts_with("#includeEtc")
             || key.starts_with("#includeFunc")
            )
            {
                continue;
            }

            const ITstream& is = e.stream();
            if (is.empty() || !is[0].isStringType())
            {
                continue;
            }
            // The directive's line as written: #include "file"
            const std::string line(is[0].stringToken());
            const std::string::size_type b = line.find('"');
            const std::string::size_type t = line.rfind('"');
            if (b == std::string::npos || t <= b + 1)
            {
                continue;
            }
            const std::string name(line.substr(b + 1, t - b - 1));
            fileName included(stringOps::expand(name), false);
            if (!included.isAbsolute())
            {
                included = file.path()/included;
            }
            if (!files.found(included))
            {
                files.append(included);
            }
        }

        if (&rawDict->parent() == &dictionary::null)
        {
            break;
        }
    }
}

} // End namespace granularInput
} // End namespace Foam


Foam::string Foam::granularInput::originNote
(
    const dictionary& dict,
    const word& key
)
{
    // The file of dict: the longest part of its scoped name that is a file
    // (the scoped name is the file name, then the keywords, joined by '.')
    const std::string scoped(dict.name());
    fileName file;
    std::string scope;
    for
    (
        std::string::size_type end = scoped.size();
        end != std::string::npos && end > 0;
        end = scoped.rfind('.', end - 1)
    )
    {
        if (scoped.rfind('/') != std::string::npos && end < scoped.rfind('/'))
        {
            break;
        }
        const fileName candidate
        (
            readFrom(fileName(scoped.substr(0, end), false))
        );
        if (!candidate.empty())
        {
            file = candidate;
            scope = end < scoped.size() ? scoped.substr(end + 1) : "";
            break;
        }
    }
    if (file.empty())
    {
        return string();
    }

    dictionary raw;
    if (!readRaw(file, raw))
    {
        return string();
    }
    const dictionary* rawDict = findRawDict(raw, scope);
    if (!rawDict)
    {
        return string();
    }
    const entry* rawEntry = rawDict->findEntry(key, keyType::LITERAL);
    if (!rawEntry)
    {
        // Not written in the file: it comes with an #include of the same
        // scope
        DynamicList<fileName> files;
        includedFiles(rawDict, file, files, false);
        for (const fileName& f : files)
        {
            dictionary included;
            if (readRaw(f, included) && included.found(key, keyType::LITERAL))
            {
                return "this entry comes from " + f + ": fix it there";
            }
        }
        return string();
    }
    if (rawEntry->isDict())
    {
        return string();
    }

    // The variables the entry refers to, as written
    DynamicList<word> vars;
    const ITstream& tokens = rawEntry->stream();
    for (const token& tok : tokens)
    {
        if (tok.isWord())
        {
            collectVariables(tok.wordToken(), vars);
        }
        else if (tok.isStringType())
        {
            collectVariables(tok.stringToken(), vars);
        }
    }
    if (vars.empty())
    {
        return string();
    }

    const bool single =
        tokens.size() == 1
     && (tokens[0].isVariable() || tokens[0].isWord())
     && vars.size() == 1;

    // Variables the file does not define itself, found in an included file
    DynamicList<fileName> files;
    includedFiles(rawDict, file, files);

    fileName source;
    DynamicList<word> fromSource;
    for (const fileName& f : files)
    {
        dictionary included;
        if (!readRaw(f, included))
        {
            continue;
        }
        for (const word& var : vars)
        {
            // Defined in the file, by another entry than the bad one (an
            // entry 'd $d;' takes d from the including scope)
            bool local = false;
            for (const dictionary* level = rawDict; level; )
            {
                const entry* def = level->findEntry(var, keyType::LITERAL);
                if (def && def != rawEntry)
                {
                    local = true;
                    break;
                }
                level =
                    &level->parent() == &dictionary::null
                  ? nullptr
                  : &level->parent();
            }
            if
            (
                !local
             && included.findEntry(var, keyType::LITERAL)
             && (source.empty() || source == f)
            )
            {
                source = f;
                fromSource.append(var);
            }
        }
    }
    if (fromSource.empty())
    {
        return string();
    }

    string names;
    for (const word& var : fromSource)
    {
        names += (names.empty() ? "$" : ", $") + var;
    }

    if (single)
    {
        return
            "this value comes from " + names + " of " + source
          + ": fix it there";
    }
    return
        "this value is computed from " + names + " of " + source
      + ": fix " + (fromSource.size() == 1 ? "it" : "them") + " there";
}


void Foam::granularInput::fail
(
    const dictionary& dict,
    const word& key,
    const string& message
)
{
    const string note(originNote(dict, key));

    FatalIOErrorInFunction(dict)
        << "Bad entry '" << key << "' in dictionary " << dict.name() << nl
        << "    " << message.c_str() << nl;
    if (!note.empty())
    {
        FatalIOError<< "    " << note.c_str() << nl;
    }
    FatalIOError<< exit(FatalIOError);
}


Foam::word Foam::granularInput::closestWord
(
    const word& key,
    const wordList& candidates
)
{
    // Levenshtein distance with one row of the table
    const auto distance = [](const std::string& a, const std::string& b)
    {
        std::vector<std::size_t> row(b.size() + 1);
        for (std::size_t j = 0; j <= b.size(); ++j)
        {
            row[j] = j;
        }
        for (std::size_t i = 1; i <= a.size(); ++i)
        {
            std::size_t diag = row[0];
            row[0] = i;
            for (std::size_t j = 1; j <= b.size(); ++j)
            {
                const std::size_t up = row[j];
                row[j] = std::min
                (
                    std::min(row[j] + 1, row[j - 1] + 1),
                    diag + (a[i - 1] == b[j - 1] ? 0 : 1)
                );
                diag = up;
            }
        }
        return row[b.size()];
    };

    word best;
    std::size_t bestDistance = std::string::npos;
    for (const word& candidate : candidates)
    {
        const std::size_t dist = distance(key, candidate);
        if (dist < bestDistance)
        {
            best = candidate;
            bestDistance = dist;
        }
    }
    return best;
}


Foam::wordList Foam::granularInput::checkKeywords
(
    const dictionary& dict,
    const wordList& allowed,
    const wordList& tolerated
)
{
    DynamicList<word> found;

    for (const entry& e : dict)
    {
        const word& key = e.keyword();

        if (key == "FoamFile" || key.empty() || key[0] == '#')
        {
            continue;
        }
        if (allowed.found(key))
        {
            continue;
        }
        if (tolerated.found(key))
        {
            found.append(key);
            continue;
        }

        // The tolerated keywords that are not allowed anyway
        DynamicList<word> others;
        for (const word& w : tolerated)
        {
            if (!allowed.found(w) && !others.found(w))
            {
                others.append(w);
            }
        }
        wordList known(allowed);
        known.append(others);

        FatalIOErrorInFunction(dict)
            << "Unknown keyword '" << key.c_str() << "' in dictionary "
            << dict.name() << nl
            << "    did you mean '" << closestWord(key, known).c_str()
            << "'?" << nl
            << "    Allowed keywords:" << joined(allowed, 21).c_str() << nl;
        if (others.size())
        {
            FatalIOError
                << "    Also accepted (read by other models):"
                << joined(others, 42).c_str() << nl;
        }
        FatalIOError<< exit(FatalIOError);
    }

    return wordList(std::move(found));
}


void Foam::granularInput::checkKeywords
(
    const dictionary& dict,
    const wordList& allowed
)
{
    checkKeywords(dict, allowed, wordList());
}


namespace Foam
{
namespace granularInput
{

static string text(const dimensionSet& dims)
{
    OStringStream os;
    os << dims;
    return os.str();
}


//- Parse the entry of key: optional "[dims]" then one number, nothing else
static scalar parse
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const string& meaning,
    const range& allowed
)
{
    const entry* eptr = dict.findEntry(key, keyType::LITERAL);

    const string expected
    (
        "(" + meaning + ", dimensions " + text(dims)
      + ", allowed range " + allowed.str() + ")"
    );

    if (!eptr || eptr->isDict())
    {
        fail
        (
            dict, key,
            "keyword '" + key + "' " + expected + " is missing"
          + (eptr ? string(" (found a sub-dictionary)") : string())
        );
    }

    ITstream& is = eptr->stream();
    is.rewind();

    scalar multiplier = 1;
    token tok(is);

    if (tok.isPunctuation() && tok.pToken() == token::BEGIN_SQR)
    {
        is.putBack(tok);
        dimensionSet given(dimless);
        given.read(is, multiplier);
        if (given != dims)
        {
            fail
            (
                dict, key,
                "keyword '" + key + "' " + expected + " has dimensions "
              + text(given)
            );
        }
        is >> tok;
    }

    if (!tok.isNumber())
    {
        OStringStream got;
        got << tok.info();
        fail
        (
            dict, key,
            "keyword '" + key + "' " + expected + " must be a number, got "
          + got.str()
        );
    }

    const scalar value = multiplier*tok.number();

    if (!is.eof())
    {
        token extra(is);
        if (extra.good())
        {
            fail
            (
                dict, key,
                "keyword '" + key + "' " + expected
              + " has more than one value"
            );
        }
    }

    if (!std::isfinite(value) || !allowed.contains(value))
    {
        fail
        (
            dict, key,
            "keyword '" + key + "' " + expected + " is out of range: "
          + Foam::name(value)
        );
    }

    return value;
}

} // End namespace granularInput
} // End namespace Foam


Foam::scalar Foam::granularInput::get
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const string& meaning,
    const range& allowed
)
{
    return parse(dict, key, dims, meaning, allowed);
}


Foam::scalar Foam::granularInput::getOrDefault
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const string& meaning,
    const range& allowed,
    const scalar deflt
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return deflt;
    }
    return parse(dict, key, dims, meaning, allowed);
}


// ************************************************************************* //
