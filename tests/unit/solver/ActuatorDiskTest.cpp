// Unit tests of the Hough-Ordway actuator disk (reference eqs. 15-18): input checks, the
// normalisations A_x and corrected A_theta by exact quadrature, the radial profile, the
// direction conventions, the body pose and the reaction on the body.
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "solver/sources/ActuatorDisk.h"
#include "solver/sources/GaussLegendre.h"

namespace keelson {
namespace {

ActuatorDiskGeometry geometry(Scalar hub, Scalar tip, Scalar thickness)
{
    ActuatorDiskGeometry g;
    g.centre = Vec3(0.3, -0.2, 0.1);
    g.axis = Vec3::UnitX();
    g.hubRadius = hub;
    g.tipRadius = tip;
    g.thickness = thickness;
    return g;
}

// Volume integrals over the annulus, 2 pi Delta int f(r) r dr, with r = R_P - (R_P - R_H)u^2:
// r* sqrt(1 - r*) = (1 - u^2) u, so both integrands are polynomials in u (degree 6 for
// f_bx r, degree 4 for r f_btheta r) and 10 Gauss points are exact to round-off.
template <class Integrand>
Scalar annulusIntegral(const ActuatorDisk& disk, Integrand integrand)
{
    const ActuatorDiskGeometry& g = disk.geometry();
    const Scalar length = g.tipRadius - g.hubRadius;
    const QuadratureRule rule = gaussLegendre(10, 0.0, 1.0);
    Scalar sum = 0;
    for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
        const Scalar u = rule.nodes[i];
        const Scalar r = g.tipRadius - length * u * u;
        sum += rule.weights[i] * 2.0 * length * u * integrand(r) * r;
    }
    return 2.0 * std::numbers::pi * g.thickness * sum;
}

TEST(ActuatorDisk, RejectsInvalidGeometry)
{
    EXPECT_NO_THROW(ActuatorDisk(geometry(0.0, 1.0, 0.1)));  // R_H = 0 is allowed
    EXPECT_THROW(ActuatorDisk(geometry(-0.1, 1.0, 0.1)), std::invalid_argument);
    EXPECT_THROW(ActuatorDisk(geometry(1.0, 1.0, 0.1)), std::invalid_argument);
    EXPECT_THROW(ActuatorDisk(geometry(1.2, 1.0, 0.1)), std::invalid_argument);
    EXPECT_THROW(ActuatorDisk(geometry(0.0, 0.0, 0.1)), std::invalid_argument);
    EXPECT_THROW(ActuatorDisk(geometry(0.2, 1.0, 0.0)), std::invalid_argument);
    EXPECT_THROW(ActuatorDisk(geometry(0.2, 1.0, -0.1)), std::invalid_argument);
    ActuatorDiskGeometry noAxis = geometry(0.2, 1.0, 0.1);
    noAxis.axis = Vec3::Zero();
    EXPECT_THROW(ActuatorDisk{noAxis}, std::invalid_argument);
    ActuatorDiskGeometry notANumber = geometry(0.2, 1.0, 0.1);
    notANumber.centre.y() = std::numeric_limits<Scalar>::quiet_NaN();
    EXPECT_THROW(ActuatorDisk{notANumber}, std::invalid_argument);
    try {
        ActuatorDisk(geometry(1.5, 1.0, 0.1));
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("0 <= R_H < R_P"), std::string::npos) << e.what();
    }
}

TEST(ActuatorDisk, RejectsAPoseThatIsNotARotation)
{
    ActuatorDisk disk(geometry(0.2, 1.0, 0.1));
    EXPECT_THROW(disk.setBodyPose(2.0 * Tensor3::Identity(), Vec3::Zero()), std::invalid_argument);
    const Tensor3 mirror = Vec3(1.0, 1.0, -1.0).asDiagonal();
    EXPECT_THROW(disk.setBodyPose(mirror, Vec3::Zero()), std::invalid_argument);
    EXPECT_NO_THROW(disk.setBodyPose(Eigen::AngleAxisd(0.4, Vec3::UnitZ()).toRotationMatrix(),
                                     Vec3(1, 2, 3)));
}

