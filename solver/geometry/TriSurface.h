#pragma once
// The solver's own triangulated surface: points, triangles (three point indices, ordered
// counter-clockwise seen from outside, so the right-hand normal points out) and optional
// named regions (hull, rudder, ... or the solids/groups of an imported file), one region
// index per triangle.
//
// Integral properties use the divergence theorem on the closed surface:
//   V = (1/3) ∮ x·n dA = Σ_t (1/6) (a − o)·((b − o) × (c − o)),
// the sum of the signed volumes of the tetrahedra (o, a, b, c) for any origin o (the
// bounding-box centre here, to keep round-off small), and the volume centroid
//   x_c = Σ_t V_t (o + a + b + c)/4 / V.
// They are meaningful for a closed, consistently oriented surface only (see
// TriSurfaceTopology); the volume is positive when the normals point outwards.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "solver/core/Types.h"
#include "solver/geometry/SurfaceTransform.h"

namespace keelson {

struct BoundingBox {
    Vec3 min = Vec3::Zero();
    Vec3 max = Vec3::Zero();

    Vec3 span() const { return max - min; }
    Vec3 centre() const { return 0.5 * (min + max); }
    Scalar diagonal() const { return span().norm(); }
};

class TriSurface {
public:
    using Triangle = std::array<Label, 3>;

    TriSurface() = default;
    // `triangleRegions` holds one region index per triangle (empty: every triangle in
    // region 0); `regionNames` one name per region (empty: regions are named "region<i>").
    // Throws std::invalid_argument when a point index or region index is out of range,
    // or the list sizes disagree. Point coordinates are not checked here (see
    // SurfaceCleanup for non-finite coordinates and degenerate triangles).
    TriSurface(VectorList points, std::vector<Triangle> triangles, LabelList triangleRegions = {},
               std::vector<std::string> regionNames = {});

    Label nPoints() const { return static_cast<Label>(points_.size()); }
    Label nTriangles() const { return static_cast<Label>(triangles_.size()); }
    Label nRegions() const { return static_cast<Label>(regionNames_.size()); }
    bool empty() const { return triangles_.empty(); }

    const VectorList& points() const { return points_; }
    const std::vector<Triangle>& triangles() const { return triangles_; }
    const LabelList& triangleRegions() const { return triangleRegions_; }
    const std::vector<std::string>& regionNames() const { return regionNames_; }
    // Index of the region with this name, or -1.
    Label findRegion(const std::string& name) const;

    // (1/2)(b − a) × (c − a): normal times area.
    Vec3 areaVector(Label triangle) const;
    Scalar triangleArea(Label triangle) const { return areaVector(triangle).norm(); }
    Vec3 triangleCentre(Label triangle) const;

    Scalar area() const;
    // Signed enclosed volume (divergence theorem, see the file comment).
    Scalar volume() const;
    // Volume centroid of the enclosed solid. Throws std::domain_error when the volume is
    // zero (an open or flat surface has no meaningful centroid).
    Vec3 centroid() const;
    // Area-weighted centre of the surface itself.
    Vec3 areaCentroid() const;
    // Throws std::domain_error for a surface without points.
    BoundingBox boundingBox() const;

    // In-place transforms. A mirroring transform also reverses every triangle, so a surface
    // whose normals pointed outwards still does.
    void transform(const SurfaceTransform& transform);
    void scale(Scalar factor);
    void scale(const Vec3& factors);
    // Proper rotation about `origin`.
    void rotate(const Tensor3& rotation, const Vec3& origin = Vec3::Zero());
    void translate(const Vec3& offset);

    // Reverses the orientation of one triangle / of all triangles.
    void flip(Label triangle);
    void flipAll();

private:
    VectorList points_;
    std::vector<Triangle> triangles_;
    LabelList triangleRegions_;
    std::vector<std::string> regionNames_;
};

}  // namespace keelson
