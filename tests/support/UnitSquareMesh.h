#pragma once
// A unit square (x, y in [0, 1]) of n × n cells, one cell thick in z (front and back
// empty), with the four sides as patch "sides" of type wall. With `skew` > 0 the inner
// points are displaced smoothly, giving non-orthogonal, skewed cells whose distortion
// does not vanish as the mesh is refined.

#include <cmath>

#include "solver/mesh/BlockMesher.h"

namespace keelson::test {

inline PolyMesh unitSquareMesh(int n, double skew = 0.0)
{
    BlockMeshDescription d;
    d.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0),
                  Vec3(0, 0, 0.1), Vec3(1, 0, 0.1), Vec3(1, 1, 0.1), Vec3(0, 1, 0.1)};
    d.blocks = {{{0, 1, 2, 3, 4, 5, 6, 7}, {n, n, 1}, {1, 1, 1}}};
    d.patches = {{"sides", PatchType::Wall, {{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}}}};
    d.defaultPatchName = "frontAndBack";
    PolyMesh mesh = generateBlockMesh(d);
    if (skew == 0.0) return mesh;
    VectorList points = mesh.points();
    const double pi = std::acos(-1.0);
    for (Vec3& p : points) {
        // Zero on the boundary, so the domain stays the unit square.
        const double s = std::sin(pi * p.x()) * std::sin(pi * p.y());
        p.x() += skew * s * std::sin(2 * pi * p.y()) / 4;
        p.y() += skew * s * std::sin(2 * pi * p.x()) / 4;
    }
    return PolyMesh(points, mesh.faces(), mesh.owner(), mesh.neighbour(), mesh.patches());
}

}  // namespace keelson::test
