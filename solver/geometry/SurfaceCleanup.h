#pragma once
// Repairs a raw triangulated surface (as a file reader delivers it) and says what it did,
// with counts and locations, instead of failing later in hydrostatics or meshing:
//   1. triangles with a NaN or infinite coordinate are dropped;
//   2. coincident points are merged (bit-identical coordinates always; within a distance
//      `mergeTolerance` when that is positive), so facets written separately, as STL
//      stores them, share their points and edges;
//   3. collapsed triangles (two corners on one point after merging) are dropped;
//   4. zero-area triangles with three distinct, collinear corners (height below 1e-12
//      times the longest side) are dropped, and the triangle across their longest side
//      is split at the middle corner, so no slit opens in the surface (a T-junction
//      repair);
//   5. duplicate triangles (the same three points, either orientation) are dropped,
//      keeping the first;
//   6. unused points are removed;
//   7. normals are made consistent and outward (SurfaceOrientation);
//   8. open and non-manifold edges are counted and located. They are not repaired: the
//      surface stays usable for display, and hydrostatics refuses it with a message.
// Every dropped or flipped triangle is reported by its index in the input.

#include <functional>
#include <string>
#include <vector>

#include "solver/core/Types.h"
#include "solver/geometry/SurfaceOrientation.h"
#include "solver/geometry/TriSurface.h"

namespace keelson {

// A count with the first few examples (input triangle indices and locations).
struct SurfaceIssues {
    Label count = 0;
    LabelList triangles;   // input triangle indices (at most kMaxExamples)
    VectorList locations;  // matching locations (finite ones only)

    static constexpr std::size_t kMaxExamples = 20;
    void add(Label triangle);
    void add(Label triangle, const Vec3& location);
};

struct SurfaceCleanupOptions {
    // Points closer than this (metres, in the surface's units) are merged; 0 merges only
    // bit-identical points.
    Scalar mergeTolerance = 0.0;
    // Step 7 (consistent outward normals).
    bool orient = true;
};

struct SurfaceCleanupReport {
    Label inputPoints = 0;
    Label inputTriangles = 0;
    Label outputPoints = 0;
    Label outputTriangles = 0;

    SurfaceIssues nonFiniteTriangles;
    Label mergedPoints = 0;  // point copies merged into another point (step 2)
    Label unusedPoints = 0;  // points no kept triangle uses (step 6)
    SurfaceIssues collapsedTriangles;
    SurfaceIssues zeroAreaTriangles;
    Label tJunctionsRepaired = 0;  // neighbours split in step 4
    SurfaceIssues duplicateTriangles;
    OrientationReport orientation;

    Label openEdges = 0;
    VectorList openEdgeLocations;  // edge mid-points, at most SurfaceIssues::kMaxExamples
    Label nonManifoldEdges = 0;
    VectorList nonManifoldEdgeLocations;
    bool closed = false;  // no open and no non-manifold edges
    // Open only along the centre plane y = 0 (within 1e-6 of the bounding-box diagonal):
    // a half model, which hydrostatics mirror.
    bool halfModel = false;

    // A few lines of plain text (one per finding that is not zero). Input triangles are
    // named by `describeTriangle` (default "input triangle <index>").
    std::string summary(const std::function<std::string(Label)>& describeTriangle = {}) const;
};

struct CleanedSurface {
    TriSurface surface;
    SurfaceCleanupReport report;
    // Index in the input of every output triangle (triangles made by a T-junction split
    // carry the index of the triangle they were cut from).
    LabelList sourceTriangle;
};

CleanedSurface cleanSurface(const TriSurface& raw, const SurfaceCleanupOptions& options = {});

}  // namespace keelson
