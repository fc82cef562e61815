#pragma once
// The wall shear stress and y+ on the wall patches, for the results' boundary file: where
// the flow drags the walls, and how finely the first cells resolve the wall layer (the
// first thing a naval architect checks of a hull mesh, y+ ≈ 1 for a wall-resolved layer,
// 30-300 for wall functions).
//
// Per face f of a wall patch, with the traction gradient of PatchForces.h (the tangential
// part of the one-sided normal gradient, less ω × n on a rotating body's patches):
//   τ_w = −μ_f [T (U_b − U_P) δ_f − ω × n]       [Pa], the fluid's traction on the wall
//   y+  = y_P u_τ / ν_f,  y_P = 1 / δ_f,  u_τ = √(|τ_w| / ρ_f),  ν_f = μ_f / ρ_f
// where y_P is the wall-normal distance of the owner cell's centre. Both are zero on the
// boundary faces that are not walls.

#include <span>

#include "solver/core/Types.h"
#include "solver/mesh/PolyMesh.h"

namespace keelson {

struct WallShear {
    VectorList stress;  // τ_w per boundary face (nFaces − nInternalFaces) [Pa]
    ScalarList yPlus;   // per boundary face [-]
};

// `viscosity` and `density` per boundary face that holds values (the mixture's on the
// face; VolField::boundaryValues()), velocities as in BoundaryFlow (PatchForces.h); the
// result has a value for every boundary face, zero on the empty patches that end the list;
// `rotatingPatches` turn with `angularVelocity` (a body's patches, earth axes [rad/s]). Throws
// std::invalid_argument for lists of the wrong length.
WallShear computeWallShear(const PolyMesh& mesh, std::span<const Scalar> viscosity,
                           std::span<const Scalar> density, std::span<const Vec3> cellVelocity,
                           std::span<const Vec3> boundaryVelocity,
                           std::span<const Label> rotatingPatches = {},
                           const Vec3& angularVelocity = Vec3::Zero());

}  // namespace keelson
