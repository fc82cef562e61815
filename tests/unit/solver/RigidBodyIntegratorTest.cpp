// Integrators and the outer-iteration protocol: closed-form free fall and uniform
// acceleration, selection by name, update/commit, acceleration relaxation.
#include <cmath>
#include <limits>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "solver/rigidBody/RigidBody.h"

namespace keelson {
namespace {

using Ref = RigidBodyProperties::InertiaReference;
using ::testing::HasSubstr;

class EveryIntegrator : public ::testing::TestWithParam<std::string> {};

// CoG offset and products of inertia on purpose: a uniform field exerts no moment about
// G, so the body must not start to rotate although the moment about O is not zero.
RigidBodyProperties coupledBody()
{
    return {8.0, Vec3::Zero(), Vec3(0.4, -0.1, 0.25),
            RigidBodyProperties::inertiaTensor(2.0, 3.0, 3.5, 0.2, -0.1, 0.15),
            Ref::centreOfGravity};
}

RigidBodyState tiltedAndMoving(const Vec3& earthVelocity)
{
    RigidBodyState s;
    s.position = Vec3(1, 2, 10);
    s.orientation = UnitQuaternion::fromComponents(0.9, 0.2, -0.3, 0.25);
    s.linearVelocity = s.toBody(earthVelocity);
    return s;
}

TEST_P(EveryIntegrator, FreeFallMatchesTheClosedForm)
{
    const Vec3 g(0, 0, -9.81);
    const Vec3 v0(1.5, -0.5, 4.0);
    const RigidBodyState s0 = tiltedAndMoving(v0);
    RigidBody body(RigidBodyDynamics(coupledBody(), MotionConstraint::allFree(), g), s0,
                   GetParam());
    const Scalar dt = 1e-3;
    const int steps = 1000;
    for (int n = 0; n < steps; ++n) {
        body.update({}, dt);
        body.commit();
    }
    const Scalar t = body.time();
    EXPECT_NEAR(t, 1.0, 1e-12);
    const Vec3 exact = s0.position + v0 * t + 0.5 * g * t * t;
    // Both schemes are exact for constant acceleration; what remains is round-off,
    // accumulated over 1000 steps: 1e-12 relative to the largest term.
    const Scalar scale = std::max({s0.position.norm(), v0.norm() * t, 0.5 * g.norm() * t * t});
    EXPECT_LT((body.state().position - exact).norm(), 1e-12 * scale);
    EXPECT_LT((body.state().earthVelocity() - (v0 + g * t)).norm(), 1e-12 * (v0 + g * t).norm());
    // No rotation in a uniform field: the attitude stays put to round-off.
    EXPECT_LT(body.state().angularVelocity.norm(), 1e-13);
    EXPECT_NEAR(std::abs(body.state().orientation.eta()), s0.orientation.eta(), 1e-13);
}

TEST_P(EveryIntegrator, UniformAccelerationUnderAConstantForceThroughG)
{
    const Vec3 g(0, 0, -9.81);
    const Vec3 v0(-2.0, 0.3, 0.1);
    const Vec3 force(24.0, -16.0, 100.0);
    const RigidBodyProperties properties = coupledBody();
    const RigidBodyState s0 = tiltedAndMoving(v0);
    RigidBody body(RigidBodyDynamics(properties, MotionConstraint::allFree(), g), s0,
                   GetParam());
    const auto loadThroughG = [&](const RigidBodyState& s) {
        return RigidBodyLoad::forceAt(
            force, s.pointToEarth(properties.centreOfGravityOffset()), s.position);
    };
    body.setExternalLoad(loadThroughG(body.state()));
    const Scalar dt = 2e-3;
    for (int n = 0; n < 500; ++n) {
        // Outer iterations with the load of the latest trial state, as a flow solver would.
        for (int outer = 0; outer < 3; ++outer) body.update(loadThroughG(body.state()), dt);
        body.commit();
    }
    const Scalar t = body.time();
    const Vec3 a = force / properties.mass() + g;
    const Vec3 exact = s0.position + v0 * t + 0.5 * a * t * t;
    const Scalar scale = std::max({s0.position.norm(), v0.norm() * t, 0.5 * a.norm() * t * t});
    // Exact for constant acceleration; round-off over 500 steps (1e-12 relative).
    EXPECT_LT((body.state().position - exact).norm(), 1e-12 * scale);
    EXPECT_LT((body.state().earthVelocity() - (v0 + a * t)).norm(), 1e-12 * (v0 + a * t).norm());
    EXPECT_LT(body.state().angularVelocity.norm(), 1e-13);
}

TEST_P(EveryIntegrator, RepeatedUpdatesStartFromTheSameStartState)
{
    const RigidBodyState s0 = tiltedAndMoving(Vec3(1, 0, 0));
    RigidBodyState spinning = s0;
    spinning.angularVelocity = Vec3(0.3, -0.2, 1.0);
    RigidBody body(RigidBodyDynamics(coupledBody(), MotionConstraint::allFree(), Vec3::Zero()),
                   spinning, GetParam());
    const RigidBodyLoad load{Vec3(1, 2, 3), Vec3(0.1, -0.2, 0.3)};
    const RigidBodyState first = body.update(load, 0.01);
    body.update({Vec3(-5, 0, 0), Vec3::Zero()}, 0.01);
    const RigidBodyState again = body.update(load, 0.01);
    // advance() is a pure function of (start, load, dt): bitwise the same answer.
    EXPECT_EQ(first.position, again.position);
    EXPECT_EQ(first.linearVelocity, again.linearVelocity);
    EXPECT_EQ(first.angularVelocity, again.angularVelocity);
    EXPECT_EQ(first.orientation.epsilon(), again.orientation.epsilon());
    EXPECT_EQ(body.startState().position, spinning.position);
    EXPECT_NEAR(body.time(), 0.01, 1e-15);
    EXPECT_NEAR(again.orientation.squaredNorm(), 1.0, 1e-15);
}

TEST_P(EveryIntegrator, EndPoseDependenceOnTheEndLoadIsAsAdvertised)
{
    RigidBody body(RigidBodyDynamics(coupledBody(), MotionConstraint::allFree(), Vec3::Zero()),
                   tiltedAndMoving(Vec3(1, 0, 0)), GetParam());
    const Vec3 a = body.update({Vec3(1, 2, 3), Vec3::Zero()}, 0.01).position;
    const Vec3 b = body.update({Vec3(-4, 0, 9), Vec3::Zero()}, 0.01).position;
    EXPECT_EQ(a != b, body.integrator().endPoseDependsOnEndLoad());
}

TEST_P(EveryIntegrator, AccelerationRelaxationStabilisesAddedMassCoupling)
{
    // Model of a light body in a partitioned coupling: the fluid load responds to the
    // body's latest acceleration A through an added mass m_a = 2 m (density ratio 0.25
    // for a sphere), F_k = F_0 - m_a A_{k-1}. The converged answer is
    // A = F_0 / (m + m_a), and the outer-iteration error is multiplied by
    // 1 - alpha (1 + m_a / m) per iteration (RigidBody.h).
    const Scalar m = 8.0, addedMass = 2 * m;
    const Vec3 f0(0, 0, 30.0);
    const RigidBodyProperties sphere(m, Vec3::Zero(), Vec3::Zero(),
                                     Vec3::Constant(0.4).asDiagonal(), Ref::centreOfGravity);
    const Scalar converged = f0.z() / (m + addedMass);
    for (const Scalar alpha : {1.0, 0.5, 1.0 / 3.0}) {
        RigidBody body(RigidBodyDynamics(sphere, MotionConstraint::allFree(), Vec3::Zero()),
                       RigidBodyState{}, GetParam());
        body.setAccelerationRelaxation(alpha);
        Scalar previousError = 0;
        for (int k = 0; k < 40; ++k) {
            const Vec3 a = inertialAccelerationOfOrigin(body.state(), body.acceleration());
            body.update({f0 - addedMass * a, Vec3::Zero()}, 0.01);
            const Scalar error =
                inertialAccelerationOfOrigin(body.state(), body.acceleration()).z() - converged;
            if (k > 0 && std::abs(previousError) > 1e-9) {
                // The measured contraction equals the theoretical factor to round-off.
                EXPECT_NEAR(error / previousError, 1 - alpha * (1 + addedMass / m), 1e-9)
                    << "alpha " << alpha << " iteration " << k;
            }
            previousError = error;
        }
        if (alpha < 0.6) {
            EXPECT_LT(std::abs(previousError), 1e-6 * converged) << "alpha " << alpha;
        } else {
            EXPECT_GT(std::abs(previousError), converged) << "alpha " << alpha;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(RigidBodyIntegrator, EveryIntegrator,
                         ::testing::ValuesIn(rigidBodyIntegratorNames()));

TEST(RigidBodyIntegrator, UnknownNameListsTheValidOnes)
{
    try {
        makeRigidBodyIntegrator("newmark");
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_THAT(e.what(), HasSubstr("\"newmark\""));
        EXPECT_THAT(e.what(), HasSubstr("symplectic, crankNicolson"));
    }
    EXPECT_EQ(makeRigidBodyIntegrator("symplectic")->name(), "symplectic");
    EXPECT_EQ(makeRigidBodyIntegrator("crankNicolson")->name(), "crankNicolson");
}

TEST(RigidBody, ProtocolErrorsAreReported)
{
    RigidBody body(RigidBodyDynamics(coupledBody(), MotionConstraint::allFree(), Vec3::Zero()),
                   RigidBodyState{});
    EXPECT_THROW(body.commit(), std::logic_error);
    EXPECT_THROW(body.update({}, 0.0), std::invalid_argument);
    EXPECT_THROW(body.update({}, -1e-3), std::invalid_argument);
    EXPECT_THROW(body.setAccelerationRelaxation(0.0), std::invalid_argument);
    EXPECT_THROW(body.setAccelerationRelaxation(1.5), std::invalid_argument);
    const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
    EXPECT_THROW(body.update({Vec3(nan, 0, 0), Vec3::Zero()}, 1e-3), std::invalid_argument);
    body.update({}, 1e-3);
    EXPECT_THROW(body.update({}, 2e-3), std::invalid_argument);
    EXPECT_THROW(body.setExternalLoad({}), std::logic_error);
    body.commit();
    EXPECT_THROW(body.commit(), std::logic_error);
    EXPECT_THROW(RigidBody(RigidBodyDynamics(coupledBody(), {}, Vec3::Zero()), {}, "euler"),
                 std::invalid_argument);
}

}  // namespace
}  // namespace keelson
