#pragma once
// Resistance analysis of a towing test: Froude and Reynolds numbers, the total
// resistance coefficient (reference eq. 25), the ITTC-1957 model-ship correlation line
// and the pressure (residual) part:
//   Fr = U / sqrt(g L),  Re = U L / nu,
//   C_T = X_T / (1/2 rho U^2 S_w0),
//   C_F = 0.075 / (log10 Re - 2)^2     (ITTC 1957; Re > 100, where log10 Re > 2),
//   C_P = C_T - C_F.
// Throws std::invalid_argument for non-positive speeds, lengths, viscosities, densities,
// areas or g, and for Re <= 100 where the ITTC line is singular.

#include "solver/core/Types.h"

namespace keelson {

Scalar froudeNumber(Scalar speed, Scalar length, Scalar gravity);
Scalar reynoldsNumber(Scalar speed, Scalar length, Scalar kinematicViscosity);

// Eq. (25); also the frictional coefficient when given the frictional force.
Scalar resistanceCoefficient(Scalar resistance, Scalar density, Scalar speed,
                             Scalar wettedSurface);

Scalar ittc1957FrictionCoefficient(Scalar reynolds);

Scalar pressureResistanceCoefficient(Scalar totalCoefficient, Scalar frictionCoefficient);

}  // namespace keelson
