#pragma once
// Half models: hull surfaces modelled on one side only and left open along the centre
// plane y = 0, as CFD meshes with a symmetry plane use them. Hydrostatics mirror them
// into the full hull (so heel works too).

#include "solver/core/Types.h"
#include "solver/geometry/TriSurface.h"
#include "solver/geometry/TriSurfaceTopology.h"

namespace keelson {

// True when the surface has open edges, no non-manifold edges, and both ends of every
// open edge lie within `tolerance` of the plane y = 0.
bool isCentrePlaneHalfModel(const TriSurface& surface, const TriSurfaceTopology& topology,
                            Scalar tolerance);

// The surface plus its mirror image in y = 0 (triangles reversed so both halves keep
// outward normals). Points within `tolerance` of the plane are snapped onto it and
// shared by both halves, which closes the seam.
TriSurface mirrorHalfModel(const TriSurface& surface, Scalar tolerance);

}  // namespace keelson
