#include "solver/geometry/HalfModel.h"

#include <cmath>

namespace keelson {

bool isCentrePlaneHalfModel(const TriSurface& surface, const TriSurfaceTopology& topology,
                            Scalar tolerance)
{
    if (topology.openEdges().empty() || !topology.nonManifoldEdges().empty()) {
        return false;
    }
    for (const Label e : topology.openEdges()) {
        for (const Label p : topology.edges()[e]) {
            if (!(std::abs(surface.points()[p].y()) <= tolerance)) {
                return false;
            }
        }
    }
    return true;
}

TriSurface mirrorHalfModel(const TriSurface& surface, Scalar tolerance)
{
    VectorList points = surface.points();
    const auto n = static_cast<Label>(points.size());
    LabelList mirrored(points.size());
    for (Label p = 0; p < n; ++p) {
        if (std::abs(points[p].y()) <= tolerance) {
            points[p].y() = 0.0;
            mirrored[p] = p;
        } else {
            mirrored[p] = static_cast<Label>(points.size());
            points.emplace_back(points[p].x(), -points[p].y(), points[p].z());
        }
    }
    std::vector<TriSurface::Triangle> triangles = surface.triangles();
    LabelList regions = surface.triangleRegions();
    for (Label t = 0; t < surface.nTriangles(); ++t) {
        const auto& tri = surface.triangles()[t];
        triangles.push_back({mirrored[tri[0]], mirrored[tri[2]], mirrored[tri[1]]});
        regions.push_back(surface.triangleRegions()[t]);
    }
    return TriSurface(std::move(points), std::move(triangles), std::move(regions),
                      surface.regionNames());
}

}  // namespace keelson
