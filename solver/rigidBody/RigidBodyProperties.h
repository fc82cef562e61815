#pragma once
// Mass properties of a rigid body, in body axes with the origin at the centre of
// rotation O (the point whose earth-fixed position x1 the state carries).
//
// Conventions (those of the equations of motion (13), Fossen 1994 / SNAME 1950):
// - r_g = (x_g, y_g, z_g): the centre of gravity G relative to O, body axes [m].
// - The moments and products of inertia are I_xx = integral (y^2 + z^2) dm, ...,
//   I_xy = integral x y dm, I_yz = integral y z dm, I_xz = integral x z dm. The inertia
//   tensor is then
//       I = [  I_xx  -I_xy  -I_xz ]
//           [ -I_xy   I_yy  -I_yz ]      (inertiaTensor() builds it from the six numbers)
//           [ -I_xz  -I_yz   I_zz ]
// - Eq. (13) needs the tensor about O, I_O. Users may give it about O or about G; the
//   other follows from the parallel-axis theorem I_O = I_G + m (|r_g|^2 1 - r_g r_g^T).
//   Both are kept; inertiaAboutCentreOfRotation() is the one in (13).
// - The 6x6 rigid-body mass matrix of (13) for nu = (u, v, w, p, q, r) is
//       M = [ m 1        -m S(r_g) ]     with S(a) b = a x b.
//           [ m S(r_g)    I_O      ]
//
// centreOfRotation is where O sits in the reference geometry (the coordinates of the
// undisplaced hull mesh); with the identity attitude body axes are parallel to those.
//
// Example (KCS model, radii of gyration K_xx/B = 0.40, K_yy/L = K_zz/L = 0.25 about G,
// centre of rotation at G, which lies at `cog` in the hull geometry):
//   const Scalar m = rho * 1.6490;  // displacement volume [m^3]
//   const Tensor3 inertiaG = RigidBodyProperties::inertiaFromShipRadiiOfGyration(
//       m, 1.019, 7.2786, 0.40, 0.25, 0.25);
//   RigidBodyProperties kcs(m, cog, Vec3::Zero(), inertiaG,
//                           RigidBodyProperties::InertiaReference::centreOfGravity);

#include <Eigen/Core>

#include <Eigen/Geometry>

#include "solver/core/Types.h"

namespace keelson {

using Vector6 = Eigen::Matrix<Scalar, 6, 1>;
using Matrix6 = Eigen::Matrix<Scalar, 6, 6>;

class RigidBodyProperties {
public:
    enum class InertiaReference { centreOfRotation, centreOfGravity };

    // Throws std::invalid_argument unless: every number is finite; mass > 0; the inertia
    // tensor is symmetric (to 1e-12 of its largest entry); the tensor about G is positive
    // definite and its principal moments satisfy the triangle inequality
    // I_1 + I_2 >= I_3 (true of every physical mass distribution, to 1e-9 relative).
    RigidBodyProperties(Scalar mass, const Vec3& centreOfRotation,
                        const Vec3& centreOfGravityOffset, const Tensor3& inertia,
                        InertiaReference reference);

    // The tensor above from the moments and products of inertia [kg m^2].
    static Tensor3 inertiaTensor(Scalar ixx, Scalar iyy, Scalar izz, Scalar ixy, Scalar iyz,
                                 Scalar ixz);
    // diag(m K_xx^2, m K_yy^2, m K_zz^2): principal axes along the body axes, about G.
    static Tensor3 inertiaFromRadiiOfGyration(Scalar mass, const Vec3& radiiOfGyration);
    // The ship convention K_xx = kxxOverBeam B, K_yy = kyyOverLength L,
    // K_zz = kzzOverLength L (L the length between perpendiculars), about G.
    static Tensor3 inertiaFromShipRadiiOfGyration(Scalar mass, Scalar beam, Scalar length,
                                                  Scalar kxxOverBeam, Scalar kyyOverLength,
                                                  Scalar kzzOverLength);

    Scalar mass() const { return mass_; }
    const Vec3& centreOfRotation() const { return centreOfRotation_; }
    const Vec3& centreOfGravityOffset() const { return cogOffset_; }
    const Tensor3& inertiaAboutCentreOfRotation() const { return inertiaO_; }
    const Tensor3& inertiaAboutCentreOfGravity() const { return inertiaG_; }
    // Principal moments of inertia about G, ascending [kg m^2].
    Vec3 principalMomentsAboutCentreOfGravity() const;

    // The scalars of eq. (13), about O: I_x, I_y, I_z and the products (positive
    // integrals, see above).
    Scalar ixx() const { return inertiaO_(0, 0); }
    Scalar iyy() const { return inertiaO_(1, 1); }
    Scalar izz() const { return inertiaO_(2, 2); }
    Scalar ixy() const { return -inertiaO_(0, 1); }
    Scalar iyz() const { return -inertiaO_(1, 2); }
    Scalar ixz() const { return -inertiaO_(0, 2); }

    // sqrt(trace(I_G) / (2 m)) + |r_g|: the rms distance of the mass from G plus the
    // offset of G, the length that makes angular velocities comparable with linear ones.
    Scalar characteristicLength() const;

    // M of eq. (13), see above.
    const Matrix6& massMatrix() const { return massMatrix_; }
    // Its inverse (computed once by LDL^T; M is symmetric positive definite).
    const Matrix6& inverseMassMatrix() const { return inverseMassMatrix_; }

private:
    Scalar mass_;
    Vec3 centreOfRotation_;
    Vec3 cogOffset_;
    Tensor3 inertiaO_;
    Tensor3 inertiaG_;
    Matrix6 massMatrix_;
    Matrix6 inverseMassMatrix_;
};

// S(a), the cross-product matrix: S(a) b = a x b.
Tensor3 crossProductMatrix(const Vec3& a);

}  // namespace keelson
