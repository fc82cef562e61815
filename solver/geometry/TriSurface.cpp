#include "solver/geometry/TriSurface.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace keelson {

TriSurface::TriSurface(VectorList points, std::vector<Triangle> triangles,
                       LabelList triangleRegions, std::vector<std::string> regionNames)
    : points_(std::move(points)),
      triangles_(std::move(triangles)),
      triangleRegions_(std::move(triangleRegions)),
      regionNames_(std::move(regionNames))
{
    const Label nPoints = this->nPoints();
    for (std::size_t t = 0; t < triangles_.size(); ++t) {
        for (const Label p : triangles_[t]) {
            if (p < 0 || p >= nPoints) {
                std::ostringstream message;
                message << "TriSurface: triangle " << t << " refers to point " << p
                        << ", but the surface has " << nPoints << " points";
                throw std::invalid_argument(message.str());
            }
        }
    }
    if (triangleRegions_.empty()) {
        triangleRegions_.assign(triangles_.size(), 0);
    }
    if (triangleRegions_.size() != triangles_.size()) {
        std::ostringstream message;
        message << "TriSurface: " << triangleRegions_.size() << " region indices for "
                << triangles_.size() << " triangles";
        throw std::invalid_argument(message.str());
    }
    Label nRegionsUsed = triangles_.empty() ? 0 : 1;
    for (std::size_t t = 0; t < triangleRegions_.size(); ++t) {
        if (triangleRegions_[t] < 0) {
            std::ostringstream message;
            message << "TriSurface: triangle " << t << " has the negative region index "
                    << triangleRegions_[t];
            throw std::invalid_argument(message.str());
        }
        nRegionsUsed = std::max(nRegionsUsed, triangleRegions_[t] + 1);
    }
    if (regionNames_.empty()) {
        for (Label r = 0; r < nRegionsUsed; ++r) {
            regionNames_.push_back("region" + std::to_string(r));
        }
    }
    if (static_cast<Label>(regionNames_.size()) < nRegionsUsed) {
        std::ostringstream message;
        message << "TriSurface: triangles use region index " << nRegionsUsed - 1 << ", but only "
                << regionNames_.size() << " region names were given";
        throw std::invalid_argument(message.str());
    }
}

Label TriSurface::findRegion(const std::string& name) const
{
    const auto it = std::find(regionNames_.begin(), regionNames_.end(), name);
    return it == regionNames_.end() ? -1 : static_cast<Label>(it - regionNames_.begin());
}

Vec3 TriSurface::areaVector(Label triangle) const
{
    const Triangle& t = triangles_[triangle];
    const Vec3& a = points_[t[0]];
    return 0.5 * (points_[t[1]] - a).cross(points_[t[2]] - a);
}

Vec3 TriSurface::triangleCentre(Label triangle) const
{
    const Triangle& t = triangles_[triangle];
    return (points_[t[0]] + points_[t[1]] + points_[t[2]]) / 3.0;
}

Scalar TriSurface::area() const
{
    Scalar sum = 0.0;
    for (Label t = 0; t < nTriangles(); ++t) {
        sum += triangleArea(t);
    }
    return sum;
}

Scalar TriSurface::volume() const
{
    if (empty()) {
        return 0.0;
    }
    const Vec3 origin = boundingBox().centre();
    Scalar sixVolume = 0.0;
    for (const Triangle& t : triangles_) {
        const Vec3 a = points_[t[0]] - origin;
        const Vec3 b = points_[t[1]] - origin;
        const Vec3 c = points_[t[2]] - origin;
        sixVolume += a.dot(b.cross(c));
    }
    return sixVolume / 6.0;
}

Vec3 TriSurface::centroid() const
{
    if (empty()) {
        throw std::domain_error("TriSurface::centroid: the surface has no triangles");
    }
    const Vec3 origin = boundingBox().centre();
    Scalar sixVolume = 0.0;
    Vec3 moment = Vec3::Zero();
    for (const Triangle& t : triangles_) {
        const Vec3 a = points_[t[0]] - origin;
        const Vec3 b = points_[t[1]] - origin;
        const Vec3 c = points_[t[2]] - origin;
        const Scalar v = a.dot(b.cross(c));
        sixVolume += v;
        moment += v * (a + b + c);
    }
    if (sixVolume == 0.0) {
        throw std::domain_error(
            "TriSurface::centroid: the enclosed volume is zero (open or flat surface)");
    }
    // Tetrahedron (0, a, b, c) has its centroid at (a + b + c)/4.
    return origin + moment / (4.0 * sixVolume);
}

Vec3 TriSurface::areaCentroid() const
{
    Scalar total = 0.0;
    Vec3 moment = Vec3::Zero();
    for (Label t = 0; t < nTriangles(); ++t) {
        const Scalar a = triangleArea(t);
        total += a;
        moment += a * triangleCentre(t);
    }
    if (total == 0.0) {
        throw std::domain_error("TriSurface::areaCentroid: the surface has zero area");
    }
    return moment / total;
}

BoundingBox TriSurface::boundingBox() const
{
    if (points_.empty()) {
        throw std::domain_error("TriSurface::boundingBox: the surface has no points");
    }
    BoundingBox box{points_.front(), points_.front()};
    for (const Vec3& p : points_) {
        box.min = box.min.cwiseMin(p);
        box.max = box.max.cwiseMax(p);
    }
    return box;
}

void TriSurface::transform(const SurfaceTransform& transform)
{
    transform.validate();
    for (Vec3& p : points_) {
        p = transform.apply(p);
    }
    if (transform.mirrors()) {
        flipAll();
    }
}

void TriSurface::scale(Scalar factor)
{
    scale(Vec3::Constant(factor));
}

void TriSurface::scale(const Vec3& factors)
{
    SurfaceTransform t;
    t.scale = factors;
    transform(t);
}

void TriSurface::rotate(const Tensor3& rotation, const Vec3& origin)
{
    SurfaceTransform t;
    t.rotation = rotation;
    t.validate();
    for (Vec3& p : points_) {
        p = origin + rotation * (p - origin);
    }
}

void TriSurface::translate(const Vec3& offset)
{
    for (Vec3& p : points_) {
        p += offset;
    }
}

void TriSurface::flip(Label triangle)
{
    std::swap(triangles_[triangle][1], triangles_[triangle][2]);
}

void TriSurface::flipAll()
{
    for (Triangle& t : triangles_) {
        std::swap(t[1], t[2]);
    }
}

}  // namespace keelson
