#pragma once
// The pose of a rigid body relative to the reference (undisplaced) geometry of the mesh,
// as the mesh motion takes it:
//
//   x = R (x_ref - c_ref) + c
//
// R the rotation matrix (earth = R body, eq. 9 of the reference study), c_ref the centre
// of rotation in the reference geometry and c where that centre is now. RigidBody's pose
// (RigidBody.h: x = R x_ref + translation) is this with c_ref = centreOfRotation() and
// c = state().position; bodyPoseOf() makes the conversion.
//
// The displacement is evaluated as d = (R y - y) + (c - c_ref), y = x_ref - c_ref, so that
// the start pose (R = I, c = c_ref) gives d = 0 exactly and a pure translation the same
// d at every point, bit for bit.

#include "solver/core/Types.h"

namespace keelson {

class RigidBody;

struct BodyPose {
    Tensor3 rotation = Tensor3::Identity();
    Vec3 referenceCentre = Vec3::Zero();  // c_ref [m]
    Vec3 centre = Vec3::Zero();           // c [m]

    // Displacement of the body point whose reference position is `referencePoint`.
    Vec3 displacement(const Vec3& referencePoint) const;
    // Throws std::invalid_argument if a component is not finite or R is not a proper
    // rotation (|R^T R - I| or |det R - 1| above 1e-9).
    void validate() const;
};

BodyPose bodyPoseOf(const RigidBody& body);

// A fraction s in [0, 1] of a pose: rotation by s times the rotation angle about the same
// axis and the same centre (the slerp of the attitude quaternion from the identity),
// translation by s (c - c_ref). s = 0 is no motion, s = 1 the pose itself; blending the
// transform rather than the point positions keeps a rotated region rigid and undistorted.
class BodyPoseBlend {
public:
    explicit BodyPoseBlend(const BodyPose& pose);
    Vec3 displacement(const Vec3& referencePoint, Scalar fraction) const;

private:
    BodyPose pose_;
    Vec3 axis_ = Vec3::UnitX();
    Scalar angle_ = 0;  // [rad], in [0, pi]
};

}  // namespace keelson
