#pragma once
// Multi-block structured hexahedral mesher in the manner of OpenFOAM's blockMesh.
//
// A description lists vertices (scaled by convertToMeters), hexahedral blocks given by 8
// vertex indices in blockMesh's order, cell counts and simpleGrading per block, and
// named, typed patches made of block faces (quads of 4 vertex indices). The result is a
// PolyMesh numbered exactly as blockMesh numbers it, so that a Keelson mesh and an
// OpenFOAM mesh of the same blockMeshDict compare point by point and cell by cell:
//
//  - Block vertex order: 0-1-2-3 is the bottom face (local x3 = 0) counter-clockwise seen
//    from above, 4-7 the top face above 0-3. Local x1 runs 0->1, x2 runs 0->3 (= 1->2),
//    x3 runs 0->4.
//  - Cells: block by block, i (x1) fastest, then j, then k.
//  - Points: block by block, i fastest, then j, then k; a point shared with an earlier
//    block keeps the earlier label, new points are numbered consecutively.
//  - Internal faces: upper-triangular order (by owner, then neighbour), each stored as
//    its owner's face, so the area vector points from owner to neighbour.
//  - Boundary faces: patch by patch in the order given, within a patch block face by
//    block face in the order given, and within a block face in blockMesh's order.
//  - Block faces named in no patch go to a last patch (default "defaultFaces", type
//    empty: blockMesh's defaults), created only when it has faces. It lists them block
//    by block, in the block's face order (x-min, x-max, y-min, y-max, z-min, z-max).
//
// Grading: simpleGrading(ex, ey, ez), where each expansion ratio is the width of the last
// cell over the width of the first along the local direction; cell widths grow
// geometrically, w_i = w_0 r^i with r = e^(1/(n-1)). Block edges are straight, so a
// point is the trilinear map of the graded local coordinates.
//
// Blocks that meet must meet face to face (conforming): a shared block face has the same
// four vertices in both blocks and matching cell counts and gradings along it. Shared
// points are merged through the vertex indices (not by distance), and the merge is
// checked geometrically. Degenerate blocks (a vertex repeated in one block) and curved
// edges are not supported and are rejected.
//
// Example (OpenFOAM's cavity: one block, 20 x 20 x 1 cells):
//   BlockMeshDescription d;
//   d.convertToMeters = 0.1;
//   d.vertices = {{0,0,0},{1,0,0},{1,1,0},{0,1,0},{0,0,0.1},{1,0,0.1},{1,1,0.1},{0,1,0.1}};
//   d.blocks = {{{0,1,2,3,4,5,6,7}, {20,20,1}, {1,1,1}}};
//   d.patches = {{"movingWall", PatchType::Wall, {{3,7,6,2}}},
//                {"fixedWalls", PatchType::Wall, {{0,4,7,3},{2,6,5,1},{1,5,4,0}}}};
//   PolyMesh mesh = generateBlockMesh(d);  // front and back go to "defaultFaces" (empty)

#include <array>
#include <string>
#include <vector>

#include "solver/core/Types.h"
#include "solver/mesh/PolyMesh.h"

namespace keelson {

struct BlockDescription {
    std::array<Label, 8> vertices{};                 // indices into the vertex list
    std::array<Label, 3> cells{1, 1, 1};             // nx, ny, nz
    std::array<Scalar, 3> simpleGrading{1, 1, 1};    // last / first cell width per direction
};

struct BlockPatchDescription {
    std::string name;
    PatchType type = PatchType::Patch;
    std::vector<std::array<Label, 4>> faces;  // block faces as vertex indices (any order)
};

struct BlockMeshDescription {
    Scalar convertToMeters = 1.0;
    VectorList vertices;
    std::vector<BlockDescription> blocks;
    std::vector<BlockPatchDescription> patches;
    std::string defaultPatchName = "defaultFaces";
    PatchType defaultPatchType = PatchType::Empty;
};

// Builds the mesh. Throws std::invalid_argument naming the block, patch or face and the
// reason when the description is inconsistent (index out of range, non-positive cell
// count or grading, degenerate or inside-out block, patch face that is no block face or
// lies between two blocks, block face in two patches, non-conforming neighbour blocks).
PolyMesh generateBlockMesh(const BlockMeshDescription& description);

// Parameters in [0, 1] of the n+1 points along an edge of n cells whose last cell is
// `expansionRatio` times as wide as the first.
ScalarList gradedEdgeParameters(Label n, Scalar expansionRatio);

}  // namespace keelson
