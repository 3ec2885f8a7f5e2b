// The JSON reader of foamCoupling (createBed reads a bed's creation time back with it): members in
// any order and layout, strings holding the key's text, nested values, null, malformed text.
#include "TextOutput.H"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using entrain::jsonTopLevelNumber;

TEST(JsonReader, FindsATopLevelNumberInAnyLayout)
{
    EXPECT_EQ(jsonTopLevelNumber("{\"creationTime\": 12.5}", "creationTime"), 12.5);
    EXPECT_EQ(jsonTopLevelNumber("{\n  \"a\": 1,\n  \"creationTime\":-3e2\n}", "creationTime"),
              -300);
    EXPECT_EQ(jsonTopLevelNumber("{\"a\":{\"creationTime\":1},\"creationTime\":2}", "creationTime"),
              2);
}

TEST(JsonReader, IgnoresTheKeyInsideStringsAndNestedValues)
{
    const std::string text =
        "{\"note\": \"\\\"creationTime\\\": 7\", \"list\": [1, {\"creationTime\": 8}]}";
    EXPECT_TRUE(std::isnan(jsonTopLevelNumber(text, "creationTime")));
}

TEST(JsonReader, NullAndAbsentAreNaN)
{
    EXPECT_TRUE(std::isnan(jsonTopLevelNumber("{\"creationTime\": null}", "creationTime")));
    EXPECT_TRUE(std::isnan(jsonTopLevelNumber("{}", "creationTime")));
}

TEST(JsonReader, RefusesWhatIsNotAnObject)
{
    EXPECT_THROW(jsonTopLevelNumber("", "creationTime"), std::runtime_error);
    EXPECT_THROW(jsonTopLevelNumber("[1, 2]", "creationTime"), std::runtime_error);
    EXPECT_THROW(jsonTopLevelNumber("{\"creationTime\" 1}", "creationTime"), std::runtime_error);
}
