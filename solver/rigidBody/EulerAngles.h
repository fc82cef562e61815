#pragma once
// Euler angles (roll phi, pitch theta, yaw psi) in the zyx convention of the reference
// study eq. (6): R = Rz(psi) Ry(theta) Rx(phi), so that
//
//   R = [ cpsi cth   cpsi sth sphi - spsi cphi   cpsi sth cphi + spsi sphi ]
//       [ spsi cth   spsi sth sphi + cpsi cphi   spsi sth cphi - cpsi sphi ]        (6)
//       [ -sth       cth sphi                    cth cphi                  ]
//
// and their kinematics with the body-axes angular velocity (p, q, r), eq. (7):
//
//   phi_dot   = p + sphi tth q + cphi tth r
//   theta_dot = cphi q - sphi r                                                      (7)
//   psi_dot   = (sphi q + cphi r) / cth
//
// Eq. (7) is singular at theta = +-90 deg (gimbal lock), which is why Keelson integrates
// the attitude as a unit quaternion (UnitQuaternion.h). Euler angles are derived from the
// quaternion for output only; eulerAngleRates exists to compare with the quaternion
// kinematics (tests) and for users who specify rates in Euler angles.

#include "solver/core/Types.h"
#include "solver/rigidBody/UnitQuaternion.h"

namespace keelson {

struct EulerAngles {
    Scalar roll = 0;   // phi [rad], in (-pi, pi]
    Scalar pitch = 0;  // theta [rad], in [-pi/2, pi/2]
    Scalar yaw = 0;    // psi [rad], in (-pi, pi]
};

// The angles of the attitude q, on the principal branch above. At theta = +-90 deg only
// yaw - roll (or yaw + roll) is defined; how it is split there depends on round-off.
EulerAngles eulerAnglesFromQuaternion(const UnitQuaternion& q);

// The quaternion of R = Rz(psi) Ry(theta) Rx(phi), i.e. qz(psi) (x) qy(theta) (x) qx(phi).
UnitQuaternion quaternionFromEulerAngles(const EulerAngles& angles);

// The matrix of eq. (6).
Tensor3 rotationMatrixFromEulerAngles(const EulerAngles& angles);

// (phi_dot, theta_dot, psi_dot) of eq. (7). Throws std::domain_error when |cos theta| is
// below 1e-12, where the transformation does not exist (gimbal lock).
Vec3 eulerAngleRates(const EulerAngles& angles, const Vec3& omegaBody);

}  // namespace keelson
