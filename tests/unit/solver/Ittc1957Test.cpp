// ITTC-1957 friction line, resistance coefficients and similarity numbers (reference
// eq. 25 and the KCS resistance case).
#include <cmath>

#include <gtest/gtest.h>

#include "solver/analysis/Ittc1957.h"

namespace keelson {
namespace {

// Hand values from ../shared/validation/analytic-checks.md, to their printed five digits.
TEST(Ittc1957, FrictionLineAgainstHandValues)
{
    EXPECT_NEAR(ittc1957FrictionCoefficient(1.4e7), 2.8320e-3, 0.5e-7);  // KCS, Fr 0.26
    EXPECT_NEAR(ittc1957FrictionCoefficient(1.26e7), 2.8831e-3, 0.5e-7);
    EXPECT_NEAR(ittc1957FrictionCoefficient(9.145e6), 3.0471e-3, 0.5e-7);
    // log10 1e7 - 2 = 5, 0.075 / 25 = 0.003 exactly (up to the rounding of log10).
    EXPECT_NEAR(ittc1957FrictionCoefficient(1e7), 3.0e-3, 1e-15);
}

TEST(Ittc1957, FrictionLineFallsWithReynoldsNumber)
{
    Scalar previous = ittc1957FrictionCoefficient(1e5);
    for (Scalar re = 2e5; re < 1e10; re *= 2) {
        const Scalar cf = ittc1957FrictionCoefficient(re);
        EXPECT_LT(cf, previous) << "Re " << re;
        previous = cf;
    }
    EXPECT_THROW(ittc1957FrictionCoefficient(100.0), std::invalid_argument);
    EXPECT_THROW(ittc1957FrictionCoefficient(-1.0), std::invalid_argument);
    EXPECT_THROW(ittc1957FrictionCoefficient(std::nan("")), std::invalid_argument);
}

TEST(Ittc1957, KcsSimilarityNumbers)
{
    // KCS model: U = 2.196 m/s, L_pp = 7.2786 m: Fr 0.26 (reference study, Cases).
    EXPECT_NEAR(froudeNumber(2.196, 7.2786, 9.81), 0.2599, 0.5e-4);
    // Re = U L / nu; with nu = 1.1417e-6 m^2/s this is the study's 1.4e7.
    EXPECT_NEAR(reynoldsNumber(2.196, 7.2786, 1.1417e-6) / 1.4e7, 1.0, 1e-4);
    EXPECT_THROW(froudeNumber(2.0, 0.0, 9.81), std::invalid_argument);
    EXPECT_THROW(reynoldsNumber(2.0, 7.0, 0.0), std::invalid_argument);
}

TEST(Ittc1957, ResistanceCoefficientsOfTheKcsCase)
{
    // The experimental C_T = 3.56e-3 at U = 2.196 m/s, S_w0 = 9.5441 m^2, rho = 998.2 kg/m^3
    // corresponds to X_T = C_T (1/2 rho U^2 S_w0) = 81.78 N; eq. (25) must return C_T.
    const Scalar rho = 998.2;
    const Scalar dynamicPressureArea = 0.5 * rho * 2.196 * 2.196 * 9.5441;
    EXPECT_NEAR(dynamicPressureArea * 3.56e-3, 81.78, 0.005);  // the hand value above
    const Scalar ct = resistanceCoefficient(81.78, rho, 2.196, 9.5441);
    EXPECT_NEAR(ct, 3.56e-3, 0.5e-6);
    const Scalar cp = pressureResistanceCoefficient(ct, ittc1957FrictionCoefficient(1.4e7));
    EXPECT_NEAR(cp, 3.56e-3 - 2.832e-3, 0.5e-6);
    EXPECT_THROW(resistanceCoefficient(1.0, rho, 0.0, 9.5), std::invalid_argument);
    EXPECT_THROW(resistanceCoefficient(1.0, rho, 2.0, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace keelson
