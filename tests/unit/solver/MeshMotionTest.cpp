// Mesh motion (issue 6, item 4): settings, solid-body and inner-region modes, the quality
// watch and the geometric helpers (pose blend, distance to the body).
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <map>
#include <numbers>

#include <gtest/gtest.h>

#include "solver/meshMotion/MeshMotion.h"
#include "solver/meshMotion/PatchDistance.h"
#include "solver/rigidBody/RigidBody.h"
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

// The unit body in a 6 m box of 0.25 m cells.
PolyMesh sixMetreBoxAroundBody()
{
    BoxAroundBody box;
    box.outerLo = Vec3(-3, -3, -3);
    box.outerHi = Vec3(3, 3, 3);
    box.cellSize = 0.25;
    return boxAroundBodyMesh(box);
}

MeshMotionSettings settingsFor(MeshMotionSettings::Mode mode)
{
    MeshMotionSettings s;
    s.mode = mode;
    s.movingPatches = {"body"};
    return s;
}

// The message of the std::invalid_argument that `make` throws, or "" if none.
template <class F>
std::string invalidArgumentMessage(F make)
{
    try {
        make();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(MeshMotionSettings, UnknownPatchIsNamedWithTheMeshPatches)
{
    const PolyMesh mesh = boxAroundBodyMesh({});
    MeshMotionSettings s = settingsFor(MeshMotionSettings::Mode::Laplacian);
    s.movingPatches = {"hull"};
    const std::string message = invalidArgumentMessage([&] { MeshMotion(mesh, s); });
    EXPECT_NE(message.find("'hull'"), std::string::npos) << message;
    EXPECT_NE(message.find("'body', 'xMin', 'xMax'"), std::string::npos) << message;

    s.movingPatches = {"body"};
    s.slipPatches = {"side"};
    EXPECT_NE(invalidArgumentMessage([&] { MeshMotion(mesh, s); }).find("slip patch 'side'"),
              std::string::npos);
    s.slipPatches = {"body"};
    EXPECT_NE(invalidArgumentMessage([&] { MeshMotion(mesh, s); }).find("both moving and slip"),
              std::string::npos);
    s.slipPatches = {};
    s.movingPatches = {};
    EXPECT_NE(invalidArgumentMessage([&] { MeshMotion(mesh, s); }).find("no moving patch"),
              std::string::npos);
}

TEST(MeshMotionSettings, InnerRegionDistancesAndLimitsAreChecked)
{
    const PolyMesh mesh = boxAroundBodyMesh({});
    MeshMotionSettings s = settingsFor(MeshMotionSettings::Mode::InnerRegion);
    s.innerDistance = 0.6;
    s.outerDistance = 0.6;
    EXPECT_NE(invalidArgumentMessage([&] { MeshMotion(mesh, s); }).find("less than outerDistance"),
              std::string::npos);
    s.innerDistance = -0.1;
    EXPECT_NE(invalidArgumentMessage([&] { MeshMotion(mesh, s); }).find("at least 0"),
              std::string::npos);
    // The sides are 1.5 m from the body: an outer distance of 2 m would move fixed points.
    s.innerDistance = 0.5;
    s.outerDistance = 2.0;
    const std::string message = invalidArgumentMessage([&] { MeshMotion(mesh, s); });
    EXPECT_NE(message.find("fixed patch '"), std::string::npos) << message;
    EXPECT_NE(message.find("within 1.5 m"), std::string::npos) << message;

    s = settingsFor(MeshMotionSettings::Mode::Laplacian);
    s.minVolumeRatio = 1.0;
    EXPECT_NE(invalidArgumentMessage([&] { MeshMotion(mesh, s); }).find("minVolumeRatio"),
              std::string::npos);
    s.minVolumeRatio = 0.1;
    s.solverTolerance = 0;
    EXPECT_NE(invalidArgumentMessage([&] { MeshMotion(mesh, s); }).find("solverTolerance"),
              std::string::npos);
}

TEST(MeshMotionSettings, NamesRoundTrip)
{
    for (auto mode : {MeshMotionSettings::Mode::Laplacian, MeshMotionSettings::Mode::SolidBody,
                      MeshMotionSettings::Mode::InnerRegion}) {
        EXPECT_EQ(meshMotionModeFromString(toString(mode)), mode);
    }
    for (auto d : {MeshMotionSettings::Diffusivity::Uniform,
                   MeshMotionSettings::Diffusivity::InverseDistance,
                   MeshMotionSettings::Diffusivity::QuadraticInverseDistance}) {
        EXPECT_EQ(motionDiffusivityFromString(toString(d)), d);
    }
    EXPECT_FALSE(meshMotionModeFromString("laplace").has_value());
}

TEST(MeshMotionPose, InvalidRotationIsRefused)
{
    const PolyMesh mesh = boxAroundBodyMesh({});
    const MeshMotion motion(mesh, settingsFor(MeshMotionSettings::Mode::SolidBody));
    Tensor3 notRotation = Tensor3::Identity();
    notRotation(0, 0) = 1.01;
    EXPECT_THROW(motion.pointsFor(notRotation, Vec3::Zero(), Vec3::Zero()), std::invalid_argument);
    EXPECT_THROW(motion.pointsFor(-Tensor3::Identity(), Vec3::Zero(), Vec3::Zero()),
                 std::invalid_argument);  // a reflection, det = -1
}

TEST(MeshMotionPose, BlendRotatesByTheFractionOfTheAngle)
{
    const BodyPose pose{rotationAbout(Vec3(1, -2, 0.5), 60 * degree), Vec3(0.2, 0.1, -0.3),
                        Vec3(1.2, -0.4, 0.5)};
    const BodyPoseBlend blend(pose);
    const Vec3 x(1.5, -0.7, 2.0);
    const Vec3 y = x - pose.referenceCentre;
    const Vec3 half = rotationAbout(Vec3(1, -2, 0.5), 30 * degree) * y - y +
                      0.5 * (pose.centre - pose.referenceCentre);
    // Round-off of one rotation of a vector of length ~2.5 m.
    EXPECT_LT((blend.displacement(x, 0.5) - half).norm(), 1e-14);
    EXPECT_EQ(blend.displacement(x, 1.0), pose.displacement(x));
    EXPECT_EQ(blend.displacement(x, 0.0), Vec3::Zero());
}

TEST(MeshMotionPatchDistance, MatchesClosedFormAndBruteForce)
{
    const PolyMesh mesh = boxAroundBodyMesh({});
    const PatchDistance body(mesh, {mesh.findPatch("body")});
    // The body is the cube [-0.5, 0.5]^3.
    EXPECT_NEAR(body.distance(Vec3(2, 0.1, -0.2)), 1.5, 1e-15);
    EXPECT_NEAR(body.distance(Vec3(1.5, 1.5, 0)), std::sqrt(2.0), 1e-15);
    EXPECT_NEAR(body.distance(Vec3(1.5, 1.5, 1.5)), std::sqrt(3.0), 1e-15);
    EXPECT_NEAR(body.distance(Vec3(0.1, 0, 0)), 0.4, 1e-15);

    // Against the nearest of all triangles at every cell centre.
    const Patch& patch = mesh.patches()[mesh.findPatch("body")];
    for (Label c = 0; c < mesh.nCells(); c += 7) {
        const Vec3& x = mesh.cellCentres()[c];
        Scalar nearest = 1e300;
        for (Label f = patch.start; f < patch.start + patch.size; ++f) {
            const auto& face = mesh.faces()[f];
            Vec3 middle = Vec3::Zero();
            for (Label p : face) middle += mesh.points()[p] / 4.0;
            for (std::size_t i = 0; i < 4; ++i) {
                const Vec3 q = closestPointOnTriangle(x, mesh.points()[face[i]],
                                                      mesh.points()[face[(i + 1) % 4]], middle);
                nearest = std::min(nearest, (q - x).norm());
            }
        }
        EXPECT_EQ(body.distance(x), nearest) << "cell " << c;
    }
}

TEST(MeshMotionSolidBody, ReproducesTheRigidTransformAndConservesSpace)
{
    PolyMesh mesh = boxAroundBodyMesh({});
    const MeshMotion motion(mesh, settingsFor(MeshMotionSettings::Mode::SolidBody));
    const BodyPose pose{rotationAbout(Vec3(1, 2, 3), 25 * degree), Vec3(0.1, 0.2, -0.3),
                        Vec3(0.5, 0.0, 0.4)};
    const MeshMotionResult moved = motion.pointsFor(pose);
    Scalar worst = 0;
    for (Label p = 0; p < mesh.nPoints(); ++p) {
        const Vec3& x = mesh.points()[p];
        const Vec3 rigid = pose.rotation * (x - pose.referenceCentre) + pose.centre;
        worst = std::max(worst, (moved.points[p] - rigid).norm());
    }
    // A few ulps of coordinates up to ~4 m (2.2e-16 * 4 m per operation).
    EXPECT_LT(worst, 1e-14);
    EXPECT_NEAR(moved.quality.minVolumeRatio, 1.0, 1e-12);

    const ScalarList before = mesh.cellVolumes();
    const ScalarList swept = mesh.movePoints(moved.points);
    ScalarList net(mesh.nCells(), 0.0);
    for (Label f = 0; f < mesh.nFaces(); ++f) {
        net[mesh.owner()[f]] += swept[f];
        if (f < mesh.nInternalFaces()) net[mesh.neighbour()[f]] -= swept[f];
    }
    Scalar worstMismatch = 0, worstChange = 0;
    for (Label c = 0; c < mesh.nCells(); ++c) {
        worstChange =
            std::max(worstChange, std::abs(mesh.cellVolumes()[c] - before[c]) / before[c]);
        worstMismatch = std::max(
            worstMismatch, std::abs(net[c] - (mesh.cellVolumes()[c] - before[c])) / before[c]);
    }
    std::printf("solid body: worst point error %.2e m, volume change %.2e, swept mismatch %.2e\n",
                worst, worstChange, worstMismatch);
    // A rigid motion keeps every volume; the swept volumes add up to that (zero) change to
    // round-off relative to the cell volume (PolyMesh's space conservation).
    EXPECT_LT(worstChange, 1e-12);
    EXPECT_LT(worstMismatch, 1e-12);

    // The start pose gives the reference points back exactly.
    const MeshMotionResult back =
        motion.pointsFor(Tensor3::Identity(), pose.referenceCentre, pose.referenceCentre);
    EXPECT_EQ(back.points, motion.referencePoints());
}

TEST(MeshMotionInnerRegion, RigidInsideFixedOutsideAndValidAt30Degrees)
{
    const PolyMesh mesh = sixMetreBoxAroundBody();
    MeshMotionSettings s = settingsFor(MeshMotionSettings::Mode::InnerRegion);
    s.innerDistance = 0.3;
    s.outerDistance = 2.0;
    const MeshMotion motion(mesh, s);
    const BodyPose pose{rotationAbout(Vec3(0.2, 0.3, 1), 30 * degree), Vec3::Zero(),
                        Vec3(0.2, -0.1, 0.15)};
    const MeshMotionResult moved = motion.pointsFor(pose);
    const PatchDistance body(mesh, {mesh.findPatch("body")});
    Label nRigid = 0, nFixed = 0;
    Scalar worstRigid = 0;
    for (Label p = 0; p < mesh.nPoints(); ++p) {
        const Vec3& x = mesh.points()[p];
        const Scalar r = body.distance(x);
        if (r <= s.innerDistance) {
            ++nRigid;
            worstRigid =
                std::max(worstRigid, (moved.points[p] - (x + pose.displacement(x))).norm());
        } else if (r >= s.outerDistance) {
            ++nFixed;
            EXPECT_EQ(moved.points[p], x) << "point " << p;
        }
    }
    std::printf("inner region: %d rigid points (error %.2e m), %d fixed; %s\n", nRigid, worstRigid,
                nFixed, moved.quality.summary().c_str());
    EXPECT_GT(nRigid, 200);
    EXPECT_GT(nFixed, 1000);
    EXPECT_LT(worstRigid, 1e-14);  // round-off of one rigid transform of ~1 m coordinates
    // Valid cells: the watch let the motion through, so no tetrahedron folded; the limit
    // itself is the default 0.1.
    EXPECT_GT(moved.quality.minTetVolumeFraction, 0);
    EXPECT_GE(moved.quality.minVolumeRatio, s.minVolumeRatio);
}

TEST(MeshMotionInnerRegion, TwoDimensionalRotationKeepsTheLayersAndThePlane)
{
    BoxAroundBody box;
    box.twoD = true;
    box.outerLo = Vec3(-3, -3, 0);
    box.outerHi = Vec3(3, 3, 0);
    box.cellSize = 0.1;
    const PolyMesh mesh = boxAroundBodyMesh(box);
    MeshMotionSettings s = settingsFor(MeshMotionSettings::Mode::InnerRegion);
    s.innerDistance = 0.2;
    s.outerDistance = 1.5;
    const MeshMotion motion(mesh, s);
    const MeshMotionResult moved = motion.pointsFor(rotationAbout(Vec3::UnitZ(), 30 * degree),
                                                    Vec3::Zero(), Vec3(0.1, 0.05, 0));
    for (Label p = 0; p < mesh.nPoints(); ++p) {
        EXPECT_EQ(moved.points[p].z(), mesh.points()[p].z()) << "point " << p;
    }
    EXPECT_GT(moved.quality.minTetVolumeFraction, 0);
    std::printf("2D inner region, 30 deg: %s\n", moved.quality.summary().c_str());
}

TEST(MeshMotionInnerRegion, AlongAnAxisEveryColumnMovesAlikeUnderAHeave)
{
    // A body heaving in a tank with the mesh moved in layers (innerRegionAxis): a point's
    // displacement depends on its height alone, so the columns of cells move alike, no
    // face turns, and a level surface crossing the cells stays level in them (the water
    // entry's case, tests/validation/WaterEntry).
    const PolyMesh mesh = sixMetreBoxAroundBody();
    MeshMotionSettings s = settingsFor(MeshMotionSettings::Mode::InnerRegion);
    s.innerRegionAxis = Vec3(0, 0, 2);  // any length: the direction is what counts
    s.slipPatches = {"xMin", "xMax", "yMin", "yMax"};
    s.innerDistance = 0.3;
    s.outerDistance = 2.4;  // the fixed top and bottom lie 2.5 m beyond the body's heights
    const MeshMotion motion(mesh, s);
    const Vec3 heave(0, 0, 0.4);
    const MeshMotionResult moved = motion.pointsFor(Tensor3::Identity(), Vec3::Zero(), heave);

    std::map<Scalar, Scalar> displacementAtHeight;
    Label nRigid = 0, nFixed = 0;
    for (Label p = 0; p < mesh.nPoints(); ++p) {
        const Vec3& x = mesh.points()[p];
        const Vec3 d = moved.points[p] - x;
        // Round-off of the blended identity rotation: a few ulps of 3 m coordinates.
        EXPECT_NEAR(d.x(), 0, 1e-14) << "point " << p;
        EXPECT_NEAR(d.y(), 0, 1e-14) << "point " << p;
        // The same height, the same displacement, to the bit (one fraction per height).
        const auto [it, first] = displacementAtHeight.emplace(x.z(), d.z());
        if (!first) {
            EXPECT_EQ(d.z(), it->second) << "point " << p << " at z = " << x.z();
        }
        const Scalar beyond = std::max({0.0, x.z() - 0.5, -0.5 - x.z()});
        if (beyond <= s.innerDistance) {
            ++nRigid;
            EXPECT_NEAR(d.z(), heave.z(), 1e-14) << "point " << p;
        } else if (beyond >= s.outerDistance) {
            ++nFixed;
            EXPECT_EQ(d.z(), 0) << "point " << p;
        } else {
            // The cosine blend of innerRegionFraction, by the height alone.
            EXPECT_NEAR(d.z(),
                        heave.z() * innerRegionFraction(beyond, s.innerDistance, s.outerDistance),
                        1e-14)
                << "point " << p;
        }
    }
    std::printf("inner region along z: %zu heights, %d rigid points, %d fixed; %s\n",
                displacementAtHeight.size(), nRigid, nFixed, moved.quality.summary().c_str());
    EXPECT_GT(nRigid, 500);   // the layer level with the body, out to the side walls
    EXPECT_GT(nFixed, 100);   // the top and bottom
    EXPECT_GT(moved.quality.minTetVolumeFraction, 0);
    EXPECT_LT(moved.quality.maxNonOrthogonality, 1e-6);  // [deg]: no face turned

    // Fixed points inside the blend are refused, the distance measured along the axis.
    s.outerDistance = 2.6;
    const std::string message = invalidArgumentMessage([&] { MeshMotion(mesh, s); });
    EXPECT_NE(message.find("within 2.5 m of the moving patches along innerRegionAxis"),
              std::string::npos)
        << message;
    s.outerDistance = 2.4;
    s.innerRegionAxis = Vec3(0, 0, std::nan(""));
    EXPECT_NE(invalidArgumentMessage([&] { MeshMotion(mesh, s); }).find("innerRegionAxis"),
              std::string::npos);
}

TEST(MeshMotionQualityWatch, FoldedCellIsRefusedWithItsLocation)
{
    BlockMeshDescription d;
    d.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                  {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    d.blocks = {{{0, 1, 2, 3, 4, 5, 6, 7}, {1, 1, 1}, {1, 1, 1}}};
    d.defaultPatchType = PatchType::Wall;
    const PolyMesh cube = generateBlockMesh(d);

    // One corner pushed past the centre: the volume stays large, but the faces at that
    // corner turn over as seen from the centre.
    VectorList points = cube.points();
    for (Vec3& p : points) {
        if (p == Vec3(1, 1, 1)) p = Vec3(0.3, 0.3, 0.3);
    }
    const MeshMotionQuality folded =
        assessMotionQuality(cube, points, cube.cellVolumes(), cube.cellCentres());
    EXPECT_GT(folded.minVolumeRatio, 0.1);
    EXPECT_LT(folded.minTetVolumeFraction, 0);
    try {
        requireAcceptableQuality(folded, 0.1, "test motion");
        FAIL() << "a folded cell was accepted";
    } catch (const MeshMotionQualityError& e) {
        EXPECT_EQ(e.cell(), 0);
        EXPECT_EQ(e.measure(), "tetrahedron");
        const std::string message = e.what();
        EXPECT_NE(message.find("test motion: cell 0 (at (0.5, 0.5, 0.5) m in the reference mesh)"),
                  std::string::npos)
            << message;
        EXPECT_NE(message.find("not moved"), std::string::npos) << message;
    }

    // Uniform shrinking by 0.4 in each direction: volume ratio 0.064, no fold.
    points = cube.points();
    for (Vec3& p : points) p *= 0.4;
    const MeshMotionQuality shrunk =
        assessMotionQuality(cube, points, cube.cellVolumes(), cube.cellCentres());
    EXPECT_NEAR(shrunk.minVolumeRatio, 0.064, 1e-15);
    EXPECT_GT(shrunk.minTetVolumeFraction, 0);
    try {
        requireAcceptableQuality(shrunk, 0.1, "test motion");
        FAIL() << "a cell below the volume ratio was accepted";
    } catch (const MeshMotionQualityError& e) {
        EXPECT_EQ(e.measure(), "volume ratio");
        EXPECT_NEAR(e.value(), 0.064, 1e-15);
        EXPECT_EQ(e.limit(), 0.1);
        EXPECT_NEAR((e.location() - Vec3(0.5, 0.5, 0.5)).norm(), 0, 1e-15);  // reference centre
    }
    EXPECT_NO_THROW(requireAcceptableQuality(shrunk, 0.05, "test motion"));
}

TEST(MeshMotionPose, TwoDimensionalMeshRefusesMotionOutOfItsPlane)
{
    BoxAroundBody box;
    box.twoD = true;
    const PolyMesh mesh = boxAroundBodyMesh(box);
    const MeshMotion motion(mesh, settingsFor(MeshMotionSettings::Mode::SolidBody));
    EXPECT_THROW(
        motion.pointsFor(rotationAbout(Vec3::UnitX(), 1 * degree), Vec3::Zero(), Vec3::Zero()),
        std::invalid_argument);
    EXPECT_THROW(motion.pointsFor(Tensor3::Identity(), Vec3::Zero(), Vec3(0, 0, 0.01)),
                 std::invalid_argument);
    EXPECT_NO_THROW(motion.pointsFor(rotationAbout(Vec3::UnitZ(), 10 * degree), Vec3::Zero(),
                                     Vec3(0.1, 0.2, 0)));
}

TEST(MeshMotionPose, RigidBodyPoseMovesItsReferencePoints)
{
    const RigidBodyProperties properties(12.0, Vec3(2, 0, 0.5), Vec3(0.3, -0.2, 0.15),
                                         RigidBodyProperties::inertiaTensor(4, 5.5, 6, 0, 0, 0),
                                         RigidBodyProperties::InertiaReference::centreOfGravity);
    RigidBodyState state;
    state.position = Vec3(2.1, 0.05, 0.4);
    state.orientation = UnitQuaternion::fromAxisAngle(Vec3(0.1, 1, 0.2), 10 * degree);
    const RigidBody body(RigidBodyDynamics(properties, MotionConstraint::allFree(), Vec3::Zero()),
                         state);
    const BodyPose pose = bodyPoseOf(body);
    for (const Vec3& x : {Vec3(5.6, 0.3, 0.2), Vec3(-1, 2, 0), Vec3(2, 0, 0.5)}) {
        // Two evaluations of R (x - c_ref) + c on ~5 m coordinates: a few ulps of 5 m.
        EXPECT_LT((x + pose.displacement(x) - body.transformReferencePoint(x)).norm(), 1e-14);
    }
}
