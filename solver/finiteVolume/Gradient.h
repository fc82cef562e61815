#pragma once
// Cell gradients: Gauss's theorem with linear face values, or weighted least squares.
// For a vector field the gradient tensor is (∇U)_ij = ∂U_j/∂x_i.

#include <string>
#include <vector>

#include "solver/fields/VolField.h"

namespace keelson {

enum class GradientScheme { GaussLinear, LeastSquares };
GradientScheme gradientSchemeFromString(const std::string& name);

VectorList gradient(const VolScalarField& field, GradientScheme scheme = GradientScheme::GaussLinear);
std::vector<Tensor3> gradient(const VolVectorField& field,
                              GradientScheme scheme = GradientScheme::GaussLinear);

// The least-squares gradient of the cells c with cells[c] != 0 only, the others zero: for
// a caller that needs a few cells (the Laplacian correction on a nearly orthogonal mesh).
// The same values in those cells as gradient(field, GradientScheme::LeastSquares).
VectorList leastSquaresGradientOfCells(const VolScalarField& field, const std::vector<char>& cells);
std::vector<Tensor3> leastSquaresGradientOfCells(const VolVectorField& field,
                                                 const std::vector<char>& cells);

}  // namespace keelson
