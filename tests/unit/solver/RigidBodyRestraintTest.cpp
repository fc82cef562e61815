// Restraints: linear spring-damper and angular damper; their loads, the oscillation
// period and decay they produce.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "solver/rigidBody/AngularDamperRestraint.h"
#include "solver/rigidBody/LinearDamperRestraint.h"
#include "solver/rigidBody/LinearSpringRestraint.h"
#include "solver/rigidBody/RigidBody.h"

namespace keelson {
namespace {

using Ref = RigidBodyProperties::InertiaReference;
constexpr Scalar eps = std::numeric_limits<Scalar>::epsilon();
constexpr Scalar pi = std::numbers::pi;

TEST(LinearSpringRestraint, LoadAlongTheLineWithMomentAboutO)
{
    // Body yawed by 90 deg: body x is earth y, so the attachment (0.5, 0, 0) sits at
    // (0, 0.5, 0) + x1. d = attachment - anchor = (0, 0.5, -2), L = sqrt(4.25).
    const LinearSpringRestraint spring(
        {.anchor = {0, 0, 2}, .attachment = {0.5, 0, 0}, .stiffness = 10, .damping = 3,
         .restLength = 1});
    RigidBodyState s;
    s.orientation = UnitQuaternion::fromAxisAngle(Vec3::UnitZ(), pi / 2);
    s.linearVelocity = s.toBody(Vec3(0, 0, 1));  // O moves up at 1 m/s, no rotation
    const RigidBodyLoad load = spring.load(s);
    const Scalar length = std::sqrt(4.25);
    const Vec3 e = Vec3(0, 0.5, -2) / length;
    // Extension rate V . e = -2 / L (shortening); F = -[k (L - L0) + c V.e] e.
    const Vec3 force = -(10 * (length - 1) + 3 * (-2 / length)) * e;
    EXPECT_LT((load.force - force).norm(), 16 * eps * force.norm());
    EXPECT_LT((load.moment - Vec3(0, 0.5, 0).cross(force)).norm(), 16 * eps * force.norm());
}

TEST(LinearSpringRestraint, RejectsBadInput)
{
    EXPECT_THROW(LinearSpringRestraint({.stiffness = -1}), std::invalid_argument);
    EXPECT_THROW(LinearSpringRestraint({.damping = -1}), std::invalid_argument);
    EXPECT_THROW(LinearSpringRestraint({.restLength = -1}), std::invalid_argument);
    EXPECT_THROW(LinearSpringRestraint({.stiffness = std::numeric_limits<Scalar>::infinity()}),
                 std::invalid_argument);
    // Zero length with a nonzero rest length: the push has no direction.
    const LinearSpringRestraint pushed({.stiffness = 1, .restLength = 1});
    EXPECT_THROW(pushed.load(RigidBodyState{}), std::runtime_error);
    // Zero rest length and zero length: no force.
    const LinearSpringRestraint slack({.stiffness = 1});
    EXPECT_EQ(slack.load(RigidBodyState{}).force, Vec3::Zero());
    EXPECT_THROW(AngularDamperRestraint(-0.5), std::invalid_argument);
}

// A body free to heave only, hanging on a vertical spring from (0, 0, 3) under gravity.
struct HangingBody {
    static constexpr Scalar mass = 8.0, stiffness = 200.0, restLength = 1.0, g = 9.81;
    static constexpr Scalar attachmentHeight = 0.1;  // above O, body axes
    Scalar naturalFrequency() const { return std::sqrt(stiffness / mass); }  // 5 rad/s
    // k (L - L0) = m g with L = 3 - z - 0.1.
    Scalar equilibrium() const { return 3 - attachmentHeight - restLength - mass * g / stiffness; }

