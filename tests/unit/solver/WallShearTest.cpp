// Wall shear stress and y+ on the wall patches (solver/forces/WallShear.h), on plane
// Couette flow between a resting lower wall and an upper wall moving at U: the velocity is
// linear, u = U y / h, so the one-sided wall gradient is exact on any grid and the
// traction on both walls is μ U / h, forward on the resting wall, backward on the moving
// one; y+ is the first cell centre's distance times u_τ / ν.
#include <cmath>

#include <gtest/gtest.h>

#include "solver/forces/PatchSelection.h"
#include "solver/forces/WallShear.h"
#include "solver/mesh/BlockMesher.h"
#include "tests/unit/solver/BlockMesherTestCases.h"

namespace keelson {
namespace {

constexpr Scalar kLength = 0.4, kHeight = 0.01, kDepth = 0.02;
constexpr Label kLayers = 4;

PolyMesh couetteChannel()
{
    BlockMeshDescription d;
    d.vertices = meshtest::boxVertices({0, 0, 0}, {kLength, kHeight, kDepth});
    d.blocks = {{{0, 1, 2, 3, 4, 5, 6, 7}, {3, kLayers, 1}, {1, 1, 1}}};
    d.patches = {{"lowerWall", PatchType::Wall, {{0, 1, 5, 4}}},
                 {"upperWall", PatchType::Wall, {{3, 7, 6, 2}}},
                 {"inlet", PatchType::Patch, {{0, 4, 7, 3}}},
                 {"outlet", PatchType::Patch, {{1, 2, 6, 5}}}};
    d.defaultPatchName = "frontAndBack";
    d.defaultPatchType = PatchType::Empty;
    return generateBlockMesh(d);
}

TEST(WallShear, CouetteFlowHasTheExactShearAndYPlusOnBothWalls)
{
    const PolyMesh mesh = couetteChannel();
    const Scalar U = 0.3, mu = 1e-3, rho = 998.0;
    VectorList cellU(mesh.nCells());
    for (Label c = 0; c < mesh.nCells(); ++c) {
        cellU[c] = Vec3(U * mesh.cellCentres()[c].y() / kHeight, 0, 0);
    }
    const Label nInternal = mesh.nInternalFaces();
    const auto nValues = static_cast<std::size_t>(mesh.nFacesWithValues() - nInternal);
    VectorList boundaryU(nValues, Vec3::Zero());
    const Patch& upper = mesh.patches()[findPatches(mesh, {"upperWall"})[0]];
    for (Label f = upper.start; f < upper.start + upper.size; ++f) {
        boundaryU[f - nInternal] = Vec3(U, 0, 0);
    }
    const ScalarList viscosity(nValues, mu), density(nValues, rho);
    const WallShear shear = computeWallShear(mesh, viscosity, density, cellU, boundaryU);
    ASSERT_EQ(shear.stress.size(), static_cast<std::size_t>(mesh.nFaces() - nInternal));

    const Scalar tau = mu * U / kHeight;
    const Scalar yFirst = 0.5 * kHeight / kLayers;
    const Scalar yPlus = yFirst * std::sqrt(tau / rho) / (mu / rho);
    for (const Patch& patch : mesh.patches()) {
        for (Label f = patch.start; f < patch.start + patch.size; ++f) {
            const auto b = static_cast<std::size_t>(f - nInternal);
            if (patch.name == "lowerWall" || patch.name == "upperWall") {
                const Scalar sign = patch.name == "lowerWall" ? 1.0 : -1.0;
                EXPECT_NEAR(shear.stress[b].x(), sign * tau, 1e-12 * tau) << patch.name;
                EXPECT_NEAR(shear.stress[b].y(), 0.0, 1e-12 * tau) << patch.name;
                EXPECT_NEAR(shear.yPlus[b], yPlus, 1e-12 * yPlus) << patch.name;
            } else {
                // Inlet, outlet and the empty sides are not walls.
                EXPECT_EQ(shear.stress[b], Vec3::Zero()) << patch.name;
                EXPECT_EQ(shear.yPlus[b], 0.0) << patch.name;
            }
        }
    }
}

// A wall that turns with the body adds ω × n to the gradient the traction acts on (as in
// the body's viscous load, PatchForces.h); the other walls do not.
TEST(WallShear, ARotatingPatchTakesTheBodysSpinIntoItsTraction)
{
    const PolyMesh mesh = couetteChannel();
    const Label nInternal = mesh.nInternalFaces();
    const auto nValues = static_cast<std::size_t>(mesh.nFacesWithValues() - nInternal);
    const VectorList cellU(mesh.nCells(), Vec3::Zero());
    const VectorList boundaryU(nValues, Vec3::Zero());
    const ScalarList viscosity(nValues, 2.0), density(nValues, 1.0);
    const LabelList lower = findPatches(mesh, {"lowerWall"});
    const Vec3 omega(0, 0, 0.5);
    const WallShear shear =
        computeWallShear(mesh, viscosity, density, cellU, boundaryU, lower, omega);
    const Patch& lowerPatch = mesh.patches()[lower[0]];
    const Label f = lowerPatch.start;
    const Vec3 n = mesh.faceAreas()[f] / mesh.faceAreaMagnitudes()[f];  // -y, out of the fluid
    const Vec3 expected = 2.0 * omega.cross(n);
    EXPECT_NEAR((shear.stress[f - nInternal] - expected).norm(), 0.0, 1e-15);
    const Patch& upperPatch = mesh.patches()[findPatches(mesh, {"upperWall"})[0]];
    EXPECT_EQ(shear.stress[upperPatch.start - nInternal], Vec3::Zero());
    EXPECT_THROW(computeWallShear(mesh, ScalarList(3, 1.0), density, cellU, boundaryU),
                 std::invalid_argument);
}

}  // namespace
}  // namespace keelson
