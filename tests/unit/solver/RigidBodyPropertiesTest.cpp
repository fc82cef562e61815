// Mass properties: inertia conventions, parallel-axis theorem, radii of gyration, mass
// matrix of eq. (13) and input validation.
#include <functional>
#include <limits>
#include <string>

#include <Eigen/Eigenvalues>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "solver/rigidBody/RigidBodyProperties.h"

namespace keelson {
namespace {

using Ref = RigidBodyProperties::InertiaReference;
using ::testing::HasSubstr;
constexpr Scalar eps = std::numeric_limits<Scalar>::epsilon();

// A homogeneous box a x b x c of mass m with O at one corner and edges along the body
// axes, G at (a, b, c)/2. Closed forms: I_G = m/12 diag(b^2 + c^2, a^2 + c^2, a^2 + b^2);
// about the corner I_xx = m/3 (b^2 + c^2) and I_xy = integral x y dm = m a b / 4.
struct Box {
    Scalar m = 3.0, a = 2.0, b = 1.0, c = 0.5;
    Vec3 cog() const { return {a / 2, b / 2, c / 2}; }
    Tensor3 aboutCog() const
    {
        return Vec3(b * b + c * c, a * a + c * c, a * a + b * b).asDiagonal() * (m / 12);
    }
};

std::string messageOf(const std::function<void()>& f)
{
    try {
        f();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "no exception";
}

TEST(RigidBodyProperties, ParallelAxisTheoremGivesTheBoxAboutItsCorner)
{
    const Box box;
    const RigidBodyProperties p(box.m, Vec3(5, 0, 1), box.cog(), box.aboutCog(),
                                Ref::centreOfGravity);
    const Scalar m = box.m, a = box.a, b = box.b, c = box.c;
    EXPECT_NEAR(p.ixx(), m / 3 * (b * b + c * c), 8 * eps * m * a * a);
    EXPECT_NEAR(p.iyy(), m / 3 * (a * a + c * c), 8 * eps * m * a * a);
    EXPECT_NEAR(p.izz(), m / 3 * (a * a + b * b), 8 * eps * m * a * a);
    EXPECT_NEAR(p.ixy(), m * a * b / 4, 8 * eps * m * a * a);
    EXPECT_NEAR(p.iyz(), m * b * c / 4, 8 * eps * m * a * a);
    EXPECT_NEAR(p.ixz(), m * a * c / 4, 8 * eps * m * a * a);
    // The tensor stores the products with a minus sign (RigidBodyProperties.h).
    EXPECT_DOUBLE_EQ(p.inertiaAboutCentreOfRotation()(0, 1), -p.ixy());

    // Given about O instead, the same body results.
    const RigidBodyProperties q(box.m, Vec3(5, 0, 1), box.cog(),
                                p.inertiaAboutCentreOfRotation(), Ref::centreOfRotation);
    EXPECT_LT((q.inertiaAboutCentreOfGravity() - box.aboutCog()).cwiseAbs().maxCoeff(),
              16 * eps * m * a * a);
}

TEST(RigidBodyProperties, InertiaTensorFromMomentsAndProducts)
{
    const Tensor3 t = RigidBodyProperties::inertiaTensor(4, 5, 6, 0.1, 0.2, 0.3);
    EXPECT_EQ(t(0, 0), 4);
    EXPECT_EQ(t(0, 1), -0.1);
    EXPECT_EQ(t(1, 0), -0.1);
    EXPECT_EQ(t(1, 2), -0.2);
    EXPECT_EQ(t(0, 2), -0.3);
    EXPECT_EQ(t(2, 2), 6);
}

TEST(RigidBodyProperties, ShipRadiiOfGyrationOfTheKcsModel)
{
    // KCS model (reference-study.md): B = 1.019 m, L_pp = 7.2786 m, K_xx/B = 0.40,
    // K_yy/L = K_zz/L = 0.25; the mass here is that of 1.6490 m^3 of fresh water.
    const Scalar m = 998.2 * 1.6490;
    const Tensor3 i =
        RigidBodyProperties::inertiaFromShipRadiiOfGyration(m, 1.019, 7.2786, 0.40, 0.25, 0.25);
    EXPECT_DOUBLE_EQ(i(0, 0), m * (0.40 * 1.019) * (0.40 * 1.019));
    EXPECT_DOUBLE_EQ(i(1, 1), m * (0.25 * 7.2786) * (0.25 * 7.2786));
    EXPECT_DOUBLE_EQ(i(2, 2), m * (0.25 * 7.2786) * (0.25 * 7.2786));
    EXPECT_EQ(i(0, 1), 0);
    const RigidBodyProperties ship(m, Vec3::Zero(), Vec3::Zero(), i, Ref::centreOfGravity);
    EXPECT_DOUBLE_EQ(ship.izz(), i(2, 2));
}

TEST(RigidBodyProperties, MassMatrixHasTheCogCouplingOfEq13)
{
    const Box box;
    const RigidBodyProperties p(box.m, Vec3::Zero(), box.cog(), box.aboutCog(),
                                Ref::centreOfGravity);
    const Matrix6& mm = p.massMatrix();
    EXPECT_EQ((mm - mm.transpose()).cwiseAbs().maxCoeff(), 0.0);
    // Row u of (13): m [u_dot + z_g q_dot - y_g r_dot] -> M(0, 4) = m z_g, M(0, 5) = -m y_g.
    EXPECT_DOUBLE_EQ(mm(0, 4), box.m * box.cog().z());
    EXPECT_DOUBLE_EQ(mm(0, 5), -box.m * box.cog().y());
    EXPECT_DOUBLE_EQ(mm(1, 3), -box.m * box.cog().z());
    EXPECT_DOUBLE_EQ(mm(2, 3), box.m * box.cog().y());
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix6>(mm).eigenvalues().minCoeff(), 0);
}

TEST(RigidBodyProperties, RejectsUnphysicalInput)
{
    const Tensor3 i = Vec3(1, 2, 2.5).asDiagonal();
    const Vec3 o = Vec3::Zero();
    EXPECT_THAT(messageOf([&] { RigidBodyProperties(0, o, o, i, Ref::centreOfGravity); }),
                HasSubstr("mass must be positive"));
    EXPECT_THAT(messageOf([&] { RigidBodyProperties(-2, o, o, i, Ref::centreOfGravity); }),
                HasSubstr("mass must be positive"));
    EXPECT_THAT(messageOf([&] {
                    RigidBodyProperties(std::numeric_limits<Scalar>::quiet_NaN(), o, o, i,
                                        Ref::centreOfGravity);
                }),
                HasSubstr("finite"));
    Tensor3 asymmetric = i;
    asymmetric(0, 1) = 0.1;
    EXPECT_THAT(
        messageOf([&] { RigidBodyProperties(1, o, o, asymmetric, Ref::centreOfGravity); }),
        HasSubstr("symmetric"));
    const Tensor3 negative = Vec3(1, -2, 2.5).asDiagonal();
    EXPECT_THAT(
        messageOf([&] { RigidBodyProperties(1, o, o, negative, Ref::centreOfGravity); }),
        HasSubstr("positive definite"));
    // 1 + 1 < 3: no mass distribution has these principal moments.
    const Tensor3 triangle = Vec3(1, 1, 3).asDiagonal();
    EXPECT_THAT(
        messageOf([&] { RigidBodyProperties(1, o, o, triangle, Ref::centreOfGravity); }),
        HasSubstr("I_1 + I_2 >= I_3"));
    // About O the tensor must exceed the point-mass part of the offset: here
    // m |r_g|^2 = 4 * 1 > I_O,yy = 2, so the tensor about G would not be positive definite.
    EXPECT_THAT(messageOf([&] {
                    RigidBodyProperties(4, o, Vec3(1, 0, 0), i, Ref::centreOfRotation);
                }),
                HasSubstr("given about the centre of rotation"));
    EXPECT_THROW(RigidBodyProperties::inertiaFromRadiiOfGyration(1, Vec3(1, 0, 1)),
                 std::invalid_argument);
    EXPECT_THROW(RigidBodyProperties::inertiaFromShipRadiiOfGyration(1, -1, 7, 0.4, 0.25, 0.25),
                 std::invalid_argument);
}

}  // namespace
}  // namespace keelson
