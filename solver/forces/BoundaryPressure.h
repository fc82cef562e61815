#pragma once
// The static pressure on the boundary faces from the p_rgh formulation of
// TwoPhasePimple (reference eq. 2 and its p = p_rgh + ρ g·x, with g·x measured from the
// origin as the solver does):
//   p_f = p_rgh,f + ρ_f g·x_f
// with x_f the face centre. This is the pressure the forces need: p_rgh alone misses
// the hydrostatic part, i.e. the buoyancy.
//
// Example: boundaryStaticPressure(mesh, flow.pRgh().boundaryValues(),
//                                 flow.mixture().density(flow.alpha().boundaryValues()),
//                                 flow.gravity())

#include <span>

#include "solver/core/Types.h"
#include "solver/mesh/PolyMesh.h"

namespace keelson {

// One value per boundary face (face − nInternalFaces). Throws std::invalid_argument when
// a list does not have one value per boundary face.
ScalarList boundaryStaticPressure(const PolyMesh& mesh, std::span<const Scalar> pRghBoundary,
                                  std::span<const Scalar> densityBoundary, const Vec3& gravity);

}  // namespace keelson
