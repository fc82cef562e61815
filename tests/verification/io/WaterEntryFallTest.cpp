// The water entry of issue 6 before the sphere touches the water, the small version CI runs
// (the full runs: tests/validation/WaterEntry): resources/cases/waterEntry with half its
// cells in every direction, to t = 0.2 s. The sphere falls through air while the mesh
// follows it; nothing has touched the water, so it must stay at rest. With the mesh moved by
// the point-displacement Laplacian (1/r^2 diffusivity) the far field moved along with the
// sphere, the cells a level free surface crossed were sheared, and on these cells the water
// had taken up 0.15 J of kinetic energy by 0.2 s in the wedge (the sphere brings 0.285 J at
// contact, at 0.4515 s); moved in layers (innerRegionAxis) it stays at rest.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/case/CaseFile.h"
#include "io/setup/CaseRun.h"
#include "solver/coupling/RigidBodyCoupling.h"
#include "tests/support/FloatingSphereWedgeRun.h"

using namespace keelson;

TEST(WaterEntryFall, TheSphereFallsFreelyAndTheWaterStaysAtRest)
{
    const std::filesystem::path file = std::filesystem::path(KEELSON_SOURCE_DIR) / "resources" /
                                       "cases" / "waterEntry" / "waterEntry.json";
    nlohmann::json document = loadCase(file);
    test::halveTheCells(document);
    const Scalar endTime = 0.2;  // [s]; contact at sqrt(2 x 1 m / g) = 0.4515 s
    document["solver"]["endTime"] = endTime;
    CaseRunOptions options;
    options.resultsDirectory =
        std::filesystem::path(KEELSON_BINARY_DIR) / "tests" / "WaterEntryFall";
    options.threads = 1;
    options.writeFields = false;
    CaseRun run(document, file, options);

    const Scalar start = run.bodyCoupling()->body().state().position.z();
    Scalar worstFall = 0;  // relative departure from g t^2 / 2
    const Scalar g = 9.81;
    run.simulation().addCallback(
        "fall", Schedule::everyStep(), [&](const Simulation& simulation, const StepReport&) {
            const Scalar t = simulation.time();
            const Scalar fallen = start - run.bodyCoupling()->body().state().position.z();
            if (t > 0.05) worstFall = std::max(worstFall, std::abs(fallen / (0.5 * g * t * t) - 1));
        });
    run.simulation().run();

    const TwoPhasePimple& model = run.model();
    const PolyMesh& mesh = model.mesh();
    const Scalar waterDensity = document["fluids"]["water"]["density"].get<Scalar>();
    Scalar waterEnergy = 0, fastestWater = 0;
    for (Label c = 0; c < mesh.nCells(); ++c) {
        const Scalar a = model.alpha()[c];
        const Scalar u2 = model.U()[c].squaredNorm();
        waterEnergy += 0.5 * waterDensity * a * u2 * mesh.cellVolumes()[c];
        if (a > 0.5) fastestWater = std::max(fastestWater, std::sqrt(u2));
    }
    std::printf("%d cells, t = %.3f s: fall within %.3f %% of g t^2/2, water kinetic energy "
                "%.3e J in the wedge, fastest water cell %.4f m/s\n",
                mesh.nCells(), endTime, 100 * worstFall, waterEnergy, fastestWater);
    // The study's free-fall check (issue 6): within 0.5 % of g t^2/2 until contact; the air
    // drag on the sphere is what departs from it.
    EXPECT_LT(worstFall, 0.005);
    // Measured with the layers on these 3,556 cells: 1.6e-10 J, every water cell below
    // 1e-4 m/s, the fall within 0.30 %. The bounds: a thousandth of the energy the sphere
    // brings (0.285 J), a five-hundredth of what the Laplacian motion had given the water by
    // then; a quarter of the 0.08 m/s its surface cells reached (the full case, 0.2 s).
    EXPECT_LT(waterEnergy, 2.85e-4);
    EXPECT_LT(fastestWater, 0.02);
}
