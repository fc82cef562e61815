#include "solver/meshMotion/PatchDistance.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace keelson {

namespace {

constexpr Label leafSize = 4;

Vec3 centroid(const Vec3& a, const Vec3& b, const Vec3& c)
{
    return (a + b + c) / 3.0;
}

// The closest point to x on the segment [a, b].
Vec3 closestPointOnSegment(const Vec3& x, const Vec3& a, const Vec3& b)
{
    const Vec3 ab = b - a;
    const Scalar length2 = ab.squaredNorm();
    if (length2 == 0) return a;
    const Scalar t = std::clamp((x - a).dot(ab) / length2, 0.0, 1.0);
    return a + t * ab;
}

}  // namespace

Vec3 closestPointOnTriangle(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c)
{
    // Barycentric regions of the triangle (vertex, edge or face region of x).
    const Vec3 ab = b - a, ac = c - a, ax = x - a;
    const Scalar d1 = ab.dot(ax), d2 = ac.dot(ax);
    if (d1 <= 0 && d2 <= 0) return a;
    const Vec3 bx = x - b;
    const Scalar d3 = ab.dot(bx), d4 = ac.dot(bx);
    if (d3 >= 0 && d4 <= d3) return b;
    const Vec3 cx = x - c;
    const Scalar d5 = ab.dot(cx), d6 = ac.dot(cx);
    if (d6 >= 0 && d5 <= d6) return c;

    const Scalar vc = d1 * d4 - d3 * d2;
    const Scalar vb = d5 * d2 - d1 * d6;
    const Scalar va = d3 * d6 - d5 * d4;
    const Scalar sum = va + vb + vc;
    // A degenerate (zero-area) triangle: its closest point lies on one of its edges.
    if (!(sum > 0)) {
        const Vec3 candidates[3] = {closestPointOnSegment(x, a, b), closestPointOnSegment(x, b, c),
                                    closestPointOnSegment(x, c, a)};
        Vec3 best = candidates[0];
        for (const Vec3& p : candidates) {
            if ((p - x).squaredNorm() < (best - x).squaredNorm()) best = p;
        }
        return best;
    }
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
    }
    return a + (vb / sum) * ab + (vc / sum) * ac;
}

PatchDistance::PatchDistance(const PolyMesh& mesh, const LabelList& patches)
{
    const VectorList& points = mesh.points();
    for (Label patchIndex : patches) {
        if (patchIndex < 0 || patchIndex >= static_cast<Label>(mesh.patches().size())) {
            throw std::invalid_argument("patch distance: patch index " +
                                        std::to_string(patchIndex) + " is out of range");
        }
        const Patch& patch = mesh.patches()[patchIndex];
        for (Label f = patch.start; f < patch.start + patch.size; ++f) {
            const PolyMesh::FaceRef face = mesh.faces()[f];
            if (face.size() == 3) {
                triangles_.push_back({points[face[0]], points[face[1]], points[face[2]]});
                continue;
            }
            Vec3 middle = Vec3::Zero();
            for (Label p : face) middle += points[p];
            middle /= static_cast<Scalar>(face.size());
            for (std::size_t i = 0; i < face.size(); ++i) {
                triangles_.push_back(
                    {points[face[i]], points[face[(i + 1) % face.size()]], middle});
            }
        }
    }
    if (triangles_.empty()) {
        throw std::invalid_argument("patch distance: the patches have no faces");
    }
    nodes_.reserve(2 * triangles_.size() / leafSize + 2);
    build(0, static_cast<Label>(triangles_.size()));
}

Label PatchDistance::build(Label first, Label count)
{
    const Label index = static_cast<Label>(nodes_.size());
    nodes_.emplace_back();
    Eigen::AlignedBox3d box;
    Eigen::AlignedBox3d centroidBox;
    for (Label t = first; t < first + count; ++t) {
        const Triangle& tri = triangles_[t];
        box.extend(tri.a).extend(tri.b).extend(tri.c);
        centroidBox.extend(centroid(tri.a, tri.b, tri.c));
    }
    nodes_[index].box = box;
    if (count <= leafSize) {
        nodes_[index].first = first;
        nodes_[index].count = count;
        return index;
    }
    // Median split along the longest extent of the triangle centroids.
    Eigen::Index axis = 0;
    centroidBox.sizes().maxCoeff(&axis);
    const auto begin = triangles_.begin() + first;
    const auto middle = begin + count / 2;
    std::nth_element(begin, middle, begin + count, [axis](const Triangle& p, const Triangle& q) {
        return centroid(p.a, p.b, p.c)[axis] < centroid(q.a, q.b, q.c)[axis];
    });
    build(first, count / 2);
    const Label right = build(first + count / 2, count - count / 2);
    nodes_[index].right = right;
    return index;
}

Scalar PatchDistance::distance(const Vec3& x) const
{
    Scalar best2 = std::numeric_limits<Scalar>::max();
    std::vector<Label> stack{0};
    stack.reserve(64);
    while (!stack.empty()) {
        const Label index = stack.back();
        const Node& node = nodes_[index];
        stack.pop_back();
        if (node.box.squaredExteriorDistance(x) >= best2) continue;
        if (node.count > 0) {
            for (Label t = node.first; t < node.first + node.count; ++t) {
                const Triangle& tri = triangles_[t];
                best2 = std::min(
                    best2, (closestPointOnTriangle(x, tri.a, tri.b, tri.c) - x).squaredNorm());
            }
            continue;
        }
        // The nearer child is visited first (pushed last) so the bound tightens early.
        const Label left = index + 1;
        const Scalar leftDistance = nodes_[left].box.squaredExteriorDistance(x);
        const Scalar rightDistance = nodes_[node.right].box.squaredExteriorDistance(x);
        if (leftDistance < rightDistance) {
            stack.push_back(node.right);
            stack.push_back(left);
        } else {
            stack.push_back(left);
            stack.push_back(node.right);
        }
    }
    return std::sqrt(best2);
}

}  // namespace keelson
