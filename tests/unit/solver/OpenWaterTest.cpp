// Open-water coefficients (reference eqs. 26-27), hull force coefficients (eq. 28), the
// open-water table and the propeller loading of an actuator disk.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "solver/analysis/OpenWater.h"
#include "solver/sources/OpenWaterTable.h"
#include "solver/sources/PropellerLoading.h"

namespace keelson {
namespace {

// KVLCC2 oblique towing at drift 4 deg (reference, Table 11): U = 0.76 m/s, n = 17.95 rps,
// KP458 D = 0.090 m, T = 4.321 N, Q = 0.0872 N m; rho = 998.2 kg/m^3. Hand values (computed
// separately): J 0.470443, K_T 0.204771, K_Q 0.0459153, eta_0 0.333916.
TEST(OpenWater, CoefficientsAgainstHandValues)
{
    const Scalar rho = 998.2;
    EXPECT_NEAR(advanceRatio(0.76, 17.95, 0.090), 0.470443, 0.5e-6);
    EXPECT_NEAR(thrustCoefficient(4.321, rho, 17.95, 0.090), 0.204771, 0.5e-6);
    EXPECT_NEAR(torqueCoefficient(0.0872, rho, 17.95, 0.090), 0.0459153, 0.5e-7);
    EXPECT_NEAR(openWaterEfficiency(0.470443, 0.204771, 0.0459153), 0.333916, 1e-6);
    const Scalar kt = thrustCoefficient(4.321, rho, 17.95, 0.09);
    const Scalar kq = torqueCoefficient(0.0872, rho, 17.95, 0.09);
    EXPECT_NEAR(thrustFromCoefficient(kt, rho, 17.95, 0.09), 4.321, 1e-13);
    EXPECT_NEAR(torqueFromCoefficient(kq, rho, 17.95, 0.09), 0.0872, 1e-15);
    EXPECT_THROW(advanceRatio(1.0, 0.0, 0.09), std::invalid_argument);
    EXPECT_THROW(thrustCoefficient(1.0, rho, 17.95, 0.0), std::invalid_argument);
    EXPECT_THROW(torqueCoefficient(1.0, -1.0, 17.95, 0.09), std::invalid_argument);
    EXPECT_THROW(openWaterEfficiency(0.5, 0.2, 0.0), std::invalid_argument);
}

// KVLCC2 model: L_pp 5.5172 m, T_d 0.3586 m; U = 0.76 m/s; X = -20 N, Y = 15 N, N = -7.5 N m.
// Hand values: X' -0.0350660, Y' 0.0262995, N' -0.00238341.
TEST(OpenWater, HullForceCoefficientsAgainstHandValues)
{
    const HullForceCoefficients c =
        hullForceCoefficients(-20.0, 15.0, -7.5, 998.2, 5.5172, 0.3586, 0.76);
    EXPECT_NEAR(c.surge, -0.0350660, 0.5e-7);
    EXPECT_NEAR(c.sway, 0.0262995, 0.5e-7);
    EXPECT_NEAR(c.yaw, -0.00238341, 0.5e-8);
    EXPECT_THROW(hullForceCoefficients(1, 1, 1, 998.2, 5.5, 0.36, 0.0), std::invalid_argument);
}

OpenWaterTable exampleTable(bool extrapolate = false)
{
    return OpenWaterTable({0.1, 0.3, 0.5, 0.7}, {0.30, 0.24, 0.17, 0.09},
                          {0.040, 0.034, 0.027, 0.018}, extrapolate);
}

TEST(OpenWaterTable, InterpolatesLinearly)
{
    const OpenWaterTable table = exampleTable();
    EXPECT_DOUBLE_EQ(table.thrustCoefficient(0.3), 0.24);  // rows are returned as given
    EXPECT_DOUBLE_EQ(table.torqueCoefficient(0.7), 0.018);
    EXPECT_DOUBLE_EQ(table.thrustCoefficient(0.1), 0.30);
    EXPECT_NEAR(table.thrustCoefficient(0.4), 0.205, 1e-15);
    EXPECT_NEAR(table.torqueCoefficient(0.4), 0.0305, 1e-15);
    EXPECT_NEAR(table.thrustCoefficient(0.65), 0.17 + 0.75 * (0.09 - 0.17), 1e-15);
}

TEST(OpenWaterTable, OutOfRangeIsAnErrorUnlessExtrapolationIsEnabled)
{
    const OpenWaterTable table = exampleTable();
    EXPECT_THROW(table.thrustCoefficient(0.8), std::out_of_range);
    EXPECT_THROW(table.torqueCoefficient(0.0999), std::out_of_range);
    try {
        table.thrustCoefficient(0.85);
        FAIL() << "expected std::out_of_range";
    } catch (const std::out_of_range& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("J = 0.85"), std::string::npos) << message;
        EXPECT_NE(message.find("[0.1, 0.7]"), std::string::npos) << message;
    }
    const OpenWaterTable extended = exampleTable(true);
    EXPECT_NEAR(extended.thrustCoefficient(0.8), 0.05, 1e-15);  // end segment continued
    EXPECT_NEAR(extended.thrustCoefficient(0.0), 0.33, 1e-15);
}

TEST(OpenWaterTable, RejectsBadTables)
{
    EXPECT_THROW(OpenWaterTable({0.1, 0.3, 0.3}, {0.3, 0.2, 0.1}, {0.04, 0.03, 0.02}),
                 std::invalid_argument);  // J not strictly increasing
    EXPECT_THROW(OpenWaterTable({0.3, 0.1}, {0.3, 0.2}, {0.04, 0.03}), std::invalid_argument);
    EXPECT_THROW(OpenWaterTable({0.1, 0.3}, {0.3}, {0.04, 0.03}), std::invalid_argument);
    EXPECT_THROW(OpenWaterTable({0.1}, {0.3}, {0.04}), std::invalid_argument);
    EXPECT_THROW(OpenWaterTable({0.1, std::nan("")}, {0.3, 0.2}, {0.04, 0.03}),
                 std::invalid_argument);
}

TEST(PropellerLoading, PrescribedOrFromTheOpenWaterCurves)
{
    const PropellerLoading fixed = PropellerLoading::prescribed(4.321, 0.0872);
    EXPECT_TRUE(fixed.isPrescribed());
    const PropellerLoad a = fixed.load(123.0);
    EXPECT_EQ(a.thrust, 4.321);
    EXPECT_EQ(a.torque, 0.0872);
    EXPECT_FALSE(a.advanceRatio.has_value());

    const Scalar rho = 998.2;
    const Scalar n = 17.95;
    const Scalar d = 0.090;
    const PropellerLoading curves = PropellerLoading::fromOpenWater(exampleTable(), d, n, rho);
    EXPECT_FALSE(curves.isPrescribed());
    // U_a = 0.4 n D gives J = 0.4, K_T 0.205, K_Q 0.0305 (eqs. 26-27 inverted).
    const PropellerLoad b = curves.load(0.4 * n * d);
    EXPECT_NEAR(*b.advanceRatio, 0.4, 1e-15);
    EXPECT_NEAR(b.thrust, rho * n * n * std::pow(d, 4) * 0.205, 1e-12);
    EXPECT_NEAR(b.torque, rho * n * n * std::pow(d, 5) * 0.0305, 1e-13);
    EXPECT_THROW(curves.load(0.9 * n * d), std::out_of_range);
    EXPECT_THROW(PropellerLoading::fromOpenWater(exampleTable(), d, 0.0, rho),
                 std::invalid_argument);
    EXPECT_THROW(PropellerLoading::prescribed(std::nan(""), 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace keelson
