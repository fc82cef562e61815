#include "solver/mesh/BodyInTankBlocks.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

#include "solver/mesh/BlockMesher.h"
#include "solver/mesh/MeshCheck.h"

namespace keelson::bodyInTank {

namespace {

// BlockMesher's local block faces (x-min, x-max, y-min, y-max, z-min, z-max) and corners.
constexpr int hexFaces[6][4] = {{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4},
                                {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}};
constexpr int hexCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                 {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
constexpr int bodyFace = 4;  // the O-grid blocks' local z-min face lies on the body

// Position of a normalised box-face coordinate q in [-1, 1] on the box face (header).
Scalar boxFaceMap(CubeSphereMap map, Scalar q)
{
    return map == CubeSphereMap::Equiangular ? std::tan(0.25 * std::numbers::pi * q) : q;
}

// Half-width of the straight inner box whose corners lie on the body: the O-grid blocks
// of the straight mesh run from its faces to the outer box's faces.
Scalar innerHalfWidth(const Layout& l)
{
    return l.radius / std::sqrt(static_cast<Scalar>(l.nBodyAxes));
}

// Per axis, the five breakpoints tank-min, C - c, C, C + c, tank-max and the four slots
// between them. The extrusion axis of a 2D layout uses slot 2 only (its range at
// breakpoints 2 and 3).
struct AxisLattice {
    std::array<Scalar, 5> breaks{};
    std::array<bool, 4> present{};
    std::array<Label, 4> cells{};
    std::array<Scalar, 4> grading{};
};

AxisLattice axisLattice(const Layout& l, int axis)
{
    AxisLattice a;
    if (axis >= l.nBodyAxes) {
        a.breaks = {l.tankMin[axis], l.tankMin[axis], l.tankMin[axis], l.tankMax[axis],
                    l.tankMax[axis]};
        a.present = {false, false, true, false};
        a.cells = {0, 0, 1, 0};
        a.grading = {1, 1, 1, 1};
        return a;
    }
    const Scalar c = l.centre[axis];
    const Scalar h = l.boxHalfWidth;
    a.breaks = {l.tankMin[axis], c - h, c, c + h, l.tankMax[axis]};
    const TankWall& low = l.walls[2 * axis];
    const TankWall& high = l.walls[2 * axis + 1];
    a.present = {!l.cut[axis] && a.breaks[0] < a.breaks[1], !l.cut[axis], true,
                 a.breaks[3] < a.breaks[4]};
    a.cells = {low.cells, l.halfEdgeCells, l.halfEdgeCells, high.cells};
    // BlockMesher's grading is last / first along the axis; the wall expansion is the
    // cell at the wall over the cell at the box.
    a.grading = {1 / low.expansion, 1, 1, high.expansion};
    return a;
}

struct Block {
    std::array<Label, 8> vertices{};
    std::array<Label, 3> cells{};
    std::array<Scalar, 3> grading{};
    bool oGrid = false;
};

class LayoutBlocks {
public:
    explicit LayoutBlocks(const Layout& l) : l_(l)
    {
        for (int a = 0; a < 3; ++a) axes_[a] = axisLattice(l, a);
        addTankBlocks();
        addOGridBlocks();
    }

    BlockMeshDescription description() const;

private:
    // A vertex of the outer lattice (inner = false) at breakpoints b, or of the straight
    // inner box (inner = true) at normalised body-axis coordinates b - 2 in {-1, 0, 1}.
    Label vertex(bool inner, const std::array<int, 3>& b);
    void addTankBlocks();
    void addOGridBlocks();
    std::string classify(const std::array<Label, 4>& face) const;

    const Layout& l_;
    std::array<AxisLattice, 3> axes_;
    VectorList vertices_;
    std::map<std::array<int, 4>, Label> vertexIndex_;
    std::vector<Block> blocks_;
};

Label LayoutBlocks::vertex(bool inner, const std::array<int, 3>& b)
{
    const std::array<int, 4> key{inner ? 1 : 0, b[0], b[1], b[2]};
    const auto found = vertexIndex_.find(key);
    if (found != vertexIndex_.end()) return found->second;
    Vec3 p;
    for (int a = 0; a < 3; ++a) {
        p[a] = inner && a < l_.nBodyAxes ? l_.centre[a] + innerHalfWidth(l_) * (b[a] - 2)
                                         : axes_[a].breaks[b[a]];
    }
    vertices_.push_back(p);
    const Label index = static_cast<Label>(vertices_.size()) - 1;
    vertexIndex_.emplace(key, index);
    return index;
}

void LayoutBlocks::addTankBlocks()
{
    std::array<int, 3> s{};
    for (s[2] = 0; s[2] < 4; ++s[2]) {
        for (s[1] = 0; s[1] < 4; ++s[1]) {
            for (s[0] = 0; s[0] < 4; ++s[0]) {
                bool present = true;
                bool inBox = true;
                for (int a = 0; a < 3; ++a) {
                    present = present && axes_[a].present[s[a]];
                    if (a < l_.nBodyAxes) inBox = inBox && (s[a] == 1 || s[a] == 2);
                }
                if (!present || inBox) continue;
                Block block;
                for (int m = 0; m < 8; ++m) {
                    block.vertices[m] = vertex(
                        false,
                        {s[0] + hexCorner[m][0], s[1] + hexCorner[m][1], s[2] + hexCorner[m][2]});
                }
                for (int a = 0; a < 3; ++a) {
                    block.cells[a] = axes_[a].cells[s[a]];
                    block.grading[a] = axes_[a].grading[s[a]];
                }
                blocks_.push_back(block);
            }
        }
    }
}

// Sign of the permutation (a0, a1, a2) of (0, 1, 2).
int permutationSign(const std::array<int, 3>& a)
{
    const int inversions = (a[0] > a[1]) + (a[0] > a[2]) + (a[1] > a[2]);
    return inversions % 2 == 0 ? 1 : -1;
}

void LayoutBlocks::addOGridBlocks()
{
    for (int k = 0; k < l_.nBodyAxes; ++k) {
        for (int sigma : {-1, 1}) {
            if (sigma < 0 && l_.cut[k]) continue;
            // Local axes: two tangential ones (2D: the tangential axis and z), then the
            // radial axis pointing away from the body.
            const int t1 = (k + 1) % 3;
            const int t2 = (k + 2) % 3;
            std::array<int, 3> axis =
                l_.nBodyAxes == 3 || t1 != 2 ? std::array{t1, t2, k} : std::array{t2, t1, k};
            std::array<int, 3> dir{1, 1, sigma};
            if (permutationSign(axis) * sigma < 0) dir[0] = -1;
            const bool tangential1 = axis[1] < l_.nBodyAxes;
            for (int h0 : {-1, 1}) {
                for (int h1 : {-1, 1}) {
                    if (!tangential1 && h1 < 0) continue;
                    if ((h0 < 0 && l_.cut[axis[0]]) || (tangential1 && h1 < 0 && l_.cut[axis[1]])) {
                        continue;
                    }
                    const std::array<int, 2> half{h0, h1};
                    Block block;
                    block.oGrid = true;
                    for (int m = 0; m < 8; ++m) {
                        std::array<int, 3> b{};
                        for (int local = 0; local < 2; ++local) {
                            const int g = axis[local];
                            const int xi = hexCorner[m][local];
                            if (g >= l_.nBodyAxes) {
                                b[g] = 2 + xi;  // the extrusion range
                                continue;
                            }
                            // The quadrant spans normalised coordinates 0 and half[local],
                            // ordered along the local direction.
                            const int lowEnd = dir[local] > 0 ? std::min(0, half[local])
                                                              : std::max(0, half[local]);
                            const int highEnd = lowEnd == 0 ? half[local] : 0;
                            b[g] = 2 + (xi == 0 ? lowEnd : highEnd);
                        }
                        b[k] = 2 + sigma;
                        block.vertices[m] = vertex(hexCorner[m][2] == 0, b);
                    }
                    for (int local = 0; local < 2; ++local) {
                        block.cells[local] = axis[local] < l_.nBodyAxes ? l_.halfEdgeCells : 1;
                        block.grading[local] = 1;
                    }
                    block.cells[2] = l_.radialCells;
                    block.grading[2] = l_.radialExpansion;
                    blocks_.push_back(block);
                }
            }
        }
    }
}

// The patch of a boundary block face (not on the body), from the plane it lies on.
std::string LayoutBlocks::classify(const std::array<Label, 4>& face) const
{
    Vec3 centroid = Vec3::Zero();
    for (Label v : face) centroid += vertices_[v] / 4;
    const Scalar tolerance = 1e-9 * (l_.tankMax - l_.tankMin).norm();
    for (int a = 0; a < 3; ++a) {
        if (a >= l_.nBodyAxes) {
            const bool front = std::abs(centroid[a] - l_.tankMin[a]) < tolerance;
            if (front || std::abs(centroid[a] - l_.tankMax[a]) < tolerance) {
                return l_.emptyPatchName;
            }
            continue;
        }
        if (l_.cut[a] && std::abs(centroid[a] - l_.centre[a]) < tolerance) {
            return symmetryPatchName(a);
        }
        if (!l_.cut[a] && std::abs(centroid[a] - l_.tankMin[a]) < tolerance) {
            return l_.walls[2 * a].patchName;
        }
        if (std::abs(centroid[a] - l_.tankMax[a]) < tolerance) {
            return l_.walls[2 * a + 1].patchName;
        }
    }
    throw std::logic_error("body-in-tank mesh: a boundary block face at (" +
                           std::to_string(centroid.x()) + ", " + std::to_string(centroid.y()) +
                           ", " + std::to_string(centroid.z()) + ") lies on no tank plane");
}

BlockMeshDescription LayoutBlocks::description() const
{
    BlockMeshDescription d;
    d.vertices = vertices_;
    // Patches in the documented order; walls sharing a name merge into the first.
    std::vector<BlockPatchDescription> patches{{l_.bodyPatchName, PatchType::Wall, {}}};
    auto addPatch = [&](const std::string& name, PatchType type) {
        for (const BlockPatchDescription& p : patches) {
            if (p.name == name) return;
        }
        patches.push_back({name, type, {}});
    };
    for (int a = 0; a < l_.nBodyAxes; ++a) {
        if (!l_.cut[a]) addPatch(l_.walls[2 * a].patchName, l_.walls[2 * a].patchType);
        addPatch(l_.walls[2 * a + 1].patchName, l_.walls[2 * a + 1].patchType);
    }
    for (int a = 0; a < l_.nBodyAxes; ++a) {
        if (l_.cut[a]) addPatch(symmetryPatchName(a), PatchType::Symmetry);
    }
    if (l_.nBodyAxes == 2) addPatch(l_.emptyPatchName, PatchType::Empty);

    // Block faces met once are boundary faces.
    std::map<std::array<Label, 4>, int> uses;
    auto faceOf = [](const Block& block, int f) {
        std::array<Label, 4> q{};
        for (int m = 0; m < 4; ++m) q[m] = block.vertices[hexFaces[f][m]];
        return q;
    };
    auto sorted = [](std::array<Label, 4> q) {
        std::sort(q.begin(), q.end());
        return q;
    };
    for (const Block& block : blocks_) {
        for (int f = 0; f < 6; ++f) ++uses[sorted(faceOf(block, f))];
    }
    for (const Block& block : blocks_) {
        d.blocks.push_back({block.vertices, block.cells, block.grading});
        for (int f = 0; f < 6; ++f) {
            const std::array<Label, 4> q = faceOf(block, f);
            if (uses[sorted(q)] != 1) continue;
            const std::string name = block.oGrid && f == bodyFace ? l_.bodyPatchName : classify(q);
            for (BlockPatchDescription& p : patches) {
                if (p.name == name) p.faces.push_back(q);
            }
        }
    }
    std::erase_if(patches, [](const BlockPatchDescription& p) { return p.faces.empty(); });
    d.patches = patches;
    d.defaultPatchName = "unassignedBlockFaces";
    d.defaultPatchType = PatchType::Patch;
    return d;
}

// Where a point of the straight block mesh goes (header: the box faces carry the map f,
// the O-grid lines are radial, graded as the straight blocks are).
Vec3 curvedPoint(const Layout& l, const Vec3& straight)
{
    const int n = l.nBodyAxes;
    const Scalar h = l.boxHalfWidth;
    Vec3 d = straight - l.centre;
    int k = 0;
    for (int a = 1; a < n; ++a) {
        if (std::abs(d[a]) > std::abs(d[k])) k = a;
    }
    const Scalar s = std::abs(d[k]);
    if (s >= h) {
        for (int a = 0; a < n; ++a) {
            if (std::abs(d[a]) < h) d[a] = h * boxFaceMap(l.map, d[a] / h);
        }
        return l.centre + d;
    }
    const Scalar inner = innerHalfWidth(l);
    Scalar zeta = std::clamp((s - inner) / (h - inner), Scalar(0), Scalar(1));
    // The straight body points carry round-off; the body points must lie on the body.
    if (zeta < 1e-12) zeta = 0;
    Vec3 direction = Vec3::Zero();
    for (int a = 0; a < n; ++a) {
        direction[a] = a == k ? (d[k] > 0 ? 1.0 : -1.0) : boxFaceMap(l.map, d[a] / s);
    }
    const Scalar boxDistance = h * direction.norm();
    // The shells: the sphere of radius R + zeta (c - R) plus zeta^m of the box's excess
    // over it along the line (header: shellRounding).
    const Scalar radius =
        l.radius + zeta * (h - l.radius) + std::pow(zeta, l.shellRounding) * (boxDistance - h);
    direction.normalize();
    Vec3 p = straight;
    for (int a = 0; a < n; ++a) p[a] = l.centre[a] + radius * direction[a];
    return p;
}

}  // namespace

std::string symmetryPatchName(int axis)
{
    return std::string("symmetry") + "XYZ"[axis];
}

PolyMesh generateBodyInTankMesh(const Layout& layout)
{
    const BlockMeshDescription description = LayoutBlocks(layout).description();
    const PolyMesh straight = generateBlockMesh(description);
    if (straight.findPatch(description.defaultPatchName) >= 0) {
        throw std::logic_error("body-in-tank mesh: block faces left in no patch");
    }
    VectorList points = straight.points();
    for (Vec3& p : points) p = curvedPoint(layout, p);
    PolyMesh mesh(std::move(points), straight.faces(), straight.owner(), straight.neighbour(),
                  straight.patches());
    requireValidMesh(mesh, layout.nBodyAxes == 3 ? "sphere-in-tank mesh" : "cylinder-in-tank mesh");
    return mesh;
}

}  // namespace keelson::bodyInTank
