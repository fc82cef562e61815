#include "solver/geometry/SurfaceCleanup.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "solver/geometry/HalfModel.h"
#include "solver/geometry/PointMerging.h"
#include "solver/geometry/TriSurfaceTopology.h"

namespace keelson {

void SurfaceIssues::add(Label triangle)
{
    ++count;
    if (triangles.size() < kMaxExamples) {
        triangles.push_back(triangle);
    }
}

void SurfaceIssues::add(Label triangle, const Vec3& location)
{
    const bool keep = triangles.size() < kMaxExamples;
    add(triangle);
    if (keep) {
        locations.push_back(location);
    }
}

namespace {

using Triangle = TriSurface::Triangle;

// Relative height below which three distinct corners count as collinear (double
// round-off of a cross product is ~1e-16; any real mesh is far above 1e-12).
constexpr Scalar kCollinearHeight = 1e-12;

std::uint64_t edgeKey(Label p, Label q)
{
    const auto lo = static_cast<std::uint64_t>(std::min(p, q));
    const auto hi = static_cast<std::uint64_t>(std::max(p, q));
    return (lo << 32) | hi;
}

bool isFinite(const Vec3& p)
{
    return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

// The working set of triangles during repair.
struct WorkingTriangles {
    std::vector<Triangle> triangles;
    LabelList regions;
    LabelList source;
    std::vector<std::uint8_t> alive;

    void reserve(std::size_t n)
    {
        triangles.reserve(n);
        regions.reserve(n);
        source.reserve(n);
        alive.reserve(n);
    }

    Label add(const Triangle& t, Label region, Label from)
    {
        triangles.push_back(t);
        regions.push_back(region);
        source.push_back(from);
        alive.push_back(1);
        return static_cast<Label>(triangles.size() - 1);
    }
};

bool isCollinear(const VectorList& points, const Triangle& t, int& longestSide)
{
    const Vec3& a = points[t[0]];
    const Vec3& b = points[t[1]];
    const Vec3& c = points[t[2]];
    const Scalar twiceArea = (b - a).cross(c - a).norm();
    const std::array<Scalar, 3> side2 = {(b - a).squaredNorm(), (c - b).squaredNorm(),
                                         (a - c).squaredNorm()};
    longestSide = static_cast<int>(std::max_element(side2.begin(), side2.end()) - side2.begin());
    // height / longest = twiceArea / longest^2
    return twiceArea <= kCollinearHeight * side2[longestSide];
}

// Step 4: drop collinear triangles and split the triangle across their longest side at
// the middle corner, so the shared edges stay closed.
void repairZeroAreaTriangles(const VectorList& points, WorkingTriangles& work,
                             SurfaceCleanupReport& report)
{
    std::vector<std::pair<Label, int>> slivers;
    for (std::size_t t = 0; t < work.triangles.size(); ++t) {
        int longest = 0;
        if (work.alive[t] != 0 && isCollinear(points, work.triangles[t], longest)) {
            slivers.emplace_back(static_cast<Label>(t), longest);
        }
    }
    if (slivers.empty()) {
        return;
    }
    std::unordered_set<Label> sliverSet;
    for (const auto& s : slivers) {
        sliverSet.insert(s.first);
    }
    std::unordered_map<std::uint64_t, LabelList> edgeTriangles;
    const auto link = [&](Label t) {
        const Triangle& tri = work.triangles[t];
        for (int k = 0; k < 3; ++k) {
            edgeTriangles[edgeKey(tri[k], tri[(k + 1) % 3])].push_back(t);
        }
    };
    const auto unlink = [&](Label t) {
        const Triangle& tri = work.triangles[t];
        for (int k = 0; k < 3; ++k) {
            LabelList& list = edgeTriangles[edgeKey(tri[k], tri[(k + 1) % 3])];
            list.erase(std::remove(list.begin(), list.end(), t), list.end());
        }
    };
    for (std::size_t t = 0; t < work.triangles.size(); ++t) {
        if (work.alive[t] != 0) {
            link(static_cast<Label>(t));
        }
    }

    for (const auto& [sliver, longest] : slivers) {
        const Triangle s = work.triangles[sliver];
        const Label p = s[longest];
        const Label q = s[(longest + 1) % 3];
        const Label middle = s[(longest + 2) % 3];
        report.zeroAreaTriangles.add(work.source[sliver],
                                     (points[s[0]] + points[s[1]] + points[s[2]]) / 3.0);
        unlink(sliver);
        work.alive[sliver] = 0;

        const LabelList across = edgeTriangles[edgeKey(p, q)];
        if (across.size() != 1 || sliverSet.count(across.front()) != 0) {
            continue;
        }
        const Label n = across.front();
        Triangle tri = work.triangles[n];
        // Rotate n so that it reads (a, b, r) with {a, b} = {p, q}.
        while (!((tri[0] == p && tri[1] == q) || (tri[0] == q && tri[1] == p))) {
            std::rotate(tri.begin(), tri.begin() + 1, tri.end());
        }
        unlink(n);
        work.triangles[n] = {tri[0], middle, tri[2]};
        link(n);
        const Label added = work.add({middle, tri[1], tri[2]}, work.regions[n], work.source[n]);
        link(added);
        ++report.tJunctionsRepaired;
    }
}

Triangle sortedTriple(Triangle t)
{
    std::sort(t.begin(), t.end());
    return t;
}

}  // namespace

CleanedSurface cleanSurface(const TriSurface& raw, const SurfaceCleanupOptions& options)
{
    SurfaceCleanupReport report;
    report.inputPoints = raw.nPoints();
    report.inputTriangles = raw.nTriangles();
    const VectorList& points = raw.points();

    // 1. Non-finite coordinates.
    WorkingTriangles work;
    work.reserve(raw.triangles().size());
    std::vector<std::uint8_t> finitePoint(points.size());
    for (std::size_t p = 0; p < points.size(); ++p) {
        finitePoint[p] = isFinite(points[p]) ? 1 : 0;
    }
    std::vector<std::uint8_t> used(points.size(), 0);
    for (Label t = 0; t < raw.nTriangles(); ++t) {
        const Triangle& tri = raw.triangles()[t];
        if (finitePoint[tri[0]] == 0 || finitePoint[tri[1]] == 0 || finitePoint[tri[2]] == 0) {
            report.nonFiniteTriangles.add(t);
            continue;
        }
        work.add(tri, raw.triangleRegions()[t], t);
        for (const Label p : tri) {
            used[p] = 1;
        }
    }

    // 2. Coincident points.
    const LabelList representative =
        mergeCoincidentPoints(points, used, options.mergeTolerance, report.mergedPoints);

    // 3. Collapsed triangles.
    for (std::size_t t = 0; t < work.triangles.size(); ++t) {
        Triangle& tri = work.triangles[t];
        for (Label& p : tri) {
            p = representative[p];
        }
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) {
            work.alive[t] = 0;
            report.collapsedTriangles.add(work.source[t],
                                          (points[tri[0]] + points[tri[1]] + points[tri[2]]) / 3.0);
        }
    }

