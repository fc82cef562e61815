#pragma once
// Runs resources/cases/floatingSphereWedge/floatingSphereWedge.json in process (io's CaseRun, as keelson-batch
// runs them) and records the sphere's heave, for the floating-sphere checks of issue 6.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/case/CaseFile.h"
#include "io/setup/CaseRun.h"
#include "solver/coupling/RigidBodyCoupling.h"

namespace keelson::test {

struct HeaveHistory {
    Scalar radius = 0;           // R [m]
    std::vector<Scalar> time;    // [s]
    std::vector<Scalar> height;  // centre above the still waterline z = 0 [m]
    long cells = 0;
};

// The case's mesh made coarser (the tangential, radial and wall cell counts halved), the
// small version that CI affords.
inline void halveTheCells(nlohmann::json& document)
{
    nlohmann::json& mesh = document["mesh"];
    for (const char* key : {"tangentialCells", "radialCells"}) {
        mesh[key] = mesh[key].get<int>() / 2;
    }
    for (auto& wall : mesh["walls"]) wall["cells"] = wall["cells"].get<int>() / 2;
}

// The case released at its draft instead of above it: centre (and centre of mass) on the
// still waterline, which the mesh is generated around.
inline void releaseAtDraft(nlohmann::json& document)
{
    document["mesh"]["centreHeight"] = 0.0;
    document["motion"]["centreOfMass"] = nlohmann::json::array({0.0, 0.0, 0.0});
}

// `edit` may change the loaded case (end time, mesh) before it is set up.
template <class Edit>
HeaveHistory runFloatingSphereWedge(const std::string& scratch, Edit edit)
{
    const std::filesystem::path file = std::filesystem::path(KEELSON_SOURCE_DIR) / "resources" /
                                       "cases" / "floatingSphereWedge" / "floatingSphereWedge.json";
    nlohmann::json document = loadCase(file);
    edit(document);
    CaseRunOptions options;
    options.resultsDirectory = std::filesystem::path(KEELSON_BINARY_DIR) / "tests" / scratch;
    options.threads = 1;
    options.writeFields = false;
    CaseRun run(document, file, options);
    HeaveHistory history;
    history.radius = document["mesh"]["radius"].get<Scalar>();
    history.cells = run.mesh().nCells();
    const RigidBodyCoupling& coupling = *run.bodyCoupling();
    run.simulation().addCallback("heave", Schedule::everyStep(),
                                 [&](const Simulation& simulation, const StepReport&) {
                                     history.time.push_back(simulation.time());
                                     history.height.push_back(
                                         coupling.body().state().position.z());
                                 });
    run.simulation().run();
    return history;
}

// Times at which the height falls through `level`, linear between steps.
inline std::vector<Scalar> downwardCrossings(const HeaveHistory& h, Scalar level = 0)
{
    std::vector<Scalar> crossings;
    for (std::size_t i = 1; i < h.time.size(); ++i) {
        const Scalar a = h.height[i - 1] - level, b = h.height[i] - level;
        if (a > 0 && b <= 0) crossings.push_back(h.time[i - 1] + (h.time[i] - h.time[i - 1]) * a / (a - b));
    }
    return crossings;
}

// Largest |height| from `from` on [m].
inline Scalar largestDeparture(const HeaveHistory& h, Scalar from = 0)
{
    Scalar worst = 0;
    for (std::size_t i = 0; i < h.time.size(); ++i) {
        if (h.time[i] >= from) worst = std::max(worst, std::abs(h.height[i]));
    }
    return worst;
}

}  // namespace keelson::test
