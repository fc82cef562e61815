#pragma once
// What each mesh point is allowed to do under the mesh motion, from the patch roles of
// MeshMotionSettings: follow the body (moving), stay put (fixed), slide in its patch
// planes (slip), or move freely (interior points). A point on several patches takes the
// strongest role: moving, then fixed, then slip.
//
// A slip point keeps the unit normals of the slip planes it lies on (one on a plane, two
// on the line where two planes meet; three pin it). Normals of faces at a point that
// differ by less than about 6 degrees (a residual below 0.1 after removing the normals
// already kept) count as one plane, so round-off in a plane patch does not pin its points.
// Wedge patches slip like empty ones; where the two sides of a wedge meet (its axis, a
// few degrees apart) both normals are kept whatever the tolerance, so axis points slide
// along the axis only.

#include <vector>

#include "solver/core/Types.h"
#include "solver/mesh/PolyMesh.h"
#include "solver/meshMotion/MeshMotionSettings.h"

namespace keelson {

enum class PointMotionRole : char { Free, Slip, Fixed, Moving };

struct MotionBoundary {
    std::vector<PointMotionRole> role;    // per point
    std::vector<VectorList> slipNormals;  // per point; orthonormal, empty unless Slip
    LabelList movingPatches;              // patch indices
    LabelList slipPatches;                // named slip patches, every empty and wedge patch
    LabelList fixedPatches;

    // d with its components along the slip normals of `point` removed.
    Vec3 projectOntoSlipPlanes(Label point, const Vec3& d) const;
};

// Throws std::invalid_argument naming the patch and listing the mesh's patches when a
// name in movingPatches or slipPatches is not a patch of the mesh, a patch is named in
// both lists, or no moving patch is given.
MotionBoundary classifyMotionBoundary(const PolyMesh& mesh, const MeshMotionSettings& settings);

// Adds `normal` (any length) to the orthonormal set `normals` unless it lies (nearly) in
// their span; see the header comment for the tolerance.
void addConstraintNormal(VectorList& normals, const Vec3& normal);

// Orthonormal basis (3 x k, k = 3 - normals.size()) of the directions perpendicular to the
// orthonormal `normals`.
Eigen::Matrix<Scalar, 3, Eigen::Dynamic> tangentBasis(const VectorList& normals);

}  // namespace keelson
