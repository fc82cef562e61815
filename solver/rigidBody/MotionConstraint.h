#pragma once
// Which of the six degrees of freedom of a rigid body are free. Translations are free
// along chosen axes of one frame (earth or body), rotations about chosen axes of one
// frame; e.g. a ship in a towing tank is free to heave along the earth z axis and to
// pitch about its body y axis, and held in the other four:
//
//   MotionConstraint shipSinkageTrim(ConstraintFrame::earth, {false, false, true},
//                                    ConstraintFrame::body, {false, true, false});
//
// The constraints are ideal (the reactions do no work on the free motions). With the
// body-axes generalised velocity nu = (v1, v2) restricted to nu = B xi, where the columns
// of B are the free directions in body axes (an earth axis e enters as R^T e), the
// equations of motion M nu_dot = tau - n(nu) (eq. 13) reduce to
//
//   (B^T M B) xi_dot = B^T (tau - n(nu) - M c),   nu_dot = B xi_dot + c,
//
// with c = d(B)/dt xi: c = (-v2 x v1, 0) when translations are earth-fixed (since
// d(R^T e)/dt = -v2 x R^T e) and 0 otherwise (rotations about earth axes give
// -v2 x v2 = 0). See EquationsOfMotion.h.
//
// Positions: an earth-fixed translation constraint holds the constrained components of
// x1, and an attitude increment is projected onto the free rotation axes of its frame,
// so a body free only in pitch about body y keeps eps1 = eps3 = 0 exactly. Body-axes
// translation constraints restrict the velocity only (they are not integrable).

#include <array>
#include <string>

#include <Eigen/Core>

#include "solver/core/Types.h"
#include "solver/rigidBody/RigidBodyProperties.h"
#include "solver/rigidBody/RigidBodyState.h"
#include "solver/rigidBody/UnitQuaternion.h"

namespace keelson {

enum class ConstraintFrame { earth, body };

// 6 x k matrix of free directions (at most 6 columns, no heap allocation).
using FreeDirections = Eigen::Matrix<Scalar, 6, Eigen::Dynamic, Eigen::ColMajor, 6, 6>;

class MotionConstraint {
public:
    // All six degrees of freedom free.
    MotionConstraint() = default;
    MotionConstraint(ConstraintFrame translationFrame, std::array<bool, 3> freeTranslation,
                     ConstraintFrame rotationFrame, std::array<bool, 3> freeRotation);

    // Shorthands for the common cases.
    static MotionConstraint allFree() { return {}; }
    static MotionConstraint fixed();

    ConstraintFrame translationFrame() const { return translationFrame_; }
    ConstraintFrame rotationFrame() const { return rotationFrame_; }
    const std::array<bool, 3>& freeTranslation() const { return freeTranslation_; }
    const std::array<bool, 3>& freeRotation() const { return freeRotation_; }
    int freeCount() const;
    bool allDegreesFree() const { return freeCount() == 6; }
    // E.g. "translation free along earth z; rotation free about body y".
    std::string describe() const;

    // B at the attitude of `state` (body axes, columns: free translations, then rotations).
    FreeDirections freeDirections(const UnitQuaternion& attitude) const;
    // c = dB/dt xi for a state whose velocity is admissible.
    Vector6 directionRateTerm(const RigidBodyState& state) const;

    // Removes the constrained components of the velocities (in their frames).
    void constrainVelocity(RigidBodyState& state) const;
    // Earth-axes displacement with the constrained earth-fixed components removed.
    Vec3 constrainDisplacement(const Vec3& displacement) const;
    // Applies the body-axes rotation vector phi to `attitude` (attitude (x) exp(phi)),
    // after projecting it onto the free rotation axes of the rotation frame.
    UnitQuaternion rotate(const UnitQuaternion& attitude, const Vec3& phiBody) const;

private:
    ConstraintFrame translationFrame_ = ConstraintFrame::earth;
    ConstraintFrame rotationFrame_ = ConstraintFrame::body;
    std::array<bool, 3> freeTranslation_{true, true, true};
    std::array<bool, 3> freeRotation_{true, true, true};
};

}  // namespace keelson
