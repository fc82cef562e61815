#pragma once
// Block meshes for the mesh-motion tests: a box domain around a box-shaped hole whose
// walls are the patch "body". The domain sides are patches "xMin", "xMax", "yMin",
// "yMax" (and "zMin", "zMax" in 3D); a 2D mesh is one cell thick in z with the body
// through the thickness and its front and back in the empty patch "frontAndBack".
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "solver/mesh/BlockMesher.h"

namespace keelson::meshmotiontest {

struct BoxAroundBody {
    Vec3 outerLo{-2, -2, -2};
    Vec3 outerHi{2, 2, 2};
    Vec3 innerLo{-0.5, -0.5, -0.5};  // the body; only x and y are used in 2D
    Vec3 innerHi{0.5, 0.5, 0.5};
    Scalar cellSize = 0.25;  // cells per block edge = its length / cellSize, rounded
    bool twoD = false;
    Scalar thickness = 0.1;  // 2D: z from 0 to thickness
};

inline PolyMesh boxAroundBodyMesh(const BoxAroundBody& box)
{
    const int nz = box.twoD ? 2 : 4;
    std::array<std::vector<Scalar>, 3> coordinates;
    for (int axis = 0; axis < 3; ++axis) {
        if (axis == 2 && box.twoD) {
            coordinates[axis] = {0.0, box.thickness};
        } else {
            coordinates[axis] = {box.outerLo[axis], box.innerLo[axis], box.innerHi[axis],
                                 box.outerHi[axis]};
        }
    }
    BlockMeshDescription d;
    for (int k = 0; k < nz; ++k) {
        for (int j = 0; j < 4; ++j) {
            for (int i = 0; i < 4; ++i) {
                d.vertices.emplace_back(coordinates[0][i], coordinates[1][j], coordinates[2][k]);
            }
        }
    }
    auto v = [](int i, int j, int k) { return static_cast<Label>(i + 4 * (j + 4 * k)); };
    auto isHole = [&](int i, int j, int k) { return i == 1 && j == 1 && (box.twoD || k == 1); };
    auto cells = [&](int axis, int segment) {
        if (axis == 2 && box.twoD) return Label{1};
        const Scalar length = coordinates[axis][segment + 1] - coordinates[axis][segment];
        return std::max(Label{1}, static_cast<Label>(std::lround(length / box.cellSize)));
    };
    BlockPatchDescription body{"body", PatchType::Wall, {}};
    std::array<BlockPatchDescription, 6> sides{{{"xMin", PatchType::Wall, {}},
                                                {"xMax", PatchType::Wall, {}},
                                                {"yMin", PatchType::Wall, {}},
                                                {"yMax", PatchType::Wall, {}},
                                                {"zMin", PatchType::Wall, {}},
                                                {"zMax", PatchType::Wall, {}}}};
    const int nkBlocks = nz - 1;
    for (int k = 0; k < nkBlocks; ++k) {
        for (int j = 0; j < 3; ++j) {
            for (int i = 0; i < 3; ++i) {
                if (isHole(i, j, k)) continue;
                d.blocks.push_back({{v(i, j, k), v(i + 1, j, k), v(i + 1, j + 1, k), v(i, j + 1, k),
                                     v(i, j, k + 1), v(i + 1, j, k + 1), v(i + 1, j + 1, k + 1),
                                     v(i, j + 1, k + 1)},
                                    {cells(0, i), cells(1, j), cells(2, k)},
                                    {1, 1, 1}});
                // The six block faces, each with the block across it (i, j, k offsets).
                const std::array<std::array<Label, 4>, 6> faces{{
                    {v(i, j, k), v(i, j + 1, k), v(i, j + 1, k + 1), v(i, j, k + 1)},
                    {v(i + 1, j, k), v(i + 1, j + 1, k), v(i + 1, j + 1, k + 1),
                     v(i + 1, j, k + 1)},
                    {v(i, j, k), v(i + 1, j, k), v(i + 1, j, k + 1), v(i, j, k + 1)},
                    {v(i, j + 1, k), v(i + 1, j + 1, k), v(i + 1, j + 1, k + 1),
                     v(i, j + 1, k + 1)},
                    {v(i, j, k), v(i + 1, j, k), v(i + 1, j + 1, k), v(i, j + 1, k)},
                    {v(i, j, k + 1), v(i + 1, j, k + 1), v(i + 1, j + 1, k + 1),
                     v(i, j + 1, k + 1)},
                }};
                const std::array<std::array<int, 3>, 6> across{{{i - 1, j, k},
                                                                {i + 1, j, k},
                                                                {i, j - 1, k},
                                                                {i, j + 1, k},
                                                                {i, j, k - 1},
                                                                {i, j, k + 1}}};
                for (int side = 0; side < 6; ++side) {
                    const auto [ni, nj, nk] = across[side];
                    const bool outside =
                        ni < 0 || ni > 2 || nj < 0 || nj > 2 || nk < 0 || nk >= nkBlocks;
                    if (outside) {
                        if (!(box.twoD && side >= 4)) sides[side].faces.push_back(faces[side]);
                    } else if (isHole(ni, nj, nk)) {
                        body.faces.push_back(faces[side]);
                    }
                }
            }
        }
    }
    d.patches.push_back(body);
    for (const BlockPatchDescription& side : sides) {
        if (!side.faces.empty()) d.patches.push_back(side);
    }
    d.defaultPatchName = "frontAndBack";
    d.defaultPatchType = PatchType::Empty;
    return generateBlockMesh(d);
}

}  // namespace keelson::meshmotiontest