    // 4. Zero-area triangles with distinct corners.
    repairZeroAreaTriangles(points, work, report);

    // 5. Duplicates: sort the alive triangles by their sorted corner triple.
    {
        std::vector<std::pair<Triangle, Label>> keys;
        keys.reserve(work.triangles.size());
        for (std::size_t t = 0; t < work.triangles.size(); ++t) {
            if (work.alive[t] != 0) {
                keys.emplace_back(sortedTriple(work.triangles[t]), static_cast<Label>(t));
            }
        }
        std::sort(keys.begin(), keys.end());
        std::vector<Label> duplicates;
        for (std::size_t i = 1; i < keys.size(); ++i) {
            if (keys[i].first == keys[i - 1].first) {
                duplicates.push_back(keys[i].second);  // a later copy; the first one stays
            }
        }
        std::sort(duplicates.begin(), duplicates.end());
        for (const Label t : duplicates) {
            work.alive[t] = 0;
            const Triangle& tri = work.triangles[t];
            report.duplicateTriangles.add(work.source[t],
                                          (points[tri[0]] + points[tri[1]] + points[tri[2]]) / 3.0);
        }
    }

    // 6. Compact.
    LabelList newIndex(points.size(), -1);
    VectorList outPoints;
    std::vector<Triangle> outTriangles;
    LabelList outRegions;
    CleanedSurface result;
    outPoints.reserve(points.size() - static_cast<std::size_t>(report.mergedPoints));
    outTriangles.reserve(work.triangles.size());
    outRegions.reserve(work.triangles.size());
    result.sourceTriangle.reserve(work.triangles.size());
    for (std::size_t t = 0; t < work.triangles.size(); ++t) {
        if (work.alive[t] == 0) {
            continue;
        }
        Triangle tri = work.triangles[t];
        for (Label& p : tri) {
            if (newIndex[p] < 0) {
                newIndex[p] = static_cast<Label>(outPoints.size());
                outPoints.push_back(points[p]);
            }
            p = newIndex[p];
        }
        outTriangles.push_back(tri);
        outRegions.push_back(work.regions[t]);
        result.sourceTriangle.push_back(work.source[t]);
    }
    // Every input point is kept, merged into another, or no longer used.
    report.unusedPoints =
        raw.nPoints() - report.mergedPoints - static_cast<Label>(outPoints.size());
    result.surface = TriSurface(std::move(outPoints), std::move(outTriangles),
                                std::move(outRegions), raw.regionNames());

