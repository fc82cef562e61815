#include "solver/sources/GaussLegendre.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace keelson {

namespace {

// P_n(x) and its derivative by the three-term recurrence
// (k + 1) P_{k+1} = (2k + 1) x P_k - k P_{k-1}.
void legendre(int n, Scalar x, Scalar& value, Scalar& derivative)
{
    Scalar previous = 1.0;
    Scalar current = x;
    for (int k = 1; k < n; ++k) {
        const Scalar next = ((2 * k + 1) * x * current - k * previous) / (k + 1);
        previous = current;
        current = next;
    }
    value = current;
    // P_n' = n (x P_n - P_{n-1}) / (x^2 - 1); nodes are interior, so x^2 < 1.
    derivative = n * (x * current - previous) / (x * x - 1.0);
}

}  // namespace

QuadratureRule gaussLegendre(int n, Scalar lower, Scalar upper)
{
    if (n < 1) {
        throw std::invalid_argument("gaussLegendre: the number of nodes must be at least 1, got " +
                                    std::to_string(n));
    }
    if (!(upper > lower)) {
        throw std::invalid_argument("gaussLegendre: the interval [" + std::to_string(lower) +
                                    ", " + std::to_string(upper) + "] is empty");
    }
    QuadratureRule rule;
    rule.nodes.resize(n);
    rule.weights.resize(n);
    const Scalar halfLength = 0.5 * (upper - lower);
    const Scalar midpoint = 0.5 * (upper + lower);
    if (n == 1) {
        rule.nodes[0] = midpoint;
        rule.weights[0] = 2.0 * halfLength;
        return rule;
    }
    const int nPairs = (n + 1) / 2;
    for (int i = 0; i < nPairs; ++i) {
        // Tricomi's estimate of the i-th largest root, then Newton to convergence.
        Scalar x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
        Scalar value = 0;
        Scalar derivative = 1;
        for (int iteration = 0; iteration < 100; ++iteration) {
            legendre(n, x, value, derivative);
            const Scalar step = value / derivative;
            x -= step;
            if (std::abs(step) <= 1e-16) break;
        }
        legendre(n, x, value, derivative);
        const Scalar weight = 2.0 / ((1.0 - x * x) * derivative * derivative);
        rule.nodes[i] = midpoint - halfLength * x;
        rule.nodes[n - 1 - i] = midpoint + halfLength * x;
        rule.weights[i] = halfLength * weight;
        rule.weights[n - 1 - i] = halfLength * weight;
    }
    if (n % 2 == 1) rule.nodes[n / 2] = midpoint;
    return rule;
}

QuadratureRule compositeGaussLegendre(int panels, int nodesPerPanel, Scalar lower,
                                      Scalar upper)
{
    if (panels < 1) {
        throw std::invalid_argument(
            "compositeGaussLegendre: the number of panels must be at least 1, got " +
            std::to_string(panels));
    }
    const QuadratureRule reference = gaussLegendre(nodesPerPanel, 0.0, 1.0);
    const Scalar width = (upper - lower) / panels;
    QuadratureRule rule;
    rule.nodes.reserve(static_cast<std::size_t>(panels) * nodesPerPanel);
    rule.weights.reserve(rule.nodes.capacity());
    for (int p = 0; p < panels; ++p) {
        const Scalar start = lower + p * width;
        for (int i = 0; i < nodesPerPanel; ++i) {
            rule.nodes.push_back(start + width * reference.nodes[i]);
            rule.weights.push_back(width * reference.weights[i]);
        }
    }
    return rule;
}

}  // namespace keelson
