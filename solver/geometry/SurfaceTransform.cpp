#include "solver/geometry/SurfaceTransform.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>

namespace keelson {

Vec3 SurfaceTransform::apply(const Vec3& p) const
{
    return rotation * scale.cwiseProduct(p) + translation;
}

Tensor3 SurfaceTransform::linearPart() const
{
    return rotation * scale.asDiagonal();
}

bool SurfaceTransform::mirrors() const
{
    return scale.prod() < 0.0;
}

void SurfaceTransform::validate() const
{
    for (int i = 0; i < 3; ++i) {
        if (!std::isfinite(scale[i]) || scale[i] == 0.0) {
            std::ostringstream message;
            message << "surface transform: scale factor " << i << " is " << scale[i]
                    << "; every factor must be finite and non-zero";
            throw std::invalid_argument(message.str());
        }
        if (!std::isfinite(translation[i])) {
            throw std::invalid_argument("surface transform: the translation is not finite");
        }
    }
    if (!rotation.allFinite()) {
        throw std::invalid_argument("surface transform: the rotation is not finite");
    }
    const Scalar orthogonality = (rotation.transpose() * rotation - Tensor3::Identity()).norm();
    const Scalar determinant = rotation.determinant();
    if (orthogonality > 1e-9 || std::abs(determinant - 1.0) > 1e-9) {
        std::ostringstream message;
        message << "surface transform: the rotation is not a proper rotation (|R^T R - I| = "
                << orthogonality << ", det R = " << determinant
                << "); put mirroring into a negative scale factor instead";
        throw std::invalid_argument(message.str());
    }
}

Tensor3 rotationFromAngles(Scalar angleX, Scalar angleY, Scalar angleZ)
{
    const Eigen::AngleAxisd rx(angleX, Vec3::UnitX());
    const Eigen::AngleAxisd ry(angleY, Vec3::UnitY());
    const Eigen::AngleAxisd rz(angleZ, Vec3::UnitZ());
    return (rz * ry * rx).toRotationMatrix();
}

Tensor3 rotationFromDegrees(const Vec3& degrees)
{
    const Vec3 radians = degrees * (std::numbers::pi / 180.0);
    return rotationFromAngles(radians.x(), radians.y(), radians.z());
}

}  // namespace keelson
