// Pitching through theta = 90 deg at a constant pitch rate: the quaternion attitude
// (eqs. 8-10) stays smooth and exact, while integrating the Euler-angle kinematics
// (eq. 7) breaks down at the gimbal lock. Away from it the two agree.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "solver/rigidBody/RigidBody.h"

namespace keelson {
namespace {

constexpr Scalar pi = std::numbers::pi;
constexpr Scalar degree = pi / 180;

Scalar maxAbs(const Tensor3& a) { return a.cwiseAbs().maxCoeff(); }

// A sphere (isotropic inertia) spun about body y at rate q0: torque-free with
// w x I w = 0, so v2 stays (0, q0, 0) and the exact attitude is R(t) = R0 Ry(q0 t).
RigidBody pitchingSphere(const UnitQuaternion& initialAttitude, Scalar pitchRate,
                         const std::string& integrator)
{
    const RigidBodyProperties sphere(2.0, Vec3::Zero(), Vec3::Zero(),
                                     Vec3::Constant(0.08).asDiagonal(),
                                     RigidBodyProperties::InertiaReference::centreOfGravity);
    RigidBodyState s;
    s.orientation = initialAttitude;
    s.angularVelocity = Vec3(0, pitchRate, 0);
    return {RigidBodyDynamics(sphere, MotionConstraint::allFree(), Vec3::Zero()), s, integrator};
}

Tensor3 pitchedBy(const Tensor3& r0, Scalar angle)
{
    return r0 * UnitQuaternion::fromAxisAngle(Vec3::UnitY(), angle).rotationMatrix();
}

// Classical RK4 on eq. (7) for a constant body rate.
EulerAngles rk4Step(const EulerAngles& a, const Vec3& w, Scalar dt)
{
    const auto add = [](const EulerAngles& e, const Vec3& d, Scalar h) {
        return EulerAngles{e.roll + h * d.x(), e.pitch + h * d.y(), e.yaw + h * d.z()};
    };
    const Vec3 k1 = eulerAngleRates(a, w);
    const Vec3 k2 = eulerAngleRates(add(a, k1, dt / 2), w);
    const Vec3 k3 = eulerAngleRates(add(a, k2, dt / 2), w);
    const Vec3 k4 = eulerAngleRates(add(a, k3, dt), w);
    return add(a, (k1 + 2 * k2 + 2 * k3 + k4) / 6, dt);
}

class GimbalLock : public ::testing::TestWithParam<std::string> {};

TEST_P(GimbalLock, QuaternionPitchesSmoothlyThroughNinetyDegrees)
{
    // Pure pitch from level: q = (cos(q0 t / 2), 0, sin(q0 t / 2), 0) exactly, for a full
    // revolution.
    const Scalar rate = 1.0, dt = 1e-3;
    RigidBody body = pitchingSphere(UnitQuaternion(), rate, GetParam());
    UnitQuaternion previous = body.state().orientation;
    Scalar maxError = 0, maxIncrement = 0;
    const int steps = int(2 * pi / (rate * dt));
    for (int n = 1; n <= steps; ++n) {
        body.update({}, dt);
        body.commit();
        const UnitQuaternion& q = body.state().orientation;
        const Scalar half = 0.5 * rate * n * dt;
        maxError = std::max({maxError, std::abs(q.eta() - std::cos(half)),
                             std::abs(q.eps2() - std::sin(half)), std::abs(q.eps1()),
                             std::abs(q.eps3())});
        maxIncrement = std::max(maxIncrement, Eigen::Vector4d(q.eta() - previous.eta(),
                                                              q.eps1() - previous.eps1(),
                                                              q.eps2() - previous.eps2(),
                                                              q.eps3() - previous.eps3())
                                                  .norm());
        previous = q;
        if (n == int(120 * degree / (rate * dt))) {
            // Past 90 deg the derived Euler angles switch branch: pitch 180 - 120 = 60 deg
            // with roll = yaw = 180 deg describe the same attitude.
            const EulerAngles e = body.state().eulerAngles();
            const Scalar angle = rate * n * dt;
            EXPECT_NEAR(e.pitch, pi - angle, 1e-12);
            EXPECT_NEAR(std::abs(e.roll), pi, 1e-12);
            EXPECT_NEAR(std::abs(e.yaw), pi, 1e-12);
            EXPECT_LT(maxAbs(rotationMatrixFromEulerAngles(e) - pitchedBy(Tensor3::Identity(),
                                                                          angle)),
                      1e-12);
        }
    }
    // The body rate is constant, so each step is the exact exp map: only round-off
    // accumulates, at most ~ steps * eps = 1.4e-12.
    EXPECT_LT(maxError, 2e-12);
    // Smooth: every step moves q by the chord 2 sin(q0 dt / 4) <= q0 dt / 2, no jumps.
    EXPECT_LE(maxIncrement, 0.5 * rate * dt * (1 + 1e-9));
}

TEST_P(GimbalLock, EulerAngleKinematicsBreakDownWhereTheQuaternionDoesNot)
{
    // A slight initial roll (0.06 deg) makes the nose pass 0.06 deg from the vertical
    // (without it, phi = 0 exactly and the singular terms of (7) vanish). In eq. (7) the
    // roll and yaw rates grow like tan(theta), 1/cos(theta), up to ~1000 q0, and roll and
    // yaw each swing by ~180 deg within ~ roll0 / q0 = 1 ms, one time step.
    const Scalar roll0 = 1e-3, rate = 1.0, dt = 1e-3;
    const EulerAngles start{roll0, 0, 0};
    const UnitQuaternion q0 = quaternionFromEulerAngles(start);
    const Tensor3 r0 = q0.rotationMatrix();
    RigidBody body = pitchingSphere(q0, rate, GetParam());
    EulerAngles euler = start;
    const Vec3 w(0, rate, 0);
    Scalar quaternionError = 0, eulerErrorBefore60 = 0, maxEulerRate = 0, anglesBefore60 = 0;
    Scalar eulerErrorAt100 = 0;
    const int steps = int(200 * degree / (rate * dt));
    for (int n = 1; n <= steps; ++n) {
        body.update({}, dt);
        body.commit();
        euler = rk4Step(euler, w, dt);
        const Scalar angle = rate * n * dt;
        const Tensor3 exact = pitchedBy(r0, angle);
        quaternionError =
            std::max(quaternionError, maxAbs(body.state().rotationMatrix() - exact));
        const Scalar eulerError = maxAbs(rotationMatrixFromEulerAngles(euler) - exact);
        maxEulerRate = std::max(maxEulerRate, eulerAngleRates(euler, w).norm());
        if (angle <= 60 * degree) {
            eulerErrorBefore60 = std::max(eulerErrorBefore60, eulerError);
            const EulerAngles fromQuaternion = body.state().eulerAngles();
            anglesBefore60 = std::max({anglesBefore60,
                                       std::abs(fromQuaternion.roll - euler.roll),
                                       std::abs(fromQuaternion.pitch - euler.pitch),
                                       std::abs(fromQuaternion.yaw - euler.yaw)});
        }
        if (n == int(100 * degree / (rate * dt))) eulerErrorAt100 = eulerError;
    }
    // Quaternion: exact exp-map steps, round-off only (3490 steps; measured 2e-14).
    EXPECT_LT(quaternionError, 2e-12);
    // Away from the singularity RK4 on (7) is accurate (error ~ dt^4 = 1e-12 per unit
    // time times O(1) derivatives; measured 1e-15) and agrees with the quaternion.
    EXPECT_LT(eulerErrorBefore60, 1e-12);
    EXPECT_LT(anglesBefore60, 1e-12);
    // Near 90 deg the rates of (7) blow up (measured 1350 q0) and a time step that
    // resolves the motion itself (q0 dt = 0.057 deg) no longer resolves the angles:
    // after the pass the Euler-angle attitude carries an error a million times the
    // 1e-12 it had before (measured 6.5e-6), while the quaternion is still exact.
    EXPECT_GT(maxEulerRate, 100 * rate);
    EXPECT_GT(eulerErrorAt100, 1e6 * 1e-12);
}

INSTANTIATE_TEST_SUITE_P(RigidBodyIntegrator, GimbalLock,
                         ::testing::ValuesIn(rigidBodyIntegratorNames()));

}  // namespace
}  // namespace keelson
