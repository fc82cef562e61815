#pragma once
// Unit quaternion q = (eta, eps1, eps2, eps3), eta^2 + |eps|^2 = 1 (reference study eq. 8),
// describing the attitude of a rigid body: the rotation that takes body-axes components
// of a vector to earth-axes components, x_earth = R(q) x_body.
//
//   R(q) = (eta^2 - eps.eps) 1 + 2 eps eps^T + 2 eta S(eps)                          (9)
//
// with S(a) b = a x b; written out this is the matrix printed in eq. (9). The attitude
// kinematics with the body-axes angular velocity omega = (p, q, r) is eq. (10):
//
//   d/dt (eta, eps) = 1/2 [ -eps^T ; eta 1 + S(eps) ] omega = 1/2 q (x) (0, omega)    (10)
//
// where (x) is the quaternion product. Unlike Euler angles (eqs. 6-7) this has no
// singular attitude. Composition: q_a (x) q_b first rotates by q_b, then by q_a, so a
// body-axes rotation increment phi is applied on the right, q_new = q (x) exp(phi).
//
// The quaternion is renormalised by the integrators after every step (fromComponents
// and normalised() do it); q and -q describe the same attitude and are not identified,
// so that a quaternion history stays continuous.

#include <Eigen/Geometry>

#include "solver/core/Types.h"

namespace keelson {

class UnitQuaternion {
public:
    // The identity (body axes coincide with earth axes).
    UnitQuaternion() = default;

    // Normalises (eta, eps); throws std::invalid_argument if a component is not finite or
    // the norm is zero.
    static UnitQuaternion fromComponents(Scalar eta, Scalar eps1, Scalar eps2, Scalar eps3);

    // exp of a rotation vector: rotation by the angle |phi| [rad] about phi / |phi|,
    // (cos(|phi|/2), sin(|phi|/2) phi/|phi|). Exact for any angle; phi = 0 is the identity.
    static UnitQuaternion fromRotationVector(const Vec3& phi);
    // Rotation by `angle` [rad] about `axis` (any nonzero length).
    static UnitQuaternion fromAxisAngle(const Vec3& axis, Scalar angle);

    Scalar eta() const { return eta_; }
    const Vec3& epsilon() const { return eps_; }
    Scalar eps1() const { return eps_.x(); }
    Scalar eps2() const { return eps_.y(); }
    Scalar eps3() const { return eps_.z(); }
    // eta^2 + |eps|^2 (1 to round-off for a normalised quaternion).
    Scalar squaredNorm() const { return eta_ * eta_ + eps_.squaredNorm(); }

    UnitQuaternion conjugate() const;
    // The same attitude divided by its norm (guards against round-off drift).
    UnitQuaternion normalised() const;
    // Rotation vector phi with exp(phi) = q, |phi| <= pi (the shorter of q and -q).
    Vec3 toRotationVector() const;

    // R(q) of eq. (9): earth components = R * body components.
    Tensor3 rotationMatrix() const;
    Vec3 rotate(const Vec3& bodyVector) const;         // R v
    Vec3 inverseRotate(const Vec3& earthVector) const;  // R^T v

    // dq/dt of eq. (10) for the body-axes angular velocity omega, as (eta_dot, eps_dot).
    Eigen::Vector4d rate(const Vec3& omegaBody) const;

    friend UnitQuaternion operator*(const UnitQuaternion& a, const UnitQuaternion& b);

private:
    UnitQuaternion(Scalar eta, const Vec3& eps) : eta_(eta), eps_(eps) {}

    Scalar eta_ = 1;
    Vec3 eps_ = Vec3::Zero();
};

}  // namespace keelson
