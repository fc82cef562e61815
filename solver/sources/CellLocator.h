#pragma once
// Finds which cells of a PolyMesh contain a point, or which cells a line segment crosses
// and over what length, within a given box (the region around an actuator disk).
//
// Each cell is taken as the intersection of the half-spaces (x - x_f) . n_f <= 0 of its
// faces (x_f the face centre, n_f the outward unit normal). That is exact for convex cells
// with planar faces (hexahedra, prisms, tetrahedra of block or snappy-type meshes). Two
// cells sharing a face use the same plane with opposite normals, so segment pieces of
// neighbouring cells meet exactly at that plane, with neither gap nor overlap, even when
// the face is warped. Cells whose bounding boxes meet the region are binned on a uniform
// grid; a segment walks through the bins it crosses (Amanatides & Woo 1987).

#include <array>
#include <utility>
#include <vector>

#include "solver/core/Types.h"

namespace keelson {

class PolyMesh;

struct BoundingBox {
    Vec3 min = Vec3::Zero();
    Vec3 max = Vec3::Zero();
    bool intersects(const BoundingBox& other) const;
    bool contains(const Vec3& point) const;
};

// A part of a segment start + t (end - start), t0 <= t <= t1, inside `cell`.
struct SegmentPiece {
    Label cell = -1;
    Scalar t0 = 0;
    Scalar t1 = 0;
};

class CellLocator {
public:
    // Indexes the cells whose bounding boxes meet `region`. The locator copies the face
    // planes it needs, so it answers for the geometry it was built on even after the mesh
    // moves or goes.
    CellLocator(const PolyMesh& mesh, const BoundingBox& region);

    // The cell containing `point`, or -1 if it is outside every indexed cell (outside the
    // mesh or the region). A point on a shared face goes to the cell it is deeper in; a
    // point within 1e-9 x (cell size) outside a cell still counts as inside, which closes
    // the slivers that non-convex cells leave.
    Label locate(const Vec3& point) const;

    // The pieces of the segment from `start` to `end` inside indexed cells, ordered by t
    // (appended to `pieces` after clearing it). Parts outside the mesh or the region are
    // absent, so the piece lengths sum to less than 1 there.
    void clipSegment(const Vec3& start, const Vec3& end, std::vector<SegmentPiece>& pieces) const;

    const LabelList& cells() const { return cells_; }
    const std::vector<BoundingBox>& cellBoxes() const { return cellBoxes_; }

private:
    std::array<int, 3> binOf(const Vec3& point) const;
    std::size_t binIndex(const std::array<int, 3>& bin) const
    {
        return (static_cast<std::size_t>(bin[2]) * nBins_[1] + bin[1]) * nBins_[0] + bin[0];
    }
    // Largest signed distance of the point from the face planes of indexed cell i (<= 0
    // inside); stops early once it exceeds `bound`.
    Scalar largestFaceDistance(std::size_t i, const Vec3& point, Scalar bound) const;

    LabelList cells_;
    std::vector<BoundingBox> cellBoxes_;
    ScalarList cellSizes_;  // bounding-box diagonals
    // Face planes of indexed cell i are faceStart_[i] .. faceStart_[i + 1] - 1.
    std::vector<std::size_t> faceStart_;
    VectorList faceCentres_;
    VectorList faceNormals_;  // outward from the cell, unit

    BoundingBox region_;
    std::array<int, 3> nBins_{1, 1, 1};
    Vec3 binSize_ = Vec3::Ones();
    std::vector<std::vector<std::size_t>> bins_;
};

}  // namespace keelson
