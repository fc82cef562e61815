#pragma once
// The case's ship geometry as the scene draws it (issue 8): the imported surfaces (the hull
// opaque grey-blue, other surfaces light grey), the hull's waterplane at its floating
// position (the section of the closed hull by the water plane, filled translucent blue,
// with the waterline contour) and the towing-tank box with its proposed refinement
// regions as outlines.
//
// The VTK data is made once per change of the geometry (the GUI makes it in a background
// thread, a headless figure once), not at every build of the scene: a hull of a million
// triangles then costs the scene no more than its mapper.
//
// Example:
//   ShipDrawing ship;
//   ship.surfaces.push_back({"hull", triSurfaceToVtk(hull.surface()), true});
//   const HydrostaticProperties p = hull.evaluate({draft});
//   ship.waterplane = waterplaneSection(ship.surfaces[0].surface, p.waterplanePoint,
//                                       p.waterplaneNormal);
//   ship.domain = domainOutline(towingTankDomain(extent, speed));
//   options.ship = ship;

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

#include "solver/core/Types.h"

class vtkPolyData;
class vtkProp;

namespace keelson {
class TriSurface;
struct TowingTankDomain;
}  // namespace keelson

namespace keelson::render {

struct SceneSurface {
    std::string name;
    vtkSmartPointer<vtkPolyData> surface;  // triangles (triSurfaceToVtk)
    bool hull = false;
};

struct DomainOutline {
    struct Region {
        std::string name;
        Vec3 min = Vec3::Zero(), max = Vec3::Zero();
    };
    Vec3 min = Vec3::Zero(), max = Vec3::Zero();  // the box [m]
    std::vector<Region> refinements;
    bool halfDomain = false;  // y >= 0 only, with a symmetry plane at the centre plane
};

struct ShipDrawing {
    std::vector<SceneSurface> surfaces;
    // The waterplane section: its triangles (polys) and the waterline contour (lines).
    vtkSmartPointer<vtkPolyData> waterplane;
    // The still water around the hull, a translucent rectangle in the waterplane: the
    // section alone lies inside an opaque hull, the water shows where the hull floats.
    vtkSmartPointer<vtkPolyData> water;
    std::optional<DomainOutline> domain;

    bool empty() const;
};

// The triangles of a surface, with double-precision points (the waterplane cut and the
// tests' areas keep the surface's coordinates exactly).
vtkSmartPointer<vtkPolyData> triSurfaceToVtk(const TriSurface& surface);

// The section of a closed surface by the plane through `point` with normal `normal`: the
// enclosed region triangulated (polys) and its boundary, the waterline (lines), in one
// polydata. Empty when the plane misses the surface.
vtkSmartPointer<vtkPolyData> waterplaneSection(vtkPolyData* closedSurface, const Vec3& point,
                                               const Vec3& normal);

// The rectangle of the plane through `point` with normal `normal` (not horizontal) over
// x in [xMin, xMax], y in [yMin, yMax].
vtkSmartPointer<vtkPolyData> waterRectangle(const Vec3& point, const Vec3& normal, double xMin,
                                            double xMax, double yMin, double yMax);

// The box and the refinement regions of a towing-tank domain.
DomainOutline domainOutline(const TowingTankDomain& domain, bool halfDomain = false);

// What Scene adds to its renderer for the drawing; `lineWidth` of the outlines in pixels.
std::vector<vtkSmartPointer<vtkProp>> shipActors(const ShipDrawing& ship, float lineWidth);

// The bounds (xmin, xmax, ymin, ymax, zmin, zmax) of everything in the drawing; nullopt
// when it is empty.
std::optional<std::array<double, 6>> shipBounds(const ShipDrawing& ship);

// Area of the triangles and polygons of `data` (for tests and for the panel's check).
double polygonArea(vtkPolyData* data);

}  // namespace keelson::render
