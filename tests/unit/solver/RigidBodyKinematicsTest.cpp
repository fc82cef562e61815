// Unit quaternion (eqs. 8-10), Euler angles (eqs. 6-7) and the body <-> earth transforms
// of RigidBodyState.
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "solver/rigidBody/EulerAngles.h"
#include "solver/rigidBody/RigidBodyState.h"
#include "solver/rigidBody/UnitQuaternion.h"

namespace keelson {
namespace {

constexpr Scalar eps = std::numeric_limits<Scalar>::epsilon();
constexpr Scalar pi = std::numbers::pi;

Scalar maxAbs(const Tensor3& a) { return a.cwiseAbs().maxCoeff(); }

UnitQuaternion someAttitude()
{
    return UnitQuaternion::fromComponents(0.7, -0.3, 0.5, 0.4);
}

TEST(UnitQuaternion, RotationMatrixOfEq9IsProperOrthogonalAndMatchesEigen)
{
    const UnitQuaternion q = someAttitude();
    const Tensor3 r = q.rotationMatrix();
    // Eigen's quaternion (w, x, y, z) is an independent implementation of the same map.
    const Eigen::Quaterniond e(q.eta(), q.eps1(), q.eps2(), q.eps3());
    // Entries are O(1) sums of a few products: a few ulps.
    EXPECT_LT(maxAbs(r - e.toRotationMatrix()), 8 * eps);
    EXPECT_LT(maxAbs(r.transpose() * r - Tensor3::Identity()), 8 * eps);
    EXPECT_NEAR(r.determinant(), 1.0, 8 * eps);
    const Vec3 v(0.3, -1.2, 2.0);
    EXPECT_LT((q.rotate(v) - r * v).norm(), 8 * eps * v.norm());
    EXPECT_LT((q.inverseRotate(r * v) - v).norm(), 8 * eps * v.norm());
}

TEST(UnitQuaternion, FromComponentsNormalisesAndRejectsZero)
{
    const UnitQuaternion q = UnitQuaternion::fromComponents(2, 0, 0, 0);
    EXPECT_EQ(q.eta(), 1.0);
    EXPECT_NEAR(someAttitude().squaredNorm(), 1.0, 4 * eps);
    EXPECT_THROW(UnitQuaternion::fromComponents(0, 0, 0, 0), std::invalid_argument);
    EXPECT_THROW(UnitQuaternion::fromAxisAngle(Vec3::Zero(), 1.0), std::invalid_argument);
}

TEST(UnitQuaternion, RotationVectorIsAnAxisAngleRotationAndRoundTrips)
{
    const Vec3 axis = Vec3(1, 2, -2).normalized();
    const Scalar angle = 2.5;
    const UnitQuaternion q = UnitQuaternion::fromRotationVector(angle * axis);
    const Tensor3 expected = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    EXPECT_LT(maxAbs(q.rotationMatrix() - expected), 8 * eps);
    EXPECT_LT((q.toRotationVector() - angle * axis).norm(), 16 * eps);
    // Small angles go through the Taylor branch; it must agree with the exact formula to
    // round-off (truncation angle^4/3840 is far below eps at 1e-5 rad).
    const Vec3 small = 1e-5 * axis;
    const UnitQuaternion qs = UnitQuaternion::fromRotationVector(small);
    EXPECT_NEAR(qs.eta(), std::cos(0.5e-5), eps);
    EXPECT_LT((qs.epsilon() - std::sin(0.5e-5) * axis).norm(), eps * 1e-5);
    EXPECT_LT((qs.toRotationVector() - small).norm(), 4 * eps * 1e-5);
    EXPECT_EQ(UnitQuaternion::fromRotationVector(Vec3::Zero()).eta(), 1.0);
}

TEST(UnitQuaternion, ProductComposesRotations)
{
    const UnitQuaternion a = someAttitude();
    const UnitQuaternion b = UnitQuaternion::fromAxisAngle(Vec3(0.2, 1, 0.1), 0.8);
    EXPECT_LT(maxAbs((a * b).rotationMatrix() - a.rotationMatrix() * b.rotationMatrix()),
              16 * eps);
    const UnitQuaternion identity = a * a.conjugate();
    EXPECT_NEAR(identity.eta(), 1.0, 4 * eps);
    EXPECT_LT(identity.epsilon().norm(), 4 * eps);
}

TEST(UnitQuaternion, RateOfEq10IsTheDerivativeOfTheBodyRotation)
{
    // For a constant body rate, q(t) = q0 (x) exp(t omega); eq. (10) must be its derivative.
    const UnitQuaternion q0 = someAttitude();
    const Vec3 omega(0.4, -1.1, 0.7);
    const Scalar h = 1e-5;
    const auto at = [&](Scalar t) { return q0 * UnitQuaternion::fromRotationVector(t * omega); };
    const UnitQuaternion plus = at(h), minus = at(-h);
    const Eigen::Vector4d centralDifference =
        Eigen::Vector4d(plus.eta() - minus.eta(), plus.eps1() - minus.eps1(),
                        plus.eps2() - minus.eps2(), plus.eps3() - minus.eps3()) /
        (2 * h);
    // Central difference: truncation |omega|^3 h^2 / 24 ~ 1e-11, round-off eps / h ~ 2e-11.
    EXPECT_LT((q0.rate(omega) - centralDifference).norm(), 1e-10);
    // The rate is tangent to the unit sphere: q . q_dot = 0.
    const Eigen::Vector4d q(q0.eta(), q0.eps1(), q0.eps2(), q0.eps3());
    EXPECT_NEAR(q.dot(q0.rate(omega)), 0.0, 4 * eps);
}

TEST(EulerAngles, MatrixOfEq6EqualsTheQuaternionOfTheSameAngles)
{
    const EulerAngles a{0.3, -0.6, 2.2};
    const Tensor3 r6 = rotationMatrixFromEulerAngles(a);
    // Row 1 column 2 as corrected in reference-study.md.
    EXPECT_NEAR(r6(0, 1),
                std::cos(a.yaw) * std::sin(a.pitch) * std::sin(a.roll) -
                    std::sin(a.yaw) * std::cos(a.roll),
                4 * eps);
    const Tensor3 zyx = (Eigen::AngleAxisd(a.yaw, Vec3::UnitZ()) *
                         Eigen::AngleAxisd(a.pitch, Vec3::UnitY()) *
                         Eigen::AngleAxisd(a.roll, Vec3::UnitX()))
                            .toRotationMatrix();
    EXPECT_LT(maxAbs(r6 - zyx), 8 * eps);
    EXPECT_LT(maxAbs(quaternionFromEulerAngles(a).rotationMatrix() - r6), 8 * eps);
}

TEST(EulerAngles, RoundTripThroughTheQuaternion)
{
    for (const EulerAngles a : {EulerAngles{0.3, -0.6, 2.2}, EulerAngles{-3.0, 1.2, -0.1},
                                EulerAngles{0.0, 0.0, 0.0}, EulerAngles{1.0, -1.5, 3.1}}) {
        const EulerAngles b = eulerAnglesFromQuaternion(quaternionFromEulerAngles(a));
        // atan2 of O(1) entries: a few ulps, amplified by 1/cos(theta) <= 15 for roll/yaw.
        EXPECT_NEAR(b.roll, a.roll, 1e-13);
        EXPECT_NEAR(b.pitch, a.pitch, 1e-13);
        EXPECT_NEAR(b.yaw, a.yaw, 1e-13);
    }
}

TEST(EulerAngles, RatesOfEq7MatchTheQuaternionKinematicsAwayFromGimbalLock)
{
    // d/dt of the Euler angles of q0 (x) exp(t omega), by central differences.
    const EulerAngles a{0.3, -0.6, 2.2};
    const UnitQuaternion q0 = quaternionFromEulerAngles(a);
    const Vec3 omega(0.4, -1.1, 0.7);
    const Scalar h = 1e-5;
    const EulerAngles plus =
        eulerAnglesFromQuaternion(q0 * UnitQuaternion::fromRotationVector(h * omega));
    const EulerAngles minus =
        eulerAnglesFromQuaternion(q0 * UnitQuaternion::fromRotationVector(-h * omega));
    const Vec3 difference =
        Vec3(plus.roll - minus.roll, plus.pitch - minus.pitch, plus.yaw - minus.yaw) / (2 * h);
    // Central difference: truncation ~ h^2 |d^3 Theta/dt^3| ~ 1e-10, round-off eps / h.
    EXPECT_LT((eulerAngleRates(a, omega) - difference).norm(), 1e-9);
    EXPECT_THROW(eulerAngleRates(EulerAngles{0, pi / 2, 0}, omega), std::domain_error);
}

TEST(RigidBodyState, BodyAndEarthTransformsAreInverse)
{
    RigidBodyState s;
    s.position = Vec3(1, -2, 0.5);
    s.orientation = someAttitude();
    s.linearVelocity = Vec3(2, 0.1, -0.3);
    s.angularVelocity = Vec3(0.2, -0.4, 0.9);
    const Vec3 p(0.3, 0.7, -1.1);
    EXPECT_LT((s.pointToBody(s.pointToEarth(p)) - p).norm(), 16 * eps);
    EXPECT_LT((s.pointToEarth(p) - (s.position + s.rotationMatrix() * p)).norm(), 16 * eps);
    EXPECT_LT((s.toBody(s.toEarth(p)) - p).norm(), 8 * eps);
    // x1_dot = R v1 (eq. 9) and the rigid velocity field.
    EXPECT_LT((s.earthVelocity() - s.rotationMatrix() * s.linearVelocity).norm(), 16 * eps);
    const Vec3 expected =
        s.rotationMatrix() * (s.linearVelocity + s.angularVelocity.cross(p));
    EXPECT_LT((s.pointVelocity(p) - expected).norm(), 16 * eps);
    const EulerAngles e = s.eulerAngles();
    EXPECT_LT(maxAbs(rotationMatrixFromEulerAngles(e) - s.rotationMatrix()), 16 * eps);
}

}  // namespace
}  // namespace keelson
