#pragma once
// A box of nx x ny x nz hexahedra built directly with the PolyMesh constructor, numbered
// like OpenFOAM's blockMesh (cells i fastest; internal faces in upper-triangular order;
// boundary faces patch by patch), for tests that need a mesh without a mesher.
// Header-only so both the image-test tools and single-file unit tests can use it.

#include <algorithm>
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "solver/mesh/PolyMesh.h"

namespace keelson::testing {

struct HexBlock {
    Vec3 min = Vec3::Zero();
    Vec3 max = Vec3::Ones();
    std::array<Label, 3> cells{1, 1, 1};
    // Patches of the sides x-min, x-max, y-min, y-max, z-min, z-max; sides with the same
    // name form one patch (in the order the name first appears).
    std::array<std::pair<std::string, PatchType>, 6> sides{
        std::pair{"xMin", PatchType::Wall}, std::pair{"xMax", PatchType::Wall},
        std::pair{"yMin", PatchType::Wall}, std::pair{"yMax", PatchType::Wall},
        std::pair{"zMin", PatchType::Wall}, std::pair{"zMax", PatchType::Wall}};
};

inline PolyMesh buildHexBlock(const HexBlock& block)
{
    const Label nx = block.cells[0], ny = block.cells[1], nz = block.cells[2];
    const auto point = [&](Label i, Label j, Label k) { return i + (nx + 1) * (j + (ny + 1) * k); };
    const auto cell = [&](Label i, Label j, Label k) { return i + nx * (j + ny * k); };
    VectorList points;
    points.reserve(static_cast<std::size_t>((nx + 1) * (ny + 1) * (nz + 1)));
    for (Label k = 0; k <= nz; ++k) {
        for (Label j = 0; j <= ny; ++j) {
            for (Label i = 0; i <= nx; ++i) {
                const Vec3 t(double(i) / nx, double(j) / ny, double(k) / nz);
                points.push_back(block.min + t.cwiseProduct(block.max - block.min));
            }
        }
    }
    // Faces normal to +x, +y, +z at the far side of cell (i, j, k), ordered so the
    // right-hand normal points along +x, +y, +z.
    const auto xFace = [&](Label i, Label j, Label k) {
        return PolyMesh::Face{point(i + 1, j, k), point(i + 1, j + 1, k),
                              point(i + 1, j + 1, k + 1), point(i + 1, j, k + 1)};
    };
    const auto yFace = [&](Label i, Label j, Label k) {
        return PolyMesh::Face{point(i, j + 1, k), point(i, j + 1, k + 1),
                              point(i + 1, j + 1, k + 1), point(i + 1, j + 1, k)};
    };
    const auto zFace = [&](Label i, Label j, Label k) {
        return PolyMesh::Face{point(i, j, k + 1), point(i + 1, j, k + 1),
                              point(i + 1, j + 1, k + 1), point(i, j + 1, k + 1)};
    };
    const auto reversed = [](PolyMesh::Face f) {
        std::reverse(f.begin(), f.end());
        return f;
    };

    std::vector<PolyMesh::Face> faces;
    LabelList owner, neighbour;
    for (Label k = 0; k < nz; ++k) {
        for (Label j = 0; j < ny; ++j) {
            for (Label i = 0; i < nx; ++i) {
                const Label c = cell(i, j, k);
                if (i + 1 < nx) {
                    faces.push_back(xFace(i, j, k));
                    owner.push_back(c);
                    neighbour.push_back(cell(i + 1, j, k));
                }
                if (j + 1 < ny) {
                    faces.push_back(yFace(i, j, k));
                    owner.push_back(c);
                    neighbour.push_back(cell(i, j + 1, k));
                }
                if (k + 1 < nz) {
                    faces.push_back(zFace(i, j, k));
                    owner.push_back(c);
                    neighbour.push_back(cell(i, j, k + 1));
                }
            }
        }
    }
    // The boundary faces of each side, outward, in cell order.
    const auto sideFaces = [&](int side, std::vector<PolyMesh::Face>& out, LabelList& owners) {
        for (Label k = 0; k < nz; ++k) {
            for (Label j = 0; j < ny; ++j) {
                for (Label i = 0; i < nx; ++i) {
                    const bool take = (side == 0 && i == 0) || (side == 1 && i == nx - 1) ||
                                      (side == 2 && j == 0) || (side == 3 && j == ny - 1) ||
                                      (side == 4 && k == 0) || (side == 5 && k == nz - 1);
                    if (!take) continue;
                    PolyMesh::Face f;
                    switch (side) {
                        case 0:
                            f = reversed(xFace(i - 1, j, k));
                            break;
                        case 1:
                            f = xFace(i, j, k);
                            break;
                        case 2:
                            f = reversed(yFace(i, j - 1, k));
                            break;
                        case 3:
                            f = yFace(i, j, k);
                            break;
                        case 4:
                            f = reversed(zFace(i, j, k - 1));
                            break;
                        default:
                            f = zFace(i, j, k);
                            break;
                    }
                    out.push_back(std::move(f));
                    owners.push_back(cell(i, j, k));
                }
            }
        }
    };
    std::vector<Patch> patches;
    std::vector<bool> done(6, false);
    for (int side = 0; side < 6; ++side) {
        if (done[side]) continue;
        Patch patch;
        patch.name = block.sides[side].first;
        patch.type = block.sides[side].second;
        patch.start = static_cast<Label>(faces.size());
        for (int other = side; other < 6; ++other) {
            if (block.sides[other].first != patch.name) continue;
            sideFaces(other, faces, owner);
            done[other] = true;
        }
        patch.size = static_cast<Label>(faces.size()) - patch.start;
        patches.push_back(patch);
    }
    return PolyMesh(std::move(points), std::move(faces), std::move(owner), std::move(neighbour),
                    std::move(patches));
}

}  // namespace keelson::testing
