// Repair of raw surfaces: merged points, dropped bad triangles, reported counts.
#include <limits>

#include <gtest/gtest.h>

#include "solver/geometry/ClosedFormBodies.h"
#include "solver/geometry/PointMerging.h"
#include "solver/geometry/SurfaceCleanup.h"

using namespace keelson;

namespace {

// The STL view of a surface: three private points per triangle.
TriSurface toSoup(const TriSurface& s)
{
    VectorList points;
    std::vector<TriSurface::Triangle> triangles;
    for (const auto& t : s.triangles()) {
        const auto base = static_cast<Label>(points.size());
        for (const Label p : t) {
            points.push_back(s.points()[p]);
        }
        triangles.push_back({base, base + 1, base + 2});
    }
    return TriSurface(points, triangles);
}

}  // namespace

TEST(SurfaceCleanup, MergesAFacetSoupIntoAClosedSurface)
{
    const TriSurface box = makeBox(Vec3::Zero(), Vec3(1.0, 2.0, 3.0));
    const CleanedSurface cleaned = cleanSurface(toSoup(box));
    EXPECT_EQ(cleaned.report.mergedPoints, 36 - 8);
    EXPECT_EQ(cleaned.surface.nPoints(), 8);
    EXPECT_EQ(cleaned.surface.nTriangles(), 12);
    EXPECT_TRUE(cleaned.report.closed);
    EXPECT_EQ(cleaned.report.orientation.flippedTriangles, 0);
    EXPECT_NEAR(cleaned.surface.volume(), 6.0, 1e-14);
    EXPECT_NE(cleaned.report.summary().find("28 coincident point copies merged"),
              std::string::npos);
}

TEST(SurfaceCleanup, DropsNonFiniteCollapsedAndDuplicateTriangles)
{
    const TriSurface box = makeBox(Vec3::Zero(), Vec3::Ones());
    VectorList points = box.points();
    auto triangles = box.triangles();
    const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
    points.emplace_back(nan, 0.0, 0.0);
    points.emplace_back(0.0, std::numeric_limits<Scalar>::infinity(), 0.0);
    const auto bad = static_cast<Label>(points.size() - 2);
    triangles.push_back({0, 1, bad});         // input triangle 12: NaN
    triangles.push_back({bad + 1, 2, 3});     // 13: infinite
    triangles.push_back({0, 0, 1});           // 14: collapsed
    triangles.push_back(box.triangles()[4]);  // 15: duplicate
    const auto& t = box.triangles()[7];
    triangles.push_back({t[0], t[2], t[1]});  // 16: duplicate, reversed
    const CleanedSurface cleaned = cleanSurface(TriSurface(points, triangles));
    const SurfaceCleanupReport& r = cleaned.report;
    EXPECT_EQ(r.nonFiniteTriangles.count, 2);
    EXPECT_EQ(r.nonFiniteTriangles.triangles, (LabelList{12, 13}));
    EXPECT_EQ(r.collapsedTriangles.count, 1);
    EXPECT_EQ(r.collapsedTriangles.triangles, (LabelList{14}));
    EXPECT_EQ(r.duplicateTriangles.count, 2);
    EXPECT_EQ(r.duplicateTriangles.triangles, (LabelList{15, 16}));
    EXPECT_EQ(r.unusedPoints, 2);
    EXPECT_TRUE(r.closed);
    EXPECT_EQ(cleaned.surface.nTriangles(), 12);
    EXPECT_NEAR(cleaned.surface.volume(), 1.0, 1e-15);
    const std::string summary = r.summary();
    EXPECT_NE(summary.find("2 triangles with NaN or infinite coordinates dropped"),
              std::string::npos)
        << summary;
    EXPECT_NE(summary.find("2 duplicate triangles dropped"), std::string::npos) << summary;
}

TEST(SurfaceCleanup, RepairsTheTJunctionOfAZeroAreaTriangle)
{
    // Split one side of a box's edge (p, q) at its middle m and fill the gap with the
    // sliver (p, q, m): closed, but with a zero-area triangle. Removing it must split the
    // triangle on the other side of (p, q) to keep the surface closed.
    const TriSurface box = makeBox(Vec3::Zero(), Vec3::Ones());
    VectorList points = box.points();
    auto triangles = box.triangles();
    const auto [p, q, r] = triangles[0];
    const auto m = static_cast<Label>(points.size());
    points.push_back(0.5 * (points[p] + points[q]));
    triangles[0] = {p, m, r};
    triangles.push_back({m, q, r});
    triangles.push_back({q, p, m});
    const TriSurface withSliver(points, triangles);
    ASSERT_TRUE(TriSurfaceTopology(withSliver).isClosed());

    const CleanedSurface cleaned = cleanSurface(withSliver);
    EXPECT_EQ(cleaned.report.zeroAreaTriangles.count, 1);
    EXPECT_EQ(cleaned.report.zeroAreaTriangles.triangles, (LabelList{13}));
    EXPECT_EQ(cleaned.report.tJunctionsRepaired, 1);
    EXPECT_TRUE(cleaned.report.closed);
    EXPECT_EQ(cleaned.surface.nTriangles(), 14);
    EXPECT_NEAR(cleaned.surface.volume(), 1.0, 1e-15);
}

TEST(SurfaceCleanup, ReportsOpenAndInvertedTrianglesWithLocations)
{
    const TriSurface sphere = makeSphere(Vec3::Zero(), 1.0, 8, 16);
    auto triangles = sphere.triangles();
    std::swap(triangles[20][1], triangles[20][2]);
    triangles.erase(triangles.begin() + 50);
    const CleanedSurface cleaned = cleanSurface(TriSurface(sphere.points(), triangles));
    EXPECT_EQ(cleaned.report.orientation.flippedTriangles, 1);
    ASSERT_EQ(cleaned.report.orientation.flippedLocations.size(), 1u);
    EXPECT_LT((cleaned.report.orientation.flippedLocations[0] - sphere.triangleCentre(20)).norm(),
              1e-15);
    EXPECT_EQ(cleaned.report.openEdges, 3);
    EXPECT_EQ(cleaned.report.openEdgeLocations.size(), 3u);
    EXPECT_FALSE(cleaned.report.closed);
    EXPECT_NE(cleaned.report.summary().find("not for hydrostatics"), std::string::npos);
}

TEST(PointMerging, MergesWithinToleranceOnlyWhenAsked)
{
    const VectorList points = {Vec3(0.0, 0.0, 0.0), Vec3(1e-7, 0.0, 0.0), Vec3(0.0, 0.0, 0.0),
                               Vec3(1.0, 1.0, 1.0), Vec3(1.0, 1.0, 1.0 + 3e-7)};
    const std::vector<std::uint8_t> use(points.size(), 1);
    Label merged = 0;
    EXPECT_EQ(mergeCoincidentPoints(points, use, 0.0, merged), (LabelList{0, 1, 0, 3, 4}));
    EXPECT_EQ(merged, 1);
    EXPECT_EQ(mergeCoincidentPoints(points, use, 1e-6, merged), (LabelList{0, 0, 0, 3, 3}));
    EXPECT_EQ(merged, 3);
}
