// The case's hull and towing-tank domain (io/ship): which surface is the hull, the
// waterline and perpendiculars from /hydrostatics and /domain, the speed given as U, Fr or
// Re, and errors that name the case file and the JSON pointer.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/geometry/StlWriter.h"
#include "io/setup/CaseRun.h"
#include "io/ship/DomainFromCase.h"
#include "io/ship/HullFromCase.h"
#include "solver/geometry/ClosedFormBodies.h"

namespace keelson {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
// STL stores single-precision coordinates: -0.6 m reads back as -0.60000002 m.
constexpr double kStl = 1e-6;

class ShipFromCase : public ::testing::Test {
protected:
    void SetUp() override
    {
        folder_ = fs::temp_directory_path() / ("keelson-ShipFromCase-" + std::to_string(::getpid()));
        fs::create_directories(folder_);
        // A 4 m x 1 m x 1 m box hull, keel at z = -0.6 m, from x = 0 to 4 m.
        writeStl(folder_ / "box.stl", makeBox(Vec3(0, -0.5, -0.6), Vec3(4, 0.5, 0.4)));
        writeStl(folder_ / "rudder.stl", makeBox(Vec3(-0.2, -0.05, -0.5), Vec3(0, 0.05, 0)));
        caseFile_ = folder_ / "ship.json";
        doc_ = Json::parse(R"({
          "fluids": {"water": {"density": 1000, "kinematicViscosity": 1e-6},
                     "gravity": [0, 0, -9.81]},
          "geometry": {"surfaces": [{"name": "rudder", "file": "rudder.stl"},
                                    {"name": "hull", "file": "box.stl"}]}
        })");
    }
    void TearDown() override { fs::remove_all(folder_); }

    HydrostaticHull hull()
    {
        const std::size_t index = hullSurfaceIndex(doc_, "", caseFile_);
        return hydrostaticHullFromCase(doc_, index, importCaseSurface(doc_, index, caseFile_),
                                       caseFile_);
    }

    fs::path folder_, caseFile_;
    Json doc_;
};

TEST_F(ShipFromCase, TheHullIsTheSurfaceNamedHullOrTheOneTheCaseNames)
{
    EXPECT_EQ(hullSurfaceIndex(doc_, "", caseFile_), 1u);
    doc_["hydrostatics"]["hull"] = "rudder";
    EXPECT_EQ(hullSurfaceIndex(doc_, "", caseFile_), 0u);
    EXPECT_EQ(hullSurfaceIndex(doc_, "hull", caseFile_), 1u);  // the option wins
    doc_["hydrostatics"]["hull"] = "keel";
    try {
        hullSurfaceIndex(doc_, "", caseFile_);
        FAIL() << "an unknown hull name was accepted";
    } catch (const HullSetupError& e) {
        EXPECT_EQ(e.reason(), HullSetupError::Reason::NoSuchSurface);
        EXPECT_NE(std::string(e.what()).find("ship.json: /hydrostatics/hull: no surface named "
                                             "'keel' (surfaces: rudder, hull)"),
                  std::string::npos)
            << e.what();
    }
}

TEST_F(ShipFromCase, AMissingSurfaceFileIsNamedWithItsPointer)
{
    doc_["geometry"]["surfaces"][1]["file"] = "gone.stl";
    try {
        importCaseSurface(doc_, 1, caseFile_);
        FAIL() << "a missing file was accepted";
    } catch (const HullSetupError& e) {
        EXPECT_EQ(e.reason(), HullSetupError::Reason::MissingFile);
        EXPECT_NE(std::string(e.what()).find("/geometry/surfaces/1/file: surface file"),
                  std::string::npos)
            << e.what();
    }
}

TEST_F(ShipFromCase, TheDomainStandsOnTheWaterlineOfTheDraft)
{
    doc_["hydrostatics"]["draft"] = 0.5;
    doc_["domain"] = Json::parse(R"({"speed": {"reynolds": 4e6}, "halfDomain": false})");
    const CaseDomain d = towingTankDomainFromCase(doc_, hull(), caseFile_);
    // Exact for the box: the waterline 0.5 m above the keel at z = -0.6 m, its ends at
    // x = 0 and 4 m; Re = U L / nu gives U = 4e6 x 1e-6 / 4 = 1 m/s.
    EXPECT_NEAR(d.hull.waterline, -0.1, kStl);
    EXPECT_NEAR(d.hull.aftPerpendicular, 0.0, kStl);
    EXPECT_NEAR(d.hull.forwardPerpendicular, 4.0, kStl);
    EXPECT_NEAR(d.hull.beam, 1.0, kStl);
    EXPECT_NEAR(d.speed.velocity, 1.0, kStl);
    EXPECT_NEAR(d.speed.froude, 1.0 / std::sqrt(9.81 * 4.0), kStl);
    // Defaults 1.5 L ahead, 3 L behind, 1.5 L to each side and below, 0.5 L above.
    EXPECT_NEAR(d.domain.max.x(), 4.0 + 6.0, kStl);
    EXPECT_NEAR(d.domain.min.x(), -12.0, kStl);
    EXPECT_NEAR(d.domain.min.y(), -6.0, kStl);
    EXPECT_NEAR(d.domain.min.z(), -0.1 - 6.0, kStl);
    EXPECT_NEAR(d.domain.max.z(), -0.1 + 2.0, kStl);
}

TEST_F(ShipFromCase, GivenWaterlineAndPerpendicularsOverrideTheHulls)
{
    doc_["hydrostatics"]["draft"] = 0.5;  // /domain/waterline wins
    doc_["domain"] = Json::parse(R"({"speed": {"velocity": 2}, "waterline": 0.0,
                                     "perpendiculars": {"aft": 0.5, "forward": 3.5},
                                     "upstream": 1, "downstream": 2})");
    const CaseDomain d = towingTankDomainFromCase(doc_, hull(), caseFile_);
    EXPECT_NEAR(d.hull.waterline, 0.0, kStl);
    EXPECT_NEAR(d.domain.length, 3.0, kStl);
    EXPECT_NEAR(d.domain.max.x(), 3.5 + 3.0, kStl);
    EXPECT_NEAR(d.domain.min.x(), 0.5 - 6.0, kStl);
    EXPECT_NEAR(d.domain.min.y(), 0.0, kStl);  // half domain by default
    EXPECT_NEAR(d.speed.reynolds, 2.0 * 3.0 / 1e-6, 1e-3);
}

TEST_F(ShipFromCase, AWaterlineAboveTheHullIsRefusedWithItsPlace)
{
    doc_["domain"] = Json::parse(R"({"speed": {"froude": 0.3}, "waterline": 0.7})");
    try {
        towingTankDomainFromCase(doc_, hull(), caseFile_);
        FAIL() << "a waterline above the deck was accepted";
    } catch (const CaseSetupError& e) {
        EXPECT_NE(std::string(e.what()).find("ship.json: /domain/waterline: the waterline lies "
                                             "1.3 m above the keel of 'hull', outside the "
                                             "hull's depth (0, 1] m"),
                  std::string::npos)
            << e.what();
    }
}

TEST_F(ShipFromCase, DriftOnTheHalfDomainIsRefusedNamingTheDomain)
{
    doc_["hydrostatics"]["draft"] = 0.5;
    doc_["domain"] = Json::parse(R"({"speed": {"froude": 0.3}, "driftAngle": 10})");
    try {
        towingTankDomainFromCase(doc_, hull(), caseFile_);
        FAIL() << "drift with a half domain was accepted";
    } catch (const CaseSetupError& e) {
        EXPECT_NE(std::string(e.what()).find("ship.json: /domain: "), std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace keelson
