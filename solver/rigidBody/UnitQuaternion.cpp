#include "solver/rigidBody/UnitQuaternion.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace keelson {

UnitQuaternion UnitQuaternion::fromComponents(Scalar eta, Scalar eps1, Scalar eps2, Scalar eps3)
{
    const Scalar norm = std::sqrt(eta * eta + eps1 * eps1 + eps2 * eps2 + eps3 * eps3);
    if (!std::isfinite(norm) || !(norm > 0)) {
        std::ostringstream s;
        s << "UnitQuaternion: the components (" << eta << ", " << eps1 << ", " << eps2 << ", "
          << eps3 << ") cannot be normalised (zero or not finite)";
        throw std::invalid_argument(s.str());
    }
    return {eta / norm, Vec3(eps1, eps2, eps3) / norm};
}

UnitQuaternion UnitQuaternion::fromRotationVector(const Vec3& phi)
{
    const Scalar angle = phi.norm();
    if (!std::isfinite(angle)) {
        throw std::invalid_argument("UnitQuaternion::fromRotationVector: rotation vector is "
                                    "not finite");
    }
    // sin(angle/2)/angle by its Taylor series below 1e-4 rad, where the truncation
    // (angle^4/3840 relative) is below round-off and the quotient would lose digits.
    const Scalar halfSinc =
        angle < 1e-4 ? 0.5 - angle * angle / 48.0 : std::sin(0.5 * angle) / angle;
    return {std::cos(0.5 * angle), halfSinc * phi};
}

UnitQuaternion UnitQuaternion::fromAxisAngle(const Vec3& axis, Scalar angle)
{
    const Scalar length = axis.norm();
    if (!std::isfinite(length) || !(length > 0) || !std::isfinite(angle)) {
        throw std::invalid_argument("UnitQuaternion::fromAxisAngle: the axis must be a finite "
                                    "nonzero vector and the angle finite");
    }
    return {std::cos(0.5 * angle), std::sin(0.5 * angle) / length * axis};
}

UnitQuaternion UnitQuaternion::conjugate() const { return {eta_, -eps_}; }

UnitQuaternion UnitQuaternion::normalised() const
{
    return fromComponents(eta_, eps_.x(), eps_.y(), eps_.z());
}

Vec3 UnitQuaternion::toRotationVector() const
{
    // Take the representative with eta >= 0 so the angle is in [0, pi].
    const Scalar sign = eta_ < 0 ? -1.0 : 1.0;
    const Scalar sinHalf = eps_.norm();
    const Scalar angle = 2.0 * std::atan2(sinHalf, sign * eta_);
    if (sinHalf < 1e-8) {
        // angle/sin(angle/2) = 2 (1 + angle^2/24 + ...); the second term is < 1e-16 here.
        return 2.0 * sign * eps_;
    }
    return sign * angle / sinHalf * eps_;
}

Tensor3 UnitQuaternion::rotationMatrix() const
{
    const Scalar e1 = eps_.x();
    const Scalar e2 = eps_.y();
    const Scalar e3 = eps_.z();
    const Scalar n = eta_;
    Tensor3 r;
    r << 1 - 2 * (e2 * e2 + e3 * e3), 2 * (e1 * e2 - e3 * n), 2 * (e1 * e3 + e2 * n),
        2 * (e1 * e2 + e3 * n), 1 - 2 * (e1 * e1 + e3 * e3), 2 * (e2 * e3 - e1 * n),
        2 * (e1 * e3 - e2 * n), 2 * (e2 * e3 + e1 * n), 1 - 2 * (e1 * e1 + e2 * e2);
    return r;
}

Vec3 UnitQuaternion::rotate(const Vec3& v) const
{
    // v + 2 eta (eps x v) + 2 eps x (eps x v), equal to R(q) v for |q| = 1.
    const Vec3 t = 2.0 * eps_.cross(v);
    return v + eta_ * t + eps_.cross(t);
}

Vec3 UnitQuaternion::inverseRotate(const Vec3& v) const { return conjugate().rotate(v); }

Eigen::Vector4d UnitQuaternion::rate(const Vec3& w) const
{
    const Vec3 epsDot = 0.5 * (eta_ * w + eps_.cross(w));
    return {-0.5 * eps_.dot(w), epsDot.x(), epsDot.y(), epsDot.z()};
}

UnitQuaternion operator*(const UnitQuaternion& a, const UnitQuaternion& b)
{
    return {a.eta_ * b.eta_ - a.eps_.dot(b.eps_),
            a.eta_ * b.eps_ + b.eta_ * a.eps_ + a.eps_.cross(b.eps_)};
}

}  // namespace keelson
