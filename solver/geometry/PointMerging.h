#pragma once
// Merging of coincident points: the step that turns an STL facet soup (three private
// corners per facet) into a connected surface.

#include <cstdint>
#include <vector>

#include "solver/core/Types.h"

namespace keelson {

// Maps every point to a representative: bit-identical coordinates always map to one
// point (O(N log N) sort); when `tolerance` > 0, representatives closer than `tolerance`
// are merged too (a uniform grid of cell size `tolerance`, searching the 27 cells around
// each point; the first point of a cluster, in input order, is the representative).
// Points with `use[p] == 0` are skipped and map to -1. The representative of a point is
// itself or a point with a smaller index. `nMerged` receives the number of used points
// that map to another point.
LabelList mergeCoincidentPoints(const VectorList& points, const std::vector<std::uint8_t>& use,
                                Scalar tolerance, Label& nMerged);

}  // namespace keelson
