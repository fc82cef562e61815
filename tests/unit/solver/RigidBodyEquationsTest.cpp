// The equations of motion (13) with CoG offset and products of inertia, and the load
// projection (11)-(12).
#include <limits>

#include <gtest/gtest.h>

#include "solver/rigidBody/EquationsOfMotion.h"

namespace keelson {
namespace {

using Ref = RigidBodyProperties::InertiaReference;
constexpr Scalar eps = std::numeric_limits<Scalar>::epsilon();

// A body with every coupling of (13) active: CoG offset in all three axes and all three
// products of inertia.
RigidBodyProperties coupledBody()
{
    return {12.0, Vec3(1, 2, 3), Vec3(0.3, -0.2, 0.15),
            RigidBodyProperties::inertiaTensor(4.0, 5.5, 6.0, 0.4, -0.3, 0.25),
            Ref::centreOfGravity};
}

RigidBodyState movingState()
{
    RigidBodyState s;
    s.position = Vec3(0.5, -1, 2);
    s.orientation = UnitQuaternion::fromComponents(0.9, 0.2, -0.3, 0.25);
    s.linearVelocity = Vec3(1.5, -0.4, 0.7);
    s.angularVelocity = Vec3(0.8, -1.2, 0.5);
    return s;
}

// The six scalar equations exactly as printed in (13), left minus right-hand side.
Vector6 eq13Residual(const RigidBodyProperties& b, const RigidBodyState& s, const Vector6& tau,
                     const BodyAcceleration& acc)
{
    const Scalar m = b.mass();
    const Scalar xg = b.centreOfGravityOffset().x(), yg = b.centreOfGravityOffset().y(),
                 zg = b.centreOfGravityOffset().z();
    const Scalar ix = b.ixx(), iy = b.iyy(), iz = b.izz();
    const Scalar ixy = b.ixy(), iyz = b.iyz(), ixz = b.ixz(), izx = ixz;
    const Scalar u = s.linearVelocity.x(), v = s.linearVelocity.y(), w = s.linearVelocity.z();
    const Scalar p = s.angularVelocity.x(), q = s.angularVelocity.y(),
                 r = s.angularVelocity.z();
    const Scalar ud = acc.linear.x(), vd = acc.linear.y(), wd = acc.linear.z();
    const Scalar pd = acc.angular.x(), qd = acc.angular.y(), rd = acc.angular.z();
    Vector6 res;
    res(0) = m * (ud - v * r + w * q - xg * (q * q + r * r) + yg * (p * q - rd) +
                  zg * (p * r + qd)) -
             tau(0);
    res(1) = m * (vd - w * p + u * r - yg * (r * r + p * p) + zg * (q * r - pd) +
                  xg * (q * p + rd)) -
             tau(1);
    res(2) = m * (wd - u * q + v * p - zg * (p * p + q * q) + xg * (r * p - qd) +
                  yg * (r * q + pd)) -
             tau(2);
    res(3) = ix * pd + (iz - iy) * q * r - (rd + p * q) * ixz + (r * r - q * q) * iyz +
             (p * r - qd) * ixy + m * (yg * (wd - u * q + v * p) - zg * (vd - w * p + u * r)) -
             tau(3);
    res(4) = iy * qd + (ix - iz) * r * p - (pd + q * r) * ixy + (p * p - r * r) * izx +
             (q * p - rd) * iyz + m * (zg * (ud - v * r + w * q) - xg * (wd - u * q + v * p)) -
             tau(4);
    res(5) = iz * rd + (iy - ix) * p * q - (qd + r * p) * iyz + (q * q - p * p) * ixy +
             (r * q - pd) * izx + m * (xg * (vd - w * p + u * r) - yg * (ud - v * r + w * q)) -
             tau(5);
    return res;
}

TEST(EquationsOfMotion, SolutionSatisfiesTheSixScalarEquationsOf13)
{
    const RigidBodyProperties body = coupledBody();
    const RigidBodyState s = movingState();
    const RigidBodyLoad load{Vec3(3, -7, 20), Vec3(-2, 4, 1.5)};
    const BodyAcceleration acc = solveEquationsOfMotion(body, s, load);
    const Vector6 tau = bodyLoad(s, load);
    // Terms are O(10-30); LDL^T of a 6x6 SPD matrix with condition number ~30 and the
    // sums above leave a few hundred ulps of the largest term.
    EXPECT_LT(eq13Residual(body, s, tau, acc).cwiseAbs().maxCoeff(), 1e-12 * 30);
}

TEST(EquationsOfMotion, ProjectionOf11And12IsTheTransposedRotation)
{
    const RigidBodyState s = movingState();
    const RigidBodyLoad load{Vec3(3, -7, 20), Vec3(-2, 4, 1.5)};
    const Vector6 tau = bodyLoad(s, load);
    const Tensor3 rt = s.rotationMatrix().transpose();
    EXPECT_LT((tau.head<3>() - rt * load.force).norm(), 32 * eps * load.force.norm());
    EXPECT_LT((tau.tail<3>() - rt * load.moment).norm(), 32 * eps * load.moment.norm());
}

TEST(EquationsOfMotion, AgreesWithNewtonEulerAboutTheCentreOfGravity)
{
    // Independent form: m a_G = F, I_G w_dot + w x I_G w = M_G = M_O - r_g x F, with
    // a_G = v1_dot + w x v1 + w_dot x r_g + w x (w x r_g) the acceleration of G (body axes).
    const RigidBodyProperties body = coupledBody();
    const RigidBodyState s = movingState();
    const RigidBodyLoad load{Vec3(3, -7, 20), Vec3(-2, 4, 1.5)};
    const BodyAcceleration acc = solveEquationsOfMotion(body, s, load);
    const Vec3 f = s.toBody(load.force);
    const Vec3 mO = s.toBody(load.moment);
    const Vec3& rg = body.centreOfGravityOffset();
    const Vec3& w = s.angularVelocity;
    const Vec3 aG = acc.linear + w.cross(s.linearVelocity) + acc.angular.cross(rg) +
                    w.cross(w.cross(rg));
    EXPECT_LT((body.mass() * aG - f).norm(), 1e-12 * 30);
    const Tensor3& iG = body.inertiaAboutCentreOfGravity();
    EXPECT_LT((iG * acc.angular + w.cross(iG * w) - (mO - rg.cross(f))).norm(), 1e-12 * 30);
}

TEST(EquationsOfMotion, SteadySpinAboutANonPrincipalAxisNeedsTheGyroscopicMoment)
{
    // A body spun at constant rate Omega about body x with O fixed. Hand derivation:
    // I_O w = Omega (I_xx, -I_xy, -I_xz), so the moment that keeps the spin steady is
    // w x (I_O w) = Omega^2 (0, I_xz, -I_xy) (about O), and the force that keeps O at rest
    // is the centripetal m w x (w x r_g) = -m Omega^2 (0, y_g, z_g).
    const RigidBodyProperties body = coupledBody();
    const Scalar omega = 3.0;
    RigidBodyState s;
    s.orientation = UnitQuaternion::fromComponents(0.8, -0.1, 0.4, 0.3);
    s.angularVelocity = Vec3(omega, 0, 0);
    const Vec3& rg = body.centreOfGravityOffset();
    const Vec3 forceBody = -body.mass() * omega * omega * Vec3(0, rg.y(), rg.z());
    const Vec3 momentBody = omega * omega * Vec3(0, body.ixz(), -body.ixy());
    const Vector6 n = coriolisCentripetalTerms(body, s);
    EXPECT_LT((n.head<3>() - forceBody).norm(), 16 * eps * forceBody.norm());
    EXPECT_LT((n.tail<3>() - momentBody).norm(), 16 * eps * momentBody.norm());
    const BodyAcceleration acc =
        solveEquationsOfMotion(body, s, {s.toEarth(forceBody), s.toEarth(momentBody)});
    // Accelerations are the difference of O(10) terms divided by O(1) inertia.
    EXPECT_LT(acc.linear.norm(), 1e-13 * 10);
    EXPECT_LT(acc.angular.norm(), 1e-13 * 10);
    // Without the moment the products of inertia make the axis wobble at once.
    const BodyAcceleration free = solveEquationsOfMotion(body, s, {s.toEarth(forceBody), Vec3::Zero()});
    EXPECT_GT(free.angular.norm(), 0.1);
}

TEST(EquationsOfMotion, InertialAccelerationOfOriginIncludesTheTransportTerm)
{
    const RigidBodyState s = movingState();
    const BodyAcceleration acc{Vec3(0.1, 0.2, -0.3), Vec3(0.5, 0, 0)};
    const Vec3 expected =
        s.rotationMatrix() * (acc.linear + s.angularVelocity.cross(s.linearVelocity));
    EXPECT_LT((inertialAccelerationOfOrigin(s, acc) - expected).norm(), 32 * eps);
}

TEST(EquationsOfMotion, ConstraintReactionIsZeroWhenAllDegreesAreFree)
{
    const RigidBodyProperties body = coupledBody();
    const RigidBodyState s = movingState();
    const RigidBodyLoad load{Vec3(3, -7, 20), Vec3(-2, 4, 1.5)};
    const BodyAcceleration acc = solveEquationsOfMotion(body, s, load);
    EXPECT_LT(constraintReaction(body, s, load, acc).cwiseAbs().maxCoeff(), 1e-12 * 30);
}

}  // namespace
}  // namespace keelson
