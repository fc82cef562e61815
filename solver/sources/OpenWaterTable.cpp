#include "solver/sources/OpenWaterTable.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace keelson {

OpenWaterTable::OpenWaterTable(ScalarList advanceRatio, ScalarList thrustCoefficient,
                               ScalarList torqueCoefficient, bool allowExtrapolation)
    : advanceRatio_(std::move(advanceRatio)),
      thrustCoefficient_(std::move(thrustCoefficient)),
      torqueCoefficient_(std::move(torqueCoefficient)),
      allowExtrapolation_(allowExtrapolation)
{
    auto fail = [](const std::string& what) {
        throw std::invalid_argument("OpenWaterTable: " + what);
    };
    if (thrustCoefficient_.size() != advanceRatio_.size() ||
        torqueCoefficient_.size() != advanceRatio_.size()) {
        std::ostringstream s;
        s << "J, K_T and K_Q must have the same length, got " << advanceRatio_.size() << ", "
          << thrustCoefficient_.size() << " and " << torqueCoefficient_.size();
        fail(s.str());
    }
    if (advanceRatio_.size() < 2) {
        fail("at least two rows are needed to interpolate, got " +
             std::to_string(advanceRatio_.size()));
    }
    for (std::size_t i = 0; i < advanceRatio_.size(); ++i) {
        if (!std::isfinite(advanceRatio_[i]) || !std::isfinite(thrustCoefficient_[i]) ||
            !std::isfinite(torqueCoefficient_[i])) {
            fail("row " + std::to_string(i) + " contains a non-finite number");
        }
        if (i > 0 && !(advanceRatio_[i] > advanceRatio_[i - 1])) {
            std::ostringstream s;
            s << "J must be strictly increasing, but row " << i << " has J = " << advanceRatio_[i]
              << " after J = " << advanceRatio_[i - 1];
            fail(s.str());
        }
    }
}

Scalar OpenWaterTable::interpolate(const ScalarList& values, Scalar advanceRatio,
                                   const char* what) const
{
    if (!std::isfinite(advanceRatio)) {
        throw std::invalid_argument(std::string("OpenWaterTable: ") + what +
                                    " asked at a non-finite advance ratio J");
    }
    const Scalar jMin = advanceRatio_.front();
    const Scalar jMax = advanceRatio_.back();
    if (!allowExtrapolation_ && (advanceRatio < jMin || advanceRatio > jMax)) {
        std::ostringstream s;
        s << "OpenWaterTable: " << what << " asked at J = " << advanceRatio
          << ", outside the table's range [" << jMin << ", " << jMax
          << "]; extend the table or enable extrapolation";
        throw std::out_of_range(s.str());
    }
    // Segment i spans [J_i, J_{i+1}]; the end segments also serve extrapolation.
    const auto upper = std::upper_bound(advanceRatio_.begin(), advanceRatio_.end(), advanceRatio);
    const std::size_t i = std::clamp<std::size_t>(
        static_cast<std::size_t>(upper - advanceRatio_.begin()), 1, advanceRatio_.size() - 1) - 1;
    const Scalar t = (advanceRatio - advanceRatio_[i]) / (advanceRatio_[i + 1] - advanceRatio_[i]);
    return values[i] + t * (values[i + 1] - values[i]);
}

Scalar OpenWaterTable::thrustCoefficient(Scalar advanceRatio) const
{
    return interpolate(thrustCoefficient_, advanceRatio, "K_T");
}

Scalar OpenWaterTable::torqueCoefficient(Scalar advanceRatio) const
{
    return interpolate(torqueCoefficient_, advanceRatio, "K_Q");
}

}  // namespace keelson
