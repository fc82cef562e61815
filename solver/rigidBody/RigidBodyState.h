#pragma once
// The kinematic state of a rigid body (reference study section 2.3):
// - x1 = (x, y, z): earth-fixed position of the centre of rotation O [m];
// - q = (eta, eps1, eps2, eps3): unit quaternion of the attitude, x_earth = R(q) x_body
//   (eq. 9, UnitQuaternion.h);
// - v1 = (u, v, w): velocity of O in body axes [m/s];
// - v2 = (p, q, r): angular velocity in body axes [rad/s].
// Body-axes points are relative to O. The state holds no mass properties and no
// integration history; integrators (RigidBodyIntegrator.h) map one state to the next.

#include "solver/core/Types.h"
#include "solver/rigidBody/EulerAngles.h"
#include "solver/rigidBody/UnitQuaternion.h"

namespace keelson {

struct RigidBodyState {
    Vec3 position = Vec3::Zero();         // x1, earth axes [m]
    UnitQuaternion orientation;           // q
    Vec3 linearVelocity = Vec3::Zero();   // v1 = (u, v, w), body axes [m/s]
    Vec3 angularVelocity = Vec3::Zero();  // v2 = (p, q, r), body axes [rad/s]

    // R(q) of eq. (9).
    Tensor3 rotationMatrix() const { return orientation.rotationMatrix(); }
    // Roll, pitch, yaw for output (eq. 6 convention), radians.
    EulerAngles eulerAngles() const { return eulerAnglesFromQuaternion(orientation); }

    // Vector components: earth = R body, body = R^T earth (eqs. 9, 11-12).
    Vec3 toEarth(const Vec3& bodyVector) const { return orientation.rotate(bodyVector); }
    Vec3 toBody(const Vec3& earthVector) const { return orientation.inverseRotate(earthVector); }
    // Points: earth = x1 + R body, body = R^T (earth - x1).
    Vec3 pointToEarth(const Vec3& bodyPoint) const { return position + toEarth(bodyPoint); }
    Vec3 pointToBody(const Vec3& earthPoint) const { return toBody(earthPoint - position); }

    // x1_dot = R(q) v1 (eq. 9), earth axes.
    Vec3 earthVelocity() const { return toEarth(linearVelocity); }
    // Angular velocity in earth axes, R v2.
    Vec3 earthAngularVelocity() const { return toEarth(angularVelocity); }
    // Earth-axes velocity of the body point at `bodyPoint`: R (v1 + v2 x r).
    Vec3 pointVelocity(const Vec3& bodyPoint) const
    {
        return toEarth(linearVelocity + angularVelocity.cross(bodyPoint));
    }
};

}  // namespace keelson
