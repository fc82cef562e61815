#include "solver/rigidBody/RigidBodyIntegrator.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "solver/rigidBody/CrankNicolsonIntegrator.h"
#include "solver/rigidBody/SymplecticIntegrator.h"

namespace keelson {

RigidBodyIntegrator::Velocities RigidBodyIntegrator::velocities(const RigidBodyState& state)
{
    return {state.earthVelocity(), state.angularVelocity};
}

RigidBodyIntegrator::Velocities RigidBodyIntegrator::constrained(
    const MotionConstraint& constraint, const RigidBodyState& pose, const Velocities& v)
{
    RigidBodyState s = pose;
    s.linearVelocity = s.toBody(v.linear);
    s.angularVelocity = v.angular;
    constraint.constrainVelocity(s);
    return velocities(s);
}

RigidBodyState RigidBodyIntegrator::drift(const MotionConstraint& constraint,
                                          const RigidBodyState& start, const Velocities& v,
                                          Scalar time)
{
    RigidBodyState s;
    s.position = start.position + constraint.constrainDisplacement(time * v.linear);
    s.orientation = constraint.rotate(start.orientation, time * v.angular);
    s.linearVelocity = s.toBody(v.linear);
    s.angularVelocity = v.angular;
    constraint.constrainVelocity(s);
    return s;
}

RigidBodyIntegrator::Velocities RigidBodyIntegrator::kick(const Velocities& v,
                                                          const RigidBodyState& at,
                                                          const BodyAcceleration& a,
                                                          Scalar time)
{
    return {v.linear + time * inertialAccelerationOfOrigin(at, a), v.angular + time * a.angular};
}

bool RigidBodyIntegrator::converged(const Velocities& previous, const Velocities& next,
                                    const Velocities& start, Scalar length)
{
    const auto size = [length](const Vec3& linear, const Vec3& angular) {
        return linear.norm() + length * angular.norm();
    };
    const Scalar change = size(next.linear - previous.linear, next.angular - previous.angular);
    const Scalar scale = size(next.linear, next.angular) + size(start.linear, start.angular) +
                         size(next.linear - start.linear, next.angular - start.angular);
    return change <= tolerance * scale;
}

void RigidBodyIntegrator::throwNotConverged(const RigidBodyState& start, Scalar dt) const
{
    std::ostringstream s;
    s << "RigidBody " << name() << " integrator: the end-of-step velocity did not converge in "
      << maxIterations << " fixed-point iterations (dt = " << dt
      << " s, |omega| dt = " << start.angularVelocity.norm() * dt
      << " rad); the time step is too large for the rotation rate or restraint stiffness";
    throw std::runtime_error(s.str());
}

void RigidBodyIntegrator::checkTimeStep(Scalar dt) const
{
    if (!std::isfinite(dt) || !(dt > 0)) {
        std::ostringstream s;
        s << "RigidBody " << name() << " integrator: the time step must be positive and finite, "
          << "got " << dt << " s";
        throw std::invalid_argument(s.str());
    }
}

std::vector<std::string> rigidBodyIntegratorNames() { return {"symplectic", "crankNicolson"}; }

std::unique_ptr<RigidBodyIntegrator> makeRigidBodyIntegrator(const std::string& name)
{
    if (name == "symplectic") return std::make_unique<SymplecticIntegrator>();
    if (name == "crankNicolson") return std::make_unique<CrankNicolsonIntegrator>();
    std::string valid;
    for (const auto& n : rigidBodyIntegratorNames()) valid += (valid.empty() ? "" : ", ") + n;
    throw std::invalid_argument("RigidBody: unknown integrator \"" + name +
                                "\"; valid integrators are: " + valid);
}

}  // namespace keelson
