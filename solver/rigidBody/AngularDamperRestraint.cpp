#include "solver/rigidBody/AngularDamperRestraint.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace keelson {

AngularDamperRestraint::AngularDamperRestraint(Scalar coefficient) : coefficient_(coefficient)
{
    if (!std::isfinite(coefficient) || coefficient < 0) {
        throw std::invalid_argument("AngularDamperRestraint: the damping coefficient must be "
                                    "finite and >= 0, got " +
                                    std::to_string(coefficient) + " N m s/rad");
    }
}

RigidBodyLoad AngularDamperRestraint::load(const RigidBodyState& state) const
{
    return {Vec3::Zero(), -coefficient_ * state.earthAngularVelocity()};
}

}  // namespace keelson
