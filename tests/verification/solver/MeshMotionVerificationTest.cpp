// Verification of the mesh motion (issue 6, item 4): the edge-graph Laplacian of eq. 14 is
// exact for linear displacement on graded box cells, a moving mesh keeps space
// conservation step after step and comes back exactly, and the cost of one motion on a
// ~20k-point mesh.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "solver/mesh/BlockMesher.h"
#include "solver/meshMotion/MeshMotion.h"
#include "tests/unit/solver/MeshMotionTestMeshes.h"

using namespace keelson;
using meshmotiontest::BoxAroundBody;
using meshmotiontest::boxAroundBodyMesh;

namespace {

constexpr Scalar degree = std::numbers::pi / 180;

Tensor3 rotationAbout(const Vec3& axis, Scalar angle)
{
    return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

double secondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

TEST(MeshMotionVerification, LaplacianIsExactForLinearDisplacementOnGradedBoxCells)
{
    // One strongly graded block whose whole boundary moves rigidly: the exact solution of
    // eq. 14 is the rigid (linear) displacement everywhere, and the edge weights
    // gamma V (3 / n) / L^2 reproduce it on any tensor-product grid.
    BlockMeshDescription d;
    d.vertices = {{0, 0, 0},   {2, 0, 0},   {2, 1, 0},   {0, 1, 0},
                  {0, 0, 1.5}, {2, 0, 1.5}, {2, 1, 1.5}, {0, 1, 1.5}};
    d.blocks = {{{0, 1, 2, 3, 4, 5, 6, 7}, {12, 9, 8}, {4, 0.3, 2.5}}};
    d.defaultPatchName = "walls";
    d.defaultPatchType = PatchType::Wall;
    const PolyMesh mesh = generateBlockMesh(d);
    MeshMotionSettings s;
    s.movingPatches = {"walls"};
    s.diffusivity = MeshMotionSettings::Diffusivity::Uniform;
    const MeshMotion motion(mesh, s);
    const BodyPose pose{rotationAbout(Vec3(1, 0.5, -0.3), 8 * degree), Vec3(1, 0.5, 0.75),
                        Vec3(1.1, 0.45, 0.8)};
    const MeshMotionResult moved = motion.pointsFor(pose);
    Scalar worst = 0, largest = 0;
    for (Label p = 0; p < mesh.nPoints(); ++p) {
        const Vec3 rigid = mesh.points()[p] + pose.displacement(mesh.points()[p]);
        worst = std::max(worst, (moved.points[p] - rigid).norm());
        largest = std::max(largest, pose.displacement(mesh.points()[p]).norm());
    }
    std::printf(
        "graded block: largest displacement %.3f m, largest deviation from rigid %.2e m "
        "(%d CG iterations)\n",
        largest, worst, moved.solverIterations);
    // The solve's relative residual 1e-10 times a condition number of the order of
    // (cells per direction)^2 x grading, well under 1e-6 of the displacement.
    EXPECT_LT(worst, 1e-6 * largest);
    EXPECT_GT(moved.solverIterations, 0);
}

TEST(MeshMotionVerification, StepwiseRotationConservesSpaceAndReturnsExactly)
{
    PolyMesh mesh = boxAroundBodyMesh({});
    MeshMotionSettings s;
    s.movingPatches = {"body"};
    s.diffusivity = MeshMotionSettings::Diffusivity::QuadraticInverseDistance;
    const MeshMotion motion(mesh, s);
    const Scalar initialVolume = mesh.totalVolume();
    const Vec3 axis = Vec3(0.2, -0.1, 1).normalized();
    Scalar worstMismatch = 0, worstTotal = 0;
    // Out to 20 degrees and back in 2-degree steps, as a time loop would move it.
    for (int step = 1; step <= 20; ++step) {
        const int k = step <= 10 ? step : 20 - step;
        const BodyPose pose{rotationAbout(axis, 2.0 * k * degree), Vec3::Zero(),
                            Vec3(0.01 * k, 0, -0.005 * k)};
        const ScalarList before = mesh.cellVolumes();
        const ScalarList swept = mesh.movePoints(motion.pointsFor(pose).points);
        ScalarList net(mesh.nCells(), 0.0);
        for (Label f = 0; f < mesh.nFaces(); ++f) {
            net[mesh.owner()[f]] += swept[f];
            if (f < mesh.nInternalFaces()) net[mesh.neighbour()[f]] -= swept[f];
        }
        for (Label c = 0; c < mesh.nCells(); ++c) {
            const Scalar change = mesh.cellVolumes()[c] - before[c];
            worstMismatch = std::max(worstMismatch, std::abs(net[c] - change) / before[c]);
        }
        // The body and the outer walls keep their shape, so the fluid volume is constant.
        worstTotal =
            std::max(worstTotal, std::abs(mesh.totalVolume() - initialVolume) / initialVolume);
    }
    std::printf("stepwise rotation: swept-volume mismatch %.2e, total volume change %.2e\n",
                worstMismatch, worstTotal);
    EXPECT_LT(worstMismatch, 1e-12);  // round-off relative to the cell volume
    EXPECT_LT(worstTotal, 1e-12);
    EXPECT_EQ(mesh.points(), motion.referencePoints());  // back at the start pose, exactly
}

TEST(MeshMotionVerification, CostOfOneMotionOnTwentyThousandPoints)
{
    BoxAroundBody box;
    box.cellSize = 0.15;  // 10 + 7 + 10 cells per direction: 21.7k points, 19.3k cells
    const PolyMesh mesh = boxAroundBodyMesh(box);
    const BodyPose pose{rotationAbout(Vec3(0, 1, 0.2), 5 * degree), Vec3::Zero(),
                        Vec3(0.1, 0.05, -0.08)};
    std::printf("mesh: %d points, %d cells\n", mesh.nPoints(), mesh.nCells());
    for (auto mode : {MeshMotionSettings::Mode::Laplacian, MeshMotionSettings::Mode::InnerRegion,
                      MeshMotionSettings::Mode::SolidBody}) {
        MeshMotionSettings s;
        s.mode = mode;
        s.movingPatches = {"body"};
        s.innerDistance = 0.2;
        s.outerDistance = 1.2;
        const auto start = std::chrono::steady_clock::now();
        const MeshMotion motion(mesh, s);
        const double setup = secondsSince(start);
        const auto solveStart = std::chrono::steady_clock::now();
        const MeshMotionResult moved = motion.pointsFor(pose);
        const double perStep = secondsSince(solveStart);
        std::printf("%-12s setup %.3f s, pointsFor %.4f s (%d CG iterations); %s\n", toString(mode),
                    setup, perStep, moved.solverIterations, moved.quality.summary().c_str());
        EXPECT_GT(moved.quality.minVolumeRatio, s.minVolumeRatio);
        EXPECT_LT(moved.solverIterations, s.maxSolverIterations);
    }
}
