#pragma once
// A 2D tank [0, W] × [0, H] (one cell thick in z, front and back empty) with a
// rectangular body [bx0, bx1] × [by0, by1] cut out: eight blocks around the hole, square
// cells of about `h`. Patches: "body" (wall), "walls" (the sides and bottom, wall) and
// "atmosphere" (the top, patch), "frontAndBack" (empty).

#include <array>
#include <cmath>

#include "solver/mesh/BlockMesher.h"

namespace keelson::test {

struct BoxInTank {
    Scalar width = 0.6, height = 1.0;
    std::array<Scalar, 2> bodyX{0.25, 0.35}, bodyY{0.6, 0.7};
    Scalar cellSize = 0.025;
    Scalar thickness = 0.01;
};

inline PolyMesh boxInTankMesh(const BoxInTank& t)
{
    const std::array<Scalar, 4> x{0, t.bodyX[0], t.bodyX[1], t.width};
    const std::array<Scalar, 4> y{0, t.bodyY[0], t.bodyY[1], t.height};
    BlockMeshDescription d;
    auto v = [](int i, int j, int k) { return Label(i + 4 * j + 16 * k); };
    for (int k = 0; k < 2; ++k) {
        for (int j = 0; j < 4; ++j) {
            for (int i = 0; i < 4; ++i) d.vertices.push_back(Vec3(x[i], y[j], k * t.thickness));
        }
    }
    auto count = [&](Scalar length) {
        return std::max(Label(1), Label(std::lround(length / t.cellSize)));
    };
    BlockPatchDescription body{"body", PatchType::Wall, {}};
    BlockPatchDescription walls{"walls", PatchType::Wall, {}};
    BlockPatchDescription atmosphere{"atmosphere", PatchType::Patch, {}};
    for (int j = 0; j < 3; ++j) {
        for (int i = 0; i < 3; ++i) {
            if (i == 1 && j == 1) continue;
            d.blocks.push_back({{v(i, j, 0), v(i + 1, j, 0), v(i + 1, j + 1, 0), v(i, j + 1, 0),
                                 v(i, j, 1), v(i + 1, j, 1), v(i + 1, j + 1, 1), v(i, j + 1, 1)},
                                {count(x[i + 1] - x[i]), count(y[j + 1] - y[j]), 1},
                                {1, 1, 1}});
            // Faces of this block at x = x[i] (min) and x = x[i+1] (max), y likewise.
            const std::array<Label, 4> xMin{v(i, j, 0), v(i, j + 1, 0), v(i, j + 1, 1), v(i, j, 1)};
            const std::array<Label, 4> xMax{v(i + 1, j, 0), v(i + 1, j + 1, 0), v(i + 1, j + 1, 1),
                                            v(i + 1, j, 1)};
            const std::array<Label, 4> yMin{v(i, j, 0), v(i + 1, j, 0), v(i + 1, j, 1), v(i, j, 1)};
            const std::array<Label, 4> yMax{v(i, j + 1, 0), v(i + 1, j + 1, 0),
                                            v(i + 1, j + 1, 1), v(i, j + 1, 1)};
            if (i == 0) walls.faces.push_back(xMin);
            if (i == 2) walls.faces.push_back(xMax);
            if (j == 0) walls.faces.push_back(yMin);
            if (j == 2) atmosphere.faces.push_back(yMax);
            if (i == 0 && j == 1) body.faces.push_back(xMax);
            if (i == 2 && j == 1) body.faces.push_back(xMin);
            if (i == 1 && j == 0) body.faces.push_back(yMax);
            if (i == 1 && j == 2) body.faces.push_back(yMin);
        }
    }
    d.patches = {body, walls, atmosphere};
    d.defaultPatchName = "frontAndBack";
    return generateBlockMesh(d);
}

}  // namespace keelson::test
