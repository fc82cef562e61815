// Space conservation on a moving mesh (issue 6, item 4): the volumes swept by a cell's
// faces add up to the change of its volume, to round-off, for any point motion.
#include <cmath>
#include <cstdio>
#include <utility>

#include <gtest/gtest.h>

#include "solver/finiteVolume/FaceInterpolation.h"
#include "tests/support/UnitSquareMesh.h"

using namespace keelson;

namespace {

// A smooth, non-uniform, fully 3D displacement, so faces warp and turn.
Vec3 displacement(const Vec3& x, double amplitude)
{
    return amplitude * Vec3(std::sin(3 * x.y() + 1.3 * x.z()), std::cos(2 * x.x()) * x.z(),
                            0.3 * std::sin(x.x() + x.y()));
}

// Five steps of the displacement, from the mesh moved first by `offset`: the largest
// mismatch between a cell's swept volumes and its change of volume, relative to the cell's
// volume, and the largest change of volume [m^3].
std::pair<double, double> sweptVolumeMismatch(PolyMesh mesh, const Vec3& offset)
{
    VectorList start = mesh.points();
    for (Vec3& p : start) p += offset;
    mesh.movePoints(start);
    double worst = 0, largestChange = 0;
    for (int step = 1; step <= 5; ++step) {
        const ScalarList oldVolumes = mesh.cellVolumes();
        VectorList points = mesh.points();
        for (Vec3& p : points) p += displacement(p - offset, 0.01 * step);
        const ScalarList swept = mesh.movePoints(points);
        const ScalarList net = surfaceSum(mesh, swept);
        // surfaceSum skips empty patches; here they move too, so add them back.
        ScalarList total = net;
        for (const Patch& p : mesh.patches()) {
            if (p.type != PatchType::Empty) continue;
            for (Label f = p.start; f < p.start + p.size; ++f) total[mesh.owner()[f]] += swept[f];
        }
        for (Label c = 0; c < mesh.nCells(); ++c) {
            const double change = mesh.cellVolumes()[c] - oldVolumes[c];
            largestChange = std::max(largestChange, std::abs(change));
            worst = std::max(worst, std::abs(total[c] - change) / oldVolumes[c]);
        }
    }
    return {worst, largestChange};
}

}  // namespace

TEST(SpaceConservation, SweptVolumesMatchVolumeChangeToRoundOff)
{
    const auto [worst, largestChange] =
        sweptVolumeMismatch(test::unitSquareMesh(12, 0.4), Vec3::Zero());
    std::printf("largest relative mismatch %.3e (largest volume change %.3e m^3)\n", worst,
                largestChange);
    EXPECT_GT(largestChange, 1e-6);  // the motion really changes the volumes
    EXPECT_LT(worst, 1e-12);         // round-off relative to the cell volume
}

// The same mesh and motion 2.6 km from the origin (a towing tank's coordinates may put the
// hull far from it). Positions there are held to ε|x| = 5.8e-13 m (ε = 2.2e-16), which
// leaves a cell of h = 0.083 m its volume to about ε|x|/h = 7e-12 of itself, the bound
// here (measured 2.9e-12). The swept volumes are formed from distances within each face:
// triple products of positions taken from the origin itself would lose ε|x|³/h³ = 6e-3.
TEST(SpaceConservation, SweptVolumesMatchVolumeChangeFarFromTheOrigin)
{
    const Vec3 offset(2000.0, -1500.0, 800.0);
    const auto [worst, largestChange] = sweptVolumeMismatch(test::unitSquareMesh(12, 0.4), offset);
    std::printf("largest relative mismatch %.3e (largest volume change %.3e m^3)\n", worst,
                largestChange);
    EXPECT_GT(largestChange, 1e-6);
    const double h = 1.0 / 12;
    EXPECT_LT(worst, 2.2e-16 * offset.norm() / h);
}

TEST(SpaceConservation, TranslatedFaceSweepsAreaTimesDisplacement)
{
    PolyMesh mesh = test::unitSquareMesh(6);
    VectorList points = mesh.points();
    for (Vec3& p : points) p += Vec3(0.1, -0.05, 0.02);
    const ScalarList swept = mesh.movePoints(points);
    // A translated face sweeps exactly S·Δx (this fixes the orientation of the swept
    // volume, which the cell sums above cannot see).
    for (Label f = 0; f < mesh.nFaces(); ++f) {
        EXPECT_NEAR(swept[f], mesh.faceAreas()[f].dot(Vec3(0.1, -0.05, 0.02)), 1e-15);
    }
}
