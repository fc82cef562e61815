#pragma once
// OpenFOAM's damBreak tutorial geometry (laminar interFoam, v1912) as a block mesh, with
// every block's cell counts multiplied by `refinement` (1 gives the tutorial's 2268 cells).

#include "solver/mesh/BlockMesher.h"

namespace keelson::test {

inline BlockMeshDescription damBreakBlocks(int refinement = 1)
{
    BlockMeshDescription d;
    d.convertToMeters = 0.146;
    const double x[4] = {0, 2, 2.16438, 4};
    const double y[3] = {0, 0.32876, 4};
    for (double z : {0.0, 0.1}) {
        for (double yy : y) {
            for (double xx : x) d.vertices.push_back(Vec3(xx, yy, z));
        }
    }
    const int r = refinement;
    auto block = [&](std::array<Label, 8> v, Label nx, Label ny) {
        d.blocks.push_back({v, {nx * r, ny * r, 1}, {1, 1, 1}});
    };
    block({0, 1, 5, 4, 12, 13, 17, 16}, 23, 8);
    block({2, 3, 7, 6, 14, 15, 19, 18}, 19, 8);
    block({4, 5, 9, 8, 16, 17, 21, 20}, 23, 42);
    block({5, 6, 10, 9, 17, 18, 22, 21}, 4, 42);
    block({6, 7, 11, 10, 18, 19, 23, 22}, 19, 42);
    d.patches = {
        {"leftWall", PatchType::Wall, {{0, 12, 16, 4}, {4, 16, 20, 8}}},
        {"rightWall", PatchType::Wall, {{7, 19, 15, 3}, {11, 23, 19, 7}}},
        {"lowerWall", PatchType::Wall,
         {{0, 1, 13, 12}, {1, 5, 17, 13}, {5, 6, 18, 17}, {2, 14, 18, 6}, {2, 3, 15, 14}}},
        {"atmosphere", PatchType::Patch, {{8, 20, 21, 9}, {9, 21, 22, 10}, {10, 22, 23, 11}}},
    };
    d.defaultPatchName = "frontAndBack";
    d.defaultPatchType = PatchType::Empty;
    return d;
}

}  // namespace keelson::test
