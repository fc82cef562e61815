#include "solver/sources/ActuatorDisk.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "solver/mesh/PolyMesh.h"

namespace keelson {

namespace {

[[noreturn]] void invalid(const std::string& what)
{
    throw std::invalid_argument("ActuatorDisk: " + what);
}

bool finite(const Vec3& v) { return v.allFinite(); }

}  // namespace

ActuatorDisk::ActuatorDisk(const ActuatorDiskGeometry& geometry) : geometry_(geometry)
{
    const Scalar rH = geometry.hubRadius;
    const Scalar rP = geometry.tipRadius;
    const Scalar delta = geometry.thickness;
    if (!std::isfinite(rH) || !std::isfinite(rP) || !std::isfinite(delta) ||
        !finite(geometry.centre) || !finite(geometry.axis)) {
        invalid("the centre, axis, radii and thickness must be finite numbers");
    }
    if (!(rP > 0)) {
        std::ostringstream s;
        s << "the tip radius R_P must be positive, got " << rP << " m";
        invalid(s.str());
    }
    if (!(rH >= 0 && rH < rP)) {
        std::ostringstream s;
        s << "the hub radius must satisfy 0 <= R_H < R_P, got R_H = " << rH
          << " m and R_P = " << rP << " m";
        invalid(s.str());
    }
    if (!(delta > 0)) {
        std::ostringstream s;
        s << "the thickness Delta must be positive, got " << delta << " m";
        invalid(s.str());
    }
    const Scalar axisLength = geometry.axis.norm();
    if (!(axisLength > 0)) invalid("the axis direction is the zero vector");
    bodyAxis_ = geometry.axis / axisLength;
}

void ActuatorDisk::setBodyPose(const Tensor3& rotation, const Vec3& translation)
{
    if (!rotation.allFinite() || !finite(translation)) {
        invalid("the body pose contains a non-finite number");
    }
    const Scalar orthogonalityError = (rotation.transpose() * rotation -
                                       Tensor3::Identity()).cwiseAbs().maxCoeff();
    if (orthogonalityError > 1e-9 || rotation.determinant() < 0) {
        std::ostringstream s;
        s << "the body rotation must be a proper rotation matrix (R^T R = I, det R = +1); "
          << "max |R^T R - I| = " << orthogonalityError << ", det R = " << rotation.determinant();
        invalid(s.str());
    }
    rotation_ = rotation;
    translation_ = translation;
}

Vec3 ActuatorDisk::centre() const { return rotation_ * geometry_.centre + translation_; }

Vec3 ActuatorDisk::axis() const { return rotation_ * bodyAxis_; }

Scalar ActuatorDisk::rotationSign() const
{
    return geometry_.rotation == RotationSense::RightHanded ? 1.0 : -1.0;
}

Scalar ActuatorDisk::axialCoefficient(Scalar thrust) const
{
    const Scalar rH = geometry_.hubRadius;
    const Scalar rP = geometry_.tipRadius;
    // Eq. (17).
    return 105.0 / 8.0 * thrust /
           (std::numbers::pi * geometry_.thickness * (3 * rH + 4 * rP) * (rP - rH));
}

Scalar ActuatorDisk::tangentialCoefficient(Scalar torque) const
{
    const Scalar rH = geometry_.hubRadius;
    const Scalar rP = geometry_.tipRadius;
    // Eq. (18) corrected: the extra R_P makes the integral of r f_btheta equal Q.
    return 105.0 / 8.0 * torque /
           (std::numbers::pi * geometry_.thickness * rP * (3 * rH + 4 * rP) * (rP - rH));
}

Scalar ActuatorDisk::radialShape(Scalar radius) const
{
    const Scalar rH = geometry_.hubRadius;
    const Scalar rP = geometry_.tipRadius;
    if (radius < rH || radius > rP) return 0.0;
    // r* = (r' - r'_h) / (1 - r'_h) = (r - R_H) / (R_P - R_H); clamped against round-off so
    // that the square root never sees a negative argument.
    const Scalar rStar = std::clamp((radius - rH) / (rP - rH), 0.0, 1.0);
    return rStar * std::sqrt(1.0 - rStar);
}

Scalar ActuatorDisk::axialForceDensity(Scalar radius, Scalar thrust) const
{
    return axialCoefficient(thrust) * radialShape(radius);  // eq. (15)
}

Scalar ActuatorDisk::tangentialForceDensity(Scalar radius, Scalar torque) const
{
    const Scalar shape = radialShape(radius);
    if (shape == 0.0) return 0.0;
    // Eq. (16): the denominator r* (1 - r'_h) + r'_h equals r' = r / R_P; shape > 0
    // implies r > R_H >= 0, so r' > 0.
    return tangentialCoefficient(torque) * shape * geometry_.tipRadius / radius;
}

void ActuatorDisk::localCoordinates(const Vec3& point, Scalar& axial, Vec3& radial) const
{
    const Vec3 a = axis();
    const Vec3 d = point - centre();
    axial = d.dot(a);
    radial = d - axial * a;
}

bool ActuatorDisk::contains(const Vec3& point) const
{
    Scalar s = 0;
    Vec3 radial;
    localCoordinates(point, s, radial);
    const Scalar r = radial.norm();
    return std::abs(s) <= 0.5 * geometry_.thickness && r >= geometry_.hubRadius &&
           r <= geometry_.tipRadius;
}

Vec3 ActuatorDisk::forceDensity(const Vec3& point, Scalar thrust, Scalar torque) const
{
    Scalar s = 0;
    Vec3 radial;
    localCoordinates(point, s, radial);
    if (std::abs(s) > 0.5 * geometry_.thickness) return Vec3::Zero();
    const Scalar r = radial.norm();
    const Scalar fx = axialForceDensity(r, thrust);
    const Scalar ftheta = tangentialForceDensity(r, torque);
    const Vec3 a = axis();
    Vec3 force = -fx * a;
    // ftheta != 0 implies r > 0, so the azimuthal direction is defined.
    if (ftheta != 0.0) force += ftheta * rotationSign() * a.cross(radial / r);
    return force;
}

Scalar ActuatorDisk::advanceSpeed(const Vec3& relativeInflow) const
{
    return -relativeInflow.dot(axis());
}

ActuatorDiskDistribution ActuatorDisk::computeDistribution(
    const PolyMesh& mesh, const DiskQuadratureSettings& settings) const
{
    return buildActuatorDiskDistribution(*this, mesh, settings);
}

VectorList ActuatorDisk::distribute(const PolyMesh& mesh, Scalar thrust, Scalar torque) const
{
    return computeDistribution(mesh).forces(thrust, torque, mesh.nCells());
}

PropellerReaction ActuatorDisk::reactionOnBody(Scalar thrust, Scalar torque,
                                               const Vec3& referencePoint) const
{
    const Vec3 a = axis();
    PropellerReaction reaction;
    reaction.force = thrust * a;
    // The thrust acts at the disk centre (the axisymmetric load has no other moment); the
    // shaft torque on the body is opposite to the torque the disk puts into the fluid.
    reaction.moment = (centre() - referencePoint).cross(reaction.force) -
                      rotationSign() * torque * a;
    return reaction;
}

}  // namespace keelson
