#include "solver/rigidBody/EulerAngles.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace keelson {

EulerAngles eulerAnglesFromQuaternion(const UnitQuaternion& q)
{
    const Tensor3 r = q.rotationMatrix();
    EulerAngles a;
    // From the third row and first column of (6). atan2 of the cosine built from two
    // entries keeps full precision near +-90 deg, where asin(-R31) would lose half of
    // the digits.
    a.roll = std::atan2(r(2, 1), r(2, 2));
    a.pitch = std::atan2(-r(2, 0), std::hypot(r(2, 1), r(2, 2)));
    a.yaw = std::atan2(r(1, 0), r(0, 0));
    return a;
}

UnitQuaternion quaternionFromEulerAngles(const EulerAngles& a)
{
    return UnitQuaternion::fromAxisAngle(Vec3::UnitZ(), a.yaw) *
           UnitQuaternion::fromAxisAngle(Vec3::UnitY(), a.pitch) *
           UnitQuaternion::fromAxisAngle(Vec3::UnitX(), a.roll);
}

Tensor3 rotationMatrixFromEulerAngles(const EulerAngles& a)
{
    const Scalar cf = std::cos(a.roll), sf = std::sin(a.roll);
    const Scalar ct = std::cos(a.pitch), st = std::sin(a.pitch);
    const Scalar cp = std::cos(a.yaw), sp = std::sin(a.yaw);
    Tensor3 r;
    r << cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf,  //
        sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf,   //
        -st, ct * sf, ct * cf;
    return r;
}

Vec3 eulerAngleRates(const EulerAngles& a, const Vec3& w)
{
    const Scalar ct = std::cos(a.pitch);
    if (!(std::abs(ct) >= 1e-12)) {
        std::ostringstream s;
        s << "eulerAngleRates: eq. (7) is singular at pitch = " << a.pitch
          << " rad (|cos theta| = " << std::abs(ct) << " < 1e-12, gimbal lock)";
        throw std::domain_error(s.str());
    }
    const Scalar cf = std::cos(a.roll), sf = std::sin(a.roll);
    const Scalar tt = std::sin(a.pitch) / ct;
    return {w.x() + sf * tt * w.y() + cf * tt * w.z(),  //
            cf * w.y() - sf * w.z(),                   //
            (sf * w.y() + cf * w.z()) / ct};
}

}  // namespace keelson
