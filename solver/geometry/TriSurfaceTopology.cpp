#include "solver/geometry/TriSurfaceTopology.h"

#include <algorithm>
#include <cstdint>

namespace keelson {

namespace {

struct HalfEdge {
    std::uint64_t key;  // (min point << 32) | max point
    Label triangle;
    Label side;
};

std::uint64_t edgeKey(Label p, Label q)
{
    const auto lo = static_cast<std::uint64_t>(std::min(p, q));
    const auto hi = static_cast<std::uint64_t>(std::max(p, q));
    return (lo << 32) | hi;
}

}  // namespace

bool traversesForward(const TriSurface::Triangle& t, Label p, Label q)
{
    for (int k = 0; k < 3; ++k) {
        if (t[k] == p && t[(k + 1) % 3] == q) {
            return true;
        }
    }
    return false;
}

TriSurfaceTopology::TriSurfaceTopology(const TriSurface& surface)
{
    const auto& triangles = surface.triangles();
    std::vector<HalfEdge> halfEdges;
    halfEdges.reserve(3 * triangles.size());
    triangleEdges_.assign(triangles.size(), {-1, -1, -1});
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        for (Label k = 0; k < 3; ++k) {
            const Label p = triangles[t][k];
            const Label q = triangles[t][(k + 1) % 3];
            if (p != q) {
                halfEdges.push_back({edgeKey(p, q), static_cast<Label>(t), k});
            }
        }
    }
    std::sort(halfEdges.begin(), halfEdges.end(), [](const HalfEdge& a, const HalfEdge& b) {
        return a.key < b.key || (a.key == b.key && a.triangle < b.triangle);
    });

    edgeStart_.push_back(0);
    edgeTriangleList_.reserve(halfEdges.size());
    for (std::size_t i = 0; i < halfEdges.size();) {
        std::size_t j = i;
        const auto e = static_cast<Label>(edges_.size());
        while (j < halfEdges.size() && halfEdges[j].key == halfEdges[i].key) {
            edgeTriangleList_.push_back(halfEdges[j].triangle);
            triangleEdges_[halfEdges[j].triangle][halfEdges[j].side] = e;
            ++j;
        }
        edges_.push_back({static_cast<Label>(halfEdges[i].key >> 32),
                          static_cast<Label>(halfEdges[i].key & 0xffffffffu)});
        edgeStart_.push_back(static_cast<Label>(edgeTriangleList_.size()));
        const std::size_t count = j - i;
        if (count == 1) {
            openEdges_.push_back(e);
        } else if (count > 2) {
            nonManifoldEdges_.push_back(e);
        } else {
            const Edge& edge = edges_.back();
            const bool first = traversesForward(triangles[halfEdges[i].triangle], edge[0], edge[1]);
            const bool second =
                traversesForward(triangles[halfEdges[i + 1].triangle], edge[0], edge[1]);
            if (first == second) {
                inconsistentEdges_.push_back(e);
            }
        }
        i = j;
    }
}

std::span<const Label> TriSurfaceTopology::edgeTriangles(Label e) const
{
    return {edgeTriangleList_.data() + edgeStart_[e],
            static_cast<std::size_t>(edgeStart_[e + 1] - edgeStart_[e])};
}

bool TriSurfaceTopology::isClosed() const
{
    return !edges_.empty() && openEdges_.empty() && nonManifoldEdges_.empty();
}

Vec3 TriSurfaceTopology::edgeMidpoint(const TriSurface& surface, Label e) const
{
    return 0.5 * (surface.points()[edges_[e][0]] + surface.points()[edges_[e][1]]);
}

LabelList TriSurfaceTopology::manifoldComponents(Label& nComponents) const
{
    LabelList component(triangleEdges_.size(), -1);
    nComponents = 0;
    LabelList stack;
    for (std::size_t seed = 0; seed < component.size(); ++seed) {
        if (component[seed] >= 0) {
            continue;
        }
        component[seed] = nComponents;
        stack.push_back(static_cast<Label>(seed));
        while (!stack.empty()) {
            const Label t = stack.back();
            stack.pop_back();
            for (const Label e : triangleEdges_[t]) {
                if (e < 0 || edgeStart_[e + 1] - edgeStart_[e] != 2) {
                    continue;
                }
                for (const Label n : edgeTriangles(e)) {
                    if (component[n] < 0) {
                        component[n] = nComponents;
                        stack.push_back(n);
                    }
                }
            }
        }
        ++nComponents;
    }
    return component;
}

}  // namespace keelson
