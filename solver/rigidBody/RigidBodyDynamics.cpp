#include "solver/rigidBody/RigidBodyDynamics.h"

#include <stdexcept>
#include <utility>

namespace keelson {

RigidBodyDynamics::RigidBodyDynamics(
    RigidBodyProperties properties, MotionConstraint constraint, const Vec3& gravity,
    std::vector<std::shared_ptr<const RigidBodyRestraint>> restraints)
    : properties_(std::move(properties)), constraint_(constraint), gravity_(gravity)
{
    if (!gravity.allFinite()) {
        throw std::invalid_argument("RigidBodyDynamics: the gravity vector must be finite");
    }
    for (auto& restraint : restraints) addRestraint(std::move(restraint));
}

void RigidBodyDynamics::addRestraint(std::shared_ptr<const RigidBodyRestraint> restraint)
{
    if (!restraint) throw std::invalid_argument("RigidBodyDynamics: null restraint");
    restraints_.push_back(std::move(restraint));
}

RigidBodyLoad RigidBodyDynamics::gravityLoad(const RigidBodyState& state) const
{
    const Vec3 weight = properties_.mass() * gravity_;
    return {weight, state.toEarth(properties_.centreOfGravityOffset()).cross(weight)};
}

RigidBodyLoad RigidBodyDynamics::restraintLoad(const RigidBodyState& state) const
{
    RigidBodyLoad sum;
    for (const auto& restraint : restraints_) sum += restraint->load(state);
    return sum;
}

RigidBodyLoad RigidBodyDynamics::ownLoad(const RigidBodyState& state) const
{
    return gravityLoad(state) + restraintLoad(state);
}

BodyAcceleration RigidBodyDynamics::acceleration(const RigidBodyState& state,
                                                 const RigidBodyLoad& externalLoad) const
{
    return solveEquationsOfMotion(properties_, state, externalLoad + ownLoad(state),
                                  constraint_);
}

}  // namespace keelson
