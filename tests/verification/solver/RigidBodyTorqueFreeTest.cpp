// Torque-free rotation of an asymmetric body (Euler's equations): stability of spin about
// the principal axes, the growth rate of the intermediate-axis instability, and
// conservation of kinetic energy T = 1/2 w.I w, |L| = |I w| and |q| = 1.
//
// Body: principal moments (1, 2, 3) kg m^2 about principal axes that are rotated against
// the body axes, so the tensor has all three products of inertia. Spin Omega = 2 pi rad/s
// (period 1 s) about principal axis k, perturbed by delta Omega along the other two.
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "solver/rigidBody/RigidBody.h"

namespace keelson {
namespace {

constexpr Scalar omega = 2 * std::numbers::pi;
const Vec3 principalMoments(1, 2, 3);

Tensor3 principalAxes()
{
    return UnitQuaternion::fromAxisAngle(Vec3(1, 2, 3), 0.7).rotationMatrix();
}

Tensor3 inertia()
{
    const Tensor3 q = principalAxes();
    return q * principalMoments.asDiagonal() * q.transpose();
}

struct TorqueFreeRun {
    Scalar maxEnergyError = 0;      // max |T/T0 - 1|
    Scalar maxMomentumError = 0;    // max ||L|/|L0| - 1|
    Scalar maxNormError = 0;        // max ||q| - 1|
    Scalar maxOffAxisRate = 0;      // max |w_perp| [rad/s], principal components
    Scalar minOffAxisRate = 1e300;  // min |w_perp|
    Scalar minAxialRate = 1e300;    // min of the component along axis k (sign: flips)
    Scalar energyErrorFirstTenth = 0, energyErrorLastTenth = 0;
};

TorqueFreeRun run(const std::string& integrator, int stepsPerPeriod, int axis, int periods,
                  Scalar delta)
{
    const Tensor3 q = principalAxes();
    const Tensor3 i = inertia();
    const RigidBodyProperties properties(1.0, Vec3::Zero(), Vec3::Zero(), i,
                                         RigidBodyProperties::InertiaReference::centreOfGravity);
    Vec3 principalRate = delta * omega * Vec3::Ones();
    principalRate(axis) = omega;
    RigidBodyState s;
    s.angularVelocity = q * principalRate;
    RigidBody body(RigidBodyDynamics(properties, MotionConstraint::allFree(), Vec3::Zero()), s,
                   integrator);
    const auto energy = [&](const Vec3& w) { return 0.5 * w.dot(i * w); };
    const Scalar t0 = energy(s.angularVelocity), l0 = (i * s.angularVelocity).norm();
    TorqueFreeRun r;
    const int steps = periods * stepsPerPeriod;
    for (int n = 0; n < steps; ++n) {
        body.update({}, 1.0 / stepsPerPeriod);
        body.commit();
        const Vec3& w = body.state().angularVelocity;
        const Scalar energyError = std::abs(energy(w) / t0 - 1);
        r.maxEnergyError = std::max(r.maxEnergyError, energyError);
        if (n < steps / 10) r.energyErrorFirstTenth = std::max(r.energyErrorFirstTenth, energyError);
        if (n >= steps - steps / 10)
            r.energyErrorLastTenth = std::max(r.energyErrorLastTenth, energyError);
        r.maxMomentumError = std::max(r.maxMomentumError, std::abs((i * w).norm() / l0 - 1));
        r.maxNormError = std::max(r.maxNormError,
                                  std::abs(std::sqrt(body.state().orientation.squaredNorm()) - 1));
        Vec3 wp = q.transpose() * w;
        r.minAxialRate = std::min(r.minAxialRate, wp(axis));
        wp(axis) = 0;
        r.maxOffAxisRate = std::max(r.maxOffAxisRate, wp.norm());
        r.minOffAxisRate = std::min(r.minOffAxisRate, wp.norm());
    }
    return r;
}

// 1000 rotation periods at 50 steps per period (|w| dt = 0.126 rad).
constexpr int periods = 1000;
constexpr int stepsPerPeriod = 50;
constexpr Scalar delta = 1e-3;

TEST(TorqueFreeRotation, CrankNicolsonSpinAboutTheMinorAxisIsStableAndConservative)
{
    const TorqueFreeRun r = run("crankNicolson", stepsPerPeriod, 0, periods, delta);
    // Energy and momentum give the invariant
    //   |L|^2 - 2 T I_1 = I_2 (I_2 - I_1) w_2^2 + I_3 (I_3 - I_1) w_3^2 = 8 (delta Omega)^2,
    // an ellipse in (w_2, w_3), so |w_perp| <= sqrt(8 / 2) delta Omega = 2 delta Omega.
    // The scheme conserves T and |L| exactly, so the bound holds to round-off in the
    // invariant (see the major axis below): 1e-6 relative.
    EXPECT_LE(r.maxOffAxisRate, 2 * delta * omega * (1 + 1e-6));
    EXPECT_GT(r.minAxialRate, 0.99 * omega);
    // 1e-6 is the requirement; the midpoint rule conserves both to round-off.
    EXPECT_LT(r.maxEnergyError, 1e-6);
    EXPECT_LT(r.maxMomentumError, 1e-6);
    EXPECT_LT(r.maxNormError, 1e-12);
}

TEST(TorqueFreeRotation, CrankNicolsonSpinAboutTheMajorAxisIsStableAndConservative)
{
    const TorqueFreeRun r = run("crankNicolson", stepsPerPeriod, 2, periods, delta);
    // 2 T I_3 - |L|^2 = I_1 (I_3 - I_1) w_1^2 + I_2 (I_3 - I_2) w_2^2 = 2 (w_1^2 + w_2^2),
    // so |w_perp| = sqrt(2) delta Omega at all times (a circle). The invariant is the
    // difference of 2 T I_3 and |L|^2 (both 9 Omega^2 = 355), each conserved to ~2e-13
    // relative, while it is itself 4 (delta Omega)^2 = 1.6e-4: |w_perp| is known to
    // 0.5 * 2e-13 * 355 / 1.6e-4 = 2e-7 relative (measured 1e-7); allow 1e-6.
    const Scalar circle = std::sqrt(2.0) * delta * omega;
    EXPECT_NEAR(r.maxOffAxisRate, circle, 1e-6 * circle);
    EXPECT_NEAR(r.minOffAxisRate, circle, 1e-6 * circle);
    EXPECT_LT(r.maxEnergyError, 1e-6);
    EXPECT_LT(r.maxMomentumError, 1e-6);
    EXPECT_LT(r.maxNormError, 1e-12);
}

TEST(TorqueFreeRotation, CrankNicolsonSpinAboutTheIntermediateAxisTumbles)
{
    const TorqueFreeRun r = run("crankNicolson", stepsPerPeriod, 1, periods, delta);
    // The perturbation grows from 1e-3 Omega until the body flips: the rate about the
    // intermediate axis reverses (the tennis-racket effect).
    EXPECT_GT(r.maxOffAxisRate, 0.9 * omega);
    EXPECT_LT(r.minAxialRate, -0.9 * omega);
    EXPECT_LT(r.maxEnergyError, 1e-6);
    EXPECT_LT(r.maxMomentumError, 1e-6);
    EXPECT_LT(r.maxNormError, 1e-12);
}

TEST(TorqueFreeRotation, IntermediateAxisGrowthRateMatchesLinearTheory)
{
    // Linearised about w = Omega e_2: w_1'' = (I_2 - I_3)(I_1 - I_2) / (I_1 I_3) Omega^2 w_1,
    // growth rate lambda = Omega / sqrt(3) for I = (1, 2, 3).
    const Tensor3 q = principalAxes();
    const RigidBodyProperties properties(1.0, Vec3::Zero(), Vec3::Zero(), inertia(),
                                         RigidBodyProperties::InertiaReference::centreOfGravity);
    RigidBodyState s;
    s.angularVelocity = q * Vec3(1e-10 * omega, omega, 1e-10 * omega);
    RigidBody body(RigidBodyDynamics(properties, MotionConstraint::allFree(), Vec3::Zero()), s,
                   "crankNicolson");
    const int stepsPerPeriodHere = 100;
    const Scalar dt = 1.0 / stepsPerPeriodHere;
    const auto offAxis = [&] {
        const Vec3 wp = q.transpose() * body.state().angularVelocity;
        return std::hypot(wp.x(), wp.z());
    };
    // Sample once the decaying mode exp(-lambda t) is negligible (t >= 2.5 s:
    // e^(-2 lambda t) < 2e-8) and while the amplitude is still small (< 1e-3 Omega, so the
    // nonlinear terms are below 1e-6 relative).
    const Scalar t1 = 2.5, t2 = 4.0;
    Scalar a1 = 0, a2 = 0;
    for (int n = 1; n <= int(t2 * stepsPerPeriodHere); ++n) {
        body.update({}, dt);
        body.commit();
        if (n == int(t1 * stepsPerPeriodHere)) a1 = offAxis();
    }
    a2 = offAxis();
    ASSERT_LT(a2, 1e-3 * omega);
    const Scalar lambda = std::log(a2 / a1) / (t2 - t1);
    // The midpoint rule's growth factor (1 + lambda dt/2)/(1 - lambda dt/2) gives
    // lambda (1 + (lambda dt)^2 / 12) = lambda (1 + 1.1e-4); nonlinear terms are O(1e-8).
    EXPECT_NEAR(lambda / (omega / std::sqrt(3.0)), 1.0, 3e-4);
}

TEST(TorqueFreeRotation, SymplecticSpinAboutMajorAndMinorAxesIsStable)
{
    for (const int axis : {0, 2}) {
        const TorqueFreeRun r = run("symplectic", stepsPerPeriod, axis, periods, delta);
        // Bounds of the exact motion (above), with room for the scheme's O((w dt)^2)
        // energy error; the norm of q is kept to round-off.
        const Scalar bound = axis == 0 ? 2 * delta * omega : std::sqrt(2.0) * delta * omega;
        EXPECT_LE(r.maxOffAxisRate, bound * (1 + 1e-3)) << "axis " << axis;
        EXPECT_LT(r.maxEnergyError, 1e-6) << "axis " << axis;
        EXPECT_LT(r.maxMomentumError, 1e-6) << "axis " << axis;
        EXPECT_LT(r.maxNormError, 1e-12);
    }
}

TEST(TorqueFreeRotation, SymplecticTumblingEnergyErrorIsBoundedAndSecondOrder)
{
    const TorqueFreeRun coarse = run("symplectic", 50, 1, periods, delta);
    const TorqueFreeRun fine = run("symplectic", 100, 1, periods, delta);
    EXPECT_LT(coarse.minAxialRate, -0.9 * omega);  // it tumbles as well
    // Second order: halving dt divides the energy error by 4 (measured 3.98).
    EXPECT_NEAR(coarse.maxEnergyError / fine.maxEnergyError, 4.0, 0.3);
    // Time-reversible: no secular drift; the error of the last 100 periods is no larger
    // than that of the first 100 (within 10 %: the flips sample the error differently).
    EXPECT_LT(fine.energyErrorLastTenth, 1.1 * fine.energyErrorFirstTenth);
    EXPECT_LT(fine.maxNormError, 1e-12);
}

}  // namespace
}  // namespace keelson
