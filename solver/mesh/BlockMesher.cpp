#include "solver/mesh/BlockMesher.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

// cross() is declared by Eigen/Core but defined in Eigen/Geometry.
#include <Eigen/Geometry>

namespace keelson {

namespace {

// Faces of a hexahedron as loops of its local vertices, outward by the right-hand rule,
// in the order x-min, x-max, y-min, y-max, z-min, z-max (OpenFOAM's hex cell model, so
// that faces start at the same vertex as blockMesh's). Face f lies on local axis f / 2,
// at side f % 2.
constexpr int hexFaces[6][4] = {{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4},
                                {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}};

// Position of each local vertex in the unit cube, per local direction.
constexpr int hexCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                 {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

using Quad = std::array<Label, 4>;
using Index3 = std::array<Label, 3>;

[[noreturn]] void fail(const std::string& message)
{
    throw std::invalid_argument("block mesh: " + message);
}

std::string quadString(const Quad& q)
{
    std::ostringstream s;
    s << '(' << q[0] << ' ' << q[1] << ' ' << q[2] << ' ' << q[3] << ')';
    return s.str();
}

int cornerIndex(int side0, int side1, int side2)
{
    for (int m = 0; m < 8; ++m) {
        if (hexCorner[m][0] == side0 && hexCorner[m][1] == side1 && hexCorner[m][2] == side2) {
            return m;
        }
    }
    return -1;
}

// The axis along which two corners of the unit cube differ (they share an edge).
int edgeAxis(int cornerA, int cornerB)
{
    for (int a = 0; a < 3; ++a) {
        if (hexCorner[cornerA][a] != hexCorner[cornerB][a]) return a;
    }
    return -1;
}

// A quad's loop from its lowest vertex towards the lower of that vertex's two loop
// neighbours: two loops are the same quad (either orientation) iff these are equal.
struct CanonicalLoop {
    Quad loop{};
    int start = 0;      // position of loop[0] in the input
    int direction = 1;  // +1 if the canonical loop follows the input, -1 if it reverses it
};

CanonicalLoop canonicalLoop(const Quad& q)
{
    CanonicalLoop c;
    c.start = static_cast<int>(std::min_element(q.begin(), q.end()) - q.begin());
    c.direction = q[(c.start + 1) % 4] < q[(c.start + 3) % 4] ? 1 : -1;
    for (int m = 0; m < 4; ++m) c.loop[m] = q[(c.start + 4 + c.direction * m) % 4];
    return c;
}

// Points along a block edge, numbered from its lower global vertex to its higher one.
struct EdgeEntity {
    Label nCells = 0;
    Label firstBlock = 0;
    LabelList points;
};

// Points and cells on a block face, in the face's canonical frame: u runs from
// loop[0] to loop[1], v from loop[0] to loop[3].
struct FaceEntity {
    Quad loop{};
    Label nu = 0;
    Label nv = 0;
    LabelList points;  // (nu + 1) x (nv + 1), u fastest
    std::vector<std::pair<Label, int>> users;  // (block, local face)
    std::vector<LabelList> userCells;          // per user, its cell at each canonical sub-face
    Label patch = -1;
};

// How a block's local indices map to an entity's canonical ones along one direction.
struct AxisMap {
    int axis = 0;
    bool reversed = false;
};

struct FaceFrame {
    FaceEntity* entity = nullptr;
    AxisMap u;
    AxisMap v;
};

struct EdgeFrame {
    EdgeEntity* entity = nullptr;
    AxisMap t;
};

struct BlockData {
    Index3 n{};
    Label cellOffset = 0;
    LabelList pointMap;  // local point (i fastest) -> global point
    std::array<FaceFrame, 6> faces;
    std::array<EdgeFrame, 12> edges;  // index: axis * 4 + side(other axis 1) * 2 + side(2)
    std::array<LabelList, 6> across;  // cell of the neighbour block at each sub-face

    Label point(Label i, Label j, Label k) const
    {
        return pointMap[i + (n[0] + 1) * (j + (n[1] + 1) * k)];
    }
    Label cell(Label i, Label j, Label k) const
    {
        return cellOffset + i + n[0] * (j + n[1] * k);
    }
};

// The two local directions other than `axis`, in increasing order.
std::pair<int, int> otherAxes(int axis)
{
    return {axis == 0 ? 1 : 0, axis == 2 ? 1 : 2};
}

// Index of a sub-face (given by its cell) within a block face on `axis`.
Label subFaceIndex(const Index3& n, int axis, const Index3& cell)
{
    const auto [a, b] = otherAxes(axis);
    return cell[a] + n[a] * cell[b];
}

Label mapped(const AxisMap& m, const Index3& n, const Index3& q, bool cellIndex)
{
    if (!m.reversed) return q[m.axis];
    return n[m.axis] - q[m.axis] - (cellIndex ? 1 : 0);
}

void validate(const BlockMeshDescription& d)
{
    if (!(d.convertToMeters > 0) || !std::isfinite(d.convertToMeters)) {
        fail("convertToMeters must be positive and finite");
    }
    if (d.blocks.empty()) fail("the description has no blocks");
    const Label nVertices = static_cast<Label>(d.vertices.size());
    for (Label v = 0; v < nVertices; ++v) {
        if (!d.vertices[v].allFinite()) fail("vertex " + std::to_string(v) + " is not finite");
    }
    std::int64_t nCells = 0;
    std::int64_t nPoints = 0;
    for (std::size_t b = 0; b < d.blocks.size(); ++b) {
        const BlockDescription& block = d.blocks[b];
        const std::string where = "block " + std::to_string(b);
        for (Label v : block.vertices) {
            if (v < 0 || v >= nVertices) {
                fail(where + " refers to vertex " + std::to_string(v) + " but there are " +
                     std::to_string(nVertices) + " vertices");
            }
        }
        for (int m = 0; m < 8; ++m) {
            for (int m2 = m + 1; m2 < 8; ++m2) {
                if (block.vertices[m] == block.vertices[m2]) {
                    fail(where + " uses vertex " + std::to_string(block.vertices[m]) +
                         " twice; degenerate (collapsed) blocks are not supported");
                }
            }
        }
        for (int a = 0; a < 3; ++a) {
            if (block.cells[a] < 1) {
                fail(where + " has " + std::to_string(block.cells[a]) + " cells in direction " +
                     std::to_string(a + 1) + "; at least 1 is needed");
            }
            if (!(block.simpleGrading[a] > 0) || !std::isfinite(block.simpleGrading[a])) {
                fail(where + " has a non-positive or non-finite expansion ratio in direction " +
                     std::to_string(a + 1));
            }
        }
        // The Jacobian of the trilinear map at each corner, from the three block edges
        // leaving it (oriented along the local axes), must be positive: otherwise the
        // vertex order is left-handed (inside-out block) or the block is folded.
        for (int m = 0; m < 8; ++m) {
            Vec3 e[3];
            for (int a = 0; a < 3; ++a) {
                int side[3] = {hexCorner[m][0], hexCorner[m][1], hexCorner[m][2]};
                side[a] = 1 - side[a];
                const int other = cornerIndex(side[0], side[1], side[2]);
                e[a] = d.vertices[block.vertices[other]] - d.vertices[block.vertices[m]];
                if (hexCorner[m][a] == 1) e[a] = -e[a];
            }
            if (!(e[0].dot(e[1].cross(e[2])) > 0)) {
                fail(where + " is inside-out or folded at its local vertex " + std::to_string(m) +
                     " (vertex " + std::to_string(block.vertices[m]) +
                     "): vertices 0-1-2-3 must turn counter-clockwise seen from vertex 4");
            }
        }
        nCells += std::int64_t{block.cells[0]} * block.cells[1] * block.cells[2];
        nPoints += std::int64_t{block.cells[0] + 1} * (block.cells[1] + 1) * (block.cells[2] + 1);
    }
    // Faces number about three times the cells; all must fit a 32-bit label.
    if (3 * nCells + 6 * nPoints > std::int64_t{INT32_MAX}) {
        fail("the mesh is too large for 32-bit labels (" + std::to_string(nCells) + " cells)");
    }
    for (std::size_t p = 0; p < d.patches.size(); ++p) {
        const BlockPatchDescription& patch = d.patches[p];
        if (patch.name.empty()) fail("patch " + std::to_string(p) + " has no name");
        for (std::size_t p2 = 0; p2 < p; ++p2) {
            if (d.patches[p2].name == patch.name) fail("patch name '" + patch.name + "' is used twice");
        }
        for (const Quad& face : patch.faces) {
            for (Label v : face) {
                if (v < 0 || v >= nVertices) {
                    fail("patch '" + patch.name + "' face " + quadString(face) +
                         " refers to vertex " + std::to_string(v) + " of " +
                         std::to_string(nVertices));
                }
            }
        }
    }
}

Vec3 trilinear(const std::array<Vec3, 8>& c, Scalar x, Scalar y, Scalar z)
{
    return (1 - z) * ((1 - y) * ((1 - x) * c[0] + x * c[1]) + y * ((1 - x) * c[3] + x * c[2])) +
           z * ((1 - y) * ((1 - x) * c[4] + x * c[5]) + y * ((1 - x) * c[7] + x * c[6]));
}

class BlockMesher {
public:
    explicit BlockMesher(const BlockMeshDescription& d) : d_(d) {}

    PolyMesh build()
    {
        createEntities();
        createPoints();
        connectBlocks();
        createInternalFaces();
        createPatchFaces();
        createDefaultPatchFaces();
        return PolyMesh(std::move(points_), std::move(faces_), std::move(owner_),
                        std::move(neighbour_), std::move(patches_));
    }

private:
    void createEntities();
    void createPoints();
    void connectBlocks();
    void createInternalFaces();
    void createPatchFaces();
    void createDefaultPatchFaces();
    void addFace(const BlockData& block, const Index3& cell, int localFace, Label neighbour);
    void addBlockFace(Label block, int localFace);

    const BlockMeshDescription& d_;
    std::vector<BlockData> blocks_;
    LabelList cornerPoints_;
    std::map<std::pair<Label, Label>, std::unique_ptr<EdgeEntity>> edges_;
    std::map<Quad, std::unique_ptr<FaceEntity>> faceEntities_;  // keyed by canonical loop

    VectorList points_;
    std::vector<PolyMesh::Face> faces_;
    LabelList owner_;
    LabelList neighbour_;
    std::vector<Patch> patches_;
};

void BlockMesher::createEntities()
{
    blocks_.resize(d_.blocks.size());
    Label cellOffset = 0;
    for (std::size_t b = 0; b < d_.blocks.size(); ++b) {
        const BlockDescription& desc = d_.blocks[b];
        BlockData& block = blocks_[b];
        block.n = desc.cells;
        block.cellOffset = cellOffset;
        cellOffset += block.n[0] * block.n[1] * block.n[2];

        for (int f = 0; f < 6; ++f) {
            Quad global;
            for (int m = 0; m < 4; ++m) global[m] = desc.vertices[hexFaces[f][m]];
            const CanonicalLoop c = canonicalLoop(global);
            const int corner0 = hexFaces[f][c.start];
            const int corner1 = hexFaces[f][(c.start + 4 + c.direction) % 4];
            const int corner3 = hexFaces[f][(c.start + 4 - c.direction) % 4];
            FaceFrame& frame = block.faces[f];
            frame.u.axis = edgeAxis(corner0, corner1);
            frame.v.axis = edgeAxis(corner0, corner3);
            frame.u.reversed = hexCorner[corner0][frame.u.axis] == 1;
            frame.v.reversed = hexCorner[corner0][frame.v.axis] == 1;
            const Label nu = block.n[frame.u.axis];
            const Label nv = block.n[frame.v.axis];

            std::unique_ptr<FaceEntity>& entity = faceEntities_[c.loop];
            if (!entity) {
                entity = std::make_unique<FaceEntity>();
                entity->loop = c.loop;
                entity->nu = nu;
                entity->nv = nv;
                entity->points.assign((nu + 1) * (nv + 1), -1);
            } else if (entity->nu != nu || entity->nv != nv) {
                const Label other = entity->users.front().first;
                fail("blocks " + std::to_string(other) + " and " + std::to_string(b) +
                     " share the face " + quadString(c.loop) + " but have " +
                     std::to_string(entity->nu) + " x " + std::to_string(entity->nv) + " and " +
                     std::to_string(nu) + " x " + std::to_string(nv) + " cells on it");
            }
            if (entity->users.size() == 2) {
                fail("the face " + quadString(c.loop) + " belongs to more than two blocks (" +
                     std::to_string(entity->users[0].first) + ", " +
                     std::to_string(entity->users[1].first) + ", " + std::to_string(b) + ")");
            }
            entity->users.emplace_back(static_cast<Label>(b), f);
            frame.entity = entity.get();
        }

        for (int axis = 0; axis < 3; ++axis) {
            const auto [a1, a2] = otherAxes(axis);
            for (int s1 = 0; s1 < 2; ++s1) {
                for (int s2 = 0; s2 < 2; ++s2) {
                    int side[3];
                    side[a1] = s1;
                    side[a2] = s2;
                    side[axis] = 0;
                    const int c0 = cornerIndex(side[0], side[1], side[2]);
                    side[axis] = 1;
                    const int c1 = cornerIndex(side[0], side[1], side[2]);
                    const Label g0 = desc.vertices[c0];
                    const Label g1 = desc.vertices[c1];
                    EdgeFrame& frame = block.edges[axis * 4 + s1 * 2 + s2];
                    frame.t.axis = axis;
                    frame.t.reversed = g1 < g0;
                    std::unique_ptr<EdgeEntity>& entity = edges_[{std::min(g0, g1), std::max(g0, g1)}];
                    if (!entity) {
                        entity = std::make_unique<EdgeEntity>();
                        entity->nCells = block.n[axis];
                        entity->firstBlock = static_cast<Label>(b);
                        entity->points.assign(block.n[axis] + 1, -1);
                    } else if (entity->nCells != block.n[axis]) {
                        fail("blocks " + std::to_string(entity->firstBlock) + " and " +
                             std::to_string(b) + " share the edge " + std::to_string(g0) + "-" +
                             std::to_string(g1) + " but have " + std::to_string(entity->nCells) +
                             " and " + std::to_string(block.n[axis]) + " cells along it");
                    }
                    frame.entity = entity.get();
                }
            }
        }
    }
}

void BlockMesher::createPoints()
{
    cornerPoints_.assign(d_.vertices.size(), -1);
    // Points that two blocks share are merged by their vertex indices; their positions
    // from the two blocks must agree (they do unless gradings along a shared edge
    // differ). The tolerance is relative to the extent of the vertices, far above
    // round-off (1e-16) and far below any cell width a mesher would produce.
    Vec3 lo = d_.vertices.front();
    Vec3 hi = lo;
    for (const Vec3& v : d_.vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    const Scalar tolerance = 1e-9 * d_.convertToMeters * (hi - lo).norm();

    std::size_t nLocalPoints = 0;
    for (const BlockData& block : blocks_) {
        nLocalPoints += std::size_t(block.n[0] + 1) * (block.n[1] + 1) * (block.n[2] + 1);
    }
    points_.reserve(nLocalPoints);

    for (std::size_t b = 0; b < blocks_.size(); ++b) {
        BlockData& block = blocks_[b];
        const BlockDescription& desc = d_.blocks[b];
        const Index3& n = block.n;
        std::array<Vec3, 8> corners;
        for (int m = 0; m < 8; ++m) corners[m] = d_.vertices[desc.vertices[m]];
        const ScalarList lx = gradedEdgeParameters(n[0], desc.simpleGrading[0]);
        const ScalarList ly = gradedEdgeParameters(n[1], desc.simpleGrading[1]);
        const ScalarList lz = gradedEdgeParameters(n[2], desc.simpleGrading[2]);
        block.pointMap.resize(std::size_t(n[0] + 1) * (n[1] + 1) * (n[2] + 1));

        std::size_t local = 0;
        for (Label k = 0; k <= n[2]; ++k) {
            for (Label j = 0; j <= n[1]; ++j) {
                for (Label i = 0; i <= n[0]; ++i, ++local) {
                    const Index3 q{i, j, k};
                    int side[3];
                    int nOnBoundary = 0;
                    for (int a = 0; a < 3; ++a) {
                        side[a] = q[a] == 0 ? 0 : (q[a] == n[a] ? 1 : -1);
                        if (side[a] >= 0) ++nOnBoundary;
                    }
                    Label* slot = nullptr;
                    if (nOnBoundary == 3) {
                        slot = &cornerPoints_[desc.vertices[cornerIndex(side[0], side[1], side[2])]];
                    } else if (nOnBoundary == 2) {
                        const int axis = side[0] < 0 ? 0 : (side[1] < 0 ? 1 : 2);
                        const auto [a1, a2] = otherAxes(axis);
                        const EdgeFrame& e = block.edges[axis * 4 + side[a1] * 2 + side[a2]];
                        slot = &e.entity->points[mapped(e.t, n, q, false)];
                    } else if (nOnBoundary == 1) {
                        const int axis = side[0] >= 0 ? 0 : (side[1] >= 0 ? 1 : 2);
                        const FaceFrame& f = block.faces[axis * 2 + side[axis]];
                        slot = &f.entity->points[mapped(f.u, n, q, false) +
                                                 (f.entity->nu + 1) * mapped(f.v, n, q, false)];
                    }
                    const Vec3 p = d_.convertToMeters * trilinear(corners, lx[i], ly[j], lz[k]);
                    if (slot != nullptr && *slot >= 0) {
                        if ((p - points_[*slot]).norm() > tolerance) {
                            std::ostringstream s;
                            s << "block " << b << " puts point (" << i << ' ' << j << ' ' << k
                              << ") at (" << p.transpose() << ") but an earlier block puts the "
                              << "same point at (" << points_[*slot].transpose()
                              << "); the gradings along a shared edge or face differ";
                            fail(s.str());
                        }
                        block.pointMap[local] = *slot;
                    } else {
                        const Label id = static_cast<Label>(points_.size());
                        points_.push_back(p);
                        block.pointMap[local] = id;
                        if (slot != nullptr) *slot = id;
                    }
                }
            }
        }
    }
}

void BlockMesher::connectBlocks()
{
    for (auto& [key, entity] : faceEntities_) {
        entity->userCells.resize(entity->users.size());
        for (std::size_t u = 0; u < entity->users.size(); ++u) {
            const auto [b, f] = entity->users[u];
            const BlockData& block = blocks_[b];
            const FaceFrame& frame = block.faces[f];
            const int axis = f / 2;
            const auto [a1, a2] = otherAxes(axis);
            LabelList& cells = entity->userCells[u];
            cells.assign(entity->nu * entity->nv, -1);
            Index3 c{};
            c[axis] = f % 2 == 0 ? 0 : block.n[axis] - 1;
            for (c[a2] = 0; c[a2] < block.n[a2]; ++c[a2]) {
                for (c[a1] = 0; c[a1] < block.n[a1]; ++c[a1]) {
                    const Label canonical = mapped(frame.u, block.n, c, true) +
                                            entity->nu * mapped(frame.v, block.n, c, true);
                    cells[canonical] = block.cell(c[0], c[1], c[2]);
                }
            }
        }
        if (entity->users.size() != 2) continue;
        for (std::size_t u = 0; u < 2; ++u) {
            const auto [b, f] = entity->users[u];
            BlockData& block = blocks_[b];
            const FaceFrame& frame = block.faces[f];
            const int axis = f / 2;
            const auto [a1, a2] = otherAxes(axis);
            const LabelList& otherCells = entity->userCells[1 - u];
            LabelList& across = block.across[f];
            across.assign(block.n[a1] * block.n[a2], -1);
            Index3 c{};
            c[axis] = f % 2 == 0 ? 0 : block.n[axis] - 1;
            for (c[a2] = 0; c[a2] < block.n[a2]; ++c[a2]) {
                for (c[a1] = 0; c[a1] < block.n[a1]; ++c[a1]) {
                    const Label canonical = mapped(frame.u, block.n, c, true) +
                                            entity->nu * mapped(frame.v, block.n, c, true);
                    across[subFaceIndex(block.n, axis, c)] = otherCells[canonical];
                }
            }
        }
    }
}

void BlockMesher::addFace(const BlockData& block, const Index3& c, int localFace, Label neighbour)
{
    const Label i = c[0], j = c[1], k = c[2];
    const Label cellPoints[8] = {block.point(i, j, k),         block.point(i + 1, j, k),
                                 block.point(i + 1, j + 1, k), block.point(i, j + 1, k),
                                 block.point(i, j, k + 1),     block.point(i + 1, j, k + 1),
                                 block.point(i + 1, j + 1, k + 1), block.point(i, j + 1, k + 1)};
    PolyMesh::Face face(4);
    for (int m = 0; m < 4; ++m) face[m] = cellPoints[hexFaces[localFace][m]];
    faces_.push_back(std::move(face));
    owner_.push_back(block.cell(i, j, k));
    if (neighbour >= 0) neighbour_.push_back(neighbour);
}

void BlockMesher::createInternalFaces()
{
    Label nCells = 0;
    for (const BlockData& block : blocks_) nCells += block.n[0] * block.n[1] * block.n[2];
    faces_.reserve(3 * std::size_t(nCells) + 64);
    owner_.reserve(faces_.capacity());
    neighbour_.reserve(3 * std::size_t(nCells));

    // Walking the cells in order and each cell's higher neighbours in increasing order
    // gives the upper-triangular order directly.
    for (const BlockData& block : blocks_) {
        const Index3& n = block.n;
        Index3 c{};
        for (c[2] = 0; c[2] < n[2]; ++c[2]) {
            for (c[1] = 0; c[1] < n[1]; ++c[1]) {
                for (c[0] = 0; c[0] < n[0]; ++c[0]) {
                    const Label cell = block.cell(c[0], c[1], c[2]);
                    std::pair<Label, int> higher[6];
                    int nHigher = 0;
                    for (int f = 0; f < 6; ++f) {
                        const int axis = f / 2;
                        const bool upper = f % 2 == 1;
                        const bool onBlockFace = upper ? c[axis] == n[axis] - 1 : c[axis] == 0;
                        Label neighbour = -1;
                        if (!onBlockFace) {
                            Index3 next = c;
                            next[axis] += upper ? 1 : -1;
                            neighbour = block.cell(next[0], next[1], next[2]);
                        } else if (!block.across[f].empty()) {
                            neighbour = block.across[f][subFaceIndex(n, axis, c)];
                        }
                        if (neighbour > cell) higher[nHigher++] = {neighbour, f};
                    }
                    // Insertion sort of at most 6 entries (std::sort here also trips GCC 12's
                    // -Warray-bounds at -O2).
                    for (int a = 1; a < nHigher; ++a) {
                        for (int b = a; b > 0 && higher[b] < higher[b - 1]; --b) {
                            std::swap(higher[b], higher[b - 1]);
                        }
                    }
                    for (int h = 0; h < nHigher; ++h) {
                        addFace(block, c, higher[h].second, higher[h].first);
                    }
                }
            }
        }
    }
}

void BlockMesher::addBlockFace(Label b, int f)
{
    // blockMesh's order within a block face: for x faces k then j (j fastest), for y
    // faces i then k, for z faces i then j.
    const BlockData& block = blocks_[b];
    const int axis = f / 2;
    constexpr int outerAxis[3] = {2, 0, 0};
    constexpr int innerAxis[3] = {1, 2, 1};
    const int outer = outerAxis[axis];
    const int inner = innerAxis[axis];
    Index3 cell{};
    cell[axis] = f % 2 == 0 ? 0 : block.n[axis] - 1;
    for (cell[outer] = 0; cell[outer] < block.n[outer]; ++cell[outer]) {
        for (cell[inner] = 0; cell[inner] < block.n[inner]; ++cell[inner]) {
            addFace(block, cell, f, -1);
        }
    }
}

void BlockMesher::createPatchFaces()
{
    for (std::size_t p = 0; p < d_.patches.size(); ++p) {
        const BlockPatchDescription& desc = d_.patches[p];
        Patch patch{desc.name, desc.type, static_cast<Label>(faces_.size()), 0};
        for (const Quad& quad : desc.faces) {
            const std::string where = "patch '" + desc.name + "' face " + quadString(quad);
            const CanonicalLoop c = canonicalLoop(quad);
            const auto found = faceEntities_.find(c.loop);
            if (found == faceEntities_.end()) {
                std::vector<Label> sorted(quad.begin(), quad.end());
                std::sort(sorted.begin(), sorted.end());
                for (const auto& [key, entity] : faceEntities_) {
                    Quad keySorted = key;
                    std::sort(keySorted.begin(), keySorted.end());
                    if (std::equal(sorted.begin(), sorted.end(), keySorted.begin())) {
                        fail(where + " has the vertices of the block face " + quadString(key) +
                             " but not in loop order");
                    }
                }
                fail(where + " is not a face of any block");
            }
            FaceEntity& entity = *found->second;
            if (entity.users.size() == 2) {
                fail(where + " lies between blocks " + std::to_string(entity.users[0].first) +
                     " and " + std::to_string(entity.users[1].first) + ", not on the boundary");
            }
            if (entity.patch >= 0) {
                fail(where + " is already in patch '" + d_.patches[entity.patch].name + "'");
            }
            entity.patch = static_cast<Label>(p);

            addBlockFace(entity.users.front().first, entity.users.front().second);
        }
        patch.size = static_cast<Label>(faces_.size()) - patch.start;
        patches_.push_back(std::move(patch));
    }
}

void BlockMesher::createDefaultPatchFaces()
{
    // blockMesh collects the unassigned block faces block by block, in face order.
    const Label start = static_cast<Label>(faces_.size());
    for (std::size_t b = 0; b < blocks_.size(); ++b) {
        for (int f = 0; f < 6; ++f) {
            const FaceEntity& entity = *blocks_[b].faces[f].entity;
            if (entity.users.size() == 1 && entity.patch < 0) {
                addBlockFace(static_cast<Label>(b), f);
            }
        }
    }
    const Label size = static_cast<Label>(faces_.size()) - start;
    if (size == 0) return;
    for (const Patch& patch : patches_) {
        if (patch.name == d_.defaultPatchName) {
            fail("the default patch '" + d_.defaultPatchName + "' gets " + std::to_string(size) +
                 " faces but a patch of that name is already listed");
        }
    }
    patches_.push_back(Patch{d_.defaultPatchName, d_.defaultPatchType, start, size});
}

}  // namespace

ScalarList gradedEdgeParameters(Label n, Scalar expansionRatio)
{
    if (n < 1) fail("an edge needs at least one cell, got " + std::to_string(n));
    if (!(expansionRatio > 0) || !std::isfinite(expansionRatio)) {
        fail("the expansion ratio must be positive and finite");
    }
    ScalarList lambda(n + 1);
    if (n == 1 || expansionRatio == 1.0) {
        for (Label i = 0; i <= n; ++i) lambda[i] = static_cast<Scalar>(i) / n;
        return lambda;
    }
    // Widths w_i = w_0 r^i with r^(n-1) = expansionRatio, so lambda_i = (r^i - 1)/(r^n - 1);
    // expm1 keeps this accurate when r is close to 1.
    const Scalar logR = std::log(expansionRatio) / (n - 1);
    const Scalar denominator = std::expm1(n * logR);
    for (Label i = 0; i <= n; ++i) lambda[i] = std::expm1(i * logR) / denominator;
    lambda[0] = 0.0;
    lambda[n] = 1.0;
    return lambda;
}

PolyMesh generateBlockMesh(const BlockMeshDescription& description)
{
    validate(description);
    return BlockMesher(description).build();
}

}  // namespace keelson