    // 7 and 8. Orientation and edge checks.
    const TriSurfaceTopology topology(result.surface);
    if (options.orient && !result.surface.empty()) {
        report.orientation = orientOutward(result.surface, topology);
    }
    report.openEdges = static_cast<Label>(topology.openEdges().size());
    report.nonManifoldEdges = static_cast<Label>(topology.nonManifoldEdges().size());
    for (const Label e : topology.openEdges()) {
        if (report.openEdgeLocations.size() >= SurfaceIssues::kMaxExamples) {
            break;
        }
        report.openEdgeLocations.push_back(topology.edgeMidpoint(result.surface, e));
    }
    for (const Label e : topology.nonManifoldEdges()) {
        if (report.nonManifoldEdgeLocations.size() >= SurfaceIssues::kMaxExamples) {
            break;
        }
        report.nonManifoldEdgeLocations.push_back(topology.edgeMidpoint(result.surface, e));
    }
    report.closed = topology.isClosed();
    report.halfModel = !result.surface.empty() &&
                       isCentrePlaneHalfModel(result.surface, topology,
                                              1e-6 * result.surface.boundingBox().diagonal());
    report.outputPoints = result.surface.nPoints();
    report.outputTriangles = result.surface.nTriangles();
    result.report = std::move(report);
    return result;
}

namespace {

void writeLocations(std::ostream& out, const VectorList& locations, Label total)
{
    if (locations.empty()) {
        return;
    }
    out << " at";
    const std::size_t shown = std::min<std::size_t>(locations.size(), 3);
    for (std::size_t i = 0; i < shown; ++i) {
        out << (i == 0 ? " (" : ", (") << locations[i].x() << ", " << locations[i].y() << ", "
            << locations[i].z() << ")";
    }
    if (static_cast<std::size_t>(total) > shown) {
        out << ", ...";
    }
}

void writeIssue(std::ostream& out, const SurfaceIssues& issue, const char* what, const char* action,
                const std::function<std::string(Label)>& describe)
{
    if (issue.count == 0) {
        return;
    }
    out << issue.count << ' ' << what << ' ' << action;
    if (!issue.triangles.empty()) {
        out << " (" << describe(issue.triangles.front());
        if (issue.count > 1) {
            out << " and " << issue.count - 1 << " more";
        }
        out << ")";
    }
    writeLocations(out, issue.locations, issue.count);
    out << "\n";
}

}  // namespace

std::string SurfaceCleanupReport::summary(
    const std::function<std::string(Label)>& describeTriangle) const
{
    const std::function<std::string(Label)> describe =
        describeTriangle ? describeTriangle
                         : [](Label t) { return "input triangle " + std::to_string(t); };
    std::ostringstream out;
    out << inputTriangles << " triangles, " << inputPoints << " points read; " << outputTriangles
        << " triangles, " << outputPoints << " points kept\n";
    writeIssue(out, nonFiniteTriangles, "triangles with NaN or infinite coordinates", "dropped",
               describe);
    if (mergedPoints > 0) {
        out << mergedPoints << " coincident point copies merged\n";
    }
    writeIssue(out, collapsedTriangles, "collapsed triangles (repeated corner)", "dropped",
               describe);
    writeIssue(out, zeroAreaTriangles, "zero-area triangles (collinear corners)", "dropped",
               describe);
    if (tJunctionsRepaired > 0) {
        out << tJunctionsRepaired << " neighbours of zero-area triangles split to close the gap\n";
    }
    writeIssue(out, duplicateTriangles, "duplicate triangles", "dropped", describe);
    if (orientation.flippedTriangles > 0) {
        out << orientation.flippedTriangles
            << " triangles reoriented (consistent, outward normals)";
        writeLocations(out, orientation.flippedLocations, orientation.flippedTriangles);
        out << "\n";
    }
    if (orientation.nonOrientableComponents > 0) {
        out << orientation.nonOrientableComponents
            << " non-orientable components (no consistent normal direction exists)\n";
    }
    if (openEdges > 0) {
        out << openEdges << " open edges";
        writeLocations(out, openEdgeLocations, openEdges);
        out << "\n";
    }
    if (nonManifoldEdges > 0) {
        out << nonManifoldEdges << " non-manifold edges (three or more triangles)";
        writeLocations(out, nonManifoldEdgeLocations, nonManifoldEdges);
        out << "\n";
    }
    if (closed) {
        out << "closed surface (encloses a volume)\n";
    } else if (halfModel) {
        out << "half model, open only along the centre plane y = 0 (mirrored for hydrostatics)\n";
    } else {
        out << "not closed: usable for display, not for hydrostatics (which need a closed "
               "surface)\n";
    }
    return out.str();
}

}  // namespace keelson
