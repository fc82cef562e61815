#pragma once
// The body's own dynamics as the integrators see it: mass properties, the constraint,
// gravity and the restraints. Given a trial state and the external (fluid) load it
// returns nu_dot from the equations of motion (13); gravity and restraints are evaluated
// at that trial state, so they are treated as consistently as the integrator allows.
//
// Gravity acts at the centre of gravity: F_e = m g, M_e = (R r_g) x m g about O.

#include <memory>
#include <vector>

#include "solver/rigidBody/EquationsOfMotion.h"
#include "solver/rigidBody/MotionConstraint.h"
#include "solver/rigidBody/RigidBodyProperties.h"
#include "solver/rigidBody/RigidBodyRestraint.h"

namespace keelson {

class RigidBodyDynamics {
public:
    // Throws std::invalid_argument if gravity is not finite or a restraint is null.
    RigidBodyDynamics(RigidBodyProperties properties, MotionConstraint constraint,
                      const Vec3& gravity,
                      std::vector<std::shared_ptr<const RigidBodyRestraint>> restraints = {});

    const RigidBodyProperties& properties() const { return properties_; }
    const MotionConstraint& constraint() const { return constraint_; }
    const Vec3& gravity() const { return gravity_; }
    const std::vector<std::shared_ptr<const RigidBodyRestraint>>& restraints() const
    {
        return restraints_;
    }
    void addRestraint(std::shared_ptr<const RigidBodyRestraint> restraint);

    // Gravity plus restraints, earth axes, about O.
    RigidBodyLoad ownLoad(const RigidBodyState& state) const;
    RigidBodyLoad gravityLoad(const RigidBodyState& state) const;
    RigidBodyLoad restraintLoad(const RigidBodyState& state) const;

    // nu_dot under external + own load, with the constraint.
    BodyAcceleration acceleration(const RigidBodyState& state,
                                  const RigidBodyLoad& externalLoad) const;

private:
    RigidBodyProperties properties_;
    MotionConstraint constraint_;
    Vec3 gravity_;
    std::vector<std::shared_ptr<const RigidBodyRestraint>> restraints_;
};

}  // namespace keelson
