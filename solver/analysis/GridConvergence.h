#pragma once
// Grid-convergence study from three solutions on systematically refined grids
// (reference eqs. 19-24; Celik et al. 2008, "Procedure for estimation and reporting of
// uncertainty due to discretization in CFD applications", J. Fluids Eng. 130, 078001).
// Grid 1 is the finest, 3 the coarsest; r21 = h2/h1, r32 = h3/h2 > 1.
//   eps21 = C2 - C1, eps32 = C3 - C2                                   (19)
//   R_C = eps21 / eps32: 0 < R_C < 1 monotonic convergence, R_C < 0 oscillatory,
//         R_C >= 1 divergent                                           (20)
//   p_C = (ln|eps32 / eps21| + q(p)) / ln r21,
//         q(p) = ln((r21^p - s) / (r32^p - s)), s = sign(eps32 / eps21)
//         (q = 0 for a constant ratio, which is eq. 21)                (21)
//   C_ext = (r21^p C1 - C2) / (r21^p - 1)                              (22)
//   e_a = |(C1 - C2) / C1|,  e_ext = |(C_ext - C1) / C_ext|             (23)
//   GCI_fine = F_s e_a / (r21^p - 1), F_s = 1.25 for three grids         (24)
// Celik wraps p in an absolute value; here p keeps its sign, so a divergent study shows
// p < 0, and the extrapolated quantities are reported only when p > 0.

#include <optional>

#include "solver/core/Types.h"

namespace keelson {

enum class ConvergenceType { Monotonic, Oscillatory, Divergent };

const char* toString(ConvergenceType type);

struct GridConvergenceResult {
    Scalar fine = 0;    // C1
    Scalar medium = 0;  // C2
    Scalar coarse = 0;  // C3
    Scalar refinementRatio21 = 0;
    Scalar refinementRatio32 = 0;
    Scalar safetyFactor = 0;  // F_s used for the GCI
    Scalar epsilon21 = 0;
    Scalar epsilon32 = 0;
    Scalar convergenceRatio = 0;  // R_C
    ConvergenceType type = ConvergenceType::Monotonic;
    Scalar order = 0;  // apparent order p_C
    // Only when p_C > 0 (the differences shrink with refinement):
    std::optional<Scalar> extrapolated;               // C_ext
    std::optional<Scalar> extrapolatedRelativeError;  // e_ext (needs C_ext != 0)
    std::optional<Scalar> gciFine;                    // GCI_fine (needs C1 != 0)
    // e_a, whenever C1 != 0.
    std::optional<Scalar> approximateRelativeError;
};

// Constant refinement ratio r (> 1) between the grids.
GridConvergenceResult gridConvergence(Scalar fine, Scalar medium, Scalar coarse,
                                      Scalar refinementRatio, Scalar safetyFactor = 1.25);
// Different ratios r21, r32 (> 1): p from Celik's fixed-point iteration. Throws
// std::invalid_argument for ratios <= 1, F_s <= 0, non-finite values, or when
// eps21 or eps32 is zero (R_C or p_C undefined); std::runtime_error if the iteration for p
// does not converge.
GridConvergenceResult gridConvergence(Scalar fine, Scalar medium, Scalar coarse,
                                      Scalar refinementRatio21, Scalar refinementRatio32,
                                      Scalar safetyFactor);

}  // namespace keelson