    RigidBody make(const std::string& integrator, Scalar damping, Scalar displacement) const
    {
        const RigidBodyProperties p(mass, Vec3::Zero(), Vec3(0.05, 0, -0.1),
                                    Vec3(0.3, 0.4, 0.5).asDiagonal(), Ref::centreOfGravity);
        const MotionConstraint heave(ConstraintFrame::earth, {false, false, true},
                                     ConstraintFrame::body, {false, false, false});
        RigidBodyDynamics dynamics(p, heave, Vec3(0, 0, -g));
        dynamics.addRestraint(std::make_shared<LinearSpringRestraint>(
            LinearSpringSettings{.anchor = {0, 0, 3}, .attachment = {0, 0, attachmentHeight},
                                 .stiffness = stiffness, .damping = damping,
                                 .restLength = restLength}));
        RigidBodyState s;
        s.position.z() = equilibrium() + displacement;
        return {std::move(dynamics), s, integrator};
    }
};

// Mean period from the first and last upward zero crossings of z - z_eq, located by
// linear interpolation (at a crossing the sinusoid has an inflection, so the error is
// O((omega dt)^3) / omega per crossing, ~1e-7 of a period here).
Scalar measuredPeriod(RigidBody& body, Scalar zEq, Scalar dt, int steps)
{
    std::vector<Scalar> crossings;
    Scalar previous = body.state().position.z() - zEq;
    for (int n = 1; n <= steps; ++n) {
        body.update({}, dt);
        body.commit();
        const Scalar current = body.state().position.z() - zEq;
        if (previous < 0 && current >= 0) {
            crossings.push_back((n - 1 + previous / (previous - current)) * dt);
        }
        previous = current;
    }
    return (crossings.back() - crossings.front()) / Scalar(crossings.size() - 1);
}

TEST(LinearSpringRestraint, OscillationPeriodIsTwoPiSqrtMOverK)
{
    const HangingBody hanging;
    const Scalar w = hanging.naturalFrequency();
    const Scalar period = 2 * pi / w;  // 2 pi sqrt(m/k) = 1.2566 s
    const Scalar dt = period / 100;
    // The discrete period of each scheme on a linear oscillator: Crank-Nicolson turns
    // by 2 atan(w dt / 2) per step, Stoermer-Verlet by 2 asin(w dt / 2); both are
    // 2 pi sqrt(m/k) to O((w dt)^2): +(w dt)^2 / 12 and -(w dt)^2 / 24 (3.3e-4, 1.6e-4).
    const Scalar h = w * dt;
    for (const auto& [name, discrete] :
         {std::pair<std::string, Scalar>{"crankNicolson", pi * dt / std::atan(h / 2)},
          std::pair<std::string, Scalar>{"symplectic", pi * dt / std::asin(h / 2)}}) {
        RigidBody body = hanging.make(name, 0, 0.05);
        const Scalar measured = measuredPeriod(body, hanging.equilibrium(), dt, 1000);
        EXPECT_NEAR(measured, discrete, 1e-6 * period) << name;
        EXPECT_NEAR(measured, period, h * h / 12 * period * (1 + 1e-3)) << name;
    }
}

TEST(LinearSpringRestraint, DampedOscillationConvergesAtSecondOrder)
{
    // Underdamped, zeta = c / (2 sqrt(k m)) = 0.1: z - z_eq = A e^(-zeta w t)
    // [cos(w_d t) + zeta / sqrt(1 - zeta^2) sin(w_d t)], w_d = w sqrt(1 - zeta^2).
    const HangingBody hanging;
    const Scalar w = hanging.naturalFrequency();
    const Scalar zeta = 0.1;
    const Scalar damping = 2 * zeta * std::sqrt(hanging.stiffness * hanging.mass);
    const Scalar amplitude = 0.05, t = 3.0;
    const Scalar wd = w * std::sqrt(1 - zeta * zeta);
    const Scalar exact = amplitude * std::exp(-zeta * w * t) *
                         (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
    for (const std::string name : {"crankNicolson", "symplectic"}) {
        Scalar errors[2];
        for (int level = 0; level < 2; ++level) {
            const int steps = 300 << level;
            RigidBody body = hanging.make(name, damping, amplitude);
            for (int n = 0; n < steps; ++n) {
                body.update({}, t / steps);
                body.commit();
            }
            errors[level] = std::abs(body.state().position.z() - hanging.equilibrium() - exact);
        }
        // Second order: halving dt quarters the error (3.9-4.1 observed).
        EXPECT_NEAR(errors[0] / errors[1], 4.0, 0.3) << name;
        EXPECT_LT(errors[1], 1e-3 * amplitude) << name;
    }
}

TEST(AngularDamperRestraint, SpinDecaysExponentially)
{
    // Isotropic body (no gyroscopic term) spinning at 2 rad/s about an oblique axis:
    // I w_dot = -c w, w(t) = w0 exp(-c t / I). Both schemes give per step exactly
    // w_{n+1} = w_n (1 - h/2) / (1 + h/2), h = c dt / I, which equals exp(-h) up to
    // h^3 / 12 per step.
    const Scalar inertia = 0.5, c = 0.2, dt = 0.05;
    const int steps = 200;
    const RigidBodyProperties p(3.0, Vec3::Zero(), Vec3::Zero(),
                                Vec3::Constant(inertia).asDiagonal(), Ref::centreOfGravity);
    for (const std::string name : {"crankNicolson", "symplectic"}) {
        RigidBodyDynamics dynamics(p, MotionConstraint::allFree(), Vec3::Zero());
        dynamics.addRestraint(std::make_shared<AngularDamperRestraint>(c));
        RigidBodyState s;
        s.orientation = UnitQuaternion::fromAxisAngle(Vec3(1, 1, 0), 0.4);
        const Vec3 w0 = 2.0 * Vec3(1, -2, 2).normalized();
        s.angularVelocity = w0;
        RigidBody body(std::move(dynamics), s, name);
        for (int n = 0; n < steps; ++n) {
            body.update({}, dt);
            body.commit();
        }
        const Scalar h = c * dt / inertia;
        const Vec3 discrete = w0 * std::pow((1 - h / 2) / (1 + h / 2), steps);
        const Vec3 exact = w0 * std::exp(-c * steps * dt / inertia);
        // Fixed-point tolerance 1e-13 per step, accumulated over 200 steps.
        EXPECT_LT((body.state().angularVelocity - discrete).norm(), 1e-11 * w0.norm()) << name;
        EXPECT_LT((body.state().angularVelocity - exact).norm(),
                  steps * h * h * h / 12 * exact.norm() * (1 + 1e-2))
            << name;
    }
}

TEST(LinearDamperRestraint, DriftDecaysExponentially)
{
    // A free body drifting at 1.5 m/s along an oblique direction: m x_ddot = -c x_dot,
    // u(t) = u0 exp(-c t / m); per step both schemes give u_{n+1} = u_n (1 - h/2)/(1 + h/2),
    // h = c dt / m (the trapezoidal rule of a linear equation).
    const Scalar mass = 3.0, c = 0.6, dt = 0.05;
    const int steps = 100;
    const RigidBodyProperties p(mass, Vec3::Zero(), Vec3::Zero(),
                                Vec3::Constant(0.5).asDiagonal(), Ref::centreOfGravity);
    EXPECT_THROW(LinearDamperRestraint(-1.0), std::invalid_argument);
    for (const std::string name : {"crankNicolson", "symplectic"}) {
        RigidBodyDynamics dynamics(p, MotionConstraint::allFree(), Vec3::Zero());
        dynamics.addRestraint(std::make_shared<LinearDamperRestraint>(c));
        RigidBodyState s;
        const Vec3 u0 = 1.5 * Vec3(2, -1, 2).normalized();
        s.linearVelocity = u0;
        RigidBody body(std::move(dynamics), s, name);
        for (int n = 0; n < steps; ++n) {
            body.update({}, dt);
            body.commit();
        }
        const Scalar h = c * dt / mass;
        const Vec3 discrete = u0 * std::pow((1 - h / 2) / (1 + h / 2), steps);
        // Fixed-point tolerance 1e-13 per step, accumulated over the steps.
        EXPECT_LT((body.state().earthVelocity() - discrete).norm(), 1e-11 * u0.norm()) << name;
        EXPECT_NEAR(body.state().earthVelocity().norm(), u0.norm() * std::exp(-c * steps * dt / mass),
                    steps * h * h * h / 12 * u0.norm() * 1.01)
            << name;
    }
}

}  // namespace
}  // namespace keelson
