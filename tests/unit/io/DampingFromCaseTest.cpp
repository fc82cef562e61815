// The case file's /waveDamping zones (io/setup/DampingFromCase.h): read as the solver's
// zones, checked by the schema and at setup with messages naming file, pointer and reason.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/case/CaseFile.h"
#include "io/setup/CaseRun.h"
#include "io/setup/DampingFromCase.h"

using namespace keelson;
using nlohmann::json;

namespace {

json beach()
{
    return json::parse(R"({"name": "outlet", "type": "planar", "origin": [-7, 0, 0],
                           "direction": [-1, 0, 0], "start": 0, "end": 2.5, "rate": 4,
                           "referenceVelocity": [1.2, 0, 0]})");
}

std::string setupMessage(const json& zones)
{
    try {
        dampingZonesFromCase(zones, "tank.json");
    } catch (const CaseSetupError& e) {
        return e.what();
    }
    return "accepted";
}

const std::filesystem::path kWaterEntry =
    std::filesystem::path(KEELSON_SOURCE_DIR) / "resources" / "cases" / "waterEntry" /
    "waterEntry.json";

}  // namespace

TEST(DampingFromCase, ZonesReadAsTheSolverZones)
{
    const std::vector<DampingZone> zones = dampingZonesFromCase(json::array({beach()}), "tank.json");
    ASSERT_EQ(zones.size(), 1u);
    EXPECT_EQ(zones[0].distance, DampingDistance::Planar);
    EXPECT_EQ(zones[0].origin, Vec3(-7, 0, 0));
    EXPECT_EQ(zones[0].direction, Vec3(-1, 0, 0));
    EXPECT_EQ(zones[0].start, 0.0);
    EXPECT_EQ(zones[0].end, 2.5);
    EXPECT_EQ(zones[0].rate, 4.0);
    EXPECT_EQ(zones[0].referenceVelocity, Vec3(1.2, 0, 0));
    // 1 m into the zone of 2.5 m: s = 0.4.
    EXPECT_NEAR(dampingRate(zones[0], Vec3(-8, 3, -1)), 4 * 0.5 * (1 - std::cos(0.4 * std::numbers::pi)), 1e-14);
    EXPECT_EQ(describeDampingZone(zones[0], "outlet"),
              "wave damping 'outlet': distance from the plane through (-7, 0, 0) m along "
              "(-1, 0, 0), from 0 m to 2.5 m, rate up to 4 1/s, towards (1.2, 0, 0) m/s");
}

TEST(DampingFromCase, UnusableZoneNamesFilePointerAndReason)
{
    json zone = beach();
    zone["end"] = -1;
    EXPECT_EQ(setupMessage(json::array({beach(), zone})),
              "tank.json: /waveDamping/1: damping zone 'outlet': end must lie beyond start "
              "(0 m), got -1 m");
    zone = beach();
    zone["direction"] = json::array({0, 0, 0});
    EXPECT_EQ(setupMessage(json::array({zone})),
              "tank.json: /waveDamping/0: damping zone 'outlet': direction must be a non-zero "
              "finite vector");
}

TEST(DampingFromCase, SchemaChecksTheZones)
{
    json document = loadCase(kWaterEntry);
    ASSERT_TRUE(validateCase(document, "waterEntry.json").empty());
    EXPECT_EQ(document["waveDamping"][0]["referenceVelocity"], json::array({0, 0, 0}));
    document["waveDamping"][0]["type"] = "spherical";
    std::vector<CaseProblem> problems = validateCase(document, "waterEntry.json");
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].kind, CaseErrorKind::InvalidValue);
    EXPECT_EQ(problems[0].jsonPointer, "/waveDamping/0/type");
    document = loadCase(kWaterEntry);
    document["waveDamping"][0]["rate"] = -3;
    problems = validateCase(document, "waterEntry.json");
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].jsonPointer, "/waveDamping/0/rate");
    document = loadCase(kWaterEntry);
    document["waveDamping"][0].erase("end");
    problems = validateCase(document, "waterEntry.json");
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_NE(problems[0].message().find("'end'"), std::string::npos);
}
