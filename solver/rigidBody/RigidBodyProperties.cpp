#include "solver/rigidBody/RigidBodyProperties.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace keelson {

namespace {

[[noreturn]] void invalid(const std::string& what)
{
    throw std::invalid_argument("RigidBodyProperties: " + what);
}

// m (|r|^2 1 - r r^T): the inertia of a point mass m at r, the parallel-axis shift.
Tensor3 pointMassInertia(Scalar mass, const Vec3& r)
{
    return mass * (r.squaredNorm() * Tensor3::Identity() - r * r.transpose());
}

std::string format(const Vec3& v)
{
    std::ostringstream s;
    s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
    return s.str();
}

}  // namespace

Tensor3 crossProductMatrix(const Vec3& a)
{
    Tensor3 s;
    s << 0, -a.z(), a.y(),  //
        a.z(), 0, -a.x(),   //
        -a.y(), a.x(), 0;
    return s;
}

RigidBodyProperties::RigidBodyProperties(Scalar mass, const Vec3& centreOfRotation,
                                         const Vec3& centreOfGravityOffset,
                                         const Tensor3& inertia, InertiaReference reference)
    : mass_(mass), centreOfRotation_(centreOfRotation), cogOffset_(centreOfGravityOffset)
{
    if (!std::isfinite(mass) || !centreOfRotation.allFinite() ||
        !centreOfGravityOffset.allFinite() || !inertia.allFinite()) {
        invalid("the mass, centre of rotation, centre-of-gravity offset and inertia tensor "
                "must be finite numbers");
    }
    if (!(mass > 0)) {
        std::ostringstream s;
        s << "the mass must be positive, got " << mass << " kg";
        invalid(s.str());
    }
    const Scalar largest = inertia.cwiseAbs().maxCoeff();
    if (!(largest > 0)) invalid("the inertia tensor is zero");
    const Scalar asymmetry = (inertia - inertia.transpose()).cwiseAbs().maxCoeff();
    if (asymmetry > 1e-12 * largest) {
        std::ostringstream s;
        s << "the inertia tensor must be symmetric; I - I^T has an entry of " << asymmetry
          << " kg m^2 (largest entry " << largest << " kg m^2)";
        invalid(s.str());
    }
    const Tensor3 symmetric = 0.5 * (inertia + inertia.transpose());
    const Tensor3 shift = pointMassInertia(mass, cogOffset_);
    if (reference == InertiaReference::centreOfRotation) {
        inertiaO_ = symmetric;
        inertiaG_ = symmetric - shift;
    } else {
        inertiaG_ = symmetric;
        inertiaO_ = symmetric + shift;
    }
    const Vec3 principal = principalMomentsAboutCentreOfGravity();
    const char* given = reference == InertiaReference::centreOfRotation
                            ? " (from the tensor given about the centre of rotation and the "
                              "centre-of-gravity offset)"
                            : "";
    if (!(principal.x() > 0)) {
        invalid("the inertia tensor about the centre of gravity must be positive definite; "
                "its principal moments are " +
                format(principal) + " kg m^2" + given);
    }
    if (principal.x() + principal.y() < principal.z() * (1 - 1e-9)) {
        invalid("the principal moments of inertia about the centre of gravity " +
                format(principal) +
                " kg m^2 violate I_1 + I_2 >= I_3, so no mass distribution has them" + given);
    }
    const Tensor3 s = crossProductMatrix(cogOffset_);
    massMatrix_.topLeftCorner<3, 3>() = mass * Tensor3::Identity();
    massMatrix_.topRightCorner<3, 3>() = -mass * s;
    massMatrix_.bottomLeftCorner<3, 3>() = mass * s;
    massMatrix_.bottomRightCorner<3, 3>() = inertiaO_;
    inverseMassMatrix_ = massMatrix_.ldlt().solve(Matrix6::Identity());
}

Vec3 RigidBodyProperties::principalMomentsAboutCentreOfGravity() const
{
    return Eigen::SelfAdjointEigenSolver<Tensor3>(inertiaG_, Eigen::EigenvaluesOnly)
        .eigenvalues();
}

Scalar RigidBodyProperties::characteristicLength() const
{
    return std::sqrt(inertiaG_.trace() / (2 * mass_)) + cogOffset_.norm();
}

Tensor3 RigidBodyProperties::inertiaTensor(Scalar ixx, Scalar iyy, Scalar izz, Scalar ixy,
                                           Scalar iyz, Scalar ixz)
{
    Tensor3 t;
    t << ixx, -ixy, -ixz,  //
        -ixy, iyy, -iyz,   //
        -ixz, -iyz, izz;
    return t;
}

Tensor3 RigidBodyProperties::inertiaFromRadiiOfGyration(Scalar mass, const Vec3& radii)
{
    if (!std::isfinite(mass) || !(mass > 0) || !radii.allFinite() || !(radii.minCoeff() > 0)) {
        invalid("inertiaFromRadiiOfGyration needs a positive mass and positive radii of "
                "gyration, got m = " +
                std::to_string(mass) + " kg, K = " + format(radii) + " m");
    }
    return mass * radii.cwiseProduct(radii).asDiagonal();
}

Tensor3 RigidBodyProperties::inertiaFromShipRadiiOfGyration(Scalar mass, Scalar beam,
                                                            Scalar length, Scalar kxxOverBeam,
                                                            Scalar kyyOverLength,
                                                            Scalar kzzOverLength)
{
    if (!std::isfinite(beam) || !std::isfinite(length) || !(beam > 0) || !(length > 0)) {
        invalid("inertiaFromShipRadiiOfGyration needs a positive beam and length, got B = " +
                std::to_string(beam) + " m, L = " + std::to_string(length) + " m");
    }
    return inertiaFromRadiiOfGyration(
        mass, Vec3(kxxOverBeam * beam, kyyOverLength * length, kzzOverLength * length));
}

}  // namespace keelson
