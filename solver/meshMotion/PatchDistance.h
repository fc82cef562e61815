#pragma once
// Exact distance from any point to the nearest face of a set of patches (e.g. the body),
// for the distance-based diffusivities and the inner-region blend of the mesh motion.
//
// The patch faces are split into triangles the way PolyMesh splits them (a fan about the
// face's point average; triangles as they are) and held in a bounding-box tree, so a query
// costs about log(nTriangles) box tests instead of one test per triangle.

#include <vector>

#include "solver/core/Types.h"
#include "solver/mesh/PolyMesh.h"

namespace keelson {

class PatchDistance {
public:
    // The patches' faces at the mesh's current points. Throws std::invalid_argument if a
    // patch index is out of range or the patches have no faces.
    PatchDistance(const PolyMesh& mesh, const LabelList& patches);

    Scalar distance(const Vec3& x) const;
    Label nTriangles() const { return static_cast<Label>(triangles_.size()); }

private:
    struct Triangle {
        Vec3 a, b, c;
    };
    struct Node {
        Eigen::AlignedBox3d box;
        Label first = 0;   // leaf: triangles [first, first + count)
        Label count = 0;   // 0 for an inner node
        Label right = -1;  // inner node: the second child (the first follows the node)
    };

    Label build(Label first, Label count);

    std::vector<Triangle> triangles_;
    std::vector<Node> nodes_;
};

// Closest point to x on the triangle (a, b, c), degenerate triangles included.
Vec3 closestPointOnTriangle(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace keelson
