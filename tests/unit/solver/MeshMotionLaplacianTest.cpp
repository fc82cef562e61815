// Laplacian mesh motion (reference study eq. 14) around a box-shaped body: rigid body
// patch, fixed outer boundary, maximum principle, the effect of the diffusivity, 2D
// layers, slip planes, exact return to the start pose and the quality watch.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <utility>

#include <gtest/gtest.h>

#include "solver/mesh/MeshCheck.h"
#include "solver/meshMotion/MeshMotion.h"
#include "tests/unit/solver/MeshMotionTestMeshes.h"

using namespace keelson;
using meshmotiontest::BoxAroundBody;
using meshmotiontest::boxAroundBodyMesh;
using Diffusivity = MeshMotionSettings::Diffusivity;

namespace {

constexpr Scalar degree = std::numbers::pi / 180;

MeshMotionSettings laplacianSettings(Diffusivity diffusivity)
{
    MeshMotionSettings s;
    s.mode = MeshMotionSettings::Mode::Laplacian;
    s.diffusivity = diffusivity;
    s.movingPatches = {"body"};
    return s;
}

BodyPose translation(const Vec3& shift)
{
    return {Tensor3::Identity(), Vec3::Zero(), shift};
}

bool onPatch(const PolyMesh& mesh, const std::string& name, Label point)
{
    const Patch& patch = mesh.patches()[mesh.findPatch(name)];
    for (Label f = patch.start; f < patch.start + patch.size; ++f) {
        const auto& face = mesh.faces()[f];
        if (std::find(face.begin(), face.end(), point) != face.end()) return true;
    }
    return false;
}

// Largest edge strain |d_b - d_a| / |x_b - x_a| over the cells that touch the body: how far
// the cells next to the body are from moving rigidly with it (for a translation).
Scalar maxStrainNextToBody(const PolyMesh& mesh, const VectorList& moved)
{
    const Patch& body = mesh.patches()[mesh.findPatch("body")];
    Scalar worst = 0;
    for (Label f = body.start; f < body.start + body.size; ++f) {
        for (Label cf : mesh.cellFaces()[mesh.owner()[f]]) {
            const auto& face = mesh.faces()[cf];
            for (std::size_t i = 0; i < face.size(); ++i) {
                const Label a = face[i], b = face[(i + 1) % face.size()];
                const Vec3 da = moved[a] - mesh.points()[a], db = moved[b] - mesh.points()[b];
                worst = std::max(worst,
                                 (db - da).norm() / (mesh.points()[b] - mesh.points()[a]).norm());
            }
        }
    }
    return worst;
}

class MeshMotionLaplacianDiffusivity : public ::testing::TestWithParam<Diffusivity> {};

}  // namespace

TEST_P(MeshMotionLaplacianDiffusivity, TranslatedBodyMovesRigidlyAndTheInteriorIsBounded)
{
    const PolyMesh mesh = boxAroundBodyMesh({});
    const MeshMotion motion(mesh, laplacianSettings(GetParam()));
    const Vec3 shift(0.2, -0.1, 0.05);
    const MeshMotionResult moved = motion.pointsFor(translation(shift));

    Scalar overshoot = 0;
    std::map<Scalar, Scalar> alongAxis;  // x -> d_x on the line y = z = 0 beyond the body
    for (Label p = 0; p < mesh.nPoints(); ++p) {
        const Vec3& x = mesh.points()[p];
        const Vec3 d = moved.points[p] - x;
        if (motion.boundary().role[p] == PointMotionRole::Moving) {
            // Exactly rigid: the same displacement added to every body point, bit for bit.
            EXPECT_EQ(moved.points[p], Vec3(x + shift)) << "body point " << p;
        } else if (motion.boundary().role[p] == PointMotionRole::Fixed) {
            EXPECT_EQ(moved.points[p], x) << "fixed point " << p;
        } else {
            for (int a = 0; a < 3; ++a) {
                const Scalar lo = std::min(0.0, shift[a]), hi = std::max(0.0, shift[a]);
                overshoot = std::max({overshoot, lo - d[a], d[a] - hi});
            }
        }
        if (x.y() == 0 && x.z() == 0 && x.x() >= 0.5) alongAxis[x.x()] = d.x();
    }
    std::printf("%s: %d CG iterations, residual %.1e, overshoot %.1e m; %s\n", toString(GetParam()),
                moved.solverIterations, moved.solverResidual, overshoot,
                moved.quality.summary().c_str());
    // Maximum principle of the positive edge weights: no component beyond the body's, up
    // to the solve's error (relative residual 1e-10 times a condition number of ~1e3).
    EXPECT_LT(overshoot, 1e-7 * shift.norm());
    // Smooth decay from the body face (x = 0.5) to the wall (x = 2): d_x falls strictly.
    ASSERT_EQ(alongAxis.size(), 7u);
    EXPECT_EQ(alongAxis.begin()->second, (Vec3(0.5, 0, 0) + shift).x() - 0.5);
    EXPECT_EQ(alongAxis.rbegin()->second, 0.0);
    for (auto it = std::next(alongAxis.begin()); it != alongAxis.end(); ++it) {
        EXPECT_LT(it->second, std::prev(it)->second) << "at x = " << it->first;
    }
}

