// Constraints: any subset of the six degrees of freedom free, in earth or body axes.
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "solver/rigidBody/RigidBody.h"

namespace keelson {
namespace {

using Ref = RigidBodyProperties::InertiaReference;
using ::testing::HasSubstr;
constexpr Scalar eps = std::numeric_limits<Scalar>::epsilon();

// CoG offset in all axes and all products of inertia, so every constrained direction is
// loaded through the coupling terms of (13), not only by the applied load.
RigidBodyProperties coupledBody()
{
    return {50.0, Vec3(2, 0, 0.5), Vec3(0.3, 0.1, -0.2),
            RigidBodyProperties::inertiaTensor(6.0, 20.0, 22.0, 0.8, -0.5, 1.2),
            Ref::centreOfGravity};
}

const Vec3 gravity(0, 0, -9.81);
// Oblique: every component nonzero, in earth axes about O.
const RigidBodyLoad obliqueLoad{Vec3(120, -80, 600), Vec3(-30, 45, 25)};

MotionConstraint heaveAndPitch()
{
    return {ConstraintFrame::earth, {false, false, true}, ConstraintFrame::body,
            {false, true, false}};
}

class EveryIntegrator : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryIntegrator, HeaveAndPitchOnlyBodyKeepsTheOtherFourAtZero)
{
    RigidBodyState s0;
    s0.position = Vec3(2, 0, 0.5);
    RigidBody body(RigidBodyDynamics(coupledBody(), heaveAndPitch(), gravity), s0, GetParam());
    body.setExternalLoad(obliqueLoad);
    for (int n = 0; n < 400; ++n) {
        for (int outer = 0; outer < 2; ++outer) body.update(obliqueLoad, 5e-3);
        body.commit();
    }
    const RigidBodyState& s = body.state();
    // Constrained components are removed exactly (set to zero, not reduced by a solve),
    // so they stay exactly at their initial values.
    EXPECT_EQ(s.position.x(), s0.position.x());
    EXPECT_EQ(s.position.y(), s0.position.y());
    EXPECT_EQ(s.orientation.eps1(), 0.0);
    EXPECT_EQ(s.orientation.eps3(), 0.0);
    EXPECT_EQ(s.eulerAngles().roll, 0.0);
    EXPECT_EQ(s.eulerAngles().yaw, 0.0);
    EXPECT_EQ(s.angularVelocity.x(), 0.0);
    EXPECT_EQ(s.angularVelocity.z(), 0.0);
    // Earth-axes velocity from body axes: zero to round-off of the rotation.
    EXPECT_LT(std::abs(s.earthVelocity().x()), 8 * eps * s.linearVelocity.norm());
    EXPECT_LT(std::abs(s.earthVelocity().y()), 8 * eps * s.linearVelocity.norm());
    // The free ones respond (2 s of heave under 600 - 490 N, pitch under 45 N m).
    EXPECT_GT(std::abs(s.position.z() - s0.position.z()), 0.1);
    EXPECT_GT(std::abs(s.eulerAngles().pitch), 0.1);
}

TEST(MotionConstraint, InitialAccelerationSolvesTheHandDerivedTwoByTwoSystem)
{
    // From rest, level: nu = (0, 0, w, 0, q, 0), and rows w and q of (13) are
    //   m (w_dot - x_g q_dot)               = Z = F_z + m g_z
    //   I_yy q_dot - m x_g w_dot            = M = M_y - m x_g g_z    (about O)
    // (the products of inertia enter only with p_dot, r_dot, held at zero).
    const RigidBodyProperties p = coupledBody();
    const RigidBodyDynamics dynamics(p, heaveAndPitch(), gravity);
    const BodyAcceleration a = dynamics.acceleration(RigidBodyState{}, obliqueLoad);
    const Scalar m = p.mass(), xg = p.centreOfGravityOffset().x(), iyy = p.iyy();
    const Scalar z = obliqueLoad.force.z() + m * gravity.z();
    const Scalar my = obliqueLoad.moment.y() - m * xg * gravity.z();
    const Scalar det = m * iyy - m * xg * m * xg;
    const Scalar wDot = (iyy * z + m * xg * my) / det;
    const Scalar qDot = (m * my + m * xg * z) / det;
    EXPECT_NEAR(a.linear.z(), wDot, 1e-14 * std::abs(wDot));
    EXPECT_NEAR(a.angular.y(), qDot, 1e-14 * std::abs(qDot));
    EXPECT_EQ(a.linear.x(), 0.0);
    EXPECT_EQ(a.linear.y(), 0.0);
    EXPECT_EQ(a.angular.x(), 0.0);
    EXPECT_EQ(a.angular.z(), 0.0);
}

TEST(MotionConstraint, ReactionDoesNoWorkOnTheFreeMotion)
{
    RigidBody body(RigidBodyDynamics(coupledBody(), heaveAndPitch(), gravity), RigidBodyState{});
    for (int n = 0; n < 100; ++n) {
        body.update(obliqueLoad, 5e-3);
        body.commit();
    }
    const Vector6 reaction = body.constraintReaction();
    Vector6 nu;
    nu << body.state().linearVelocity, body.state().angularVelocity;
    ASSERT_GT(nu.norm(), 0.1);
    // Ideal constraint: nu . lambda = 0 up to the round-off of the O(600) terms.
    EXPECT_LT(std::abs(nu.dot(reaction)), 1e-12 * nu.norm() * reaction.norm());
    // It holds the surge/sway force and the roll/yaw moments.
    EXPECT_GT(reaction.head<2>().norm(), 10.0);
    EXPECT_GT(std::abs(reaction(3)), 1.0);
}

TEST_P(EveryIntegrator, ManoeuvringBodyStaysInTheHorizontalPlane)
{
    // Surge, sway, yaw free in earth axes: z, roll and pitch held.
    const MotionConstraint planar(ConstraintFrame::earth, {true, true, false},
                                  ConstraintFrame::earth, {false, false, true});
    RigidBodyState s0;
    s0.orientation = UnitQuaternion::fromAxisAngle(Vec3::UnitZ(), 0.3);
    s0.linearVelocity = s0.toBody(Vec3(1.5, 0.2, 0));
    s0.angularVelocity = Vec3(0, 0, 0.1);
    RigidBody body(RigidBodyDynamics(coupledBody(), planar, gravity), s0, GetParam());
    for (int n = 0; n < 400; ++n) {
        body.update(obliqueLoad, 5e-3);
        body.commit();
    }
    const RigidBodyState& s = body.state();
    EXPECT_EQ(s.position.z(), 0.0);
    EXPECT_EQ(s.orientation.eps1(), 0.0);
    EXPECT_EQ(s.orientation.eps2(), 0.0);
    EXPECT_GT(std::abs(s.eulerAngles().yaw - 0.3), 0.1);
    EXPECT_GT(std::abs(s.position.x()), 1.0);
}

TEST_P(EveryIntegrator, BodyAxisSurgeFollowsThePitchedHull)
{
    // Free to move along its own x axis and to pitch: the velocity stays along body x.
    const MotionConstraint surgeAndPitch(ConstraintFrame::body, {true, false, false},
                                         ConstraintFrame::body, {false, true, false});
    RigidBody body(RigidBodyDynamics(coupledBody(), surgeAndPitch, gravity), RigidBodyState{},
                   GetParam());
    for (int n = 0; n < 400; ++n) {
        body.update(obliqueLoad, 5e-3);
        body.commit();
    }
    const RigidBodyState& s = body.state();
    EXPECT_EQ(s.linearVelocity.y(), 0.0);
    EXPECT_EQ(s.linearVelocity.z(), 0.0);
    EXPECT_GT(std::abs(s.linearVelocity.x()), 0.1);
    EXPECT_GT(std::abs(s.eulerAngles().pitch), 0.1);
}

TEST(MotionConstraint, FixedBodyDoesNotMoveAndReactsTheWholeLoad)
{
    RigidBody body(RigidBodyDynamics(coupledBody(), MotionConstraint::fixed(), gravity),
                   RigidBodyState{});
    body.update(obliqueLoad, 1e-2);
    EXPECT_EQ(body.state().position, Vec3::Zero());
    EXPECT_EQ(body.state().orientation.eta(), 1.0);
    // At rest lambda = -tau (body axes = earth axes here), tau = load + weight at G.
    const RigidBodyDynamics& d = body.dynamics();
    const RigidBodyLoad total = obliqueLoad + d.gravityLoad(body.state());
    Vector6 expected;
    expected << -total.force, -total.moment;
    EXPECT_LT((body.constraintReaction() - expected).norm(), 1e-13 * expected.norm());
}

TEST(MotionConstraint, InitialVelocityThatViolatesTheConstraintIsRejected)
{
    RigidBodyState s;
    s.linearVelocity = Vec3(1, 0, 0);  // surge, but only heave is free
    try {
        RigidBody body(RigidBodyDynamics(coupledBody(), heaveAndPitch(), gravity), s);
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_THAT(e.what(), HasSubstr("translation free along earth z"));
        EXPECT_THAT(e.what(), HasSubstr("rotation free about body y"));
    }
    EXPECT_EQ(MotionConstraint::fixed().describe(),
              "translation free along none; rotation free about none");
    EXPECT_EQ(heaveAndPitch().freeCount(), 2);
}

INSTANTIATE_TEST_SUITE_P(RigidBodyIntegrator, EveryIntegrator,
                         ::testing::ValuesIn(rigidBodyIntegratorNames()));

}  // namespace
}  // namespace keelson
