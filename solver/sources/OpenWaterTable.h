#pragma once
// A propeller's open-water curves K_T(J), K_Q(J) as a table (reference eqs. 26-27:
// J = U_a / (n D), K_T = T / (rho n^2 D^4), K_Q = Q / (rho n^2 D^5)), linearly
// interpolated. Used to load an actuator disk from the flow it sees.

#include <string>

#include "solver/core/Types.h"

namespace keelson {

class OpenWaterTable {
public:
    // J strictly increasing, at least two rows, all entries finite; K_T, K_Q the same length.
    // Throws std::invalid_argument naming the offending row otherwise. With
    // `allowExtrapolation` the end segments are extended linearly beyond the table.
    OpenWaterTable(ScalarList advanceRatio, ScalarList thrustCoefficient,
                   ScalarList torqueCoefficient, bool allowExtrapolation = false);

    // K_T(J), K_Q(J). Outside [J_min, J_max] without extrapolation: std::out_of_range
    // naming J and the table range.
    Scalar thrustCoefficient(Scalar advanceRatio) const;
    Scalar torqueCoefficient(Scalar advanceRatio) const;

    Scalar minAdvanceRatio() const { return advanceRatio_.front(); }
    Scalar maxAdvanceRatio() const { return advanceRatio_.back(); }
    bool extrapolationAllowed() const { return allowExtrapolation_; }
    const ScalarList& advanceRatios() const { return advanceRatio_; }
    const ScalarList& thrustCoefficients() const { return thrustCoefficient_; }
    const ScalarList& torqueCoefficients() const { return torqueCoefficient_; }

private:
    Scalar interpolate(const ScalarList& values, Scalar advanceRatio, const char* what) const;

    ScalarList advanceRatio_;
    ScalarList thrustCoefficient_;
    ScalarList torqueCoefficient_;
    bool allowExtrapolation_ = false;
};

}  // namespace keelson
