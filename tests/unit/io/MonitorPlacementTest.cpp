// Monitors outside the mesh (io/setup/MonitorPlacement.h): a probe or a line end beyond the
// mesh's box is refused at setup with the file, the JSON path and the mesh's extent, since
// it would report the nearest cell's value as a measurement there; the 2D mesh's empty
// direction is not checked, and the default case's monitors are all inside.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/case/CaseFile.h"
#include "io/setup/CaseRun.h"
#include "io/setup/MeshFromCase.h"
#include "io/setup/MonitorPlacement.h"

using namespace keelson;
using nlohmann::json;

namespace {

const std::filesystem::path kDamBreak = std::filesystem::path(KEELSON_SOURCE_DIR) / "resources" /
                                        "cases" / "damBreak" / "damBreak.json";

std::string placementMessage(const json& monitors)
{
    static const PolyMesh mesh = meshFromCase(loadCase(kDamBreak).at("mesh"), kDamBreak);
    try {
        checkMonitorsInsideMesh(monitors, mesh, kDamBreak);
    } catch (const CaseSetupError& e) {
        return e.what();
    }
    return "accepted";
}

}  // namespace

TEST(MonitorPlacement, TheDefaultCasesMonitorsAreInside)
{
    EXPECT_EQ(placementMessage(loadCase(kDamBreak).at("monitors")), "accepted");
}

TEST(MonitorPlacement, AProbeOrALineEndOutsideTheMeshIsRefusedByItsPath)
{
    // The tank spans x and y from 0 to 0.584 m (4 x 0.146).
    json monitors = {{"probes",
                      {{{"name", "p1"}, {"location", {0.1, 0.1, 0.0}}},
                       {{"name", "p2"}, {"location", {0.1, 0.7, 0.0}}}}}};
    EXPECT_EQ(placementMessage(monitors),
              "damBreak.json: /monitors/probes/1/location: (0.1, 0.7, 0) m lies outside the mesh "
              "(its y is 0.7 m; the mesh spans y = 0 to 0.584 m), where the monitor would report "
              "the nearest cell's value as if measured there");
    monitors = {
        {"gauges", {{{"name", "g"}, {"start", {0.1, 0.0, 0.0}}, {"end", {0.1, 0.6, 0.0}}}}}};
    EXPECT_NE(placementMessage(monitors).find("/monitors/gauges/0/end: "), std::string::npos);
    monitors = {
        {"fronts", {{{"name", "f"}, {"start", {-0.01, 0.005, 0.0}}, {"end", {0.5, 0.005, 0.0}}}}}};
    EXPECT_NE(placementMessage(monitors).find("/monitors/fronts/0/start: "), std::string::npos);
    // On the boundary is inside; across the 2D mesh's thickness anything is.
    monitors = {{"probes", {{{"name", "wall"}, {"location", {0.584, 0.0, 0.5}}}}}};
    EXPECT_EQ(placementMessage(monitors), "accepted");
}

TEST(MonitorPlacement, TheRunRefusesItBeforeTheFirstStep)
{
    json document = loadCase(kDamBreak);
    document["monitors"]["probes"] = {{{"name", "far"}, {"location", {5, 5, 5}}}};
    CaseRunOptions options;
    options.createOutputs = false;
    try {
        CaseRun run(document, kDamBreak, options);
        FAIL() << "a probe outside the mesh was accepted";
    } catch (const CaseSetupError& e) {
        EXPECT_NE(
            std::string(e.what()).find("/monitors/probes/0/location: (5, 5, 5) m lies outside"),
            std::string::npos)
            << e.what();
    }
}