// The volume integrals of f_bx and r f_btheta return T and Q (DESIGN.md, Actuator disk).
// Tolerance 1e-10: the quadrature is exact, so only round-off remains.
TEST(ActuatorDisk, VolumeIntegralsReturnThrustAndTorque)
{
    const Scalar thrust = 123.4;
    const Scalar torque = 5.67;
    for (const auto& [hub, tip, thickness] :
         {std::tuple{0.2, 1.0, 0.1}, std::tuple{0.0, 1.0, 0.05}, std::tuple{0.0070, 0.045, 0.009},
          std::tuple{1.5, 4.0, 0.8}}) {
        const ActuatorDisk disk(geometry(hub, tip, thickness));
        const Scalar t = annulusIntegral(disk, [&](Scalar r) {
            return disk.axialForceDensity(r, thrust);
        });
        const Scalar q = annulusIntegral(disk, [&](Scalar r) {
            return r * disk.tangentialForceDensity(r, torque);
        });
        EXPECT_NEAR(t / thrust, 1.0, 1e-10) << "R_H " << hub << " R_P " << tip;
        EXPECT_NEAR(q / torque, 1.0, 1e-10) << "R_H " << hub << " R_P " << tip;
    }
}

// With R_P = 1, R_H = 0.2, Q = 0.7 the printed eq. (18), (105/8) Q / (pi Delta (R_P - R_H)
// (3 R_P + 4 R_H)), returns 0.7 x 4.6 / 3.8 = 0.847; the corrected one returns 0.700.
TEST(ActuatorDisk, CorrectedTangentialNormalisationReturnsTheTorque)
{
    const Scalar torque = 0.7;
    const ActuatorDisk disk(geometry(0.2, 1.0, 0.1));
    const ActuatorDiskGeometry& g = disk.geometry();
    const Scalar printed = 105.0 / 8.0 * torque /
                           (std::numbers::pi * g.thickness * (g.tipRadius - g.hubRadius) *
                            (3 * g.tipRadius + 4 * g.hubRadius));
    const Scalar corrected = disk.tangentialCoefficient(torque);
    const Scalar withPrinted = annulusIntegral(disk, [&](Scalar r) {
        return r * disk.tangentialForceDensity(r, torque) * printed / corrected;
    });
    const Scalar withCorrected = annulusIntegral(disk, [&](Scalar r) {
        return r * disk.tangentialForceDensity(r, torque);
    });
    EXPECT_NEAR(withPrinted, 0.847, 5e-4);  // to the printed three digits
    EXPECT_NEAR(withCorrected, 0.700, 1e-12);
}

TEST(ActuatorDisk, RadialProfilePeaksAtTwoThirdsAndVanishesAtHubAndTip)
{
    const ActuatorDisk disk(geometry(0.2, 1.0, 0.1));
    const Scalar thrust = 1.0;
    EXPECT_EQ(disk.axialForceDensity(0.2, thrust), 0.0);
    EXPECT_EQ(disk.axialForceDensity(1.0, thrust), 0.0);
    EXPECT_EQ(disk.axialForceDensity(0.1, thrust), 0.0);
    EXPECT_EQ(disk.axialForceDensity(1.1, thrust), 0.0);
    EXPECT_EQ(disk.tangentialForceDensity(1.1, 1.0), 0.0);
    // d/dr* [r* sqrt(1 - r*)] = 0 at r* = 2/3 (analytic-checks.md), i.e. r = 0.2 + 0.8 x 2/3.
    Scalar best = 0;
    Scalar bestRadius = 0;
    for (int i = 0; i <= 8000; ++i) {
        const Scalar r = 0.2 + 0.8 * i / 8000.0;
        if (disk.axialForceDensity(r, thrust) > best) {
            best = disk.axialForceDensity(r, thrust);
            bestRadius = r;
        }
    }
    EXPECT_NEAR(bestRadius, 0.2 + 0.8 * 2.0 / 3.0, 1e-4);  // the sampling step
    const Scalar peak = disk.axialForceDensity(0.2 + 0.8 * 2.0 / 3.0, thrust);
    EXPECT_NEAR(peak, disk.axialCoefficient(thrust) * 2.0 / 3.0 * std::sqrt(1.0 / 3.0), 1e-12);
    EXPECT_LE(best, peak * (1 + 1e-15));
    // Eq. (16) divides by r' = r / R_P; R_P = 1 here, so f_btheta r = A_theta r* sqrt(1 - r*).
    const Scalar r = 0.65;
    const Scalar rStar = (r - 0.2) / 0.8;
    EXPECT_NEAR(disk.tangentialForceDensity(r, 2.0) * r,
                disk.tangentialCoefficient(2.0) * rStar * std::sqrt(1 - rStar), 1e-12);
}

