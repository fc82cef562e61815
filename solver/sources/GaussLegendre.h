#pragma once
// Gauss-Legendre quadrature on [a, b]: n nodes integrate polynomials of degree 2n - 1
// exactly. Used by the actuator disk's volume quadrature (ActuatorDiskDistribution) and
// by its tests to check the normalisations A_x, A_theta (reference eqs. 17-18).

#include "solver/core/Types.h"

namespace keelson {

struct QuadratureRule {
    ScalarList nodes;
    ScalarList weights;
};

// n >= 1 nodes on [lower, upper] (lower < upper). Nodes are found by Newton iteration on
// the Legendre polynomial P_n to machine precision; throws std::invalid_argument for n < 1
// or an empty interval.
QuadratureRule gaussLegendre(int n, Scalar lower = -1.0, Scalar upper = 1.0);

// Composite rule: `panels` equal sub-intervals of [lower, upper], `nodesPerPanel` Gauss
// nodes on each, ordered from lower to upper.
QuadratureRule compositeGaussLegendre(int panels, int nodesPerPanel, Scalar lower,
                                      Scalar upper);

}  // namespace keelson
