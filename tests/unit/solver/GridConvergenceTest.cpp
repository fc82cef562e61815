// Grid-convergence study (reference eqs. 19-24, Celik et al. 2008).
#include <cmath>

#include <gtest/gtest.h>

#include "solver/analysis/GridConvergence.h"

namespace keelson {
namespace {

// Table 3 of the reference study prints C_T = 3.554, 3.539, 3.513 (x1e-3) on grids 1-3
// with r = sqrt(2). From these printed digits the formulas give R_C 0.5769, p_C 1.5871,
// C_ext 3.5745e-3, e_a 0.4221 %, e_ext 0.5722 %, GCI 0.7194 % (reference-study.md). The
// tolerances are half a unit in the last printed digit.
TEST(GridConvergence, KcsResistanceFromThePrintedDigits)
{
    const GridConvergenceResult g =
        gridConvergence(3.554e-3, 3.539e-3, 3.513e-3, std::sqrt(2.0));
    EXPECT_EQ(g.type, ConvergenceType::Monotonic);
    EXPECT_STREQ(toString(g.type), "monotonic");
    EXPECT_EQ(g.safetyFactor, 1.25);
    EXPECT_NEAR(g.epsilon21, -0.015e-3, 1e-15);
    EXPECT_NEAR(g.epsilon32, -0.026e-3, 1e-15);
    EXPECT_NEAR(g.convergenceRatio, 0.5769, 0.5e-4);
    EXPECT_NEAR(g.order, 1.5871, 0.5e-4);
    ASSERT_TRUE(g.extrapolated && g.approximateRelativeError && g.extrapolatedRelativeError &&
                g.gciFine);
    EXPECT_NEAR(*g.extrapolated, 3.5745e-3, 0.5e-7);
    EXPECT_NEAR(100 * *g.approximateRelativeError, 0.4221, 0.5e-4);
    EXPECT_NEAR(100 * *g.extrapolatedRelativeError, 0.5722, 0.5e-4);
    EXPECT_NEAR(100 * *g.gciFine, 0.7194, 0.5e-4);
}

TEST(GridConvergence, SafetyFactorIsAParameter)
{
    const GridConvergenceResult a = gridConvergence(3.554e-3, 3.539e-3, 3.513e-3, std::sqrt(2.0));
    const GridConvergenceResult b =
        gridConvergence(3.554e-3, 3.539e-3, 3.513e-3, std::sqrt(2.0), 3.0);
    EXPECT_EQ(b.safetyFactor, 3.0);
    // GCI is proportional to F_s (eq. 24); nothing else depends on it.
    EXPECT_NEAR(*b.gciFine / *a.gciFine, 3.0 / 1.25, 1e-14);
    EXPECT_EQ(*b.extrapolated, *a.extrapolated);
}

// A solution C(h) = C_0 + a h^p with p = 2 on grids h = 1, 1.5, 1.95 (r21 = 1.5, r32 = 1.3):
// Celik's iteration must recover p and C_0 to round-off.
TEST(GridConvergence, UnequalRatiosRecoverTheOrderOfASyntheticSolution)
{
    auto c = [](Scalar h) { return 2.0 + 0.1 * h * h; };
    const GridConvergenceResult g = gridConvergence(c(1.0), c(1.5), c(1.95), 1.5, 1.3, 1.25);
    EXPECT_EQ(g.type, ConvergenceType::Monotonic);
    EXPECT_NEAR(g.order, 2.0, 1e-10);
    ASSERT_TRUE(g.extrapolated);
    EXPECT_NEAR(*g.extrapolated, 2.0, 1e-10);
    // Equal ratios: the one-step formula gives the same order directly.
    const GridConvergenceResult e = gridConvergence(c(1.0), c(1.5), c(2.25), 1.5);
    EXPECT_NEAR(e.order, 2.0, 1e-12);
    EXPECT_NEAR(*e.extrapolated, 2.0, 1e-12);
}

TEST(GridConvergence, ClassifiesOscillatoryAndDivergentStudies)
{
    // eps21 = 0.1, eps32 = -0.2: R_C = -0.5, oscillating but shrinking, so p > 0.
    const GridConvergenceResult oscillatory = gridConvergence(1.0, 1.1, 0.9, 2.0);
    EXPECT_EQ(oscillatory.type, ConvergenceType::Oscillatory);
    EXPECT_NEAR(oscillatory.convergenceRatio, -0.5, 1e-12);
    EXPECT_NEAR(oscillatory.order, 1.0, 1e-12);  // ln 2 / ln 2
    EXPECT_TRUE(oscillatory.gciFine.has_value());

    // eps21 = 0.1, eps32 = 0.05: the differences grow with refinement.
    const GridConvergenceResult divergent = gridConvergence(1.0, 1.1, 1.15, 2.0);
    EXPECT_EQ(divergent.type, ConvergenceType::Divergent);
    EXPECT_NEAR(divergent.convergenceRatio, 2.0, 1e-12);
    EXPECT_LT(divergent.order, 0.0);
    EXPECT_FALSE(divergent.extrapolated.has_value());
    EXPECT_FALSE(divergent.gciFine.has_value());
    EXPECT_TRUE(divergent.approximateRelativeError.has_value());
}

TEST(GridConvergence, RejectsDegenerateInput)
{
    EXPECT_THROW(gridConvergence(1.0, 1.1, 1.1, 2.0), std::invalid_argument);  // eps32 = 0
    EXPECT_THROW(gridConvergence(1.0, 1.0, 1.1, 2.0), std::invalid_argument);  // eps21 = 0
    EXPECT_THROW(gridConvergence(1.0, 1.1, 1.3, 1.0), std::invalid_argument);  // r = 1
    EXPECT_THROW(gridConvergence(1.0, 1.1, 1.3, 2.0, 0.0), std::invalid_argument);
    EXPECT_THROW(gridConvergence(1.0, std::nan(""), 1.3, 2.0), std::invalid_argument);
    EXPECT_THROW(gridConvergence(1.0, 1.1, 1.3, std::nan("")), std::invalid_argument);
    // C1 = 0: the relative errors are undefined but the rest is reported.
    const GridConvergenceResult zero = gridConvergence(0.0, 0.1, 0.3, 2.0);
    EXPECT_FALSE(zero.approximateRelativeError.has_value());
    EXPECT_FALSE(zero.gciFine.has_value());
    EXPECT_TRUE(zero.extrapolated.has_value());
}

}  // namespace
}  // namespace keelson
