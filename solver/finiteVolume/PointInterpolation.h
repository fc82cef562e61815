#pragma once
// Cell-to-point interpolation that is exact for linear fields on any mesh: at each point
// x_p a weighted least-squares plane φ ≈ a + b·(x − x_p) is fitted through the centres
// of the cells around the point and the centres of the boundary faces that use the
// point (with their boundary values, the data there), and a is the point value.
// Weights 1/|x − x_p|². A stencil that spans no extent in some direction (the cell
// centres of a wedge lie in its mid-plane; the empty direction of a 2D mesh) gives the
// plane that is constant in that direction, by the pseudo-inverse of the fit.

#include <vector>

#include "solver/fields/VolField.h"

namespace keelson {

// Point values of `field`; with `pointMask` (one entry per point) only the points whose
// entry is non-zero are computed, the others are left at zero.
template <class T>
std::vector<T> interpolateToPoints(const VolField<T>& field,
                                   const std::vector<char>* pointMask = nullptr);

}  // namespace keelson
