#pragma once
// A linear angular damper: the moment M = -c omega opposing the body's angular velocity
// (earth axes, M_e = -c R v2), no force. c >= 0 [N m s/rad]. Used to damp roll or yaw
// drift in quasi-steady runs; for a body of inertia I rotating about a principal axis it
// gives omega(t) = omega0 exp(-c t / I).

#include "solver/rigidBody/RigidBodyRestraint.h"

namespace keelson {

class AngularDamperRestraint final : public RigidBodyRestraint {
public:
    // Throws std::invalid_argument unless the coefficient is finite and >= 0.
    explicit AngularDamperRestraint(Scalar coefficient);

    std::string type() const override { return "angularDamper"; }
    RigidBodyLoad load(const RigidBodyState& state) const override;
    Scalar coefficient() const { return coefficient_; }

private:
    Scalar coefficient_;
};

}  // namespace keelson
