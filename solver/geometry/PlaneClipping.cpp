#include "solver/geometry/PlaneClipping.h"

namespace keelson {

namespace {

bool lexicographicLess(const Vec3& a, const Vec3& b)
{
    if (a.x() != b.x()) {
        return a.x() < b.x();
    }
    if (a.y() != b.y()) {
        return a.y() < b.y();
    }
    return a.z() < b.z();
}

// The point of segment p-q at signed distance zero (dp and dq of opposite sign).
Vec3 crossing(const Vec3& p, Scalar dp, const Vec3& q, Scalar dq)
{
    if (lexicographicLess(q, p)) {
        return crossing(q, dq, p, dp);
    }
    return p + (dp / (dp - dq)) * (q - p);
}

}  // namespace

ClipPolygon clipBelowPlane(const ClipPolygon& polygon,
                           const std::array<Scalar, ClipPolygon::kCapacity>& distance)
{
    ClipPolygon out;
    for (int k = 0; k < polygon.size; ++k) {
        const int next = (k + 1) % polygon.size;
        const Scalar d0 = distance[k];
        const Scalar d1 = distance[next];
        if (d0 <= 0.0) {
            out.add(polygon.points[k], d0 == 0.0);
        }
        if ((d0 < 0.0 && d1 > 0.0) || (d0 > 0.0 && d1 < 0.0)) {
            out.add(crossing(polygon.points[k], d0, polygon.points[next], d1), true);
        }
    }
    return out;
}

}  // namespace keelson
