#pragma once
// Edge topology of a TriSurface: the unique edges, the triangles on each edge, and from
// them the checks a surface must pass to enclose a volume:
//   - an open (boundary) edge has one triangle,
//   - a non-manifold edge has three or more,
//   - on a manifold edge (two triangles) a consistently oriented surface traverses the
//     edge once in each direction; the same direction twice means one of the two normals
//     is inverted.
// A surface is closed when it has triangles, no open and no non-manifold edges.
// Built once in O(N log N) from a sort of the 3N half-edges.

#include <array>
#include <span>

#include "solver/core/Types.h"
#include "solver/geometry/TriSurface.h"

namespace keelson {

class TriSurfaceTopology {
public:
    using Edge = std::array<Label, 2>;  // point indices, first < second

    explicit TriSurfaceTopology(const TriSurface& surface);

    Label nEdges() const { return static_cast<Label>(edges_.size()); }
    const std::vector<Edge>& edges() const { return edges_; }
    // Triangles that use edge e.
    std::span<const Label> edgeTriangles(Label e) const;
    // Edge index of the side (v_k, v_{k+1 mod 3}) of each triangle; -1 where the two
    // points coincide (a collapsed triangle).
    const std::vector<std::array<Label, 3>>& triangleEdges() const { return triangleEdges_; }

    const LabelList& openEdges() const { return openEdges_; }
    const LabelList& nonManifoldEdges() const { return nonManifoldEdges_; }
    // Manifold edges whose two triangles traverse them in the same direction.
    const LabelList& inconsistentEdges() const { return inconsistentEdges_; }
    bool isClosed() const;

    // Mid-point of an edge (a location for reports).
    Vec3 edgeMidpoint(const TriSurface& surface, Label e) const;

    // Connected components across manifold edges (edges with exactly two triangles): the
    // sets within which an orientation can be propagated. Returns the component index
    // of every triangle; `nComponents` receives the count.
    LabelList manifoldComponents(Label& nComponents) const;

private:
    std::vector<Edge> edges_;
    LabelList edgeStart_;  // CSR offsets into edgeTriangleList_
    LabelList edgeTriangleList_;
    std::vector<std::array<Label, 3>> triangleEdges_;
    LabelList openEdges_;
    LabelList nonManifoldEdges_;
    LabelList inconsistentEdges_;
};

// True when triangle t traverses the edge (p, q) from p to q.
bool traversesForward(const TriSurface::Triangle& t, Label p, Label q);

}  // namespace keelson
