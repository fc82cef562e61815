// Edge topology, orientation and half models of triangulated surfaces.
#include <gtest/gtest.h>

#include "solver/geometry/ClosedFormBodies.h"
#include "solver/geometry/HalfModel.h"
#include "solver/geometry/SurfaceOrientation.h"
#include "solver/geometry/TriSurfaceTopology.h"

using namespace keelson;

namespace {

TriSurface withoutTriangle(const TriSurface& s, Label removed)
{
    auto triangles = s.triangles();
    triangles.erase(triangles.begin() + removed);
    return TriSurface(s.points(), triangles);
}

}  // namespace

TEST(TriSurfaceTopology, ClosedBoxHasManifoldConsistentEdges)
{
    const TriSurface box = makeBox(Vec3::Zero(), Vec3(1.0, 2.0, 3.0), 2, 3, 4);
    const TriSurfaceTopology topology(box);
    // Euler: a closed triangulated sphere-like surface has E = 3F/2.
    EXPECT_EQ(2 * topology.nEdges(), 3 * box.nTriangles());
    EXPECT_TRUE(topology.isClosed());
    EXPECT_TRUE(topology.inconsistentEdges().empty());
    Label nComponents = 0;
    topology.manifoldComponents(nComponents);
    EXPECT_EQ(nComponents, 1);
}

TEST(TriSurfaceTopology, FindsOpenNonManifoldAndInconsistentEdges)
{
    const TriSurface box = makeBox(Vec3::Zero(), Vec3::Ones());
    const TriSurfaceTopology open(withoutTriangle(box, 5));
    EXPECT_EQ(open.openEdges().size(), 3u);
    EXPECT_FALSE(open.isClosed());

    // A fin on one box edge: that edge has three triangles.
    VectorList points = box.points();
    auto triangles = box.triangles();
    const auto edge = TriSurfaceTopology(box).edges().front();
    points.emplace_back(5.0, 5.0, 5.0);
    triangles.push_back({edge[0], edge[1], static_cast<Label>(points.size() - 1)});
    const TriSurfaceTopology fin(TriSurface(points, triangles));
    EXPECT_EQ(fin.nonManifoldEdges().size(), 1u);
    EXPECT_EQ(fin.openEdges().size(), 2u);

    TriSurface flipped = box;
    flipped.flip(3);
    EXPECT_EQ(TriSurfaceTopology(flipped).inconsistentEdges().size(), 3u);
}

TEST(SurfaceOrientation, RestoresConsistentOutwardNormals)
{
    const TriSurface sphere = makeSphere(Vec3(1.0, 2.0, 3.0), 0.5, 12, 24);
    TriSurface damaged = sphere;
    for (const Label t : {0, 7, 100, 250}) {
        damaged.flip(t);
    }
    const OrientationReport report = orientOutward(damaged);
    EXPECT_EQ(report.flippedTriangles, 4);
    EXPECT_EQ(report.flippedLocations.size(), 4u);
    EXPECT_EQ(report.closedComponents, 1);
    EXPECT_EQ(damaged.triangles(), sphere.triangles());

    // All inside out: the whole component is turned so that its volume is positive.
    TriSurface inverted = sphere;
    inverted.flipAll();
    EXPECT_EQ(orientOutward(inverted).flippedTriangles, sphere.nTriangles());
    EXPECT_GT(inverted.volume(), 0.0);
}

TEST(SurfaceOrientation, TurnsAnInvertedHalfModelOutward)
{
    WigleyHullParameters p;
    p.halfModel = true;
    const TriSurface half = makeWigleyHull(p);
    TriSurface inverted = half;
    inverted.flipAll();
    inverted.flip(10);
    const OrientationReport report = orientOutward(inverted);
    EXPECT_EQ(report.closedComponents, 0);
    EXPECT_EQ(report.flippedTriangles, half.nTriangles() - 1);
    EXPECT_EQ(inverted.triangles(), half.triangles());
}

TEST(HalfModel, DetectsAndMirrorsACentrePlaneHalfModel)
{
    WigleyHullParameters p;
    const TriSurface full = makeWigleyHull(p);
    p.halfModel = true;
    const TriSurface half = makeWigleyHull(p);
    const TriSurfaceTopology topology(half);
    ASSERT_FALSE(topology.isClosed());
    EXPECT_TRUE(isCentrePlaneHalfModel(half, topology, 1e-9));
    EXPECT_FALSE(isCentrePlaneHalfModel(full, TriSurfaceTopology(full), 1e-9));

    ASSERT_TRUE(TriSurfaceTopology(full).isClosed());
    const TriSurface mirrored = mirrorHalfModel(half, 1e-9);
    EXPECT_TRUE(TriSurfaceTopology(mirrored).isClosed());
    // The half deck is split along the centre line: two more triangles per station,
    // except the two end stations.
    EXPECT_EQ(mirrored.nTriangles(), full.nTriangles() + 2 * p.nLength - 2);
    EXPECT_NEAR(mirrored.volume(), full.volume(), 1e-15);

    // An opening off the centre plane is not a half model.
    const TriSurface holed = withoutTriangle(full, full.nTriangles() / 3);
    EXPECT_FALSE(isCentrePlaneHalfModel(holed, TriSurfaceTopology(holed), 1e-9));
}
