#pragma once
// Where the wave damping zones of a case begin, as the scene draws them: for each zone the
// surface on which its rate starts to rise from zero, d = start (solver/sources/
// WaveDamping.h): a plane for a planar zone, a cylinder about the axis for a radial one,
// cut to the domain's bounding box. Beyond it the zone damps, more and more up to d = end.
// A user setting up a "numerical beach" sees where the region of interest ends.

#include <array>
#include <vector>

#include <vtkSmartPointer.h>
#include <nlohmann/json_fwd.hpp>

#include "solver/sources/WaveDamping.h"

class vtkPolyData;

namespace keelson::render {

// The case document's /waveDamping zones; a zone that cannot be used (being edited, or
// refused by the case checks, which report it) is left out.
std::vector<DampingZone> caseDampingZones(const nlohmann::json& caseDocument);

// The start surfaces of `zones` inside the box `bounds` (xmin, xmax, ymin, ymax, zmin, zmax)
// as polygons, with a "zone" cell array holding each polygon's index in `zones`. Empty
// where a surface misses the box (or a radial zone starts on its axis).
vtkSmartPointer<vtkPolyData> dampingSurfaces(const std::vector<DampingZone>& zones,
                                             const std::array<double, 6>& bounds);

}  // namespace keelson::render