INSTANTIATE_TEST_SUITE_P(AllDiffusivities, MeshMotionLaplacianDiffusivity,
                         ::testing::Values(Diffusivity::Uniform, Diffusivity::InverseDistance,
                                           Diffusivity::QuadraticInverseDistance));

TEST(MeshMotionLaplacian, DistanceDiffusivityKeepsTheCellsNextToTheBodyStiffer)
{
    const PolyMesh mesh = boxAroundBodyMesh({});
    const BodyPose pose = translation(Vec3(0.3, 0.1, 0));
    Scalar strain[3];
    const Diffusivity kinds[3] = {Diffusivity::Uniform, Diffusivity::InverseDistance,
                                  Diffusivity::QuadraticInverseDistance};
    for (int i = 0; i < 3; ++i) {
        const MeshMotion motion(mesh, laplacianSettings(kinds[i]));
        strain[i] = maxStrainNextToBody(mesh, motion.pointsFor(pose).points);
    }
    std::printf("max edge strain next to the body: uniform %.4f, 1/r %.4f, 1/r^2 %.4f\n", strain[0],
                strain[1], strain[2]);
    // gamma growing towards the body moves the deformation out into the far cells.
    EXPECT_LT(strain[1], 0.8 * strain[0]);
    EXPECT_LT(strain[2], 0.8 * strain[1]);
}

TEST(MeshMotionLaplacian, StartPoseReturnsTheReferencePointsExactly)
{
    PolyMesh mesh = boxAroundBodyMesh({});
    const MeshMotion motion(mesh, laplacianSettings(Diffusivity::InverseDistance));
    const Vec3 centre(0.1, -0.05, 0.0);
    const BodyPose turned{
        Eigen::AngleAxisd(10 * degree, Vec3(0.3, 0.4, 1).normalized()).toRotationMatrix(), centre,
        centre + Vec3(0.15, 0.05, -0.1)};
    mesh.movePoints(motion.pointsFor(turned).points);
    const MeshMotionResult back = motion.pointsFor(Tensor3::Identity(), centre, centre);
    EXPECT_EQ(back.points, motion.referencePoints());
    EXPECT_EQ(back.solverIterations, 0);
    mesh.movePoints(back.points);
    EXPECT_EQ(mesh.cellVolumes(), motion.referenceCellVolumes());
}

TEST(MeshMotionLaplacian, TwoDimensionalLayersMoveIdenticallyInTheirPlane)
{
    BoxAroundBody box;
    box.twoD = true;
    box.cellSize = 0.125;
    const PolyMesh mesh = boxAroundBodyMesh(box);
    const MeshMotion motion(mesh, laplacianSettings(Diffusivity::QuadraticInverseDistance));
    const MeshMotionResult moved =
        motion.pointsFor(Eigen::AngleAxisd(12 * degree, Vec3::UnitZ()).toRotationMatrix(),
                         Vec3::Zero(), Vec3(0.2, -0.15, 0));
    // Pair each front point (z = 0) with the back point above it.
    std::map<std::pair<Scalar, Scalar>, Label> front;
    for (Label p = 0; p < mesh.nPoints(); ++p) {
        if (mesh.points()[p].z() == 0) front[{mesh.points()[p].x(), mesh.points()[p].y()}] = p;
    }
    Label nPairs = 0;
    Scalar largestMotion = 0;
    for (Label p = 0; p < mesh.nPoints(); ++p) {
        const Vec3& x = mesh.points()[p];
        EXPECT_EQ(moved.points[p].z(), x.z()) << "point " << p;
        if (x.z() == 0) continue;
        const Label q = front.at({x.x(), x.y()});
        EXPECT_EQ(moved.points[p].x(), moved.points[q].x()) << "points " << p << ", " << q;
        EXPECT_EQ(moved.points[p].y(), moved.points[q].y()) << "points " << p << ", " << q;
        largestMotion = std::max(largestMotion, (moved.points[p] - x).norm());
        ++nPairs;
    }
    EXPECT_EQ(2 * nPairs, mesh.nPoints());
    EXPECT_GT(largestMotion, 0.2);
    std::printf("2D: %d CG iterations for %d points; %s\n", moved.solverIterations, mesh.nPoints(),
                moved.quality.summary().c_str());
}

