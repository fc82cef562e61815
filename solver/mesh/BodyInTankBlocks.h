#pragma once
// The block layout shared by the cylinder and sphere in-tank meshes (BodyInTankMesh.h,
// where the layout and the point map are described): an O-grid between the body and a
// box about it, axis-aligned blocks from the box out to the tank walls, and optional
// symmetry cuts through the body centre. The blocks are generated with straight edges by
// BlockMesher (topology, numbering and patches), then every point is moved to its place
// in the curved layout. The settings are validated by the caller.

#include <array>
#include <string>

#include "solver/core/Types.h"
#include "solver/mesh/BodyInTankMesh.h"
#include "solver/mesh/PolyMesh.h"

namespace keelson::bodyInTank {

struct Layout {
    // 3: a sphere; 2: a circle in x-y with z an extrusion of one cell.
    int nBodyAxes = 3;
    Vec3 centre = Vec3::Zero();  // 2D: z unused
    Scalar radius = 0;
    Scalar boxHalfWidth = 0;      // the cube (square) about the body
    Vec3 tankMin = Vec3::Zero();  // 2D: z range of the extrusion
    Vec3 tankMax = Vec3::Zero();
    Label halfEdgeCells = 1;  // cells along half an edge of the box
    Label radialCells = 1;
    Scalar radialExpansion = 1;
    Scalar shellRounding = 1;
    CubeSphereMap map = CubeSphereMap::Equiangular;
    std::array<bool, 3> cut{false, false, false};  // keep coordinate >= centre on the axis
    std::array<TankWall, 6> walls;                 // 2D: entries z-min, z-max unused
    std::string bodyPatchName;
    std::string emptyPatchName = "frontAndBack";  // 2D only
};

// Name of the symmetry patch on the plane through the centre normal to `axis`.
std::string symmetryPatchName(int axis);

PolyMesh generateBodyInTankMesh(const Layout& layout);

}  // namespace keelson::bodyInTank
