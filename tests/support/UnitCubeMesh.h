#pragma once
// The unit cube of n³ cells with its six sides as patch "sides" of type wall. With
// `skew` > 0 the inner points are displaced smoothly in all three directions, giving
// non-orthogonal, skewed hexahedra with non-planar faces whose distortion does not
// vanish as the mesh is refined (the 3D counterpart of UnitSquareMesh.h).

#include <cmath>

#include "solver/mesh/BlockMesher.h"

namespace keelson::test {

inline PolyMesh unitCubeMesh(int n, double skew = 0.0)
{
    BlockMeshDescription d;
    d.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0),
                  Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(1, 1, 1), Vec3(0, 1, 1)};
    d.blocks = {{{0, 1, 2, 3, 4, 5, 6, 7}, {n, n, n}, {1, 1, 1}}};
    d.patches = {{"sides",
                  PatchType::Wall,
                  {{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}}}};
    PolyMesh mesh = generateBlockMesh(d);
    if (skew == 0.0) return mesh;
    VectorList points = mesh.points();
    const double pi = std::acos(-1.0);
    for (Vec3& p : points) {
        // Zero on the boundary, so the domain stays the unit cube.
        const double s = std::sin(pi * p.x()) * std::sin(pi * p.y()) * std::sin(pi * p.z());
        p += skew * s / 4 *
             Vec3(std::sin(2 * pi * p.y()), std::sin(2 * pi * p.z()), std::sin(2 * pi * p.x()));
    }
    return PolyMesh(points, mesh.faces(), mesh.owner(), mesh.neighbour(), mesh.patches());
}

}  // namespace keelson::test
