#pragma once
// A linear damper on the velocity of the centre of rotation O: F = -c x1_dot (earth axes),
// no moment about O. c >= 0 [N s/m]. Damps the drift of a free translation (e.g. surge of
// a towed hull settling to its trim); for a body of mass m free along one axis it gives
// u(t) = u0 exp(-c t / m).
#include "solver/rigidBody/RigidBodyRestraint.h"

namespace keelson {

class LinearDamperRestraint final : public RigidBodyRestraint {
public:
    // Throws std::invalid_argument unless the coefficient is finite and >= 0.
    explicit LinearDamperRestraint(Scalar coefficient);
    std::string type() const override { return "linearDamper"; }
    RigidBodyLoad load(const RigidBodyState& state) const override;
    Scalar coefficient() const { return coefficient_; }

private:
    Scalar coefficient_;
};

}  // namespace keelson
