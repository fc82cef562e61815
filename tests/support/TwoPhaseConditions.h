#pragma once
// Boundary conditions of α, U and p_rgh that the two-phase tests set again and again.
#include <memory>

#include "solver/fields/BoundaryCondition.h"
#include "solver/fields/VolField.h"

namespace keelson::test {

// The front and back of a 2D mesh.
inline void setEmpty(VolScalarField& alpha, VolVectorField& U, VolScalarField& pRgh, Label patch)
{
    alpha.setCondition(patch, std::make_unique<EmptyCondition<Scalar>>());
    U.setCondition(patch, std::make_unique<EmptyCondition<Vec3>>());
    pRgh.setCondition(patch, std::make_unique<EmptyCondition<Scalar>>());
}

// A wall at rest: no slip, fixedFluxPressure, α zeroGradient.
inline void setWallAtRest(VolScalarField& alpha, VolVectorField& U, VolScalarField& pRgh,
                          Label patch)
{
    alpha.setCondition(patch, std::make_unique<ZeroGradientCondition<Scalar>>());
    U.setCondition(patch, std::make_unique<FixedValueCondition<Vec3>>(Vec3::Zero()));
    pRgh.setCondition(patch, std::make_unique<FixedGradientCondition>("fixedFluxPressure"));
}

}  // namespace keelson::test
