#include "solver/geometry/SurfaceOrientation.h"

#include <cstdint>
#include <deque>

namespace keelson {

namespace {

// Signed volume of a set of triangles, measured from `origin`, with `flip` applied.
Scalar signedVolume(const TriSurface& surface, const LabelList& triangles,
                    const std::vector<std::uint8_t>& flip, const Vec3& origin)
{
    Scalar sixVolume = 0.0;
    for (const Label t : triangles) {
        const auto& tri = surface.triangles()[t];
        const Vec3 a = surface.points()[tri[0]] - origin;
        Vec3 b = surface.points()[tri[1]] - origin;
        Vec3 c = surface.points()[tri[2]] - origin;
        if (flip[t] != 0) {
            std::swap(b, c);
        }
        sixVolume += a.dot(b.cross(c));
    }
    return sixVolume / 6.0;
}

}  // namespace

OrientationReport orientOutward(TriSurface& surface)
{
    const TriSurfaceTopology topology(surface);
    return orientOutward(surface, topology);
}

OrientationReport orientOutward(TriSurface& surface, const TriSurfaceTopology& topology)
{
    OrientationReport report;
    Label nComponents = 0;
    const LabelList component = topology.manifoldComponents(nComponents);
    report.components = nComponents;

    std::vector<LabelList> members(static_cast<std::size_t>(nComponents));
    for (std::size_t t = 0; t < component.size(); ++t) {
        members[component[t]].push_back(static_cast<Label>(t));
    }

    const auto& triangles = surface.triangles();
    const auto& triangleEdges = topology.triangleEdges();
    std::vector<std::uint8_t> flip(triangles.size(), 0);
    std::vector<std::uint8_t> visited(triangles.size(), 0);

    for (const LabelList& triangleSet : members) {
        // Propagate: a neighbour must traverse the shared edge opposite to this triangle.
        bool orientable = true;
        std::deque<Label> queue{triangleSet.front()};
        visited[triangleSet.front()] = 1;
        while (!queue.empty()) {
            const Label t = queue.front();
            queue.pop_front();
            for (const Label e : triangleEdges[t]) {
                if (e < 0) {
                    continue;
                }
                const auto neighbours = topology.edgeTriangles(e);
                if (neighbours.size() != 2) {
                    continue;
                }
                const Label n = neighbours[0] == t ? neighbours[1] : neighbours[0];
                const auto& edge = topology.edges()[e];
                const bool tForward =
                    traversesForward(triangles[t], edge[0], edge[1]) != (flip[t] != 0);
                const bool nForward = traversesForward(triangles[n], edge[0], edge[1]);
                const std::uint8_t wanted = nForward == tForward ? 1 : 0;
                if (visited[n] == 0) {
                    visited[n] = 1;
                    flip[n] = wanted;
                    queue.push_back(n);
                } else if (flip[n] != wanted) {
                    orientable = false;
                }
            }
        }
        if (!orientable) {
            ++report.nonOrientableComponents;
        }

        bool closed = true;
        for (const Label t : triangleSet) {
            for (const Label e : triangleEdges[t]) {
                if (e < 0 || topology.edgeTriangles(e).size() != 2) {
                    closed = false;
                }
            }
        }

        Scalar volume = 0.0;
        if (closed) {
            ++report.closedComponents;
            volume = signedVolume(surface, triangleSet, flip,
                                  surface.points()[triangles[triangleSet.front()][0]]);
        } else {
            Vec3 boundaryCentre = Vec3::Zero();
            Scalar boundaryLength = 0.0;
            for (const Label t : triangleSet) {
                for (const Label e : triangleEdges[t]) {
                    if (e >= 0 && topology.edgeTriangles(e).size() != 2) {
                        const Vec3& p = surface.points()[topology.edges()[e][0]];
                        const Vec3& q = surface.points()[topology.edges()[e][1]];
                        const Scalar length = (q - p).norm();
                        boundaryCentre += 0.5 * length * (p + q);
                        boundaryLength += length;
                    }
                }
            }
            if (boundaryLength > 0.0) {
                volume = signedVolume(surface, triangleSet, flip, boundaryCentre / boundaryLength);
            }
        }
        bool invert = volume < 0.0;
        if (volume == 0.0) {
            std::size_t flipped = 0;
            for (const Label t : triangleSet) {
                flipped += flip[t];
            }
            invert = 2 * flipped > triangleSet.size();
        }
        if (invert) {
            for (const Label t : triangleSet) {
                flip[t] = static_cast<std::uint8_t>(1 - flip[t]);
            }
        }
    }

    for (std::size_t t = 0; t < triangles.size(); ++t) {
        if (flip[t] != 0) {
            surface.flip(static_cast<Label>(t));
            ++report.flippedTriangles;
            if (report.flippedLocations.size() < OrientationReport::kMaxLocations) {
                report.flippedLocations.push_back(surface.triangleCentre(static_cast<Label>(t)));
            }
        }
    }
    return report;
}

}  // namespace keelson
