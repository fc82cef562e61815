// The level check of the initial water (io/setup/InitialWaterCheck.h).
#include <gtest/gtest.h>

#include "io/setup/InitialWaterCheck.h"
#include "solver/mesh/PolyMesh.h"
#include "tests/support/UnitSquareMesh.h"

using namespace keelson;

namespace {

const Vec3 gravity(0, -9.81, 0);  // the unit square's y is up

ScalarList water(const PolyMesh& mesh, double level, double right)
{
    ScalarList alpha(mesh.nCells(), 0.0);
    for (Label c = 0; c < mesh.nCells(); ++c) {
        const Vec3& x = mesh.cellCentres()[c];
        alpha[c] = x.y() < level && x.x() < right ? 1 : 0;
    }
    return alpha;
}

}  // namespace

TEST(InitialWaterCheck, LevelWaterAcrossTheTankPasses)
{
    const PolyMesh mesh = test::unitSquareMesh(20);
    const InitialWaterLevel level = initialWaterLevel(mesh, water(mesh, 0.5, 2), gravity);
    EXPECT_NEAR(level.top, 0.5, 1e-12);
    EXPECT_EQ(level.dryFraction, 0.0);
    EXPECT_FALSE(unlevelInitialWaterWarning(mesh, water(mesh, 0.5, 2), gravity));
}

TEST(InitialWaterCheck, WaterRegionNarrowerThanTheTankIsReported)
{
    const PolyMesh mesh = test::unitSquareMesh(20);
    // Water below y = 0.5 only for x < 0.3: 70 % of the lower half is dry.
    const ScalarList alpha = water(mesh, 0.5, 0.3);
    const InitialWaterLevel level = initialWaterLevel(mesh, alpha, gravity);
    EXPECT_NEAR(level.top, 0.5, 1e-12);
    EXPECT_NEAR(level.dryFraction, 0.7, 1e-12);
    const auto warning = unlevelInitialWaterWarning(mesh, alpha, gravity);
    ASSERT_TRUE(warning);
    EXPECT_EQ(*warning,
              "warning: /initialConditions: the initial water is not level: 70 % of the volume "
              "below its top (0.5 m up) is dry, so it will not start at rest as "
              "hydrostaticPressure assumes; if the tank should be full, make the alpha regions "
              "cover it");
}
