#pragma once
// A restraint: a load on the rigid body that depends on its state only (springs,
// dampers, moorings), as opposed to the fluid load handed in by the flow solver. Each
// kind is a small class; RigidBody sums them with gravity into the body's own load,
// which the integrators re-evaluate at every trial state (it is not under-relaxed).

#include <string>

#include "solver/rigidBody/RigidBodyLoad.h"
#include "solver/rigidBody/RigidBodyState.h"

namespace keelson {

class RigidBodyRestraint {
public:
    virtual ~RigidBodyRestraint() = default;

    // Short type name for logs, e.g. "linearSpring".
    virtual std::string type() const = 0;
    // The load on the body: earth axes, moment about the centre of rotation state.position.
    virtual RigidBodyLoad load(const RigidBodyState& state) const = 0;
};

}  // namespace keelson
