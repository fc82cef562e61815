#include "solver/meshMotion/BodyPose.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "solver/rigidBody/RigidBody.h"

namespace keelson {

Vec3 BodyPose::displacement(const Vec3& referencePoint) const
{
    const Vec3 y = referencePoint - referenceCentre;
    return (rotation * y - y) + (centre - referenceCentre);
}

void BodyPose::validate() const
{
    if (!rotation.allFinite() || !referenceCentre.allFinite() || !centre.allFinite()) {
        throw std::invalid_argument(
            "body pose: a component of the rotation or a centre is not "
            "finite");
    }
    const Scalar orthogonality = (rotation.transpose() * rotation - Tensor3::Identity()).norm();
    const Scalar determinant = rotation.determinant();
    if (orthogonality > 1e-9 || std::abs(determinant - 1) > 1e-9) {
        std::ostringstream message;
        message << "body pose: the rotation matrix is not a proper rotation (|R^T R - I| = "
                << orthogonality << ", det R = " << determinant << ")";
        throw std::invalid_argument(message.str());
    }
}

BodyPose bodyPoseOf(const RigidBody& body)
{
    return {body.rotation(), body.properties().centreOfRotation(), body.state().position};
}

BodyPoseBlend::BodyPoseBlend(const BodyPose& pose) : pose_(pose)
{
    const Eigen::AngleAxisd angleAxis(pose.rotation);
    angle_ = angleAxis.angle();
    axis_ = angleAxis.axis();
}

Vec3 BodyPoseBlend::displacement(const Vec3& referencePoint, Scalar fraction) const
{
    if (fraction == 1) return pose_.displacement(referencePoint);
    if (fraction == 0) return Vec3::Zero();
    const Tensor3 partialRotation = Eigen::AngleAxisd(fraction * angle_, axis_).toRotationMatrix();
    const Vec3 y = referencePoint - pose_.referenceCentre;
    return (partialRotation * y - y) + fraction * (pose_.centre - pose_.referenceCentre);
}

}  // namespace keelson
