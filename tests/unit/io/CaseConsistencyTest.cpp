// Rules between parts of a case: block-mesh faces and indices, boundary conditions for
// exactly the mesh's patches and of kinds the patch types allow, times, regions, names
// that figures and the body refer to, propeller geometry and open-water tables.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/case/CaseFile.h"

namespace keelson {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const fs::path kCases = fs::path(KEELSON_TEST_DATA_DIR) / "cases";
const fs::path kDamBreak = fs::path(KEELSON_SOURCE_DIR) / "resources/cases/damBreak/damBreak.json";

Json damBreak()
{
    return Json::parse(std::ifstream(kDamBreak));
}

Json allSections()
{
    return Json::parse(std::ifstream(kCases / "allSections.json"));
}

std::vector<std::string> messages(const Json& document)
{
    std::vector<std::string> result;
    for (const CaseProblem& problem : validateCase(document, "c.json")) {
        result.push_back(problem.message());
    }
    return result;
}

CaseErrorKind firstKind(const Json& document)
{
    return validateCase(document, "c.json").at(0).kind;
}

using Messages = std::vector<std::string>;

TEST(CaseConsistency, PatchFacesMustBeBoundaryFacesOfBlocks)
{
    Json document = damBreak();
    Json& faces = document["mesh"]["patches"][4]["faces"];
    faces.push_back({1, 5, 6, 2});    // the obstacle's front: no block has it
    faces.push_back({4, 5, 17, 16});  // shared by blocks 0 and 2
    faces.push_back({0, 4, 5, 1});    // already the first face of this patch
    EXPECT_EQ(
        messages(document),
        (Messages{"c.json: /mesh/patches/4/faces/10: face [1, 5, 6, 2] is not a face of any block",
                  "c.json: /mesh/patches/4/faces/11: face [4, 5, 17, 16] lies between two "
                  "blocks, inside the domain",
                  "c.json: /mesh/patches/4/faces/12: face [0, 4, 5, 1] is already in patch "
                  "'frontAndBack'"}));
    EXPECT_EQ(firstKind(document), CaseErrorKind::Inconsistent);
}

TEST(CaseConsistency, VertexIndicesMustExist)
{
    Json document = damBreak();
    document["mesh"]["blocks"][4]["vertices"][7] = 24;
    document["mesh"]["patches"][0]["faces"][1][3] = 30;
    EXPECT_EQ(messages(document),
              (Messages{"c.json: /mesh/blocks/4/vertices/7: vertex 24 does not exist: the mesh has "
                        "24 vertices (0 to 23)",
                        "c.json: /mesh/patches/0/faces/1/3: vertex 30 does not exist: the mesh has "
                        "24 vertices (0 to 23)"}));
}

TEST(CaseConsistency, PatchNamesAreUnique)
{
    Json document = damBreak();
    document["mesh"]["patches"][1]["name"] = "leftWall";
    document["boundaryConditions"].erase("rightWall");
    EXPECT_EQ(messages(document),
              (Messages{"c.json: /mesh/patches/1/name: patch 'leftWall' is already defined at "
                        "/mesh/patches/0"}));
}

TEST(CaseConsistency, UnnamedBoundaryFacesFormTheDefaultPatch)
{
    Json document = damBreak();
    document["mesh"]["patches"].erase(4);  // frontAndBack
    document["boundaryConditions"].erase("frontAndBack");
    EXPECT_EQ(messages(document),
              (Messages{"c.json: /boundaryConditions: missing conditions for patch 'defaultFaces' "
                        "(type empty, defined at /mesh/defaultPatch)"}));
    EXPECT_EQ(firstKind(document), CaseErrorKind::MissingKey);

    document["mesh"]["defaultPatch"] = {{"name", "leftWall"}};
    EXPECT_EQ(
        messages(document),
        (Messages{"c.json: /mesh/defaultPatch/name: 10 boundary block faces are in no patch "
                  "and would go to 'leftWall', which is already defined at /mesh/patches/0"}));
}

TEST(CaseConsistency, ConditionsNameExactlyTheMeshPatches)
{
    Json document = damBreak();
    document["boundaryConditions"]["atmospher"] = document["boundaryConditions"]["atmosphere"];
    document["boundaryConditions"].erase("atmosphere");
    EXPECT_EQ(messages(document),
              (Messages{"c.json: /boundaryConditions/atmospher: the mesh has no patch 'atmospher'; "
                        "did you mean 'atmosphere'?",
                        "c.json: /boundaryConditions: missing conditions for patch 'atmosphere' "
                        "(type patch, defined at /mesh/patches/3)"}));
    EXPECT_EQ(firstKind(document), CaseErrorKind::UnknownKey);
}

TEST(CaseConsistency, ConstraintPatchesTakeTheirOwnConditionsOnly)
{
    Json document = damBreak();
    document["boundaryConditions"]["frontAndBack"]["U"] = {{"type", "noSlip"}};
    document["boundaryConditions"]["leftWall"]["alpha"] = {{"type", "empty"}};
    document["boundaryConditions"]["atmosphere"]["nut"] = {{"type", "wallFunction"}};
    EXPECT_EQ(messages(document),
              (Messages{"c.json: /boundaryConditions/atmosphere/nut/type: wall functions need a "
                        "wall; 'atmosphere' is of type patch",
                        "c.json: /boundaryConditions/frontAndBack/U/type: patch 'frontAndBack' is "
                        "of type empty, so its U condition must be 'empty', not 'noSlip'",
                        "c.json: /boundaryConditions/leftWall/alpha/type: 'empty' conditions "
                        "belong on patches of type empty; 'leftWall' is of type wall"}));
}

TEST(CaseConsistency, EndTimeFollowsStartTime)
{
    Json document = damBreak();
    document["solver"]["startTime"] = 2;
    EXPECT_EQ(messages(document),
              (Messages{"c.json: /solver/endTime: 1 is not after startTime 2"}));
}

TEST(CaseConsistency, RegionsAndPlanesAreNotDegenerate)
{
    Json document = damBreak();
    document["initialConditions"]["alpha"]["regions"][0]["box"]["max"][2] = -1;
    document["figures"][0]["slice"]["normal"] = {0, 0, 0};
    document["figures"][0]["colourRange"] = {1, 0};
    EXPECT_EQ(messages(document),
              (Messages{"c.json: /initialConditions/alpha/regions/0/box: min is not below max in "
                        "z (-1 >= -1)",
                        "c.json: /figures/0/colourRange: the lowest value 1 is not below the "
                        "highest 0",
                        "c.json: /figures/0/slice/normal: a plane needs a non-zero normal"}));
}

TEST(CaseConsistency, FiguresPlotMonitorsThatExist)
{
    Json document = damBreak();
    document["figures"][1]["series"][1] = "downstreamGage";
    document["monitors"]["fronts"][0]["name"] = "columnGauge";
    document["figures"][2]["series"] = {"waterVolume"};  // recorded: waterVolume is true
    EXPECT_EQ(messages(document),
              (Messages{"c.json: /monitors/fronts/0/name: the name 'columnGauge' is already used "
                        "at /monitors/gauges/0",
                        "c.json: /figures/1/series/1: no probe, gauge or front is named "
                        "'downstreamGage'; did you mean 'downstreamGauge'?"}));
}

TEST(CaseConsistency, AComparisonDrawsOneSeries)
{
    Json document = damBreak();
    document["figures"][1]["kind"] = "comparison";
    document["figures"][1]["reference"] = {
        {"file", "gauges.csv"}, {"xColumn", "t"}, {"yColumn", "h"}};
    EXPECT_EQ(messages(document),
              (Messages{"c.json: /figures/1/series: a comparison draws one series against its "
                        "reference data; it names 2 (a timeSeries figure draws several)"}));
    document["figures"][1]["series"].erase(1);
    EXPECT_EQ(messages(document), Messages{});
}

TEST(CaseConsistency, ThreeDimensionalViewsNeedTheirFieldsWritten)
{
    Json document = damBreak();  // a slice of alpha
    document["output"]["fields"] = {"U", "p"};
    document["figures"].push_back({{"name", "speed"},
                                   {"kind", "slice"},
                                   {"field", "p_rgh"},
                                   {"slice", {{"origin", {0, 0, 0}}, {"normal", {0, 0, 1}}}}});
    EXPECT_EQ(messages(document),
              (Messages{"c.json: /figures/0: a slice figure draws the interface from the field "
                        "'alpha', which /output/fields does not write",
                        "c.json: /figures/3: a slice figure draws the interface from the field "
                        "'alpha', which /output/fields does not write",
                        "c.json: /figures/3/field: the slice shows 'p_rgh', which /output/fields "
                        "does not write"}));
    document["output"]["fields"] = {"alpha", "p_rgh"};
    EXPECT_EQ(messages(document), Messages{});
}

TEST(CaseConsistency, TurbulenceFieldsNeedATurbulenceModel)
{
    Json document = damBreak();
    document["output"]["fields"].push_back("nut");
    document["monitors"]["probes"][0]["fields"].push_back("k");
    EXPECT_EQ(messages(document),
              (Messages{"c.json: /output/fields/4: field 'nut' exists only with the kOmegaSST "
                        "turbulence model",
                        "c.json: /monitors/probes/0/fields/2: field 'k' exists only with the "
                        "kOmegaSST turbulence model"}));
}

TEST(CaseConsistency, TheBodyIsMadeOfWallPatches)
{
    Json document = damBreak();
    document["motion"] = {{"patches", {"lowerWal", "atmosphere"}},
                          {"mass", 1.0},
                          {"centreOfMass", {0.3, 0.02, 0.0073}},
                          {"radiiOfGyration", {0.01, 0.01, 0.01}},
                          {"freeDOFs", {"heave"}}};
    EXPECT_EQ(messages(document),
              (Messages{"c.json: /motion/patches/0: the mesh has no patch 'lowerWal'; did you mean "
                        "'lowerWall'?",
                        "c.json: /motion/patches/1: the body is made of walls; 'atmosphere' is "
                        "of type patch"}));
}

TEST(CaseConsistency, PropellerGeometryAndOpenWaterTableAreSound)
{
    Json document = allSections();
    Json& propeller = document["propulsion"]["actuatorDisks"][0];
    propeller["hubRadius"] = 0.2;
    propeller["operatingPoint"]["openWaterTable"]["KQ"].erase(0);
    propeller["operatingPoint"]["openWaterTable"]["J"][3] = 0.4;
    document["propulsion"]["actuatorDisks"][1]["name"] = "propeller";
    document["propulsion"]["actuatorDisks"][1]["axis"] = {0, 0, 0};
    EXPECT_EQ(messages(document),
              (Messages{"c.json: /propulsion/actuatorDisks/0/tipRadius: 0.125 is not beyond "
                        "hubRadius 0.2",
                        "c.json: /propulsion/actuatorDisks/0/operatingPoint/openWaterTable/KQ: has "
                        "4 values but J has 5",
                        "c.json: /propulsion/actuatorDisks/0/operatingPoint/openWaterTable/J/3: "
                        "advance ratios must increase: 0.4 follows 0.5",
                        "c.json: /propulsion/actuatorDisks/1/name: the name 'propeller' is already "
                        "used at /propulsion/actuatorDisks/0",
                        "c.json: /propulsion/actuatorDisks/1/axis: the axis must not be the zero "
                        "vector"}));
}

TEST(CaseConsistency, SurfacesAreNamedOnceAndNotFlattened)
{
    Json document = allSections();
    Json surface = document["geometry"]["surfaces"][0];
    surface["transform"]["scale"] = {1, 0, 1};
    document["geometry"]["surfaces"].push_back(surface);
    EXPECT_EQ(messages(document),
              (Messages{"c.json: /geometry/surfaces/1/name: the name 'hull' is already used at "
                        "/geometry/surfaces/0",
                        "c.json: /geometry/surfaces/1/transform/scale: a scale factor of 0 "
                        "flattens the surface"}));
    document["geometry"]["surfaces"][1]["name"] = "mirroredHull";
    document["geometry"]["surfaces"][1]["transform"]["scale"] = {1, -1, 1};
    EXPECT_TRUE(messages(document).empty());
}

TEST(CaseConsistency, SchemaProblemsComeFirstAndAlone)
{
    // Consistency is judged only on a schema-valid case: its rules read the structure.
    Json document = damBreak();
    document["solver"]["startTime"] = 2;
    document["solver"]["deltaT"] = 0;
    EXPECT_EQ(messages(document), (Messages{"c.json: /solver/deltaT: 0 must be greater than 0"}));
}

}  // namespace
}  // namespace keelson
