// RigidBody: pose of the reference geometry, monitor record, and a steady spin about a
// non-principal axis held by the gyroscopic moment.
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "solver/rigidBody/RigidBody.h"

namespace keelson {
namespace {

using Ref = RigidBodyProperties::InertiaReference;
constexpr Scalar eps = std::numeric_limits<Scalar>::epsilon();
constexpr Scalar pi = std::numbers::pi;

RigidBodyProperties coupledBody()
{
    return {12.0, Vec3(2, 0, 0.5), Vec3(0.3, -0.2, 0.15),
            RigidBodyProperties::inertiaTensor(4.0, 5.5, 6.0, 0.4, -0.3, 0.25),
            Ref::centreOfGravity};
}

RigidBodyState pitchedState()
{
    RigidBodyState s;
    s.position = Vec3(2.1, 0.0, 0.4);
    s.orientation = quaternionFromEulerAngles({0.0, 10 * pi / 180, 0.0});
    s.linearVelocity = Vec3(0.5, 0.0, -0.1);
    s.angularVelocity = Vec3(0.0, 0.2, 0.0);
    return s;
}

TEST(RigidBody, ReferenceGeometryFollowsThePose)
{
    const RigidBody body(
        RigidBodyDynamics(coupledBody(), MotionConstraint::allFree(), Vec3::Zero()),
        pitchedState());
    const Vec3 c0 = body.properties().centreOfRotation();
    const RigidBodyState& s = body.state();
    EXPECT_LT((body.transformReferencePoint(c0) - s.position).norm(), 8 * eps);
    const Vec3 bow(5.6, 0.3, 0.2);
    const Vec3 expected = s.position + s.rotationMatrix() * (bow - c0);
    EXPECT_LT((body.transformReferencePoint(bow) - expected).norm(), 16 * eps * 4);
    // x = R x_ref + t, the pose convention of ActuatorDisk::setBodyPose.
    EXPECT_LT((body.rotation() * bow + body.translation() - expected).norm(), 16 * eps * 4);
    EXPECT_LT((body.referencePointVelocity(bow) - s.pointVelocity(bow - c0)).norm(), 8 * eps);
}

TEST(RigidBody, MonitorValuesCarryNamesWithUnits)
{
    RigidBody body(RigidBodyDynamics(coupledBody(), MotionConstraint::allFree(), Vec3::Zero()),
                   pitchedState());
    const RigidBodyLoad load{Vec3(1, 2, 3), Vec3(4, 5, 6)};
    body.update(load, 1e-3);
    const auto values = body.monitorValues();
    const std::vector<std::string> names{
        "x [m]",    "y [m]",    "z [m]",     "roll [deg]", "pitch [deg]", "yaw [deg]",
        "eta [-]",  "eps1 [-]", "eps2 [-]",  "eps3 [-]",   "u [m/s]",     "v [m/s]",
        "w [m/s]",  "p [rad/s]", "q [rad/s]", "r [rad/s]", "Fx [N]",      "Fy [N]",
        "Fz [N]",   "Mx [N m]", "My [N m]",  "Mz [N m]"};
    ASSERT_EQ(values.size(), names.size());
    for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(values[i].first, names[i]);
    const RigidBodyState& s = body.state();
    EXPECT_EQ(values[2].second, s.position.z());
    EXPECT_NEAR(values[4].second, s.eulerAngles().pitch * 180 / pi, 1e-12);
    // 10 deg plus the pitch rate 0.2 rad/s over 1 ms (~0.0115 deg), to first order.
    EXPECT_NEAR(values[4].second, 10.0 + 0.2e-3 * 180 / pi, 1e-3);
    EXPECT_EQ(values[6].second, s.orientation.eta());
    EXPECT_EQ(values[10].second, s.linearVelocity.x());
    EXPECT_EQ(values[14].second, s.angularVelocity.y());
    EXPECT_EQ(values[18].second, 3.0);
    EXPECT_EQ(values[21].second, 6.0);
}

struct SpinErrors {
    Scalar rate = 0, attitude = 0, drift = 0;
};

// Spin Omega = 2 pi rad/s about body x with O fixed, for five turns. The load that keeps
// it steady (closed form, see RigidBodyEquationsTest): force -m Omega^2 (0, y_g, z_g),
// moment Omega^2 (0, I_xz, -I_xy), both fixed in the body, i.e. rotating in earth axes.
SpinErrors steadySpin(const std::string& integrator, int stepsPerTurn)
{
    const RigidBodyProperties p = coupledBody();
    const Scalar omega = 2 * pi;
    const Vec3& rg = p.centreOfGravityOffset();
    const Vec3 forceBody = -p.mass() * omega * omega * Vec3(0, rg.y(), rg.z());
    const Vec3 momentBody = omega * omega * Vec3(0, p.ixz(), -p.ixy());
    const auto load = [&](const RigidBodyState& s) {
        return RigidBodyLoad{s.toEarth(forceBody), s.toEarth(momentBody)};
    };
    RigidBodyState s0;
    s0.position = p.centreOfRotation();
    s0.angularVelocity = Vec3(omega, 0, 0);
    RigidBody body(RigidBodyDynamics(p, MotionConstraint::allFree(), Vec3::Zero()), s0,
                   integrator);
    body.setExternalLoad(load(body.state()));
    const Scalar dt = 1.0 / stepsPerTurn;
    SpinErrors e;
    for (int n = 1; n <= 5 * stepsPerTurn; ++n) {
        for (int outer = 0; outer < 4; ++outer) body.update(load(body.state()), dt);
        body.commit();
        const RigidBodyState& s = body.state();
        e.rate = std::max(e.rate, (s.angularVelocity - s0.angularVelocity).norm() / omega);
        const Tensor3 exact =
            UnitQuaternion::fromAxisAngle(Vec3::UnitX(), omega * n * dt).rotationMatrix();
        e.attitude = std::max(e.attitude, (s.rotationMatrix() - exact).cwiseAbs().maxCoeff());
        e.drift = std::max(e.drift, (s.position - s0.position).norm());
    }
    return e;
}

TEST(RigidBody, SymplecticHoldsASteadySpinAboutANonPrincipalAxisExactly)
{
    // Stoermer-Verlet evaluates the body-fixed load at the states where it is applied, so
    // the balance w x I w holds at every kick and the spin is exact up to round-off.
    const SpinErrors e = steadySpin("symplectic", 200);
    EXPECT_LT(e.rate, 1e-12);
    EXPECT_LT(e.attitude, 1e-12);
    EXPECT_LT(e.drift, 1e-12);
}

TEST(RigidBody, CrankNicolsonHoldsASteadySpinAboutANonPrincipalAxisToSecondOrder)
{
    // Crank-Nicolson averages the earth-axes loads of the two ends of a step, whose chord
    // is shorter than the rotating load at mid-step by 1 - cos(Omega dt / 2) =
    // (Omega dt)^2 / 8 of it (1.2e-4 at 200 steps per turn): the spin rate is held to
    // that order, and the small unbalanced rotating force lets O drift at second order.
    const SpinErrors coarse = steadySpin("crankNicolson", 200);
    const SpinErrors fine = steadySpin("crankNicolson", 400);
    const Scalar h = 2 * pi / 200;
    EXPECT_LT(coarse.rate, h * h / 8);
    EXPECT_NEAR(coarse.rate / fine.rate, 4.0, 0.4);
    EXPECT_NEAR(coarse.attitude / fine.attitude, 4.0, 0.4);
    EXPECT_NEAR(coarse.drift / fine.drift, 4.0, 0.4);
}

}  // namespace
}  // namespace keelson
