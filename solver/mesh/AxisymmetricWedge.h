#pragma once
// Axisymmetric wedge meshes: a one-cell-thick 2D mesh of the meridian plane revolved by a
// small angle about the axis r = 0, in the manner of OpenFOAM's wedge meshes.
//
// Input: a 2D PolyMesh (empty front and back, as BlockMesher and BodyInTankMesh make
// them) whose coordinate `radialAxis` is the radius r >= 0 and `axialAxis` the position
// along the axis; the third coordinate is the mesh's empty direction. Each point keeps its
// (r, axial) and goes to the side of its layer:
//     x = r cos(theta), y = r sin(theta), z = axial,   theta = +angle/2 or -angle/2,
// so the result has its axis along z (z up for the floating cases, whatever the input's
// axes), its centre plane y = 0 and its two sides in the planes at theta = +-angle/2
// (OpenFOAM's convention: a wedge symmetric about the centre plane). Which layer goes to
// which side is chosen so that the map keeps the orientation (positive volumes).
//
// On the axis (r = 0, to 1e-9 of the largest radius) a point and its partner across the
// thickness are merged into one. A face that had an edge across the thickness there loses
// it (a quad becomes a triangle); a face lying on the axis collapses to a line and is
// dropped, and so is a patch that loses all its faces (the meridian mesh's axis patch).
// A cell with an edge on the axis thus becomes a prism: no zero-area faces remain. Faces
// not on the sides stay planar: their two edges across the thickness are parallel to y.
//
// Geometry, exact for the polygonal meridian cell P (area A, centroid radius r_P):
//   cell volume    V = sin(angle) * integral over P of r dA = sin(angle) A r_P
//   side faces     P itself, rotated to theta = +-angle/2 (area A)
//   other faces    from a meridian edge (r1, z1)-(r2, z2): a trapezoid of area
//                  (r1 + r2) sin(angle/2) sqrt((r2 - r1)^2 cos^2(angle/2) + (z2 - z1)^2)
// The solid of revolution of P has volume 2 pi A r_P (Pappus), so the wedge holds
// sin(angle) / (2 pi) of it: 1 - sin(angle)/angle = 1.3e-3 less than angle / (2 pi) at
// 5 degrees, the same for every cell (OpenFOAM's wedges share this).
//
// Patches: the input's non-empty patches in their order (minus those that collapse), then
// `frontPatchName` (the side at theta = +angle/2, y > 0) and `backPatchName` (theta =
// -angle/2), both of type Wedge, in place of the (first) empty patch. Cells keep their
// numbers; internal faces keep their order (upper-triangular stays upper-triangular).
//
// Example (a pipe of radius 0.05 m and length 0.2 m, from a block mesh in x-y):
//   BlockMeshDescription d;  // x = r in [0, 0.05], y = axial in [0, 0.2], z in [0, 0.01]
//   ...                      // patches "axis" (x = 0), "wall" (x = 0.05), "inlet", "outlet"
//   PolyMesh wedge = revolveToWedge(generateBlockMesh(d), WedgeSettings{});
//   // patches "wall", "inlet", "outlet", "front", "back"; axis along z

#include <string>

#include "solver/core/Types.h"
#include "solver/mesh/PolyMesh.h"

namespace keelson {

struct WedgeSettings {
    Scalar angleDegrees = 5.0;  // total angle between the two sides, in (0, 45]
    int radialAxis = 0;         // the input coordinate that is the radius r
    int axialAxis = 1;          // the input coordinate along the axis (z of the result)
    std::string frontPatchName = "front";
    std::string backPatchName = "back";
};

// Throws std::invalid_argument when the settings or the mesh do not fit (angle out of
// range, axes not two different ones of 0, 1, 2, patch names empty, equal or already used,
// a mesh that is not 2D with its empty direction the third axis, a point off the two
// layers of the thickness or at r < 0, an internal face on the axis), and
// std::runtime_error if the result fails the mesh check (MeshCheck.h).
PolyMesh revolveToWedge(const PolyMesh& meridian, const WedgeSettings& settings = {});

}  // namespace keelson
