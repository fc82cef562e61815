// TriSurface: integral properties by the divergence theorem and transforms.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "solver/geometry/ClosedFormBodies.h"
#include "solver/geometry/TriSurface.h"

using namespace keelson;

namespace {

// Sums of a few dozen terms of order one: round-off is a few ulps.
constexpr Scalar kRoundOff = 1e-13;

}  // namespace

TEST(TriSurface, BoxPropertiesAreExact)
{
    const Vec3 lo(-1.0, 0.5, 2.0);
    const Vec3 hi(3.0, 1.5, 2.5);
    for (const int n : {1, 3}) {
        const TriSurface box = makeBox(lo, hi, n, n + 1, n + 2);
        const Vec3 span = hi - lo;
        EXPECT_NEAR(box.volume(), span.prod(), kRoundOff);
        const Scalar area = 2.0 * (span.x() * span.y() + span.y() * span.z() + span.z() * span.x());
        EXPECT_NEAR(box.area(), area, kRoundOff * area);
        EXPECT_LT((box.centroid() - 0.5 * (lo + hi)).norm(), kRoundOff);
        EXPECT_LT((box.areaCentroid() - 0.5 * (lo + hi)).norm(), kRoundOff);
        EXPECT_EQ(box.boundingBox().min, lo);
        EXPECT_EQ(box.boundingBox().max, hi);
        EXPECT_EQ(box.nTriangles(), 4 * (n * (n + 1) + (n + 1) * (n + 2) + (n + 2) * n));
    }
}

TEST(TriSurface, VolumeDoesNotDependOnTheOriginFarAway)
{
    // Far from the origin a sum of a·(b×c) loses digits unless taken about a nearby point.
    TriSurface box = makeBox(Vec3::Zero(), Vec3(1.0, 2.0, 3.0), 2, 2, 2);
    box.translate(Vec3(1e6, -2e6, 5e5));
    EXPECT_NEAR(box.volume(), 6.0, 1e-8);
    EXPECT_LT((box.centroid() - Vec3(1e6 + 0.5, -2e6 + 1.0, 5e5 + 1.5)).norm(), 1e-8);
}

TEST(TriSurface, InscribedSphereConvergesToTheSphere)
{
    // An inscribed polyhedron has a second-order volume deficit: halving the spacing
    // divides the error by ~4.
    const Scalar exact = 4.0 / 3.0 * std::numbers::pi;
    Scalar previous = 0.0;
    for (const int n : {8, 16, 32, 64}) {
        const TriSurface sphere = makeSphere(Vec3(0.0, 0.0, 1.0), 1.0, n, 2 * n);
        const Scalar error = exact - sphere.volume();
        EXPECT_GT(error, 0.0);
        if (previous > 0.0) {
            EXPECT_NEAR(previous / error, 4.0, 0.3);
        }
        previous = error;
        EXPECT_LT((sphere.centroid() - Vec3(0.0, 0.0, 1.0)).norm(), 1e-12);
    }
}

TEST(TriSurface, TransformsScaleRotateAndTranslate)
{
    const TriSurface original = makeBox(Vec3(0.0, 0.0, 0.0), Vec3(2.0, 1.0, 0.5), 2, 1, 1);
    SurfaceTransform t;
    t.scale = Vec3(2.0, 3.0, 0.5);
    t.rotation = rotationFromDegrees(Vec3(10.0, -20.0, 30.0));
    t.translation = Vec3(1.0, -2.0, 3.0);
    TriSurface moved = original;
    moved.transform(t);
    // Volume scales with det(S); the centroid is an affine covariant.
    EXPECT_NEAR(moved.volume(), original.volume() * 3.0, kRoundOff);
    EXPECT_LT((moved.centroid() - t.apply(original.centroid())).norm(), kRoundOff);
    for (Label p = 0; p < original.nPoints(); ++p) {
        EXPECT_LT((moved.points()[p] - t.apply(original.points()[p])).norm(), kRoundOff);
    }
}

TEST(TriSurface, RotationMatchesTheStatedAngleOrder)
{
    // Rz Ry Rx: x first. 90° about x then 90° about z takes e_y to e_z, then stays.
    const Tensor3 r = rotationFromDegrees(Vec3(90.0, 0.0, 90.0));
    EXPECT_LT((r * Vec3::UnitY() - Vec3::UnitZ()).norm(), 1e-15);
    EXPECT_LT((r * Vec3::UnitX() - Vec3::UnitY()).norm(), 1e-15);
    TriSurface box = makeBox(Vec3(0.0, 0.0, 0.0), Vec3(1.0, 2.0, 3.0));
    box.rotate(r, Vec3(1.0, 1.0, 1.0));
    EXPECT_NEAR(box.volume(), 6.0, kRoundOff);
}

TEST(TriSurface, MirroringKeepsNormalsOutward)
{
    TriSurface box = makeBox(Vec3(0.0, 0.0, 0.0), Vec3(1.0, 2.0, 3.0));
    box.scale(Vec3(1.0, -1.0, 1.0));
    EXPECT_NEAR(box.volume(), 6.0, kRoundOff);
    EXPECT_NEAR(box.centroid().y(), -1.0, kRoundOff);
    box.flipAll();
    EXPECT_NEAR(box.volume(), -6.0, kRoundOff);
}

TEST(TriSurface, RejectsInvalidInput)
{
    VectorList points = {Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()};
    EXPECT_THROW(TriSurface(points, {{0, 1, 3}}), std::invalid_argument);
    EXPECT_THROW(TriSurface(points, {{0, 1, 2}}, {0, 1}), std::invalid_argument);
    EXPECT_THROW(TriSurface(points, {{0, 1, 2}}, {2}, {"a"}), std::invalid_argument);
    const TriSurface named(points, {{0, 1, 2}, {0, 2, 1}}, {0, 1}, {"hull", "rudder"});
    EXPECT_EQ(named.findRegion("rudder"), 1);
    EXPECT_EQ(named.findRegion("keel"), -1);
    EXPECT_EQ(TriSurface(points, {{0, 1, 2}}).regionNames().front(), "region0");

    TriSurface box = makeBox(Vec3::Zero(), Vec3::Ones());
    SurfaceTransform zeroScale;
    zeroScale.scale = Vec3(1.0, 0.0, 1.0);
    EXPECT_THROW(box.transform(zeroScale), std::invalid_argument);
    SurfaceTransform shear;
    shear.rotation(0, 1) = 0.5;
    EXPECT_THROW(box.transform(shear), std::invalid_argument);
    EXPECT_THROW(TriSurface().centroid(), std::domain_error);
    EXPECT_THROW(TriSurface().boundingBox(), std::domain_error);
}
