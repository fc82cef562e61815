// How the mesh follows the body, read from a case's /motion/meshMotion (issue 6, item 4):
// the inner region measured along an axis (the water entry's layers) and its errors, which
// name the case file and the key. On the floating-sphere wedge case, set up but not run.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/case/CaseFile.h"
#include "io/setup/CaseRun.h"
#include "io/setup/MeshFromCase.h"
#include "io/setup/MotionFromCase.h"

using namespace keelson;
using nlohmann::json;

namespace {

const std::filesystem::path caseFile = std::filesystem::path(KEELSON_SOURCE_DIR) / "resources" /
                                       "cases" / "floatingSphereWedge" / "floatingSphereWedge.json";

json layeredMotion(const json& axis)
{
    json motion = loadCase(caseFile).at("motion");
    motion["meshMotion"] = {{"mode", "innerRegion"}, {"innerRegionAxis", axis},
                            {"innerDistance", 0.1},  {"outerDistance", 0.5},
                            {"slipPatches", {"walls"}}};
    return motion;
}

std::string setupError(const json& motion, const PolyMesh& mesh)
{
    try {
        bodyFromCase(motion, Vec3(0, 0, -9.81), mesh, caseFile);
    } catch (const CaseSetupError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(MeshMotionFromCase, InnerRegionAxisIsReadAndAZeroAxisIsRefusedNamingTheKey)
{
    const json document = loadCase(caseFile);
    const PolyMesh mesh = meshFromCase(document.at("mesh"), caseFile);

    const BodyFromCase body = bodyFromCase(layeredMotion({0, 0, 3}), Vec3(0, 0, -9.81), mesh,
                                           caseFile);
    EXPECT_EQ(body.meshMotion.mode, MeshMotionSettings::Mode::InnerRegion);
    EXPECT_EQ(body.meshMotion.innerRegionAxis, Vec3(0, 0, 3));
    EXPECT_EQ(body.meshMotion.innerDistance, 0.1);
    EXPECT_EQ(body.meshMotion.outerDistance, 0.5);

    const std::string message = setupError(layeredMotion({0, 0, 0}), mesh);
    EXPECT_NE(message.find("floatingSphereWedge.json: /motion/meshMotion/innerRegionAxis: the "
                           "axis must not be zero"),
              std::string::npos)
        << message;
}
