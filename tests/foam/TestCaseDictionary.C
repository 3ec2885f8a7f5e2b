// Reading constant/demProperties (foamCoupling/DemDictionary.C) into the engine's settings, on
// the reference case's dictionary (cases/sandBed) with one key changed:
//   - numerics/sortInterval, optional: absent it is 0 (the sort off); given, it reaches the
//     engine's settings (entrain::engineSettings, which entrainFoam's simulation is made with);
//   - a negative or fractional value, and a value with numerics/sleeping on, stop with the
//     FatalIOError of a bad value naming the key and what is allowed.
// The errors are thrown (FatalIOError.throwExceptions) instead of ending the program.
#include "BedSetup.H"
#include "DemDictionary.H"

#include "IFstream.H"
#include "IStringStream.H"
#include "dictionary.H"
#include "error.H"

#include <gtest/gtest.h>

#include <string>

namespace
{

// The reference case's demProperties with the entries of `numerics` (dictionary text, e.g.
// "sortInterval 10;") merged into its numerics.
Foam::dictionary referenceCase(const std::string& numerics = "")
{
    Foam::IFstream file(ENTRAIN_REFERENCE_CASE "/constant/demProperties");
    Foam::dictionary dict(file);
    Foam::IStringStream patch("numerics { " + numerics + " }");
    dict.merge(Foam::dictionary(patch));
    return dict;
}

// The message of the FatalIOError that reading dict raises ("" if it reads).
std::string readingError(const Foam::dictionary& dict)
{
    const bool throwing = Foam::FatalIOError.throwExceptions();
    std::string message;
    try
    {
        entrain::readCaseSettings(dict);
    }
    catch (const Foam::IOerror& e)
    {
        message = e.message();
    }
    Foam::FatalIOError.throwExceptions(throwing);
    return message;
}

} // namespace

TEST(CaseDictionary, SortIntervalIsOffWhenAbsentAndReachesTheEngine)
{
    const entrain::CaseSettings absent = entrain::readCaseSettings(referenceCase());
    EXPECT_EQ(absent.numerics.sortInterval, 0);
    EXPECT_EQ(entrain::engineSettings<2>(absent).sortInterval, 0);
    const entrain::CaseSettings given =
        entrain::readCaseSettings(referenceCase("sortInterval 10;"));
    EXPECT_EQ(given.numerics.sortInterval, 10);
    EXPECT_EQ(entrain::engineSettings<2>(given).sortInterval, 10);
    EXPECT_EQ(entrain::engineSettings<3>(given).sortInterval, 10);
    EXPECT_EQ(readingError(referenceCase("sortInterval 0;")), "");
}

TEST(CaseDictionary, NegativeOrFractionalSortIntervalIsRefusedNamingTheKey)
{
    const std::string negative = readingError(referenceCase("sortInterval -1;"));
    EXPECT_NE(negative.find("Bad value of numerics/sortInterval"), std::string::npos) << negative;
    EXPECT_NE(negative.find("must be an integer in [0, 1000000000], got -1"), std::string::npos)
        << negative;
    const std::string fraction = readingError(referenceCase("sortInterval 2.5;"));
    EXPECT_NE(fraction.find("numerics/sortInterval"), std::string::npos) << fraction;
    EXPECT_NE(fraction.find("must be an integer"), std::string::npos) << fraction;
}

TEST(CaseDictionary, SortIntervalWithSleepingGrainsIsRefusedNamingBothKeys)
{
    const std::string message = readingError(referenceCase("sortInterval 10; sleeping on;"));
    EXPECT_NE(message.find("Bad value of numerics/sortInterval"), std::string::npos) << message;
    EXPECT_NE(message.find("must be 0 (or absent) with numerics/sleeping on, got 10"),
              std::string::npos)
        << message;
    // (sleeping alone reads)
    EXPECT_EQ(readingError(referenceCase("sleeping on;")), "");
}
