#pragma once
// The empty condition on α, U and p_rgh of one patch: the front and back of a 2D mesh.
#include <memory>

#include "solver/fields/BoundaryCondition.h"
#include "solver/fields/VolField.h"

namespace keelson::test {

inline void setEmpty(VolScalarField& alpha, VolVectorField& U, VolScalarField& pRgh, Label patch)
{
    alpha.setCondition(patch, std::make_unique<EmptyCondition<Scalar>>());
    U.setCondition(patch, std::make_unique<EmptyCondition<Vec3>>());
    pRgh.setCondition(patch, std::make_unique<EmptyCondition<Scalar>>());
}

}  // namespace keelson::test
