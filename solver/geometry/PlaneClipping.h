#pragma once
// Exact clipping of a convex polygon (a triangle, or a triangle already clipped once) by a
// plane, keeping the part on the side where the signed distance is <= 0 (Sutherland–
// Hodgman for one plane). Vertices on the plane are flagged, so the caller can find the
// cut: the polygon edges whose two ends both lie on the plane.

#include <array>

#include "solver/core/Types.h"

namespace keelson {

struct ClipPolygon {
    static constexpr int kCapacity = 8;  // a triangle clipped by two planes has <= 5
    std::array<Vec3, kCapacity> points;
    std::array<bool, kCapacity> onPlane{};
    int size = 0;

    void add(const Vec3& p, bool on)
    {
        points[size] = p;
        onPlane[size] = on;
        ++size;
    }
};

// Part of `polygon` with signed distance <= 0, where distance[k] is the signed distance
// of polygon.points[k]. A new vertex where an edge crosses the plane is computed from
// the edge's ends in a fixed (lexicographic) order, so the two triangles sharing an edge
// produce bit-identical points. onPlane of the result is true for vertices with
// distance exactly 0 and for the crossing points.
ClipPolygon clipBelowPlane(const ClipPolygon& polygon,
                           const std::array<Scalar, ClipPolygon::kCapacity>& distance);

}  // namespace keelson
