#include "io/render/DampingSurfaces.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <vector>

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCleanPolyData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <nlohmann/json.hpp>

#include "io/setup/DampingFromCase.h"

namespace keelson::render {

namespace {

// Two unit vectors completing `n` (unit) to a right-handed frame.
std::pair<Vec3, Vec3> planeAxes(const Vec3& n)
{
    const Vec3 helper = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    const Vec3 e1 = n.cross(helper).normalized();
    return {e1, n.cross(e1)};
}

std::array<Vec3, 8> corners(const std::array<double, 6>& b)
{
    std::array<Vec3, 8> c;
    for (int k = 0; k < 8; ++k) c[k] = Vec3(b[k & 1], b[2 + ((k >> 1) & 1)], b[4 + ((k >> 2) & 1)]);
    return c;
}

using Polygon = std::vector<Vec3>;

// The plane through `point` normal to `n` (unit), as one quadrilateral wider than the box.
std::vector<Polygon> planeQuad(const Vec3& point, const Vec3& n,
                               const std::array<double, 6>& bounds)
{
    const auto [e1, e2] = planeAxes(n);
    const Vec3 centre(0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
                      0.5 * (bounds[4] + bounds[5]));
    const Vec3 onPlane = centre - (centre - point).dot(n) * n;
    const double half =
        Vec3(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4]).norm() +
        (onPlane - centre).norm();
    return {{onPlane - half * e1 - half * e2, onPlane + half * e1 - half * e2,
             onPlane + half * e1 + half * e2, onPlane - half * e1 + half * e2}};
}

// The cylinder of `radius` about the line through `origin` along `axis` (unit), over the
// length of the box along the axis, as 96 flat quadrilaterals around.
std::vector<Polygon> cylinder(const Vec3& origin, const Vec3& axis, double radius,
                              const std::array<double, 6>& bounds)
{
    constexpr int segments = 96;
    double low = HUGE_VAL, high = -HUGE_VAL;
    for (const Vec3& c : corners(bounds)) {
        low = std::min(low, (c - origin).dot(axis));
        high = std::max(high, (c - origin).dot(axis));
    }
    const auto [e1, e2] = planeAxes(axis);
    const auto rim = [&](int i) {
        const double angle = 2 * 3.14159265358979323846 * (i % segments) / segments;
        return Vec3(radius * (std::cos(angle) * e1 + std::sin(angle) * e2));
    };
    std::vector<Polygon> quads;
    for (int i = 0; i < segments; ++i) {
        const Vec3 a = rim(i), b = rim(i + 1);
        quads.push_back({origin + low * axis + a, origin + low * axis + b, origin + high * axis + b,
                         origin + high * axis + a});
    }
    return quads;
}

// The part of a convex polygon on the side of the plane n . x >= offset (Sutherland and
// Hodgman's step: walk the edges, keep the inner corners and the crossings).
Polygon clipped(const Polygon& polygon, const Vec3& n, double offset)
{
    Polygon kept;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Vec3& a = polygon[i];
        const Vec3& b = polygon[(i + 1) % polygon.size()];
        const double da = n.dot(a) - offset, db = n.dot(b) - offset;
        if (da >= 0) kept.push_back(a);
        if ((da >= 0) != (db >= 0)) kept.push_back(a + da / (da - db) * (b - a));
    }
    return kept;
}

// The polygons cut to the box by its six planes, as VTK polygons (those left with fewer
// than three corners dropped).
vtkSmartPointer<vtkPolyData> insideBox(const std::vector<Polygon>& polygons,
                                       const std::array<double, 6>& bounds)
{
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkCellArray> cells;
    for (Polygon p : polygons) {
        for (int axis = 0; axis < 3 && p.size() >= 3; ++axis) {
            p = clipped(p, Vec3::Unit(axis), bounds[2 * axis]);
            p = clipped(p, -Vec3::Unit(axis), -bounds[2 * axis + 1]);
        }
        if (p.size() < 3) continue;
        cells->InsertNextCell(static_cast<vtkIdType>(p.size()));
        for (const Vec3& x : p) cells->InsertCellPoint(points->InsertNextPoint(x.data()));
    }
    auto surface = vtkSmartPointer<vtkPolyData>::New();
    surface->SetPoints(points);
    surface->SetPolys(cells);
    return surface;
}

}  // namespace

std::vector<DampingZone> caseDampingZones(const nlohmann::json& caseDocument)
{
    std::vector<DampingZone> zones;
    if (!caseDocument.is_object() || !caseDocument.contains("waveDamping")) return zones;
    const nlohmann::json& entries = caseDocument["waveDamping"];
    if (!entries.is_array()) return zones;
    for (const nlohmann::json& entry : entries) {
        try {
            const std::vector<DampingZone> one =
                dampingZonesFromCase(nlohmann::json::array({entry}), "case.json");
            zones.insert(zones.end(), one.begin(), one.end());
        } catch (const std::exception&) {
            // A zone being edited into shape: drawn once the case checks accept it.
        }
    }
    return zones;
}

vtkSmartPointer<vtkPolyData> dampingSurfaces(const std::vector<DampingZone>& zones,
                                             const std::array<double, 6>& bounds)
{
    vtkNew<vtkAppendPolyData> append;
    append->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    int pieces = 0;
    for (std::size_t z = 0; z < zones.size(); ++z) {
        const DampingZone& zone = zones[z];
        const Vec3 n = zone.direction.normalized();
        std::vector<Polygon> polygons;
        if (zone.distance == DampingDistance::Planar) {
            polygons = planeQuad(zone.origin + zone.start * n, n, bounds);
        } else if (zone.start > 0) {
            polygons = cylinder(zone.origin, n, zone.start, bounds);
        }
        const vtkSmartPointer<vtkPolyData> surface = insideBox(polygons, bounds);
        if (surface->GetNumberOfCells() == 0) continue;
        vtkNew<vtkIntArray> index;
        index->SetName("zone");
        index->SetNumberOfTuples(surface->GetNumberOfCells());
        index->Fill(static_cast<int>(z));
        surface->GetCellData()->AddArray(index);
        append->AddInputData(surface);
        ++pieces;
    }
    if (pieces == 0) {
        auto empty = vtkSmartPointer<vtkPolyData>::New();
        empty->SetPoints(vtkNew<vtkPoints>());
        return empty;
    }
    // Neighbouring polygons share their corners, so that only a surface's rim is its edge.
    vtkNew<vtkCleanPolyData> merged;
    merged->SetInputConnection(append->GetOutputPort());
    merged->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    merged->PointMergingOn();
    merged->SetTolerance(0.0);
    merged->Update();
    return merged->GetOutput();
}

}  // namespace keelson::render
