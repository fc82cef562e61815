#pragma once
#include <string>

namespace keelson {

// What one linear solve achieved. Residuals are normalised as OpenFOAM's are
// (Σ|b − Ax| / Σ(|Ax − A x̄| + |b − A x̄|)), so the figures compare with its logs.
struct SolverPerformance {
    std::string solver;
    std::string field;
    double initialResidual = 0;
    double finalResidual = 0;
    int iterations = 0;
    bool converged = false;
};

}  // namespace keelson
