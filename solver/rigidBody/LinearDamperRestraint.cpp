#include "solver/rigidBody/LinearDamperRestraint.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace keelson {

LinearDamperRestraint::LinearDamperRestraint(Scalar coefficient) : coefficient_(coefficient)
{
    if (!std::isfinite(coefficient) || coefficient < 0) {
        throw std::invalid_argument("LinearDamperRestraint: the damping coefficient must be "
                                    "finite and >= 0, got " +
                                    std::to_string(coefficient) + " N s/m");
    }
}

RigidBodyLoad LinearDamperRestraint::load(const RigidBodyState& state) const
{
    return {-coefficient_ * state.earthVelocity(), Vec3::Zero()};
}

}  // namespace keelson
