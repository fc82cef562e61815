#pragma once
// Converts a PolyMesh to VTK data sets: the cells to a vtkUnstructuredGrid (a cell that is
// topologically a hexahedron becomes VTK_HEXAHEDRON, any other cell VTK_POLYHEDRON with
// outward-oriented faces) and the boundary faces to a vtkPolyData of polygons tagged with
// their patch.

#include <array>
#include <optional>

#include <vtkSmartPointer.h>

#include "solver/mesh/PolyMesh.h"

class vtkPolyData;
class vtkUnstructuredGrid;

namespace keelson::results {

// The eight points of `cell` in VTK_HEXAHEDRON order (0-1-2-3 a face whose right-hand
// normal points into the cell, 4-7 the points joined to 0-3 by an edge each), or nullopt
// when the cell is not bounded by six quadrilaterals meeting like a hexahedron's.
std::optional<std::array<Label, 8>> hexahedronPoints(const PolyMesh& mesh, Label cell);

vtkSmartPointer<vtkUnstructuredGrid> cellsToVtk(const PolyMesh& mesh);

// Cell data "patch" (int, index into mesh.patches()); field data "patchNames" and
// "patchTypes" (strings, one per patch, types as toString(PatchType)).
vtkSmartPointer<vtkPolyData> boundaryToVtk(const PolyMesh& mesh);

}  // namespace keelson::results
