#pragma once
// Hough-Ordway actuator disk: a propeller replaced by a body force spread over an annulus
// R_H <= r <= R_P of thickness Delta (reference study eqs. 15-18; Hough & Ordway 1965,
// as used by Stern et al. 1988). With r' = r / R_P, r'_h = R_H / R_P and
// r* = (r' - r'_h) / (1 - r'_h):
//
//   f_bx     = A_x r* sqrt(1 - r*)                                        (15)
//   f_btheta = A_theta r* sqrt(1 - r*) / (r* (1 - r'_h) + r'_h)           (16)
//   A_x      = (105/8) T / (pi Delta (3 R_H + 4 R_P) (R_P - R_H))          (17)
//   A_theta  = (105/8) Q / (pi Delta R_P (3 R_H + 4 R_P) (R_P - R_H))      (18, corrected)
//
// The printed eq. (18) has (3 R_P + 4 R_H) and no R_P; its volume integral of r f_btheta
// is not Q (DESIGN.md, Actuator disk). With the form above the volume integrals of f_bx
// and r f_btheta over the annulus are exactly T and Q (B(2, 3/2) = 4/15, B(3, 3/2) = 16/105).
//
// Conventions. The disk is defined in body axes and follows the body pose
// x_earth = R x_body + t. `axis` points in the direction of the thrust on the ship (for a
// ship with body x forward, axis = (1, 0, 0)); the disk pushes the fluid the other way, so
// the axial force density on the fluid is -f_bx along the axis. A right-handed propeller
// turns clockwise seen from astern, i.e. its angular velocity points along +axis; it
// swirls the fluid in its sense of rotation, so the tangential force density on the fluid
// is f_btheta along sense * (axis x r_hat), sense = +1 right-handed, -1 left-handed.
// All densities here are forces on the fluid, in N/m^3, in earth axes.
//
// Example (KP458: D = 0.090 m, hub ratio 0.155, right hand; body x forward):
//   ActuatorDisk disk({.centre = propellerPosition, .axis = Vec3::UnitX(),
//                      .rotation = RotationSense::RightHanded, .hubRadius = 0.155 * 0.045,
//                      .tipRadius = 0.045, .thickness = diskThickness});
//   disk.setBodyPose(rigidBodyRotation, rigidBodyOrigin);
//   VectorList force = disk.distribute(mesh, thrust, torque);  // N per cell

#include "solver/core/Types.h"
#include "solver/sources/ActuatorDiskDistribution.h"

namespace keelson {

class PolyMesh;

enum class RotationSense { RightHanded, LeftHanded };

struct ActuatorDiskGeometry {
    Vec3 centre = Vec3::Zero();  // disk centre, body axes [m]
    Vec3 axis = Vec3::UnitX();   // thrust direction on the ship, body axes (any length > 0)
    RotationSense rotation = RotationSense::RightHanded;
    Scalar hubRadius = 0;  // R_H [m], 0 <= R_H < R_P
    Scalar tipRadius = 0;  // R_P [m]
    Scalar thickness = 0;  // Delta [m], > 0
};

// Force and moment that the propeller exerts on the body it is mounted on (the reaction
// to the disk's body force on the fluid), earth axes.
struct PropellerReaction {
    Vec3 force = Vec3::Zero();   // T along the axis [N]
    Vec3 moment = Vec3::Zero();  // about the reference point [N m]
};

class ActuatorDisk {
public:
    // Throws std::invalid_argument if the geometry is not a valid annulus.
    explicit ActuatorDisk(const ActuatorDiskGeometry& geometry);

    // Body pose: x_earth = rotation * x_body + translation. `rotation` must be proper
    // orthogonal (R^T R = I, det R = +1, to 1e-9); otherwise std::invalid_argument.
    void setBodyPose(const Tensor3& rotation, const Vec3& translation);

    const ActuatorDiskGeometry& geometry() const { return geometry_; }
    const Tensor3& bodyRotation() const { return rotation_; }
    const Vec3& bodyTranslation() const { return translation_; }
    // Disk centre and unit axis in earth axes (current pose).
    Vec3 centre() const;
    Vec3 axis() const;
    // +1 right-handed, -1 left-handed.
    Scalar rotationSign() const;

    // Normalisations (17) and corrected (18) [N/m^3 per unit of r* sqrt(1 - r*)].
    Scalar axialCoefficient(Scalar thrust) const;
    Scalar tangentialCoefficient(Scalar torque) const;

    // Radial profiles f_bx(r), f_btheta(r) of (15)-(16) in N/m^3; zero outside
    // R_H <= r <= R_P. For previews and for checks of the normalisation.
    Scalar axialForceDensity(Scalar radius, Scalar thrust) const;
    Scalar tangentialForceDensity(Scalar radius, Scalar torque) const;

    // True if the earth-axes point lies in the annulus (closed).
    bool contains(const Vec3& point) const;
    // Force density on the fluid at an earth-axes point [N/m^3, earth axes]; zero outside.
    Vec3 forceDensity(const Vec3& point, Scalar thrust, Scalar torque) const;

    // Speed of advance U_a: the component of the inflow velocity relative to the disk
    // (fluid velocity minus the velocity of the disk, earth axes) that comes from ahead,
    // i.e. -u_rel . axis. Positive when the propeller advances into the fluid.
    Scalar advanceSpeed(const Vec3& relativeInflow) const;

    // Volume quadrature of the force density deposited into the cells that contain the
    // quadrature points; see ActuatorDiskDistribution.h for the method and its accuracy.
    ActuatorDiskDistribution computeDistribution(
        const PolyMesh& mesh, const DiskQuadratureSettings& settings = {}) const;
    // Force on the fluid per cell [N] (density x volume, earth axes), nCells entries.
    VectorList distribute(const PolyMesh& mesh, Scalar thrust, Scalar torque) const;

    // Thrust T along +axis and the reaction torque -sense Q axis, moment about
    // `referencePoint` (e.g. the body's centre of rotation).
    PropellerReaction reactionOnBody(Scalar thrust, Scalar torque,
                                     const Vec3& referencePoint) const;

private:
    // Axial coordinate s and radial vector from the axis, earth axes.
    void localCoordinates(const Vec3& point, Scalar& axial, Vec3& radial) const;
    // r* sqrt(1 - r*) of (15)-(16), zero outside the annulus.
    Scalar radialShape(Scalar radius) const;

    ActuatorDiskGeometry geometry_;
    Vec3 bodyAxis_;  // unit axis, body axes
    Tensor3 rotation_ = Tensor3::Identity();
    Vec3 translation_ = Vec3::Zero();
};

}  // namespace keelson
