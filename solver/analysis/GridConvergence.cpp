#include "solver/analysis/GridConvergence.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace keelson {

const char* toString(ConvergenceType type)
{
    switch (type) {
    case ConvergenceType::Monotonic: return "monotonic";
    case ConvergenceType::Oscillatory: return "oscillatory";
    case ConvergenceType::Divergent: return "divergent";
    }
    return "divergent";
}

namespace {

[[noreturn]] void invalid(const std::string& what)
{
    throw std::invalid_argument("gridConvergence: " + what);
}

// Eq. (21) with Celik's q(p) for unequal ratios, by fixed-point iteration from q = 0.
Scalar apparentOrder(Scalar eps21, Scalar eps32, Scalar r21, Scalar r32)
{
    const Scalar logRatio = std::log(std::abs(eps32 / eps21));
    Scalar p = logRatio / std::log(r21);
    if (r21 == r32) return p;
    const Scalar s = eps32 / eps21 > 0 ? 1.0 : -1.0;
    for (int iteration = 0; iteration < 200; ++iteration) {
        const Scalar a = std::pow(r21, p) - s;
        const Scalar b = std::pow(r32, p) - s;
        if (!(a / b > 0)) {
            std::ostringstream m;
            m << "gridConvergence: the order iteration reached p = " << p
              << ", where q(p) = ln((r21^p - s) / (r32^p - s)) is undefined";
            throw std::runtime_error(m.str());
        }
        const Scalar next = (logRatio + std::log(a / b)) / std::log(r21);
        if (std::abs(next - p) <= 1e-13 * std::max(1.0, std::abs(next))) return next;
        p = next;
    }
    std::ostringstream m;
    m << "gridConvergence: the iteration for the order p did not converge (last p = " << p
      << ", r21 = " << r21 << ", r32 = " << r32 << ")";
    throw std::runtime_error(m.str());
}

}  // namespace

GridConvergenceResult gridConvergence(Scalar fine, Scalar medium, Scalar coarse,
                                      Scalar refinementRatio, Scalar safetyFactor)
{
    return gridConvergence(fine, medium, coarse, refinementRatio, refinementRatio, safetyFactor);
}

GridConvergenceResult gridConvergence(Scalar fine, Scalar medium, Scalar coarse, Scalar r21,
                                      Scalar r32, Scalar safetyFactor)
{
    if (!std::isfinite(fine) || !std::isfinite(medium) || !std::isfinite(coarse)) {
        invalid("the three solutions must be finite numbers");
    }
    if (!std::isfinite(r21) || !std::isfinite(r32) || !(r21 > 1) || !(r32 > 1)) {
        std::ostringstream s;
        s << "the refinement ratios must exceed 1 (coarse h / fine h), got r21 = " << r21
          << ", r32 = " << r32;
        invalid(s.str());
    }
    if (!std::isfinite(safetyFactor) || !(safetyFactor > 0)) {
        std::ostringstream s;
        s << "the safety factor F_s must be positive, got " << safetyFactor;
        invalid(s.str());
    }
    GridConvergenceResult result;
    result.fine = fine;
    result.medium = medium;
    result.coarse = coarse;
    result.refinementRatio21 = r21;
    result.refinementRatio32 = r32;
    result.safetyFactor = safetyFactor;
    result.epsilon21 = medium - fine;   // eq. (19)
    result.epsilon32 = coarse - medium;
    if (result.epsilon32 == 0) {
        invalid("the medium and coarse solutions are equal, so R_C = eps21 / eps32 is undefined");
    }
    if (result.epsilon21 == 0) {
        invalid("the fine and medium solutions are equal, so the order p = ln|eps32 / eps21| / "
                "ln r is undefined (grid-independent to the digits given?)");
    }
    result.convergenceRatio = result.epsilon21 / result.epsilon32;  // eq. (20)
    if (result.convergenceRatio < 0) {
        result.type = ConvergenceType::Oscillatory;
    } else if (result.convergenceRatio < 1) {
        result.type = ConvergenceType::Monotonic;
    } else {
        result.type = ConvergenceType::Divergent;
    }
    result.order = apparentOrder(result.epsilon21, result.epsilon32, r21, r32);

    if (fine != 0) result.approximateRelativeError = std::abs((fine - medium) / fine);  // (23)
    if (result.order > 0) {
        const Scalar rp = std::pow(r21, result.order);
        const Scalar extrapolated = (rp * fine - medium) / (rp - 1.0);  // eq. (22)
        result.extrapolated = extrapolated;
        if (extrapolated != 0) {
            result.extrapolatedRelativeError = std::abs((extrapolated - fine) / extrapolated);
        }
        if (result.approximateRelativeError) {
            result.gciFine = safetyFactor * *result.approximateRelativeError / (rp - 1.0);  // (24)
        }
    }
    return result;
}

}  // namespace keelson
