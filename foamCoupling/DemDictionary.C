// Strict reading of constant/demProperties. A Section wraps one (sub-)dictionary with the keys it
// may hold; its typed getters inspect the entry's tokens themselves (rather than dict.get<T>) so
// that every message can say `sub-dictionary/key`, the file, and what would have been accepted.
#include "DemDictionary.H"

#include "OStringStream.H"
#include "Switch.H"
#include "error.H"
#include "token.H"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace entrain
{

namespace
{

using Keys = std::vector<std::string>;

// The keys of each sub-dictionary, in the order of the reference case.
const Keys particlesKeys{"diameter", "diameterSpread", "density"};
// The keys of the models' own dictionaries are theirs (dem/models/): these are the rest.
const Keys contactKeys{"model"};
const Keys crustKeys{"thickness", "strength",  "bondGap",     "bondToSand", "freeGrainsOnly",
                     "seed",      "bondModel", "plateLength", "crackWidth", "baseStrength"};
const Keys bedKeys{"grains",         "length",        "height",    "width",
                   "cutHeight",      "cycles",        "calmSpeed", "settleStiffnessScale",
                   "timeStepFactor", "maxSettleTime", "checkTime", "quench",
                   "seed",           "fixedBottom"};
const Keys fluidKeys{"density", "kinematicViscosity"};
const Keys windKeys{"uStar",      "kappa",   "roughness",        "zeroPlaneDepth", "dragModel",
                    "turbulence", "profile", "exposureInterval", "liftModel"};
const Keys couplingKeys{"mode",       "interval", "spinUpTime", "initialFlow", "channelHeight",
                        "maxCourant", "bed",      "bedDepth",   "kernelWidth", "kernelHeight"};
const Keys numericsKeys{"stiffnessScale", "timeStepFactor", "skin",         "sleeping",
                        "sleepingCoeffs", "slabsAlongZ",    "balanceSlabs", "sortInterval"};
const Keys sleepingKeys{"speed", "forceTolerance", "checkInterval", "quietChecks"};
const Keys bombardmentKeys{"massFlux",       "height",    "speed",      "angle",
                           "heightRange",    "startTime", "splashTime", "splashRadius",
                           "sampleInterval", "seed"};
const Keys topKeys{"dimension", "particles", "contact",  "crust",    "bed",
                   "fluid",     "wind",      "coupling", "numerics", "bombardment"};
// Keys that OpenFOAM itself may leave in a dictionary read from a file.
const Keys ignoredTopKeys{"FoamFile"};

// The dictionary spellings of every value of an enum (name() of each).
template <class Enum, std::size_t N> Keys namesOf(const Enum (&values)[N])
{
    Keys names;
    for (Enum v : values)
    {
        names.emplace_back(name(v));
    }
    return names;
}

std::string join(const Keys& words, const std::string& separator = " ")
{
    std::string s;
    for (const auto& w : words)
    {
        s += (s.empty() ? "" : separator) + w;
    }
    return s;
}

// Levenshtein distance, case-insensitive: a misspelt key is usually one or two edits away.
std::size_t editDistance(const std::string& a, const std::string& b)
{
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
    {
        row[j] = j;
    }
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const std::size_t above = row[j];
            const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                              std::tolower(static_cast<unsigned char>(b[j - 1]));
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

// " (did you mean 'x'?)" for the closest candidate, or "" when nothing is close.
std::string suggestion(const std::string& given, const Keys& candidates)
{
    std::string best;
    std::size_t bestDistance = std::max<std::size_t>(2, given.size() / 3) + 1;
    for (const auto& c : candidates)
    {
        const std::size_t d = editDistance(given, c);
        if (d < bestDistance)
        {
            best = c;
            bestDistance = d;
        }
    }
    return best.empty() ? std::string() : " (did you mean '" + best + "'?)";
}

// The entry's tokens as the user wrote them, for messages.
std::string text(const Foam::tokenList& tokens)
{
    Foam::OStringStream os;
    for (Foam::label k = 0; k < tokens.size(); ++k)
    {
        if (k > 0)
        {
            os << ' ';
        }
        os << tokens[k];
    }
    return os.str();
}

bool looksNonFinite(const std::string& s)
{
    std::string lower(s);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return lower.find("nan") != std::string::npos || lower.find("inf") != std::string::npos;
}

std::string fileOf(const Foam::dictionary& dict)
{
    return dict.topDict().name();
}

// The text of an InputError without the key it starts with.
std::string reason(const dem::InputError& error)
{
    const std::string what = error.what();
    const std::string lead = error.key() + ": ";
    return what.compare(0, lead.size(), lead) == 0 ? what.substr(lead.size()) : what;
}

// One (sub-)dictionary of demProperties and the keys it may hold. Constructing it checks that
// every key it holds is known.
class Section
{
public:
    // path: how the messages name a sub-dictionary deeper than the first level
    // ("numerics/sleepingCoeffs"); by default its own name.
    // checkKeys false: the keys are checked later, with checkKeys(), once a model has said which
    // it reads.
    Section(const Foam::dictionary& dict, const Keys& keys, const Keys& ignored = {},
            const std::string& path = "", bool checkNow = true)
        : dict_(dict), keys_(keys), path_(path)
    {
        if (path_.empty() && &dict.topDict() != &dict)
        {
            path_ = dict.dictName();
        }
        if (checkNow)
        {
            checkKeys(keys, ignored);
        }
    }

    // Every key present must be one of keys (or ignored).
    void checkKeys(const Keys& keys, const Keys& ignored = {}) const
    {
        const Foam::wordList present = dict_.toc();
        for (const Foam::word& key : present)
        {
            const std::string k(key);
            const bool known = std::find(keys.begin(), keys.end(), k) != keys.end() ||
                               std::find(ignored.begin(), ignored.end(), k) != ignored.end();
            if (!known)
            {
                FatalIOErrorInFunction(dict_)
                    << "Unknown entry " << qualified(k).c_str() << " in file "
                    << fileOf(dict_).c_str() << suggestion(k, keys).c_str() << "." << Foam::nl
                    << "    Allowed keys" << where().c_str() << ": " << join(keys).c_str()
                    << Foam::exit(Foam::FatalIOError);
            }
        }
    }

    const Foam::dictionary& dictionary() const { return dict_; }

    const std::string& path() const { return path_; }
    std::string qualified(const std::string& key) const
    {
        return path_.empty() ? key : path_ + "/" + key;
    }

    // A finite number.
    double number(const std::string& key) const
    {
        const Foam::tokenList& tokens = primitive(key, "a number");
        if (tokens.size() != 1 || !tokens[0].isNumber())
        {
            wrongType(key, tokens, tokens.size() == 1 ? "a number" : "a single number");
        }
        const double value = tokens[0].number();
        if (!std::isfinite(value))
        {
            wrongType(key, tokens, "a finite number");
        }
        return value;
    }

    // An integer in [lower, upper]; an integral number written as 1e4 is accepted too.
    long integer(const std::string& key, long lower, long upper) const
    {
        const Foam::tokenList& tokens = primitive(key, "an integer");
        if (tokens.size() != 1 || !tokens[0].isNumber())
        {
            wrongType(key, tokens, tokens.size() == 1 ? "an integer" : "a single integer");
        }
        const double value =
            tokens[0].isLabel() ? static_cast<double>(tokens[0].labelToken()) : tokens[0].number();
        if (!std::isfinite(value) || value != std::floor(value))
        {
            wrongType(key, tokens, "an integer");
        }
        if (value < static_cast<double>(lower) || value > static_cast<double>(upper))
        {
            std::ostringstream allowed;
            allowed << "must be an integer in [" << lower << ", " << upper << "], got "
                    << text(tokens);
            fail(key, allowed.str());
        }
        return static_cast<long>(value);
    }

    // true/false (or on/off, yes/no).
    bool flag(const std::string& key) const
    {
        const Foam::tokenList& tokens = primitive(key, "true or false");
        if (tokens.size() == 1 && tokens[0].isWord())
        {
            const Foam::Switch sw(tokens[0].wordToken(), true);
            if (sw.valid())
            {
                return bool(sw);
            }
        }
        wrongType(key, tokens, "true or false (or on/off, yes/no)");
    }

    // One of the given names; returns its index.
    std::size_t choice(const std::string& key, const Keys& names) const
    {
        const Foam::tokenList& tokens = primitive(key, "one of: " + join(names));
        if (tokens.size() == 1 && tokens[0].isWord())
        {
            const std::string given(tokens[0].wordToken());
            const auto it = std::find(names.begin(), names.end(), given);
            if (it != names.end())
            {
                return static_cast<std::size_t>(it - names.begin());
            }
            FatalIOErrorInFunction(dict_)
                << "Unknown " << qualified(key).c_str() << " '" << given.c_str() << "' in file "
                << fileOf(dict_).c_str() << suggestion(given, names).c_str() << "." << Foam::nl
                << "    Valid names: " << join(names).c_str() << Foam::exit(Foam::FatalIOError);
        }
        wrongType(key, tokens, "a name, one of: " + join(names));
    }

    // A strength range: (min max), N(min max), or one number meaning min = max.
    std::pair<double, double> range(const std::string& key) const
    {
        const char* expected = "a range (min max) or a single number";
        const Foam::tokenList& tokens = primitive(key, expected);
        if (tokens.size() == 1 && tokens[0].isNumber())
        {
            const double value = number(key);
            return {value, value};
        }
        Foam::label k = 0;
        if (tokens.size() > 1 && tokens[0].isLabel())
        {
            ++k; // the size prefix of 2(min max)
        }
        const bool opens = k < tokens.size() && tokens[k].isPunctuation() &&
                           tokens[k].pToken() == Foam::token::BEGIN_LIST;
        const bool closes = tokens.size() > 0 && tokens.last().isPunctuation() &&
                            tokens.last().pToken() == Foam::token::END_LIST;
        std::vector<double> values;
        bool numbers = opens && closes;
        for (Foam::label n = k + 1; numbers && n + 1 < tokens.size(); ++n)
        {
            numbers = tokens[n].isNumber() && std::isfinite(tokens[n].number());
            values.push_back(numbers ? tokens[n].number() : 0.0);
        }
        const bool sizeMatches = k == 0 || tokens[0].labelToken() == Foam::label(values.size());
        if (!numbers || values.size() != 2 || !sizeMatches)
        {
            wrongType(key, tokens, expected);
        }
        return {values[0], values[1]};
    }

    // A sub-dictionary of this one, which should hold the given keys.
    const Foam::dictionary& dict(const std::string& key, const Keys& subKeys) const
    {
        const Foam::entry* e = dict_.findEntry(Foam::word(key), Foam::keyType::LITERAL);
        if (!e)
        {
            FatalIOErrorInFunction(dict_)
                << "Missing sub-dictionary " << qualified(key).c_str() << " in file "
                << fileOf(dict_).c_str() << "." << Foam::nl << "    Expected " << key.c_str()
                << " { " << join(subKeys, "; ").c_str() << "; }" << Foam::exit(Foam::FatalIOError);
        }
        if (!e->isDict())
        {
            FatalIOErrorInFunction(dict_)
                << "Entry " << qualified(key).c_str() << " in file " << fileOf(dict_).c_str()
                << " must be a sub-dictionary " << key.c_str() << " { ... }, got '"
                << text(e->stream()).c_str() << "'" << Foam::exit(Foam::FatalIOError);
        }
        return e->dict();
    }

    // Runs libdem's (or our own) range checks, reporting an InputError for this file.
    template <class Check> void check(Check&& checks) const
    {
        try
        {
            checks();
        }
        catch (const dem::InputError& error)
        {
            raiseInputError(dict_.topDict(), error);
        }
    }

    [[noreturn]] void fail(const std::string& key, const std::string& message) const
    {
        FatalIOErrorInFunction(dict_)
            << "Bad value of " << qualified(key).c_str() << " in file " << fileOf(dict_).c_str()
            << ":" << Foam::nl << "    " << message.c_str() << Foam::exit(Foam::FatalIOError);
        std::abort(); // not reached: exit(FatalIOError) ends the program
    }

    // The tokens of a key that must be present and not a sub-dictionary.
    const Foam::tokenList& primitive(const std::string& key, const std::string& expected) const
    {
        const Foam::entry* e = dict_.findEntry(Foam::word(key), Foam::keyType::LITERAL);
        if (!e)
        {
            FatalIOErrorInFunction(dict_)
                << "Missing entry " << qualified(key).c_str() << " in file "
                << fileOf(dict_).c_str() << " (expected " << expected.c_str() << ")." << Foam::nl
                << "    Keys" << where().c_str() << ": " << join(keys_).c_str()
                << Foam::exit(Foam::FatalIOError);
        }
        if (e->isDict())
        {
            FatalIOErrorInFunction(dict_)
                << "Entry " << qualified(key).c_str() << " in file " << fileOf(dict_).c_str()
                << " must be " << expected.c_str() << ", got a sub-dictionary"
                << Foam::exit(Foam::FatalIOError);
        }
        return e->stream();
    }

    // Stops with "Unknown entry" if a present key that is not among known is a likely
    // misspelling of key (a model asked for key and it is missing).
    void reportMisspelling(const std::string& key, const Keys& known) const
    {
        for (const Foam::word& present : dict_.toc())
        {
            const std::string k(present);
            if (std::find(known.begin(), known.end(), k) == known.end() &&
                !suggestion(k, {key}).empty())
            {
                FatalIOErrorInFunction(dict_)
                    << "Unknown entry " << qualified(k).c_str() << " in file "
                    << fileOf(dict_).c_str() << suggestion(k, {key}).c_str() << "."
                    << Foam::exit(Foam::FatalIOError);
            }
        }
    }

private:
    const Foam::dictionary& dict_;
    Keys keys_;
    std::string path_;

    std::string where() const { return path_.empty() ? " at the top level" : " of " + path_; }

    [[noreturn]] void wrongType(const std::string& key, const Foam::tokenList& tokens,
                                const std::string& expected) const
    {
        const std::string given = text(tokens);
        const std::string what = looksNonFinite(given) ? "a finite number" : expected;
        fail(key, "must be " + what + ", got '" + given + "'");
    }
};

// A model's coefficients read from its dictionary (dem::Coefficients over a Section). A missing
// coefficient beside a present key that is not among known and is close to it is reported as
// that key misspelt.
class FoamCoefficients : public dem::Coefficients
{
public:
    FoamCoefficients(const Section& section, Keys known) : s_(section), known_(std::move(known)) {}

    bool found(const std::string& key) const override
    {
        return s_.dictionary().found(Foam::word(key), Foam::keyType::LITERAL);
    }
    double number(const std::string& key) const override
    {
        require(key);
        return s_.number(key);
    }
    std::pair<double, double> range(const std::string& key) const override
    {
        require(key);
        return s_.range(key);
    }
    std::size_t choice(const std::string& key, const std::vector<std::string>& names) const override
    {
        require(key);
        return s_.choice(key, names);
    }
    std::string path(const std::string& key) const override { return s_.qualified(key); }
    std::string prefix() const override { return s_.path(); }

private:
    const Section& s_;
    Keys known_;

    void require(const std::string& key) const
    {
        if (!found(key))
        {
            s_.reportMisspelling(key, known_);
        }
    }
};

// The model a dictionary selects with key (contact/model, ...), built from its coefficients:
// <name>Coeffs if the dictionary has it, otherwise the dictionary itself (the flat layout).
// Adds to ownKeys the keys the model's dictionary may hold beside its own. An unknown name
// stops with the valid names; fallback (if not empty) is the model when the key is absent.
template <class Table>
typename Table::Variant readModel(const Section& parent, const std::string& key, Keys& ownKeys,
                                  const std::string& fallback = "")
{
    const Foam::dictionary& dict = parent.dictionary();
    const std::string name = !fallback.empty() && !dict.found(Foam::word(key))
                                 ? fallback
                                 : Table::names()[parent.choice(key, Table::names())];
    const std::string coeffsName = name + "Coeffs";
    const Keys modelKeys = Table::keysOf(name);
    const Foam::dictionary* sub = dict.findDict(Foam::word(coeffsName), Foam::keyType::LITERAL);
    ownKeys.push_back(coeffsName);
    if (sub)
    {
        // With <name>Coeffs present the model reads its coefficients there only.
        for (const std::string& k : modelKeys)
        {
            if (dict.found(Foam::word(k), Foam::keyType::LITERAL))
            {
                FatalIOErrorInFunction(dict)
                    << "Entry " << parent.qualified(k).c_str() << " in file "
                    << fileOf(dict).c_str() << " belongs in "
                    << parent.qualified(coeffsName).c_str()
                    << ": with that sub-dictionary present the model reads its coefficients "
                       "from it only"
                    << Foam::exit(Foam::FatalIOError);
            }
        }
    }
    else
    {
        ownKeys.insert(ownKeys.end(), modelKeys.begin(), modelKeys.end());
    }
    // <name>Coeffs holds the model's keys and nothing else (checked at once, with the allowed
    // list); in the flat layout the caller checks the dictionary with ownKeys.
    const Section where(sub ? *sub : dict, modelKeys, {},
                        sub ? parent.qualified(coeffsName) : parent.path(), sub != nullptr);
    const FoamCoefficients coeffs(where, sub ? modelKeys : ownKeys);
    typename Table::Variant model;
    where.check([&] { model = Table::read(parent.qualified(key), name, coeffs); });
    return model;
}

// Throws InputError unless 0 < value <= 1 (a fraction of a stable limit).
void requireFraction(const std::string& key, double value)
{
    if (!(value > 0.0 && value <= 1.0))
    {
        std::ostringstream msg;
        msg << "must lie in (0, 1] (a fraction of the stable time step limit), got " << value;
        throw dem::InputError(key, msg.str());
    }
}

constexpr long maxSeed = 1L << 53; // seeds above are not exact as dictionary numbers

} // namespace

void raiseInputError(const Foam::dictionary& demProperties, const dem::InputError& error)
{
    const Foam::dictionary& top = demProperties.topDict();
    const std::string& key = error.key();
    const auto slash = key.find('/');
    const Foam::dictionary* where = &top;
    if (slash != std::string::npos)
    {
        const Foam::dictionary* sub =
            top.findDict(Foam::word(key.substr(0, slash)), Foam::keyType::LITERAL);
        where = sub ? sub : where;
    }
    FatalIOErrorInFunction(*where)
        << "Bad value of " << key.c_str() << " in file " << fileOf(top).c_str() << ":" << Foam::nl
        << "    " << reason(error).c_str() << Foam::exit(Foam::FatalIOError);
    std::abort(); // not reached
}

int readDimension(const Foam::dictionary& demProperties)
{
    const Section top(demProperties, topKeys, ignoredTopKeys);
    return static_cast<int>(top.integer("dimension", 2, 3));
}

dem::GrainParameters readGrainParameters(const Foam::dictionary& particles)
{
    const Section s(particles, particlesKeys);
    dem::GrainParameters g;
    g.diameter = s.number("diameter");
    g.diameterSpread = s.number("diameterSpread");
    g.density = s.number("density");
    s.check([&] { g.validate(s.path()); });
    return g;
}

dem::ContactModel readContactModel(const Foam::dictionary& contact)
{
    const Section s(contact, contactKeys, {}, "", false);
    Keys keys = contactKeys;
    const dem::ContactModel model = readModel<dem::ContactModels>(s, "model", keys);
    s.checkKeys(keys);
    if (const auto* law = model.as<dem::LinearSpringDashpot>())
    {
        // libdem accepts ks = 0 (no tangential spring); in a case file it is a mistake.
        const std::string prefix = contact.found("linearSpringDashpotCoeffs")
                                       ? "contact/linearSpringDashpotCoeffs"
                                       : "contact";
        s.check(
            [&] {
                dem::requirePositive(prefix + "/tangentialStiffness",
                                     law->coeffs().tangentialStiffness);
            });
    }
    return model;
}

dem::CrustParameters readCrustParameters(const Foam::dictionary& crust, std::uint64_t& seed)
{
    const Section s(crust, crustKeys, {}, "", false);
    Keys keys = crustKeys;
    dem::CrustParameters c;
    // optional: parallelBond, the paper's, when the key is absent
    c.bond = readModel<dem::BondModels>(s, "bondModel", keys, dem::ParallelBond::typeName);
    s.checkKeys(keys);
    c.thickness = s.number("thickness");
    c.strength = s.number("strength");
    c.bondGap = s.number("bondGap");
    // optional, off by default: the dictionaries written before it keep their meaning
    c.bondToSand = crust.found("bondToSand") && s.flag("bondToSand");
    c.freeGrainsOnly = crust.found("freeGrainsOnly") && s.flag("freeGrainsOnly");
    // optional: finite plates and the base's own strength (docs/results.md, issue 21)
    for (const auto& [key, value] : {std::pair<const char*, double*>{"plateLength", &c.plateLength},
                                     {"crackWidth", &c.crackWidth},
                                     {"baseStrength", &c.baseStrength}})
    {
        if (crust.found(key))
        {
            *value = s.number(key);
        }
    }
    seed = static_cast<std::uint64_t>(s.integer("seed", 0, maxSeed));
    s.check(
        [&]
        {
            dem::requireInRange(s.qualified("thickness"), c.thickness, 0.0, HUGE_VAL);
            dem::requireInRange(s.qualified("strength"), c.strength, 0.0, HUGE_VAL);
            dem::requireInRange(s.qualified("bondGap"), c.bondGap, 0.0, 1.0);
            dem::CrustParameters
                plates; // (the plate keys only: the bond's are checked as installed)
            plates.plateLength = c.plateLength;
            plates.crackWidth = c.crackWidth;
            plates.baseStrength = c.baseStrength;
            plates.validate(s.path());
        });
    return c;
}

dem::BedParameters readBedParameters(const Foam::dictionary& bed)
{
    const Section s(bed, bedKeys);
    dem::BedParameters b;
    b.grains = s.integer("grains", 1, 100000000);
    b.length = s.number("length");
    b.height = s.number("height");
    b.width = s.number("width");
    b.cutHeight = s.number("cutHeight");
    b.cycles = static_cast<int>(s.integer("cycles", 1, 99));
    b.calmSpeed = s.number("calmSpeed");
    b.settleStiffnessScale = s.number("settleStiffnessScale");
    b.timeStepFactor = s.number("timeStepFactor");
    b.maxSettleTime = s.number("maxSettleTime");
    b.checkTime = s.number("checkTime");
    b.quench = s.flag("quench");
    b.seed = static_cast<std::uint64_t>(s.integer("seed", 0, maxSeed));
    if (bed.found("fixedBottom")) // optional: a held base (docs/bed.md, "A fixed bottom")
    {
        b.fixedBottom = s.number("fixedBottom");
    }
    s.check([&] { b.validate(s.path()); });
    return b;
}

FluidSettings readFluidSettings(const Foam::dictionary& fluid)
{
    const Section s(fluid, fluidKeys);
    FluidSettings f;
    f.density = s.number("density");
    f.kinematicViscosity = s.number("kinematicViscosity");
    s.check(
        [&]
        {
            dem::requirePositive(s.qualified("density"), f.density);
            dem::requirePositive(s.qualified("kinematicViscosity"), f.kinematicViscosity);
        });
    return f;
}

WindSettings readWindSettings(const Foam::dictionary& wind)
{
    const Section s(wind, windKeys, {}, "", false);
    Keys keys = windKeys;
    WindSettings w;
    w.dragModel = readModel<dem::DragModels>(s, "dragModel", keys);
    // optional: none, the mean wind, when the key is absent
    w.turbulence =
        readModel<dem::TurbulenceModels>(s, "turbulence", keys, dem::NoTurbulence::typeName);
    // optional: logLaw, the paper's wind, when the key is absent
    w.profile = readModel<dem::WindProfiles>(s, "profile", keys, dem::LogLaw::typeName);
    // optional: none, the paper's drag alone, when the key is absent
    w.lift = readModel<dem::LiftModels>(s, "liftModel", keys, dem::NoLift::typeName);
    s.checkKeys(keys);
    w.uStar = s.number("uStar");
    w.kappa = s.number("kappa");
    w.roughness = s.number("roughness");
    w.zeroPlaneDepth = s.number("zeroPlaneDepth");
    w.exposureInterval = static_cast<int>(s.integer("exposureInterval", 1, 1000000));
    s.check(
        [&]
        {
            dem::requireInRange(s.qualified("uStar"), w.uStar, 0.0, HUGE_VAL);
            dem::requirePositive(s.qualified("kappa"), w.kappa);
            dem::requirePositive(s.qualified("roughness"), w.roughness);
            dem::requireInRange(s.qualified("zeroPlaneDepth"), w.zeroPlaneDepth, 0.0, HUGE_VAL);
        });
    return w;
}

CouplingSettings readCouplingSettings(const Foam::dictionary& coupling)
{
    const Section s(coupling, couplingKeys);
    CouplingSettings c;
    c.mode = couplingModes[s.choice("mode", namesOf(couplingModes))];
    if (!c.coupled() && coupling.found("bed"))
    {
        s.check(
            [&]
            {
                throw dem::InputError(s.qualified("bed"),
                                      "belongs to the coupled modes (twoWay with a solved flow); "
                                      "coupling/mode is prescribed");
            });
    }
    if (c.coupled())
    {
        c.interval = static_cast<int>(s.integer("interval", 0, 1000000));
        c.spinUpTime = s.number("spinUpTime");
        c.initialFlow = static_cast<CouplingSettings::InitialFlow>(
            s.choice("initialFlow", {"logLaw", "fields", "spinUp"}));
        c.channelHeight = s.number("channelHeight");
        // Optional: the flow's largest Courant number a run may start with.
        if (coupling.found("maxCourant"))
        {
            c.maxCourant = s.number("maxCourant");
        }
        // Optional: the bed as the flow's wall (the default) or inside the flow (porous).
        if (coupling.found("bed"))
        {
            c.bed = static_cast<CouplingSettings::Bed>(s.choice("bed", {"wall", "porous"}));
        }
        if (c.porous())
        {
            c.bedDepth = s.number("bedDepth");
            c.kernelWidth = s.number("kernelWidth");
            if (coupling.found("kernelHeight"))
            {
                c.kernelHeight = s.number("kernelHeight");
            }
        }
        s.check(
            [&]
            {
                dem::requireInRange(s.qualified("spinUpTime"), c.spinUpTime, 0.0, HUGE_VAL);
                dem::requirePositive(s.qualified("channelHeight"), c.channelHeight);
                dem::requirePositive(s.qualified("maxCourant"), c.maxCourant);
                if (c.porous() && !c.twoWay())
                {
                    throw dem::InputError(s.qualified("bed"),
                                          "porous needs coupling/mode twoWay (the porous bed is "
                                          "the grains inside the flow that they slow down; "
                                          "oneWay's flow does not feel them): got mode " +
                                              std::string(name(c.mode)));
                }
                if (c.porous())
                {
                    dem::requirePositive(s.qualified("bedDepth"), c.bedDepth);
                    dem::requirePositive(s.qualified("kernelWidth"), c.kernelWidth);
                    dem::requireInRange(s.qualified("kernelHeight"), c.kernelHeight, 0.0, HUGE_VAL);
                }
            });
    }
    return c;
}

NumericsSettings readNumericsSettings(const Foam::dictionary& numerics)
{
    const Section s(numerics, numericsKeys);
    NumericsSettings n;
    n.stiffnessScale = s.number("stiffnessScale");
    n.timeStepFactor = s.number("timeStepFactor");
    n.skin = s.number("skin");
    // Optional: a parallel run's parts along z (3D; docs/parallel.md).
    n.slabsAlongZ =
        numerics.found("slabsAlongZ") ? static_cast<int>(s.integer("slabsAlongZ", 1, 1 << 20)) : 1;
    n.balanceSlabs = numerics.found("balanceSlabs") && s.flag("balanceSlabs");
    // Optional: the spatial sort of the grains every N list rebuilds (docs/numerics.md).
    n.sortInterval = numerics.found("sortInterval")
                         ? static_cast<int>(s.integer("sortInterval", 0, 1000000000))
                         : 0;
    n.sleeping.enabled = s.flag("sleeping");
    // The coefficients are needed when sleeping is on, and checked whenever they are given.
    if (n.sleeping.enabled || numerics.findDict("sleepingCoeffs", Foam::keyType::LITERAL))
    {
        const Section c(s.dict("sleepingCoeffs", sleepingKeys), sleepingKeys, {},
                        s.qualified("sleepingCoeffs"));
        n.sleeping.speed = c.number("speed");
        n.sleeping.forceTolerance = c.number("forceTolerance");
        n.sleeping.checkInterval = static_cast<int>(c.integer("checkInterval", 1, 1000000000));
        n.sleeping.quietChecks = static_cast<int>(c.integer("quietChecks", 1, 1000000000));
        c.check([&] { n.sleeping.validate(); });
    }
    s.check(
        [&]
        {
            dem::requirePositive(s.qualified("stiffnessScale"), n.stiffnessScale);
            requireFraction(s.qualified("timeStepFactor"), n.timeStepFactor);
            dem::requirePositive(s.qualified("skin"), n.skin);
            if (n.sortInterval > 0 && n.sleeping.enabled)
            {
                throw dem::InputError(s.qualified("sortInterval"),
                                      "must be 0 (or absent) with numerics/sleeping on, got " +
                                          std::to_string(n.sortInterval) +
                                          ": the sort renumbers the grains, which the sleeping "
                                          "grains' kept loads do not follow");
            }
        });
    return n;
}

dem::SupplySettings readSupplySettings(const Foam::dictionary& bombardment)
{
    const Section s(bombardment, bombardmentKeys);
    dem::SupplySettings b;
    b.massFlux = s.number("massFlux");
    b.height = s.number("height");
    b.speed = s.number("speed");
    b.angleDeg = s.number("angle");
    // optional
    auto optional = [&](const char* key, double& value)
    {
        if (bombardment.found(key))
        {
            value = s.number(key);
        }
    };
    optional("heightRange", b.heightRange);
    optional("startTime", b.startTime);
    optional("splashTime", b.splashTime);
    optional("splashRadius", b.splashRadius);
    optional("sampleInterval", b.sampleInterval);
    if (bombardment.found("seed"))
    {
        b.seed = s.integer("seed", 0, 1000000000);
    }
    s.check([&] { b.validate(); });
    return b;
}

CaseSettings readCaseSettings(const Foam::dictionary& demProperties)
{
    const Section top(demProperties, topKeys, ignoredTopKeys);
    CaseSettings c;
    c.dimension = readDimension(demProperties);
    c.particles = readGrainParameters(top.dict("particles", particlesKeys));
    c.contact = readContactModel(top.dict("contact", contactKeys));
    c.crust = readCrustParameters(top.dict("crust", crustKeys), c.crustSeed);
    c.bed = readBedParameters(top.dict("bed", bedKeys));
    c.fluid = readFluidSettings(top.dict("fluid", fluidKeys));
    c.wind = readWindSettings(top.dict("wind", windKeys));
    c.coupling = readCouplingSettings(top.dict("coupling", couplingKeys));
    c.numerics = readNumericsSettings(top.dict("numerics", numericsKeys));
    c.bombarded = demProperties.found("bombardment");
    if (c.bombarded)
    {
        c.supply = readSupplySettings(top.dict("bombardment", bombardmentKeys));
    }

    top.check(
        [&]
        {
            // The crust is the top crust/thickness diameters of the bed, whose surface lies at
            // about bed/cutHeight diameters: a thicker crust would bond the whole bed silently.
            if (c.crust.thickness > c.bed.cutHeight)
            {
                std::ostringstream msg;
                msg << "must lie in [0, " << c.bed.cutHeight << "]: the crust cannot be thicker "
                    << "than the bed (bed height bed/cutHeight = " << c.bed.cutHeight << " D), got "
                    << c.crust.thickness;
                throw dem::InputError("crust/thickness", msg.str());
            }
            if (c.crust.plateLength > c.bed.length)
            {
                std::ostringstream msg;
                msg << "must be at most the bed's length bed/length = " << c.bed.length
                    << " d (one plate is the whole bed), got " << c.crust.plateLength;
                throw dem::InputError("crust/plateLength", msg.str());
            }
            // installCrust bonds the pairs of the neighbour list closer than bondGap d; a skin
            // narrower than that gap would silently miss some of them.
            const double gap = c.crust.bondGap * c.particles.diameter;
            if (c.hasCrust() && c.skinLength() < gap)
            {
                std::ostringstream msg;
                msg << "must be at least crust/bondGap d / d_min = " << gap / c.smallestDiameter()
                    << " (the skin is in smallest diameters) so that every pair within the bond "
                       "gap "
                       "is found, got "
                    << c.numerics.skin;
                throw dem::InputError("numerics/skin", msg.str());
            }
            // The porous bed: the mesh's bottom lies bedDepth d below the bed's surface, inside
            // the bed, whose surface lies near bed/cutHeight d.
            if (c.coupling.porous() && c.coupling.bedDepth >= c.bed.cutHeight)
            {
                std::ostringstream msg;
                msg << "must be below the bed's height bed/cutHeight = " << c.bed.cutHeight
                    << " d (the mesh's bottom lies bedDepth d below the bed's surface, inside the "
                       "bed), got "
                    << c.coupling.bedDepth;
                throw dem::InputError("coupling/bedDepth", msg.str());
            }
            if (c.coupling.porous() && c.numerics.sleeping.enabled)
            {
                throw dem::InputError("numerics/sleeping",
                                      "must be off with coupling/bed porous (a sleeping grain "
                                      "keeps its drag, which the porous bed's flow changes every "
                                      "step), got on");
            }
            // The profile shapes the prescribed wind; a solved flow carries its own stress.
            if (!std::holds_alternative<dem::LogLaw>(c.wind.profile) && c.coupling.coupled())
            {
                throw dem::InputError(
                    "wind/profile", std::string("must be logLaw (or absent) with coupling/mode ") +
                                        name(c.coupling.mode) + ", got " +
                                        dem::modelName(c.wind.profile) +
                                        ": the profile shapes the prescribed wind (coupling/mode "
                                        "prescribed); a solved flow carries its own stress");
            }
            // Gusts: the surface layer's statistics belong to the prescribed wind, the solved
            // flow's k and epsilon to the coupled modes; a sleeping grain would keep one gust.
            const bool surfaceLayer = std::holds_alternative<dem::SurfaceLayer>(c.wind.turbulence);
            const bool kEpsilon = std::holds_alternative<dem::KEpsilonGusts>(c.wind.turbulence);
            if ((surfaceLayer && c.coupling.coupled()) || (kEpsilon && !c.coupling.coupled()))
            {
                throw dem::InputError(
                    "wind/turbulence",
                    std::string("must be ") +
                        (surfaceLayer ? "kEpsilon or none" : "surfaceLayer or none") +
                        " with coupling/mode " + name(c.coupling.mode) + ", got " +
                        dem::modelName(c.wind.turbulence) +
                        ": surfaceLayer gives the prescribed wind's gusts, kEpsilon those of "
                        "the solved flow (coupling/mode oneWay or twoWay)");
            }
            if ((surfaceLayer || kEpsilon) && c.numerics.sleeping.enabled)
            {
                throw dem::InputError("numerics/sleeping",
                                      "must be off with gusts (wind/turbulence " +
                                          std::string(dem::modelName(c.wind.turbulence)) +
                                          "): a sleeping grain keeps its drag, which the gusts "
                                          "change at every sample; got on");
            }
            // A coupled run's ranks exchange with the cells of their own slab: the mesh is
            // decomposed into even slabs.
            if (c.numerics.balanceSlabs && c.coupling.coupled())
            {
                throw dem::InputError("numerics/balanceSlabs",
                                      "must be false (or absent) in the coupled modes, whose "
                                      "slabs are the mesh's even decomposition, got true");
            }
        });
    return c;
}

} // namespace entrain
