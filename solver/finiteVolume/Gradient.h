#pragma once
// Cell gradients: Gauss's theorem with linear face values, or weighted least squares.
// For a vector field the gradient tensor is (∇U)_ij = ∂U_j/∂x_i.

#include <string>

#include "solver/fields/VolField.h"

namespace keelson {

enum class GradientScheme { GaussLinear, LeastSquares };
GradientScheme gradientSchemeFromString(const std::string& name);

VectorList gradient(const VolScalarField& field, GradientScheme scheme = GradientScheme::GaussLinear);
std::vector<Tensor3> gradient(const VolVectorField& field,
                              GradientScheme scheme = GradientScheme::GaussLinear);

}  // namespace keelson