TEST(MeshMotionLaplacian, SlipPlanePointsSlideInThePlane)
{
    const PolyMesh mesh = boxAroundBodyMesh({});
    MeshMotionSettings s = laplacianSettings(Diffusivity::InverseDistance);
    s.slipPatches = {"zMin"};
    const MeshMotion motion(mesh, s);
    const MeshMotionResult moved = motion.pointsFor(translation(Vec3(0.3, 0.2, 0.1)));
    Scalar largestSlide = 0;
    for (Label p = 0; p < mesh.nPoints(); ++p) {
        if (motion.boundary().role[p] != PointMotionRole::Slip) continue;
        ASSERT_TRUE(onPatch(mesh, "zMin", p));
        EXPECT_EQ(moved.points[p].z(), mesh.points()[p].z()) << "point " << p;
        largestSlide = std::max(largestSlide, (moved.points[p] - mesh.points()[p]).norm());
    }
    // The plane's points follow the body in x and y (a fixed plane would hold them).
    EXPECT_GT(largestSlide, 0.01);
    std::printf("largest slide in the slip plane %.4f m\n", largestSlide);
}

TEST(MeshMotionLaplacian, QualityWatchRefusesCrushingTheGapToAWall)
{
    BoxAroundBody box;
    box.outerHi = Vec3(1.0, 2, 2);  // the gap from the body (x = 0.5) to the wall is 0.5 m
    const PolyMesh mesh = boxAroundBodyMesh(box);
    const MeshMotion motion(mesh, laplacianSettings(Diffusivity::InverseDistance));
    const MeshMotionResult fine = motion.pointsFor(translation(Vec3(0.2, 0, 0)));
    EXPECT_GT(fine.quality.minVolumeRatio, 0.1);
    try {
        motion.pointsFor(translation(Vec3(0.46, 0, 0)));
        FAIL() << "a motion that crushes the gap was accepted";
    } catch (const MeshMotionQualityError& e) {
        std::printf("%s\n", e.what());
        EXPECT_TRUE(e.measure() == "volume ratio" || e.measure() == "tetrahedron") << e.measure();
        EXPECT_LE(e.value(), e.limit());
        // The worst cell lies in the gap between the body and the wall.
        EXPECT_GT(e.location().x(), 0.5);
        EXPECT_LT(e.location().x(), 1.0);
        EXPECT_GE(e.cell(), 0);
        EXPECT_NE(std::string(e.what()).find("cell " + std::to_string(e.cell())),
                  std::string::npos);
    }
}

TEST(MeshMotionLaplacian, EveryAcceptedStepTowardsAWallIsAValidMesh)
{
    BoxAroundBody box;
    box.outerHi = Vec3(1.0, 2, 2);
    PolyMesh mesh = boxAroundBodyMesh(box);
    const MeshMotion motion(mesh, laplacianSettings(Diffusivity::Uniform));
    Scalar lastAccepted = 0;
    bool refused = false;
    for (int step = 1; step <= 25 && !refused; ++step) {
        const Scalar shift = 0.02 * step;  // up to the full 0.5 m gap
        try {
            const MeshMotionResult moved = motion.pointsFor(translation(Vec3(shift, 0, 0)));
            mesh.movePoints(moved.points);
            // checkMesh's errors include non-positive volumes and faces turned inside out.
            const MeshCheckReport report = checkMesh(mesh);
            ASSERT_TRUE(report.ok()) << "accepted at " << shift << " m:\n" << report.errors();
            lastAccepted = shift;
        } catch (const MeshMotionQualityError& e) {
            refused = true;
            std::printf("refused at %.2f m (last accepted %.2f m): %s\n", shift, lastAccepted,
                        e.what());
        }
    }
    EXPECT_TRUE(refused);
    EXPECT_GT(lastAccepted, 0.1);
}
