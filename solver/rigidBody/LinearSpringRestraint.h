#pragma once
// A linear spring and dashpot between a point fixed in the earth (the anchor) and a point
// fixed in the body (the attachment, body axes relative to the centre of rotation O).
// With d = attachment - anchor (earth axes), L = |d|, e = d / L and the velocity of the
// attachment point V_a = R (v1 + v2 x r_a):
//
//   F = -[k (L - L0) + c (V_a . e)] e,     M_O = (R r_a) x F
//
// so the spring acts along its line (a tension member when L > L0) and the dashpot
// damps the rate of change of its length. Where L = 0 the line has no direction; the
// spring force -k (L - L0) e is then taken as -k d = 0 when L0 = 0, and the damping term
// is dropped; L0 > 0 with L = 0 is an error (the direction of the push is undefined).
//
// Example: a body hanging on a vertical spring of stiffness 50 N/m from (0, 0, 2):
//   LinearSpringRestraint spring({.anchor = {0, 0, 2}, .attachment = {0, 0, 0.1},
//                                 .stiffness = 50, .damping = 0, .restLength = 1});

#include "solver/rigidBody/RigidBodyRestraint.h"

namespace keelson {

struct LinearSpringSettings {
    Vec3 anchor = Vec3::Zero();      // earth axes [m]
    Vec3 attachment = Vec3::Zero();  // body axes, relative to O [m]
    Scalar stiffness = 0;            // k >= 0 [N/m]
    Scalar damping = 0;              // c >= 0 [N s/m]
    Scalar restLength = 0;           // L0 >= 0 [m]
};

class LinearSpringRestraint final : public RigidBodyRestraint {
public:
    // Throws std::invalid_argument if a number is not finite or k, c or L0 is negative.
    explicit LinearSpringRestraint(const LinearSpringSettings& settings);

    std::string type() const override { return "linearSpring"; }
    RigidBodyLoad load(const RigidBodyState& state) const override;
    const LinearSpringSettings& settings() const { return settings_; }

private:
    LinearSpringSettings settings_;
};

}  // namespace keelson