TEST(ActuatorDisk, ForceDensityDirections)
{
    ActuatorDiskGeometry g = geometry(0.2, 1.0, 0.1);
    const ActuatorDisk right(g);
    g.rotation = RotationSense::LeftHanded;
    const ActuatorDisk left(g);
    const Scalar thrust = 10.0;
    const Scalar torque = 2.0;
    // A point at radius 0.6 on +y from the centre: axis x, so axis x r_hat = +z.
    const Vec3 point = g.centre + Vec3(0.02, 0.6, 0.0);
    const Vec3 f = right.forceDensity(point, thrust, torque);
    EXPECT_NEAR(f.x(), -right.axialForceDensity(0.6, thrust), 1e-12);  // fluid pushed aft
    EXPECT_NEAR(f.y(), 0.0, 1e-12);
    EXPECT_NEAR(f.z(), right.tangentialForceDensity(0.6, torque), 1e-12);  // clockwise from astern
    const Vec3 fl = left.forceDensity(point, thrust, torque);
    EXPECT_NEAR(fl.x(), f.x(), 1e-12);
    EXPECT_NEAR(fl.z(), -f.z(), 1e-12);
    // Outside the thickness, inside the hub, beyond the tip: nothing.
    EXPECT_EQ(right.forceDensity(g.centre + Vec3(0.051, 0.6, 0.0), thrust, torque), Vec3::Zero());
    EXPECT_EQ(right.forceDensity(g.centre + Vec3(0.0, 0.1, 0.0), thrust, torque), Vec3::Zero());
    EXPECT_EQ(right.forceDensity(g.centre + Vec3(0.0, 0.0, 1.01), thrust, torque), Vec3::Zero());
    EXPECT_TRUE(right.contains(point));
    EXPECT_FALSE(right.contains(g.centre));
}

// The density is a field attached to the body: f(R x_b + t) = R f_body(x_b), to round-off.
TEST(ActuatorDisk, ForceDensityMovesWithTheBody)
{
    ActuatorDiskGeometry g = geometry(0.2, 1.0, 0.3);
    g.axis = Vec3(1.0, 0.5, -0.2);
    const ActuatorDisk atRest(g);
    ActuatorDisk moved(g);
    const Tensor3 rotation =
        Eigen::AngleAxisd(1.1, Vec3(0.2, -0.7, 0.4).normalized()).toRotationMatrix();
    const Vec3 translation(3.0, -1.0, 0.5);
    moved.setBodyPose(rotation, translation);
    EXPECT_LT((moved.axis() - rotation * atRest.axis()).norm(), 1e-15);
    EXPECT_LT((moved.centre() - (rotation * g.centre + translation)).norm(), 1e-14);
    int inside = 0;
    for (int i = 0; i < 200; ++i) {
        // A deterministic scatter of body points around the disk.
        const Vec3 body = g.centre + Vec3(std::sin(1.3 * i), std::cos(2.1 * i), std::sin(0.7 * i));
        const Vec3 expected = rotation * atRest.forceDensity(body, 50.0, 4.0);
        const Vec3 actual = moved.forceDensity(rotation * body + translation, 50.0, 4.0);
        EXPECT_LT((actual - expected).norm(), 1e-12 * (1.0 + expected.norm())) << "point " << i;
        if (expected.norm() > 0) ++inside;
    }
    EXPECT_GT(inside, 10);  // the scatter does sample the annulus
}

TEST(ActuatorDisk, ReactionOnTheBodyAndAdvanceSpeed)
{
    ActuatorDisk disk(geometry(0.2, 1.0, 0.1));
    const Tensor3 yaw = Eigen::AngleAxisd(0.5, Vec3::UnitZ()).toRotationMatrix();
    disk.setBodyPose(yaw, Vec3(10.0, 0.0, 0.0));
    const Vec3 axis = yaw * Vec3::UnitX();
    const Vec3 reference(9.0, 0.5, 0.2);
    const PropellerReaction reaction = disk.reactionOnBody(4.321, 0.0872, reference);
    EXPECT_LT((reaction.force - 4.321 * axis).norm(), 1e-14);
    // Thrust at the disk centre, and the shaft torque opposite to the swirl given the fluid.
    const Vec3 expectedMoment = (disk.centre() - reference).cross(4.321 * axis) - 0.0872 * axis;
    EXPECT_LT((reaction.moment - expectedMoment).norm(), 1e-14);

    // A ship advancing at 0.76 m/s with drift: the relative inflow comes from ahead, turned.
    const Scalar drift = 8.0 * std::numbers::pi / 180.0;
    const Vec3 inflow = -0.76 * (Eigen::AngleAxisd(-drift, Vec3::UnitZ()) * axis);
    EXPECT_NEAR(disk.advanceSpeed(inflow), 0.76 * std::cos(drift), 1e-15);
}

}  // namespace
}  // namespace keelson
