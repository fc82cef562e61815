#pragma once
// Consistent, outward orientation of a triangulated surface.
//
// Within each manifold component (triangles connected across edges with exactly two
// triangles), an orientation is propagated breadth-first so that every shared edge is
// traversed once in each direction. The component's sign is then chosen:
//   - closed component: its signed volume (divergence theorem) must be positive, i.e.
//     the normals point out of the enclosed solid;
//   - open component: its signed volume measured from the length-weighted centre of its
//     boundary edges must be positive. For a surface open along one plane (a half hull
//     open at the centre plane) the missing cap then contributes nothing, so this is
//     the outward choice too. A flat sheet (zero such volume) keeps the orientation that
//     flips the fewest triangles.
// Nested shells (a solid with a cavity) would each be turned outward; ship surfaces
// have none.

#include <vector>

#include "solver/core/Types.h"
#include "solver/geometry/TriSurface.h"
#include "solver/geometry/TriSurfaceTopology.h"

namespace keelson {

struct OrientationReport {
    Label components = 0;
    Label closedComponents = 0;
    // Triangles whose point order was reversed.
    Label flippedTriangles = 0;
    // Centres of the first flipped triangles (at most kMaxLocations).
    VectorList flippedLocations;
    // Components on which no consistent orientation exists (a Möbius-like band, or two
    // sheets glued with a twist); their triangles keep the propagated order.
    Label nonOrientableComponents = 0;

    static constexpr std::size_t kMaxLocations = 20;
};

OrientationReport orientOutward(TriSurface& surface, const TriSurfaceTopology& topology);
// Builds the topology itself.
OrientationReport orientOutward(TriSurface& surface);

}  // namespace keelson
