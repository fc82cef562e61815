#pragma once
// Block-mesh descriptions of the blockMeshDicts under tests/data/openfoam/*/system, shared
// by the solver tests and the io tests that compare against OpenFOAM's blockMesh output.
#include "solver/mesh/BlockMesher.h"

namespace keelson::meshtest {

// The eight vertices of an axis-aligned box, in blockMesh's order.
inline VectorList boxVertices(const Vec3& lo, const Vec3& hi)
{
    return {{lo.x(), lo.y(), lo.z()}, {hi.x(), lo.y(), lo.z()}, {hi.x(), hi.y(), lo.z()},
            {lo.x(), hi.y(), lo.z()}, {lo.x(), lo.y(), hi.z()}, {hi.x(), lo.y(), hi.z()},
            {hi.x(), hi.y(), hi.z()}, {lo.x(), hi.y(), hi.z()}};
}

// OpenFOAM's interFoam laminar damBreak tutorial (tests/data/openfoam/damBreak).
inline BlockMeshDescription damBreakDescription()
{
    BlockMeshDescription d;
    d.convertToMeters = 0.146;
    const Scalar xs[4] = {0, 2, 2.16438, 4};
    const Scalar ys[3] = {0, 0.32876, 4};
    for (Scalar z : {0.0, 0.1}) {
        for (Scalar y : ys) {
            for (Scalar x : xs) d.vertices.emplace_back(x, y, z);
        }
    }
    d.blocks = {{{0, 1, 5, 4, 12, 13, 17, 16}, {23, 8, 1}, {1, 1, 1}},
                {{2, 3, 7, 6, 14, 15, 19, 18}, {19, 8, 1}, {1, 1, 1}},
                {{4, 5, 9, 8, 16, 17, 21, 20}, {23, 42, 1}, {1, 1, 1}},
                {{5, 6, 10, 9, 17, 18, 22, 21}, {4, 42, 1}, {1, 1, 1}},
                {{6, 7, 11, 10, 18, 19, 23, 22}, {19, 42, 1}, {1, 1, 1}}};
    d.patches = {
        {"leftWall", PatchType::Wall, {{0, 12, 16, 4}, {4, 16, 20, 8}}},
        {"rightWall", PatchType::Wall, {{7, 19, 15, 3}, {11, 23, 19, 7}}},
        {"lowerWall",
         PatchType::Wall,
         {{0, 1, 13, 12}, {1, 5, 17, 13}, {5, 6, 18, 17}, {2, 14, 18, 6}, {2, 3, 15, 14}}},
        {"atmosphere", PatchType::Patch, {{8, 20, 21, 9}, {9, 21, 22, 10}, {10, 22, 23, 11}}}};
    return d;
}

// Three graded blocks in different local orientations, one skewed
// (tests/data/openfoam/gradedBlocks).
inline BlockMeshDescription gradedBlocksDescription()
{
    BlockMeshDescription d;
    d.convertToMeters = 0.5;
    d.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0},     {0, 1, 0},     {0, 0, 1}, {1, 0, 1},
                  {1, 1, 1}, {0, 1, 1}, {2, 0, 0},     {2, 1, 0},     {2.3, 1.2, 1.1},
                  {2, 0, 1}, {0, 2, 0}, {1, 2.2, 0},   {1, 2, 1},     {0, 2, 1}};
    d.blocks = {{{0, 1, 2, 3, 4, 5, 6, 7}, {3, 4, 2}, {2, 0.5, 3}},
                {{2, 6, 5, 1, 9, 10, 11, 8}, {2, 4, 3}, {3, 2, 1.5}},
                {{6, 2, 3, 7, 14, 13, 12, 15}, {2, 3, 2}, {0.33333333333333333, 0.5, 1.3}}};
    d.patches = {{"inlet", PatchType::Patch, {{0, 3, 7, 4}}},
                 {"walls", PatchType::Wall, {{0, 1, 5, 4}, {1, 8, 11, 5}, {14, 13, 12, 15}}},
                 {"sym", PatchType::Symmetry, {{0, 3, 2, 1}, {2, 9, 8, 1}}},
                 {"outlet", PatchType::Patch, {{10, 11, 8, 9}}}};
    d.defaultPatchName = "sides";
    d.defaultPatchType = PatchType::Wall;
    return d;
}

}  // namespace keelson::meshtest
