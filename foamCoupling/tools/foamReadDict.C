// foamReadDict: prints typed values from an OpenFOAM dictionary file. It is the smallest
// program that exercises the whole OpenFOAM tool chain of this project (headers, libraries,
// run-time environment) and the FatalIOError reporting that user-facing dictionaries rely on.
//
// usage: foamReadDict <file> [-scalar KEY] [-word KEY] [-vector KEY]
// KEY may be slash-scoped (`contact/normalStiffness`), as with `foamDictionary -entry`.
// Prints one line `KEY VALUE` per requested key, in the order scalar, word, vector.

#include "IFstream.H"
#include "argList.H"
#include "dictionary.H"
#include "scalar.H"
#include "vector.H"
#include "word.H"

#include <string>
#include <utility>

namespace
{

// The dictionary that holds `key` and the key's last component. A missing sub-dictionary is
// reported like a missing key, naming the file and the full key.
std::pair<const Foam::dictionary*, Foam::word> locate(const Foam::dictionary& top,
                                                      const std::string& key)
{
    const auto slash = key.rfind('/');
    const Foam::word leaf(key.substr(slash == std::string::npos ? 0 : slash + 1));
    const Foam::dictionary* parent = &top;
    if (slash != std::string::npos)
    {
        parent = top.cfindScopedDict(Foam::fileName(key.substr(0, slash)));
    }
    if (!parent || leaf.empty() || !parent->found(leaf, Foam::keyType::LITERAL))
    {
        // Point at the innermost dictionary that exists, so the line range is the right one.
        FatalIOErrorIn("foamReadDict", parent ? *parent : top)
            << "Missing keyword '" << key.c_str() << "' in file " << top.name()
            << Foam::exit(Foam::FatalIOError);
    }
    return {parent, leaf};
}

// get<Type> checks the entry holds exactly one Type (FatalIOError otherwise).
template <class Type> void printEntry(const Foam::dictionary& top, const std::string& key)
{
    const auto [parent, leaf] = locate(top, key);
    const Type value = parent->get<Type>(leaf, Foam::keyType::LITERAL);
    Foam::Info << key.c_str() << ' ' << value << Foam::endl;
}

} // namespace

int main(int argc, char* argv[])
{
    using namespace Foam;

    argList::addNote("Print typed values of keys in an OpenFOAM dictionary file");
    argList::noBanner();
    argList::noParallel();
    argList::noFunctionObjects();
    argList::noCheckProcessorDirectories();
    argList::addArgument("file", "the dictionary file to read");
    argList::addOption("scalar", "key", "print the scalar at key (slash-scoped)");
    argList::addOption("word", "key", "print the word at key (slash-scoped)");
    argList::addOption("vector", "key", "print the vector at key (slash-scoped)");
    argList args(argc, argv);

    if (!args.found("scalar") && !args.found("word") && !args.found("vector"))
    {
        FatalErrorInFunction << "Nothing to print: give at least one of -scalar, -word, -vector"
                             << exit(FatalError);
    }

    const fileName file(args.get<fileName>(1));
    IFstream stream(file);
    if (!stream.good())
    {
        FatalErrorInFunction << "Cannot open dictionary file " << file << exit(FatalError);
    }
    const dictionary dict(stream);

    // Keys are read as strings: a word would silently drop the scoping slashes.
    if (args.found("scalar"))
    {
        printEntry<scalar>(dict, args.get<string>("scalar"));
    }
    if (args.found("word"))
    {
        printEntry<word>(dict, args.get<string>("word"));
    }
    if (args.found("vector"))
    {
        printEntry<vector>(dict, args.get<string>("vector"));
    }
    return 0;
}
