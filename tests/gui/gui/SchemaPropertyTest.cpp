// The property editor's view of the schema: units, limits, words and defaults read from
// the schema at any place of a case, and values parsed from what a person types.
#include <gtest/gtest.h>

#include "GuiTestSupport.h"
#include "gui/document/SchemaProperty.h"
#include "gui/document/ValueText.h"

namespace keelson::gui {
namespace {

using nlohmann::json;

TEST(SchemaProperty, UnitsLimitsAndDefaultsComeFromTheSchema)
{
    const json doc = test::exampleCase();
    const PropertySchema maxCo = describeProperty(doc, "/solver/maxCo");
    ASSERT_TRUE(maxCo.known);
    EXPECT_EQ(maxCo.unit, "-");
    EXPECT_EQ(maxCo.description, "Largest Courant number allowed by the adaptive time step");
    ASSERT_TRUE(maxCo.minimum && maxCo.maximum);
    EXPECT_EQ(*maxCo.minimum, 0.0);
    EXPECT_TRUE(maxCo.minimumExclusive);
    EXPECT_EQ(*maxCo.maximum, 100.0);
    EXPECT_EQ(maxCo.defaultValue, json(1));
    EXPECT_EQ(maxCo.rangeText(), "> 0, \u2264 100");

    const PropertySchema gravity = describeProperty(doc, "/fluids/gravity");
    EXPECT_EQ(gravity.unit, "m/s^2");
    EXPECT_TRUE(gravity.allows("array"));
    EXPECT_EQ(gravity.itemTypes, std::vector<std::string>{"number"});
    EXPECT_EQ(gravity.minItems, 3u);
}

TEST(SchemaProperty, FollowsReferencesNamedMembersAndTheChosenBranch)
{
    const json doc = test::exampleCase();
    // boundaryConditions is keyed by patch names; each entry is a $ref'd definition.
    EXPECT_TRUE(describeProperty(doc, "/boundaryConditions").namedMembers);
    const PropertySchema type = describeProperty(doc, "/boundaryConditions/leftWall/U/type");
    ASSERT_FALSE(type.choices.empty());
    EXPECT_NE(std::find(type.choices.begin(), type.choices.end(), json("noSlip")), type.choices.end());
    // The mesh is oneOf blocks / OpenFOAM; the blocks branch describes convertToMeters.
    const PropertySchema scale = describeProperty(doc, "/mesh/convertToMeters");
    EXPECT_TRUE(scale.known);
    EXPECT_FALSE(scale.description.empty());
    // An array item: a probe's location.
    EXPECT_EQ(describeProperty(doc, "/monitors/probes/0/location").unit, "m");
    // An absent optional section is still described.
    const PropertySchema motion = describeProperty(doc, "/motion");
    EXPECT_TRUE(motion.known);
    EXPECT_TRUE(motion.isRequired("mass"));
    // A key the schema does not know.
    EXPECT_FALSE(describeProperty(doc, "/solver/maxCourant").known);
}

TEST(SchemaProperty, SkeletonsMeetTheLimitsOfTheirKeys)
{
    const json doc = test::exampleCase();
    const json probe = skeletonValue(doc, "/monitors/probes/1");
    EXPECT_TRUE(probe.contains("name"));
    ASSERT_TRUE(probe.contains("location"));
    EXPECT_EQ(probe["location"], json({0.0, 0.0, 0.0}));
    // motion.mass is > 0: the skeleton's mass must be admissible.
    EXPECT_GT(skeletonValue(doc, "/motion")["mass"].get<double>(), 0.0);
}

TEST(ValueText, ParsesWhatAPersonTypesByTheSchemaType)
{
    const json doc = test::exampleCase();
    const PropertySchema tolerance = describeProperty(doc, "/solver/pressure/tolerance");
    EXPECT_EQ(parseValue("1e-6", tolerance).value, json(1e-6));
    EXPECT_FALSE(parseValue("small", tolerance).value);
    EXPECT_FALSE(parseValue("small", tolerance).reason.empty());

    const PropertySchema gravity = describeProperty(doc, "/fluids/gravity");
    EXPECT_EQ(parseValue("0 -9.81 0", gravity).value, json({0, -9.81, 0}));
    EXPECT_EQ(parseValue("0, -9.81, 0", gravity).value, json({0, -9.81, 0}));
    EXPECT_EQ(formatValue(json({0, -9.81, 0})), "0, -9.81, 0");

    const PropertySchema correctors = describeProperty(doc, "/solver/nCorrectors");
    EXPECT_EQ(parseValue("4", correctors).value, json(4));
    EXPECT_FALSE(parseValue("4.5", correctors).value);

    const PropertySchema flag = describeProperty(doc, "/solver/adjustTimeStep");
    EXPECT_EQ(parseValue("false", flag).value, json(false));

    const PropertySchema ddt = describeProperty(doc, "/solver/schemes/ddt");
    EXPECT_EQ(parseValue("backward", ddt).value, json("backward"));
    EXPECT_FALSE(parseValue("CrankNicolson", ddt).value);
}

}  // namespace
}  // namespace keelson::gui
