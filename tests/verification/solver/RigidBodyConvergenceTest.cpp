// Free flight of a body whose centre of gravity is off the centre of rotation and whose
// inertia has all products: the coupled 6x6 system (13) about O must reproduce the exact
// invariants of the free motion, the straight uniform flight of G and the constant
// angular momentum about G, with both integrators converging at second order.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "solver/rigidBody/RigidBody.h"

namespace keelson {
namespace {

using Ref = RigidBodyProperties::InertiaReference;

RigidBodyProperties coupledBody()
{
    return {12.0, Vec3::Zero(), Vec3(0.3, -0.2, 0.15),
            RigidBodyProperties::inertiaTensor(4.0, 5.5, 6.0, 0.4, -0.3, 0.25),
            Ref::centreOfGravity};
}

struct FreeFlightErrors {
    Scalar cogPosition = 0;       // |x_G(T) - (x_G0 + V_G T)| [m]
    Scalar angularMomentum = 0;   // |L_G(T) - L_G0| / |L_G0|
};

FreeFlightErrors freeFlight(const std::string& integrator, int steps)
{
    const RigidBodyProperties p = coupledBody();
    const Vec3& rg = p.centreOfGravityOffset();
    RigidBodyState s0;
    s0.position = Vec3(1, -1, 2);
    s0.orientation = UnitQuaternion::fromComponents(0.9, 0.2, -0.3, 0.25);
    s0.linearVelocity = Vec3(0.8, -0.3, 0.5);
    s0.angularVelocity = Vec3(1.1, -0.7, 1.6);
    // G and its velocity, and the angular momentum about G, in earth axes.
    const auto cog = [&](const RigidBodyState& s) { return s.pointToEarth(rg); };
    const auto momentumG = [&](const RigidBodyState& s) {
        return s.toEarth(p.inertiaAboutCentreOfGravity() * s.angularVelocity);
    };
    const Vec3 vG = s0.pointVelocity(rg);
    const Vec3 l0 = momentumG(s0);
    RigidBody body(RigidBodyDynamics(p, MotionConstraint::allFree(), Vec3::Zero()), s0,
                   integrator);
    const Scalar duration = 3.0;
    for (int n = 0; n < steps; ++n) {
        body.update({}, duration / steps);
        body.commit();
    }
    return {(cog(body.state()) - (cog(s0) + vG * duration)).norm(),
            (momentumG(body.state()) - l0).norm() / l0.norm()};
}

class EveryIntegrator : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryIntegrator, FreeFlightWithCogOffsetConvergesAtSecondOrder)
{
    // |omega| ~ 2.1 rad/s over 3 s: 1 rotation; 150, 300, 600 steps.
    const FreeFlightErrors e1 = freeFlight(GetParam(), 150);
    const FreeFlightErrors e2 = freeFlight(GetParam(), 300);
    const FreeFlightErrors e3 = freeFlight(GetParam(), 600);
    // Observed order log2(e(dt) / e(dt/2)) of a second-order scheme: 2 within 0.1 once
    // the leading error term dominates.
    EXPECT_NEAR(std::log2(e2.cogPosition / e3.cogPosition), 2.0, 0.1);
    EXPECT_NEAR(std::log2(e1.cogPosition / e2.cogPosition), 2.0, 0.2);
    EXPECT_NEAR(std::log2(e2.angularMomentum / e3.angularMomentum), 2.0, 0.1);
    // And small in absolute terms: (|omega| dt)^2 = 1.8e-4 at 600 steps.
    EXPECT_LT(e3.cogPosition, 1e-3);
    EXPECT_LT(e3.angularMomentum, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(RigidBodyIntegrator, EveryIntegrator,
                         ::testing::ValuesIn(rigidBodyIntegratorNames()));

}  // namespace
}  // namespace keelson
