// Gauss-Legendre rules used by the actuator disk's quadrature: exact for polynomials of
// degree 2n - 1 (and not 2n), known nodes, composite rules.
#include <cmath>

#include <gtest/gtest.h>

#include "solver/sources/GaussLegendre.h"

namespace keelson {
namespace {

Scalar integrate(const QuadratureRule& rule, int power)
{
    Scalar sum = 0;
    for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
        sum += rule.weights[i] * std::pow(rule.nodes[i], power);
    }
    return sum;
}

// int_a^b x^k dx.
Scalar exactMoment(Scalar a, Scalar b, int k)
{
    return (std::pow(b, k + 1) - std::pow(a, k + 1)) / (k + 1);
}

TEST(GaussLegendre, ExactToDegreeTwoNMinusOne)
{
    const Scalar a = -0.3;
    const Scalar b = 1.7;
    for (int n : {1, 2, 3, 5, 8, 13, 20, 40}) {
        const QuadratureRule rule = gaussLegendre(n, a, b);
        ASSERT_EQ(rule.nodes.size(), static_cast<std::size_t>(n));
        for (int k = 0; k <= 2 * n - 1; ++k) {
            // Round-off of sums of terms up to 1.7^k: relative 1e-13.
            EXPECT_NEAR(integrate(rule, k), exactMoment(a, b, k),
                        1e-13 * std::pow(1.7, k) * (b - a))
                << "n " << n << " degree " << k;
        }
        for (std::size_t i = 1; i < rule.nodes.size(); ++i) {
            EXPECT_LT(rule.nodes[i - 1], rule.nodes[i]);
        }
    }
}

// Degree 2n is not exact: on [-1, 1] the error of x^(2n) is the Gauss remainder
// 2^(2n+1) (n!)^4 / ((2n + 1) ((2n)!)^2) (Abramowitz & Stegun 25.4.29 with f^(2n) = (2n)!).
TEST(GaussLegendre, ErrorForDegreeTwoNIsTheGaussRemainder)
{
    for (int n = 1; n <= 8; ++n) {
        const Scalar remainder = std::pow(2.0, 2 * n + 1) * std::pow(std::tgamma(n + 1.0), 4) /
                                 ((2 * n + 1) * std::pow(std::tgamma(2 * n + 1.0), 2));
        const Scalar error = exactMoment(-1, 1, 2 * n) - integrate(gaussLegendre(n), 2 * n);
        EXPECT_NEAR(error / remainder, 1.0, 1e-9) << "n " << n;
    }
}

TEST(GaussLegendre, KnownNodes)
{
    const QuadratureRule two = gaussLegendre(2);
    EXPECT_NEAR(two.nodes[0], -1.0 / std::sqrt(3.0), 1e-15);
    EXPECT_NEAR(two.nodes[1], 1.0 / std::sqrt(3.0), 1e-15);
    EXPECT_NEAR(two.weights[0], 1.0, 1e-15);
    const QuadratureRule three = gaussLegendre(3);
    EXPECT_NEAR(three.nodes[2], std::sqrt(0.6), 1e-15);
    EXPECT_NEAR(three.weights[1], 8.0 / 9.0, 1e-15);
    EXPECT_EQ(three.nodes[1], 0.0);
}

TEST(GaussLegendre, CompositeRuleAndErrors)
{
    const QuadratureRule rule = compositeGaussLegendre(7, 2, 0.5, 2.0);
    ASSERT_EQ(rule.nodes.size(), 14u);
    // Exact for cubics on each panel, hence on the whole interval.
    EXPECT_NEAR(integrate(rule, 3), exactMoment(0.5, 2.0, 3), 1e-14);
    EXPECT_THROW(gaussLegendre(0), std::invalid_argument);
    EXPECT_THROW(gaussLegendre(3, 1.0, 1.0), std::invalid_argument);
    EXPECT_THROW(compositeGaussLegendre(0, 2, 0.0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace keelson
